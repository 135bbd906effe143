#include "simulate.h"

#include "numfmt.h"

#include "chuteperf/physics.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define G0 9.80665         /* standard gravity, m/s^2 */
#define DIM 12             /* load (4), pack (4), the stage's states (4) */
#define LOCATE_S 1e-6      /* events located to this */
#define MAX_TIME_S 1.0e5   /* a case that has not ended by then has failed */
#define MAX_STEPS 20000000 /* nor in this many steps */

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
} sim_run;

struct sim_workspace {
    gsl_odeiv2_step *step, *probe; /* the integration's, and the event location's */
    gsl_odeiv2_control *con;
    gsl_odeiv2_evolve *ev;
};

void sim_workspace_free(sim_workspace *w)
{
    if (!w)
        return;
    if (w->ev)
        gsl_odeiv2_evolve_free(w->ev);
    if (w->con)
        gsl_odeiv2_control_free(w->con);
    if (w->probe)
        gsl_odeiv2_step_free(w->probe);
    if (w->step)
        gsl_odeiv2_step_free(w->step);
    free(w);
}

sim_workspace *sim_workspace_new(void)
{
    sim_workspace *w = calloc(1, sizeof *w);
    if (!w)
        return NULL;
    w->step = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, DIM);
    w->probe = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, DIM);
    w->con = gsl_odeiv2_control_y_new(1e-9, 1e-10);
    w->ev = gsl_odeiv2_evolve_alloc(DIM);
    if (!w->step || !w->probe || !w->con || !w->ev) {
        sim_workspace_free(w);
        return NULL;
    }
    return w;
}

int sim_check(const chain *ch, char *err, size_t errlen)
{
    for (size_t i = 0; i < chain_stage_count(ch); i++) {
        if (!chain_stage_simulation(ch, i)) {
            snprintf(err, errlen,
                     "stage '%s' takes no part in the simulation (it has no ABI 1.4 simulation "
                     "callbacks); `run` still computes it in closed form",
                     chain_stage_id(ch, i));
            return -1;
        }
        if (chain_stage_leaves(ch, i) < 0) {
            snprintf(err, errlen, "stage '%s' states no contract, so the simulation cannot "
                                  "tell where line stretch and full open are",
                     chain_stage_id(ch, i));
            return -1;
        }
    }
    return 0;
}

static void fail(sim_run *r, const char *why)
{
    if (!r->failed) {
        snprintf(r->why, sizeof r->why, "%s", why);
        r->failed = 1;
    }
}

static double clamp_altitude(double z)
{
    return !(z >= CHUTE_ATMOSPHERE_MIN_M) ? CHUTE_ATMOSPHERE_MIN_M
           : z > CHUTE_ATMOSPHERE_MAX_M   ? CHUTE_ATMOSPHERE_MAX_M
                                          : z;
}

/* The point the stage sees at (t, y). */
static int point_at(sim_run *r, double t, const double *y, chute_sim_point *p)
{
    memset(p, 0, sizeof *p);
    p->hdr = (chute_abi_header)CHUTE_ABI_HEADER(chute_sim_point);
    p->t_s = t;
    p->t_stage_s = t - r->t_stage0;
    p->load = (chute_sim_body){y[0], y[1], y[2], y[3]};
    p->pack = (chute_sim_body){y[4], y[5], y[6], y[7]};
    memcpy(p->aux, y + 8, sizeof p->aux);
    /* A trial step of the integrator may reach outside the atmosphere model:
     * the air at its edge there (the step is then rejected for its error);
     * an accepted point outside it fails the case (accepted_in_air). */
    double zl = clamp_altitude(y[1]), zp = clamp_altitude(y[5]);
    p->rho_load_kgm3 = chain_system_density(r->ch, zl);
    p->rho_pack_kgm3 = chain_system_density(r->ch, zp);
    if (!(p->rho_load_kgm3 > 0.0) || !(p->rho_pack_kgm3 > 0.0)) {
        char why[160];
        snprintf(why, sizeof why, "a body left the atmosphere model (altitude %.6g m or %.6g m)",
                 y[1], y[5]);
        fail(r, why);
        return -1;
    }
    return 0;
}

