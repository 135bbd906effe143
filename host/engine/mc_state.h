/* A Monte Carlo run's results as data, a group of cases at a time
 * (engine/montecarlo.h says how they are made and merged): the types the
 * run (engine/montecarlo.c), its statistics (engine/mc_stats.c), the state
 * files (engine/mc_statefile.c) and the report (output/mc_report.c) share. */
#ifndef CHUTEPERF_MC_STATE_H
#define CHUTEPERF_MC_STATE_H

#include "engine/montecarlo.h"

#include "chuteperf/plugin.h"

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

/* ---- What is counted ------------------------------------------------------ */

/* A result quantity: a built-in result, x, or a declared result. */
typedef struct quantity {
    char name[72];
    char symbol[24];
    chute_dimension dim;
    int builtin;  /* CHUTE_RESULT_* or -1 */
    int declared; /* index among the chain's declared results, or -1 */
} quantity;

enum { EV_LINES = 0, EV_RISERS = 1, EV_EXTRACTION = 2, EV_DECLARED = 3 };

/* A load on a member: the load exceeds the member's strength, and its
 * margin of safety is negative (load x design factor above it). */
typedef struct event {
    int q;           /* the load's quantity */
    int kind;        /* EV_* */
    int declared;    /* EV_DECLARED: the declared result's index */
    char member[72]; /* "suspension lines", "risers", ..., a declared member's name */
    double strength_n; /* the nominal one (a dispersed strength varies per sample) */
} event;

typedef struct acc {
    uint64_t n;
    double mean, m2, min, max;
} acc;

typedef struct counts {
    uint64_t trials, exceed, negative;
} counts;

typedef struct failinfo {
    uint64_t n;
    uint64_t first; /* sample index of the first failure */
    char msg[600];
} failinfo;

/* ---- Histograms ----------------------------------------------------------- */

/* A value's bin: its sign, exponent and 10 leading mantissa bits, as an
 * ordinal that sorts like the values (22 bits). */
#define H_HALF (1u << 21)
#define H_TOP 256
#define H_MID 64
#define H_PAGE 256

typedef struct hist {
    /* mid[t][m] is a page of H_PAGE counts, or NULL; mid itself (H_TOP
     * of them) is NULL until the first count */
    uint64_t ***mid;
} hist;

/* The ordinal of v's bin; a count of `count` into h's bin ord (0, or -1 out
 * of memory); h's pages freed; b's counts added to a's (0, or -1). */
uint32_t mc_bin_of(double v);
int mc_hist_add(hist *h, uint32_t ord, uint64_t count);
void mc_hist_free(hist *h);
int mc_hist_merge(hist *a, const hist *b);

/* ---- The state ------------------------------------------------------------ */

typedef struct mc_case {
    double release_m, landing_m, v0_ms; /* NaN: dispersed */
} mc_case;

/* The run's description, and the group of cases at hand: [c0, c1), at
 * most gcap of them, whose accumulators are indexed from c0. */
struct mc_state {
    char *system_name, *path, *program;
    uint64_t hash, seed, samples;
    int shard_k, shard_n;
    uint64_t b0, b1; /* the blocks computed: [b0, b1) */
    size_t nq, ne, nc, nd;
    quantity *q;
    event *e;
    mc_case *cases;
    char **disp; /* "load.weight = normal(250 lb, 15 lb)" */
    double design_factor;
    size_t gcap, c0, c1;
    acc *total;     /* gcap x nq: the blocks combined in order */
    hist *h;        /* gcap x nq */
    counts *cnt;    /* gcap x ne */
    failinfo *fail; /* gcap */
    FILE *blocks;   /* a shard's block partials of the group, in order */
    int any_failed; /* some sample of some group failed */
};

/* b's samples into a (Chan et al.'s update); b's failures into a (the
 * first by sample index kept). */
void mc_acc_merge(acc *a, const acc *b);
void mc_fail_merge(failinfo *a, const failinfo *b);
void mc_state_free(mc_state *s);
/* Room for one group's accumulators once nq and ne are known (0, or -1). */
int mc_state_alloc(mc_state *s);
/* The group that begins at case c0, its accumulators empty. */
void mc_group_begin(mc_state *s, size_t c0);

/* ---- Statistics ------------------------------------------------------------ */

#define N_PERCENTILES 7
extern const double mc_percentiles[N_PERCENTILES];
extern const char *const mc_percentile_names[N_PERCENTILES];
/* Fewer samples than this behind a percentile: the report says so. */
#define FEW_SAMPLES 100

/* Wilson's 95 % interval of k successes in n trials. */
void mc_wilson(uint64_t k, uint64_t n, double *p, double *lo, double *hi);

/* A probability over every sample of a case, the failed ones included: a
 * failed sample has no load, so it is counted once as not exceeding (the low
 * end) and once as exceeding (the high end); lo95 is the low end's Wilson
 * lower bound, hi95 the high end's upper bound.  k of the trials that
 * computed it. */
typedef struct mc_bound {
    double low, high, lo95, hi95;
} mc_bound;
mc_bound mc_bound_with_failures(uint64_t k, uint64_t trials, uint64_t failed);

typedef struct mc_stats {
    uint64_t n;
    double mean, sd, min, max, pct[N_PERCENTILES];
} mc_stats;
/* Quantity k of case c (of the group at hand). */
void mc_stats_of(const mc_state *s, size_t c, size_t k, mc_stats *out);
/* The fraction of case c's samples that failed. */
double mc_failed_fraction(const mc_state *s, size_t c);

/* ---- Output ------------------------------------------------------------------ */

/* A group of finished cases into out (a state's part, or the report's
 * through its writer); the end of the output (the state's checksum line,
 * the report's close).  0, or -1 (not written). */
int mc_out_group(mc_output *out, mc_state *s);
int mc_out_end(mc_output *out, mc_state *s);

#endif
