/* Deployment method `reefed`: the inflation phase of a reefed canopy
 * (AFFDL-TR-66-103, Section X, the G-11A).  It stands in the chain where
 * `inflation` would.
 *
 * Section X-D-5: the unreefed canopy's filling time t_f,u comes from the
 * finite-mass equation (Eqn 18 for the circular flat G-11A).  The canopy
 * fills to the reefed inlet S_i = pi D_r^2 / 4, with D_r = L_r / pi from the
 * reefing line; the cutters, armed at about line stretch, sever the line
 * after `delay`; from the reefed inlet to full open the canopy fills as an
 * unreefed one does over the same part of its filling.  So
 *     t_f = max(delay, T_r t_f,u) + (1 - T_r) t_f,u,
 * with T_r the dimensionless time at which the inlet area of the unreefed
 * canopy reaches S_i / S_o, read from the inlet-area curve (the report's
 * Fig 10).  Fig 10 is not reproduced in the report's text: the curve is a
 * table in the system file, and the shipped G-11A file says how its points
 * were fitted.
 *
 * F_o: Eqn 4 at the snatch velocity (Section X-D-6), with the Pflanz x for
 * the whole filling time t_f, line stretch to full open, unless x is given. */
#include <chuteperf/stage.h>
#include <chuteperf/plugin.h>

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

typedef struct reefed_config {
    double reefing_line_m;
    double delay_s;
    chute_list curve_t;
    chute_list curve_area;
    double x;
    double pflanz_n;
    unsigned methods; /* opening_force (ABI 1.2) */
    int design;       /* design_load */
} reefed_config;

static const char *const methods[] = {CHUTE_OPENING_METHOD_NAMES, NULL};
static const char *const design[] = {CHUTE_OPENING_METHOD_NAMES, "max", "max_finite", NULL};

static const chute_param params[] = {
    {"reefing_line_length", "reefing line length L_r; the reefed inlet diameter is L_r / pi",
     CHUTE_PARAM_REAL, CHUTE_DIM_LENGTH, CHUTE_PARAM_REQUIRED, 0.01, 1000, 0, NULL,
     offsetof(reefed_config, reefing_line_m)},
    {"delay", "reefing cutter delay, from line stretch to disreef", CHUTE_PARAM_REAL,
     CHUTE_DIM_TIME, CHUTE_PARAM_REQUIRED, 0, 60, 0, NULL, offsetof(reefed_config, delay_s)},
    {"inlet_curve_time", "dimensionless times T = t/t_f of the inlet-area curve (Fig 10), "
                         "rising from 0 to 1",
     CHUTE_PARAM_LIST, CHUTE_DIM_NONE, CHUTE_PARAM_REQUIRED, 0, 1, 0, NULL,
     offsetof(reefed_config, curve_t)},
    {"inlet_curve_area", "inlet area over total area S_i/S_o at those times, rising",
     CHUTE_PARAM_LIST, CHUTE_DIM_NONE, CHUTE_PARAM_REQUIRED, 0, 1, 0, NULL,
     offsetof(reefed_config, curve_area)},
    {"x", "opening-force reduction factor x of Eqn 4; when absent, the Pflanz x",
     CHUTE_PARAM_REAL, CHUTE_DIM_NONE, CHUTE_PARAM_OPTIONAL, 1e-4, 2, 0, NULL,
     offsetof(reefed_config, x)},
    {"pflanz_n", "exponent n of the drag-area growth (t/t_f)^n for the Pflanz x",
     CHUTE_PARAM_REAL, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, 0.5, 10, 2, NULL,
     offsetof(reefed_config, pflanz_n)},
    CHUTE_OPENING_PARAMS(reefed_config, methods, design, methods, design),
    CHUTE_PARAM_END};

