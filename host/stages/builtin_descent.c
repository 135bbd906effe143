/* Built-in stage `descent`: rate of descent (Eqn 6) and total time down
 * (Eqn 7). */
#include "stages/builtin.h"

#include "chuteperf/physics.h"
#include "chuteperf/stage.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static const chute_param descent_params[] = {CHUTE_PARAM_END};

typedef struct descent {
    chute_host host;
    double weight_n; /* W_total = W_b + W_p */
    double d_o_m;
    double cd0;
    const chute_system *sys; /* create's, until destroy */
    /* simulate: the time the lines settle in after full open, and whether
     * they have (the two bodies then one) */
    double sim_settle_s;
    int sim_settled;
} descent;

/* The lines' oscillation after full open decays as exp(-c t / (2 mu)): it
 * is given this many e-foldings (1e-3 of its amplitude) before the canopy
 * and the load fly on as one body, so that joining them adds no spike to
 * the line tension. */
#define SETTLE_E_FOLDINGS 6.907755278982137 /* ln(1000) */
#define SETTLE_MAX_S 30.0

static int descent_setup(descent *s, char *err, size_t errlen)
{
    const chute_system *sys = s->sys;
    if (isnan(sys->load_mass_kg)) {
        snprintf(err, errlen, "the descent needs the load's weight: the file has no [load]");
        return CHUTE_ERR_INPUT;
    }
    s->weight_n = (sys->load_mass_kg + sys->parachute_mass_kg) * CHUTE_G0;
    s->d_o_m = sys->nominal_diameter_m;
    s->cd0 = sys->cd0;
    return CHUTE_OK;
}

static int descent_create(const chute_host *host, const chute_system *sys, const void *config,
                          void **self, char *err, size_t errlen)
{
    (void)config;
    descent *s = calloc(1, sizeof *s);
    if (!s) {
        snprintf(err, errlen, "out of memory");
        return CHUTE_ERR_MEMORY;
    }
    s->host = *host;
    s->sys = sys;
    int rc = descent_setup(s, err, errlen);
    if (rc != CHUTE_OK) {
        free(s);
        return rc;
    }
    *self = s;
    return CHUTE_OK;
}

static int descent_update(void *self, char *err, size_t errlen)
{
    return descent_setup(self, err, errlen);
}

/* The aircraft as the primary body (an extraction chute's own deployment):
 * nothing descends under the canopy. */
static int descent_refuses(const chute_state *st, char *err, size_t errlen)
{
    if (!st->primary_constant_speed)
        return CHUTE_OK;
    return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                        "the primary body is the aircraft (an extraction chute's own "
                        "deployment, [extraction] role = extraction_chute): nothing descends "
                        "under the canopy; end the chain at its inflation");
}

static int descent_run(void *self, chute_state *st, char *err, size_t errlen)
{
    const descent *s = self;
    int rc = descent_refuses(st, err, errlen);
    if (rc != CHUTE_OK)
        return rc;
    /* Eqn 6: rho_ave is the mean of the densities at the release altitude
     * and the landing zone (method notes; the density at mid-height differs
     * by under 0.1 %). */
    double rho_lz = s->host.density(s->host.ctx, st->landing_altitude_m);
    double rho_ave = 0.5 * (st->rho_kgm3 + rho_lz);
    st->v_e_ms = chute_descent_velocity(s->weight_n, s->d_o_m, s->cd0, rho_ave);
    /* Eqn 7: the report's 1500 ft is the height of release above the
     * landing zone; no altitude is lost during the opening. */
    st->t_t_s = chute_time_down(st->t_o_s, st->release_altitude_m - st->landing_altitude_m,
                                st->v_e_ms);
    st->v_load_ms = st->v_e_ms;
    chute_record_event(st, "touchdown", st->t_t_s, st->v_e_ms, st->v_e_ms, NAN);
    st->t_s = st->t_t_s;
    st->phase = CHUTE_PHASE_DOWN;
    st->have |= CHUTE_HAVE_V_E | CHUTE_HAVE_T_T;
    return CHUTE_OK;
}

/* simulate: the canopy and the load stay joined by the lines (a
 * spring-damper, chute_sim_lines) until the lines' oscillation after full
 * open has settled (SETTLE_E_FOLDINGS of its decay), then descend as one
 * body, the lines rigid, with the inflated canopy's drag area and the
 * load's (Eqn 6 leaves the load's out) and the enclosed air, to the ground
 * (the host's event). */
