/* Built-in stage `inflation`: the canopy fills and the opening force peaks.
 *  - finite mass (personnel and cargo canopies): t_f from Eqn 3 (10 %
 *    extended skirt, and the G-13 hemispherical canopy as Section VII does)
 *    or Eqn 18 (circular flat), F_o from Eqn 4 with the Pflanz x unless x is
 *    given;
 *  - infinite mass (extraction chutes, Section XI): t_f = 8 D_o (rho/rho_0)
 *    / V_s^0.9 in ft and ft/s, F_o from Eqn 4 with a given x K.
 * t_o = t_Dt + t_f (Eqn 5), counting any stage between line stretch and the
 * start of filling. */
#include "stages/builtin.h"

#include "chuteperf/stage.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

enum { MASS_FINITE = 0, MASS_INFINITE = 1 };

typedef struct inflation_config {
    int mass;
    double x;           /* given x of Eqn 4, NaN to compute the Pflanz x */
    double pflanz_n;    /* exponent of the drag-area growth (t/t_f)^n */
    double xk;          /* x K for infinite mass */
    double d_eff_m;     /* effective diameter of a reefed canopy, NaN if none */
    unsigned methods;   /* opening_force: bit i for chute_opening_method i */
    int design;         /* design_load: a method, CHUTE_OPENING_METHOD_COUNT_ (max) or CHUTE_DESIGN_MAX_FINITE */
} inflation_config;

static const char *const mass_choices[] = {"finite", "infinite", NULL};

static const chute_param inflation_params[] = {
    {"mass", "finite: the load slows during filling (Eqns 3, 18); infinite: it does not "
             "(extraction chutes, Section XI)",
     CHUTE_PARAM_ENUM, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, 0, 1, MASS_FINITE, mass_choices,
     offsetof(inflation_config, mass)},
    {"x", "finite mass: opening-force reduction factor x of Eqn 4; when absent, the Pflanz x",
     CHUTE_PARAM_REAL, CHUTE_DIM_NONE, CHUTE_PARAM_OPTIONAL, 1e-4, 2, 0, NULL,
     offsetof(inflation_config, x)},
    {"pflanz_n", "finite mass: exponent n of the drag-area growth (t/t_f)^n for the Pflanz x "
                 "(2: solid cloth)",
     CHUTE_PARAM_REAL, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, 0.5, 10, 2, NULL,
     offsetof(inflation_config, pflanz_n)},
    {"xk", "infinite mass: the product x K of Eqn 4 (1.05 for ringslot extraction chutes)",
     CHUTE_PARAM_REAL, CHUTE_DIM_NONE, CHUTE_PARAM_OPTIONAL, 1e-3, 5, 0, NULL,
     offsetof(inflation_config, xk)},
    {"effective_diameter", "infinite mass: effective D_o of a reefed canopy, for t_f and the "
                           "drag area (12 ft for the 15 ft chute at L_r = 260 in)",
     CHUTE_PARAM_REAL, CHUTE_DIM_LENGTH, CHUTE_PARAM_OPTIONAL, 0.01, 1000, 0, NULL,
     offsetof(inflation_config, d_eff_m)},
    CHUTE_OPENING_PARAMS(inflation_config, methods, design, chute_opening_method_ids,
                         chute_design_load_ids),
    CHUTE_PARAM_END};

typedef struct inflation {
    chute_workspace *ws;
    const chute_host *host;
    chute_opening_results results; /* opening_force, design_load */
    int mass;
    chute_canopy_fill fill; /* the canopy, with the effective D_o if given */
    const chute_system *sys; /* lives until destroy */
    const inflation_config *cfg; /* the same */
    double x_given;
    double n;
    double xk;
    /* simulate: the filling time at the simulated V_s, the drag areas from
     * the pack's to the inflated one's, the growth exponent, the masses */
    double sim_t_f, sim_cds1, sim_load_mass, sim_canopy_mass;
    int sim_held, sim_opened;
    chute_growth_law sim_law;   /* the drag area's (chute_growth_law_init) */
    chute_fill_clock sim_clock; /* the filling's clock (chute_fill_clock_init) */
} inflation;

/* The drag-area ratio of the law at time t from line stretch, for the
 * filling's clock. */
static double inflation_ratio(double t, void *ctx)
{
    return chute_growth_ratio(ctx, t, NULL);
}

