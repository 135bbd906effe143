/* Deployment method `extraction`: an extraction parachute behind the
 * aircraft (AFFDL-TR-66-103, Sections VIII, X and XI).
 *
 * role = extraction_chute (Section XI): the system is the extraction chute
 * itself.  Its deployment bag, released behind an aircraft that keeps its
 * speed V_o, extends the extraction line L_ex under its own drag (Eqn 1 with
 * J_c of the bag, W_p), reaching V_II,1 = V_o / (J_c V_o t_1 + 1); the lines
 * then deploy against the aircraft (the `line_deployment` stage, J_b = 0) and
 * the canopy inflates under infinite-mass conditions (`inflation` with
 * mass = infinite).
 *
 * role = platform (Sections VIII, X): the system is the main canopy of a
 * platform load.  Time 0 is the platform crossing the ramp at V_o, the
 * deployment speed (t_1 = 0, V_d = V_o); the open extraction chute pulls the
 * main canopy's bag off the platform, so J_c holds the bag's drag area plus
 * the extraction chute's, on the mass of the canopy plus the extraction chute
 * (W_c + its weight, given here), and J_b the platform with its parachute
 * (W_b + W_p).  These are the readings that reproduce Table VII (method
 * notes, Eqn 9-13 and platform loads). */
#include <chuteperf/stage.h>
#include <chuteperf/plugin.h>

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

enum { ROLE_EXTRACTION_CHUTE = 0, ROLE_PLATFORM = 1 };

typedef struct extraction_config {
    int role;
    double line_length_m;
    double chute_drag_area_m2;
    double chute_mass_kg;
} extraction_config;

static const char *const roles[] = {"extraction_chute", "platform", NULL};

static const chute_param params[] = {
    {"role", "extraction_chute: the extraction chute's own deployment (Section XI); platform: "
             "it pulls a main canopy's bag off a platform (Sections VIII, X)",
     CHUTE_PARAM_ENUM, CHUTE_DIM_NONE, CHUTE_PARAM_REQUIRED, 0, 1, 0, roles,
     offsetof(extraction_config, role)},
    {"line_length", "extraction_chute: extraction line length L_ex", CHUTE_PARAM_REAL,
     CHUTE_DIM_LENGTH, CHUTE_PARAM_OPTIONAL, 0.01, 1000, 0, NULL,
     offsetof(extraction_config, line_length_m)},
    {"chute_drag_area", "platform: drag area of the open extraction chute, joining J_c",
     CHUTE_PARAM_REAL, CHUTE_DIM_AREA, CHUTE_PARAM_OPTIONAL, 0, 1e4, 0, NULL,
     offsetof(extraction_config, chute_drag_area_m2)},
    {"chute_weight", "platform: weight of the extraction chute, joining J_c", CHUTE_PARAM_REAL,
     CHUTE_DIM_MASS, CHUTE_PARAM_OPTIONAL, 0, 1e5, 0, NULL,
     offsetof(extraction_config, chute_mass_kg)},
    CHUTE_PARAM_END};

typedef struct extraction {
    chute_stage stage; /* the lifecycle helper's: the host, the system, the config */
    int role;
    double line_length_m;
    double pack_cds_m2, pack_mass_kg;       /* J_c */
    double primary_cds_m2, primary_mass_kg; /* J_b (platform) */
} extraction;

/* The checks and what is derived from the system and the config: from
 * create (host given) and update (host NULL: no service is called). */
