/* The day's air from data: [atmosphere] sounding, the [wind] section (a
 * constant wind, layers, or a profile file) and [conditions] heading, the
 * aircraft's ground track the landing point is given along (docs/wind.md,
 * docs/ini-format.md). */
#include "system/config_internal.h"
#include "system/sounding.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A file the system names: relative to the system file's folder. */
static char *beside(const char *system_path, const char *name)
{
    if (name[0] == '/')
        return config_strdup(name);
    const char *slash = strrchr(system_path, '/');
    size_t dir = slash ? (size_t)(slash - system_path) + 1 : 0;
    char *p = malloc(dir + strlen(name) + 1);
    if (p) {
        memcpy(p, system_path, dir);
        strcpy(p + dir, name);
    }
    return p;
}

/* Where an entry's line is, for a message about another key: "line 12",
 * or the option that gave it ("--set 'atmosphere.sounding=x'"). */
static const char *where(const ini_doc *d, int line, char *buf, size_t len)
{
    if (line < 0 && (size_t)-line <= d->n_sets)
        snprintf(buf, len, "%s '%s'", d->sets[-line - 1].option, d->sets[-line - 1].text);
    else
        snprintf(buf, len, "line %d", line);
    return buf;
}

/* The lowest landing zone and the highest release of the file's cases. */
static void drop_span(const config_system *cs, double *lo, double *hi)
{
    *lo = INFINITY;
    *hi = -INFINITY;
    char msg[200];
    for (size_t i = 0; i < cs->n_altitudes; i++) {
        double z = cs->release_altitudes_m[i], landing;
        if (config_landing(cs, z, &landing, msg, sizeof msg) == 0 && landing < *lo)
            *lo = landing;
        if (z > *hi)
            *hi = z;
    }
}

/* A file key's sounding, read and checked against the file's cases. */
static sounding *read_file_key(ini_doc *d, units *u, config_system *cs, const char *section,
                               const char *key, int want_thermo)
{
    entry *e = doc_get(d, section, key);
    e->consumed = 1;
    if (!*e->value) {
        doc_fail(d, e->line, "[%s] '%s': expected a file name", section, key);
        return NULL;
    }
    char *path = beside(cs->path, e->value), err[700];
    if (!path) {
        doc_fail(d, e->line, "out of memory");
        return NULL;
    }
    sounding *s = sounding_read(path, u, want_thermo, err, sizeof err);
    free(path);
    if (!s) {
        doc_fail(d, e->line, "[%s] '%s': %s", section, key, err);
        return NULL;
    }
    double lo, hi;
    drop_span(cs, &lo, &hi);
    const sounding_series *q = want_thermo ? &s->thermo : &s->wind;
    if (sounding_covers(s, q, want_thermo ? "temperature and pressure" : "winds", lo, hi, err,
                        sizeof err) != 0) {
        doc_fail(d, e->line, "[%s] '%s': %s", section, key, err);
        sounding_free(s);
        return NULL;
    }
    return s;
}

/* [atmosphere] sounding: in place of the standard atmosphere (and of its
 * temperature_offset, which would change the same density twice). */
int parse_sounding(ini_doc *d, units *u, config_system *cs)
{
    entry *e = doc_get(d, "atmosphere", "sounding");
    if (!e)
        return 0;
    entry *t = doc_get(d, "atmosphere", "temperature_offset");
    entry *spread = doc_get(d, "dispersion", "atmosphere.temperature_offset");
    if (cs->temperature_offset_k != 0.0 || spread) {
        char at[300];
        doc_fail(d, e->line, "[atmosphere] 'sounding': give it or %s (%s), not both: the "
                             "sounding's temperatures are the day's",
                 spread ? "[dispersion] atmosphere.temperature_offset" : "temperature_offset",
                 where(d, spread ? spread->line : t ? t->line : 0, at, sizeof at));
        return -1;
    }
    cs->sounding = read_file_key(d, u, cs, "atmosphere", "sounding", 1);
    return cs->sounding ? 0 : -1;
}

