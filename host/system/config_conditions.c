/* [conditions]: the cases of a system (release altitudes, launch speeds,
 * combined across or pairwise), the landing zone below each release, the
 * path angle; the checks the cases get. */
#include "system/config_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int parse_list_entry(ini_doc *d, units *u, const char *section, const char *key,
                            double **out, size_t *n)
{
    const chute_param *p = NULL;
    for (const chute_param *t = config_host_table(section); t->key; t++)
        if (strcmp(t->key, key) == 0)
            p = t;
    entry *e = config_require(d, section, key);
    if (!e)
        return -1;
    char msg[512];
    long k = config_parse_list_alloc(u, e->value, p->dim, p->min, p->max, CONFIG_MAX_ITEMS, out,
                                     msg, sizeof msg);
    if (k < 0) {
        doc_fail(d, e->line, "[%s] '%s': %s", section, key, msg);
        return -1;
    }
    *n = (size_t)k;
    return 0;
}

/* speeds: required by the chain where a stage reads the launch speed
 * (chain_new checks it, with the stages' contracts); without them,
 * each altitude has one speed the chain finds itself (NaN) */
static int parse_speeds(ini_doc *d, units *u, config_system *cs)
{
    entry *e = doc_get(d, "conditions", "speeds");
    if (e) {
        if (parse_list_entry(d, u, "conditions", "speeds", &cs->speeds_ms, &cs->n_speeds) != 0)
            return -1;
        cs->speeds_given = 1;
        cs->speeds_line = e->line;
    } else {
        int paired = 0;
        entry *c = doc_get(d, "conditions", "combine");
        paired = c && strstr(c->value, "paired") != NULL;
        cs->n_speeds = paired ? cs->n_altitudes : 1;
        cs->speeds_ms = malloc(cs->n_speeds * sizeof *cs->speeds_ms);
        if (!cs->speeds_ms) {
            doc_fail(d, 0, "out of memory");
            return -1;
        }
        for (size_t i = 0; i < cs->n_speeds; i++)
            cs->speeds_ms[i] = NAN;
    }
    return 0;
}

/* the landing zone: height_above_ground below each release, or a
 * fixed landing_zone_elevation (one of the two) */
static int parse_landing(ini_doc *d, units *u, config_system *cs)
{
    const chute_param *conditions_table = config_host_table("conditions");
    entry *e = doc_get(d, "conditions", "landing_zone_elevation");
    entry *h = doc_get(d, "conditions", "height_above_ground");
    char msg[512];
    cs->landing_elevation_m = NAN;
    cs->height_above_ground_m = NAN;
    if (e && h) {
        doc_fail(d, e->line, "[conditions] 'landing_zone_elevation': give it or "
                             "height_above_ground (line %d), not both", h->line);
        return -1;
    }
    if (e) {
        if (parse_param_value(u, &conditions_table[CONDITIONS_ELEVATION], 1, e->value,
                              &cs->landing_elevation_m, msg, sizeof msg) != 0) {
            doc_fail(d, e->line, "[conditions] 'landing_zone_elevation': %s", msg);
            return -1;
        }
    } else {
        if (!(h = config_require(d, "conditions", "height_above_ground")))
            return -1;
        const chute_param *p = &conditions_table[1];
        if (parse_param_value(u, p, 1, h->value, &cs->height_above_ground_m, msg,
                              sizeof msg) != 0) {
            doc_fail(d, h->line, "[conditions] 'height_above_ground': %s", msg);
            return -1;
        }
    }
    for (size_t i = 0; i < cs->n_altitudes; i++) {
        double landing;
        if (config_landing(cs, cs->release_altitudes_m[i], &landing, msg, sizeof msg) != 0) {
            doc_fail(d, e ? e->line : h->line, "[conditions] '%s': %s",
                     e ? "landing_zone_elevation" : "height_above_ground", msg);
            return -1;
        }
    }
    return 0;
}

static int parse_combine(ini_doc *d, units *u, config_system *cs)
{
    const chute_param *conditions_table = config_host_table("conditions");
    entry *e = doc_get(d, "conditions", "combine");
    char msg[512];
    if (e && parse_param_value(u, &conditions_table[3], 1, e->value, &cs->paired, msg,
                               sizeof msg) != 0) {
        doc_fail(d, e->line, "[conditions] 'combine': %s", msg);
        return -1;
    }
    if (cs->paired && cs->n_altitudes != cs->n_speeds) {
        doc_fail(d, e->line,
                 "[conditions] 'combine': paired needs as many speeds as release altitudes "
                 "(%zu speeds, %zu altitudes)", cs->n_speeds, cs->n_altitudes);
        return -1;
    }
    return 0;
}

int parse_conditions(ini_doc *d, units *u, config_system *cs)
{
    if (parse_list_entry(d, u, "conditions", "release_altitudes", &cs->release_altitudes_m,
                         &cs->n_altitudes) != 0)
        return -1;
    for (size_t i = 0; i < d->n_sections; i++)
        if (strcmp(d->sections[i].name, "conditions") == 0)
            cs->conditions_line = d->sections[i].line;
    if (parse_speeds(d, u, cs) != 0 || parse_landing(d, u, cs) != 0)
        return -1;
    if (reject_unknown_keys(d, "conditions", config_host_table("conditions")) != 0)
        return -1;
    if (parse_combine(d, u, cs) != 0)
        return -1;
    {
        char msg[300];
        if (config_check_duplicate_cases(cs, msg, sizeof msg) != 0) {
            doc_fail(d, cs->conditions_line, "[conditions]: %s", msg);
            return -1;
        }
    }
    {
        entry *e = doc_get(d, "conditions", "path_angle");
        char msg[512];
        if (e && parse_angle(e->value, &cs->system.path_angle_rad, msg, sizeof msg) != 0) {
            doc_fail(d, e->line, "[conditions] 'path_angle': %s", msg);
            return -1;
        }
    }
    return 0;
}

