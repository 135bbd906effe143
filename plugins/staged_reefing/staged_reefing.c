/* Deployment method `staged_reefing`: a canopy opened through any number of
 * reefed stages, as NASA's CPAS parachute models and Airborne Systems'
 * DCLDYN describe it (docs/opening-methods.md, M6).  It stands in the chain
 * where `inflation` would, from line stretch to full open.
 *
 * Stages i = 1 ... N-1 are reefed, with drag-area ratios lambda_i = (C_D S)_i
 * / (C_D S)_0 and cutters firing at t_i after line stretch; stage N is full
 * open (lambda_N = 1).  Stage i starts when the cutter before it fires (line
 * stretch for stage 1), from the ratio lambda_s reached then (lambda_{i-1},
 * or less when a cutter fired early), at the speed V_i of that instant:
 *   - fill time t_f,i = n_i D_o sqrt(lambda_i - lambda_f) / V_i^k_i (D_o in
 *     ft and V_i in ft/s: with k_i = 1 the units cancel; with another k_i,
 *     n_i is in CPAS's units), lambda_f the larger of lambda_s and
 *     lambda_{i-1} (sr_fill_from: the conservative reading after an early cut);
 *   - C_D S(t) = [lambda_s + (lambda_i - lambda_s) (t / t_f,i)^e_i] (C_D S)_0,
 *     growing on past lambda_i to the over-inflation o_i lambda_i (CPAS's
 *     "C_k"), then back to lambda_i linearly over t_k,i, held until the
 *     stage's cutter fires;
 *   - a skipped stage (lambda_i equal to the one before) has no fill: the
 *     next stage starts at once, as its cutter fired with the one before.
 * The load (with the parachute) flies from line stretch, horizontally at
 * first: with `gravity = yes` (the default) in the vertical plane, dV/dt =
 * -rho V^2 C_D S(t) / (2 m) + g sin(gamma), dgamma/dt = g cos(gamma) / V,
 * dh/dt = -V sin(gamma), the density the host's at each height (a reefed
 * hold of seconds turns the path down and keeps the speed near the stage's
 * own terminal speed); with `gravity = no` under the drag alone at the
 * line-stretch density, as the report's closed-form stages fly (one stage
 * then gives Pflanz's X_1 with o = 1 and Pflanz-Ludtke's C_k with o = C_x,
 * M2 and M3).  GSL's adaptive rk8pd (error per step below 1e-10 absolute,
 * 1e-12 relative) over each smooth piece of a stage, sampled 1,000 times, each
 * peak of F = rho V^2 C_D S / 2 refined on a parabola through the samples
 * around it; a step that fails fails the case.
 *
 * Per case: each stage's filling time, peak force and its time (from line
 * stretch), the disreef peak (the full-open stage's) and the largest, which
 * is the contract's F_o and the margins' load.  t_f is the time from line
 * stretch until the drag area first reaches (C_D S)_0. */
#include <chuteperf/plugin.h>
#include <chuteperf/stage.h>

#include "staged_reefing.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

#define STEPS 1000   /* samples a piece, for its peak force */

typedef struct sr_config {
    chute_list ratios;   /* lambda_1 ... lambda_{N-1} */
    chute_list areas;    /* or the reefed drag areas (C_D S)_i */
    chute_list cutters;  /* t_1 ... t_{N-1}, from line stretch */
    chute_list n;        /* n_1 ... n_N, or none: the canopy type's fill constant */
    chute_list k;        /* k_i, or none: 1 */
    chute_list e;        /* e_i, or none: the canopy type's growth exponent j */
    chute_list o;        /* o_i, or none: 1 */
    chute_list t_k;      /* t_k,i, or none: 0 */
    int gravity;
    unsigned methods;    /* opening_force: the methods beside the staged law (bit i) */
    int design;          /* design_load: DESIGN_STAGED, a method, max or max_finite */
} sr_config;

/* The opening-force methods side by side (M1-M4 of docs/opening-methods.md)
 * for the whole opening, as the reefed stage computes them: V_s and the
 * density at line stretch, the staged opening's time to (C_D S)_0 as t_f
 * (Haak's Section X-D: the drag area grows from line stretch to full open
 * over the whole t_f); haak is Eqn 4 of a canopy filling by Haak's law,
 * which this stage does not use.  design_load: staged (the staged law's
 * largest force, the default), a method, max or max_finite (each with the
 * staged law's force among them). */
/* bit i for chute_opening_method i, but bit 0 (haak's) is none */
static const char *const method_choices[] = {"none", "infinite_mass", "pflanz", "ludtke",
                                             "momentum_impulse", NULL};
static const char *const design_choices[] = {"staged", "infinite_mass", "pflanz", "ludtke",
                                             "momentum_impulse", "max", "max_finite", NULL};
enum { DESIGN_STAGED = 0, DESIGN_MAX = CHUTE_OPENING_METHOD_COUNT_,
       DESIGN_MAX_FINITE = CHUTE_DESIGN_MAX_FINITE };