/* [wind] from: one direction, or one a layer (comma-separated angles). */
static long parse_from(ini_doc *d, entry *e, double **out)
{
    size_t n = 0, cap = 0;
    double *v = NULL;
    const char *s = e->value, *it;
    size_t len;
    while (config_next_item(&s, &it, &len)) {
        char *item = strndup(it, len), msg[300] = "";
        double rad = NAN;
        if (!item) {
            free(v);
            doc_fail(d, e->line, "out of memory");
            return -1;
        }
        int bad = len == 0 ? (snprintf(msg, sizeof msg, "an empty item"), 1)
                           : units_parse_angle(item, &rad, msg, sizeof msg) != 0;
        if (!bad && !(rad >= 0.0 && rad <= 2.0 * M_PI * (1.0 + 1e-15))) {
            snprintf(msg, sizeof msg, "'%.80s': expected a direction from 0 deg to 360 deg "
                                      "(true, the one it blows from)", item);
            bad = 1;
        }
        free(item);
        if (bad) {
            doc_fail(d, e->line, "[wind] 'from': %s", msg);
            free(v);
            return -1;
        }
        if (n == cap) {
            cap = cap ? 2 * cap : 8;
            double *w = realloc(v, cap * sizeof *w);
            if (!w) {
                free(v);
                doc_fail(d, e->line, "out of memory");
                return -1;
            }
            v = w;
        }
        v[n++] = rad;
    }
    *out = v;
    return (long)n;
}

/* A list key of [wind] through its table row. */
static long wind_list(ini_doc *d, units *u, const char *key, double **out)
{
    const chute_param *p = config_host_table("wind");
    while (strcmp(p->key, key) != 0)
        p++;
    entry *e = doc_get(d, "wind", key);
    char msg[512];
    long k = config_parse_list_alloc(u, e->value, p->dim, p->min, p->max, CONFIG_MAX_ITEMS, out,
                                     msg, sizeof msg);
    if (k < 0)
        doc_fail(d, e->line, "[wind] '%s': %s", key, msg);
    return k;
}

/* The [wind] layers (altitudes, speeds, from: one value each) or its
 * constant wind (speed, from). */
static int wind_from_keys(ini_doc *d, units *u, config_system *cs, const section_rec *sec)
{
    entry *alt = doc_get(d, "wind", "altitudes"), *from = doc_get(d, "wind", "from");
    entry *speed = doc_get(d, "wind", "speed"), *speeds = doc_get(d, "wind", "speeds");
    if (!from) {
        doc_fail(d, sec->line, "[wind] missing 'from' (the direction the wind blows from, "
                               "deg true)");
        return -1;
    }
    if (alt ? !speeds || speed : !speed || speeds) {
        doc_fail(d, speed ? speed->line : speeds ? speeds->line : sec->line,
                 "[wind]: a constant wind is speed and from; layers are altitudes, speeds and "
                 "from, one value each; a profile is profile = FILE");
        return -1;
    }
    double *z = NULL, *v = NULL, *f = NULL;
    long nz = 1, nv = 1, nf = parse_from(d, from, &f);
    int rc = -1;
    if (nf < 0)
        goto out;
    if (alt) {
        if ((nz = wind_list(d, u, "altitudes", &z)) < 0 || (nv = wind_list(d, u, "speeds", &v)) < 0)
            goto out;
    } else {
        const chute_param *p = config_host_table("wind");
        while (strcmp(p->key, "speed") != 0)
            p++;
        char msg[512];
        z = calloc(1, sizeof *z);
        v = malloc(sizeof *v);
        if (!z || !v || parse_param_value(u, p, 1, speed->value, v, msg, sizeof msg) != 0) {
            doc_fail(d, speed->line, "[wind] 'speed': %s", z && v ? msg : "out of memory");
            goto out;
        }
    }
    if (alt && nz < 2) {
        doc_fail(d, alt->line, "[wind] 'altitudes': layers need two altitudes or more (a "
                               "constant wind is speed and from)");
        goto out;
    }
    if (nz != nv || nz != nf) {
        if (alt)
            doc_fail(d, alt->line, "[wind]: %ld altitudes, %ld speeds and %ld directions: give "
                     "one of each a layer", nz, nv, nf);
        else
            doc_fail(d, from->line, "[wind] 'from': a constant wind has one direction, not "
                     "%ld", nf);
        goto out;
    }
    char err[300];
    cs->wind = sounding_wind_layers(z, v, f, (size_t)nz, err, sizeof err);
    cs->wind_owned = 1; /* config_free's, also where it is refused below */
    if (!cs->wind)
        doc_fail(d, (alt ? alt : from)->line, "[wind] 'altitudes': '%s': %s",
                 alt ? alt->value : "", err);
    double lo, hi;
    drop_span(cs, &lo, &hi);
    if (cs->wind && alt && sounding_covers(cs->wind, &cs->wind->wind, "winds", lo, hi, err,
                                           sizeof err) != 0) {
        doc_fail(d, alt->line, "[wind] 'altitudes': %s", err);
        goto out;
    }
    rc = cs->wind ? 0 : -1;
out:
    free(z);
    free(v);
    free(f);
    return rc;
}