static int descent_sim_begin(void *self, const chute_state *st, chute_sim_point *p, char *err,
                             size_t errlen)
{
    descent *s = self;
    int rc = descent_refuses(st, err, errlen);
    if (rc != CHUTE_OK)
        return rc;
    const chute_system *sys = s->sys;
    if (isnan(sys->load_mass_kg))
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT, "a descent needs the [load]");
    double ml = sys->load_mass_kg + sys->parachute_mass_kg - sys->canopy_mass_kg;
    double mc = sys->canopy_mass_kg + chute_sim_air_mass(sys, p->rho_pack_kgm3, 1.0, NULL);
    chute_sim_bodies b = {.hdr = CHUTE_ABI_HEADER(chute_sim_bodies)};
    chute_sim_lines(sys, ml, mc, &b);
    double mu = ml * mc / (ml + mc), decay = b.line_damping_nspm / (2.0 * mu);
    s->sim_settle_s = decay > 0.0 ? SETTLE_E_FOLDINGS / decay : SETTLE_MAX_S;
    if (!(s->sim_settle_s < SETTLE_MAX_S))
        s->sim_settle_s = SETTLE_MAX_S;
    s->sim_settled = 0;
    return CHUTE_OK;
}

static int descent_sim_bodies(void *self, const chute_sim_point *p, chute_sim_bodies *b,
                              char *err, size_t errlen)
{
    const descent *s = self;
    const chute_system *sys = s->sys;
    if (isnan(sys->load_mass_kg))
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT, "a descent needs the [load]");
    double ml = sys->load_mass_kg + sys->parachute_mass_kg - sys->canopy_mass_kg;
    double air = chute_sim_air_mass(sys, p->rho_pack_kgm3, 1.0, NULL);
    if (!s->sim_settled) {
        chute_sim_lines(sys, ml, sys->canopy_mass_kg + air, b);
        b->event = p->t_stage_s - s->sim_settle_s;
        b->event_name = "the lines settled after full open: canopy and load as one body";
    } else {
        b->link = CHUTE_SIM_TOGETHER;
        b->event_name = NULL; /* the ground ends it */
    }
    b->load_mass_kg = ml;
    b->load_drag_area_m2 = sys->load_drag_area_m2;
    b->pack_mass_kg = sys->canopy_mass_kg;
    b->pack_drag_area_m2 = sys->cd0 * CHUTE_PI * sys->nominal_diameter_m * sys->nominal_diameter_m /
                           4.0;
    b->air_mass_kg = air;
    return CHUTE_OK;
}

static int descent_sim_event(void *self, chute_sim_point *p, int *ends, char *err,
                             size_t errlen)
{
    (void)p;
    (void)err;
    (void)errlen;
    descent *s = self;
    s->sim_settled = 1;
    *ends = 0;
    return CHUTE_OK;
}

static const chute_simulation descent_simulation = {.hdr = CHUTE_ABI_HEADER(chute_simulation),
                                                    .begin = descent_sim_begin,
                                                    .bodies = descent_sim_bodies,
                                                    .event = descent_sim_event};

static void descent_destroy(void *self)
{
    free(self);
}

/* From full open (its contract: the host checks the chain) to the ground. */
CHUTE_FIXED_CONTRACT_INPUTS(descent_contract,
                            /* accepts */ CHUTE_PHASE_BIT(CHUTE_PHASE_OPEN),
                            /* leaves */ CHUTE_PHASE_DOWN,
                            /* needs */ CHUTE_HAVE_T_O,
                            /* provides */ CHUTE_HAVE_V_E | CHUTE_HAVE_T_T,
                            /* ignores */ CHUTE_INPUT_SPEED | CHUTE_INPUT_K_FACTOR,
                            /* replaces */ 0)

const chute_plugin builtin_descent = {
    .hdr = CHUTE_ABI_HEADER(chute_plugin),
    .id = "descent",
    .summary = "rate of descent (Eqn 6) and total time down (Eqn 7)",
    .params = descent_params,
    .config_size = 0,
    .create = descent_create,
    .run = descent_run,
    .destroy = descent_destroy,
    .contract = descent_contract,
    .update = descent_update,
    .simulation = &descent_simulation};
