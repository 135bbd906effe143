/* Built-in stage `line_deployment`: the two-body suspension-line deployment
 * and the snatch force (AFFDL-TR-66-103, Appendix, Eqns 9-17).
 *
 * The stage before it leaves the state at the start of deployment: the
 * speeds of the primary body (the load, or the aircraft at V_o for an
 * extraction chute) and of the deploying pack, and the drag areas and masses
 * behind J_b and J_c.  Lines and risers pay out over L_s + L_R (Section X:
 * "the term L_s includes the riser line length"; Section XI: the adapter web,
 * given as the riser), or the lines alone over L_s (`payout = lines`: the
 * A-22's pilot chute extracts the lines from the bag, Section IX-B).  The snatch force is P + F_c (Eqns 14-16). */
#include "stages/builtin.h"

#include "chuteperf/stage.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

enum { SNATCH_MASS_PARACHUTE = 0, SNATCH_MASS_CANOPY = 1 };
enum { STRETCH_LINES = 0, STRETCH_LINES_AND_RISERS = 1 };
enum { PAYOUT_LINES_AND_RISERS = 0, PAYOUT_LINES = 1 };

typedef struct line_deployment_config {
    int snatch_force;
    int snatch_mass;
    int snatch_stretch;
    int payout;
} line_deployment_config;

static const char *const snatch_mass_choices[] = {"complete_parachute", "canopy", NULL};
static const char *const stretch_choices[] = {"lines", "lines_and_risers", NULL};
static const char *const payout_choices[] = {"lines_and_risers", "lines", NULL};

static const chute_param line_deployment_params[] = {
    {"snatch_force", "compute the snatch force, Eqns 14-16 (no where the method neglects it: "
                     "T-7A, G-13)",
     CHUTE_PARAM_BOOL, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, 0, 1, 1, NULL,
     offsetof(line_deployment_config, snatch_force)},
    {"snatch_mass", "m_c of Eqn 16: complete_parachute (W_p) or canopy (W_c); the report's "
                    "tables use W_p for the T-10 reserve, W_c for the G-12D",
     CHUTE_PARAM_ENUM, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, 0, 1, SNATCH_MASS_PARACHUTE,
     snatch_mass_choices, offsetof(line_deployment_config, snatch_mass)},
    {"snatch_stretch", "L_s xi' of Eqn 16: lines (L_s xi'), or lines_and_risers in series "
                       "(L_s xi' + L_R xi'_riser, Section X-D-2: L_s includes the risers)",
     CHUTE_PARAM_ENUM, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, 0, 1, STRETCH_LINES,
     stretch_choices, offsetof(line_deployment_config, snatch_stretch)},
    {"payout", "length of Eqn 9: lines_and_risers, L_s + L_R (a bag pulled off a platform, "
               "Section X-D-2: L_s includes the risers), or lines, L_s alone (the A-22's pilot "
               "chute extracts the suspension lines from the bag, Section IX-B)",
     CHUTE_PARAM_ENUM, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, 0, 1, PAYOUT_LINES_AND_RISERS,
     payout_choices, offsetof(line_deployment_config, payout)},
    CHUTE_PARAM_END};

typedef struct line_deployment {
    chute_workspace *ws;
    int snatch_force;
    double length_m;       /* L_s + L_R, or L_s alone */
    double stretch_m;      /* L_s xi' of Eqn 16 (with the risers' where they count) */
    double strength_n;     /* Z P' */
    double snatch_mass_kg; /* m_c of Eqn 16 */
    double pack_cds_m2;    /* (C_D S)_c of Eqn 15 */
    const chute_system *sys;            /* create's, until destroy */
    const line_deployment_config *cfg;
    /* simulate: the two bodies the stage before handed over */
    double sim_load_mass_kg, sim_load_cds_m2, sim_pack_mass_kg, sim_pack_cds_m2;
} line_deployment;

