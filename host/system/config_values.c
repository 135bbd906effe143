/* Values: a parameter's value with its unit, its range and its kind (a
 * number, a choice, a list, a flag), angles and temperature differences,
 * comma-separated lists. */
#include "system/config_internal.h"

#include "chuteperf/physics.h"
#include "base/suggest.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- Values ------------------------------------------------------------- */

void format_si(char *buf, size_t len, double v, chute_dimension dim)
{
    if (dim == CHUTE_DIM_NONE)
        snprintf(buf, len, "%g", v);
    else
        snprintf(buf, len, "%g %s", v, units_si_symbol(dim));
}

/* An angle (units_parse_angle), from -90 deg to 90 deg; radians out. */
int parse_angle(const char *value, double *rad, char *msg, size_t msglen)
{
    double r;
    if (units_parse_angle(value, &r, msg, msglen) != 0)
        return -1;
    if (!(fabs(r) <= CHUTE_PI / 2.0 * (1.0 + 1e-15))) {
        snprintf(msg, msglen, "'%s' is outside -90 deg to 90 deg below the horizontal", value);
        return -1;
    }
    *rad = r;
    return 0;
}

/* A temperature difference: a number and K or degC (the same step) or degF
 * (5/9 of it); kelvins out. */
static int parse_temperature_difference(const char *value, double *k, char *msg, size_t msglen)
{
    char *end;
    errno = 0;
    double v = strtod(value, &end);
    if (end == value || errno || !isfinite(v)) {
        snprintf(msg, msglen, "'%s' is not a temperature difference: a number and its unit, "
                              "as in '5 K'", value);
        return -1;
    }
    while (*end == ' ' || *end == '\t')
        end++;
    double factor;
    if (!strcmp(end, "K") || !strcmp(end, "degC") || !strcmp(end, "\xC2\xB0" "C"))
        factor = 1.0;
    else if (!strcmp(end, "degF") || !strcmp(end, "\xC2\xB0" "F"))
        factor = 5.0 / 9.0;
    else {
        snprintf(msg, msglen, "'%s': %s", value,
                 *end ? "a temperature difference's unit is K, degC or degF"
                      : "a temperature difference needs its unit: K, degC or degF (5 K)");
        return -1;
    }
    *k = v * factor;
    return 0;
}

int config_param_is_temperature(const chute_param *p)
{
    return p->kind == CONFIG_PARAM_TEMPERATURE;
}

int config_param_is_angle(const chute_param *p)
{
    return p->kind == CONFIG_PARAM_ANGLE;
}

int config_parse_angle(const char *value, double *rad, char *msg, size_t msglen)
{
    return parse_angle(value, rad, msg, msglen);
}

int config_parse_temperature_difference(const char *value, double *k, char *msg,
                                        size_t msglen)
{
    return parse_temperature_difference(value, k, msg, msglen);
}

/* A set of choices: "all", or a comma-separated list of them, each once. */
static int parse_choices(const chute_param *p, const char *value, unsigned *bits, char *msg,
                         size_t msglen)
{
    int n = 0;
    while (p->choices[n])
        n++;
    if (strcmp(value, "all") == 0) {
        *bits = n == 32 ? 0xFFFFFFFFu : (1u << n) - 1u;
        return 0;
    }

    unsigned set = 0;
    const char *s = value, *it;
    size_t len;
    while (config_next_item(&s, &it, &len)) {
        int k = -1;
        const char *best = NULL;
        char word[72];
        snprintf(word, sizeof word, "%.*s", (int)(len < 64 ? len : 64), it);
        for (int i = 0; i < n && k < 0; i++) {
            if (strlen(p->choices[i]) == len && memcmp(p->choices[i], it, len) == 0)
                k = i;
            best = suggest_better(word, p->choices[i], best);
        }
        best = suggest_better(word, "all", best);
        if (len == 0) {
            snprintf(msg, msglen, "an empty item in '%s'", value);
            return -1;
        }
        if (len == 3 && memcmp(it, "all", 3) == 0) {
            snprintf(msg, msglen, "'all' stands alone: it means every one of them");
            return -1;
        }
        if (k < 0) {
            size_t m = (size_t)snprintf(msg, msglen, "'%s' is not one of:", word);
            for (int i = 0; i < n && m < msglen; i++)
                m += (size_t)snprintf(msg + m, msglen - m, "%s %s", i ? "," : "", p->choices[i]);
            if (m < msglen)
                m += (size_t)snprintf(msg + m, msglen - m, ", or all");
            if (best && m < msglen)
                snprintf(msg + m, msglen - m, " (did you mean '%s'?)", best);
            return -1;
        }
        if (set & (1u << k)) {
            snprintf(msg, msglen, "'%s' is given twice", p->choices[k]);
            return -1;
        }
        set |= 1u << k;
    }
    *bits = set;
    return 0;
}

