#include "engine/sweep.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char *text_of(const config_target *t, const char *value)
{
    size_t len = strlen(t->section) + strlen(t->key) + strlen(value) + 3;
    char *s = malloc(len);
    if (s)
        snprintf(s, len, "%s.%s=%s", t->section, t->key, value);
    return s;
}

static int push(sweep_axis *ax, const char *value, size_t *cap)
{
    if (ax->n == *cap) {
        size_t more = *cap ? 2 * *cap : 16;
        char **grown = realloc(ax->texts, more * sizeof *grown);
        if (!grown)
            return -1;
        ax->texts = grown;
        *cap = more;
    }
    if (!(ax->texts[ax->n] = text_of(&ax->target, value)))
        return -1;
    ax->n++;
    return 0;
}

/* A number and the unit after it ("200 lb": 200 and "lb"). */
static int split_quantity(const char *s, size_t len, double *v, char *unit, size_t ulen)
{
    char buf[256];
    while (len && (*s == ' ' || *s == '\t'))
        s++, len--;
    while (len && (s[len - 1] == ' ' || s[len - 1] == '\t'))
        len--;
    if (len == 0 || len >= sizeof buf)
        return -1;
    memcpy(buf, s, len);
    buf[len] = '\0';
    char *end;
    errno = 0;
    *v = strtod(buf, &end);
    if (end == buf || errno || !isfinite(*v))
        return -1;
    while (*end == ' ' || *end == '\t')
        end++;
    snprintf(unit, ulen, "%s", end);
    return 0;
}

/* FROM:TO:STEP, each with its unit, into its values, each passed to emit
 * as the text a file's line would give ("250 lb"); p the key's parameter
 * (NULL: a plain quantity of dimension dim).  Returns 0, -1 with the reason
 * in msg, or -2 when emit fails (out of memory). */
static int expand_range(const char *values, const chute_param *p, chute_dimension dim, units *u,
                        int (*emit)(void *ctx, const char *item), void *ctx, char *msg,
                        size_t msglen)
{
    const char *c1 = strchr(values, ':');
    const char *c2 = c1 ? strchr(c1 + 1, ':') : NULL;
    if (!c2 || strchr(c2 + 1, ':')) {
        snprintf(msg, msglen, "a range is FROM:TO:STEP, each with its unit (200 lb:300 lb:50 lb)");
        return -1;
    }
    double v[3];
    char unit[3][128];
    const char *part[3] = {values, c1 + 1, c2 + 1};
    size_t plen[3] = {(size_t)(c1 - values), (size_t)(c2 - c1 - 1), strlen(c2 + 1)};
    static const char *const names[3] = {"FROM", "TO", "STEP"};
    for (int i = 0; i < 3; i++)
        if (split_quantity(part[i], plen[i], &v[i], unit[i], sizeof unit[i]) != 0) {
            snprintf(msg, msglen, "%s '%.*s' is not a number and its unit", names[i],
                     (int)plen[i], part[i]);
            return -1;
        }
    /* In the unit given, where all three share it (200 lb:300 lb:50 lb:
     * 250 lb is read as "250 lb"); else in SI. */
    int same = !strcmp(unit[0], unit[1]) && !strcmp(unit[1], unit[2]);
    const char *unit_out = unit[0];
    if (!same) {
        for (int i = 0; i < 3; i++) {
            char q[400];
            snprintf(q, sizeof q, "%.*s", (int)plen[i], part[i]);
            if ((p && config_param_is_temperature(p))
                    ? config_parse_temperature_difference(q, &v[i], msg, msglen)
                : (p && config_param_is_angle(p))
                    ? config_parse_angle(q, &v[i], msg, msglen)
                : (p && p->kind == CHUTE_PARAM_INT)
                    ? units_parse_count(q, &v[i], msg, msglen)
                    : units_parse_quantity(u, q, dim, &v[i], msg, msglen))
                return -1;
        }
        unit_out = (p && config_param_is_temperature(p)) ? "K"
                   : (p && config_param_is_angle(p))     ? "rad"
                   : dim == CHUTE_DIM_NONE        ? ""
                                                  : units_si_symbol(dim);
    }
    double from = v[0], to = v[1], step = v[2];
    if (!(step != 0.0) || (to - from) * step < 0.0) {
        snprintf(msg, msglen, "STEP must be non-zero and lead from FROM to TO");
        return -1;
    }
    /* TO is included when it lies on the grid (to 1e-9 of a step) */
    double span = (to - from) / step;
    if (span > SWEEP_MAX_VARIANTS) {
        snprintf(msg, msglen, "more than %d values", SWEEP_MAX_VARIANTS);
        return -1;
    }
    size_t n = (size_t)floor(span + 1e-9) + 1;
    for (size_t i = 0; i < n; i++) {
        char item[256];
        double x = from + (double)i * step;
        /* a value that crosses zero by rounding is zero; the last one, TO
         * where it lies on the grid */
        if (i > 0 && fabs(x) < 1e-12 * fabs(step))
            x = 0.0;
        if (i == n - 1 && fabs(x - to) <= 1e-9 * fabs(step))
            x = to;
        snprintf(item, sizeof item, "%.15g%s%s", x, *unit_out ? " " : "", unit_out);
        if (emit(ctx, item) != 0)
            return -2;
    }
    return 0;
}

struct push_ctx {
    sweep_axis *ax;
    size_t *cap;
};