/* The stage's bodies at (t, y), checked; the point too. */
static int bodies_at(sim_run *r, double t, const double *y, chute_sim_point *p,
                     chute_sim_bodies *b)
{
    if (point_at(r, t, y, p) != 0)
        return -1;
    memset(b, 0, sizeof *b);
    b->hdr = (chute_abi_header)CHUTE_ABI_HEADER(chute_sim_bodies);
    char msg[300] = "";
    int rc = r->sim->bodies(r->self, p, b, msg, sizeof msg);
    msg[sizeof msg - 1] = '\0';
    if (rc != CHUTE_OK) {
        fail(r, msg[0] ? msg : "its bodies callback failed, giving no reason");
        return -1;
    }
    /* a held load's mass and drag area are not read */
    int ok = b->link >= CHUTE_SIM_TOGETHER && b->link <= CHUTE_SIM_LINE &&
             (r->held || (b->load_mass_kg > 0.0 && isfinite(b->load_mass_kg) &&
                          b->load_drag_area_m2 >= 0.0 && isfinite(b->load_drag_area_m2))) &&
             b->pack_mass_kg > 0.0 && isfinite(b->pack_mass_kg) &&
             b->pack_drag_area_m2 >= 0.0 && isfinite(b->pack_drag_area_m2) &&
             b->air_mass_kg >= 0.0 && isfinite(b->air_mass_kg) &&
             isfinite(b->air_mass_rate_kgs) &&
             (b->link != CHUTE_SIM_LINE ||
              (b->line_length_m > 0.0 && isfinite(b->line_length_m) &&
               b->line_stiffness_npm > 0.0 && isfinite(b->line_stiffness_npm) &&
               b->line_damping_nspm >= 0.0 && isfinite(b->line_damping_nspm))) &&
             (!b->event_name || isfinite(b->event));
    for (int k = 0; k < CHUTE_SIM_AUX; k++)
        ok = ok && isfinite(b->aux_rate[k]);
    if (!ok) {
        fail(r, "its bodies callback gave a link, mass, drag area, line or rate that is not "
                "finite or not physical (a mass at or below zero, a negative drag area)");
        return -1;
    }
    return 0;
}

/* The lines' tension at y (0 unless joined and stretched), and its rate term. */
static double tension_of(const chute_sim_bodies *b, const double *y)
{
    if (b->link != CHUTE_SIM_LINE)
        return 0.0;
    double dx = y[4] - y[0], dz = y[5] - y[1];
    double d = sqrt(dx * dx + dz * dz);
    if (!(d > b->line_length_m))
        return 0.0;
    double rate = (dx * (y[6] - y[2]) + dz * (y[7] - y[3])) / d;
    double t = b->line_stiffness_npm * (d - b->line_length_m) + b->line_damping_nspm * rate;
    return t > 0.0 ? t : 0.0;
}

/* Where the two fly as one (TOGETHER) once the lines are out: the force the
 * canopy's lines put on the load, |m_l a - (gravity and drag on the load)|,
 * a the one body's acceleration dydt (of derivs). */
static double together_tension(const sim_run *r, const chute_sim_bodies *b,
                               const chute_sim_point *p, const double *y, const double *dydt)
{
    if (b->link != CHUTE_SIM_TOGETHER || !r->lines_out || r->held)
        return 0.0;
    double vl = sqrt(y[2] * y[2] + y[3] * y[3]);
    double kl = 0.5 * p->rho_load_kgm3 * vl * b->load_drag_area_m2;
    double fx = b->load_mass_kg * dydt[2] + kl * y[2];
    double fz = b->load_mass_kg * dydt[3] + b->load_mass_kg * r->g + kl * y[3];
    return sqrt(fx * fx + fz * fz);
}

static int derivs(double t, const double y[], double dydt[], void *params)
{
    sim_run *r = params;
    chute_sim_point p;
    chute_sim_bodies b;
    if (bodies_at(r, t, y, &p, &b) != 0)
        return GSL_EBADFUNC;
    double vl = sqrt(y[2] * y[2] + y[3] * y[3]), vp = sqrt(y[6] * y[6] + y[7] * y[7]);
    dydt[0] = y[2];
    dydt[1] = y[3];
    dydt[4] = y[6];
    dydt[5] = y[7];
    if (b.link == CHUTE_SIM_TOGETHER && r->held) {
        dydt[2] = dydt[3] = dydt[6] = dydt[7] = 0.0; /* the pack in the aircraft */
        dydt[4] = y[2];
        dydt[5] = y[3];
    } else if (b.link == CHUTE_SIM_TOGETHER) {
        double m = b.load_mass_kg + b.pack_mass_kg, inertia = m + b.air_mass_kg;
        double k = 0.5 * p.rho_load_kgm3 * vl * (b.load_drag_area_m2 + b.pack_drag_area_m2);
        dydt[2] = (-k * y[2] - b.air_mass_rate_kgs * y[2]) / inertia;
        dydt[3] = (-m * r->g - k * y[3] - b.air_mass_rate_kgs * y[3]) / inertia;
        dydt[6] = dydt[2];
        dydt[7] = dydt[3];
        dydt[4] = y[2]; /* the pack rides with the load */
        dydt[5] = y[3];
    } else {
        double kl = 0.5 * p.rho_load_kgm3 * vl * b.load_drag_area_m2;
        double kp = 0.5 * p.rho_pack_kgm3 * vp * b.pack_drag_area_m2;
        double fxl = -kl * y[2], fzl = -b.load_mass_kg * r->g - kl * y[3];
        double fxp = -kp * y[6] - b.air_mass_rate_kgs * y[6];
        double fzp = -b.pack_mass_kg * r->g - kp * y[7] - b.air_mass_rate_kgs * y[7];
        double tension = tension_of(&b, y);
        if (tension > 0.0) {
            double dx = y[4] - y[0], dz = y[5] - y[1];
            double d = sqrt(dx * dx + dz * dz);
            fxl += tension * dx / d;
            fzl += tension * dz / d;
            fxp -= tension * dx / d;
            fzp -= tension * dz / d;
        }
        dydt[2] = r->held ? 0.0 : fxl / b.load_mass_kg;
        dydt[3] = r->held ? 0.0 : fzl / b.load_mass_kg;
        if (b.link == CHUTE_SIM_HELD) {
            dydt[6] = dydt[7] = 0.0; /* on at the aircraft's speed */
        } else {
            double inertia = b.pack_mass_kg + b.air_mass_kg;
            dydt[6] = fxp / inertia;
            dydt[7] = fzp / inertia;
        }
    }
    for (int k = 0; k < CHUTE_SIM_AUX; k++)
        dydt[8 + k] = b.aux_rate[k];
    for (int k = 0; k < DIM; k++)
        if (!isfinite(dydt[k])) {
            fail(r, "the equations of motion gave a rate that is not finite (a body's mass far "
                    "too small for the lines' stiffness, or a state that diverged)");
            return GSL_EBADFUNC;
        }
    return GSL_SUCCESS;
}