/* [atmosphere] temperature_offset: a temperature difference in the
 * parameter's range, kelvins out. */
static int parse_temperature_value(const chute_param *p, const char *value, void *field,
                                   char *msg, size_t msglen)
{
    double v = 0;
    if (parse_temperature_difference(value, &v, msg, msglen) != 0)
        return -1;
    if (v < p->min || v > p->max) {
        snprintf(msg, msglen, "'%s' is outside %g K to %g K", value, p->min, p->max);
        return -1;
    }
    *(double *)field = v;
    return 0;
}

/* A REAL (a quantity in the parameter's dimension) or an INT, in range. */
static int parse_number(units *u, const chute_param *p, const char *value, void *field,
                        char *msg, size_t msglen)
{
    char lo[64], hi[64];
    double v = 0;
    /* A count is a plain whole number: no unit, no percentage. */
    if ((p->kind == CHUTE_PARAM_INT
             ? units_parse_count(value, &v, msg, msglen)
             : units_parse_quantity(u, value, p->dim, &v, msg, msglen)) != 0)
        return -1;
    format_si(lo, sizeof lo, p->min, p->dim);
    format_si(hi, sizeof hi, p->max, p->dim);
    if (v < p->min) {
        snprintf(msg, msglen, "'%s' is below the minimum %s", value, lo);
        return -1;
    }
    if (v > p->max) {
        /* a fraction given as a per cent without its '%' (elongation = 32) */
        int plain = p->dim == CHUTE_DIM_NONE && p->kind == CHUTE_PARAM_REAL &&
                    !strchr(value, '%') && p->max <= 2.0 && v <= 100.0 * p->max;
        snprintf(msg, msglen, "'%s' is above the maximum %s%s%s%s", value, hi,
                 plain ? " (a fraction: did you mean '" : "", plain ? value : "",
                 plain ? " %'?)" : "");
        return -1;
    }
    if (p->kind == CHUTE_PARAM_INT)
        *(int *)field = (int)v;
    else
        *(double *)field = v;
    return 0;
}

static int parse_enum(const chute_param *p, const char *value, void *field, char *msg,
                      size_t msglen)
{
    const char *best = NULL;
    for (int i = 0; p->choices[i]; i++) {
        if (strcmp(p->choices[i], value) == 0) {
            *(int *)field = i;
            return 0;
        }
        best = suggest_better(value, p->choices[i], best);
    }
    size_t n = (size_t)snprintf(msg, msglen, "'%s' is not one of:", value);
    for (int i = 0; p->choices[i] && n < msglen; i++)
        n += (size_t)snprintf(msg + n, msglen - n, "%s %s", i ? "," : "", p->choices[i]);
    if (best && n < msglen)
        snprintf(msg + n, msglen - n, " (did you mean '%s'?)", best);
    return -1;
}

static int parse_list_value(units *u, const chute_param *p, int minor, const char *value,
                            void *field, char *msg, size_t msglen)
{
    if (minor == 0) { /* ABI 1.0's list, in place */
        chute_list_1_0 *l = field;
        int n = config_parse_list(u, value, p->dim, p->min, p->max, l->v,
                                  CHUTE_LIST_MAX_1_0, msg, msglen);
        if (n < 0)
            return -1;
        l->n = n;
        return 0;
    }
    double *values = NULL;
    long n = config_parse_list_alloc(u, value, p->dim, p->min, p->max, CONFIG_MAX_ITEMS,
                                     &values, msg, msglen);
    if (n < 0)
        return -1;
    chute_list *l = field;
    l->n = (int)n;
    l->v = values;
    return 0;
}

static int parse_bool(const char *value, void *field, char *msg, size_t msglen)
{
    static const char *const yes[] = {"yes", "true", "on", "1"};
    static const char *const no[] = {"no", "false", "off", "0"};
    for (size_t i = 0; i < 4; i++) {
        if (strcmp(value, yes[i]) == 0) {
            *(int *)field = 1;
            return 0;
        }
        if (strcmp(value, no[i]) == 0) {
            *(int *)field = 0;
            return 0;
        }
    }
    snprintf(msg, msglen, "'%s' is not a boolean: expected yes or no", value);
    return -1;
}

/* Convert one value of a parameter and check its range.  msg gets the reason
 * (without position) on failure. */
