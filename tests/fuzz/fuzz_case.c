/* Fuzz target (c): a full case run with every parameter drawn anywhere
 * inside its declared range.  The bytes pick a chain (one of the shapes the
 * shipped systems use), then, key by key through the host's and the
 * methods' own parameter tables, each value: a real or int within
 * [min, max] (log-uniform where the range spans decades), an enum choice, a
 * boolean, a list.  The system text is written in SI units and run through
 * the same config, chain and checks as a file, and simulated where every
 * stage takes part.  Properties: no crash, no NaN or infinity in a result,
 * every failure a status with a message. */
#include "fuzz_common.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

typedef struct bytes {
    const uint8_t *p;
    size_t n;
} bytes;

static unsigned take(bytes *b)
{
    if (!b->n)
        return 0;
    b->n--;
    return *b->p++;
}

/* A fraction in [0, 1] from two bytes. */
static double fraction(bytes *b)
{
    unsigned hi = take(b), lo = take(b);
    return (double)(hi << 8 | lo) / 65535.0;
}

static double draw(bytes *b, double lo, double hi)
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

static size_t emit_table(char *out, size_t cap, const char *section, const chute_param *t,
                         bytes *b)
{
    size_t n = (size_t)snprintf(out, cap, "[%s]\n", section);
    for (const chute_param *p = t; p->key && n < cap; p++) {
        /* An optional key is left out one time in four. */
        if (p->need != CHUTE_PARAM_REQUIRED && (take(b) & 3) == 0)
            continue;
        const char *unit = units_si_symbol(p->dim);
        if (p->dim == CHUTE_DIM_NONE)
            unit = "";
        switch (p->kind) {
        case CHUTE_PARAM_REAL:
            n += (size_t)snprintf(out + n, cap - n, "%s = %.17g %s\n", p->key,
                                  draw(b, p->min, p->max), unit);
            break;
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
            break;
        }
    }
    return n < cap ? n : cap;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_setup();
    bytes b = {data, size};
    const char *chain_ids = chains[take(&b) % (sizeof chains / sizeof chains[0])];
    static char text[32768];
    size_t n = (size_t)snprintf(text, sizeof text,
                                "[system]\nname = fuzz\nchain = %s\n[conditions]\n"
                                "release_altitudes = %.17g m\nheight_above_ground = %.17g m\n"
                                "speeds = %.17g m/s\n",
                                chain_ids, draw(&b, -1000, 40000), draw(&b, 0, 2000),
                                draw(&b, 0.1, 2000));
    static const char *const host[] = {"load", "canopy", "lines"};
    for (size_t i = 0; i < 3; i++)
        n += emit_table(text + n, sizeof text - n, host[i], config_host_table(host[i]), &b);
    /* The sections of the chain's methods, from their own tables. */
    char ids[256];
    snprintf(ids, sizeof ids, "%s", chain_ids);
    for (char *save = NULL, *id = strtok_r(ids, ", ", &save); id; id = strtok_r(NULL, ", ", &save)) {
        const chute_plugin *p;
        char err[1024];
        if (loader_find(fuzz_loader, id, &p, err, sizeof err) != 0) {
            fprintf(stderr, "fuzz: %s\n", err);
            abort();
        }
        if (p->params[0].key)
            n += emit_table(text + n, sizeof text - n, id, p->params, &b);
    }
    fuzz_system_text(text, n, 1, 1); /* closed form and simulation */
    return 0;
}
