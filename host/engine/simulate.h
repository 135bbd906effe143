/* The time-domain simulation of a case (`chuteperf simulate`): two bodies,
 * the load and the pack (then canopy), in the vertical plane, through every
 * stage of the chain, each stage taking part through its ABI 1.4
 * simulation callbacks.  The host integrates the equations of motion with
 * GSL's adaptive Runge-Kutta-Prince-Dormand (8, 9) stepper and locates each
 * event (a stage's, the ground) by bisection on re-integrated steps, to
 * 1e-6 s.  See docs/simulation.md. */
#ifndef CHUTEPERF_SIMULATE_H
#define CHUTEPERF_SIMULATE_H

#include "engine/chain.h"
#include "system/config.h"
#include "system/units.h"

#include <stdio.h>

/* The integrator's GSL objects, made once for a command's cases (a case
 * allocates nothing else). */
typedef struct sim_workspace sim_workspace;
sim_workspace *sim_workspace_new(void);
void sim_workspace_free(sim_workspace *w);

/* A row of the time history, in SI: t from release (s); the load's x, z
 * (m), speed (m/s); the canopy's x, z, speed; the lines' tension (N); the
 * drag area (m^2); the dynamic pressure at the canopy (Pa); the load's vx,
 * vz and the canopy's vx, vz (m/s).  output/sim_history.h writes them. */
#define SIM_HISTORY_COLUMNS 14
typedef void (*sim_history_fn)(void *ctx, const double row[SIM_HISTORY_COLUMNS]);

typedef struct sim_options {
    double rel_tol, abs_tol; /* of the integrator's step control (1e-10, 1e-9 by default) */
    sim_history_fn history;  /* called with each row of the time history, or NULL */
    void *history_ctx;
    /* gravity, m/s^2: standard gravity unless a verification takes it away
     * (0 for the closed forms that carry none); NaN means standard */
    double gravity_ms2;
    size_t max_steps; /* the integrator's steps a case may take (0: 1,000,000) */
    sim_workspace *ws; /* sim_workspace_new's, or NULL: made and freed for the case */
} sim_options;

#define SIM_EVENTS 256

typedef struct sim_event {
    double t_s, z_load_m, v_load_ms, v_pack_ms, tension_n;
    char what[96];
} sim_event;

/* What a peak of the line tension is (its hump's beginning): the first
 * after line stretch, one after slack lines, one during the inflation, the
 * first after reefing cutters fire, the tension at full open while still
 * rising, one after full open, the first after the drag area passed (C_D
 * S)_0 on its way to the over-inflation, the lines' oscillation after a
 * snatch (a peak well above the tension rigid lines would carry). */
enum {
    SIM_PEAK_SNATCH = 0,
    SIM_PEAK_RESNATCH,
    SIM_PEAK_INFLATION,
    SIM_PEAK_DISREEF,
    SIM_PEAK_FULL_OPEN,
    SIM_PEAK_AFTER_OPEN,
    SIM_PEAK_OVERINFLATION,
    SIM_PEAK_RINGING,
    SIM_PEAK_CAUSES
};
/* "snatch", "re-snatch after slack lines", ... */
const char *sim_peak_cause_name(int cause);
/* The causes' ids, for the CSV (snatch, re_snatch, inflation, disreef,
 * full_open, after_open, over_inflation, ringing), NULL-ended. */
extern const char *const sim_peak_cause_ids[SIM_PEAK_CAUSES + 1];

#define SIM_PEAKS 128
#define SIM_REEF_WINDOWS 8

typedef struct sim_peak {
    double t_s, value_n;
    int cause;
    int opened; /* at or after full open */
} sim_peak;

typedef struct sim_result {
    chute_state st;          /* the contract's results, as run fills them */
    int opens_above_ground;  /* 1: the canopy opened before the load reached the ground */
    double altitude_loss_m;  /* release to full open (to the ground where it did not open) */
    double angle_line_stretch_rad, angle_open_rad; /* the load's path below the horizontal */
    double peak_tension_n[CONFIG_MAX_CHAIN], t_peak_tension_s[CONFIG_MAX_CHAIN];
    size_t n_steps;          /* accepted integrator steps */
    size_t stiff_stages;     /* stages finished by the implicit stepper (stiff) */
    double t_end_s;          /* where the integration ended */
    chute_sim_body load_end, pack_end; /* the bodies there */
    sim_event events[SIM_EVENTS];
    size_t n_events, events_dropped; /* those that did not fit */
    /* The peaks of the line tension after line stretch, in time order (the
     * smallest dropped beyond SIM_PEAKS, counted), and which are F_s, F_o
     * and f_max (-1: none) */
    sim_peak peaks[SIM_PEAKS];
    size_t n_peaks, peaks_dropped;
    int i_f_s, i_f_max;
    /* F_o's time: where the rigid lines' load of the opening is largest */
    double t_f_o_s;
    /* The reefed stages (the windows between reefing cutters, the first
     * from line stretch, the last to the end of the opening stage): each
     * one's largest rigid-lines load and its time from line stretch, and
     * the tension where each window's cutters fire (window k ends at cut
     * k); one window where no cutter fires */
    size_t n_reef_windows;
    double reef_peak_n[SIM_REEF_WINDOWS], reef_t_s[SIM_REEF_WINDOWS];
    double cut_tension_n[SIM_REEF_WINDOWS];
    /* f_max: the largest line tension of the whole deployment, after line
     * stretch, whatever its cause (NaN, -1 where none) */
    double f_max_n, t_f_max_s;
    int f_max_cause;
} sim_result;

/* Whether every stage of ch takes part; 0, or -1 with why in err (the
 * stage's id and the reason). */
int sim_check(const chain *ch, char *err, size_t errlen);

/* One case.  CHUTE_OK, or a failing status with why in err. */
int sim_case(chain *ch, const config_system *cs, double release_altitude_m,
             double landing_altitude_m, double v0_ms, const sim_options *o, sim_result *r,
             char *err, size_t errlen);

/* What the simulation of cs rests on that the project could not source,
 * once per system, as warnings into out ("chuteperf: warning: FILE: ..."):
 * the lines' damping from a material's estimate, a canopy type that gives
 * no enclosed air.  Returns how many. */
int sim_model_warnings(const config_system *cs, FILE *out);


#endif
