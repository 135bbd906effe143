/* What the report's writers share (report.c: the stream, CSV and table;
 * report_json.c: JSON): the built-in results in the report's order, a
 * varied key's unit, and the JSON writer's parts.  Internal to output/. */
#ifndef CHUTEPERF_REPORT_INTERNAL_H
#define CHUTEPERF_REPORT_INTERNAL_H

#include "output/report.h"

#include <stddef.h>
#include <stdio.h>

/* ---- The results, from the table of plugin.h ------------------------- */

typedef struct builtin_result {
    const char *name, *symbol;
    chute_dimension dim;
    size_t offset; /* of its field in chute_state */
    unsigned bit;
    int column;    /* its place in the report's columns */
} builtin_result;

/* The built-in results in the report's order (V_s, V_e, t_Dt, ...). */
const builtin_result *report_builtin(int column);

double report_builtin_value(const chute_state *st, const builtin_result *b);

/* A varied key's value in the output's units: a temperature difference in
 * K, an angle in degrees (either system), else its dimension's unit. */
double report_input_factor(units_system us, const report_input *in);

const char *report_input_symbol(units_system us, const report_input *in);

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