static const chute_param params[] = {
    {"drag_area_ratios", "lambda_i = (C_D S)_i / (C_D S)_0 of each reefed stage, in order, "
                         "rising (an equal one is a skipped stage); none: no reefing",
     CHUTE_PARAM_LIST, CHUTE_DIM_NONE, CHUTE_PARAM_OPTIONAL, 1e-6, 0.999999, 0, NULL,
     offsetof(sr_config, ratios)},
    {"reefed_drag_areas", "(C_D S)_i of each reefed stage, in place of drag_area_ratios: "
                          "lambda_i = (C_D S)_i / (C_Do S_o)",
     CHUTE_PARAM_LIST, CHUTE_DIM_AREA, CHUTE_PARAM_OPTIONAL, 1e-6, 1e5, 0, NULL,
     offsetof(sr_config, areas)},
    {"cutter_times", "when each reefed stage's cutters fire, from line stretch, in order",
     CHUTE_PARAM_LIST, CHUTE_DIM_TIME, CHUTE_PARAM_OPTIONAL, 0, 600, 0, NULL,
     offsetof(sr_config, cutters)},
    {"fill_constants", "n_i of t_f,i = n_i D_o sqrt(lambda_i - lambda_{i-1}) / V_i^k_i, one per "
                       "stage and full open; none: the canopy type's fill constant for each",
     CHUTE_PARAM_LIST, CHUTE_DIM_NONE, CHUTE_PARAM_OPTIONAL, 0.01, 1000, 0, NULL,
     offsetof(sr_config, n)},
    {"fill_exponents", "k_i of each stage's fill time (D_o in ft, V_i in ft/s); none: 1",
     CHUTE_PARAM_LIST, CHUTE_DIM_NONE, CHUTE_PARAM_OPTIONAL, 0, 3, 0, NULL,
     offsetof(sr_config, k)},
    {"growth_exponents", "e_i of each stage's drag-area growth (t / t_f,i)^e_i; none: the "
                         "canopy type's growth exponent j",
     CHUTE_PARAM_LIST, CHUTE_DIM_NONE, CHUTE_PARAM_OPTIONAL, 0.1, 12, 0, NULL,
     offsetof(sr_config, e)},
    {"overinflation", "o_i >= 1, the over-inflation of each stage's drag area (CPAS's C_k); "
                      "none: 1",
     CHUTE_PARAM_LIST, CHUTE_DIM_NONE, CHUTE_PARAM_OPTIONAL, 1, 3, 0, NULL,
     offsetof(sr_config, o)},
    {"overinflation_decay", "t_k,i, the time each stage's over-inflation takes to fall back; "
                            "none: 0",
     CHUTE_PARAM_LIST, CHUTE_DIM_TIME, CHUTE_PARAM_OPTIONAL, 0, 60, 0, NULL,
     offsetof(sr_config, t_k)},
    {"gravity", "yes: the load flies in the vertical plane from horizontal at line stretch, "
                "with gravity and the density along its path; no: under the drag alone at "
                "the line-stretch density, as the report's closed-form stages",
     CHUTE_PARAM_BOOL, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, 0, 1, 1, NULL,
     offsetof(sr_config, gravity)},
    {"opening_force", "the opening-force methods computed beside the staged law for the whole "
                      "opening (infinite_mass, M1; pflanz, M2; ludtke, M3; momentum_impulse, "
                      "M4; V_s at line stretch, t_f the staged time to (C_D S)_0), each a "
                      "result f_o_<method>; none (the default): the staged law alone",
     CHUTE_PARAM_CHOICES, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, 0, 0, 1u, method_choices,
     offsetof(sr_config, methods)},
    {"design_load", "the force that is F_o and the margins' load: staged (the staged law's "
                    "largest), one of opening_force's methods, max (the largest of the staged "
                    "law's and the methods') or max_finite (the same without infinite_mass)",
     CHUTE_PARAM_ENUM, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, 0, DESIGN_MAX_FINITE, 0,
     design_choices, offsetof(sr_config, design)},
    CHUTE_PARAM_END};

/* GSL's view of the flight: y = (V, gamma, h) over the time u into a stage. */
struct ode_ctx {
    const struct dynamics *d;
    const struct piece_law *p;
};

static int ode_rate(double u, const double y[], double dydt[], void *ctx);

/* A per-stage list: n items (or none: the default for each). */
static int per_stage(const chute_host *host, const chute_list *l, const char *key, int n,
                     double def, const char *def_what, double *out, char *err, size_t errlen)
{
    if (l->n != 0 && l->n != n) {
        CHUTE_REFUSE_KEY(host, key);
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                            "%d values for %d stages (the reefed ones and full open)", l->n, n);
    }
    for (int i = 0; i < n; i++) {
        out[i] = l->n ? l->v[i] : def;
        if (isnan(out[i])) {
            CHUTE_REFUSE_KEY(host, key);
            return chute_refuse(err, errlen, CHUTE_ERR_INPUT, "not given, and %s", def_what);
        }
    }
    return CHUTE_OK;
}

/* The key of the reefed stages' ratios as the config gives them. */
static const char *ratio_key(const sr_config *c)
{
    return c->areas.n ? "reefed_drag_areas" : "drag_area_ratios";
}

/* The ratios, given or from the reefed drag areas: lam[0 .. *reefed - 1],
 * one cutter time each; fill the canopy's. */
static int reefed_ratios(const sr *s, const chute_host *host, double *lam, int *reefed,
                         chute_canopy_fill *fill, char *err, size_t errlen)
{
    const sr_config *c = s->stage.config;
    const chute_system *sys = s->stage.sys;
    const char *rkey = ratio_key(c);
    if (c->areas.n && c->ratios.n) {
        CHUTE_REFUSE_KEY(host, "reefed_drag_areas");
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                            "give drag_area_ratios or reefed_drag_areas, not both");
    }
    int n = *reefed = c->areas.n ? c->areas.n : c->ratios.n;
    if (n + 1 > MAX_STAGES) {
        CHUTE_REFUSE_KEY(host, rkey);
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT, "%d reefed stages: at most %d",
                            n, MAX_STAGES - 1);
    }
    chute_canopy_fill_init(fill, sys);
    const double full = fill->cds_max_m2; /* C_Do S_o */
    for (int i = 0; i < n; i++) {
        lam[i] = c->areas.n ? c->areas.v[i] / full : c->ratios.v[i];
        if (c->areas.n && !(lam[i] < 1.0)) {
            CHUTE_REFUSE_KEY(host, rkey);
            return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                                "stage %d's drag area %g m^2 is not below the full-open C_Do S_o "
                                "= %g m^2", i + 1, c->areas.v[i], full);
        }
    }
    if (c->cutters.n != n) {
        CHUTE_REFUSE_KEY(host, n > c->cutters.n ? "cutter_times" : rkey);
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                            "%d drag-area ratio%s and %d cutter time%s: one of each per reefed "
                            "stage", n, n == 1 ? "" : "s", c->cutters.n,
                            c->cutters.n == 1 ? "" : "s");
    }
    return CHUTE_OK;
}