typedef struct reefed {
    chute_stage stage; /* the lifecycle helper's: the host, the system, the config */
    chute_canopy_fill fill;
    double t_reefed; /* T_r: share of the unreefed filling before the reefed inlet */
    double delay_s;
    double x_given, n;
    chute_opening_results results;
    /* simulate: this case's filling (from begin) */
    double sim_t_fu, sim_reefed_at, sim_disreef, sim_resume, sim_cds1;
    double sim_load_mass, sim_resume_nominal;
    int sim_disreefed, sim_opened;
    chute_growth_law sim_law;   /* the unreefed filling's drag area (chute_growth_law_init) */
    chute_fill_clock sim_clock; /* the filling's clock (chute_fill_clock_init) */
} reefed;

/* The drag-area ratio of the closed form's filling at time t from line
 * stretch (the cutters at `delay`), for the filling's clock. */
static double rf_ratio(double t, void *ctx)
{
    const reefed *s = ctx;
    double u = t < s->sim_reefed_at        ? t
               : t < s->sim_resume_nominal ? s->sim_reefed_at
                                           : s->sim_reefed_at + (t - s->sim_resume_nominal);
    return chute_growth_ratio(&s->sim_law, u, NULL);
}

/* The checks and what is derived from the system and the config: from
 * create (host given) and update (host NULL: no service is called). */
static int rf_setup(reefed *s, const chute_host *host, char *err, size_t errlen)
{
    const reefed_config *c = s->stage.config;
    const chute_system *sys = s->stage.sys;
    const chute_list *t = &c->curve_t, *a = &c->curve_area;
    if (t->n != a->n || t->n < 2) {
        CHUTE_REFUSE_KEY(host, "inlet_curve_area");
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                            "needs as many points as 'inlet_curve_time', at least 2 (got %d "
                            "and %d)", a->n, t->n);
    }
    for (int i = 1; i < t->n; i++)
        if (!(t->v[i] > t->v[i - 1]) || !(a->v[i] > a->v[i - 1])) {
            CHUTE_REFUSE_KEY(host, t->v[i] > t->v[i - 1] ? "inlet_curve_area"
                                                         : "inlet_curve_time");
            return chute_refuse(err, errlen, CHUTE_ERR_INPUT, "point %d does not rise", i + 1);
        }
    const char *why = chute_finite_mass_refusal(sys);
    if (why) {
        snprintf(err, errlen, "%s", why);
        return CHUTE_ERR_INPUT;
    }
    /* The reefed inlet's share of the canopy's area: (D_r / D_o)^2. */
    double d_r = c->reefing_line_m / CHUTE_PI;
    if (!(d_r < sys->nominal_diameter_m)) {
        CHUTE_REFUSE_KEY(host, "reefing_line_length");
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                            "%g m reefs to an inlet %g m across, no smaller than the canopy "
                            "(D_o = %g m)", c->reefing_line_m, d_r, sys->nominal_diameter_m);
    }
    double ratio = (d_r / sys->nominal_diameter_m) * (d_r / sys->nominal_diameter_m);
    double t_r;
    char msg[160];
    /* The curve gives area against time: read it the other way round. */
    if (chute_interpolate(a->v, t->v, a->n, ratio, &t_r, msg, sizeof msg) != CHUTE_OK) {
        CHUTE_REFUSE_KEY(host, "inlet_curve_area");
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                            "the reefed inlet ratio (L_r/pi/D_o)^2 = %.5g is not covered: %s",
                            ratio, msg);
    }
    chute_canopy_fill_init(&s->fill, sys);
    s->t_reefed = t_r;
    s->delay_s = c->delay_s;
    s->x_given = c->x;
    s->n = c->pflanz_n;
    /* the methods' results, declared from create only (update calls no host
     * service and keeps the handles) */
    if (host)
        return chute_opening_declare(host, c->methods, c->design, 1, &s->results, err, errlen);
    return CHUTE_OK;
}

/* create, update and destroy around the setup (<chuteperf/lifecycle.h>). */
CHUTE_STAGE_LIFECYCLE_EX(rf, reefed, rf_setup, CHUTE_STAGE_WORKSPACE, NULL)