static int ex_setup(extraction *s, const chute_host *host, char *err, size_t errlen)
{
    const extraction_config *c = s->stage.config;
    const chute_system *sys = s->stage.sys;
    const char *need = NULL, *wrong = NULL;
    if (c->role == ROLE_EXTRACTION_CHUTE) {
        if (isnan(c->line_length_m))
            need = "line_length";
        else if (!isnan(c->chute_drag_area_m2))
            wrong = "chute_drag_area";
        else if (!isnan(c->chute_mass_kg))
            wrong = "chute_weight";
    } else {
        if (isnan(c->chute_drag_area_m2))
            need = "chute_drag_area";
        else if (isnan(c->chute_mass_kg))
            need = "chute_weight";
        else if (!isnan(c->line_length_m))
            wrong = "line_length";
        else if (isnan(sys->load_mass_kg)) {
            snprintf(err, errlen, "role = platform needs the platform load: the file has no [load]");
            return CHUTE_ERR_INPUT;
        }
    }
    if (need || wrong) {
        CHUTE_REFUSE_KEY(host, need ? need : wrong);
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT, "%s role = %s",
                            need ? "required for" : "does not apply to", roles[c->role]);
    }
    s->role = c->role;
    s->line_length_m = c->line_length_m;
    s->pack_cds_m2 = sys->pack_drag_area_m2;
    s->pack_mass_kg = sys->parachute_mass_kg;
    if (c->role == ROLE_PLATFORM) {
        /* J_c: what is being deployed is the canopy (W_c) and the extraction
         * chute pulling it (method notes, Eqn 9-13). */
        s->pack_cds_m2 += c->chute_drag_area_m2;
        s->pack_mass_kg = sys->canopy_mass_kg + c->chute_mass_kg;
        s->primary_cds_m2 = sys->load_drag_area_m2;
        s->primary_mass_kg = sys->load_mass_kg + sys->parachute_mass_kg;
    }
    return CHUTE_OK;
}

/* create, update and destroy around the setup (<chuteperf/lifecycle.h>). */
CHUTE_STAGE_LIFECYCLE_EX(ex, extraction, ex_setup, CHUTE_STAGE_WORKSPACE, NULL)

static int ex_run(void *self, chute_state *st, char *err, size_t errlen)
{
    const extraction *s = self;
    st->pack_drag_area_m2 = s->pack_cds_m2;
    st->pack_mass_kg = s->pack_mass_kg;
    if (s->role == ROLE_EXTRACTION_CHUTE) {
        /* Section XI-D-1, -2: Eqn 1 over L_ex with the bag's J_c, then the
         * bag's speed; the aircraft keeps V_o. */
        double j_c = chute_ballistic_j(st->rho_kgm3, s->pack_cds_m2, s->pack_mass_kg);
        double t1;
        int rc = chute_eqn1_time(s->stage.ws, s->line_length_m, st->v0_ms, j_c, CHUTE_G0, &t1, err,
                                 errlen);
        if (rc != CHUTE_OK)
            return rc;
        double v_ii1 = chute_decelerated_speed(st->v0_ms, j_c, t1);
        st->t_s = t1;
        st->v_load_ms = st->v0_ms;
        st->v_pack_ms = v_ii1;
        st->v_deploy_ms = v_ii1;
        st->primary_constant_speed = 1;
        st->primary_drag_area_m2 = 0.0;
        st->primary_mass_kg = 0.0;
        chute_record_event(st, "extraction line taut", t1, st->v0_ms, v_ii1, NAN);
    } else {
        /* Sections VIII-D-1, X-D-3: t_1 = 0 and V_d = V_o. */
        st->t_s = 0.0;
        st->v_load_ms = st->v0_ms;
        st->v_pack_ms = st->v0_ms;
        st->v_deploy_ms = st->v0_ms;
        st->primary_drag_area_m2 = s->primary_cds_m2;
        st->primary_mass_kg = s->primary_mass_kg;
    }
    st->phase = CHUTE_PHASE_DEPLOYING;
    return CHUTE_OK;
}