/* The checks and what is derived from the system and the config: from
 * create (host given) and update (host NULL: no service is called). */
static int inflation_setup(inflation *s, const chute_host *host, char *err, size_t errlen)
{
    const inflation_config *c = s->cfg;
    const chute_system *sys = s->sys;
    if (c->mass == MASS_INFINITE) {
        if (isnan(c->xk)) {
            CHUTE_REFUSE_KEY(host, "xk");
            return chute_refuse(err, errlen, CHUTE_ERR_INPUT, "required when mass = infinite");
        }
        if (!isnan(c->x)) {
            CHUTE_REFUSE_KEY(host, "x");
            return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                                "for mass = infinite give 'xk', the product x K");
        }
    } else {
        if (!isnan(c->xk) || !isnan(c->d_eff_m)) {
            CHUTE_REFUSE_KEY(host, isnan(c->xk) ? "effective_diameter" : "xk");
            return chute_refuse(err, errlen, CHUTE_ERR_INPUT, "applies to mass = infinite only");
        }
        const char *why = chute_finite_mass_refusal(sys);
        if (why) {
            snprintf(err, errlen, "%s", why);
            return CHUTE_ERR_INPUT;
        }
    }
    s->mass = c->mass;
    chute_canopy_fill_init(&s->fill, sys);
    if (!isnan(c->d_eff_m)) { /* a reefed extraction chute: D_o,eff for t_f and the area */
        s->fill.d_o_m = c->d_eff_m;
        s->fill.cds_max_m2 = sys->cd0 * CHUTE_PI * c->d_eff_m * c->d_eff_m / 4.0;
    }
    s->x_given = c->x;
    s->n = c->pflanz_n;
    s->xk = c->xk;
    return CHUTE_OK;
}

static int inflation_create(const chute_host *host, const chute_system *sys, const void *config,
                            void **self, char *err, size_t errlen)
{
    const inflation_config *c = config;
    inflation *s = calloc(1, sizeof *s);
    if (!s || !(s->ws = chute_workspace_new())) {
        free(s);
        snprintf(err, errlen, "out of memory");
        return CHUTE_ERR_MEMORY;
    }
    s->sys = sys;
    s->cfg = c;
    s->host = host;
    int rc = inflation_setup(s, host, err, errlen);
    if (rc == CHUTE_OK)
        rc = chute_opening_declare(host, c->methods, c->design, c->mass == MASS_FINITE,
                                   &s->results, err, errlen);
    if (rc != CHUTE_OK) {
        chute_workspace_free(s->ws);
        free(s);
        return rc;
    }
    *self = s;
    return CHUTE_OK;
}

static int inflation_update(void *self, char *err, size_t errlen)
{
    return inflation_setup(self, NULL, err, errlen);
}

static int inflation_run(void *self, chute_state *st, char *err, size_t errlen)
{
    const inflation *s = self;
    /* Section II-E: the load's speed at line stretch is the speed at the
     * beginning of the filling process (the aircraft's, for an extraction
     * chute: Section XI-D-5). */
    double v = st->v_load_ms;
    const chute_canopy_fill *f = &s->fill;
    double t_f, x, f_o;
    if (s->mass == MASS_INFINITE) {
        /* Section XI-D-6, -7: x K given, K included */
        t_f = chute_filling_time_infinite_mass(f->d_o_m, st->rho_kgm3, v);
        x = s->xk;
        f_o = chute_opening_force(f->cds_max_m2, st->rho_kgm3, v, s->xk, 1.0);
    } else {
        int rc = chute_system_filling_time(s->ws, f, s->sys, st->rho_kgm3, v, &t_f, err,
                                           errlen);
        if (rc != CHUTE_OK)
            return rc;
        chute_filling_range_warning(s->host, s->sys, v);
        x = chute_canopy_x(f, st->rho_kgm3, v, t_f, s->n, s->x_given);
        f_o = chute_opening_force(f->cds_max_m2, st->rho_kgm3, v, x, f->k);
    }
    /* a filling that never ends (a speed that rounds the law's t_f to
     * infinity) is the law's failure, said as such, not a bad event */
    if (!(t_f > 0.0) || !isfinite(t_f))
        return chute_refuse(err, errlen, CHUTE_ERR_PHYSICS,
                            "%s gives no finite filling time at V_s = %.4g m/s (t_f = %g s)",
                            s->mass == MASS_INFINITE
                                ? "Section XI's t_f = 8 D_o (rho/rho_0) / V_s^0.9"
                            : f->model ? f->model->equation
                                       : "t_f = n D_o / V_s",
                            v, t_f);
    int rc = chute_opening_publish(s->host, &s->results, f, s->sys, st->rho_kgm3, v, t_f, f_o,
                                   &f_o, err, errlen);
    if (rc != CHUTE_OK)
        return rc;
    chute_canopy_opened(st, t_f, x, f_o);
    return CHUTE_OK;
}

