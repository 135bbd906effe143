#include "engine/sim_peaks.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

const char *sim_peak_cause_name(int cause)
{
    static const char *const names[SIM_PEAK_CAUSES] = {
        "snatch", "re-snatch after slack lines", "inflation peak", "disreef peak",
        "at full open, still rising", "after full open", "over-inflation peak",
        "the lines ringing after a snatch"};
    return cause >= 0 && cause < SIM_PEAK_CAUSES ? names[cause] : "?";
}

const char *const sim_peak_cause_ids[SIM_PEAK_CAUSES + 1] = {
    "snatch", "re_snatch", "inflation", "disreef", "full_open", "after_open", "over_inflation",
    "ringing", NULL};

/* The tension's peaks: each local maximum of the signal after line stretch
 * (refined within its step), one that lies at an event (the tension rising
 * into it), and the tension at full open where it is still rising there.
 * Two maxima whose valley between them is within PROMINENCE of the lower
 * are one (the ringing of the lines on a rising load, or rounding in a
 * plateau), unless an event lies between them. */
#define PROMINENCE 0.02
/* A peak after a snatch more than this above the rigid lines' tension is
 * their oscillation (the shipped systems' inflation peaks lie within 5 %
 * of it, the ringing after a snatch 20 % and more above it). */
#define RINGING 0.1


void sim_peak_add(peak_log *pk, double t, double v, int at_open)
{
    sim_peak *last = *pk->n ? &pk->p[*pk->n - 1] : NULL;
    if (last && !pk->fence && pk->valley > (1.0 - PROMINENCE) * fmin(last->value_n, v)) {
        if (v > last->value_n) { /* one peak: the higher, its cause the hump's */
            last->value_n = v;
            last->t_s = t;
        }
    } else {
        /* the lines ringing: after a snatch (or its ringing), a peak more
         * than RINGING above the tension rigid lines would carry there */
        int ringing = last &&
                      (last->cause == SIM_PEAK_SNATCH || last->cause == SIM_PEAK_RESNATCH ||
                       last->cause == SIM_PEAK_RINGING) &&
                      v > (1.0 + RINGING) * pk->rigid;
        int cause = !last                   ? (at_open ? SIM_PEAK_FULL_OPEN : SIM_PEAK_SNATCH)
                    : !(pk->valley > 0.0)   ? SIM_PEAK_RESNATCH
                    : ringing               ? SIM_PEAK_RINGING
                    : pk->disreef           ? SIM_PEAK_DISREEF
                    : pk->opened            ? SIM_PEAK_AFTER_OPEN
                    : at_open               ? SIM_PEAK_FULL_OPEN
                    : pk->overinflating     ? SIM_PEAK_OVERINFLATION
                                            : SIM_PEAK_INFLATION;
        if (*pk->n == SIM_PEAKS) {
            /* full: the smallest after the first gives way, if below this one */
            size_t lo = 1;
            for (size_t i = 2; i < SIM_PEAKS; i++)
                if (pk->p[i].value_n < pk->p[lo].value_n)
                    lo = i;
            (*pk->dropped)++;
            if (!(pk->p[lo].value_n < v))
                goto reset;
            memmove(&pk->p[lo], &pk->p[lo + 1], (SIM_PEAKS - lo - 1) * sizeof pk->p[0]);
            (*pk->n)--;
        }
        pk->p[(*pk->n)++] = (sim_peak){.t_s = t, .value_n = v, .cause = cause,
                                       .opened = pk->opened || at_open};
    }
reset:
    pk->valley = INFINITY;
    pk->fence = pk->disreef = pk->overinflating = 0;
}

/* A sample after line stretch: the valley, and a pending boundary. */
void sim_peak_sample(peak_log *pk, double tension)
{
    if (pk->pending > 0.0) {
        double v = pk->pending;
        pk->pending = 0.0;
        if (tension < v) {
            int fence = pk->fence, disreef = pk->disreef, over = pk->overinflating;
            pk->fence = 0; /* the boundary is the hump before the event's */
            pk->disreef = pk->overinflating = 0;
            sim_peak_add(pk, pk->t_pending, v, 0);
            pk->fence = fence;
            pk->disreef = disreef;
            pk->overinflating = over;
        }
    }
    if (tension < pk->valley)
        pk->valley = tension;
}

/* An event at (t, tension), the tension rising into it where rising: at
 * full open a peak; elsewhere decided by the next sample.  What follows is
 * fenced off; after a disreef (kind, chute_sim_event_kind) the next peak
 * is the disreef's, after the first full open the over-inflation's. */
void sim_peak_event(peak_log *pk, double t, double tension, int rising, int open, int goes_on,
                    int kind)
{
    /* (after full open an event that goes on is the descent's: no peak of
     * the opening's) */
    if (rising && tension > 0.0 && !(pk->opened && goes_on)) {
        if (open) {
            sim_peak_add(pk, t, tension, 1);
            pk->valley = tension;
        } else {
            pk->pending = tension;
            pk->t_pending = t;
        }
    }
    pk->fence = 1;
    if (goes_on && !pk->opened && !open && kind == CHUTE_SIM_EVENT_DISREEF)
        pk->disreef = 1;
    if (goes_on && !pk->opened && !open && kind == CHUTE_SIM_EVENT_FULL_OPEN)
        pk->overinflating = 1;
    if (open)
        pk->opened = 1;
}

