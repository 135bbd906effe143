/* The simulation's time history as CSV (simulate --history, and the rows a
 * chart of a simulated case draws): the header in the output's units, then
 * each row the simulation hands over (engine/simulate.h's sim_history_fn). */
#ifndef CHUTEPERF_SIM_HISTORY_H
#define CHUTEPERF_SIM_HISTORY_H

#include "engine/simulate.h"
#include "system/units.h"

#include <stdio.h>

typedef struct sim_history_csv {
    FILE *f;
    units_system us;
} sim_history_csv;

/* The history's header line (its units'). */
void sim_history_header(FILE *out, units_system us);

/* A sim_history_fn: one row into ctx (a sim_history_csv), in its units. */
void sim_history_row(void *ctx, const double row[SIM_HISTORY_COLUMNS]);

#endif
