/* The Monte Carlo report: each case's statistics and each member's
 * probabilities as a table, CSV or JSON, written a group of cases at a time
 * as the run (or merge) hands them over (engine/montecarlo.h). */
#ifndef CHUTEPERF_MC_REPORT_H
#define CHUTEPERF_MC_REPORT_H

#include "engine/montecarlo.h"
#include "output/report.h"
#include "system/units.h"

#include <stdio.h>

/* An output that writes the report into f in fmt and us (not a state: set
 * .state for a shard's state file). */
mc_output mc_report_output(FILE *f, report_format fmt, units_system us);

#endif