static int push_item(void *ctx, const char *item)
{
    struct push_ctx *pc = ctx;
    return push(pc->ax, item, pc->cap);
}

/* A list's text, growing. */
struct list_ctx {
    char *s;
    size_t len, cap;
};

static int list_item(void *ctx, const char *item)
{
    struct list_ctx *l = ctx;
    size_t n = strlen(item) + 2;
    if (l->len + n + 1 > l->cap) {
        size_t more = (l->cap ? 2 * l->cap : 256) + n;
        char *grown = realloc(l->s, more);
        if (!grown)
            return -1;
        l->s = grown;
        l->cap = more;
    }
    l->len += (size_t)sprintf(l->s + l->len, "%s%s", l->len ? ", " : "", item);
    return 0;
}

char *sweep_range_list(const char *text, chute_dimension dim, units *u, char *msg, size_t msglen)
{
    struct list_ctx l = {NULL, 0, 0};
    int rc = expand_range(text, NULL, dim, u, list_item, &l, msg, msglen);
    if (rc != 0) {
        if (rc == -2)
            snprintf(msg, msglen, "out of memory");
        free(l.s);
        return NULL;
    }
    return l.s;
}

int sweep_axis_parse(sweep_axis *ax, const char *spec, units *u, config_system *base,
                     char *msg, size_t msglen)
{
    memset(ax, 0, sizeof *ax);
    ax->spec = spec;
    const char *eq = strchr(spec, '=');
    if (!eq) {
        snprintf(msg, msglen, "expected section.key=FROM:TO:STEP or section.key='V1, V2, ...'");
        return -1;
    }
    /* the cases' grid is the command line's, not a key to vary */
    static const struct {
        const char *key, *option;
    } grid[] = {{"conditions.speeds", "--speeds"},
                {"conditions.speed", "--speeds"},
                {"conditions.release_altitudes", "--altitudes"},
                {"conditions.release_altitude", "--altitudes"}};
    for (size_t i = 0; i < sizeof grid / sizeof grid[0]; i++)
        if ((size_t)(eq - spec) == strlen(grid[i].key) && !strncmp(spec, grid[i].key, (size_t)(eq - spec))) {
            snprintf(msg, msglen, "the cases' %s are the grid every variant runs, not a key to "
                                  "vary: give them with %s '%.200s' (FROM:TO:STEP as --vary takes "
                                  "it, or a list 'V1, V2, ...')",
                     grid[i].option[2] == 's' ? "speeds" : "release altitudes", grid[i].option,
                     eq[1] ? eq + 1
                     : grid[i].option[2] == 's' ? "100 kt:140 kt:20 kt" : "5000 ft:9000 ft:2000 ft");
            return -1;
        }
    ax->target.whole_list = 1; /* refused below, with the sweep's reason */
    if (config_find_target(base, spec, (size_t)(eq - spec), &ax->target, msg, msglen) != 0)
        return -1;
    const chute_param *p = ax->target.param;
    if (config_simulate_only(ax->target.section, ax->target.key)) {
        snprintf(msg, msglen, "[%s] '%s': only simulate reads it, and sweep runs the closed "
                              "form: its variants would all be the same (simulate --set it "
                              "instead)", ax->target.section, ax->target.key);
        return -1;
    }
    if (ax->target.item >= 0 || p->kind == CHUTE_PARAM_LIST) {
        snprintf(msg, msglen, "[%s] '%s' is a list: a sweep varies a single value, not a list "
                              "or its items (montecarlo's [dispersion] takes %s.%s[i])",
                 ax->target.section, ax->target.key, ax->target.section, ax->target.key);
        return -1;
    }
    const char *values = eq + 1;
    size_t cap = 0;
    const char *c1 = strchr(values, ':');
    if (!c1) {
        /* V1, V2, ...: each as given */
        const char *s = values;
        for (;;) {
            const char *comma = strchr(s, ',');
            size_t len = comma ? (size_t)(comma - s) : strlen(s);
            while (len && (*s == ' ' || *s == '\t'))
                s++, len--;
            while (len && (s[len - 1] == ' ' || s[len - 1] == '\t'))
                len--;
            if (len == 0) {
                snprintf(msg, msglen, "empty value %zu", ax->n + 1);
                goto fail;
            }
            if (ax->n == SWEEP_MAX_VARIANTS) {
                snprintf(msg, msglen, "more than %d values", SWEEP_MAX_VARIANTS);
                goto fail;
            }
            char item[512];
            if (len >= sizeof item) {
                snprintf(msg, msglen, "value %zu is too long", ax->n + 1);
                goto fail;
            }
            memcpy(item, s, len);
            item[len] = '\0';
            if (push(ax, item, &cap) != 0)
                goto oom;
            if (!comma)
                break;
            s = comma + 1;
        }
        return 0;
    }
    struct push_ctx pc = {ax, &cap};
    int rc = expand_range(values, p, p->dim, u, push_item, &pc, msg, msglen);
    if (rc == -2)
        goto oom;
    if (rc != 0)
        goto fail;
    return 0;
oom:
    snprintf(msg, msglen, "out of memory");
fail:
    sweep_axis_free(ax);
    return -1;
}

void sweep_axis_free(sweep_axis *ax)
{
    for (size_t i = 0; i < ax->n; i++)
        free(ax->texts[i]);
    free(ax->texts);
    ax->texts = NULL;
    ax->n = 0;
}
