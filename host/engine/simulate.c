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
                     0, 0, 0, 0, 0};
    sim_run run = {.ch = ch, .g = isnan(o->gravity_ms2) ? G0 : o->gravity_ms2, .hist_t = -1.0,
                   .air_z0 = release_altitude_m, .air_vx = y[2], .air_vz = y[3]};
    gsl_odeiv2_system sys = {sim_derivs, sim_jacobian, DIM, &run};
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
    int stretched = 0, opened = 0, open_seen = 0;
    double f_o = 0.0, t_f_o = NAN; /* the rigid lines' largest load of the opening */
    double f_window = 0.0, t_window = NAN; /* the lines' largest tension in the opening */
    /* the lines' largest tension of all after line stretch, a local maximum
     * or not (a line that goes taut at once jumps to its largest), and each
     * reefed stage's window's */
    double f_all = 0.0, t_all = NAN, win_max[SIM_REEF_WINDOWS] = {0};
    double v_s = NAN, rho_s = NAN, t_ls = NAN;
    open_point oa = {0};
    peak_log pk = {.p = res->peaks, .n = &res->n_peaks, .dropped = &res->peaks_dropped,
                   .valley = INFINITY, .rigid = NAN};
    chute_sim_point p;
    chute_sim_bodies b;
    tension_sample samples[3]; /* the last three of the stage */
    size_t n_samples = 0;
    size_t n_stage_events = 0;
    for (size_t i = 0; i < n && rc == CHUTE_OK && !down; i++) {
        n_samples = 0;
        /* each stage begins with the explicit stepper */
        size_t stage_steps = 0;
        int retries = 0;
        step = w->step;
        probe = w->probe;
        run.sim = chain_stage_simulation(ch, i);
        run.self = chain_stage_self(ch, i);
        run.stage = i;
        run.name_ok = NULL;
        run.t_stage0 = t;
        /* The closed form flies this stage with the aircraft as the primary
         * body, at constant speed (set as the stage begins, or by the stage
         * itself: the extraction): so does the simulation. */
        run.held = before[i].primary_constant_speed ||
                   (i < stop && (i + 1 < n ? before[i + 1] : closed).primary_constant_speed);
        const char *id = chain_stage_id(ch, i);
        memset(y + 8, 0, CHUTE_SIM_AUX * sizeof(double));
        y[AIR_DIST] = 0.0;
        if (sim_point_at(&run, t, y, &p) != 0) {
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
        if (sim_take_point(y, &p) != 0) {
            snprintf(err, errlen, "%s: its begin left a body's position or velocity, or a "
                                  "state, not finite", id);
            rc = CHUTE_ERR_PHYSICS;
            break;
        }
        if (sim_bodies_at(&run, t, y, &p, &b) != 0) {
            snprintf(err, errlen, "%s: %s", id, run.why);
            rc = CHUTE_ERR_PHYSICS;
            break;
        }
        if (b.link == CHUTE_SIM_TOGETHER && prev_link != CHUTE_SIM_TOGETHER)
            sim_join_bodies(&run, &b, y);
        prev_link = b.link;
        if (i == 0) {
            history_row(&run, o, t, y, &p, &b); /* the release */
            add_event(res, "release", t, y, 0.0);
        }
        gsl_odeiv2_evolve_reset(ev);
        if (h > 1e-4)
            h = 1e-4; /* a new stage may be stiffer: its first step is small */
        double g_prev = b.event_name ? b.event : -1.0;
        double ground_prev = landing_altitude_m - y[1];
        int ended = 0, at_once = b.event_name && b.event >= 0.0;
        int leaves = chain_stage_leaves(ch, i);
        while (!ended && rc == CHUTE_OK) {
            if (at_once) {
                /* the stage's event is due where it begins */
                at_once = 0;
                int ends, kind = b.event_kind;
                double tension = sim_link_tension(&run, t, y, &p, &b);
                if ((rc = stage_event(&run, res, &p, &b, t, y, tension, id, &ends, err,
                                      errlen)) != CHUTE_OK)
                    break;
                if (stretched)
                    sim_peak_event(&pk, t, tension, 0, ends && leaves == CHUTE_PHASE_OPEN, !ends,
                               kind);
                if (!ends && kind == CHUTE_SIM_EVENT_DISREEF && stretched && !opened)
                    sim_reef_cut(res, tension);
                if (!ends && kind == CHUTE_SIM_EVENT_FULL_OPEN && !open_seen) {
                    open_at(&oa, &run, t, y, t_ls, stretched, release_altitude_m);
                    open_seen = 1;
                }
                if (ends) {
                    ended = 1;
                    break;
                }
                if (sim_bodies_at(&run, t, y, &p, &b) != 0) {
                    snprintf(err, errlen, "%s: %s", id, run.why);
                    rc = CHUTE_ERR_PHYSICS;
                    break;
                }
                if (b.link == CHUTE_SIM_TOGETHER && prev_link != CHUTE_SIM_TOGETHER)
                    sim_join_bodies(&run, &b, y);
                prev_link = b.link;
                g_prev = b.event_name && b.event < 0.0 ? b.event : -1.0;
                continue;
            }
            if (++stage_steps == STIFF_AFTER && step == w->step) {
                /* stiff: the implicit stepper from here on in the stage */
                step = w->stiff;
                probe = w->stiff_probe;
                gsl_odeiv2_step_reset(step);
                gsl_odeiv2_step_reset(probe);
                gsl_odeiv2_evolve_reset(ev);
                res->stiff_stages++;
            }
            double t0 = t, y0[DIM];
            memcpy(y0, y, sizeof y0);
            run.trial = 1;
            run.trial_failed = 0;
            int s = gsl_odeiv2_evolve_apply(ev, con, step, &sys, &t, MAX_TIME_S, &h, y);
            run.trial = 0;
            res->n_steps++;
            if (s == GSL_EBADFUNC && run.trial_failed && !run.failed) {
                /* the step's fault: t and y are as they were; a shorter one */
                if (++retries > 60) {
                    snprintf(err, errlen, "%s: %s (at %.6g s, no shorter step helped)", id,
                             run.trial_why, t);
                    rc = CHUTE_ERR_NUMERIC;
                    break;
                }
                h *= 0.25;
                gsl_odeiv2_evolve_reset(ev);
                continue;
            }
            retries = 0;
            if (s != GSL_SUCCESS || run.failed) {
                if (run.failed)
                    snprintf(err, errlen, "%s: %s", id, run.why);
                else
                    snprintf(err, errlen, "%s: the integration failed at %.6g s: no step size "
                                          "kept its error within the tolerance (the equations "
                                          "are not smooth enough there for it, as where a "
                                          "growth exponent below 2/3 takes in air at an "
                                          "unbounded rate as the filling begins: a looser "
                                          "--tolerance may pass it)", id, t);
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
                                      "release without ending the stage (the case's budget, "
                                      "--max-steps; a tolerance too tight for the system's "
                                      "stiffness: try --tolerance 1e-8)",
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
            if (sim_bodies_at(&run, t, y, &p, &b) != 0) {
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
                        sim_bodies_at(&run, t0 + mid, yt, &p, &b) != 0)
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
                    sim_bodies_at(&run, t0 + hi, yt, &p, &b) != 0) {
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
            /* The tension's samples: each local maximum found between its
             * neighbours by golden-section search (a peak within the step);
             * a stage's peak the largest in its window. */
            double tension = sim_link_tension(&run, t, y, &p, &b);
            tension_sample *cur = &samples[n_samples < 3 ? n_samples : 2];
            if (n_samples == 3) {
                samples[0] = samples[1];
                samples[1] = samples[2];
            }
            cur->t = t;
            memcpy(cur->y, y, sizeof cur->y);
            cur->tension = tension;
            cur->rigid = stretched && !opened ? sim_lines_load(&run, t, y, &p, &b, 1) : NAN;
            if (n_samples < 3)
                n_samples++;
            /* F_o: the largest load the inflation puts on the lines, the
             * rigid lines' tension (which the elastic lines' oscillates
             * about), from line stretch to the end of the opening stage:
             * each sample (the window's ends among them) and each local
             * maximum refined within its step */
            if (stretched && !opened && isfinite(cur->rigid)) {
                double q = cur->rigid, tq = t;
                if (n_samples == 3 && samples[1].rigid >= samples[0].rigid &&
                    samples[1].rigid > samples[2].rigid) {
                    q = sim_tension_peak(&run, probe, &sys, samples, 1, &tq);
                    if (run.failed) {
                        snprintf(err, errlen, "%s: %s", id, run.why);
                        rc = CHUTE_ERR_PHYSICS;
                        break;
                    }
                    if (!(q >= cur->rigid)) {
                        q = cur->rigid;
                        tq = t;
                    }
                }
                if (q > f_o) {
                    f_o = q;
                    t_f_o = tq;
                }
                /* and each reefed stage's (the stage's window: from line
                 * stretch or the cutters before it) */
                size_t wdw = res->n_reef_windows ? res->n_reef_windows - 1 : 0;
                if (res->n_reef_windows == 0)
                    res->n_reef_windows = 1;
                if (q > res->reef_peak_n[wdw]) {
                    res->reef_peak_n[wdw] = q;
                    res->reef_t_s[wdw] = tq - t_ls;
                }
            }
            if (tension > res->peak_tension_n[i]) {
                res->peak_tension_n[i] = tension;
                res->t_peak_tension_s[i] = t;
            }
            if (stretched && !opened && tension > f_window) {
                f_window = tension;
                t_window = t;
            }
            if (stretched)
                sim_largest(&f_all, &t_all, win_max, res, opened, tension, t);
            if (n_samples == 3 && samples[1].tension > 0.0 &&
                samples[1].tension >= samples[0].tension && samples[1].tension > samples[2].tension) {
                double t_peak, peak = sim_tension_peak(&run, probe, &sys, samples, 0, &t_peak);
                if (run.failed) {
                    snprintf(err, errlen, "%s: %s", id, run.why);
                    rc = CHUTE_ERR_PHYSICS;
                    break;
                }
                if (peak > res->peak_tension_n[i]) {
                    res->peak_tension_n[i] = peak;
                    res->t_peak_tension_s[i] = t_peak;
                }
                if (stretched && !opened && peak > f_window) {
                    f_window = peak;
                    t_window = t_peak;
                }
                if (stretched)
                    sim_largest(&f_all, &t_all, win_max, res, opened, peak, t_peak);
                if (stretched) {
                    /* the valley up to the peak, not the sample after it */
                    double after = samples[2].tension;
                    /* the tension rigid lines would carry there: a peak well
                     * above it is the lines' oscillation */
                    chute_sim_point pq;
                    chute_sim_bodies bq;
                    double rigid = sim_bodies_at(&run, samples[1].t, samples[1].y, &pq, &bq) == 0
                                       ? sim_rigid_tension(&run, &pq, &bq, samples[1].y)
                                       : NAN;
                    if (run.failed) {
                        snprintf(err, errlen, "%s: %s", id, run.why);
                        rc = CHUTE_ERR_PHYSICS;
                        break;
                    }
                    pk.rigid = rigid;
                    sim_peak_add(&pk, t_peak, peak, 0);
                    pk.rigid = NAN;
                    pk.valley = after;
                }
            }
            if (stretched)
                sim_peak_sample(&pk, tension);
            history_row(&run, o, t, y, &p, &b);
            g_prev = b.event_name ? b.event : -1.0;
            ground_prev = landing_altitude_m - y[1];
            int rising = n_samples >= 2 && samples[n_samples - 1].tension >
                                               samples[n_samples - 2].tension;
            if (cross_ground) {
                add_event(res, opened ? "the load on the ground" : "the load on the ground "
                                                                    "before full open",
                          t, y, tension);
                if (stretched)
                    sim_peak_event(&pk, t, tension, rising, 0, 0, CHUTE_SIM_EVENT_PLAIN);
                down = 1;
                break;
            }
            if (cross_stage && ++n_stage_events > MAX_EVENTS) {
                snprintf(err, errlen, "%s: its events came %d times by %.6g s after release "
                                      "without ending the stage (an event that never clears)",
                         id, MAX_EVENTS, t);
                rc = CHUTE_ERR_NUMERIC;
                break;
            }
            if (cross_stage) {
                int ends, kind = b.event_kind;
                if ((rc = stage_event(&run, res, &p, &b, t, y, tension, id, &ends, err,
                                      errlen)) != CHUTE_OK)
                    break;
                if (stretched)
                    sim_peak_event(&pk, t, tension, rising, ends && leaves == CHUTE_PHASE_OPEN, !ends,
                               kind);
                if (!ends && kind == CHUTE_SIM_EVENT_FULL_OPEN && !open_seen) {
                    open_at(&oa, &run, t, y, t_ls, stretched, release_altitude_m);
                    open_seen = 1;
                }
                if (!ends && kind == CHUTE_SIM_EVENT_DISREEF && stretched && !opened)
                    sim_reef_cut(res, tension);
                n_samples = 0; /* the samples restart at an event */
                if (ends) {
                    ended = 1;
                } else {
                    gsl_odeiv2_evolve_reset(ev);
                    if (sim_bodies_at(&run, t, y, &p, &b) != 0) {
                        snprintf(err, errlen, "%s: %s", id, run.why);
                        rc = CHUTE_ERR_PHYSICS;
                        break;
                    }
                    if (b.link == CHUTE_SIM_TOGETHER && prev_link != CHUTE_SIM_TOGETHER)
                        sim_join_bodies(&run, &b, y);
                    prev_link = b.link;
                    g_prev = b.event_name ? b.event : -1.0;
                    if (!(g_prev < 0.0))
                        g_prev = -1.0; /* the stage's next event, from below */
                }
            }
        }
        if (rc != CHUTE_OK)
            break;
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
            opened = 1;
            if (!open_seen)
                open_at(&oa, &run, t, y, t_ls, stretched, release_altitude_m);
            res->altitude_loss_m = oa.altitude_loss_m;
            res->angle_open_rad = oa.angle_rad;
            st->t_o_s = oa.t_s;
            st->have |= CHUTE_HAVE_T_O;
            if (stretched) {
                st->t_f_s = oa.t_f_s;
                st->have |= CHUTE_HAVE_T_F;
            }
        }
        if (ended && leaves == CHUTE_PHASE_DOWN)
            down = 1;
    }
    if (rc == CHUTE_OK) {
        if (pk.pending > 0.0)
            sim_peak_sample(&pk, 0.0); /* the case ended at the event it was pending at */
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
        /* lines too soft to carry the rigid lines' load: F_o is the most
         * they carry in the opening, a reefed stage's load the most they
         * carry in its window */
        if (f_o > f_window) {
            f_o = f_window;
            t_f_o = t_window;
        }
        for (size_t k = 0; k < res->n_reef_windows; k++)
            if (res->reef_peak_n[k] > win_max[k])
                res->reef_peak_n[k] = win_max[k];
        if (stretched)
            sim_largest_as_peak(res, f_all, t_all);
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