void sim_history_header(FILE *out, units_system us)
{
    if (us == UNITS_SI)
        fputs("t_s,x_load_m,z_load_m,v_load_ms,x_canopy_m,z_canopy_m,v_canopy_ms,tension_n,"
              "drag_area_m2,q_pa\n", out);
    else
        fputs("t_s,x_load_ft,z_load_ft,v_load_fts,x_canopy_ft,z_canopy_ft,v_canopy_fts,"
              "tension_lbf,drag_area_ft2,q_psf\n", out);
}

/* The link's tension at (t, y): the lines' where they are apart, the load's
 * share where the two fly as one; 0 where the lines are not out. */
static double link_tension(sim_run *r, double t, const double *y, const chute_sim_point *p,
                           const chute_sim_bodies *b)
{
    if (b->link != CHUTE_SIM_TOGETHER)
        return tension_of(b, y);
    double dydt[DIM];
    if (!r->lines_out || r->held || derivs(t, y, dydt, r) != GSL_SUCCESS)
        return 0.0;
    return together_tension(r, b, p, y, dydt);
}

static void history_row(sim_run *r, const sim_options *o, double t, const double *y,
                        const chute_sim_point *p, const chute_sim_bodies *b)
{
    /* a row a nanosecond after the last (steps shrink where a line goes
     * slack or taut) would print the same time: it is left out */
    if (!o->history || (r->hist_t >= 0.0 && !(t - r->hist_t >= 1e-9 * (1.0 + t))))
        return;
    r->hist_t = t;
    double fl = units_out_factor(o->us, CHUTE_DIM_LENGTH);
    double fv = units_out_factor(o->us, CHUTE_DIM_SPEED);
    double ff = units_out_factor(o->us, CHUTE_DIM_FORCE);
    double fa = units_out_factor(o->us, CHUTE_DIM_AREA);
    double vl = sqrt(y[2] * y[2] + y[3] * y[3]), vp = sqrt(y[6] * y[6] + y[7] * y[7]);
    double area = b->link == CHUTE_SIM_TOGETHER ? b->load_drag_area_m2 + b->pack_drag_area_m2
                                                : b->pack_drag_area_m2;
    double q = 0.5 * p->rho_pack_kgm3 * vp * vp;
    double tension = link_tension(r, t, y, p, b);
    /* a held load is the aircraft: its own path, not the held point's */
    double xl = r->held ? r->air_vx * t : y[0], zl = r->held ? r->air_z0 + r->air_vz * t : y[1];
    double xc = y[4], zc = y[5];
    if (b->link == CHUTE_SIM_TOGETHER && r->lines_out && !r->held && vl > 0.0) {
        /* one body: the canopy drawn trailing the load by the lines' length */
        xc = y[0] - r->trail_m * y[2] / vl;
        zc = y[1] - r->trail_m * y[3] / vl;
    }
    double v[10] = {t,      xl * fl, zl * fl, vl * fv, xc * fl, zc * fl, vp * fv,
                    tension * ff, area * fa, q * ff / fa};
    char buf[NUMFMT_G10_SIZE];
    for (int k = 0; k < 10; k++) {
        numfmt_g10(buf, v[k]);
        fputs(buf, o->history);
        fputc(k == 9 ? '\n' : ',', o->history);
    }
}

