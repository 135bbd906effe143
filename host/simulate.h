/* The time-domain simulation of a case (`chuteperf simulate`): two bodies,
 * the load and the pack (then canopy), in the vertical plane, through every
 * stage of the chain, each stage taking part through its ABI 1.4
 * simulation callbacks.  The host integrates the equations of motion with
 * GSL's adaptive Runge-Kutta-Prince-Dormand (8, 9) stepper and locates each
 * event (a stage's, the ground) by bisection on re-integrated steps, to
 * 1e-6 s.  See docs/simulation.md. */
#ifndef CHUTEPERF_SIMULATE_H
#define CHUTEPERF_SIMULATE_H

#include "chain.h"
#include "config.h"
#include "units.h"

#include <stdio.h>

/* The integrator's GSL objects, made once for a command's cases (a case
 * allocates nothing else). */
typedef struct sim_workspace sim_workspace;
sim_workspace *sim_workspace_new(void);
void sim_workspace_free(sim_workspace *w);

typedef struct sim_options {
    double rel_tol, abs_tol; /* of the integrator's step control (1e-10, 1e-9 by default) */
    FILE *history;           /* the time history as CSV rows (no header), or NULL */
    units_system us;         /* of the history */
    /* gravity, m/s^2: standard gravity unless a verification takes it away
     * (0 for the closed forms that carry none); NaN means standard */
    double gravity_ms2;
    size_t max_steps; /* the integrator's steps a case may take (0: 20,000,000) */
    sim_workspace *ws; /* sim_workspace_new's, or NULL: made and freed for the case */
} sim_options;

#define SIM_EVENTS 64

typedef struct sim_event {
    double t_s, z_load_m, v_load_ms, v_pack_ms, tension_n;
    char what[96];
} sim_event;

typedef struct sim_result {
    chute_state st;          /* the contract's results, as run fills them */
    int opens_above_ground;  /* 1: the canopy opened before the load reached the ground */
    double altitude_loss_m;  /* release to full open (to the ground where it did not open) */
    double angle_line_stretch_rad, angle_open_rad; /* the load's path below the horizontal */
    double peak_tension_n[CONFIG_MAX_CHAIN], t_peak_tension_s[CONFIG_MAX_CHAIN];
    size_t n_steps;          /* accepted integrator steps */
    double t_end_s;          /* where the integration ended */
    chute_sim_body load_end, pack_end; /* the bodies there */
    sim_event events[SIM_EVENTS];
    size_t n_events;
} sim_result;

/* Whether every stage of ch takes part; 0, or -1 with why in err (the
 * stage's id and the reason). */
int sim_check(const chain *ch, char *err, size_t errlen);

/* One case.  CHUTE_OK, or a failing status with why in err. */
int sim_case(chain *ch, const config_system *cs, double release_altitude_m,
             double landing_altitude_m, double v0_ms, const sim_options *o, sim_result *r,
             char *err, size_t errlen);

/* The history's header line (its units'). */
void sim_history_header(FILE *out, units_system us);

#endif