/* The stages in order: each one's cutters after it begins (a skipped one
 * aside), the ratios and the cutter times rising. */
static int stages_in_order(const sr_config *c, const chute_host *host, const double *lam,
                           int reefed, char *err, size_t errlen)
{
    const char *rkey = ratio_key(c);
    for (int i = 0; i < reefed; i++) {
        /* a stage whose cutters fire as it begins never opens */
        double begins = i ? c->cutters.v[i - 1] : 0.0;
        int skipped = i && lam[i] == lam[i - 1];
        if (!skipped && !(c->cutters.v[i] > begins) && !(i && c->cutters.v[i] < begins)) {
            CHUTE_REFUSE_KEY(host, "cutter_times");
            if (i == 0)
                return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                                    "stage 1's cutters fire at %g s, as the stage begins: it "
                                    "would not fill at all (the first stage is never skipped: "
                                    "give its cutters a time after 0 s)",
                                    c->cutters.v[i]);
            return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                                "stage %d's cutters fire at %g s, as the stage begins: it would "
                                "not fill at all (to skip it, give it stage %d's ratio)",
                                i + 1, c->cutters.v[i], i);
        }
        if (i == 0)
            continue;
        if (lam[i] < lam[i - 1]) {
            CHUTE_REFUSE_KEY(host, rkey);
            return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                                "stage %d's ratio %g is below stage %d's %g: the ratios may "
                                "only rise from stage to stage (an equal one is a skipped "
                                "stage)", i + 1, lam[i], i, lam[i - 1]);
        }
        if (c->cutters.v[i] < c->cutters.v[i - 1]) {
            CHUTE_REFUSE_KEY(host, "cutter_times");
            return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                                "stage %d's cutters fire at %g s, before stage %d's at %g s: "
                                "the cutter times are in the order of the stages", i + 1,
                                c->cutters.v[i], i, c->cutters.v[i - 1]);
        }
    }
    return CHUTE_OK;
}

/* Each stage's n, k, e, o and t_k (v[0..4]), given or the defaults (the
 * canopy type's fill constant and growth exponent). */
static int stage_constants(const sr *s, const chute_host *host, double v[5][MAX_STAGES],
                           char *err, size_t errlen)
{
    const sr_config *c = s->stage.config;
    const chute_system *sys = s->stage.sys;
    const chute_canopy_constants *k =
        sys->hdr.size >= CHUTE_SYSTEM_SIZE_1_2 ? sys->canopy : NULL;
    char n_what[200], e_what[200];
    snprintf(n_what, sizeof n_what, "canopy type '%s' gives no fill constant (%s): give "
                                    "fill_constants%s",
             k ? k->id : "?", k ? k->fill_constant.source : "no host of ABI 1.2",
             k && k->fill_law == CHUTE_FILL_CONSTANT_N ? ", or [canopy] fill_constant" : "");
    snprintf(e_what, sizeof e_what, "canopy type '%s' gives no growth exponent j (%s): give "
                                    "growth_exponents, or [canopy] growth_exponent",
             k ? k->id : "?", k ? k->growth_exponent.source : "no host of ABI 1.2");
    int rc;
    if ((rc = per_stage(host, &c->n, "fill_constants", s->n_stages,
                        k ? k->fill_constant.value : NAN, n_what, v[0], err, errlen)) ||
        (rc = per_stage(host, &c->k, "fill_exponents", s->n_stages, 1.0, "", v[1], err,
                        errlen)) ||
        (rc = per_stage(host, &c->e, "growth_exponents", s->n_stages,
                        k ? k->growth_exponent.value : NAN, e_what, v[2], err, errlen)) ||
        (rc = per_stage(host, &c->o, "overinflation", s->n_stages, 1.0, "", v[3], err,
                        errlen)) ||
        (rc = per_stage(host, &c->t_k, "overinflation_decay", s->n_stages, 0.0, "", v[4], err,
                        errlen))) {
        return rc;
    }
    return CHUTE_OK;
}

/* The checks and what is derived from the system and the config: from
 * create (host given) and update (host NULL: no service is called). */
static int sr_setup(sr *s, const chute_host *host, char *err, size_t errlen)
{
    const sr_config *c = s->stage.config;
    const chute_system *sys = s->stage.sys;
    if (isnan(sys->load_mass_kg))
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                            "the load's mass slows the opening: give [load]");
    double lam[MAX_STAGES];
    chute_canopy_fill fill;
    int reefed = 0, rc;
    if ((rc = reefed_ratios(s, host, lam, &reefed, &fill, err, errlen)) != CHUTE_OK ||
        (rc = stages_in_order(c, host, lam, reefed, err, errlen)) != CHUTE_OK)
        return rc;
    if (s->n_stages && s->n_stages != reefed + 1)
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT, "the number of stages changed");
    s->n_stages = reefed + 1;
    s->gravity = c->gravity;
    s->fill = fill;
    double v[5][MAX_STAGES]; /* n, k, e, o, t_k by stage */
    if ((rc = stage_constants(s, host, v, err, errlen)) != CHUTE_OK)
        return rc;
    for (int i = 0; i < reefed; i++)
        if (!(v[3][i] * lam[i] < 1.0)) {
            CHUTE_REFUSE_KEY(host, "overinflation");
            return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                                "reefed stage %d over-inflates to %g x %g = %g of (C_D S)_0: a "
                                "reefed canopy stays below its full-open drag area", i + 1,
                                v[3][i], lam[i], v[3][i] * lam[i]);
        }
    for (int i = 0; i < s->n_stages; i++) {
        stage_params *p = &s->st[i];
        p->lambda = i < reefed ? lam[i] : 1.0;
        p->cutter = i < reefed ? c->cutters.v[i] : INFINITY;
        p->n = v[0][i];
        p->k = v[1][i];
        p->e = v[2][i];
        p->o = v[3][i];
        p->t_k = v[4][i];
    }
    return CHUTE_OK;
}

