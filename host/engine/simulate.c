#include "engine/simulate.h"

#include "system/materials.h"
#include "base/text.h"

#include "chuteperf/physics.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define G0 9.80665         /* standard gravity, m/s^2 */
#define DIM 13             /* load (4), pack (4), the stage's states (4), the pack's
                              distance through the air since the stage began */
#define AIR_DIST 12        /* y's index of that distance */
#define LOCATE_S 1e-6      /* events located to this */
#define MAX_TIME_S 1.0e5   /* a case that has not ended by then has failed */
#define MAX_STEPS 1000000  /* nor in this many steps (--max-steps) */
#define MAX_EVENTS 10000   /* nor after this many events of its stages */
/* A stage that has taken this many explicit steps is stiff (a light body
 * with a large drag area, lines far stiffer than its time scale): on from
 * there GSL's implicit Bulirsch-Stoer (Bader and Deuflhard's semi-implicit
 * extrapolation, gsl_odeiv2_step_bsimp) with a Jacobian by finite
 * differences.  Every shipped system ends each stage in far fewer. */
#define STIFF_AFTER 20000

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

static void fail(sim_run *r, const char *why)
{
    if (r->trial) {
        snprintf(r->trial_why, sizeof r->trial_why, "%s", why);
        r->trial_failed = 1;
        return;
    }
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
    p->pack_air_distance_m = y[AIR_DIST];
    p->pack_airspeed_ms = sqrt(y[6] * y[6] + y[7] * y[7]); /* the air at rest */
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

/* The stage's bodies callback at p, its answer checked. */
static int call_bodies(sim_run *r, const chute_sim_point *p, chute_sim_bodies *b)
{
    memset(b, 0, sizeof *b);
    b->hdr = (chute_abi_header)CHUTE_ABI_HEADER(chute_sim_bodies);
    char msg[300] = "";
    int rc = r->sim->bodies(r->self, p, b, msg, sizeof msg);
    msg[sizeof msg - 1] = '\0';
    if (rc != CHUTE_OK) {
        fail(r, msg[0] ? msg : "its bodies callback failed, giving no reason");
        return -1;
    }
    /* a held load's mass and drag area are not read; each field checked by
     * name, so that the message says which */
    const char *bad = NULL;
    double value = NAN;
#define CHECK_FIELD(cond, name, v)                                                         \
    if (!bad && !(cond)) {                                                                 \
        bad = name;                                                                        \
        value = (v);                                                                       \
    }
    CHECK_FIELD(b->link >= CHUTE_SIM_TOGETHER && b->link <= CHUTE_SIM_LINE, "its link",
                (double)b->link);
    CHECK_FIELD(r->held || (b->load_mass_kg > 0.0 && isfinite(b->load_mass_kg)),
                "the load's mass (kg)", b->load_mass_kg);
    CHECK_FIELD(r->held || (b->load_drag_area_m2 >= 0.0 && isfinite(b->load_drag_area_m2)),
                "the load's drag area (m^2)", b->load_drag_area_m2);
    CHECK_FIELD(b->pack_mass_kg > 0.0 && isfinite(b->pack_mass_kg), "the canopy's mass (kg)",
                b->pack_mass_kg);
    CHECK_FIELD(b->pack_drag_area_m2 >= 0.0 && isfinite(b->pack_drag_area_m2),
                "the canopy's drag area (m^2)", b->pack_drag_area_m2);
    CHECK_FIELD(b->air_mass_kg >= 0.0 && isfinite(b->air_mass_kg), "the enclosed air's mass (kg)",
                b->air_mass_kg);
    CHECK_FIELD(isfinite(b->air_mass_rate_kgs), "the air's mass rate (kg/s)", b->air_mass_rate_kgs);
    if (b->link == CHUTE_SIM_LINE) {
        CHECK_FIELD(b->line_length_m > 0.0 && isfinite(b->line_length_m),
                    "the lines' length (m)", b->line_length_m);
        CHECK_FIELD(b->line_stiffness_npm > 0.0 && isfinite(b->line_stiffness_npm),
                    "the lines' stiffness (N/m, [lines] strength x count / (elongation x "
                    "length))", b->line_stiffness_npm);
        CHECK_FIELD(b->line_damping_nspm >= 0.0 && isfinite(b->line_damping_nspm),
                    "the lines' damping (N s/m)", b->line_damping_nspm);
    }
    CHECK_FIELD(!b->event_name || isfinite(b->event), "its event function", b->event);
    if (!bad && b->event_name &&
        !(b->event_name == r->name_ok && strcmp(b->event_name, r->name_seen) == 0)) {
        /* a name is read only once the loader has found it a string of
         * the plugin's own (as run's event names are) */
        const char *problem = chain_stage_text_problem(r->ch, r->stage, b->event_name);
        if (problem) {
            char why[300];
            snprintf(why, sizeof why, "its bodies callback gave an event name that %s",
                     problem);
            r->name_ok = NULL;
            r->trial = 0; /* not the step's fault */
            fail(r, why);
            return -1;
        }
        size_t len = strnlen(b->event_name, sizeof r->name_seen);
        r->name_ok = len < sizeof r->name_seen ? b->event_name : NULL;
        if (r->name_ok)
            memcpy(r->name_seen, b->event_name, len + 1);
    }
    for (int k = 0; k < CHUTE_SIM_AUX; k++)
        CHECK_FIELD(isfinite(b->aux_rate[k]), "a state's rate", b->aux_rate[k]);
#undef CHECK_FIELD
    if (bad) {
        char why[300], shown[40];
        if (isnan(value))
            snprintf(shown, sizeof shown, "not a number");
        else if (isinf(value))
            snprintf(shown, sizeof shown, "%sinfinite", value < 0 ? "minus " : "");
        else
            snprintf(shown, sizeof shown, "%g", value);
        snprintf(why, sizeof why, "its bodies callback gave %s %s, which is not finite or "
                                  "not physical (a state that diverged, or an input out of its "
                                  "range)", bad, shown);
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
    return call_bodies(r, p, b);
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
    dydt[AIR_DIST] = p.pack_airspeed_ms;
    for (int k = 0; k < DIM; k++)
        if (!isfinite(dydt[k])) {
            fail(r, "the equations of motion gave a rate that is not finite (a body's mass far "
                    "too small for the lines' stiffness, or a state that diverged)");
            return GSL_EBADFUNC;
        }
    return GSL_SUCCESS;
}

/* The Jacobian of derivs by forward differences (each column one more
 * evaluation, its step sqrt(machine epsilon) of the state's size), and the
 * rates' change with time: for the implicit stepper of a stiff stage. */
static int jacobian(double t, const double y[], double *dfdy, double dfdt[], void *params)
{
    double f0[DIM], f1[DIM], yp[DIM];
    if (derivs(t, y, f0, params) != GSL_SUCCESS)
        return GSL_EBADFUNC;
    memcpy(yp, y, sizeof yp);
    for (int j = 0; j < DIM; j++) {
        double h = 1.4901161193847656e-08 * fmax(fabs(y[j]), 1.0);
        yp[j] = y[j] + h;
        h = yp[j] - y[j]; /* the step as represented */
        if (derivs(t, yp, f1, params) != GSL_SUCCESS)
            return GSL_EBADFUNC;
        for (int i = 0; i < DIM; i++)
            dfdy[i * DIM + j] = (f1[i] - f0[i]) / h;
        yp[j] = y[j];
    }
    double ht = 1.4901161193847656e-08 * fmax(fabs(t), 1.0);
    if (derivs(t + ht, y, f1, params) != GSL_SUCCESS)
        return GSL_EBADFUNC;
    for (int i = 0; i < DIM; i++)
        dfdt[i] = (f1[i] - f0[i]) / ht;
    return GSL_SUCCESS;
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

/* The link's tension at (t, y): the lines' where they are apart, the load's
 * share where the two fly as one; 0 where the lines are not out. */
/* The tension the lines would carry at y were they rigid: the two bodies
 * one, at their centre of mass's velocity, (m_l F_c - m_c F_l) / (m_l +
 * m_c), F_l and F_c the forces on the load and on the canopy but the lines'
 * (gravity, drag, the air taken in), m_c with the enclosed air.  The
 * elastic lines' tension oscillates about it after a snatch; it is the
 * load the inflation puts on the lines (a held load, of infinite mass,
 * holds the canopy at its own velocity: the canopy's forces). */
static double rigid_tension(const sim_run *r, const chute_sim_point *p, const chute_sim_bodies *b,
                            const double *y)
{
    if (b->link != CHUTE_SIM_LINE)
        return NAN;
    double ml = b->load_mass_kg, mc = b->pack_mass_kg + b->air_mass_kg;
    double vx = r->held ? y[2] : (ml * y[2] + mc * y[6]) / (ml + mc);
    double vz = r->held ? y[3] : (ml * y[3] + mc * y[7]) / (ml + mc);
    double v = sqrt(vx * vx + vz * vz);
    double kl = 0.5 * p->rho_load_kgm3 * v * b->load_drag_area_m2;
    double kp = 0.5 * p->rho_pack_kgm3 * v * b->pack_drag_area_m2;
    double fxl = -kl * vx, fzl = -b->load_mass_kg * r->g - kl * vz;
    double fxp = -kp * vx - b->air_mass_rate_kgs * vx;
    double fzp = -b->pack_mass_kg * r->g - kp * vz - b->air_mass_rate_kgs * vz;
    double tx = r->held ? fxp : (ml * fxp - mc * fxl) / (ml + mc);
    double tz = r->held ? fzp : (ml * fzp - mc * fzl) / (ml + mc);
    return sqrt(tx * tx + tz * tz);
}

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

/* A sample of the tension for the peaks: its time, state and value. */
typedef struct tension_sample {
    double t, y[DIM], tension, rigid; /* rigid: the rigid lines' load (lines_load) */
} tension_sample;

/* The load of the lines at (t, y): their tension, or (rigid) the tension
 * rigid lines would carry there (the two one body, for the opening force). */
static double lines_load(sim_run *r, double t, const double *y, const chute_sim_point *p,
                         const chute_sim_bodies *b, int rigid)
{
    if (!rigid)
        return link_tension(r, t, y, p, b);
    if (b->link == CHUTE_SIM_LINE)
        return rigid_tension(r, p, b, y);
    return link_tension(r, t, y, p, b); /* one body already */
}

/* The tension (or the rigid lines' load) at time tau between samples a and
 * b (b the later), by one re-integrated step from the one before tau; NaN
 * where that fails. */
static double tension_between(sim_run *r, gsl_odeiv2_step *probe, gsl_odeiv2_system *sys,
                              const tension_sample *a, const tension_sample *b, double tau,
                              int rigid)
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
    return lines_load(r, tau, yt, &p, &bd, rigid);
}

/* The tension (or the rigid lines' load) at x, between the samples of
 * s[0..2] on its side. */
static double tension_in(sim_run *r, gsl_odeiv2_step *probe, gsl_odeiv2_system *sys,
                         const tension_sample s[3], double x, int rigid)
{
    int left = x <= s[1].t;
    return tension_between(r, probe, sys, &s[left ? 0 : 1], &s[left ? 1 : 2], x, rigid);
}

/* The peak of the tension between samples s[0] and s[2], whose middle one
 * is the largest of the three: golden-section search to LOCATE_S, on
 * re-integrated steps (the peak within the step, not a sample).  Its time
 * into *t_peak. */
static double tension_peak(sim_run *r, gsl_odeiv2_step *probe, gsl_odeiv2_system *sys,
                           const tension_sample s[3], int rigid, double *t_peak)
{
    const double k = 0.3819660112501051; /* 2 - the golden ratio */
    double lo = s[0].t, hi = s[2].t, best = rigid ? s[1].rigid : s[1].tension, t_best = s[1].t;
    double x1 = lo + k * (hi - lo), x2 = hi - k * (hi - lo);
    double f1 = tension_in(r, probe, sys, s, x1, rigid), f2 = tension_in(r, probe, sys, s, x2, rigid);
    for (int it = 0;; it++) {
        /* the best of the two probes so far (a probe that failed: NaN, not taken) */
        if (f1 > best) {
            best = f1;
            t_best = x1;
        }
        if (f2 > best) {
            best = f2;
            t_best = x2;
        }
        if (!(it < 80 && hi - lo > LOCATE_S && isfinite(f1) && isfinite(f2)))
            break;
        if (f1 >= f2) {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = lo + k * (hi - lo);
            f1 = tension_in(r, probe, sys, s, x1, rigid);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = hi - k * (hi - lo);
            f2 = tension_in(r, probe, sys, s, x2, rigid);
        }
    }
    *t_peak = t_best;
    return best;
}

/* The bodies and states a stage left in p, into y (the air distance
 * kept); -1 where one is not finite. */
static int take_point(double *y, const chute_sim_point *p)
{
    double v[DIM] = {p->load.x_m, p->load.z_m, p->load.vx_ms, p->load.vz_ms,
                     p->pack.x_m, p->pack.z_m, p->pack.vx_ms, p->pack.vz_ms,
                     p->aux[0],   p->aux[1],   p->aux[2],     p->aux[3], y[AIR_DIST]};
    for (int k = 0; k < DIM; k++)
        if (!isfinite(v[k]))
            return -1;
    memcpy(y, v, sizeof v);
    return 0;
}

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

static void peak_add(peak_log *pk, double t, double v, int at_open)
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
static void peak_sample(peak_log *pk, double tension)
{
    if (pk->pending > 0.0) {
        double v = pk->pending;
        pk->pending = 0.0;
        if (tension < v) {
            int fence = pk->fence, disreef = pk->disreef, over = pk->overinflating;
            pk->fence = 0; /* the boundary is the hump before the event's */
            pk->disreef = pk->overinflating = 0;
            peak_add(pk, pk->t_pending, v, 0);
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
static void peak_event(peak_log *pk, double t, double tension, int rising, int open, int goes_on,
                       int kind)
{
    /* (after full open an event that goes on is the descent's: no peak of
     * the opening's) */
    if (rising && tension > 0.0 && !(pk->opened && goes_on)) {
        if (open) {
            peak_add(pk, t, tension, 1);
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

/* Where a stage joins the two into one body (TOGETHER after they were apart
 * or joined by the lines): momentum kept (a held load's speed), at the
 * load, the canopy drawn trailing it by the distance between them. */
static void join_bodies(sim_run *r, const chute_sim_bodies *b, double *y)
{
    double ml = b->load_mass_kg, mp = b->pack_mass_kg + b->air_mass_kg;
    for (int k = 2; k < 4; k++)
        y[k] = y[k + 4] = r->held ? y[k] : (ml * y[k] + mp * y[k + 4]) / (ml + mp);
    r->trail_m = sqrt((y[4] - y[0]) * (y[4] - y[0]) + (y[5] - y[1]) * (y[5] - y[1]));
    y[4] = y[0];
    y[5] = y[1];
}

/* The lines' largest tension so far (*f at *t), and each reefed stage's
 * window's before full open: v at t. */
static void largest(double *f, double *t, double *win, const sim_result *res, int opened, double v,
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
static void largest_as_peak(sim_result *res, double f, double t)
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
        /* full: the smallest after the first gives way (as in peak_add) */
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
static void peaks_results(sim_result *res, double f_o_n, double t_f_o_s)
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
static void reef_cut(sim_result *res, double tension)
{
    if (res->n_reef_windows == 0)
        res->n_reef_windows = 1;
    if (res->n_reef_windows == SIM_REEF_WINDOWS)
        return;
    res->cut_tension_n[res->n_reef_windows - 1] = tension;
    res->n_reef_windows++;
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
    gsl_odeiv2_system sys = {derivs, jacobian, DIM, &run};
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
            snprintf(err, errlen, "%s: %s", id, run.why);
            rc = CHUTE_ERR_PHYSICS;
            break;
        }
        if (b.link == CHUTE_SIM_TOGETHER && prev_link != CHUTE_SIM_TOGETHER)
            join_bodies(&run, &b, y);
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
                double tension = link_tension(&run, t, y, &p, &b);
                if ((rc = stage_event(&run, res, &p, &b, t, y, tension, id, &ends, err,
                                      errlen)) != CHUTE_OK)
                    break;
                if (stretched)
                    peak_event(&pk, t, tension, 0, ends && leaves == CHUTE_PHASE_OPEN, !ends,
                               kind);
                if (!ends && kind == CHUTE_SIM_EVENT_DISREEF && stretched && !opened)
                    reef_cut(res, tension);
                if (!ends && kind == CHUTE_SIM_EVENT_FULL_OPEN && !open_seen) {
                    open_at(&oa, &run, t, y, t_ls, stretched, release_altitude_m);
                    open_seen = 1;
                }
                if (ends) {
                    ended = 1;
                    break;
                }
                if (bodies_at(&run, t, y, &p, &b) != 0) {
                    snprintf(err, errlen, "%s: %s", id, run.why);
                    rc = CHUTE_ERR_PHYSICS;
                    break;
                }
                if (b.link == CHUTE_SIM_TOGETHER && prev_link != CHUTE_SIM_TOGETHER)
                    join_bodies(&run, &b, y);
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
            /* The tension's samples: each local maximum found between its
             * neighbours by golden-section search (a peak within the step);
             * a stage's peak the largest in its window. */
            double tension = link_tension(&run, t, y, &p, &b);
            tension_sample *cur = &samples[n_samples < 3 ? n_samples : 2];
            if (n_samples == 3) {
                samples[0] = samples[1];
                samples[1] = samples[2];
            }
            cur->t = t;
            memcpy(cur->y, y, sizeof cur->y);
            cur->tension = tension;
            cur->rigid = stretched && !opened ? lines_load(&run, t, y, &p, &b, 1) : NAN;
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
                    q = tension_peak(&run, probe, &sys, samples, 1, &tq);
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
                largest(&f_all, &t_all, win_max, res, opened, tension, t);
            if (n_samples == 3 && samples[1].tension > 0.0 &&
                samples[1].tension >= samples[0].tension && samples[1].tension > samples[2].tension) {
                double t_peak, peak = tension_peak(&run, probe, &sys, samples, 0, &t_peak);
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
                    largest(&f_all, &t_all, win_max, res, opened, peak, t_peak);
                if (stretched) {
                    /* the valley up to the peak, not the sample after it */
                    double after = samples[2].tension;
                    /* the tension rigid lines would carry there: a peak well
                     * above it is the lines' oscillation */
                    chute_sim_point pq;
                    chute_sim_bodies bq;
                    double rigid = bodies_at(&run, samples[1].t, samples[1].y, &pq, &bq) == 0
                                       ? rigid_tension(&run, &pq, &bq, samples[1].y)
                                       : NAN;
                    if (run.failed) {
                        snprintf(err, errlen, "%s: %s", id, run.why);
                        rc = CHUTE_ERR_PHYSICS;
                        break;
                    }
                    pk.rigid = rigid;
                    peak_add(&pk, t_peak, peak, 0);
                    pk.rigid = NAN;
                    pk.valley = after;
                }
            }
            if (stretched)
                peak_sample(&pk, tension);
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
                    peak_event(&pk, t, tension, rising, 0, 0, CHUTE_SIM_EVENT_PLAIN);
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
                    peak_event(&pk, t, tension, rising, ends && leaves == CHUTE_PHASE_OPEN, !ends,
                               kind);
                if (!ends && kind == CHUTE_SIM_EVENT_FULL_OPEN && !open_seen) {
                    open_at(&oa, &run, t, y, t_ls, stretched, release_altitude_m);
                    open_seen = 1;
                }
                if (!ends && kind == CHUTE_SIM_EVENT_DISREEF && stretched && !opened)
                    reef_cut(res, tension);
                n_samples = 0; /* the samples restart at an event */
                if (ends) {
                    ended = 1;
                } else {
                    gsl_odeiv2_evolve_reset(ev);
                    if (bodies_at(&run, t, y, &p, &b) != 0) {
                        snprintf(err, errlen, "%s: %s", id, run.why);
                        rc = CHUTE_ERR_PHYSICS;
                        break;
                    }
                    if (b.link == CHUTE_SIM_TOGETHER && prev_link != CHUTE_SIM_TOGETHER)
                        join_bodies(&run, &b, y);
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
            peak_sample(&pk, 0.0); /* the case ended at the event it was pending at */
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
            largest_as_peak(res, f_all, t_all);
        peaks_results(res, f_o, t_f_o);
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
