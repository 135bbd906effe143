/* What staged_reefing.c (the closed form) and sr_simulate.c (simulate's
 * callbacks) share: the stages' parameters, a stage's drag-area law, the
 * stage's object and the laws they both fly. */
#ifndef STAGED_REEFING_H
#define STAGED_REEFING_H

#include <chuteperf/plugin.h>
#include <chuteperf/stage.h>

#include <gsl/gsl_odeiv2.h>

#define MAX_STAGES 8 /* reefed stages and full open */
#define FT 0.3048

typedef struct stage_params {
    double lambda; /* the stage's ratio (1 for full open) */
    double cutter; /* s from line stretch; INFINITY for full open */
    double n, k, e, o, t_k;
} stage_params;

/* The drag-area ratio of a stage started at ratio l0, time u into it. */
typedef struct piece_law {
    double l0, l1, t_f, e, o, t_grow, t_k;
} piece_law;

typedef struct sr {
    chute_stage stage; /* the lifecycle helper's: the host, the system, the config */
    chute_canopy_fill fill;
    int n_stages; /* reefed stages + 1 */
    int gravity;
    stage_params st[MAX_STAGES];
    int h_f[MAX_STAGES], h_t[MAX_STAGES], h_fill[MAX_STAGES], h_cut[MAX_STAGES];
    chute_opening_results results; /* opening_force's, declared (methods 0: none) */
    /* the integrator, made once (run allocates nothing) */
    struct ode_ctx *ctx;
    gsl_odeiv2_system ode;
    gsl_odeiv2_driver *drv;
    /* simulate: this case's stage, where it began (s from line stretch) and
     * its law; settling: past full open, in the over-inflation */
    int sim_i, sim_settling;
    double sim_t0, sim_d0, sim_load_mass; /* the stage's start: time, air distance */
    piece_law sim_law;
    chute_fill_clock sim_clock; /* the stage's filling clock (chute_fill_clock_init) */
} sr;

/* A stage's drag-area ratio, time u into it. */
double sr_ratio_at(const piece_law *p, double u);
/* The lambda under t_f,i's square root for stage i begun at lambda_s. */
double sr_fill_from(const sr *s, int i, double lambda_s);
/* The reefed stages' disreef events' names. */
extern const char *const sr_cutter_names[MAX_STAGES - 1];
/* simulate's callbacks (sr_simulate.c). */
extern const chute_simulation sr_simulation;

#endif