/* What create makes once beyond the setup (update, with no host, finds it
 * made): the integrator (run allocates nothing) and the stage's results.  A
 * failure here is cleaned by the lifecycle helper (sr_release). */
static int sr_made_once(sr *s, const chute_host *host, char *err, size_t errlen)
{
    s->ctx = calloc(1, sizeof *s->ctx);
    s->ode = (gsl_odeiv2_system){ode_rate, NULL, 3, s->ctx};
    /* rk8pd, error per step below 1e-10 m/s, rad, m and 1e-12 relative */
    s->drv = s->ctx ? gsl_odeiv2_driver_alloc_y_new(&s->ode, gsl_odeiv2_step_rk8pd, 1e-3, 1e-10,
                                                    1e-12)
                    : NULL;
    if (!s->drv)
        return chute_refuse(err, errlen, CHUTE_ERR_MEMORY, "out of memory");
    int reefed = s->n_stages - 1;
    for (int i = 0; i < s->n_stages; i++)
        s->h_f[i] = s->h_t[i] = s->h_fill[i] = s->h_cut[i] = -1;
    s->results.methods = 0;
    const sr_config *cfg = s->stage.config;
    unsigned methods = cfg->methods & ~(1u << CHUTE_OPENING_HAAK); /* bit 0: none */
    if (cfg->design > DESIGN_STAGED && cfg->design < DESIGN_MAX &&
        !(methods & (1u << cfg->design))) {
        host->refuse_key(host->ctx, "design_load");
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                            "'%s' is not one of the methods opening_force computes: add it "
                            "there, or give design_load staged, max or max_finite",
                            design_choices[cfg->design]);
    }
    if (methods) {
        /* the kit's design among the methods: the method, max or max_finite
         * as asked; max for staged (whose force is the staged law's) */
        int design = cfg->design == DESIGN_STAGED ? CHUTE_OPENING_METHOD_COUNT_
                     : cfg->design == DESIGN_MAX_FINITE ? CHUTE_DESIGN_MAX_FINITE
                                                        : cfg->design;
        int rc = chute_opening_declare(host, methods, design, 1, &s->results, err, errlen);
        if (rc != CHUTE_OK)
            return rc;
    }
    /* Results: each reefed stage's, then full open's (the disreef peak). */
    for (int i = 0; i < s->n_stages && reefed > 0; i++) {
        char name[4][48], symbol[4][24], help[4][140];
        int last = i == s->n_stages - 1;
        if (last) {
            snprintf(name[0], 48, "f_disreef");
            snprintf(name[1], 48, "t_peak_disreef_from_line_stretch");
            snprintf(name[2], 48, "t_fill_disreef");
            snprintf(symbol[0], 24, "F_disreef");
            snprintf(symbol[1], 24, "t_pk,disreef");
            snprintf(symbol[2], 24, "t_f,disreef");
        } else {
            snprintf(name[0], 48, "f_reefed_%d", i + 1);
            snprintf(name[1], 48, "t_peak_reefed_%d_from_line_stretch", i + 1);
            snprintf(name[2], 48, "t_fill_reefed_%d", i + 1);
            snprintf(name[3], 48, "f_cut_reefed_%d", i + 1);
            snprintf(symbol[0], 24, "F_r%d", i + 1);
            snprintf(symbol[1], 24, "t_pk,r%d", i + 1);
            snprintf(symbol[2], 24, "t_f,r%d", i + 1);
            snprintf(symbol[3], 24, "F_cut,r%d", i + 1);
        }
        const char *what = last ? "the full-open stage after disreef" : "reefed stage";
        snprintf(help[0], 140, "peak of the inflation of %s%.0d (a local maximum after its "
                               "start, not the force at the cut before it)",
                 what, last ? 0 : i + 1);
        snprintf(help[1], 140, "time of that peak, from line stretch");
        snprintf(help[2], 140, "fill time of %s%.0d (empty: skipped, or cut before it filled)",
                 what, last ? 0 : i + 1);
        snprintf(help[3], 140, "force as reefed stage %d's cutters fire", i + 1);
        const chute_dimension dims[4] = {CHUTE_DIM_FORCE, CHUTE_DIM_TIME, CHUTE_DIM_TIME,
                                         CHUTE_DIM_FORCE};
        int *handles[4] = {&s->h_f[i], &s->h_t[i], &s->h_fill[i], &s->h_cut[i]};
        for (int r = 0; r < (last ? 3 : 4); r++) {
            chute_result_decl d = {.hdr = CHUTE_ABI_HEADER(chute_result_decl), .name = name[r],
                                   .symbol = symbol[r], .dim = dims[r], .help = help[r]};
            if ((*handles[r] = host->declare_result(host->ctx, &d, err, errlen)) < 0)
                return CHUTE_ERR_INPUT;
        }
    }
    return CHUTE_OK;
}

/* The lifecycle's setup: the checks and what is derived, and from create
 * what is made once. */
