#include "system/dispersion.h"

#include <Random123/philox.h>
#include <gsl/gsl_cdf.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const struct {
    const char *name;
    dispersion_kind kind;
    int n_args;
    const char *args;
} kinds[] = {
    {"normal", DIST_NORMAL, 2, "mean, standard deviation"},
    {"uniform", DIST_UNIFORM, 2, "min, max"},
    {"truncnormal", DIST_TRUNCNORMAL, 4, "mean, standard deviation, min, max"},
    {"lognormal", DIST_LOGNORMAL, 2, "median, standard deviation of the natural log"},
    {"triangular", DIST_TRIANGULAR, 3, "min, mode, max"},
};
#define N_KINDS (sizeof kinds / sizeof kinds[0])

/* A value of the item's parameter: its unit and dimension. */
static int parse_arg(units *u, const dispersion_item *it, const char *text, int plain, double *v,
                     char *msg, size_t msglen)
{
    if (plain)
        return units_parse_quantity(u, text, CHUTE_DIM_NONE, v, msg, msglen);
    if (it->temperature)
        return config_parse_temperature_difference(text, v, msg, msglen);
    if (it->is_int)
        return units_parse_count(text, v, msg, msglen);
    return units_parse_quantity(u, text, it->dim, v, msg, msglen);
}

static void fmt_si(char *buf, size_t len, const dispersion_item *it, double v)
{
    const char *unit = it->temperature ? "K" : it->dim == CHUTE_DIM_NONE ? "" : units_si_symbol(it->dim);
    snprintf(buf, len, "%g%s%s", v, *unit ? " " : "", unit);
}

/* The kind a distribution's text names (an index of kinds[]), and its
 * arguments' parentheses.  Returns the kind, or -1 with msg. */
static int distribution_kind(const char *value, const char **open_out, const char **close_out,
                             char *msg, size_t msglen)
{
    const char *open = strchr(value, '(');
    size_t nlen = open ? (size_t)(open - value) : strlen(value);
    while (nlen && (value[nlen - 1] == ' ' || value[nlen - 1] == '\t'))
        nlen--;
    int k = -1;
    for (size_t i = 0; i < N_KINDS; i++)
        if (strlen(kinds[i].name) == nlen && !memcmp(kinds[i].name, value, nlen))
            k = (int)i;
    if (k < 0 || !open) {
        snprintf(msg, msglen, "'%s' is not a distribution: normal(mean, sd), uniform(min, max), "
                              "truncnormal(mean, sd, min, max), lognormal(median, sd of ln) or "
                              "triangular(min, mode, max)", value);
        return -1;
    }
    const char *close = strrchr(open, ')');
    const char *after = close ? close + 1 : NULL;
    while (after && (*after == ' ' || *after == '\t'))
        after++;
    if (!close || *after) {
        snprintf(msg, msglen, "'%s': the arguments end with ')'", value);
        return -1;
    }
    *open_out = open;
    *close_out = close;
    return k;
}

/* the file's unit, for the messages about a draw (the value's
 * text after its number: "250 lb" gives lb) */
static void first_arg_unit(units *u, dispersion_item *it, const char *arg)
{
    char *num_end;
    (void)strtod(arg, &num_end);
    while (*num_end == ' ' || *num_end == '\t')
        num_end++;
    double one;
    char one_text[64], ignored[200];
    it->unit[0] = '\0';
    it->unit_si = NAN;
    if (!it->temperature && !it->is_int && it->dim != CHUTE_DIM_NONE && *num_end &&
        strlen(num_end) < sizeof it->unit) {
        snprintf(one_text, sizeof one_text, "1 %s", num_end);
        if (units_parse_quantity(u, one_text, it->dim, &one, ignored, sizeof ignored) == 0 &&
            one > 0.0) {
            snprintf(it->unit, sizeof it->unit, "%s", num_end);
            it->unit_si = one;
        }
    }
}

/* The arguments between open and close into v[]: their count (99: more
 * than kinds[k] takes, or one too long), or -1 with msg. */
static int parse_args(units *u, dispersion_item *it, int k, const char *open,
                      const char *close, double v[4], char *msg, size_t msglen)
{
    int n = 0;
    const char *s = open + 1;
    for (;;) {
        const char *comma = memchr(s, ',', (size_t)(close - s));
        const char *end = comma ? comma : close;
        char arg[256];
        size_t len = (size_t)(end - s);
        while (len && (*s == ' ' || *s == '\t'))
            s++, len--;
        while (len && (s[len - 1] == ' ' || s[len - 1] == '\t'))
            len--;
        if (n == kinds[k].n_args || len >= sizeof arg) {
            n = 99;
            break;
        }
        memcpy(arg, s, len);
        arg[len] = '\0';
        char why[400];
        int plain = it->kind == DIST_LOGNORMAL && n == 1;
        if (n == 0)
            first_arg_unit(u, it, arg);
        if (len == 0 || parse_arg(u, it, arg, plain, &v[n], why, sizeof why) != 0) {
            if (len == 0)
                snprintf(why, sizeof why, "empty");
            snprintf(msg, msglen, "%s argument %d (%s): %s", kinds[k].name, n + 1,
                     kinds[k].args, why);
            return -1;
        }
        n++;
        if (!comma)
            break;
        s = comma + 1;
    }
    return n;
}

