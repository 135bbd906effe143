#include "engine/warn_tally.h"

#include <ctype.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const si_units[] = {"m", "m/s", "N", "kg", "m^2", NULL};
static const char *const imperial_units[] = {"ft", "ft/s", "lbf", "lb", "ft^2", "kt", NULL};

static int in(const char *const *set, const char *u, size_t n)
{
    for (; *set; set++)
        if (strlen(*set) == n && !strncmp(*set, u, n))
            return 1;
    return 0;
}

/* A number at s (no sign of its own after a letter: "R_m" is no number).
 * Returns its end, or NULL. */
static const char *number_at(const char *start, const char *s)
{
    if (s > start && (isalnum((unsigned char)s[-1]) || s[-1] == '.' || s[-1] == '_'))
        return NULL;
    const char *p = s;
    if (*p == '-')
        p++;
    if (!isdigit((unsigned char)*p))
        return NULL;
    char *end;
    (void)strtod(s, &end);
    return end > p ? end : NULL;
}

/* A unit token at s ("ft/s", "m^2"); its length. */
static size_t unit_at(const char *s)
{
    size_t n = 0;
    while (isalnum((unsigned char)s[n]) || s[n] == '/' || s[n] == '^')
        n++;
    return n;
}

void warn_units_first(char *text, size_t len, units_system us)
{
    const char *const *want = us == UNITS_SI ? si_units : imperial_units;
    const char *const *other = us == UNITS_SI ? imperial_units : si_units;
    char out[2048];
    size_t o = 0;
    const char *s = text;
    while (*s && o + 1 < sizeof out) {
        const char *e1 = number_at(text, s);
        if (e1 && *e1 == ' ') {
            const char *u1 = e1 + 1;
            size_t n1 = unit_at(u1);
            const char *p = u1 + n1;
            if (n1 && in(other, u1, n1) && p[0] == ' ' && p[1] == '(') {
                const char *v2 = p + 2, *e2 = number_at(text, v2);
                if (e2 && *e2 == ' ') {
                    const char *u2 = e2 + 1;
                    size_t n2 = unit_at(u2);
                    if (n2 && in(want, u2, n2) && u2[n2] == ')') {
                        int w = snprintf(out + o, sizeof out - o, "%.*s %.*s (%.*s %.*s)",
                                         (int)(e2 - v2), v2, (int)n2, u2, (int)(e1 - s), s,
                                         (int)n1, u1);
                        if (w < 0 || (size_t)w >= sizeof out - o)
                            break;
                        o += (size_t)w;
                        s = u2 + n2 + 1;
                        continue;
                    }
                }
            }
        }
        out[o++] = *s++;
    }
    if (*s) /* did not fit: the text as it was */
        return;
    out[o] = '\0';
    snprintf(text, len, "%s", out);
}

uint64_t warn_kind_of(const char *text)
{
    uint64_t h = 1469598103934665603ull;
    for (const unsigned char *c = (const unsigned char *)text; *c; c++) {
        if (isdigit(*c) || *c == '.' || *c == '-' || *c == '+')
            continue;
        h = (h ^ *c) * 1099511628211ull;
    }
    return h;
}

uint64_t warn_tally_add(warn_tally *t, const char *text, uint64_t key)
{
    uint64_t h = warn_kind_of(text);
    for (size_t i = 0; i < t->n_kinds; i++) {
        warn_kind *k = &t->kinds[i];
        if (k->hash != h)
            continue;
        if (key < k->first) {
            k->first = key;
            snprintf(k->text, sizeof k->text, "%s", text);
        }
        return ++k->n;
    }
    if (t->n_kinds == WARN_KINDS) {
        t->others++;
        return 0;
    }
    warn_kind *k = &t->kinds[t->n_kinds++];
    k->hash = h;
    k->n = 1;
    k->first = key;
    snprintf(k->text, sizeof k->text, "%s", text);
    return 1;
}
