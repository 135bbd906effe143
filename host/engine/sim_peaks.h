/* The peaks of simulate.c's line tension (engine/simulate.h's sim_peak):
 * each found, merged, named by its cause; the largest tension of all and
 * each reefed stage's window's; the peaks as results and events.
 * Internal to engine/. */
#ifndef CHUTEPERF_SIM_PEAKS_H
#define CHUTEPERF_SIM_PEAKS_H

#include "engine/simulate.h"

#include <stddef.h>

/* The tension's peaks as they are found (sim_peaks.c says how). */
typedef struct peak_log {
    sim_peak *p;      /* the result's */
    size_t *n, *dropped;
    double valley;    /* the lowest sample since the last peak (INFINITY: none yet) */
    int fence;        /* an event since the last peak: no merging across it */
    int disreef;      /* reefing cutters fired, since the last peak */
    int overinflating; /* the drag area passed (C_D S)_0, since the last peak */
    double rigid;     /* the rigid lines' tension at the peak being added (NaN: unknown) */
    int opened;       /* after full open */
    /* a boundary at an event the tension rose into, decided by the next
     * sample (a peak where it is lower): value and time, 0 where none */
    double pending, t_pending;
} peak_log;
/* A local maximum v at t (at_open: the tension at full open). */
void sim_peak_add(peak_log *pk, double t, double v, int at_open);
/* A sample after line stretch. */
void sim_peak_sample(peak_log *pk, double tension);
/* An event at (t, tension) (kind: chute_sim_event_kind). */
void sim_peak_event(peak_log *pk, double t, double tension, int rising, int open, int goes_on,
                    int kind);
/* The lines' largest tension so far, and each reefed stage's window's. */
void sim_largest(double *f, double *t, double *win, const sim_result *res, int opened, double v,
                 double t_v);
/* The largest tension of all as a peak where no peak holds it. */
void sim_largest_as_peak(sim_result *res, double f, double t);
/* The peaks as results (F_s, f_max) and events, F_o's among them. */
void sim_peaks_results(sim_result *res, double f_o_n, double t_f_o_s);
/* Reefing cutters fired, the tension at the cut. */
void sim_reef_cut(sim_result *res, double tension);

#endif
