/* Keys addressed from the command line (--vary, [dispersion]): where a
 * numeric key or a list's item of a loaded system lives. */
#include "system/config_internal.h"

#include "base/suggest.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- Keys addressed from the command line --------------------------------- */

static void trim(const char **s, size_t *len)
{
    while (*len && (**s == ' ' || **s == '\t')) {
        (*s)++;
        (*len)--;
    }
    while (*len && ((*s)[*len - 1] == ' ' || (*s)[*len - 1] == '\t'))
        (*len)--;
}

/* "section.key" or "section.key[i]" (blanks trimmed) into t's section, key
 * and item. */
static int parse_target_text(const char *text, size_t len, config_target *t, char *msg,
                             size_t msglen)
{
    trim(&text, &len);
    const char *dot = memchr(text, '.', len);
    if (!dot || dot == text || dot == text + len - 1) {
        snprintf(msg, msglen, "'%.*s' is not section.key (as in load.weight)", (int)len, text);
        return -1;
    }
    const char *sec = text, *key = dot + 1;
    size_t slen = (size_t)(dot - text), klen = len - slen - 1;
    trim(&sec, &slen);
    trim(&key, &klen);
    const char *br = memchr(key, '[', klen);
    if (br) {
        char *end;
        errno = 0;
        long i = strtol(br + 1, &end, 10);
        if (end == br + 1 || *end != ']' || end != key + klen - 1 || errno || i < 0) {
            snprintf(msg, msglen, "'%.*s': a list item is key[i], i from 0", (int)len, text);
            return -1;
        }
        t->item = i;
        klen = (size_t)(br - key);
        trim(&key, &klen);
    }
    if (slen == 0 || slen >= sizeof t->section || klen == 0 || klen >= sizeof t->key) {
        snprintf(msg, msglen, "'%.*s' is not section.key (as in load.weight)", (int)len, text);
        return -1;
    }
    memcpy(t->section, sec, slen);
    memcpy(t->key, key, klen);
    return 0;
}

/* The table of t's section (a host section's, or a stage's: t->stage and
 * t->minor set) and in *base the struct its fields are in; NULL with the
 * reason. */
static const chute_param *target_table(config_system *cs, config_target *t, void **base,
                                       char *msg, size_t msglen)
{
    const chute_param *table = config_host_table(t->section);
    t->minor = 1;
    if (table) {
        int sys = !strcmp(t->section, "load");
        *base = sys ? (void *)&cs->system : (void *)cs;
    } else {
        for (size_t i = 0; i < cs->n_stages; i++)
            if (strcmp(cs->stages[i].id, t->section) == 0) {
                t->stage = (int)i;
                table = cs->stages[i].plugin->params;
                *base = cs->stages[i].config;
                t->minor = cs->stages[i].plugin->hdr.minor;
            }
    }
    if (!table) {
        const char *best = NULL;
        for (size_t k = 0; k < host_section_count(); k++)
            best = suggest_better(t->section, host_section_name(k), best);
        for (size_t k = 0; k < cs->n_stages; k++)
            best = suggest_better(t->section, cs->stages[k].id, best);
        if (best)
            snprintf(msg, msglen, "unknown section [%s] (did you mean [%s]?)", t->section, best);
        else
            snprintf(msg, msglen, "unknown section [%s]: a host section or a stage of the "
                                  "chain", t->section);
        return NULL;
    }
    return table;
}

/* t's key in its section's table; NULL with the reason (a did-you-mean). */
static const chute_param *target_param(const chute_param *table, const config_target *t,
                                       char *msg, size_t msglen)
{
    const chute_param *p = NULL, *best = NULL;
    const char *best_key = NULL;
    for (const chute_param *q = table; q->key; q++) {
        if (strcmp(q->key, t->key) == 0)
            p = q;
        const char *b = suggest_better(t->key, q->key, best_key);
        if (b != best_key) {
            best_key = b;
            best = q;
        }
    }
    (void)best;
    if (!p) {
        if (best_key)
            snprintf(msg, msglen, "[%s] unknown key '%s' (did you mean '%s'?)", t->section,
                     t->key, best_key);
        else
            snprintf(msg, msglen, "[%s] unknown key '%s' (see 'chuteperf describe %s')",
                     t->section, t->key, t->section);
        return NULL;
    }
    return p;
}

/* A key of [conditions]: the path angle, or the one of height_above_ground
 * and landing_zone_elevation the file gives. */
