#include "engine/simulate.h"

#include "engine/sim_model.h"
#include "engine/sim_peaks.h"

#include "system/materials.h"
#include "base/text.h"

#include "chuteperf/physics.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define G0 9.80665         /* standard gravity, m/s^2 */
#define MAX_TIME_S 1.0e5   /* a case that has not ended by then has failed */
#define MAX_STEPS 1000000  /* nor in this many steps (--max-steps) */
#define MAX_EVENTS 10000   /* nor after this many events of its stages */
/* A stage that has taken this many explicit steps is stiff (a light body
 * with a large drag area, lines far stiffer than its time scale): on from
 * there GSL's implicit Bulirsch-Stoer (Bader and Deuflhard's semi-implicit
 * extrapolation, gsl_odeiv2_step_bsimp) with a Jacobian by finite
 * differences.  Every shipped system ends each stage in far fewer. */
#define STIFF_AFTER 20000

struct sim_workspace {
    gsl_odeiv2_step *step, *probe; /* the integration's, and the event location's */
    gsl_odeiv2_step *stiff, *stiff_probe; /* the same for a stiff stage (bsimp) */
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
    if (w->stiff)
        gsl_odeiv2_step_free(w->stiff);
    if (w->stiff_probe)
        gsl_odeiv2_step_free(w->stiff_probe);
    free(w);
}