static int sr_lifecycle_setup(sr *s, const chute_host *host, char *err, size_t errlen)
{
    int rc = sr_setup(s, host, err, errlen);
    return rc != CHUTE_OK || !host ? rc : sr_made_once(s, host, err, errlen);
}

/* What destroy frees beside the instance. */
static void sr_release(void *self)
{
    sr *s = self;
    if (s->drv)
        gsl_odeiv2_driver_free(s->drv);
    free(s->ctx);
}

/* create, update and destroy (<chuteperf/lifecycle.h>). */
CHUTE_STAGE_LIFECYCLE_EX(sr, sr, sr_lifecycle_setup, 0, sr_release)

double sr_ratio_at(const piece_law *p, double u)
{
    if (p->t_f <= 0.0)
        return p->l0;
    if (u <= p->t_grow)
        return p->l0 + (p->l1 - p->l0) * pow(u / p->t_f, p->e);
    if (p->t_k > 0.0 && u < p->t_grow + p->t_k)
        return p->o * p->l1 + (p->l1 - p->o * p->l1) * (u - p->t_grow) / p->t_k;
    return p->l1;
}

typedef struct peak {
    double f, t;
} peak;

/* A stage's window, from its start (the cut before it, or line stretch) to
 * its cutters (or its end): the inflation's peak in it, a local maximum of
 * the force after the window's start (not the force at the cut that opens
 * it), or its end where the force still rises there; and the force at its
 * end (at its own cutters). */
typedef struct window {
    peak inflation;       /* f 0: none (the force only fell after the cut) */
    double f_prev2, f_prev; /* the last two samples, across the window's pieces */
    double t_prev;
    int samples;
} window;

/* The lambda under t_f,i's square root (docs/opening-methods.md, M6): CPAS's
 * formula as written, lambda_{i-1}, where the stage before was cut before
 * it filled (the ratio reached, lambda_s, below it): the shorter fill and the
 * higher peak, the conservative reading (the reached lambda_s gave a 4 %
 * lower stage-2 peak in the review's case); lambda_s where the stage before
 * over-inflated past lambda_{i-1}, as the formula's Delta lambda is then the
 * smaller; 0 for the first stage.  The drag area itself grows from lambda_s
 * in either case. */
double sr_fill_from(const sr *s, int i, double lambda_s)
{
    if (i == 0)
        return 0.0;
    double prev = s->st[i - 1].lambda;
    return prev > lambda_s && s->st[i].lambda > prev ? prev : lambda_s;
}

/* The flight: speed, path angle below horizontal, height. */
typedef struct flight {
    double v, gamma, h;
} flight;

typedef struct dynamics {
    const chute_host *host;
    int gravity;
    double rho0;   /* the line-stretch density, without gravity */
    double area;   /* (C_D S)_0 */
    double mass;   /* load and parachute */
} dynamics;

static double density(const dynamics *d, double h)
{
    return d->gravity ? d->host->density(d->host->ctx, h) : d->rho0;
}

static flight rate(const dynamics *d, const piece_law *p, double u, flight x)
{
    double rho = density(d, x.h);
    flight r = {-rho * d->area * sr_ratio_at(p, u) * x.v * x.v / (2.0 * d->mass), 0.0, 0.0};
    if (d->gravity) {
        r.v += CHUTE_G0 * sin(x.gamma);
        r.gamma = CHUTE_G0 * cos(x.gamma) / x.v;
        r.h = -x.v * sin(x.gamma);
    }
    return r;
}

static double force(const dynamics *d, const piece_law *p, double u, flight x)
{
    return 0.5 * density(d, x.h) * d->area * sr_ratio_at(p, u) * x.v * x.v;
}

static int ode_rate(double u, const double y[], double dydt[], void *ctx)
{
    const struct ode_ctx *c = ctx;
    flight r = rate(c->d, c->p, u, (flight){y[0], y[1], y[2]});
    dydt[0] = r.v;
    dydt[1] = r.gamma;
    dydt[2] = r.h;
    return isfinite(r.v) && isfinite(r.gamma) && isfinite(r.h) ? GSL_SUCCESS : GSL_EBADFUNC;
}

/* The top of the parabola through three samples a step apart, the middle
 * the largest: its value *fm and its place *dd in steps from the middle.
 * 0 where the three are not concave (no top to refine). */
static int parabola_peak(double f0, double f1, double f2, double *fm, double *dd)
{
    double den = f0 - 2.0 * f1 + f2;
    if (!(den < 0.0))
        return 0;
    *dd = 0.5 * (f0 - f2) / den;
    *fm = f1 - 0.25 * (f0 - f2) * *dd;
    return 1;
}

/* Integrates the flight over [u0, u1] of a stage (GSL's adaptive rk8pd,
 * sampled STEPS times), keeping the largest force.  Returns a GSL status. */
