/* The report as JSON (report_json.c): the document's head, each system's
 * and each case's objects, for report.c.  Internal to output/. */
#ifndef CHUTEPERF_REPORT_JSON_H
#define CHUTEPERF_REPORT_JSON_H

#include "output/report_values.h"

#include "engine/chain.h"
#include "system/config.h"
#include "system/units.h"

#include <stddef.h>
#include <stdio.h>

/* ---- JSON (report_json.c) ---------------------------------------------- */

/* The document's head: the program, its method, the units. */
void report_json_begin(FILE *out, units_system us);

void report_json_end(FILE *out);

/* A system's head, up to its cases; in[0..n_in-1]: a sweep's varied keys,
 * with their values. */
void report_json_system_begin(FILE *out, units_system us, const report_input *in, size_t n_in,
                              const double *values, const config_system *cs, const chain *ch,
                              int first);

/* One case, whole, with the extra quantities (n_extras) of the run. */
void report_json_case(FILE *out, units_system us, const report_case *c, int first,
                      const report_extra *extras, size_t n_extras, int v0_input);

void report_json_system_end(FILE *out);

#endif