/* Each distribution's own conditions, and the support of a bounded one
 * within the parameter's range (a draw outside it would be an error). */
static int check_distribution(dispersion_item *it, char *msg, size_t msglen)
{
    double lo = NAN, hi = NAN;
    switch (it->kind) {
    case DIST_NORMAL:
        if (!(it->b >= 0)) {
            snprintf(msg, msglen, "normal: the standard deviation is negative");
            return -1;
        }
        break;
    case DIST_LOGNORMAL:
        if (!(it->a > 0) || !(it->b >= 0)) {
            snprintf(msg, msglen, "lognormal: the median must be above zero and the standard "
                                  "deviation of its logarithm not negative");
            return -1;
        }
        break;
    case DIST_UNIFORM:
        lo = it->a;
        hi = it->b;
        if (!(lo <= hi)) {
            snprintf(msg, msglen, "uniform: min is above max");
            return -1;
        }
        break;
    case DIST_TRUNCNORMAL:
        lo = it->c;
        hi = it->d;
        if (!(it->b >= 0) || !(lo <= hi) || !(it->a >= lo && it->a <= hi)) {
            snprintf(msg, msglen, "truncnormal: needs sd >= 0 and min <= mean <= max");
            return -1;
        }
        break;
    case DIST_TRIANGULAR:
        lo = it->a;
        hi = it->c;
        if (!(it->a <= it->b && it->b <= it->c)) {
            snprintf(msg, msglen, "triangular: needs min <= mode <= max");
            return -1;
        }
        break;
    }
    if (it->kind == DIST_TRUNCNORMAL && it->b > 0) {
        it->pa = gsl_cdf_ugaussian_P((it->c - it->a) / it->b);
        it->pb = gsl_cdf_ugaussian_P((it->d - it->a) / it->b);
    }
    if (!isnan(lo) && (lo < it->lo || hi > it->hi)) {
        char a[64], b[64], c[64], d[64];
        fmt_si(a, sizeof a, it, lo);
        fmt_si(b, sizeof b, it, hi);
        fmt_si(c, sizeof c, it, it->lo);
        fmt_si(d, sizeof d, it, it->hi);
        snprintf(msg, msglen, "its values %s to %s reach outside the parameter's range, %s to %s",
                 a, b, c, d);
        return -1;
    }
    return 0;
}

/* The distribution's text into the item.  Returns 0, or -1 with msg. */
static int parse_distribution(units *u, dispersion_item *it, const char *value, char *msg,
                              size_t msglen)
{
    snprintf(it->text, sizeof it->text, "%s", value);
    const char *open, *close;
    int k = distribution_kind(value, &open, &close, msg, msglen);
    if (k < 0)
        return -1;
    it->kind = kinds[k].kind;
    double v[4];
    int n = parse_args(u, it, k, open, close, v, msg, msglen);
    if (n < 0)
        return -1;
    if (n != kinds[k].n_args) {
        snprintf(msg, msglen, "%s takes %d arguments (%s)", kinds[k].name, kinds[k].n_args,
                 kinds[k].args);
        return -1;
    }
    it->a = v[0];
    it->b = v[1];
    it->c = n > 2 ? v[2] : 0.0;
    it->d = n > 3 ? v[3] : 0.0;
    return check_distribution(it, msg, msglen);
}

int dispersion_field(const dispersion_item *it, config_system *cs, void **field, char *msg,
                     size_t msglen)
{
    *field = NULL;
    if (it->what != DISPERSE_FIELD)
        return 0;
    config_target t = {0};
    if (config_find_target(cs, it->name, strlen(it->name), &t, msg, msglen) != 0)
        return -1;
    *field = t.field;
    return 0;
}