static int rf_run(void *self, chute_state *st, char *err, size_t errlen)
{
    const reefed *s = self;
    double v = st->v_load_ms;
    const chute_canopy_fill *f = &s->fill;
    double t_fu;
    int rc = chute_system_filling_time(s->stage.ws, f, s->stage.sys, st->rho_kgm3, v, &t_fu, err,
                                       errlen);
    if (rc != CHUTE_OK)
        return rc;
    chute_filling_range_warning(s->stage.host, s->stage.sys, v);
    /* Section X-D-5: the cutters fire `delay` after line stretch; the canopy
     * is held at the reefed inlet only if it got there first (at T_r t_f,u).
     * A shorter delay never lets it fill faster than an unreefed canopy. */
    double reefed_at = s->t_reefed * t_fu;
    double disreef = s->delay_s > reefed_at ? s->delay_s : reefed_at;
    double t_f = disreef + (1.0 - s->t_reefed) * t_fu;
    /* The drag area grows from line stretch to full open over the whole t_f:
     * that is the filling time of the Pflanz ballistic parameter. */
    double x = chute_canopy_x(f, st->rho_kgm3, v, t_f, s->n, s->x_given);
    chute_record_event(st, "reefed inflation begins", st->t_s, v, v, NAN);
    /* the cutters fire at `delay`, before the reefed inlet or after it */
    chute_record_event(st, "disreef (reefing cutters fire)", st->t_s + s->delay_s, NAN, NAN, NAN);
    double f_o = chute_opening_force(f->cds_max_m2, st->rho_kgm3, v, x, f->k);
    rc = chute_opening_publish(s->stage.host, &s->results, f, s->stage.sys, st->rho_kgm3, v, t_f,
                               f_o, &f_o, err, errlen);
    if (rc != CHUTE_OK)
        return rc;
    chute_canopy_opened(st, t_f, x, f_o);
    return CHUTE_OK;
}

/* simulate: from line stretch the canopy fills as an unreefed one does, its
 * progress tau = c / t_f,u (t_f,u by the canopy's law at the simulated V_s;
 * c the filling's clock, chute_sim_fill_clock: the time at which a canopy
 * slowing as the closed form's would have flown the distance this one has
 * flown through the air, or the time) and its drag area growing
 * from the pack's as tau^j (j the canopy type's growth exponent, pflanz_n
 * where it gives none), the enclosed air with it; at the reefed inlet (tau
 * = T_r) the progress stops until the cutters fire, `delay` after line
 * stretch by the clock of the cutters (the disreef event; where they fire
 * before the canopy reaches the inlet it is not held), and goes on from
 * there to full open: at constant speed the closed form's t_f = max(delay,
 * T_r t_f,u) + (1 - T_r) t_f,u. */