static int conditions_target(config_system *cs, config_target *t, int list, char *msg,
                             size_t msglen)
{
    /* the host's lists: their items are the grid */
    if (list) {
        snprintf(msg, msglen, "[conditions] '%s' is the grid of cases, not a value to "
                              "vary (a dispersion takes conditions.%s)", t->key,
                 !strcmp(t->key, "speeds") ? "speed" : "release_altitude");
        return -1;
    }
    if (!strcmp(t->key, "path_angle")) {
        t->field = &cs->system.path_angle_rad; /* an angle: deg or rad */
        return 0;
    }
    int elevation = !strcmp(t->key, "landing_zone_elevation");
    if (strcmp(t->key, "height_above_ground") != 0 && !elevation) {
        snprintf(msg, msglen, "[conditions] '%s' is a choice, not a value to vary", t->key);
        return -1;
    }
    /* the one of the two the file gives is the landing zone's */
    if (elevation != !isnan(cs->landing_elevation_m)) {
        snprintf(msg, msglen, "[conditions] '%s': the file gives the landing zone by '%s'",
                 t->key, elevation ? "height_above_ground" : "landing_zone_elevation");
        return -1;
    }
    t->field = elevation ? &cs->landing_elevation_m : &cs->height_above_ground_m;
    return 0;
}

/* The number t's parameter is in base (a list's item, the list itself with
 * whole_list), into t->field. */
static int target_field(config_target *t, void *base, int list, char *msg, size_t msglen)
{
    const chute_param *p = t->param;
    if (t->item >= 0 && !list) {
        snprintf(msg, msglen, "[%s] '%s' is not a list: give it without [i]", t->section, t->key);
        return -1;
    }
    if (list && t->item < 0 && !t->whole_list) {
        snprintf(msg, msglen, "[%s] '%s' is a list: address one item, %s.%s[i]", t->section,
                 t->key, t->section, t->key);
        return -1;
    }
    if (p->kind != CHUTE_PARAM_REAL && p->kind != CHUTE_PARAM_INT &&
        p->kind != CONFIG_PARAM_TEMPERATURE && !list) {
        snprintf(msg, msglen, "[%s] '%s' is not a number", t->section, t->key);
        return -1;
    }
    void *field = (char *)base + p->offset;
    if (list) {
        if (t->minor < 1) {
            chute_list_1_0 *l = field;
            if (t->item >= l->n) {
                snprintf(msg, msglen, "[%s] '%s' has %d items: [%ld] is not one", t->section,
                         t->key, l->n, t->item);
                return -1;
            }
            t->field = &l->v[t->item];
        } else {
            chute_list *l = field;
            if (t->item >= l->n) {
                snprintf(msg, msglen, "[%s] '%s' has %d items: [%ld] is not one", t->section,
                         t->key, l->n, t->item);
                return -1;
            }
            t->field = (double *)l->v + t->item;
        }
    } else {
        t->field = field;
    }
    return 0;
}

int config_find_target(config_system *cs, const char *text, size_t len, config_target *t,
                       char *msg, size_t msglen)
{
    int whole = t->whole_list;
    memset(t, 0, sizeof *t);
    t->whole_list = whole;
    t->stage = -1;
    t->item = -1;
    if (parse_target_text(text, len, t, msg, msglen) != 0)
        return -1;
    void *base = NULL;
    const chute_param *table = target_table(cs, t, &base, msg, msglen);
    if (!table)
        return -1;
    const chute_param *p = target_param(table, t, msg, msglen);
    if (!p)
        return -1;
    t->param = p;
    int list = p->kind == CHUTE_PARAM_LIST;
    /* the day's air is read whole from its keys (config_wind.c): none of
     * them is a field a variant or a sample may change */
    if (!strcmp(t->section, "wind") || (!strcmp(t->section, "conditions") &&
                                        !strcmp(t->key, "heading")) ||
        (!strcmp(t->section, "atmosphere") && !strcmp(t->key, "sounding"))) {
        snprintf(msg, msglen, "[%s] '%s' cannot be varied or dispersed (give each value "
                              "its own file, or --set it)", t->section, t->key);
        return -1;
    }
    if (!strcmp(t->section, "conditions"))
        return conditions_target(cs, t, list, msg, msglen);
    return target_field(t, base, list, msg, msglen);
}

int config_simulate_only(const char *section, const char *key)
{
    static const char *const keys[] = {"lines.material", "lines.hysteresis",
                                       "lines.damping_ratio", "canopy.added_mass_coefficient",
                                       "canopy.projected_diameter_ratio", "canopy.growth_by",
                                       NULL};
    char sk[160];
    snprintf(sk, sizeof sk, "%s.%s", section, key);
    for (int i = 0; keys[i]; i++)
        if (strcmp(sk, keys[i]) == 0)
            return 1;
    return 0;
}