static int integrate(const sr *s, const dynamics *d, const piece_law *p, double u0, double u1,
                     double t_start, flight *x, peak *best, window *w)
{
    if (!(u1 > u0))
        return GSL_SUCCESS;
    s->ctx->d = d;
    s->ctx->p = p;
    gsl_odeiv2_driver_reset(s->drv);
    gsl_odeiv2_driver_reset_hstart(s->drv, (u1 - u0) / STEPS);
    double h = (u1 - u0) / STEPS, u = u0, y[3] = {x->v, x->gamma, x->h};
    double f_prev2 = NAN, f_prev = NAN;
    for (int i = 0; i <= STEPS; i++) {
        double f = force(d, p, u, (flight){y[0], y[1], y[2]});
        if (f > best->f) {
            best->f = f;
            best->t = t_start + u;
        }
        /* A maximum inside: refine on the parabola through its samples. */
        double fm, dd;
        if (i >= 2 && f_prev > f_prev2 && f_prev >= f && parabola_peak(f_prev2, f_prev, f, &fm, &dd) &&
            fm > best->f) {
            best->f = fm;
            best->t = t_start + u - h + dd * h;
        }
        f_prev2 = f_prev;
        f_prev = f;
        /* The window's samples, its pieces one after the other (a piece's
         * first sample is the last one's end: counted once): each local
         * maximum after the window's start is an inflation peak. */
        if (!(i == 0 && w->samples > 0)) {
            if (w->samples >= 2 && w->f_prev > w->f_prev2 && w->f_prev >= f) {
                /* refined on the parabola where its samples are a step apart */
                double tm = w->t_prev;
                if (i >= 2 && parabola_peak(w->f_prev2, w->f_prev, f, &fm, &dd))
                    tm = w->t_prev + dd * h;
                else
                    fm = w->f_prev;
                if (fm > w->inflation.f) {
                    w->inflation.f = fm;
                    w->inflation.t = tm;
                }
            }
            w->f_prev2 = w->f_prev;
            w->f_prev = f;
            w->t_prev = t_start + u;
            w->samples++;
        }
        if (i == STEPS)
            break;
        double target = i + 1 == STEPS ? u1 : u0 + (i + 1) * h;
        int rc = gsl_odeiv2_driver_apply(s->drv, &u, target, y);
        if (rc != GSL_SUCCESS)
            return rc;
    }
    *x = (flight){y[0], y[1], y[2]};
    return GSL_SUCCESS;
}

typedef struct stage_event {
    double t, force;
    const char *what;
} stage_event;

/* Event names are literals of the plugin's: one per stage. */
static const char *const filled_names[MAX_STAGES - 1] = {
    "reefed stage 1 filled to its drag area", "reefed stage 2 filled to its drag area",
    "reefed stage 3 filled to its drag area", "reefed stage 4 filled to its drag area",
    "reefed stage 5 filled to its drag area", "reefed stage 6 filled to its drag area",
    "reefed stage 7 filled to its drag area"};
static const char *const peak_names[MAX_STAGES - 1] = {
    "peak force of reefed stage 1", "peak force of reefed stage 2",
    "peak force of reefed stage 3", "peak force of reefed stage 4",
    "peak force of reefed stage 5", "peak force of reefed stage 6",
    "peak force of reefed stage 7"};
const char *const sr_cutter_names[MAX_STAGES - 1] = {
    "disreef: reefed stage 1's cutters fire", "disreef: reefed stage 2's cutters fire",
    "disreef: reefed stage 3's cutters fire", "disreef: reefed stage 4's cutters fire",
    "disreef: reefed stage 5's cutters fire", "disreef: reefed stage 6's cutters fire",
    "disreef: reefed stage 7's cutters fire"};

/* sr_run's flight through the stages: the load's flight, the time from
 * line stretch and the ratio reached, full open's time, the largest force,
 * the stage's events. */
typedef struct sr_flight {
    flight x;
    double t, lambda, t_open, f_max;
    stage_event ev[3];
} sr_flight;

/* Stage i's fill from the ratio reached (it rises above it): its law, the
 * flight over its pieces to its cutters (or, the last, to the end of its
 * over-inflation), its peaks, *t_filled where it filled first. */
static int fill_stage(const sr *s, const dynamics *d, const chute_state *st, int i,
                      sr_flight *r, peak *best, window *win, double *t_filled, char *err,
                      size_t errlen)
{
    const chute_canopy_fill *f = &s->fill;
    const stage_params *p = &s->st[i];
    int last = i == s->n_stages - 1;
    double lambda = r->lambda, t = r->t;
    piece_law law = {lambda, p->lambda, 0, p->e, p->o, 0, p->t_k};
    double v = r->x.v;
    law.t_f = p->n * (f->d_o_m / FT) * sqrt(p->lambda - sr_fill_from(s, i, lambda)) /
              pow(v / FT, p->k);
    /* to the over-inflation o lambda_i */
    law.t_grow = law.t_f * pow((p->o * p->lambda - lambda) / (p->lambda - lambda),
                               1.0 / p->e);
    if (!(law.t_f > 0.0) || isinf(law.t_f) || !(law.t_grow >= law.t_f))
        return chute_refuse(err, errlen, CHUTE_ERR_PHYSICS,
                            "stage %d has no fill time at %g m/s", i + 1, v);
    double u_end = last ? law.t_grow + law.t_k : p->cutter - t;
    if (!last && u_end < 0.0)
        u_end = 0.0;
    /* the pieces: growth, decay, hold (each smooth) */
    double cuts[3] = {law.t_grow, law.t_grow + law.t_k, u_end};
    double u = 0.0;
    for (int c = 0; c < 3 && u < u_end; c++) {
        double u1 = cuts[c] < u_end ? cuts[c] : u_end;
        int grc = integrate(s, d, &law, u, u1, t, &r->x, best, win);
        if (grc != GSL_SUCCESS)
            return chute_refuse(err, errlen, CHUTE_ERR_NUMERIC,
                                "stage %d: the flight's integration failed (GSL: %s)",
                                i + 1, gsl_strerror(grc));
        if (!(r->x.v > 0.0) || !isfinite(r->x.v) || !(r->x.h > st->landing_altitude_m))
            return chute_refuse(err, errlen, CHUTE_ERR_PHYSICS,
                                !(r->x.h > st->landing_altitude_m)
                                    ? "stage %d: the load reaches the ground before "
                                      "the canopy is open"
                                    : "stage %d: the integration failed",
                                i + 1);
        u = u1;
    }
    /* the window's end: its inflation still rising into the cut is
     * the peak there */
    if (win->samples >= 2 && win->f_prev > win->f_prev2 && win->f_prev > win->inflation.f) {
        win->inflation.f = win->f_prev;
        win->inflation.t = win->t_prev;
    }
    /* The stage filled when its drag area first reached lambda_i:
     * t_f,i into it (full open: (C_D S)_0), unless its cutters fired
     * first. */
    if (law.t_f <= u_end)
        *t_filled = t + law.t_f;
    if (last)
        r->t_open = t + law.t_f;
    r->lambda = sr_ratio_at(&law, u_end);
    r->t += u_end;
    return CHUTE_OK;
}

