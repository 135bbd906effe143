/* Warnings as a user reads them (issue 24, item 11): each in the output's
 * units first, the same kind printed a few times and then counted, every one
 * beginning "chuteperf: warning:". */
#ifndef CHUTEPERF_WARN_H
#define CHUTEPERF_WARN_H

#include "engine/warn_tally.h"
#include "system/units.h"

#include <stdio.h>

/* Print a warning for a user: "chuteperf: warning: " + text (which does not
 * carry it) in the units of us, the first WARN_PRINTED_PER_KIND of a kind
 * only; the rest are counted for warn_summary. */
void warn_print(FILE *out, units_system us, const char *text);

/* The warnings warn_print counted and did not print, one line per kind. */
void warn_summary(FILE *out);

#endif
