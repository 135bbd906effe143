#include "engine/sim_model.h"

#include "chuteperf/physics.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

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

static double clamp_altitude(const chain *ch, double z)
{
    double lo, hi;
    const char *what;
    chain_air_span(ch, &lo, &hi, &what);
    return !(z >= lo) ? lo : z > hi ? hi : z;
}

/* The point the stage sees at (t, y). */
int sim_point_at(sim_run *r, double t, const double *y, chute_sim_point *p)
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
    double zl = clamp_altitude(r->ch, y[1]), zp = clamp_altitude(r->ch, y[5]);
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
int sim_bodies_at(sim_run *r, double t, const double *y, chute_sim_point *p,
                  chute_sim_bodies *b)
{
    if (sim_point_at(r, t, y, p) != 0)
        return -1;
    return call_bodies(r, p, b);
}

/* Where the two fly as one (TOGETHER) once the lines are out: the force the
 * canopy's lines put on the load, |m_l a - (gravity and drag on the load)|,
 * a the one body's acceleration dydt (of sim_derivs). */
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

int sim_derivs(double t, const double y[], double dydt[], void *params)
{
    sim_run *r = params;
    chute_sim_point p;
    chute_sim_bodies b;
    if (sim_bodies_at(r, t, y, &p, &b) != 0)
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

/* The Jacobian of sim_derivs by forward differences (each column one more
 * evaluation, its step sqrt(machine epsilon) of the state's size), and the
 * rates' change with time: for the implicit stepper of a stiff stage. */
int sim_jacobian(double t, const double y[], double *dfdy, double dfdt[], void *params)
{
    double f0[DIM], f1[DIM], yp[DIM];
    if (sim_derivs(t, y, f0, params) != GSL_SUCCESS)
        return GSL_EBADFUNC;
    memcpy(yp, y, sizeof yp);
    for (int j = 0; j < DIM; j++) {
        double h = 1.4901161193847656e-08 * fmax(fabs(y[j]), 1.0);
        yp[j] = y[j] + h;
        h = yp[j] - y[j]; /* the step as represented */
        if (sim_derivs(t, yp, f1, params) != GSL_SUCCESS)
            return GSL_EBADFUNC;
        for (int i = 0; i < DIM; i++)
            dfdy[i * DIM + j] = (f1[i] - f0[i]) / h;
        yp[j] = y[j];
    }
    double ht = 1.4901161193847656e-08 * fmax(fabs(t), 1.0);
    if (sim_derivs(t + ht, y, f1, params) != GSL_SUCCESS)
        return GSL_EBADFUNC;
    for (int i = 0; i < DIM; i++)
        dfdt[i] = (f1[i] - f0[i]) / ht;
    return GSL_SUCCESS;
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
double sim_rigid_tension(const sim_run *r, const chute_sim_point *p, const chute_sim_bodies *b,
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

double sim_link_tension(sim_run *r, double t, const double *y, const chute_sim_point *p,
                        const chute_sim_bodies *b)
{
    if (b->link != CHUTE_SIM_TOGETHER)
        return tension_of(b, y);
    double dydt[DIM];
    if (!r->lines_out || r->held || sim_derivs(t, y, dydt, r) != GSL_SUCCESS)
        return 0.0;
    return together_tension(r, b, p, y, dydt);
}

/* The load of the lines at (t, y): their tension, or (rigid) the tension
 * rigid lines would carry there (the two one body, for the opening force). */
double sim_lines_load(sim_run *r, double t, const double *y, const chute_sim_point *p,
                      const chute_sim_bodies *b, int rigid)
{
    if (!rigid)
        return sim_link_tension(r, t, y, p, b);
    if (b->link == CHUTE_SIM_LINE)
        return sim_rigid_tension(r, p, b, y);
    return sim_link_tension(r, t, y, p, b); /* one body already */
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
    if (sim_bodies_at(r, tau, yt, &p, &bd) != 0)
        return NAN;
    return sim_lines_load(r, tau, yt, &p, &bd, rigid);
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
double sim_tension_peak(sim_run *r, gsl_odeiv2_step *probe, gsl_odeiv2_system *sys,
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
int sim_take_point(double *y, const chute_sim_point *p)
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

/* Where a stage joins the two into one body (TOGETHER after they were apart
 * or joined by the lines): momentum kept (a held load's speed), at the
 * load, the canopy drawn trailing it by the distance between them. */
void sim_join_bodies(sim_run *r, const chute_sim_bodies *b, double *y)
{
    double ml = b->load_mass_kg, mp = b->pack_mass_kg + b->air_mass_kg;
    for (int k = 2; k < 4; k++)
        y[k] = y[k + 4] = r->held ? y[k] : (ml * y[k] + mp * y[k + 4]) / (ml + mp);
    r->trail_m = sqrt((y[4] - y[0]) * (y[4] - y[0]) + (y[5] - y[1]) * (y[5] - y[1]));
    y[4] = y[0];
    y[5] = y[1];
}