int config_check_duplicate_cases(const config_system *cs, char *err, size_t errlen)
{
    const double ft = 0.3048, kt = 1852.0 / 3600.0;
    if (cs->paired) {
        /* paired: an altitude may come again with another speed */
        for (size_t i = 0; i < cs->n_altitudes && i < cs->n_speeds; i++)
            for (size_t k = 0; k < i; k++)
                if (cs->release_altitudes_m[i] == cs->release_altitudes_m[k] &&
                    (cs->speeds_ms[i] == cs->speeds_ms[k] ||
                     (isnan(cs->speeds_ms[i]) && isnan(cs->speeds_ms[k])))) {
                    snprintf(err, errlen, "pairs %zu and %zu are the same case (%.6g ft at "
                                          "%.6g kt): give each case once",
                             k + 1, i + 1, cs->release_altitudes_m[i] / ft,
                             cs->speeds_ms[i] / kt);
                    return -1;
                }
        return 0;
    }
    for (size_t i = 0; i < cs->n_altitudes; i++)
        for (size_t k = 0; k < i; k++)
            if (cs->release_altitudes_m[i] == cs->release_altitudes_m[k]) {
                snprintf(err, errlen, "release altitudes %zu and %zu are both %.6g ft (%.6g m): "
                                      "each case would be computed twice; give each once",
                         k + 1, i + 1, cs->release_altitudes_m[i] / ft, cs->release_altitudes_m[i]);
                return -1;
            }
    for (size_t i = 0; cs->speeds_given && i < cs->n_speeds; i++)
        for (size_t k = 0; k < i; k++)
            if (cs->speeds_ms[i] == cs->speeds_ms[k]) {
                snprintf(err, errlen, "speeds %zu and %zu are both %.6g kt (%.6g m/s): each "
                                      "case would be computed twice; give each once",
                         k + 1, i + 1, cs->speeds_ms[i] / kt, cs->speeds_ms[i]);
                return -1;
            }
    return 0;
}

int config_check_landing(double release_altitude_m, double height_above_ground_m, char *err,
                         size_t errlen)
{
    if (!(height_above_ground_m > 0.0)) {
        snprintf(err, errlen, "the height of release above the landing zone must be above "
                              "zero (got %g m)", height_above_ground_m);
        return -1;
    }
    double landing = release_altitude_m - height_above_ground_m;
    if (landing < CONFIG_LOWEST_LAND_M) {
        const double ft = 0.3048;
        snprintf(err, errlen, "a release at %.6g ft (%.6g m) MSL, %.6g ft ([conditions] "
                              "height_above_ground) above the landing zone, puts the landing "
                              "zone at %.6g ft (%.6g m), below the lowest land on Earth (%g ft, "
                              "the Dead Sea shore): lower height_above_ground, or release higher",
                 release_altitude_m / ft, release_altitude_m, height_above_ground_m / ft,
                 landing / ft, landing, round(CONFIG_LOWEST_LAND_M / ft));
        return -1;
    }
    return 0;
}

int config_landing(const config_system *cs, double release_altitude_m, double *landing_m,
                   char *err, size_t errlen)
{
    if (isnan(cs->landing_elevation_m)) {
        *landing_m = release_altitude_m - cs->height_above_ground_m;
        return config_check_landing(release_altitude_m, cs->height_above_ground_m, err, errlen);
    }
    const double ft = 0.3048;
    *landing_m = cs->landing_elevation_m;
    if (!(release_altitude_m > cs->landing_elevation_m)) {
        snprintf(err, errlen, "a release at %.6g ft (%.6g m) MSL is not above the landing zone "
                              "at %.6g ft (%.6g m) ([conditions] landing_zone_elevation)",
                 release_altitude_m / ft, release_altitude_m, cs->landing_elevation_m / ft,
                 cs->landing_elevation_m);
        return -1;
    }
    return config_check_landing(release_altitude_m, release_altitude_m - cs->landing_elevation_m,
                                err, errlen);
}

size_t config_case_count(const config_system *cs)
{
    return cs->paired ? cs->n_altitudes : cs->n_altitudes * cs->n_speeds;
}

void config_case_at(const config_system *cs, size_t i, double *release_altitude_m,
                    double *landing_altitude_m, double *v0_ms)
{
    size_t a = cs->paired ? i : i / cs->n_speeds;
    size_t v = cs->paired ? i : i % cs->n_speeds;
    *release_altitude_m = cs->release_altitudes_m[a];
    *landing_altitude_m = isnan(cs->landing_elevation_m)
                              ? cs->release_altitudes_m[a] - cs->height_above_ground_m
                              : cs->landing_elevation_m;
    *v0_ms = cs->speeds_ms[v];
}
