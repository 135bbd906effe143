/* A random legal system from a stream of bytes: the bytes pick a chain (one
 * of the shapes the shipped systems use), then, key by key through the
 * host's and the methods' own parameter tables, each value: a real or int
 * within [min, max] (log-uniform where the range spans decades), an enum
 * choice, a boolean, a list.  The text is in SI units.  Shared by the fuzz
 * target fuzz_case and the property test test_sim_budget. */
#ifndef CHUTEPERF_RANDOM_SYSTEM_H
#define CHUTEPERF_RANDOM_SYSTEM_H

#include "system/config.h"
#include "plugins/loader.h"
#include "system/units.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct bytes {
    const uint8_t *p;
    size_t n;
} bytes;

static inline unsigned take(bytes *b)
{
    if (!b->n)
        return 0;
    b->n--;
    return *b->p++;
}

/* A fraction in [0, 1] from two bytes. */
static inline double fraction(bytes *b)
{
    unsigned hi = take(b), lo = take(b);
    return (double)(hi << 8 | lo) / 65535.0;
}

static inline double draw(bytes *b, double lo, double hi)
{
    double f = fraction(b);
    if (lo > 0 && hi / lo > 100)
        return lo * pow(hi / lo, f); /* log-uniform across decades */
    return lo + f * (hi - lo);
}

static const char *const chains[] = {
    "static_line, inflation, descent",
    "static_line, line_deployment, inflation, descent",
    "pilot_chute, line_deployment, inflation, descent",
    "free_fall, pilot_chute, line_deployment, inflation, descent",
    "static_line, pilot_chute, line_deployment, inflation, descent",
    "extraction, line_deployment, inflation, descent",
    "extraction, line_deployment, reefed, descent",
    "extraction, line_deployment, inflation",
    "static_line, staged_reefing, descent",
    "extraction, line_deployment, staged_reefing, descent",
};

/* legal: keep to the rules across keys that the tables do not hold (one of
 * damping_ratio and hysteresis; no fill constant where the type's law has
 * none, mostly; the canopy no heavier than the parachute), so that most
 * systems drawn are accepted. */
static inline size_t emit_table(char *out, size_t cap, const char *section, const chute_param *t,
                         bytes *b, int legal)
{
    size_t n = (size_t)snprintf(out, cap, "[%s]\n", section);
    int damping = 0;
    double canopy_weight = 0.0;
    for (const chute_param *p = t; p->key && n < cap; p++) {
        /* An optional key is left out one time in four. */
        if (p->need != CHUTE_PARAM_REQUIRED && (take(b) & 3) == 0)
            continue;
        int is_damping = !strcmp(p->key, "hysteresis") || !strcmp(p->key, "damping_ratio");
        if (legal && ((is_damping && damping) ||
                      (!strcmp(p->key, "fill_constant") && (take(b) & 7) != 0)))
            continue;
        damping |= is_damping;
        if (legal && p->kind == CHUTE_PARAM_REAL && !strcmp(p->key, "parachute_weight") &&
            canopy_weight > 0.0) {
            /* the complete parachute no lighter than its canopy */
            double lo = canopy_weight > p->min ? canopy_weight : p->min;
            n += (size_t)snprintf(out + n, cap - n, "%s = %.17g %s\n", p->key,
                                  draw(b, lo, p->max > lo ? p->max : lo), units_si_symbol(p->dim));
            continue;
        }
        const char *unit = units_si_symbol(p->dim);
        if (p->dim == CHUTE_DIM_NONE)
            unit = "";
        switch (p->kind) {
        case CHUTE_PARAM_REAL: {
            double v = draw(b, p->min, p->max);
            if (!strcmp(p->key, "canopy_weight"))
                canopy_weight = v;
            n += (size_t)snprintf(out + n, cap - n, "%s = %.17g %s\n", p->key, v, unit);
            break;
        }
        case CHUTE_PARAM_INT:
            n += (size_t)snprintf(out + n, cap - n, "%s = %.0f\n", p->key,
                                  floor(draw(b, p->min, p->max)));
            break;
        case CHUTE_PARAM_ENUM: {
            int k = 0;
            while (p->choices[k])
                k++;
            n += (size_t)snprintf(out + n, cap - n, "%s = %s\n", p->key,
                                  p->choices[take(b) % (unsigned)k]);
            break;
        }
        case CHUTE_PARAM_BOOL:
            n += (size_t)snprintf(out + n, cap - n, "%s = %s\n", p->key, take(b) & 1 ? "yes" : "no");
            break;
        case CHUTE_PARAM_LIST: {
            int k = 2 + (int)(take(b) % 4);
            n += (size_t)snprintf(out + n, cap - n, "%s = ", p->key);
            double x = p->min;
            for (int i = 0; i < k && n < cap; i++) {
                /* rising values, as the curves want, most of the time */
                x = (take(b) & 7) ? x + fraction(b) * (p->max - x) : draw(b, p->min, p->max);
                if (i == 0)
                    x = p->min;
                if (i == k - 1)
                    x = p->max;
                n += (size_t)snprintf(out + n, cap - n, "%s%.17g %s", i ? ", " : "", x, unit);
            }
            n += (size_t)snprintf(out + n, cap - n, "\n");
            break;
        }
        default:
            /* a kind of the host's own with choices (the canopy type) */
            if (p->choices) {
                int k = 0;
                while (p->choices[k])
                    k++;
                if (k)
                    n += (size_t)snprintf(out + n, cap - n, "%s = %s\n", p->key,
                                          p->choices[take(b) % (unsigned)k]);
            }
            break;
        }
    }
    return n < cap ? n : cap;
}

/* The system text from b into text (cap bytes), its chain's plugins found
 * in ld.  Returns its length, 0 where a plugin is missing. */
static inline size_t random_system(char *text, size_t cap, bytes *bp, loader *ld, int legal)
{
    bytes b = *bp;
    const char *chain_ids = chains[take(&b) % (sizeof chains / sizeof chains[0])];
    size_t n = (size_t)snprintf(text, cap,
                                "[system]\nname = fuzz\nchain = %s\n[conditions]\n"
                                "release_altitudes = %.17g m\nheight_above_ground = %.17g m\n"
                                "speeds = %.17g m/s\n",
                                chain_ids, draw(&b, legal ? 0 : -1000, 40000), draw(&b, 0, 2000),
                                draw(&b, 0.1, 2000));
    static const char *const host[] = {"load", "canopy", "lines"};
    for (size_t i = 0; i < 3; i++)
        n += emit_table(text + n, cap - n, host[i], config_host_table(host[i]), &b, legal);
    /* The sections of the chain's methods, from their own tables. */
    char ids[256];
    snprintf(ids, sizeof ids, "%s", chain_ids);
    for (char *save = NULL, *id = strtok_r(ids, ", ", &save); id; id = strtok_r(NULL, ", ", &save)) {
        const chute_plugin *p;
        char err[1024];
        if (loader_find(ld, id, &p, err, sizeof err) != 0) {
            fprintf(stderr, "random_system: %s\n", err);
            return 0;
        }
        if (p->params[0].key)
            n += emit_table(text + n, cap - n, id, p->params, &b, legal);
    }
    *bp = b;
    return n;
}

#endif