/* The stage's events in time order: filled, its peak, its cutters
 * (a stage without a rise has none: no fill, its cutters fire with
 * the ones before, and the next starts at once).  Full open is the
 * host's "canopy fully open" event, below. */
static void stage_events(const sr *s, chute_state *st, int i, int rose, sr_flight *r,
                         const peak *stage_peak, const window *win, double t_filled)
{
    int last = i == s->n_stages - 1;
    stage_event *ev = r->ev;
    ev[0] = (stage_event){last ? NAN : t_filled, NAN, last ? "" : filled_names[i]};
    ev[1] = (stage_event){rose && stage_peak->f > 0.0 ? stage_peak->t : NAN, stage_peak->f,
                          last ? (s->n_stages > 1 ? "peak force after disreef"
                                                  : "peak force of the opening")
                               : peak_names[i]};
    ev[2] = (stage_event){!last && rose ? r->t : NAN, rose ? win->f_prev : NAN,
                          last ? "" : sr_cutter_names[i]};
    for (int a = 0; a < 3; a++)
        for (int b = a + 1; b < 3; b++)
            if (!isnan(ev[b].t) && (isnan(ev[a].t) || ev[b].t < ev[a].t)) {
                stage_event tmp = ev[a];
                ev[a] = ev[b];
                ev[b] = tmp;
            }
    if (!last)
        for (int a = 0; a < 3 && !isnan(ev[a].t); a++)
            chute_record_event(st, ev[a].what, st->t_s + ev[a].t, NAN, NAN, ev[a].force);
}

/* Stage i's declared results: its peak and its time, the force at its
 * cutters, its fill time. */
static void stage_results(const sr *s, int i, int rose, const peak *stage_peak,
                          const window *win, double t_filled, double t_begin)
{
    const chute_host *host = s->stage.host;
    if (s->h_f[i] >= 0 && rose) { /* a stage without a rise has none */
        if (stage_peak->f > 0.0) { /* none where the force only fell after the cut */
            host->set_result(host->ctx, s->h_f[i], stage_peak->f);
            host->set_result(host->ctx, s->h_t[i], stage_peak->t);
        }
        if (s->h_cut[i] >= 0 && isfinite(win->f_prev))
            host->set_result(host->ctx, s->h_cut[i], win->f_prev);
        /* the fill time, where the stage filled before its cutters fired */
        if (!isnan(t_filled))
            host->set_result(host->ctx, s->h_fill[i], t_filled - t_begin);
    }
}

/* Stage i flown from where the one before left the flight. */
static int fly_stage(const sr *s, const dynamics *d, chute_state *st, int i, sr_flight *r,
                     char *err, size_t errlen)
{
    const stage_params *p = &s->st[i];
    double t = r->t, lambda = r->lambda;
    peak best = {0.0, t};
    window win = {{0.0, t}, NAN, NAN, t, 0};
    double t_filled = NAN, t_begin = t;
    int rose = p->lambda > lambda;
    if (!rose && (i == 0 || p->lambda > s->st[i - 1].lambda)) {
        /* not a skipped stage: the one before over-inflated past it */
        char msg[200];
        snprintf(msg, sizeof msg, "stage %d starts at %.4g of (C_D S)_0, above its own %.4g "
                                  "(the over-inflation of the stage before): no fill of its "
                                  "own", i + 1, lambda, p->lambda);
        s->stage.host->case_warning(s->stage.host->ctx, msg);
    }
    if (rose) {
        int rc = fill_stage(s, d, st, i, r, &best, &win, &t_filled, err, errlen);
        if (rc != CHUTE_OK)
            return rc;
    }
    /* the stage's peak: its inflation's, after the cut that opens its
     * window (one stage alone: the opening's, its largest force) */
    peak stage_peak = s->n_stages == 1 ? best : win.inflation;
    stage_events(s, st, i, rose, r, &stage_peak, &win, t_filled);
    if (best.f > r->f_max)
        r->f_max = best.f;
    if (stage_peak.f > r->f_max) /* a refined inflation peak is a force of the opening too */
        r->f_max = stage_peak.f;
    stage_results(s, i, rose, &stage_peak, &win, t_filled, t_begin);
    return CHUTE_OK;
}

/* F_o: the staged law's largest force, or where opening_force names
 * methods, design_load's choice among them and it. */
static int opening_force(const sr *s, const chute_state *st, double rho, const sr_flight *r,
                         double *f_o, char *err, size_t errlen)
{
    *f_o = r->f_max;
    if (s->results.methods) {
        /* the methods beside the staged law, for the whole opening, as the
         * stage kit publishes them (a method with no value at the case left
         * empty and warned about); design: the kit's choice among them */
        double design_n;
        int dl = ((const sr_config *)s->stage.config)->design;
        int rc = chute_opening_publish(s->stage.host, &s->results, &s->fill, s->stage.sys, rho,
                                       st->v_load_ms, r->t_open, NAN, &design_n, err, errlen);
        if (rc == CHUTE_ERR_PHYSICS && dl == DESIGN_STAGED)
            rc = CHUTE_OK; /* no method has a value: the staged law's force stands */
        if (rc != CHUTE_OK)
            return rc;
        if (dl > DESIGN_STAGED && dl < DESIGN_MAX)
            *f_o = design_n;
        else if (dl != DESIGN_STAGED && design_n > *f_o)
            *f_o = design_n; /* max, max_finite: with the staged law's among them */
    }
    return CHUTE_OK;
}