/* simulate: from line stretch the canopy's drag area grows from the pack's
 * to the inflated one's as (c/t_f)^j, j the canopy type's growth exponent
 * (pflanz_n where the type gives none), t_f by the canopy's law at the
 * simulated V_s, c the filling's clock (chute_sim_fill_clock: the time at
 * which a canopy slowing as the closed form's would have flown the distance
 * this one has flown through the air, or the time), on past (C_D S)_0 to
 * the type's C_x and back (chute_growth_law: Ludtke's over-inflation), the
 * enclosed air with it; full open where c reaches t_f (the stage goes on
 * until the over-inflation settles). */
static int inflation_sim_begin(void *self, const chute_state *st, chute_sim_point *p,
                               char *err, size_t errlen)
{
    inflation *s = self;
    const chute_system *sys = s->sys;
    const chute_canopy_fill *f = &s->fill;
    double v = sqrt(p->load.vx_ms * p->load.vx_ms + p->load.vz_ms * p->load.vz_ms);
    double rho = p->rho_load_kgm3;
    if (s->mass == MASS_INFINITE) {
        s->sim_t_f = chute_filling_time_infinite_mass(f->d_o_m, rho, v);
    } else {
        int rc = chute_system_filling_time(s->ws, f, sys, rho, v, &s->sim_t_f, err, errlen);
        if (rc != CHUTE_OK)
            return rc;
    }
    if (!(s->sim_t_f > 0.0) || !isfinite(s->sim_t_f) || !(v > 0.0))
        return chute_refuse(err, errlen, CHUTE_ERR_PHYSICS,
                            "no filling time at the simulated V_s = %.4g m/s", v);
    const chute_canopy_constants *c = sys->hdr.size >= CHUTE_SYSTEM_SIZE_1_2 ? sys->canopy : NULL;
    double j = c && isfinite(c->growth_exponent.value) ? c->growth_exponent.value : s->n;
    /* the over-inflation: the canopy type's C_x ([canopy] cx), none where
     * it gives none */
    double cx = c && isfinite(c->cx.value) ? c->cx.value : 1.0;
    if (!(sys->pack_drag_area_m2 < f->cds_max_m2))
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                            "the pack's drag area (%.4g m^2) is not below the inflated canopy's "
                            "(%.4g m^2): the canopy could not grow from it",
                            sys->pack_drag_area_m2, f->cds_max_m2);
    s->sim_cds1 = f->cds_max_m2;
    if (chute_growth_law_init(&s->sim_law, sys->pack_drag_area_m2 / f->cds_max_m2, j, cx,
                              s->sim_t_f) != CHUTE_OK)
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                            "no drag-area law for j = %g and C_x = %g", j, cx);
    s->sim_opened = 0;
    s->sim_canopy_mass = sys->canopy_mass_kg;
    /* the aircraft as the primary (an extraction chute): held by the host */
    s->sim_held = st->primary_constant_speed;
    s->sim_load_mass = s->sim_held ? INFINITY
                       : isnan(sys->load_mass_kg)
                           ? NAN
                           : sys->load_mass_kg + sys->parachute_mass_kg - sys->canopy_mass_kg;
    if (!(s->sim_load_mass > 0.0) || !(s->sim_canopy_mass > 0.0))
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                            "the simulation needs the load's and the canopy's masses");
    /* the closed form's slowing: the load and the parachute (Pflanz's m),
     * none where the aircraft holds the load */
    double k = s->sim_held ? 0.0
                           : rho * s->sim_cds1 /
                                 (2.0 * (sys->load_mass_kg + sys->parachute_mass_kg));
    if (chute_fill_clock_init(&s->sim_clock, inflation_ratio, &s->sim_law,
                              s->sim_law.t_x + s->sim_law.t_k, v, k) != CHUTE_OK)
        return chute_refuse(err, errlen, CHUTE_ERR_PHYSICS,
                            "no filling clock at the simulated V_s = %.4g m/s", v);
    return CHUTE_OK;
}