static void add_event(sim_result *res, const char *what, double t, const double *y,
                      const chute_sim_bodies *b)
{
    if (res->n_events == SIM_EVENTS)
        return;
    sim_event *e = &res->events[res->n_events++];
    e->t_s = t;
    e->z_load_m = y[1];
    e->v_load_ms = sqrt(y[2] * y[2] + y[3] * y[3]);
    e->v_pack_ms = sqrt(y[6] * y[6] + y[7] * y[7]);
    e->tension_n = tension_of(b, y);
    snprintf(e->what, sizeof e->what, "%s", what);
}

/* A sample of the tension for the peaks: its time, state and value. */
typedef struct tension_sample {
    double t, y[DIM], tension;
} tension_sample;

/* The tension at time tau between samples a and b (b the later), by one
 * re-integrated step from the one before tau; NaN where that fails. */
static double tension_between(sim_run *r, gsl_odeiv2_step *probe, gsl_odeiv2_system *sys,
                              const tension_sample *a, const tension_sample *b, double tau)
{
    const tension_sample *from = tau <= b->t ? a : b;
    double yt[DIM], yerr[DIM];
    memcpy(yt, from->y, sizeof yt);
    if (tau > from->t &&
        gsl_odeiv2_step_apply(probe, from->t, tau - from->t, yt, yerr, NULL, NULL, sys) !=
            GSL_SUCCESS)
        return NAN;
    chute_sim_point p;
    chute_sim_bodies bd;
    if (bodies_at(r, tau, yt, &p, &bd) != 0)
        return NAN;
    return link_tension(r, tau, yt, &p, &bd);
}

/* The peak of the tension between samples s[0] and s[2], whose middle one
 * is the largest of the three: golden-section search to LOCATE_S, on
 * re-integrated steps.  Its time into *t_peak. */
static double tension_peak(sim_run *r, gsl_odeiv2_step *probe, gsl_odeiv2_system *sys,
                           const tension_sample s[3], double *t_peak)
{
    const double k = 0.3819660112501051; /* 2 - the golden ratio */
    double lo = s[0].t, hi = s[2].t, best = s[1].tension, t_best = s[1].t;
    double x1 = lo + k * (hi - lo), x2 = hi - k * (hi - lo);
    /* the samples before and after x: s[0]-s[1] or s[1]-s[2] */
    double f1 = tension_between(r, probe, sys, x1 <= s[1].t ? &s[0] : &s[1], &s[x1 <= s[1].t ? 1 : 2], x1);
    double f2 = tension_between(r, probe, sys, x2 <= s[1].t ? &s[0] : &s[1], &s[x2 <= s[1].t ? 1 : 2], x2);
    for (int it = 0; it < 60 && hi - lo > LOCATE_S && isfinite(f1) && isfinite(f2); it++) {
        if (f1 >= f2) {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = lo + k * (hi - lo);
            f1 = tension_between(r, probe, sys, x1 <= s[1].t ? &s[0] : &s[1],
                                 &s[x1 <= s[1].t ? 1 : 2], x1);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = hi - k * (hi - lo);
            f2 = tension_between(r, probe, sys, x2 <= s[1].t ? &s[0] : &s[1],
                                 &s[x2 <= s[1].t ? 1 : 2], x2);
        }
        if (f1 > best) {
            best = f1;
            t_best = x1;
        }
        if (f2 > best) {
            best = f2;
            t_best = x2;
        }
    }
    *t_peak = t_best;
    return best;
}

/* The bodies and states a stage left in p, into y; -1 where one is not
 * finite. */
static int take_point(double *y, const chute_sim_point *p)
{
    double v[DIM] = {p->load.x_m, p->load.z_m, p->load.vx_ms, p->load.vz_ms,
                     p->pack.x_m, p->pack.z_m, p->pack.vx_ms, p->pack.vz_ms,
                     p->aux[0],   p->aux[1],   p->aux[2],     p->aux[3]};
    for (int k = 0; k < DIM; k++)
        if (!isfinite(v[k]))
            return -1;
    memcpy(y, v, sizeof v);
    return 0;
}

/* A peak of the tension as an event, in its place by time (the speeds and
 * the altitude those of the event before it: a peak is a force). */