static int rf_sim_begin(void *self, const chute_state *st, chute_sim_point *p, char *err,
                        size_t errlen)
{
    (void)st;
    reefed *s = self;
    const chute_system *sys = s->stage.sys;
    const chute_canopy_fill *f = &s->fill;
    double v = sqrt(p->load.vx_ms * p->load.vx_ms + p->load.vz_ms * p->load.vz_ms);
    int rc = chute_system_filling_time(s->stage.ws, f, sys, p->rho_load_kgm3, v, &s->sim_t_fu, err,
                                       errlen);
    if (rc != CHUTE_OK)
        return rc;
    if (!(s->sim_t_fu > 0.0) || !isfinite(s->sim_t_fu))
        return chute_refuse(err, errlen, CHUTE_ERR_PHYSICS,
                            "no filling time at the simulated V_s = %.4g m/s", v);
    if (!(sys->pack_drag_area_m2 < f->cds_max_m2))
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                            "the pack's drag area (%.4g m^2) is not below the inflated canopy's "
                            "(%.4g m^2): the canopy could not grow from it",
                            sys->pack_drag_area_m2, f->cds_max_m2);
    const chute_canopy_constants *c = sys->hdr.size >= CHUTE_SYSTEM_SIZE_1_2 ? sys->canopy : NULL;
    double j = c && isfinite(c->growth_exponent.value) ? c->growth_exponent.value : s->n;
    /* the over-inflation after disreef: the canopy type's C_x */
    double cx = c && isfinite(c->cx.value) ? c->cx.value : 1.0;
    if (chute_growth_law_init(&s->sim_law, sys->pack_drag_area_m2 / f->cds_max_m2, j, cx,
                              s->sim_t_fu) != CHUTE_OK)
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                            "no drag-area law for j = %g and C_x = %g", j, cx);
    s->sim_opened = 0;
    s->sim_reefed_at = s->t_reefed * s->sim_t_fu;
    /* the cutters fire at `delay`; the canopy is held only if it reached the
     * reefed inlet first, and goes on from there at the later of the two */
    s->sim_disreef = s->delay_s;
    s->sim_resume = NAN; /* the clock where the progress goes on: at the disreef */
    s->sim_resume_nominal = s->delay_s > s->sim_reefed_at ? s->delay_s : s->sim_reefed_at;
    s->sim_cds1 = f->cds_max_m2;
    s->sim_load_mass = sys->load_mass_kg + sys->parachute_mass_kg - sys->canopy_mass_kg;
    s->sim_disreefed = 0;
    if (!(s->sim_load_mass > 0.0) || !(sys->canopy_mass_kg > 0.0))
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                            "the simulation needs the load's and the canopy's masses");
    double k = p->rho_load_kgm3 * s->sim_cds1 /
               (2.0 * (sys->load_mass_kg + sys->parachute_mass_kg));
    if (chute_fill_clock_init(&s->sim_clock, rf_ratio, s,
                              s->sim_resume_nominal - s->sim_reefed_at + s->sim_law.t_x +
                                  s->sim_law.t_k,
                              v, k) != CHUTE_OK)
        return chute_refuse(err, errlen, CHUTE_ERR_PHYSICS,
                            "no filling clock at the simulated V_s = %.4g m/s", v);
    return CHUTE_OK;
}

/* The law's progress at the filling's clock c, as the unreefed filling's
 * time u = tau t_f,u (held at the reefed inlet until the disreef), and its
 * rate by c into *rate. */
static double rf_progress(const reefed *s, double clock, double *rate)
{
    *rate = 1.0;
    if (!s->sim_disreefed && clock < s->sim_reefed_at)
        return clock;
    if (!s->sim_disreefed) {
        *rate = 0.0; /* held at the reefed inlet */
        return s->sim_reefed_at;
    }
    if (clock < s->sim_resume)
        return clock; /* cut before the inlet: not held */
    return s->sim_reefed_at + (clock - s->sim_resume);
}

