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

#include <stdio.h>

typedef enum report_format { REPORT_TABLE = 0, REPORT_CSV = 1, REPORT_JSON = 2 } report_format;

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

/* A key a sweep varies (--vary): its CSV column "<section>_<key>_<unit
 * suffix>" after the contract's columns, before the declared results. */
typedef struct report_input {
    char key[160];  /* section.key */
    char name[160]; /* section_key: the column's stem */
    chute_dimension dim;
    int temperature; /* a temperature difference: K in both unit systems (dim NONE) */
    int angle;       /* an angle (the path angle): degrees in both (dim NONE) */
} report_input;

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

/* The case's launch speed as used: a stage's own (chute_state.v0_used_ms)
 * where one replaced the case's, else the case's. */
double report_case_v0(const report_case *c);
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

/* gnuplot scripts for a chart written to gnuplot's standard output (SVG, or
 * PNG when png): the forces of the points (n_alt blocks of n_speed speeds)
 * against launch speed, one curve per release altitude, with the lines'
 * strength as a reference; or the speeds of load and canopy at the events
 * of one case against time.  Every text is passed as a single-quoted
 * gnuplot string, so nothing in it is substituted or executed. */
/* One system of the forces chart: its curves (n_alt blocks of n_speed
 * points, the method between the file's speeds; NULL for a paired file,
 * whose pairs alone are drawn) and its file's cases (n_cases). */
typedef struct report_series {
    const config_system *cs;
    const report_point *curve;
    size_t n_alt, n_speed;
    const report_point *cases;
    size_t n_cases;
} report_series;

/* The forces chart of n_series systems: F_o and F_s against launch speed,
 * one curve per system and release altitude, the file's cases as points,
 * the y range to the data and each system's strength and strength over
 * the design factor as labelled references (at the top edge where they
 * lie above it), the legend beside the chart. */
void report_gnuplot_forces(FILE *out, int png, units_system us, const report_series *series,
                           size_t n_series);
/* One case of the opening chart: its A and each method's C_k (NaN where
 * not computed). */
typedef struct report_opening_point {
    double a;
    double ck[CHUTE_OPENING_METHOD_COUNT_];
} report_opening_point;

/* The closed forms' C_k at Pflanz's A for a canopy's j and C_x: [0]
 * infinite mass (C_x), [1] Pflanz (C_x X_1), [2] Ludtke (the engine's
 * opening_ck_closed_forms, engine/opening.h). */
typedef void (*report_ck_curves)(double j, double cx, double a, double ck[3]);

/* C_k against A (log scale): the cases' points by method, and the curves of
 * infinite_mass, pflanz and ludtke for the canopy's j and C_x (from curves). */
void report_gnuplot_opening(FILE *out, int png, const config_system *cs,
                            const report_opening_point *p, size_t n, report_ck_curves curves);

/* The simulated history of the case (rows "t,x_load,z_load,v_load,x_canopy,
 * z_canopy,v_canopy,..." in us, simulate --history's) as the speeds' lines,
 * with the case's events as points. */
void report_gnuplot_history(FILE *out, int png, units_system us, const config_system *cs,
                            const report_case *c, const char *rows);
void report_gnuplot_timeline(FILE *out, int png, units_system us, const config_system *cs,
                             const report_case *c);
/* A sweep's chart (plot --x): F_o (and F_s where any point has it)
 * against a varied key, one curve per case and combination of the other
 * varied keys: x[0..n_x-1] in the output's units, f_o and f_s (N, NaN
 * where not computed) by curve then x, titles[curve] naming each; with the
 * lines' strength as a reference. */
void report_gnuplot_sweep(FILE *out, int png, units_system us, const config_system *cs,
                          const char *x_label, const double *x, size_t n_x, const double *f_o,
                          const double *f_s, const char *const *titles, size_t n_curves);

/* s as a gnuplot string expression that gnuplot takes literally. */
void report_gnuplot_string(FILE *out, const char *s);

/* "6500 ft, 60 kt" (imperial) or "1981.2 m, 30.9 m/s" (SI): names a case. */
void report_case_name(char *buf, size_t len, units_system us, const report_case *c);

#endif