/* The closed-form descent after it counts the whole height. */
static void height_lost(const sr *s, const chute_state *st, const flight *x)
{
    double lost = st->release_altitude_m - x->h, height = st->release_altitude_m -
                                                          st->landing_altitude_m;
    if (s->gravity && lost > 0.01 * height) {
        char msg[240];
        snprintf(msg, sizeof msg, "the opening lost %.0f m (%.0f ft) of the %.0f m (%.0f ft) to "
                                  "the ground, which the descent's t_T (Eqn 7) still counts",
                 lost, lost / FT, height, height / FT);
        s->stage.host->case_warning(s->stage.host->ctx, msg);
    }
}

static int sr_run(void *self, chute_state *st, char *err, size_t errlen)
{
    const sr *s = self;
    const chute_canopy_fill *f = &s->fill;
    double rho = st->rho_kgm3, v = st->v_load_ms;
    const dynamics d = {s->stage.host, s->gravity, rho, f->cds_max_m2, f->total_mass_kg};
    /* line stretch: at the release altitude less nothing the closed-form
     * stages before it lost (they fly horizontally) */
    sr_flight r = {.x = {v, 0.0, st->release_altitude_m}, .t = 0.0, .lambda = 0.0,
                   .t_open = NAN, .f_max = 0.0};
    chute_record_event(st, "lines stretched: the first stage begins to fill", st->t_s, v, v,
                       NAN);
    for (int i = 0; i < s->n_stages; i++) {
        int rc = fly_stage(s, &d, st, i, &r, err, errlen);
        if (rc != CHUTE_OK)
            return rc;
    }
    if (!(r.f_max > 0.0) || !(r.t_open > 0.0))
        return chute_refuse(err, errlen, CHUTE_ERR_PHYSICS, "the canopy did not open");
    /* Open: the results, the phase and the full-open event, with the
     * disreef peak's event in its place in time (it may come after full
     * open, in the over-inflation). */
    double q = 0.5 * rho * st->v_load_ms * st->v_load_ms;
    double t0 = st->t_s, t_open = r.t_open;
    double f_o;
    int rc = opening_force(s, st, rho, &r, &f_o, err, errlen);
    if (rc != CHUTE_OK)
        return rc;
    const stage_event *ev = r.ev;
    st->t_f_s = t_open;
    st->x_factor = f_o / (q * f->cds_max_m2); /* C_k: F_o / (q_s (C_D S)_0) */
    st->f_o_n = f_o;
    st->t_o_s = t0 + t_open;
    for (int a = 0; a < 3; a++)
        if (!isnan(ev[a].t) && ev[a].t < t_open && *ev[a].what)
            chute_record_event(st, ev[a].what, t0 + ev[a].t, NAN, NAN, ev[a].force);
    chute_record_event(st, "canopy fully open: the drag area reaches (C_D S)_0", st->t_o_s, NAN,
                       NAN, NAN);
    for (int a = 0; a < 3; a++)
        if (!isnan(ev[a].t) && ev[a].t >= t_open && *ev[a].what)
            chute_record_event(st, ev[a].what, t0 + ev[a].t, NAN, NAN, ev[a].force);
    st->t_s = st->t_o_s;
    st->phase = CHUTE_PHASE_OPEN;
    st->have |= CHUTE_HAVE_T_F | CHUTE_HAVE_F_O | CHUTE_HAVE_T_O;
    height_lost(s, st, &r.x);
    return CHUTE_OK;
}

/* In place of inflation: from line stretch to full open. */
CHUTE_FIXED_CONTRACT_INPUTS(sr_contract,
                            /* accepts */ CHUTE_PHASE_BIT(CHUTE_PHASE_LINE_STRETCH),
                            /* leaves */ CHUTE_PHASE_OPEN,
                            /* needs */ CHUTE_HAVE_V_S,
                            /* provides */ CHUTE_HAVE_T_F | CHUTE_HAVE_F_O | CHUTE_HAVE_T_O,
                            /* ignores */ CHUTE_INPUT_SPEED | CHUTE_INPUT_K_FACTOR,
                            /* replaces */ 0)

/* What describe and new say beyond the table: when a key becomes required,
 * a typical value and its source (ABI 1.5). */
static const chute_param_note sr_notes[] = {
    {"drag_area_ratios", NULL, "0.06, 0.20",
     "illustrative, of the order published for CPAS (conf/examples/ringsail-3-stage.ini)"},
    {"cutter_times", "drag_area_ratios is given (or reefed_drag_areas): one per reefed stage",
     "10 s, 16 s",
     "illustrative (conf/examples/ringsail-3-stage.ini)"},
    {"fill_constants", "the canopy type gives no fill constant n (one per stage and full open)",
     "7, 7, 7", "Knacke 1991, Table 5-6 (ringsail)"},
    {"growth_exponents", "the canopy type gives no growth exponent j (one per stage and full "
                         "open)", "1, 1, 1", "illustrative (conf/examples/ringsail-3-stage.ini)"},
    CHUTE_NOTE_END};

CHUTE_PLUGIN_DEFINE(.id = "staged_reefing",
                    .summary = "a canopy opened through reefed stages (CPAS, DCLDYN: M6): each "
                               "stage's fill, peak and disreef peak",
                    .params = params, .config_size = sizeof(sr_config),
                    CHUTE_STAGE_CALLBACKS(sr), .run = sr_run, .contract = sr_contract,
                    .simulation = &sr_simulation, .notes = sr_notes);