int parse_param_value(units *u, const chute_param *p, int minor, const char *value,
                      void *field, char *msg, size_t msglen)
{
    if (*value == '\0') {
        snprintf(msg, msglen, "no value given");
        return -1;
    }
    if (p->kind == CONFIG_PARAM_TEMPERATURE)
        return parse_temperature_value(p, value, field, msg, msglen);
    switch (p->kind) {
    case CHUTE_PARAM_REAL:
    case CHUTE_PARAM_INT:
        return parse_number(u, p, value, field, msg, msglen);
    case CHUTE_PARAM_ENUM:
        return parse_enum(p, value, field, msg, msglen);
    case CHUTE_PARAM_LIST:
        return parse_list_value(u, p, minor, value, field, msg, msglen);
    case CHUTE_PARAM_BOOL:
        return parse_bool(value, field, msg, msglen);
    case CHUTE_PARAM_CHOICES:
        return parse_choices(p, value, (unsigned *)field, msg, msglen);
    default:
        snprintf(msg, msglen, "parameter has an unknown kind %d", (int)p->kind);
        return -1;
    }
}

int config_parse_param(units *u, const chute_param *p, int minor, const char *value,
                       void *field, char *msg, size_t msglen)
{
    return parse_param_value(u, p, minor, value, field, msg, msglen);
}

void set_default(const chute_param *p, void *field)
{
    if (p->kind == CHUTE_PARAM_LIST)
        ((chute_list *)field)->n = 0; /* n leads both layouts; v is NULL */
    else if (p->kind == CHUTE_PARAM_REAL || p->kind == CONFIG_PARAM_TEMPERATURE)
        *(double *)field = p->need == CHUTE_PARAM_OPTIONAL ? NAN : p->default_value;
    else if (p->kind == CHUTE_PARAM_CHOICES)
        *(unsigned *)field = (unsigned)p->default_value;
    else
        *(int *)field = (int)p->default_value;
}

/* The next item of a comma-separated value, blanks trimmed: *item and *len
 * (0 for an empty item); *s moves past its comma.  Returns 0 after the last
 * item. */
int config_next_item(const char **s, const char **item, size_t *len)
{
    if (!*s)
        return 0;
    const char *p = *s;
    const char *comma = strchr(p, ',');
    size_t n = comma ? (size_t)(comma - p) : strlen(p);
    while (n && (*p == ' ' || *p == '\t')) {
        p++;
        n--;
    }
    while (n && (p[n - 1] == ' ' || p[n - 1] == '\t'))
        n--;
    *item = p;
    *len = n;
    *s = comma ? comma + 1 : NULL;
    return 1;
}

/* The items of a list into fixed[0..cap-1], or (grow not NULL) into a new
 * array *grow of at most cap items.  Returns the count, or -1 with err. */
static long list_items(units *u, const char *text, chute_dimension dim, double min, double max,
                       double *fixed, size_t cap, double **grow, char *err, size_t errlen)
{
    size_t n = 0, room = 0;
    double *out = fixed;
    const char *s = text;
    char lo[64], hi[64];
    format_si(lo, sizeof lo, min, dim);
    format_si(hi, sizeof hi, max, dim);
    const char *it;
    size_t len;
    if (grow)
        *grow = NULL;
    while (config_next_item(&s, &it, &len)) {
        char item[256];
        if (len == 0) {
            snprintf(err, errlen, "empty item %zu in the list '%.60s%s'", n + 1, text,
                     strlen(text) > 60 ? "..." : "");
            goto fail;
        }
        if (len >= sizeof item) {
            snprintf(err, errlen, "item %zu of the list is too long", n + 1);
            goto fail;
        }
        if (n == cap) {
            snprintf(err, errlen, "the list has more than %zu items", cap);
            goto fail;
        }
        if (grow && n == room) {
            room = room ? 2 * room : 16;
            double *bigger = realloc(out, room * sizeof *bigger);
            if (!bigger) {
                snprintf(err, errlen, "out of memory for the list");
                goto fail;
            }
            out = *grow = bigger;
        }
        memcpy(item, it, len);
        item[len] = '\0';
        double v;
        if (units_parse_quantity(u, item, dim, &v, err, errlen) != 0)
            goto fail;
        if (v < min) {
            snprintf(err, errlen, "'%s' is below the minimum %s", item, lo);
            goto fail;
        }
        if (v > max) {
            snprintf(err, errlen, "'%s' is above the maximum %s", item, hi);
            goto fail;
        }
        out[n++] = v;
    }
    return (long)n;
fail:
    if (grow) {
        free(*grow);
        *grow = NULL;
    }
    return -1;
}

int config_parse_list(units *u, const char *text, chute_dimension dim, double min,
                      double max, double *out, size_t cap, char *err, size_t errlen)
{
    return (int)list_items(u, text, dim, min, max, out, cap, NULL, err, errlen);
}

long config_parse_list_alloc(units *u, const char *text, chute_dimension dim, double min,
                             double max, size_t max_items, double **out, char *err,
                             size_t errlen)
{
    return list_items(u, text, dim, min, max, NULL, max_items, out, err, errlen);
}
