/* Formatting computed cases: an aligned table grouped by release altitude,
 * like the report's, CSV or JSON.  Stages never print; only this module does.
 *
 * Output is streamed: a run is begun, then each system is begun, each case
 * written as soon as it is computed, the system ended; memory does not grow
 * with the number of cases.  The margin warnings of a system are counted;
 * only the first REPORT_MAX_WARNED cases' lines are kept, for the table. */
#ifndef CHUTEPERF_REPORT_H
#define CHUTEPERF_REPORT_H

#include "engine/chain.h"
#include "chuteperf/plugin.h"
#include "chuteperf/stage.h"
#include "system/config.h"
#include "engine/margin.h"
#include "system/units.h"
#include "output/report_values.h"

#include <stdio.h>

typedef enum report_format { REPORT_TABLE = 0, REPORT_CSV = 1, REPORT_JSON = 2 } report_format;

/* A column of declared results in the CSV: the union, in the order first
 * seen, of the results the run's systems declare (a system without it
 * leaves it empty). */
typedef struct report_column {
    char name[65];
    chute_dimension dim;
    int member; /* a load: its margin follows, margin_<name> */
} report_column;

/* Append to *cols (n of them) the declared results of ch not there yet;
 * returns the new count. */
size_t report_columns_add(report_column **cols, size_t n, const chain *ch);

/* Negative-margin warnings printed per system: this many cases, then a count. */
#define REPORT_MAX_WARNED 20

typedef struct report report;

/* A run's report into `out`: the CSV header or the JSON document's head.
 * Warnings of CSV and JSON go to `warn` (stderr), prefixed "chuteperf: ";
 * the table carries its own.  NULL when out of memory. */
report *report_begin(FILE *out, FILE *warn, report_format fmt, units_system us,
                     const report_column *cols, size_t n_cols);

/* report_begin with the columns of the varied keys. */
report *report_begin_inputs(FILE *out, FILE *warn, report_format fmt, units_system us,
                            const report_column *cols, size_t n_cols, const report_input *in,
                            size_t n_in);

/* The values (SI) of the varied keys for the systems begun from here on
 * (one per input of report_begin_inputs; read until the next call). */
void report_variant(report *r, const double *values);
/* The extra quantities of every case of the run (before report_system_begin;
 * n of them, copied). */
int report_set_extras(report *r, const report_extra *extras, size_t n);

/* A line under the table's margin note (simulate: what MS F_o is against). */
void report_set_margin_note(report *r, const char *note);

/* The CSV's v0_input_* column and JSON's v0_input: the file's launch speed
 * beside V_o, the speed used (before the first case; where a chain of the
 * run has a stage that replaces the launch speed, ABI 1.5). */
void report_set_v0_input(report *r);

void report_system_begin(report *r, const config_system *cs, const chain *ch);
void report_case_row(report *r, const report_case *c);
void report_system_end(report *r);
/* The JSON document's end; frees r. */
void report_end(report *r);

/* The events of one case: table (or CSV, or JSON). */
void report_timeline(FILE *out, report_format fmt, units_system us, const config_system *cs,
                     const report_case *c);

/* One point of the forces chart: a case's speed and forces (NaN where not
 * computed). */
typedef struct report_point {
    double release_altitude_m;
    double v0_ms;
    double f_o_n, f_s_n;
} report_point;

/* "6500 ft, 60 kt" (imperial) or "1981.2 m, 30.9 m/s" (SI): names a case. */
void report_case_name(char *buf, size_t len, units_system us, const report_case *c);

#endif