/* [conditions] heading: the aircraft's ground track, deg true; needed
 * where there is a wind (the landing point is given along and across it). */
static int parse_heading(ini_doc *d, config_system *cs)
{
    entry *e = doc_get(d, "conditions", "heading");
    cs->heading_rad = NAN;
    if (!e) {
        if (cs->wind)
            doc_fail(d, cs->conditions_line, "[conditions] missing 'heading' (the aircraft's "
                     "ground track, deg true): with a wind, the landing point is given along "
                     "and across it");
        return cs->wind ? -1 : 0;
    }
    char msg[200] = "";
    if (units_parse_angle(e->value, &cs->heading_rad, msg, sizeof msg) != 0) {
        doc_fail(d, e->line, "[conditions] 'heading': %s", msg);
        return -1;
    }
    if (!(cs->heading_rad >= 0.0 && cs->heading_rad <= 2.0 * M_PI * (1.0 + 1e-15))) {
        doc_fail(d, e->line, "[conditions] 'heading': '%s': expected 0 deg to 360 deg (the "
                             "ground track, true)", e->value);
        return -1;
    }
    return 0;
}

int parse_wind(ini_doc *d, units *u, config_system *cs)
{
    const section_rec *sec = doc_section(d, "wind");
    if (sec) {
        cs->wind_line = sec->line;
        if (reject_unknown_keys(d, "wind", config_host_table("wind")) != 0)
            return -1;
        entry *profile = doc_get(d, "wind", "profile");
        if (profile) {
            for (const char *k = "speed"; k; k = !strcmp(k, "speed") ? "speeds"
                                               : !strcmp(k, "speeds") ? "altitudes"
                                               : !strcmp(k, "altitudes") ? "from" : NULL)
                if (doc_get(d, "wind", k)) {
                    char at[300];
                    doc_fail(d, doc_get(d, "wind", k)->line, "[wind] '%s': a profile file "
                             "(%s) gives the winds: give one or the other", k,
                             where(d, profile->line, at, sizeof at));
                    return -1;
                }
            if (!(cs->wind = read_file_key(d, u, cs, "wind", "profile", 0)))
                return -1;
        } else if (wind_from_keys(d, u, cs, sec) != 0) {
            return -1;
        }
        cs->wind_owned = 1;
    } else if (cs->sounding && cs->sounding->wind.n > 0) {
        double lo, hi;
        char err[700];
        drop_span(cs, &lo, &hi);
        if (sounding_covers(cs->sounding, &cs->sounding->wind, "winds", lo, hi, err,
                            sizeof err) != 0) {
            entry *e = doc_get(d, "atmosphere", "sounding");
            doc_fail(d, e->line, "[atmosphere] 'sounding': %s", err);
            return -1;
        }
        cs->wind = cs->sounding; /* the sounding's own winds */
    }
    return parse_heading(d, cs);
}