static void add_peak_event(sim_result *res, const char *what, double t, double tension)
{
    if (res->n_events == SIM_EVENTS)
        return;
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

/* The stage's event at point p (y): recorded, then the stage's event
 * callback (none: the event ends the stage), whose changes to the bodies
 * and states go back into y.  CHUTE_OK with *ends, or a failing status with
 * why in err. */
static int stage_event(sim_run *r, sim_result *res, chute_sim_point *p, const chute_sim_bodies *b,
                       double t, double *y, const char *id, int *ends, char *err, size_t errlen)
{
    add_event(res, b->event_name, t, y, b);
    *ends = 1;
    if (!r->sim->event)
        return CHUTE_OK;
    char msg[300] = "";
    int rc = r->sim->event(r->self, p, ends, msg, sizeof msg);
    msg[sizeof msg - 1] = '\0';
    if (rc != CHUTE_OK) {
        snprintf(err, errlen, "%s: %s", id, msg[0] ? msg : "its event callback failed, giving no reason");
        return rc;
    }
    if (take_point(y, p) != 0) {
        snprintf(err, errlen, "%s: its event callback left a body's position or velocity, or a "
                              "state, not finite", id);
        return CHUTE_ERR_PHYSICS;
    }
    return CHUTE_OK;
}

static double path_angle(const double *y)
{
    return atan2(-y[3], y[2]) + 0.0; /* below the horizontal, of the load (no -0) */
}

int sim_case(chain *ch, const config_system *cs, double release_altitude_m,
             double landing_altitude_m, double v0_ms, const sim_options *o, sim_result *res,
             char *err, size_t errlen)
{
    memset(res, 0, sizeof *res);
    size_t n = chain_stage_count(ch);
    if (sim_check(ch, err, errlen) != 0)
        return CHUTE_ERR_INPUT;
    /* The closed form's hand-over to each stage (masses, drag areas), up to
     * the stage that opens the canopy: it and the stages after it begin
     * from the state it began with (its own closed form, and a failure of
     * it, such as a canopy that would not open above the ground, are not
     * the simulation's). */
    size_t stop = 0;
    while (stop < n && chain_stage_leaves(ch, stop) != CHUTE_PHASE_OPEN &&
           chain_stage_leaves(ch, stop) != CHUTE_PHASE_DOWN)
        stop++;
    chute_state before[CONFIG_MAX_CHAIN], closed;
    size_t reached = 0;
    char why[600];
    int crc = chain_run_capture(ch, stop, release_altitude_m, landing_altitude_m, v0_ms, before,
                                &reached, &closed, why, sizeof why);
    if (reached < (stop < n ? stop + 1 : n) || (stop < n && crc != CHUTE_OK)) {
        snprintf(err, errlen, "the closed form, which gives the stages their hand-over, "
                              "failed: %s", why);
        return crc != CHUTE_OK ? crc : CHUTE_ERR_INPUT;
    }
    if (stop < n) {
        memcpy(&closed, &before[stop], sizeof closed); /* (its conditions are const) */
        for (size_t i = stop + 1; i < n; i++)
            memcpy(&before[i], &closed, sizeof closed);
    }
    double gamma = cs->system.path_angle_rad;
    double y[DIM] = {0.0, release_altitude_m, v0_ms * cos(gamma), -v0_ms * sin(gamma),
                     0.0, release_altitude_m, v0_ms * cos(gamma), -v0_ms * sin(gamma),
                     0, 0, 0, 0};
    sim_run run = {.ch = ch, .g = isnan(o->gravity_ms2) ? G0 : o->gravity_ms2, .hist_t = -1.0,
                   .air_z0 = release_altitude_m, .air_vx = y[2], .air_vz = y[3]};
    gsl_odeiv2_system sys = {derivs, NULL, DIM, &run};
    sim_workspace *own = o->ws ? NULL : sim_workspace_new();
    sim_workspace *w = o->ws ? o->ws : own;
    if (!w) {
        snprintf(err, errlen, "out of memory for the integrator");
        return CHUTE_ERR_MEMORY;
    }
    gsl_odeiv2_step *step = w->step, *probe = w->probe;
    gsl_odeiv2_control *con = w->con;
    gsl_odeiv2_evolve *ev = w->ev;
    /* the tolerances of this case: y's, not its derivative's */
    gsl_odeiv2_control_init(con, o->abs_tol, o->rel_tol, 1.0, 0.0);
    gsl_odeiv2_step_reset(step);
    gsl_odeiv2_step_reset(probe);
    gsl_odeiv2_evolve_reset(ev);
    chute_state *st = &res->st;
    /* the conditions and the header; the results are the simulation's */
    memcpy(st, &closed, sizeof closed);
    st->have = 0;
    res->opens_above_ground = 1;
    double t = 0.0, h = 1e-3;
    int rc = CHUTE_OK, down = 0, prev_link = CHUTE_SIM_TOGETHER;
    /* F_s: the first peak of the tension after line stretch; F_o the largest
     * after it, to full open */
    int stretched = 0, fs_found = 0, opened = 0;
    double t_ls = NAN, v_s = NAN, rho_s = NAN, t_prev_tension = 0.0, f_s = 0.0, f_o = 0.0;
    double t_f_s_peak = NAN, t_f_o_peak = NAN;
    chute_sim_point p;
    chute_sim_bodies b;
    tension_sample samples[3]; /* the last three */
    size_t n_samples = 0;
    for (size_t i = 0; i < n && rc == CHUTE_OK && !down; i++) {
        n_samples = 0;
        run.sim = chain_stage_simulation(ch, i);
        run.self = chain_stage_self(ch, i);
        run.t_stage0 = t;
        /* The closed form flies this stage with the aircraft as the primary
         * body, at constant speed (set as the stage begins, or by the stage
         * itself: the extraction): so does the simulation. */
        run.held = before[i].primary_constant_speed ||
                   (i < stop && (i + 1 < n ? before[i + 1] : closed).primary_constant_speed);
        const char *id = chain_stage_id(ch, i);
        memset(y + 8, 0, CHUTE_SIM_AUX * sizeof(double));
        if (point_at(&run, t, y, &p) != 0) {
            rc = CHUTE_ERR_PHYSICS;
            break;
        }
        char msg[300] = "";
        int brc = run.sim->begin(run.self, &before[i], &p, msg, sizeof msg);
        msg[sizeof msg - 1] = '\0';
        if (brc != CHUTE_OK) {
            snprintf(err, errlen, "%s: %s", id, msg[0] ? msg : "its begin failed, giving no "
                                                               "reason");
            rc = brc;
            break;
        }
        if (take_point(y, &p) != 0) {
            snprintf(err, errlen, "%s: its begin left a body's position or velocity, or a "
                                  "state, not finite", id);
            rc = CHUTE_ERR_PHYSICS;
            break;
        }
        if (bodies_at(&run, t, y, &p, &b) != 0) {
            rc = CHUTE_ERR_PHYSICS;
            break;
        }
        if (b.link == CHUTE_SIM_TOGETHER && prev_link != CHUTE_SIM_TOGETHER) {
            /* the two become one: momentum kept (a held load's speed), at
             * the load */
            double ml = b.load_mass_kg, mp = b.pack_mass_kg + b.air_mass_kg;
            for (int k = 2; k < 4; k++)
                y[k] = y[k + 4] = run.held ? y[k] : (ml * y[k] + mp * y[k + 4]) / (ml + mp);
            run.trail_m = sqrt((y[4] - y[0]) * (y[4] - y[0]) + (y[5] - y[1]) * (y[5] - y[1]));
            y[4] = y[0];
            y[5] = y[1];
        }
        prev_link = b.link;
        if (i == 0) {
            history_row(&run, o, t, y, &p, &b); /* the release */
            add_event(res, "release", t, y, &b);
        }
        gsl_odeiv2_evolve_reset(ev);
        if (h > 1e-4)
            h = 1e-4; /* a new stage may be stiffer: its first step is small */
        double g_prev = b.event_name ? b.event : -1.0;
        double ground_prev = landing_altitude_m - y[1];
        int ended = 0, at_once = b.event_name && b.event >= 0.0;
        while (!ended && rc == CHUTE_OK) {
            if (at_once) {
                /* the stage's event is due where it begins */
                at_once = 0;
                int ends;
                if ((rc = stage_event(&run, res, &p, &b, t, y, id, &ends, err, errlen)) != CHUTE_OK)
                    break;
                if (ends) {
                    ended = 1;
                    break;
                }
                if (bodies_at(&run, t, y, &p, &b) != 0) {
                    snprintf(err, errlen, "%s: %s", id, run.why);
                    rc = CHUTE_ERR_PHYSICS;
                    break;
                }
                g_prev = b.event_name && b.event < 0.0 ? b.event : -1.0;
                continue;
            }
            double t0 = t, y0[DIM];
            memcpy(y0, y, sizeof y0);
            int s = gsl_odeiv2_evolve_apply(ev, con, step, &sys, &t, MAX_TIME_S, &h, y);
            res->n_steps++;
            if (s != GSL_SUCCESS || run.failed) {
                snprintf(err, errlen, "%s: %s", id,
                         run.failed ? run.why : "the integration failed (no step size kept its error within the tolerance)");
                rc = run.failed ? CHUTE_ERR_PHYSICS : CHUTE_ERR_NUMERIC;
                break;
            }
            if (t >= MAX_TIME_S) {
                snprintf(err, errlen, "%s: the stage had not ended %.6g s after release: its "
                                      "event never came", id, t);
                rc = CHUTE_ERR_NUMERIC;
                break;
            }
            if (res->n_steps > (o->max_steps ? o->max_steps : MAX_STEPS)) {
                snprintf(err, errlen, "%s: the integration took %zu steps to %.6g s after "
                                      "release without ending the stage (a tolerance too tight "
                                      "for the stiffness of the lines: try --tolerance 1e-8)",
                         id, res->n_steps, t);
                rc = CHUTE_ERR_NUMERIC;
                break;
            }
            for (int k = 0; k < DIM; k++)
                if (!isfinite(y[k])) {
                    snprintf(err, errlen, "%s: the integration diverged at %.6g s (a state "
                                          "not finite)", id, t);
                    rc = CHUTE_ERR_NUMERIC;
                    break;
                }
            if (rc != CHUTE_OK)
                break;
            if (!(y[1] >= CHUTE_ATMOSPHERE_MIN_M && y[1] <= CHUTE_ATMOSPHERE_MAX_M &&
                  y[5] >= CHUTE_ATMOSPHERE_MIN_M && y[5] <= CHUTE_ATMOSPHERE_MAX_M)) {
                snprintf(err, errlen, "%s: a body left the atmosphere model (-5 km to 86 km) at "
                                      "%.6g s (the load at %.6g m, the canopy at %.6g m)", id, t,
                         y[1], y[5]);
                rc = CHUTE_ERR_PHYSICS;
                break;
            }
            if (bodies_at(&run, t, y, &p, &b) != 0) {
                snprintf(err, errlen, "%s: %s", id, run.why);
                rc = CHUTE_ERR_PHYSICS;
                break;
            }
            double g_now = b.event_name ? b.event : -1.0, ground_now = landing_altitude_m - y[1];
            int cross_stage = b.event_name && g_prev < 0.0 && g_now >= 0.0;
            int cross_ground = ground_prev < 0.0 && ground_now >= 0.0;
            if (cross_stage || cross_ground) {
                /* Bisection on one re-integrated step from (t0, y0): the
                 * earliest time either function has risen through zero. */
                double lo = 0.0, hi = t - t0, yt[DIM], yerr[DIM];
                int ground_first = cross_ground;
                while (hi - lo > LOCATE_S) {
                    double mid = 0.5 * (lo + hi);
                    memcpy(yt, y0, sizeof yt);
                    if (gsl_odeiv2_step_apply(probe, t0, mid, yt, yerr, NULL, NULL, &sys) !=
                            GSL_SUCCESS ||
                        bodies_at(&run, t0 + mid, yt, &p, &b) != 0)
                        break;
                    int gs = b.event_name && g_prev < 0.0 && b.event >= 0.0;
                    int gg = ground_prev < 0.0 && landing_altitude_m - yt[1] >= 0.0;
                    if (gs || gg) {
                        hi = mid;
                        ground_first = gg;
                    } else {
                        lo = mid;
                    }
                }
                memcpy(yt, y0, sizeof yt);
                if (run.failed ||
                    gsl_odeiv2_step_apply(probe, t0, hi, yt, yerr, NULL, NULL, &sys) !=
                        GSL_SUCCESS ||
                    bodies_at(&run, t0 + hi, yt, &p, &b) != 0) {
                    snprintf(err, errlen, "%s: locating its event: %s", id,
                             run.failed ? run.why : "the step failed");
                    rc = CHUTE_ERR_NUMERIC;
                    break;
                }
                t = t0 + hi;
                memcpy(y, yt, sizeof yt);
                gsl_odeiv2_evolve_reset(ev);
                cross_ground = ground_first;
                cross_stage = !ground_first;
            }
            /* The tension's peaks: each local maximum of the samples found
             * between its neighbours by golden-section search.  F_s is the
             * first after line stretch, F_o the largest after it, to full
             * open; a stage's peak the largest in it. */
            double tension = link_tension(&run, t, y, &p, &b);
            if (cross_stage || cross_ground) {
                n_samples = 0; /* the samples restart at an event */
            }
            tension_sample *cur = &samples[n_samples < 3 ? n_samples : 2];
            if (n_samples == 3) {
                samples[0] = samples[1];
                samples[1] = samples[2];
            }
            cur->t = t;
            memcpy(cur->y, y, sizeof cur->y);
            cur->tension = tension;
            if (n_samples < 3)
                n_samples++;
            double peak = NAN, t_peak = NAN;
            if (n_samples == 3 && samples[1].tension > 0.0 &&
                samples[1].tension >= samples[0].tension && samples[1].tension > samples[2].tension) {
                peak = tension_peak(&run, probe, &sys, samples, &t_peak);
                if (run.failed) {
                    snprintf(err, errlen, "%s: %s", id, run.why);
                    rc = CHUTE_ERR_PHYSICS;
                    break;
                }
            }
            if (!(peak > tension)) {
                peak = tension; /* the sample itself, where it is the larger */
                t_peak = t;
            }
            if (peak > res->peak_tension_n[i]) {
                res->peak_tension_n[i] = peak;
                res->t_peak_tension_s[i] = t_peak;
            }
            if (stretched && !opened) {
                if (!fs_found) {
                    if (n_samples == 3 && samples[1].tension > samples[2].tension &&
                        samples[1].tension >= samples[0].tension && samples[1].tension > 0.0) {
                        f_s = peak;
                        t_f_s_peak = t_peak;
                        fs_found = 1;
                    }
                    t_prev_tension = tension > t_prev_tension ? tension : t_prev_tension;
                } else if (peak > f_o) {
                    f_o = peak;
                    t_f_o_peak = t_peak;
                }
            }
            history_row(&run, o, t, y, &p, &b);
            g_prev = b.event_name ? b.event : -1.0;
            ground_prev = landing_altitude_m - y[1];
            if (cross_ground) {
                add_event(res, opened ? "the load on the ground" : "the load on the ground "
                                                                    "before full open",
                          t, y, &b);
                down = 1;
                break;
            }
            if (cross_stage) {
                int ends;
                if ((rc = stage_event(&run, res, &p, &b, t, y, id, &ends, err, errlen)) != CHUTE_OK)
                    break;
                if (ends) {
                    ended = 1;
                } else {
                    gsl_odeiv2_evolve_reset(ev);
                    if (bodies_at(&run, t, y, &p, &b) != 0) {
                        snprintf(err, errlen, "%s: %s", id, run.why);
                        rc = CHUTE_ERR_PHYSICS;
                        break;
                    }
                    g_prev = b.event_name ? b.event : -1.0;
                    if (!(g_prev < 0.0))
                        g_prev = -1.0; /* the stage's next event, from below */
                }
            }
        }
        if (rc != CHUTE_OK)
            break;
        int leaves = chain_stage_leaves(ch, i);
        if (ended && leaves >= CHUTE_PHASE_LINE_STRETCH)
            run.lines_out = 1;
        if (ended && leaves == CHUTE_PHASE_LINE_STRETCH && !stretched) {
            stretched = 1;
            t_ls = t;
            v_s = sqrt(y[2] * y[2] + y[3] * y[3]);
            rho_s = p.rho_load_kgm3;
            res->angle_line_stretch_rad = path_angle(y);
            st->t_dt_s = t;
            st->v_s_ms = v_s;
            st->have |= CHUTE_HAVE_T_DT | CHUTE_HAVE_V_S;
        }
        if (ended && leaves == CHUTE_PHASE_OPEN && !opened) {
            if (stretched && !fs_found && t_prev_tension > 0.0) {
                /* the tension rose to full open without a first peak: one
                 * load, the snatch and the opening force alike */
                f_s = f_o = t_prev_tension;
                fs_found = 1;
            }
            opened = 1;
            /* a held load is the aircraft, whose velocity never changed
             * (the held point may have moved to an extraction line's end) */
            res->altitude_loss_m = run.held ? -y[3] * t + 0.0 : release_altitude_m - y[1];
            res->angle_open_rad = path_angle(y);
            st->t_o_s = t;
            st->have |= CHUTE_HAVE_T_O;
            if (stretched) {
                st->t_f_s = t - t_ls;
                st->have |= CHUTE_HAVE_T_F;
            }
        }
        if (ended && leaves == CHUTE_PHASE_DOWN)
            down = 1;
    }
    if (rc == CHUTE_OK) {
        if (!opened) {
            /* no full open: no altitude lost to it; the time down is the
             * ground's, the speed there no rate of descent */
            res->opens_above_ground = 0;
            res->altitude_loss_m = NAN;
            res->angle_open_rad = NAN;
            if (down) {
                st->t_t_s = t;
                st->have |= CHUTE_HAVE_T_T;
            }
        }
        if (down && opened) {
            st->t_t_s = t;
            st->v_e_ms = sqrt(y[2] * y[2] + y[3] * y[3]);
            st->have |= CHUTE_HAVE_T_T | CHUTE_HAVE_V_E;
        }
        if (stretched && !fs_found && t_prev_tension > 0.0)
            f_s = t_prev_tension; /* rising to the end: its last value */
        if (stretched && f_s > 0.0) {
            st->f_s_n = f_s;
            st->have |= CHUTE_HAVE_F_S;
        }
        if (stretched && f_s > 0.0 && isfinite(t_f_s_peak))
            add_peak_event(res, "snatch force (first peak of the line tension)", t_f_s_peak, f_s);
        /* F_o: to full open, or to the ground where the canopy did not open
         * before it (a load the lines carried all the same) */
        if (stretched && f_o > 0.0 && isfinite(t_f_o_peak))
            add_peak_event(res, opened ? "opening force (largest peak of the line tension)"
                                       : "largest peak of the line tension (not open before "
                                         "the ground)",
                           t_f_o_peak, f_o);
        if (stretched && f_o > 0.0) {
            st->f_o_n = f_o;
            st->have |= CHUTE_HAVE_F_O;
            double cds = cs->system.cd0 * M_PI * 0.25 * cs->system.nominal_diameter_m *
                         cs->system.nominal_diameter_m;
            double q = 0.5 * rho_s * v_s * v_s;
            st->x_factor = cds > 0.0 && q > 0.0 ? f_o / (cds * q) : NAN;
            if (!isfinite(st->x_factor))
                st->have &= ~(unsigned)CHUTE_HAVE_F_O;
        }
        st->phase = down ? CHUTE_PHASE_DOWN : opened ? CHUTE_PHASE_OPEN : st->phase;
        st->t_s = t;
        res->t_end_s = t;
        res->load_end = (chute_sim_body){y[0], y[1], y[2], y[3]};
        res->pack_end = (chute_sim_body){y[4], y[5], y[6], y[7]};
    }
    sim_workspace_free(own);
    if (rc != CHUTE_OK)
        st->have = 0;
    return rc;
}
