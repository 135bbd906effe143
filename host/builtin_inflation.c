/* Built-in stage `inflation`: canopy filling under finite-mass conditions
 * (Eqn 3 for the 10 % extended skirt and the G-13 hemispherical canopy,
 * Eqn 18 for the circular flat canopy) and the opening force (Eqn 4). */
#include "builtin.h"

#include "chuteperf/physics.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

typedef struct inflation_config {
    double x;        /* given x of Eqn 4, NaN to compute the Pflanz x */
    double pflanz_n; /* exponent of the drag-area growth (t/t_f)^n */
} inflation_config;

static const chute_param inflation_params[] = {
    {"x", "opening-force reduction factor x of Eqn 4; when absent, the Pflanz x is computed",
     CHUTE_PARAM_REAL, CHUTE_DIM_NONE, CHUTE_PARAM_OPTIONAL, 1e-4, 2, 0, NULL,
     offsetof(inflation_config, x)},
    {"pflanz_n", "exponent n of the drag-area growth (t/t_f)^n for the Pflanz x (2: solid cloth)",
     CHUTE_PARAM_REAL, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, 0.5, 10, 2, NULL,
     offsetof(inflation_config, pflanz_n)},
    CHUTE_PARAM_END};

typedef struct inflation {
    chute_workspace *ws;
    const chute_filling_model *model;
    double total_mass_kg; /* W_total / g = load plus complete parachute */
    double d_o_m;
    double cds_max_m2;    /* C_Do pi D_o^2 / 4 */
    double cds_load_m2;
    double k;
    double x_given;
    double n;
} inflation;

static int inflation_create(const chute_host *host, const chute_system *sys, const void *config,
                            void **self, char *err, size_t errlen)
{
    (void)host;
    const inflation_config *c = config;
    inflation *s = calloc(1, sizeof *s);
    if (!s || !(s->ws = chute_workspace_new())) {
        free(s);
        snprintf(err, errlen, "out of memory");
        return CHUTE_ERR_MEMORY;
    }
    s->model = sys->canopy_type == CHUTE_CANOPY_FLAT_CIRCULAR ? &chute_filling_eqn18
                                                              : &chute_filling_eqn3;
    s->total_mass_kg = sys->load_mass_kg + sys->parachute_mass_kg;
    s->d_o_m = sys->nominal_diameter_m;
    s->cds_max_m2 = sys->cd0 * CHUTE_PI * sys->nominal_diameter_m * sys->nominal_diameter_m / 4.0;
    s->cds_load_m2 = sys->load_drag_area_m2;
    s->k = sys->k_factor;
    s->x_given = c->x;
    s->n = c->pflanz_n;
    *self = s;
    return CHUTE_OK;
}

static int inflation_run(void *self, chute_state *st, char *err, size_t errlen)
{
    const inflation *s = self;
    if (st->phase != CHUTE_PHASE_LINE_STRETCH) {
        snprintf(err, errlen, "the canopy can fill only after line stretch: put a stage that "
                              "ends at line stretch before 'inflation' in the chain");
        return CHUTE_ERR_INPUT;
    }
    /* Section II-E: the load's speed at line stretch is the speed at the
     * beginning of the filling process. */
    double v = st->v_load_ms;
    double t_f;
    int rc = chute_filling_time(s->ws, s->model, s->total_mass_kg, st->rho_kgm3, s->d_o_m,
                                s->cds_max_m2, s->cds_load_m2, v, &t_f, err, errlen);
    if (rc != CHUTE_OK)
        return rc;
    double x = s->x_given;
    if (isnan(x))
        x = chute_pflanz_x(s->n, chute_ballistic_parameter(s->total_mass_kg, st->rho_kgm3,
                                                            s->cds_max_m2, v, t_f));
    st->t_f_s = t_f;
    st->x_factor = x;
    st->f_o_n = chute_opening_force(s->cds_max_m2, st->rho_kgm3, v, x, s->k); /* Eqn 4 */
    st->t_o_s = st->t_s + t_f;                                            /* Eqn 5 */
    st->t_s = st->t_o_s;
    st->phase = CHUTE_PHASE_OPEN;
    st->have |= CHUTE_HAVE_T_F | CHUTE_HAVE_F_O | CHUTE_HAVE_T_O;
    return CHUTE_OK;
}

static void inflation_destroy(void *self)
{
    inflation *s = self;
    if (!s)
        return;
    chute_workspace_free(s->ws);
    free(s);
}

const chute_plugin builtin_inflation = {
    CHUTE_ABI_HEADER(chute_plugin),
    "inflation",
    "canopy filling time (Eqn 3 or 18, finite mass) and opening force (Eqn 4)",
    inflation_params,
    sizeof(inflation_config),
    inflation_create,
    inflation_run,
    inflation_destroy};
