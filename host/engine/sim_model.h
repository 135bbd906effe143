/* The equations of motion of simulate.c's two bodies (engine/simulate.h):
 * the point a stage sees, its bodies callback checked, the forces and the
 * lines' tension, the rates and their Jacobian for GSL, the tension's peak
 * within a step.  Internal to engine/: simulate.c's case integrates them. */
#ifndef CHUTEPERF_SIM_MODEL_H
#define CHUTEPERF_SIM_MODEL_H

#include "engine/simulate.h"

#include "chuteperf/physics.h"

#include <gsl/gsl_odeiv2.h>

#define DIM 13             /* load (4), pack (4), the stage's states (4), the pack's
                              distance through the air since the stage began */
#define AIR_DIST 12        /* y's index of that distance */
#define LOCATE_S 1e-6      /* events located to this */

/* The integration of one case: the stage being flown and where it began. */
typedef struct sim_run {
    chain *ch;
    double g;      /* gravity */
    double hist_t; /* the time of the last history row written (-1: none) */
    const chute_simulation *sim;
    void *self;
    double t_stage0;
    int held; /* the load is the aircraft: on at its velocity, no force moves it */
    /* the aircraft's path (release point, velocity), for the history of a
     * held load: the held point may be an extraction line's end */
    double air_z0, air_vx, air_vz;
    /* the lines are out (a stage that left line stretch has ended): where the
     * two fly as one, the canopy trails the load by trail_m and the link
     * carries the load's share of the forces */
    int lines_out;
    double trail_m;
    int failed;
    char why[400];
    /* In a trial step of the integrator a state that is not finite, or a
     * rate that is not, is the step's fault (too long for the system's
     * stiffness): refused (GSL_EBADFUNC) and retried shorter, the reason
     * kept for when no shorter step helps. */
    int trial;
    int trial_failed;
    char trial_why[400];
    /* the stage being flown, and its event name last checked (a pointer
     * into its plugin's object: checked once, its text compared after) */
    size_t stage;
    const char *name_ok;
    char name_seen[96];
} sim_run;

/* A sample of the tension for the peaks: its time, state and value. */
typedef struct tension_sample {
    double t, y[DIM], tension, rigid; /* rigid: the rigid lines' load (sim_lines_load) */
} tension_sample;
/* The point the stage sees at (t, y); 0, or -1 with why in r. */
int sim_point_at(sim_run *r, double t, const double *y, chute_sim_point *p);
/* The stage's bodies at (t, y), checked; the point too.  0, or -1 with why
 * in r. */
int sim_bodies_at(sim_run *r, double t, const double *y, chute_sim_point *p,
                  chute_sim_bodies *b);
/* The rates of y at t (params the sim_run), and their Jacobian: GSL's
 * system of the case. */
int sim_derivs(double t, const double y[], double dydt[], void *params);
int sim_jacobian(double t, const double y[], double *dfdy, double dfdt[], void *params);
/* The tension the lines would carry at y were they rigid (NaN unless the
 * link is the lines). */
double sim_rigid_tension(const sim_run *r, const chute_sim_point *p, const chute_sim_bodies *b,
                         const double *y);
/* The link's tension at (t, y). */
double sim_link_tension(sim_run *r, double t, const double *y, const chute_sim_point *p,
                        const chute_sim_bodies *b);
/* The load of the lines at (t, y): their tension, or (rigid) the rigid
 * lines'. */
double sim_lines_load(sim_run *r, double t, const double *y, const chute_sim_point *p,
                      const chute_sim_bodies *b, int rigid);
/* The peak of the tension (or of the rigid lines' load) between samples
 * s[0] and s[2], refined within the step; its time into *t_peak. */
double sim_tension_peak(sim_run *r, gsl_odeiv2_step *probe, gsl_odeiv2_system *sys,
                        const tension_sample s[3], int rigid, double *t_peak);
/* The bodies and states a stage left in p, into y; -1 where one is not
 * finite. */
int sim_take_point(double *y, const chute_sim_point *p);
/* The two joined into one body where a stage joins them. */
void sim_join_bodies(sim_run *r, const chute_sim_bodies *b, double *y);

#endif
