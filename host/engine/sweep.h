/* A sweep's axes (--vary 'section.key=FROM:TO:STEP' or '=V1, V2, ...'): the
 * values of each varied key as the texts a --set would give, so that each
 * variant is read exactly as the file's line would be. */
#ifndef CHUTEPERF_SWEEP_H
#define CHUTEPERF_SWEEP_H

#include "system/config.h"
#include "system/units.h"

#include <stddef.h>

/* The variants of one run: at most this many (the product of the axes). */
#define SWEEP_MAX_VARIANTS 1000000

typedef struct sweep_axis {
    const char *spec;     /* the option's text */
    config_target target; /* the key, in the base system */
    char **texts;         /* "section.key=VALUE", one per value */
    size_t n;
} sweep_axis;

/* Parse one --vary against the base system (for the key's dimension).
 * Returns 0, or -1 with the reason in msg. */
int sweep_axis_parse(sweep_axis *ax, const char *spec, units *u, config_system *base,
                     char *msg, size_t msglen);
void sweep_axis_free(sweep_axis *ax);

/* FROM:TO:STEP (each with its unit; TO included when it lies on the grid)
 * as a list's text, "V1 unit, V2 unit, ...", for --speeds and --altitudes.
 * Returns it (malloc'd), or NULL with the reason in msg. */
char *sweep_range_list(const char *text, chute_dimension dim, units *u, char *msg, size_t msglen);

#endif