static int inflation_sim_bodies(void *self, const chute_sim_point *p, chute_sim_bodies *b,
                                char *err, size_t errlen)
{
    (void)err;
    (void)errlen;
    const inflation *s = self;
    const chute_growth_law *g = &s->sim_law;
    double rate, clock = chute_sim_fill_clock(s->sys, p, 0.0, 0.0, &s->sim_clock, &rate);
    double dratio, ratio = chute_growth_ratio(g, clock, &dratio), per_fraction;
    double air = chute_sim_air_mass(s->sys, p->rho_pack_kgm3, ratio, &per_fraction);
    chute_sim_lines(s->sys, s->sim_load_mass, s->sim_canopy_mass + air, b);
    b->load_mass_kg = s->sim_load_mass;
    b->load_drag_area_m2 = s->sim_held ? 0.0 : s->sys->load_drag_area_m2;
    b->pack_mass_kg = s->sim_canopy_mass;
    b->pack_drag_area_m2 = ratio * s->sim_cds1;
    b->air_mass_kg = air;
    b->air_mass_rate_kgs = per_fraction * dratio * rate;
    if (g->t_k > 0.0 && !s->sim_opened) {
        b->event = clock - g->t_f;
        b->event_name = "canopy fully open: (C_D S)_0 reached, over-inflating to C_x";
        b->event_kind = CHUTE_SIM_EVENT_FULL_OPEN;
    } else if (g->t_k > 0.0) {
        b->event = clock - (g->t_x + g->t_k);
        b->event_name = "the over-inflation settles at (C_D S)_0";
    } else {
        b->event = clock - g->t_f;
        b->event_name = "canopy fully open";
    }
    return CHUTE_OK;
}

static int inflation_sim_event(void *self, chute_sim_point *p, int *ends, char *err,
                               size_t errlen)
{
    (void)p;
    (void)err;
    (void)errlen;
    inflation *s = self;
    if (s->sim_law.t_k > 0.0 && !s->sim_opened) {
        s->sim_opened = 1; /* on through the over-inflation */
        *ends = 0;
    }
    return CHUTE_OK;
}

static const chute_simulation inflation_simulation = {.hdr = CHUTE_ABI_HEADER(chute_simulation),
                                                      .begin = inflation_sim_begin,
                                                      .bodies = inflation_sim_bodies,
                                                      .event = inflation_sim_event};

static void inflation_destroy(void *self)
{
    inflation *s = self;
    if (!s)
        return;
    chute_workspace_free(s->ws);
    free(s);
}

/* From line stretch (V_s known) to full open; Eqn 4's K under finite mass
 * only (an extraction chute gives x K here). */
static int inflation_contract(void *self, chute_contract *out)
{
    const inflation *s = self;
    out->accepts = CHUTE_PHASE_BIT(CHUTE_PHASE_LINE_STRETCH);
    out->leaves = CHUTE_PHASE_OPEN;
    out->needs = CHUTE_HAVE_V_S;
    out->provides = CHUTE_HAVE_T_F | CHUTE_HAVE_F_O | CHUTE_HAVE_T_O;
    out->ignores = CHUTE_INPUT_SPEED | (s->mass == MASS_INFINITE ? CHUTE_INPUT_K_FACTOR : 0);
    return CHUTE_OK;
}

/* What describe and new say beyond the table (ABI 1.5). */
static const chute_param_note inflation_notes[] = {
    {"xk", "mass = infinite", "1.05", "Haak 1966, Section XI (ringslot extraction chutes)"},
    CHUTE_NOTE_END};

const chute_plugin builtin_inflation = {
    .hdr = CHUTE_ABI_HEADER(chute_plugin),
    .id = "inflation",
    .summary = "canopy filling time and opening force: finite mass (the canopy type's law: "
               "Eqn 3, 18 or t_f = n D_o / V_s; Eqn 4) or infinite mass (Section XI)",
    .params = inflation_params,
    .config_size = sizeof(inflation_config),
    .create = inflation_create,
    .run = inflation_run,
    .destroy = inflation_destroy,
    .contract = inflation_contract,
    .update = inflation_update,
    .simulation = &inflation_simulation,
    .notes = inflation_notes,
};