int dispersion_parse(config_system *cs, units *u, dispersion *d, char *err, size_t errlen)
{
    memset(d, 0, sizeof *d);
    if (cs->n_dispersion == 0)
        return 0;
    d->items = calloc(cs->n_dispersion, sizeof *d->items);
    if (!d->items) {
        snprintf(err, errlen, "%s: out of memory", cs->path);
        return -1;
    }
    const chute_param *cond = config_host_table("conditions");
    for (size_t i = 0; i < cs->n_dispersion; i++) {
        const config_entry *e = &cs->dispersion[i];
        dispersion_item *it = &d->items[d->n];
        char msg[1200], where[4400];
        snprintf(it->name, sizeof it->name, "%s", e->key);
        it->line = e->line;
        it->stream = (uint32_t)i;
        config_where(cs, e->line, where, sizeof where);
        if (!strcmp(e->key, "conditions.release_altitude") || !strcmp(e->key, "conditions.speed")) {
            int alt = e->key[11] == 'r';
            const chute_param *p = &cond[alt ? 0 : 2];
            it->what = alt ? DISPERSE_RELEASE_ALTITUDE : DISPERSE_SPEED;
            it->dim = p->dim;
            it->lo = p->min;
            it->hi = p->max;
            if (alt ? d->release_altitude : d->speed) {
                snprintf(err, errlen, "%s: [dispersion] '%s' is given twice", where, e->key);
                return -1;
            }
            if (alt)
                d->release_altitude = 1;
            else
                d->speed = 1;
        } else {
            config_target t = {0};
            if (config_find_target(cs, e->key, strlen(e->key), &t, msg, sizeof msg) != 0) {
                snprintf(err, errlen, "%s: [dispersion] '%s': %s", where, e->key, msg);
                return -1;
            }
            if (config_simulate_only(t.section, t.key)) {
                snprintf(err, errlen, "%s: [dispersion] '%s': only simulate reads it, and "
                                      "montecarlo's samples are the closed form's: a dispersion "
                                      "of it would vary nothing", where, e->key);
                return -1;
            }
            if (config_param_is_angle(t.param)) {
                snprintf(err, errlen, "%s: [dispersion] '%s': an angle is not a dispersion's "
                                      "parameter (vary it with sweep --vary)", where, e->key);
                return -1;
            }
            for (size_t k = 0; k < d->n; k++)
                if (d->items[k].what == DISPERSE_FIELD) {
                    void *f;
                    if (dispersion_field(&d->items[k], cs, &f, msg, sizeof msg) == 0 &&
                        f == t.field) {
                        snprintf(err, errlen, "%s: [dispersion] '%s': the same value as '%s'",
                                 where, e->key, d->items[k].name);
                        return -1;
                    }
                }
            it->what = DISPERSE_FIELD;
            it->dim = t.param->dim;
            it->lo = t.param->min;
            it->hi = t.param->max;
            it->is_int = t.param->kind == CHUTE_PARAM_INT;
            it->temperature = !strcmp(t.section, "atmosphere");
        }
        if (parse_distribution(u, it, e->value, msg, sizeof msg) != 0) {
            snprintf(err, errlen, "%s: [dispersion] '%s': %s", where, e->key, msg);
            return -1;
        }
        d->n++;
    }
    return 0;
}

void dispersion_free(dispersion *d)
{
    free(d->items);
    memset(d, 0, sizeof *d);
}

/* Two uniform numbers in (0, 1), 53 bits each, from the stream of (seed,
 * sample, parameter). */
static void uniforms(uint64_t seed, uint64_t sample, uint32_t stream, double *u1, double *u2)
{
    philox4x32_ctr_t ctr = {{(uint32_t)sample, (uint32_t)(sample >> 32), stream, 0x63687574u}};
    philox4x32_key_t key = {{(uint32_t)seed, (uint32_t)(seed >> 32)}};
    philox4x32_ctr_t r = philox4x32(ctr, key);
    uint64_t x = ((uint64_t)r.v[0] << 32 | r.v[1]) >> 11;
    uint64_t y = ((uint64_t)r.v[2] << 32 | r.v[3]) >> 11;
    *u1 = ((double)x + 0.5) * 0x1p-53;
    *u2 = ((double)y + 0.5) * 0x1p-53;
}

double dispersion_draw(const dispersion_item *it, uint64_t seed, uint64_t sample)
{
    double u1, u2;
    uniforms(seed, sample, it->stream, &u1, &u2);
    double v;
    switch (it->kind) {
    case DIST_NORMAL:
    case DIST_LOGNORMAL: {
        /* Box-Muller, one of its pair */
        double z = sqrt(-2.0 * log(u1)) * cos(2.0 * M_PI * u2);
        v = it->kind == DIST_NORMAL ? it->a + it->b * z : it->a * exp(it->b * z);
        break;
    }
    case DIST_UNIFORM:
        v = it->a + (it->b - it->a) * u1;
        break;
    case DIST_TRUNCNORMAL: {
        if (it->b == 0.0) {
            v = it->a;
            break;
        }
        /* the inverse of the normal's distribution function over [min, max] */
        v = it->a + it->b * gsl_cdf_ugaussian_Pinv(it->pa + (it->pb - it->pa) * u1);
        v = v < it->c ? it->c : v > it->d ? it->d : v;
        break;
    }
    case DIST_TRIANGULAR: {
        double lo = it->a, mode = it->b, hi = it->c;
        if (hi == lo) {
            v = lo;
            break;
        }
        double f = (mode - lo) / (hi - lo);
        v = u1 < f ? lo + sqrt(u1 * (hi - lo) * (mode - lo))
                   : hi - sqrt((1.0 - u1) * (hi - lo) * (hi - mode));
        break;
    }
    default:
        v = NAN;
    }
    if (it->is_int)
        v = nearbyint(v);
    return v;
}
