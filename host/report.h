/* Formatting computed cases: an aligned table grouped by release altitude,
 * like the report's, or CSV.  Stages never print; only this module does. */
#ifndef CHUTEPERF_REPORT_H
#define CHUTEPERF_REPORT_H

#include "chuteperf/plugin.h"
#include "config.h"
#include "units.h"

#include <stdio.h>

typedef enum report_format { REPORT_TABLE = 0, REPORT_CSV = 1 } report_format;

typedef struct report_case {
    double release_altitude_m;
    double landing_altitude_m;
    double v0_ms;
    int status;       /* CHUTE_OK or the failing status */
    char error[512];  /* why the case failed */
    chute_state st;
} report_case;

/* CSV: one header line per run, then one row per case. */
void report_csv_header(FILE *out, units_system us);
void report_csv_rows(FILE *out, units_system us, const config_system *cs,
                     const report_case *cases, size_t n);

/* Table: a title per system, a block per release altitude. */
void report_table(FILE *out, units_system us, const config_system *cs,
                  const report_case *cases, size_t n);

/* "6500 ft, 60 kt" (imperial) or "1981.2 m, 30.9 m/s" (SI): names a case. */
void report_case_name(char *buf, size_t len, units_system us, const report_case *c);

#endif