/* simulate.  role = extraction_chute: the aircraft (the load, held by the
 * host at V_o, as the closed form's J_b = 0) flies on while the bag, on its
 * own drag and weight, extends the extraction line; at L_ex the line is
 * taut, and the held point moves to its far end, at the bag, where the
 * lines then pay out against it (the line taken as rigid: its end keeps the
 * aircraft's velocity).  role = platform: time 0 is the platform leaving the
 * ramp, the open extraction chute already pulling the canopy's bag: the
 * stage hands over at once (t_1 = 0), the platform and the bag with the
 * extraction chute apart. */
static int ex_sim_begin(void *self, const chute_state *st, chute_sim_point *p, char *err,
                        size_t errlen)
{
    (void)self;
    (void)st;
    (void)p;
    (void)err;
    (void)errlen;
    return CHUTE_OK;
}

static int ex_sim_bodies(void *self, const chute_sim_point *p, chute_sim_bodies *b, char *err,
                         size_t errlen)
{
    (void)err;
    (void)errlen;
    const extraction *s = self;
    b->link = CHUTE_SIM_APART;
    b->pack_mass_kg = s->pack_mass_kg;
    b->pack_drag_area_m2 = s->pack_cds_m2;
    if (s->role == ROLE_EXTRACTION_CHUTE) {
        b->load_mass_kg = INFINITY; /* the aircraft: held, not read */
        b->event = chute_sim_distance(p) - s->line_length_m;
        b->event_name = "extraction line taut";
    } else {
        b->load_mass_kg = s->primary_mass_kg;
        b->load_drag_area_m2 = s->primary_cds_m2;
        b->event = p->t_stage_s; /* at once */
        b->event_name = "the platform leaves the ramp";
    }
    return CHUTE_OK;
}

static int ex_sim_event(void *self, chute_sim_point *p, int *ends, char *err, size_t errlen)
{
    (void)err;
    (void)errlen;
    const extraction *s = self;
    if (s->role == ROLE_EXTRACTION_CHUTE) {
        /* the held point: the taut line's far end, at the bag */
        p->load.x_m = p->pack.x_m;
        p->load.z_m = p->pack.z_m;
    }
    *ends = 1;
    return CHUTE_OK;
}

static const chute_simulation ex_simulation = {.hdr = CHUTE_ABI_HEADER(chute_simulation),
                                               .begin = ex_sim_begin,
                                               .bodies = ex_sim_bodies,
                                               .event = ex_sim_event};

/* At release; it leaves the lines paying out. */
CHUTE_FIXED_CONTRACT_INPUTS(ex_contract,
                     /* accepts */ CHUTE_PHASE_BIT(CHUTE_PHASE_RELEASED),
                     /* leaves */ CHUTE_PHASE_DEPLOYING,
                     /* needs */ 0,
                     /* provides */ 0,
                     /* ignores */ CHUTE_INPUT_K_FACTOR,
                     /* replaces */ 0)

/* What describe and new say beyond the table: when a key becomes required,
 * a typical value and its source (ABI 1.5). */
static const chute_param_note ex_notes[] = {
    {"role", NULL, "platform",
     "Haak 1966, Sections VIII, X (G-12D, G-11A platforms)"},
    {"line_length", "role = extraction_chute", "60 ft",
     "Haak 1966, Section XI-A (15 ft chute)"},
    {"chute_drag_area", "role = platform", "62.2 ft^2",
     "Haak 1966, Sections X-B, XI-A-2 (15 ft chute)"},
    {"chute_weight", "role = platform", "6.06 lb",
     "Haak 1966, Section XI-A-1 (15 ft chute)"},
    CHUTE_NOTE_END};

CHUTE_PLUGIN_DEFINE(.id = "extraction",
                    .summary = "extraction parachute: its own deployment behind the aircraft "
                               "(Section XI) or the pull on a platform load's main canopy "
                               "(Sections VIII, X)",
                    .params = params, .config_size = sizeof(extraction_config),
                    CHUTE_STAGE_CALLBACKS(ex), .run = ex_run,
                    .contract = ex_contract, .simulation = &ex_simulation, .notes = ex_notes);