static int ld_setup(line_deployment *s, const chute_host *host, char *err, size_t errlen)
{
    const line_deployment_config *c = s->cfg;
    const chute_system *sys = s->sys;
    if (c->snatch_stretch == STRETCH_LINES_AND_RISERS &&
        (isnan(sys->riser_elongation) || !(sys->riser_length_m > 0.0))) {
        CHUTE_REFUSE_KEY(host, "snatch_stretch");
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                            "lines_and_risers needs [lines] 'riser_length' and "
                            "'riser_elongation'");
    }
    s->snatch_force = c->snatch_force;
    s->length_m = sys->line_length_m + (c->payout == PAYOUT_LINES ? 0.0 : sys->riser_length_m);
    s->stretch_m = sys->line_length_m * sys->line_elongation;
    if (c->snatch_stretch == STRETCH_LINES_AND_RISERS)
        s->stretch_m += sys->riser_length_m * sys->riser_elongation;
    s->strength_n = sys->line_count * sys->line_strength_n;
    s->snatch_mass_kg =
        c->snatch_mass == SNATCH_MASS_CANOPY ? sys->canopy_mass_kg : sys->parachute_mass_kg;
    s->pack_cds_m2 = sys->pack_drag_area_m2;
    return CHUTE_OK;
}

static int ld_create(const chute_host *host, const chute_system *sys, const void *config,
                     void **self, char *err, size_t errlen)
{
    line_deployment *s = calloc(1, sizeof *s);
    if (!s || !(s->ws = chute_workspace_new())) {
        free(s);
        snprintf(err, errlen, "out of memory");
        return CHUTE_ERR_MEMORY;
    }
    s->sys = sys;
    s->cfg = config;
    int rc = ld_setup(s, host, err, errlen);
    if (rc != CHUTE_OK) {
        chute_workspace_free(s->ws);
        free(s);
        return rc;
    }
    *self = s;
    return CHUTE_OK;
}

static int ld_update(void *self, char *err, size_t errlen)
{
    return ld_setup(self, NULL, err, errlen);
}

static int ld_run(void *self, chute_state *st, char *err, size_t errlen)
{
    const line_deployment *s = self;
    if (!(st->pack_mass_kg > 0.0) || !(st->primary_constant_speed || st->primary_mass_kg > 0.0)) {
        snprintf(err, errlen, "the stage before left no masses for J_b and J_c");
        return CHUTE_ERR_INPUT;
    }
    double j_b = st->primary_constant_speed
                     ? 0.0
                     : chute_ballistic_j(st->rho_kgm3, st->primary_drag_area_m2,
                                         st->primary_mass_kg);
    double j_c = chute_ballistic_j(st->rho_kgm3, st->pack_drag_area_m2, st->pack_mass_kg);
    double v1 = st->v_load_ms, v2 = st->v_pack_ms;
    double t2;
    int rc = chute_eqn9_time(s->ws, s->length_m, v1, j_b, v2, j_c, &t2, err, errlen);
    if (rc != CHUTE_OK)
        return rc;
    double v_i2 = chute_decelerated_speed(v1, j_b, t2);  /* Eqn 10 */
    double v_ii2 = chute_decelerated_speed(v2, j_c, t2); /* Eqn 11, with t_2 */
    st->v_s_ms = v_i2;                                   /* Eqn 13 */
    st->t_dt_s = st->t_s + t2;                           /* Eqn 17 */
    if (s->snatch_force) {
        double v_rel = v_i2 - v_ii2; /* Eqn 12 */
        double p = chute_snatch_tractive_force(s->snatch_mass_kg, v_rel, s->strength_n,
                                               s->stretch_m); /* Eqn 16 */
        double f_c = chute_snatch_canopy_drag(st->rho_kgm3, s->pack_cds_m2, v_ii2, v_i2);
        st->f_s_n = p + f_c; /* Eqn 14 */
        st->have |= CHUTE_HAVE_F_S;
    }
    chute_record_event(st, "lines stretched (snatch)", st->t_dt_s, v_i2, v_ii2,
                       s->snatch_force ? st->f_s_n : NAN);
    st->t_s = st->t_dt_s;
    st->v_load_ms = v_i2;
    st->v_pack_ms = v_i2; /* Eqn 13: V_I,3 = V_II,3 = V_s */
    st->phase = CHUTE_PHASE_LINE_STRETCH;
    st->have |= CHUTE_HAVE_T_DT | CHUTE_HAVE_V_S;
    return CHUTE_OK;
}

