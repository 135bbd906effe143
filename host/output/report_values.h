/* The values the report's writers share (report.c: the stream, CSV and
 * table; report_json.c: JSON): a case and the extra quantities of a run, a
 * varied key, the built-in results in the report's order, a varied key's
 * unit, a case's launch speed as used.  report.h has them for its users. */
#ifndef CHUTEPERF_REPORT_VALUES_H
#define CHUTEPERF_REPORT_VALUES_H

#include "engine/chain.h"
#include "chuteperf/plugin.h"
#include "chuteperf/stage.h"
#include "engine/margin.h"
#include "system/units.h"

#include <stddef.h>

/* A quantity beyond the contract's that a command reports for each case
 * (simulate's, run's closed-form indicators): its CSV column "<name>_<unit
 * suffix>" (or "<name>" for a yes/no, labelled or dimensionless one) after
 * the contract's columns (or, trailing, after the declared results'), a
 * member of the case's object `group` in JSON, a line under the case in the
 * table. */
typedef struct report_extra {
    char name[96];
    chute_dimension dim;
    int yes_no; /* 1: the value is 1 (yes) or 0 (no) */
    /* or, where not NULL: the value is an index into these words
     * (NULL-ended), written as the word (a text in JSON) */
    const char *const *labels;
    int table_hide;    /* 1: not on the table's line under the case */
    int trailing;      /* 1: the CSV's column after the declared results' */
    const char *group; /* the JSON object of the case it goes in (NULL: "simulation") */
} report_extra;

typedef struct report_case {
    double release_altitude_m;
    double landing_altitude_m;
    double v0_ms;
    int status;       /* CHUTE_OK or the failing status */
    char error[512];  /* why the case failed */
    chute_state st;
    const chain *ch;  /* that ran it: its events and declared results */
    margin_result margin; /* of a computed case */
    const double *extra;  /* report_set_extras' values, SI (NaN: none), or NULL */
    /* the case's events, where they are not the chain's (simulate's), or NULL */
    const chute_event *events;
    size_t n_events;
    /* a line the table prints under the case (NULL: none) */
    const char *note;
} report_case;

/* A key a sweep varies (--vary): its CSV column "<section>_<key>_<unit
 * suffix>" after the contract's columns, before the declared results. */
typedef struct report_input {
    char key[160];  /* section.key */
    char name[160]; /* section_key: the column's stem */
    chute_dimension dim;
    int temperature; /* a temperature difference: K in both unit systems (dim NONE) */
    int angle;       /* an angle (the path angle): degrees in both (dim NONE) */
} report_input;

/* The case's launch speed as used: a stage's own (chute_state.v0_used_ms)
 * where one replaced the case's, else the case's. */
double report_case_v0(const report_case *c);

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

#endif