/* A peak of the tension as an event, in its place by time (the speeds and
 * the altitude unknown there: a peak is a force). */
static void add_peak_event(sim_result *res, const char *what, double t, double tension)
{
    if (res->n_events == SIM_EVENTS) {
        res->events_dropped++;
        return;
    }
    size_t i = res->n_events;
    while (i > 0 && res->events[i - 1].t_s > t) {
        res->events[i] = res->events[i - 1];
        i--;
    }
    sim_event *e = &res->events[i];
    *e = (sim_event){.t_s = t, .z_load_m = NAN, .v_load_ms = NAN, .v_pack_ms = NAN,
                     .tension_n = tension};
    snprintf(e->what, sizeof e->what, "%s", what);
    res->n_events++;
}

/* The lines' largest tension so far (*f at *t), and each reefed stage's
 * window's before full open: v at t. */
void sim_largest(double *f, double *t, double *win, const sim_result *res, int opened, double v,
                 double t_v)
{
    if (v > *f) {
        *f = v;
        *t = t_v;
    }
    size_t w = res->n_reef_windows ? res->n_reef_windows - 1 : 0;
    if (!opened && v > win[w])
        win[w] = v;
}

/* The largest tension of all (f at t) as a peak where no peak holds it: a
 * boundary, not a local maximum (lines that go taut at once, their
 * damping's jump, are at their largest there); its cause the snatch before
 * the first peak, else the peak's before it. */
void sim_largest_as_peak(sim_result *res, double f, double t)
{
    double top = 0.0;
    for (size_t i = 0; i < res->n_peaks; i++)
        top = fmax(top, res->peaks[i].value_n);
    if (!(f > top * (1.0 + 1e-12)))
        return;
    size_t at = 0;
    while (at < res->n_peaks && res->peaks[at].t_s <= t)
        at++;
    int cause = at == 0 ? SIM_PEAK_SNATCH : res->peaks[at - 1].cause;
    int opened = at > 0 && res->peaks[at - 1].opened;
    if (res->n_peaks == SIM_PEAKS) {
        /* full: the smallest after the first gives way (as in sim_peak_add) */
        size_t lo = 1;
        for (size_t i = 2; i < SIM_PEAKS; i++)
            if (res->peaks[i].value_n < res->peaks[lo].value_n)
                lo = i;
        res->peaks_dropped++;
        memmove(&res->peaks[lo], &res->peaks[lo + 1],
                (SIM_PEAKS - lo - 1) * sizeof res->peaks[0]);
        res->n_peaks--;
        if (at > lo)
            at--;
    }
    memmove(&res->peaks[at + 1], &res->peaks[at], (res->n_peaks - at) * sizeof res->peaks[0]);
    res->peaks[at] = (sim_peak){.t_s = t, .value_n = f, .cause = cause, .opened = opened};
    res->n_peaks++;
}

/* The peaks as results: F_s the first after line stretch, f_max the
 * largest of all; each above a tenth of F_o (f_o_n, the rigid lines' load:
 * sim_case) an event, and F_o's own. */
void sim_peaks_results(sim_result *res, double f_o_n, double t_f_o_s)
{
    res->i_f_s = res->i_f_max = -1;
    if (res->n_peaks == 0)
        return;
    res->i_f_s = 0;
    res->i_f_max = 0;
    for (size_t i = 1; i < res->n_peaks; i++)
        if (res->peaks[i].value_n > res->peaks[res->i_f_max].value_n)
            res->i_f_max = (int)i;
    for (size_t i = 0; i < res->n_peaks; i++) {
        const sim_peak *q = &res->peaks[i];
        if (!((int)i == res->i_f_s || (int)i == res->i_f_max || q->value_n >= 0.1 * f_o_n))
            continue;
        char what[96];
        snprintf(what, sizeof what, "line tension peak (%s%s%s)",
                 (int)i == res->i_f_s ? "F_s, " : "", (int)i == res->i_f_max ? "f_max, " : "",
                 sim_peak_cause_name(q->cause));
        add_peak_event(res, what, q->t_s, q->value_n);
    }
    if (f_o_n > 0.0)
        add_peak_event(res, "opening force F_o: the largest load of the inflation (the rigid "
                            "lines' tension)",
                       t_f_o_s, f_o_n);
}

/* Reefing cutters fired, the tension at the cut: the next reefed stage's
 * window begins (the windows beyond SIM_REEF_WINDOWS are the last's). */
void sim_reef_cut(sim_result *res, double tension)
{
    if (res->n_reef_windows == 0)
        res->n_reef_windows = 1;
    if (res->n_reef_windows == SIM_REEF_WINDOWS)
        return;
    res->cut_tension_n[res->n_reef_windows - 1] = tension;
    res->n_reef_windows++;
}
