/* Warnings as data (issue 24, item 11): each "X m (Y ft)" pair put in the
 * output's units first, and a bounded tally of warnings by kind (their text
 * without its numbers), for the command's printer (output/warn.h) and the
 * Monte Carlo run's per-sample warnings. */
#ifndef CHUTEPERF_WARN_TALLY_H
#define CHUTEPERF_WARN_TALLY_H

#include "system/units.h"

#include <stddef.h>
#include <stdint.h>

/* The warnings of a kind printed before the rest are only counted. */
#define WARN_PRINTED_PER_KIND 3
/* The kinds told apart (bounded memory); the rest share one count. */
#define WARN_KINDS 32

typedef struct warn_kind {
    uint64_t hash;  /* of the text without its numbers */
    uint64_t n;     /* how many */
    uint64_t first; /* the order key of the first (a sample's index, say) */
    char text[640]; /* the first (lowest key) */
} warn_kind;

typedef struct warn_tally {
    warn_kind kinds[WARN_KINDS];
    size_t n_kinds;
    uint64_t others; /* of kinds past WARN_KINDS */
} warn_tally;

/* In text, each "X m (Y ft)" pair of a length, speed, force, mass or area
 * in the order of the output's units: "Y ft (X m)" for imperial, and back
 * for SI.  The rest is left as it is. */
void warn_units_first(char *text, size_t len, units_system us);

/* A kind of warning: its text with every number, sign and decimal point
 * left out, so that "case 6500 ft: lost 118 m" and "case 11500 ft: lost
 * 97 m" are one kind. */
uint64_t warn_kind_of(const char *text);

/* Count text (of order key `key`) in t; returns its count so far, 1 for the
 * first of its kind (0: a kind past WARN_KINDS). */
uint64_t warn_tally_add(warn_tally *t, const char *text, uint64_t key);

#endif
