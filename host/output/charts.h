/* The charts: gnuplot scripts of the forces, a sweep, the opening methods,
 * a timeline and a simulated history (plot).  The gnuplot process that
 * draws them is the command line's (cli/cmd_plot.c). */
#ifndef CHUTEPERF_CHARTS_H
#define CHUTEPERF_CHARTS_H

#include "output/report.h"

#include <stdio.h>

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

#endif