static int rf_sim_bodies(void *self, const chute_sim_point *p, chute_sim_bodies *b, char *err,
                         size_t errlen)
{
    (void)err;
    (void)errlen;
    const reefed *s = self;
    const chute_growth_law *g = &s->sim_law;
    double t = p->t_stage_s, rate, hold;
    double clock = chute_sim_fill_clock(s->stage.sys, p, 0.0, 0.0, &s->sim_clock, &rate);
    double u = rf_progress(s, clock, &hold), dratio;
    double ratio = chute_growth_ratio(g, u, &dratio), per_fraction;
    double air = chute_sim_air_mass(s->stage.sys, p->rho_pack_kgm3, ratio, &per_fraction);
    chute_sim_lines(s->stage.sys, s->sim_load_mass, s->stage.sys->canopy_mass_kg + air, b);
    b->load_mass_kg = s->sim_load_mass;
    b->load_drag_area_m2 = s->stage.sys->load_drag_area_m2;
    b->pack_mass_kg = s->stage.sys->canopy_mass_kg;
    b->pack_drag_area_m2 = ratio * s->sim_cds1;
    b->air_mass_kg = air;
    b->air_mass_rate_kgs = per_fraction * dratio * hold * rate;
    if (!s->sim_disreefed) {
        b->event = t - s->sim_disreef;
        b->event_name = "disreef (reefing cutters fire)";
        b->event_kind = CHUTE_SIM_EVENT_DISREEF;
    } else if (g->t_k > 0.0 && !s->sim_opened) {
        b->event = u - g->t_f;
        b->event_name = "canopy fully open: (C_D S)_0 reached, over-inflating to C_x";
        b->event_kind = CHUTE_SIM_EVENT_FULL_OPEN;
    } else if (g->t_k > 0.0) {
        b->event = u - (g->t_x + g->t_k);
        b->event_name = "the over-inflation settles at (C_D S)_0";
    } else {
        b->event = u - g->t_f;
        b->event_name = "canopy fully open";
    }
    return CHUTE_OK;
}

static int rf_sim_event(void *self, chute_sim_point *p, int *ends, char *err, size_t errlen)
{
    (void)err;
    (void)errlen;
    reefed *s = self;
    if (s->sim_disreefed) {
        if (s->sim_law.t_k > 0.0 && !s->sim_opened) {
            s->sim_opened = 1; /* on through the over-inflation */
            *ends = 0;
        }
        return CHUTE_OK;
    }
    {
        /* on to full open, from the inlet (or from where the canopy has
         * reached, if short of it) */
        double clock = chute_sim_fill_clock(s->stage.sys, p, 0.0, 0.0, &s->sim_clock, NULL);
        s->sim_resume = clock > s->sim_reefed_at ? clock : s->sim_reefed_at;
        s->sim_disreefed = 1;
        *ends = 0;
    }
    return CHUTE_OK;
}

static const chute_simulation rf_simulation = {.hdr = CHUTE_ABI_HEADER(chute_simulation),
                                               .begin = rf_sim_begin,
                                               .bodies = rf_sim_bodies,
                                               .event = rf_sim_event};

/* In place of inflation: from line stretch to full open. */
CHUTE_FIXED_CONTRACT_INPUTS(rf_contract,
                            /* accepts */ CHUTE_PHASE_BIT(CHUTE_PHASE_LINE_STRETCH),
                            /* leaves */ CHUTE_PHASE_OPEN,
                            /* needs */ CHUTE_HAVE_V_S,
                            /* provides */ CHUTE_HAVE_T_F | CHUTE_HAVE_F_O | CHUTE_HAVE_T_O,
                            /* ignores */ CHUTE_INPUT_SPEED,
                            /* replaces */ 0)

/* What describe and new say beyond the table: when a key becomes required,
 * a typical value and its source (ABI 1.5). */
static const chute_param_note rf_notes[] = {
    {"reefing_line_length", NULL, "20.5 ft",
     "Haak 1966, Section X-A (G-11A)"},
    {"delay", NULL, "2 s",
     "Haak 1966, Section X-B (G-11A)"},
    {"inlet_curve_time", NULL, "0, 0.113, 1",
     "a fitted stand-in for Haak 1966, Fig 10 (conf/systems/g11a.ini)"},
    {"inlet_curve_area", NULL, "0, 0.0042580, 1",
     "a fitted stand-in for Haak 1966, Fig 10 (conf/systems/g11a.ini)"},
    CHUTE_NOTE_END};

CHUTE_PLUGIN_DEFINE(.id = "reefed",
                    .summary = "reefed canopy inflation: to the reefed inlet, cutter delay, "
                               "disreef, full open (Section X)",
                    .params = params, .config_size = sizeof(reefed_config),
                    CHUTE_STAGE_CALLBACKS(rf), .run = rf_run,
                    .contract = rf_contract, .simulation = &rf_simulation, .notes = rf_notes);