/* simulate: the pack flies off the load on its own drag until the lines and
 * risers (the payout length) are out: line stretch. */
static int ld_sim_begin(void *self, const chute_state *st, chute_sim_point *p, char *err,
                        size_t errlen)
{
    (void)p;
    line_deployment *s = self;
    if (!(st->pack_mass_kg > 0.0) ||
        !(st->primary_constant_speed || st->primary_mass_kg > 0.0))
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                            "the stage before left no masses for the two bodies");
    /* the aircraft as the primary: the host holds it (its mass not read) */
    s->sim_load_mass_kg = st->primary_constant_speed ? INFINITY : st->primary_mass_kg;
    s->sim_load_cds_m2 = st->primary_constant_speed ? 0.0 : st->primary_drag_area_m2;
    s->sim_pack_mass_kg = st->pack_mass_kg;
    s->sim_pack_cds_m2 = st->pack_drag_area_m2;
    return CHUTE_OK;
}

static int ld_sim_bodies(void *self, const chute_sim_point *p, chute_sim_bodies *b, char *err,
                         size_t errlen)
{
    (void)err;
    (void)errlen;
    const line_deployment *s = self;
    b->link = CHUTE_SIM_APART;
    b->load_mass_kg = s->sim_load_mass_kg;
    b->load_drag_area_m2 = s->sim_load_cds_m2;
    b->pack_mass_kg = s->sim_pack_mass_kg;
    b->pack_drag_area_m2 = s->sim_pack_cds_m2;
    b->event = chute_sim_distance(p) - s->length_m;
    b->event_name = "lines stretched";
    return CHUTE_OK;
}

static const chute_simulation ld_simulation = {.hdr = CHUTE_ABI_HEADER(chute_simulation),
                                               .begin = ld_sim_begin,
                                               .bodies = ld_sim_bodies};

static void ld_destroy(void *self)
{
    line_deployment *s = self;
    if (!s)
        return;
    chute_workspace_free(s->ws);
    free(s);
}

/* From the pack leaving the load (the hand-off block of chute_state, which
 * the deployment stage before it leaves) to line stretch. */
static int ld_contract(void *self, chute_contract *out)
{
    const line_deployment *s = self;
    out->accepts = CHUTE_PHASE_BIT(CHUTE_PHASE_DEPLOYING);
    out->leaves = CHUTE_PHASE_LINE_STRETCH;
    out->needs = 0;
    out->provides = CHUTE_HAVE_T_DT | CHUTE_HAVE_V_S | (s->snatch_force ? CHUTE_HAVE_F_S : 0); /* mutate: '0' -> '1' is the same program: bit 1 is CHUTE_HAVE_T_DT, already set */
    out->ignores = CHUTE_INPUT_SPEED | CHUTE_INPUT_K_FACTOR; /* the hand-off's speeds */
    return CHUTE_OK;
}

const chute_plugin builtin_line_deployment = {
    .hdr = CHUTE_ABI_HEADER(chute_plugin),
    .id = "line_deployment",
    .summary = "suspension-line deployment (Eqns 9-13, 17) and snatch force (Eqns 14-16)",
    .params = line_deployment_params,
    .config_size = sizeof(line_deployment_config),
    .create = ld_create,
    .run = ld_run,
    .destroy = ld_destroy,
    .contract = ld_contract,
    .update = ld_update,
    .simulation = &ld_simulation};