sim_workspace *sim_workspace_new(void)
{
    sim_workspace *w = calloc(1, sizeof *w);
    if (!w)
        return NULL;
    w->step = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, DIM);
    w->probe = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, DIM);
    w->stiff = gsl_odeiv2_step_alloc(gsl_odeiv2_step_bsimp, DIM);
    w->stiff_probe = gsl_odeiv2_step_alloc(gsl_odeiv2_step_bsimp, DIM);
    w->con = gsl_odeiv2_control_y_new(1e-9, 1e-10);
    w->ev = gsl_odeiv2_evolve_alloc(DIM);
    if (!w->step || !w->probe || !w->stiff || !w->stiff_probe || !w->con || !w->ev) {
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

int sim_model_warnings(const config_system *cs, FILE *out)
{
    int n = 0;
    char path[512];
    snprintf(path, sizeof path, "%s", cs->path);
    text_sanitize(path, 0);
    if (cs->line_damping_estimated) {
        const line_material *m = line_material_at(cs->line_material);
        fprintf(out, "chuteperf: warning: %s: [lines] material %s: its hysteresis %.2f (the "
                     "lines' damping ratio %.4f) is an estimate, not a measured value "
                     "(docs/simulation.md): give [lines] hysteresis or damping_ratio from a "
                     "test of your lines; F_s and f_max (the margins' load) depend on it\n",
                path, m ? m->id : "?", m ? m->hysteresis : NAN, cs->system.line_damping_ratio);
        n++;
    }
    const chute_canopy_constants *c = &cs->canopy;
    if (!isfinite(c->added_mass_coefficient.value) || !isfinite(c->projected_diameter_ratio.value)) {
        char id[128];
        snprintf(id, sizeof id, "%s", c->id ? c->id : "?");
        text_sanitize(id, 0);
        fprintf(out, "chuteperf: warning: %s: [canopy] type %s gives no %s: the air the canopy "
                     "encloses is not counted in the simulation; give [canopy] %s "
                     "(docs/simulation.md)\n",
                path, id,
                !isfinite(c->added_mass_coefficient.value) ? "added-mass coefficient k_a"
                                                            : "projected diameter ratio D_p/D_o",
                !isfinite(c->added_mass_coefficient.value) ? "added_mass_coefficient"
                                                            : "projected_diameter_ratio");
        n++;
    }
    return n;
}

static void history_row(sim_run *r, const sim_options *o, double t, const double *y,
                        const chute_sim_point *p, const chute_sim_bodies *b)
{
    /* a row a nanosecond after the last (steps shrink where a line goes
     * slack or taut) would print the same time: it is left out */
    if (!o->history || (r->hist_t >= 0.0 && !(t - r->hist_t >= 1e-9 * (1.0 + t))))
        return;
    r->hist_t = t;
    double vl = sqrt(y[2] * y[2] + y[3] * y[3]), vp = sqrt(y[6] * y[6] + y[7] * y[7]);
    double area = b->link == CHUTE_SIM_TOGETHER ? b->load_drag_area_m2 + b->pack_drag_area_m2
                                                : b->pack_drag_area_m2;
    double q = 0.5 * p->rho_pack_kgm3 * vp * vp;
    double tension = sim_link_tension(r, t, y, p, b);
    /* a held load is the aircraft: its own path, not the held point's */
    double xl = r->held ? r->air_vx * t : y[0], zl = r->held ? r->air_z0 + r->air_vz * t : y[1];
    double xc = y[4], zc = y[5];
    if (b->link == CHUTE_SIM_TOGETHER && r->lines_out && !r->held && vl > 0.0) {
        /* one body: the canopy drawn trailing the load by the lines' length */
        xc = y[0] - r->trail_m * y[2] / vl;
        zc = y[1] - r->trail_m * y[3] / vl;
    }
    /* a held load's velocity is the aircraft's */
    double vxl = r->held ? r->air_vx : y[2], vzl = r->held ? r->air_vz : y[3];
    double v[SIM_HISTORY_COLUMNS] = {t,  xl, zl,      vl,  xc,  zc,  vp,
                                     tension, area, q, vxl, vzl, y[6], y[7]};
    o->history(o->history_ctx, v);
}

static void add_event(sim_result *res, const char *what, double t, const double *y,
                      double tension)
{
    if (res->n_events == SIM_EVENTS) {
        res->events_dropped++;
        return;
    }
    sim_event *e = &res->events[res->n_events++];
    e->t_s = t;
    e->z_load_m = y[1];
    e->v_load_ms = sqrt(y[2] * y[2] + y[3] * y[3]);
    e->v_pack_ms = sqrt(y[6] * y[6] + y[7] * y[7]);
    e->tension_n = tension;
    snprintf(e->what, sizeof e->what, "%s", what);
}

/* The stage's event at point p (y): recorded, then the stage's event
 * callback (none: the event ends the stage), whose changes to the bodies
 * and states go back into y.  CHUTE_OK with *ends, or a failing status with
 * why in err. */
static int stage_event(sim_run *r, sim_result *res, chute_sim_point *p, const chute_sim_bodies *b,
                       double t, double *y, double tension, const char *id, int *ends,
                       char *err, size_t errlen)
{
    add_event(res, b->event_name, t, y, tension);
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
    if (sim_take_point(y, p) != 0) {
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

/* Where the canopy is first fully open: the stage's full-open event (it
 * goes on through an over-inflation), or the end of the stage that opens it. */
typedef struct open_point {
    double t_s, t_f_s, altitude_loss_m, angle_rad;
} open_point;

static void open_at(open_point *o, const sim_run *r, double t, const double *y, double t_ls,
                    int stretched, double release_altitude_m)
{
    o->t_s = t;
    o->t_f_s = stretched ? t - t_ls : NAN;
    /* a held load is the aircraft, whose velocity never changed (the held
     * point may have moved to an extraction line's end) */
    o->altitude_loss_m = r->held ? -r->air_vz * t + 0.0 : release_altitude_m - y[1];
    o->angle_rad = path_angle(y);
}

/* A case in flight: the state sim_case's phases share. */
typedef struct sim_flight {
    chain *ch;
    const config_system *cs;
    const sim_options *o;
    sim_result *res;
    chute_state *st;
    char *err;
    size_t errlen;
    double release_altitude_m, landing_altitude_m;
    size_t n, stop; /* the stages; the first that opens the canopy (n: none) */
    chute_state before[CONFIG_MAX_CHAIN], closed; /* the closed form's hand-over */
    sim_run run;
    gsl_odeiv2_system sys;
    sim_workspace *w;
    gsl_odeiv2_step *step, *probe;
    gsl_odeiv2_control *con;
    gsl_odeiv2_evolve *ev;
    double y[DIM], t, h;
    int rc, down, prev_link;
    int stretched, opened, open_seen;
    double f_o, t_f_o; /* the rigid lines' largest load of the opening */
    double f_window, t_window; /* the lines' largest tension in the opening */
    /* the lines' largest tension of all after line stretch, a local maximum
     * or not (a line that goes taut at once jumps to its largest), and each
     * reefed stage's window's */
    double f_all, t_all, win_max[SIM_REEF_WINDOWS];
    double v_s, rho_s, t_ls;
    open_point oa;
    peak_log pk;
    chute_sim_point p;
    chute_sim_bodies b;
    tension_sample samples[3]; /* the last three of the stage */
    size_t n_samples;
    size_t n_stage_events;
    /* the stage being flown: its id, the phase it leaves, its steps, the
     * retries of the step being taken, its event function and the ground's
     * at the last sample */
    const char *id;
    int leaves;
    size_t stage_steps;
    int retries;
    double g_prev, ground_prev;
} sim_flight;

/* The stage's bodies callback failed (why in run): the case's error. */
static int physics_failed(sim_flight *f)
{
    snprintf(f->err, f->errlen, "%s: %s", f->id, f->run.why);
    return f->rc = CHUTE_ERR_PHYSICS;
}

/* The stage's bodies at the case's (t, y), the two joined where the stage
 * joins them. */
static int bodies_joined(sim_flight *f)
{
    if (sim_bodies_at(&f->run, f->t, f->y, &f->p, &f->b) != 0)
        return physics_failed(f);
    if (f->b.link == CHUTE_SIM_TOGETHER && f->prev_link != CHUTE_SIM_TOGETHER)
        sim_join_bodies(&f->run, &f->b, f->y);
    f->prev_link = f->b.link;
    return CHUTE_OK;
}

/* The closed form's hand-over to each stage (masses, drag areas), up to
 * the stage that opens the canopy: it and the stages after it begin
 * from the state it began with (its own closed form, and a failure of
 * it, such as a canopy that would not open above the ground, are not
 * the simulation's). */
static int hand_over(sim_flight *f, double v0_ms)
{
    size_t n = f->n, stop = 0;
    while (stop < n && chain_stage_leaves(f->ch, stop) != CHUTE_PHASE_OPEN &&
           chain_stage_leaves(f->ch, stop) != CHUTE_PHASE_DOWN)
        stop++;
    f->stop = stop;
    size_t reached = 0;
    char why[600];
    int crc = chain_run_capture(f->ch, stop, f->release_altitude_m, f->landing_altitude_m, v0_ms,
                                f->before, &reached, &f->closed, why, sizeof why);
    if (reached < (stop < n ? stop + 1 : n) || (stop < n && crc != CHUTE_OK)) {
        snprintf(f->err, f->errlen, "the closed form, which gives the stages their hand-over, "
                                    "failed: %s", why);
        return crc != CHUTE_OK ? crc : CHUTE_ERR_INPUT;
    }
    if (stop < n) {
        memcpy(&f->closed, &f->before[stop], sizeof f->closed); /* (its conditions are const) */
        for (size_t i = stop + 1; i < n; i++)
            memcpy(&f->before[i], &f->closed, sizeof f->closed);
    }
    return CHUTE_OK;
}

/* The bodies at release, together at v0 along the path; the integrator's
 * objects reset to the case's tolerances; the results as they begin. */
static void case_begin(sim_flight *f, double v0_ms)
{
    const sim_options *o = f->o;
    double gamma = f->cs->system.path_angle_rad, z0 = f->release_altitude_m;
    double y[DIM] = {0.0, z0, v0_ms * cos(gamma), -v0_ms * sin(gamma),
                     0.0, z0, v0_ms * cos(gamma), -v0_ms * sin(gamma),
                     0, 0, 0, 0, 0};
    memcpy(f->y, y, sizeof y);
    f->run = (sim_run){.ch = f->ch, .g = isnan(o->gravity_ms2) ? G0 : o->gravity_ms2,
                       .hist_t = -1.0, .air_z0 = z0, .air_vx = y[2], .air_vz = y[3]};
    f->sys = (gsl_odeiv2_system){sim_derivs, sim_jacobian, DIM, &f->run};
    f->step = f->w->step;
    f->probe = f->w->probe;
    f->con = f->w->con;
    f->ev = f->w->ev;
    /* the tolerances of this case: y's, not its derivative's */
    gsl_odeiv2_control_init(f->con, o->abs_tol, o->rel_tol, 1.0, 0.0);
    gsl_odeiv2_step_reset(f->step);
    gsl_odeiv2_step_reset(f->probe);
    gsl_odeiv2_evolve_reset(f->ev);
    f->st = &f->res->st;
    /* the conditions and the header; the results are the simulation's */
    memcpy(f->st, &f->closed, sizeof f->closed);
    f->st->have = 0;
    f->res->opens_above_ground = 1;
    f->t = 0.0;
    f->h = 1e-3;
    f->rc = CHUTE_OK;
    f->prev_link = CHUTE_SIM_TOGETHER;
    f->t_f_o = f->t_window = f->t_all = f->v_s = f->rho_s = f->t_ls = NAN;
    f->pk = (peak_log){.p = f->res->peaks, .n = &f->res->n_peaks,
                       .dropped = &f->res->peaks_dropped, .valley = INFINITY, .rigid = NAN};
}

/* Stage i begins: its begin callback at the case's point, its bodies, the
 * release's row and event for the first. */
static int stage_begin(sim_flight *f, size_t i)
{
    sim_run *run = &f->run;
    double *y = f->y;
    f->n_samples = 0;
    /* each stage begins with the explicit stepper */
    f->stage_steps = 0;
    f->retries = 0;
    f->step = f->w->step;
    f->probe = f->w->probe;
    run->sim = chain_stage_simulation(f->ch, i);
    run->self = chain_stage_self(f->ch, i);
    run->stage = i;
    run->name_ok = NULL;
    run->t_stage0 = f->t;
    /* The closed form flies this stage with the aircraft as the primary
     * body, at constant speed (set as the stage begins, or by the stage
     * itself: the extraction): so does the simulation. */
    run->held = f->before[i].primary_constant_speed ||
                (i < f->stop &&
                 (i + 1 < f->n ? f->before[i + 1] : f->closed).primary_constant_speed);
    const char *id = f->id = chain_stage_id(f->ch, i);
    memset(y + 8, 0, CHUTE_SIM_AUX * sizeof(double));
    y[AIR_DIST] = 0.0;
    if (sim_point_at(run, f->t, y, &f->p) != 0)
        return f->rc = CHUTE_ERR_PHYSICS;
    char msg[300] = "";
    int brc = run->sim->begin(run->self, &f->before[i], &f->p, msg, sizeof msg);
    msg[sizeof msg - 1] = '\0';
    if (brc != CHUTE_OK) {
        snprintf(f->err, f->errlen, "%s: %s", id, msg[0] ? msg : "its begin failed, giving no "
                                                                 "reason");
        return f->rc = brc;
    }
    if (sim_take_point(y, &f->p) != 0) {
        snprintf(f->err, f->errlen, "%s: its begin left a body's position or velocity, or a "
                                    "state, not finite", id);
        return f->rc = CHUTE_ERR_PHYSICS;
    }
    if (bodies_joined(f) != CHUTE_OK)
        return f->rc;
    if (i == 0) {
        history_row(run, f->o, f->t, y, &f->p, &f->b); /* the release */
        add_event(f->res, "release", f->t, y, 0.0);
    }
    gsl_odeiv2_evolve_reset(f->ev);
    if (f->h > 1e-4)
        f->h = 1e-4; /* a new stage may be stiffer: its first step is small */
    f->g_prev = f->b.event_name ? f->b.event : -1.0;
    f->ground_prev = f->landing_altitude_m - y[1];
    f->leaves = chain_stage_leaves(f->ch, i);
    return CHUTE_OK;
}

/* The stage's event at the case's point (the tension rising into it where
 * rising): recorded and its callback called (*ends: it ended the stage),
 * then what it means for the peaks, the reefed windows and full open. */
static int event_at(sim_flight *f, double tension, int rising, int *ends)
{
    int kind = f->b.event_kind;
    if ((f->rc = stage_event(&f->run, f->res, &f->p, &f->b, f->t, f->y, tension, f->id, ends,
                             f->err, f->errlen)) != CHUTE_OK)
        return f->rc;
    if (f->stretched)
        sim_peak_event(&f->pk, f->t, tension, rising, *ends && f->leaves == CHUTE_PHASE_OPEN,
                       !*ends, kind);
    if (!*ends && kind == CHUTE_SIM_EVENT_DISREEF && f->stretched && !f->opened)
        sim_reef_cut(f->res, tension);
    if (!*ends && kind == CHUTE_SIM_EVENT_FULL_OPEN && !f->open_seen) {
        open_at(&f->oa, &f->run, f->t, f->y, f->t_ls, f->stretched, f->release_altitude_m);
        f->open_seen = 1;
    }
    return CHUTE_OK;
}

/* The stage's event due where it begins: 1 where it ends the stage. */
static int event_at_begin(sim_flight *f)
{
    int ends;
    double tension = sim_link_tension(&f->run, f->t, f->y, &f->p, &f->b);
    if (event_at(f, tension, 0, &ends) != CHUTE_OK)
        return 0;
    if (ends)
        return 1;
    if (bodies_joined(f) != CHUTE_OK)
        return 0;
    f->g_prev = f->b.event_name && f->b.event < 0.0 ? f->b.event : -1.0;
    return 0;
}

/* stiff: the implicit stepper from here on in the stage */
static void go_stiff(sim_flight *f)
{
    f->step = f->w->stiff;
    f->probe = f->w->stiff_probe;
    gsl_odeiv2_step_reset(f->step);
    gsl_odeiv2_step_reset(f->probe);
    gsl_odeiv2_evolve_reset(f->ev);
    f->res->stiff_stages++;
}

/* One step of the integrator: 0 taken, 1 to be retried shorter, -1 failed
 * (f->rc). */
static int integrate_step(sim_flight *f)
{
    sim_run *run = &f->run;
    run->trial = 1;
    run->trial_failed = 0;
    int s = gsl_odeiv2_evolve_apply(f->ev, f->con, f->step, &f->sys, &f->t, MAX_TIME_S, &f->h,
                                    f->y);
    run->trial = 0;
    f->res->n_steps++;
    if (s == GSL_EBADFUNC && run->trial_failed && !run->failed) {
        /* the step's fault: t and y are as they were; a shorter one */
        if (++f->retries > 60) {
            snprintf(f->err, f->errlen, "%s: %s (at %.6g s, no shorter step helped)", f->id,
                     run->trial_why, f->t);
            f->rc = CHUTE_ERR_NUMERIC;
            return -1;
        }
        f->h *= 0.25;
        gsl_odeiv2_evolve_reset(f->ev);
        return 1;
    }
    f->retries = 0;
    if (s != GSL_SUCCESS || run->failed) {
        if (run->failed)
            snprintf(f->err, f->errlen, "%s: %s", f->id, run->why);
        else
            snprintf(f->err, f->errlen, "%s: the integration failed at %.6g s: no step size "
                                        "kept its error within the tolerance (the equations "
                                        "are not smooth enough there for it, as where a "
                                        "growth exponent below 2/3 takes in air at an "
                                        "unbounded rate as the filling begins: a looser "
                                        "--tolerance may pass it)", f->id, f->t);
        f->rc = run->failed ? CHUTE_ERR_PHYSICS : CHUTE_ERR_NUMERIC;
        return -1;
    }
    return 0;
}

/* The step taken, within the case's time and steps, finite, in the
 * atmosphere model; the stage's bodies there. */
static int step_checks(sim_flight *f)
{
    const double *y = f->y;
    double t = f->t;
    if (t >= MAX_TIME_S) {
        snprintf(f->err, f->errlen, "%s: the stage had not ended %.6g s after release: its "
                                    "event never came", f->id, t);
        return f->rc = CHUTE_ERR_NUMERIC;
    }
    if (f->res->n_steps > (f->o->max_steps ? f->o->max_steps : MAX_STEPS)) {
        snprintf(f->err, f->errlen, "%s: the integration took %zu steps to %.6g s after "
                                    "release without ending the stage (the case's budget, "
                                    "--max-steps; a tolerance too tight for the system's "
                                    "stiffness: try --tolerance 1e-8)",
                 f->id, f->res->n_steps, t);
        return f->rc = CHUTE_ERR_NUMERIC;
    }
    for (int k = 0; k < DIM; k++)
        if (!isfinite(y[k])) {
            snprintf(f->err, f->errlen, "%s: the integration diverged at %.6g s (a state "
                                        "not finite)", f->id, t);
            return f->rc = CHUTE_ERR_NUMERIC;
        }
    double lo, hi;
    const char *air;
    chain_air_span(f->run.ch, &lo, &hi, &air);
    if (!(y[1] >= lo && y[1] <= hi && y[5] >= lo && y[5] <= hi)) {
        char span[80];
        if (lo == CHUTE_ATMOSPHERE_MIN_M && hi == CHUTE_ATMOSPHERE_MAX_M)
            snprintf(span, sizeof span, "-5 km to 86 km");
        else
            snprintf(span, sizeof span, "%.6g m to %.6g m", lo, hi);
        snprintf(f->err, f->errlen, "%s: a body left %s (%s) at %.6g s (the load at %.6g m, the "
                                    "canopy at %.6g m)", f->id, air, span, t, y[1], y[5]);
        return f->rc = CHUTE_ERR_PHYSICS;
    }
    if (sim_bodies_at(&f->run, t, y, &f->p, &f->b) != 0)
        return physics_failed(f);
    return CHUTE_OK;
}

/* The step from (t0, y0) crossed the stage's event or the ground: the case
 * put at the earliest crossing; *ground (in: the ground was crossed) 1
 * where it is the ground's. */
static int locate_event(sim_flight *f, double t0, const double *y0, int *ground)
{
    /* Bisection on one re-integrated step from (t0, y0): the
     * earliest time either function has risen through zero. */
    double lo = 0.0, hi = f->t - t0, yt[DIM], yerr[DIM];
    int ground_first = *ground;
    while (hi - lo > LOCATE_S) {
        double mid = 0.5 * (lo + hi);
        memcpy(yt, y0, sizeof yt);
        if (gsl_odeiv2_step_apply(f->probe, t0, mid, yt, yerr, NULL, NULL, &f->sys) !=
                GSL_SUCCESS ||
            sim_bodies_at(&f->run, t0 + mid, yt, &f->p, &f->b) != 0)
            break;
        int gs = f->b.event_name && f->g_prev < 0.0 && f->b.event >= 0.0;
        int gg = f->ground_prev < 0.0 && f->landing_altitude_m - yt[1] >= 0.0;
        if (gs || gg) {
            hi = mid;
            ground_first = gg;
        } else {
            lo = mid;
        }
    }
    memcpy(yt, y0, sizeof yt);
    if (f->run.failed ||
        gsl_odeiv2_step_apply(f->probe, t0, hi, yt, yerr, NULL, NULL, &f->sys) != GSL_SUCCESS ||
        sim_bodies_at(&f->run, t0 + hi, yt, &f->p, &f->b) != 0) {
        snprintf(f->err, f->errlen, "%s: locating its event: %s", f->id,
                 f->run.failed ? f->run.why : "the step failed");
        return f->rc = CHUTE_ERR_NUMERIC;
    }
    f->t = t0 + hi;
    memcpy(f->y, yt, sizeof yt);
    gsl_odeiv2_evolve_reset(f->ev);
    *ground = ground_first;
    return CHUTE_OK;
}

/* The tension at the case's point, the stage's newest sample (the last
 * three kept); the rigid lines' load too in the opening. */
static double take_sample(sim_flight *f)
{
    double tension = sim_link_tension(&f->run, f->t, f->y, &f->p, &f->b);
    tension_sample *samples = f->samples, *cur = &samples[f->n_samples < 3 ? f->n_samples : 2];
    if (f->n_samples == 3) {
        samples[0] = samples[1];
        samples[1] = samples[2];
    }
    cur->t = f->t;
    memcpy(cur->y, f->y, sizeof cur->y);
    cur->tension = tension;
    cur->rigid = f->stretched && !f->opened ? sim_lines_load(&f->run, f->t, f->y, &f->p, &f->b, 1)
                                            : NAN;
    if (f->n_samples < 3)
        f->n_samples++;
    return tension;
}

/* F_o: the largest load the inflation puts on the lines, the
 * rigid lines' tension (which the elastic lines' oscillates
 * about), from line stretch to the end of the opening stage:
 * each sample (the window's ends among them) and each local
 * maximum refined within its step */
static int opening_load(sim_flight *f)
{
    const tension_sample *samples = f->samples, *cur = &samples[f->n_samples - 1];
    sim_result *res = f->res;
    if (!(f->stretched && !f->opened && isfinite(cur->rigid)))
        return CHUTE_OK;
    double q = cur->rigid, tq = f->t;
    if (f->n_samples == 3 && samples[1].rigid >= samples[0].rigid &&
        samples[1].rigid > samples[2].rigid) {
        q = sim_tension_peak(&f->run, f->probe, &f->sys, samples, 1, &tq);
        if (f->run.failed)
            return physics_failed(f);
        if (!(q >= cur->rigid)) {
            q = cur->rigid;
            tq = f->t;
        }
    }
    if (q > f->f_o) {
        f->f_o = q;
        f->t_f_o = tq;
    }
    /* and each reefed stage's (the stage's window: from line
     * stretch or the cutters before it) */
    size_t wdw = res->n_reef_windows ? res->n_reef_windows - 1 : 0;
    if (res->n_reef_windows == 0)
        res->n_reef_windows = 1;
    if (q > res->reef_peak_n[wdw]) {
        res->reef_peak_n[wdw] = q;
        res->reef_t_s[wdw] = tq - f->t_ls;
    }
    return CHUTE_OK;
}

/* The tension v at t_v: the stage's largest, the opening's, the largest of
 * all and each reefed window's. */
static void record_tension(sim_flight *f, double v, double t_v)
{
    sim_result *res = f->res;
    size_t i = f->run.stage;
    if (v > res->peak_tension_n[i]) {
        res->peak_tension_n[i] = v;
        res->t_peak_tension_s[i] = t_v;
    }
    if (f->stretched && !f->opened && v > f->f_window) {
        f->f_window = v;
        f->t_window = t_v;
    }
    if (f->stretched)
        sim_largest(&f->f_all, &f->t_all, f->win_max, res, f->opened, v, t_v);
}

/* The tension's samples: each local maximum found between its
 * neighbours by golden-section search (a peak within the step);
 * a stage's peak the largest in its window. */
static int local_peak(sim_flight *f)
{
    const tension_sample *samples = f->samples;
    if (!(f->n_samples == 3 && samples[1].tension > 0.0 &&
          samples[1].tension >= samples[0].tension && samples[1].tension > samples[2].tension))
        return CHUTE_OK;
    double t_peak, peak = sim_tension_peak(&f->run, f->probe, &f->sys, samples, 0, &t_peak);
    if (f->run.failed)
        return physics_failed(f);
    record_tension(f, peak, t_peak);
    if (f->stretched) {
        /* the valley up to the peak, not the sample after it */
        double after = samples[2].tension;
        /* the tension rigid lines would carry there: a peak well
         * above it is the lines' oscillation */
        chute_sim_point pq;
        chute_sim_bodies bq;
        double rigid = sim_bodies_at(&f->run, samples[1].t, samples[1].y, &pq, &bq) == 0
                           ? sim_rigid_tension(&f->run, &pq, &bq, samples[1].y)
                           : NAN;
        if (f->run.failed)
            return physics_failed(f);
        f->pk.rigid = rigid;
        sim_peak_add(&f->pk, t_peak, peak, 0);
        f->pk.rigid = NAN;
        f->pk.valley = after;
    }
    return CHUTE_OK;
}

/* The stage's event crossed in the step: 1 where it ends the stage. */
static int event_crossed(sim_flight *f, double tension, int rising)
{
    if (++f->n_stage_events > MAX_EVENTS) {
        snprintf(f->err, f->errlen, "%s: its events came %d times by %.6g s after release "
                                    "without ending the stage (an event that never clears)",
                 f->id, MAX_EVENTS, f->t);
        f->rc = CHUTE_ERR_NUMERIC;
        return 0;
    }
    int ends;
    if (event_at(f, tension, rising, &ends) != CHUTE_OK)
        return 0;
    f->n_samples = 0; /* the samples restart at an event */
    if (ends)
        return 1;
    gsl_odeiv2_evolve_reset(f->ev);
    if (bodies_joined(f) != CHUTE_OK)
        return 0;
    f->g_prev = f->b.event_name ? f->b.event : -1.0;
    if (!(f->g_prev < 0.0))
        f->g_prev = -1.0; /* the stage's next event, from below */
    return 0;
}

/* The stage flown step by step to its end (1), the ground (f->down) or a
 * failure (f->rc). */
static int fly_stage(sim_flight *f)
{
    int ended = 0, at_once = f->b.event_name && f->b.event >= 0.0;
    while (!ended && f->rc == CHUTE_OK) {
        if (at_once) {
            /* the stage's event is due where it begins */
            at_once = 0;
            ended = event_at_begin(f);
            continue;
        }
        if (++f->stage_steps == STIFF_AFTER && f->step == f->w->step)
            go_stiff(f);
        double t0 = f->t, y0[DIM];
        memcpy(y0, f->y, sizeof y0);
        int s = integrate_step(f);
        if (s > 0)
            continue;
        if (s < 0 || step_checks(f) != CHUTE_OK)
            break;
        double g_now = f->b.event_name ? f->b.event : -1.0;
        double ground_now = f->landing_altitude_m - f->y[1];
        int cross_stage = f->b.event_name && f->g_prev < 0.0 && g_now >= 0.0;
        int cross_ground = f->ground_prev < 0.0 && ground_now >= 0.0;
        if (cross_stage || cross_ground) {
            if (locate_event(f, t0, y0, &cross_ground) != CHUTE_OK)
                break;
            cross_stage = !cross_ground;
        }
        double tension = take_sample(f);
        if (opening_load(f) != CHUTE_OK)
            break;
        record_tension(f, tension, f->t);
        if (local_peak(f) != CHUTE_OK)
            break;
        if (f->stretched)
            sim_peak_sample(&f->pk, tension);
        history_row(&f->run, f->o, f->t, f->y, &f->p, &f->b);
        f->g_prev = f->b.event_name ? f->b.event : -1.0;
        f->ground_prev = f->landing_altitude_m - f->y[1];
        const tension_sample *sm = f->samples;
        int rising = f->n_samples >= 2 && sm[f->n_samples - 1].tension >
                                              sm[f->n_samples - 2].tension;
        if (cross_ground) {
            add_event(f->res, f->opened ? "the load on the ground" : "the load on the ground "
                                                                      "before full open",
                      f->t, f->y, tension);
            if (f->stretched)
                sim_peak_event(&f->pk, f->t, tension, rising, 0, 0, CHUTE_SIM_EVENT_PLAIN);
            f->down = 1;
            break;
        }
        if (cross_stage)
            ended = event_crossed(f, tension, rising);
    }
    return ended;
}

/* A stage ended: the lines out, line stretch, full open or the ground as
 * it leaves them. */
static void stage_ended(sim_flight *f)
{
    const double *y = f->y;
    chute_state *st = f->st;
    if (f->leaves >= CHUTE_PHASE_LINE_STRETCH)
        f->run.lines_out = 1;
    if (f->leaves == CHUTE_PHASE_LINE_STRETCH && !f->stretched) {
        f->stretched = 1;
        f->t_ls = f->t;
        f->v_s = sqrt(y[2] * y[2] + y[3] * y[3]);
        f->rho_s = f->p.rho_load_kgm3;
        f->res->angle_line_stretch_rad = path_angle(y);
        st->t_dt_s = f->t;
        st->v_s_ms = f->v_s;
        st->have |= CHUTE_HAVE_T_DT | CHUTE_HAVE_V_S;
    }
    if (f->leaves == CHUTE_PHASE_OPEN && !f->opened) {
        f->opened = 1;
        if (!f->open_seen)
            open_at(&f->oa, &f->run, f->t, y, f->t_ls, f->stretched, f->release_altitude_m);
        f->res->altitude_loss_m = f->oa.altitude_loss_m;
        f->res->angle_open_rad = f->oa.angle_rad;
        st->t_o_s = f->oa.t_s;
        st->have |= CHUTE_HAVE_T_O;
        if (f->stretched) {
            st->t_f_s = f->oa.t_f_s;
            st->have |= CHUTE_HAVE_T_F;
        }
    }
    if (f->leaves == CHUTE_PHASE_DOWN)
        f->down = 1;
}

/* The forces as results: F_o (and x) from the rigid lines' load, F_s and
 * f_max from the peaks. */
static void force_results(sim_flight *f)
{
    sim_result *res = f->res;
    chute_state *st = f->st;
    const config_system *cs = f->cs;
    double f_o = f->f_o, t_f_o = f->t_f_o, rho_s = f->rho_s, v_s = f->v_s;
    int stretched = f->stretched;
    /* lines too soft to carry the rigid lines' load: F_o is the most
     * they carry in the opening, a reefed stage's load the most they
     * carry in its window */
    if (f_o > f->f_window) {
        f_o = f->f_window;
        t_f_o = f->t_window;
    }
    for (size_t k = 0; k < res->n_reef_windows; k++)
        if (res->reef_peak_n[k] > f->win_max[k])
            res->reef_peak_n[k] = f->win_max[k];
    if (stretched)
        sim_largest_as_peak(res, f->f_all, f->t_all);
    sim_peaks_results(res, f_o, t_f_o);
    if (stretched && res->i_f_s >= 0) {
        st->f_s_n = res->peaks[res->i_f_s].value_n;
        st->have |= CHUTE_HAVE_F_S;
    }
    if (stretched && f_o > 0.0) {
        st->f_o_n = f_o;
        st->have |= CHUTE_HAVE_F_O;
        double cds = cs->system.cd0 * M_PI * 0.25 * cs->system.nominal_diameter_m *
                     cs->system.nominal_diameter_m;
        double q = 0.5 * rho_s * v_s * v_s;
        st->x_factor = cds > 0.0 && q > 0.0 ? f_o / (cds * q) : NAN;
        if (!isfinite(st->x_factor))
            st->have &= ~(unsigned)CHUTE_HAVE_F_O;
        res->t_f_o_s = t_f_o;
    }
    if (stretched && res->i_f_max >= 0) {
        res->f_max_n = res->peaks[res->i_f_max].value_n;
        res->t_f_max_s = res->peaks[res->i_f_max].t_s;
        res->f_max_cause = res->peaks[res->i_f_max].cause;
    } else {
        res->f_max_n = NAN;
        res->t_f_max_s = NAN;
        res->f_max_cause = -1;
    }
}

/* The case flown: its times, forces and where it ended. */
static void case_results(sim_flight *f)
{
    sim_result *res = f->res;
    chute_state *st = f->st;
    const double *y = f->y;
    double t = f->t;
    if (f->pk.pending > 0.0)
        sim_peak_sample(&f->pk, 0.0); /* the case ended at the event it was pending at */
    if (!f->opened) {
        /* no full open: no altitude lost to it; the time down is the
         * ground's, the speed there no rate of descent */
        res->opens_above_ground = 0;
        res->altitude_loss_m = NAN;
        res->angle_open_rad = NAN;
        if (f->down) {
            st->t_t_s = t;
            st->have |= CHUTE_HAVE_T_T;
        }
    }
    if (f->down && f->opened) {
        st->t_t_s = t;
        st->v_e_ms = sqrt(y[2] * y[2] + y[3] * y[3]);
        st->have |= CHUTE_HAVE_T_T | CHUTE_HAVE_V_E;
    }
    force_results(f);
    st->phase = f->down ? CHUTE_PHASE_DOWN : f->opened ? CHUTE_PHASE_OPEN : st->phase;
    st->t_s = t;
    res->t_end_s = t;
    res->load_end = (chute_sim_body){y[0], y[1], y[2], y[3]};
    res->pack_end = (chute_sim_body){y[4], y[5], y[6], y[7]};
}

int sim_case(chain *ch, const config_system *cs, double release_altitude_m,
             double landing_altitude_m, double v0_ms, const sim_options *o, sim_result *res,
             char *err, size_t errlen)
{
    memset(res, 0, sizeof *res);
    if (sim_check(ch, err, errlen) != 0)
        return CHUTE_ERR_INPUT;
    sim_flight f = {.ch = ch, .cs = cs, .o = o, .res = res, .err = err, .errlen = errlen,
                    .release_altitude_m = release_altitude_m,
                    .landing_altitude_m = landing_altitude_m, .n = chain_stage_count(ch)};
    int rc = hand_over(&f, v0_ms);
    if (rc != CHUTE_OK)
        return rc;
    sim_workspace *own = o->ws ? NULL : sim_workspace_new();
    f.w = o->ws ? o->ws : own;
    if (!f.w) {
        snprintf(err, errlen, "out of memory for the integrator");
        return CHUTE_ERR_MEMORY;
    }
    case_begin(&f, v0_ms);
    for (size_t i = 0; i < f.n && f.rc == CHUTE_OK && !f.down; i++) {
        if (stage_begin(&f, i) != CHUTE_OK)
            break;
        int ended = fly_stage(&f);
        if (f.rc != CHUTE_OK)
            break;
        if (ended)
            stage_ended(&f);
    }
    if (f.rc == CHUTE_OK)
        case_results(&f);
    sim_workspace_free(own);
    if (f.rc != CHUTE_OK)
        f.st->have = 0;
    return f.rc;
}
