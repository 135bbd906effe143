/* Deployment method `pilot_chute`: a pilot parachute fills (Eqn 8) and pulls
 * the main canopy's pack off the load (AFFDL-TR-66-103, Sections III, V, IX).
 *
 * At release (T-10 reserve, Section III) or after free fall (HALO, Section V)
 * the pilot chute fills in t_fp (Eqn 8) while the load slows by Eqn 2; its
 * end is the deployment speed V_d = V_I,1 = V_II,1 of the main canopy.  After
 * a static line (G-12D with the A-22, Section IX) the pilot chute's filling
 * may be neglected ("neglects the small velocity change and time increment
 * during the filling time of the pilot chute").
 *
 * The effective porosity C of Eqn 8 is not printed in the report: it is a
 * required parameter (Table II's times imply C = 0.07).  Whether the pilot
 * chute's drag area joins the deploying pack's in J_c is a parameter too:
 * Section III says it does, but Table II is reproduced only without it
 * (method notes, Eqn 8).
 *
 * Which masses the two bodies of line deployment carry is the parameter
 * `deploying_mass`.  complete_parachute (the default): J_c on W_p and J_b on
 * the load W_b, as Table II is reproduced (T-10 reserve, HALO); after a
 * static line the static line's masses (the same) stand.  canopy: the pilot
 * chute pulls the main canopy's bag as the extraction chute does on a
 * platform (Section VIII), so J_c holds the canopy's mass (Appendix: m_c,
 * "mass of parachute canopy", W_c) plus the pilot chute's weight if given
 * (Section X-D-2 writes the sum out: J_c = [(C_D S)_c + (C_Do S_o)_ext] /
 * 2 (m_c + m_ext)), and J_b the load with the parachute, W_b + W_p, as
 * Table VII is reproduced (G-12D with the A-22, Section IX; method notes,
 * A-22 container). */
#include <chuteperf/stage.h>
#include <chuteperf/plugin.h>

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

enum { FILL_EQN8 = 0, FILL_NEGLECTED = 1 };
enum { MASS_COMPLETE_PARACHUTE = 0, MASS_CANOPY = 1 };

typedef struct pilot_config {
    double diameter_m;
    double cd0;
    double porosity;
    int filling_time;
    int drag_joins_pack;
    int deploying_mass;
    double weight_kg;
} pilot_config;

static const char *const filling_choices[] = {"eqn8", "neglected", NULL};
static const char *const mass_choices[] = {"complete_parachute", "canopy", NULL};

static const chute_param params[] = {
    {"diameter", "nominal diameter D_o of the pilot parachute", CHUTE_PARAM_REAL,
     CHUTE_DIM_LENGTH, CHUTE_PARAM_REQUIRED, 0.01, 100, 0, NULL,
     offsetof(pilot_config, diameter_m)},
    {"drag_coefficient", "drag coefficient C_Do of the pilot parachute (needed when its drag "
                         "joins the pack's)",
     CHUTE_PARAM_REAL, CHUTE_DIM_NONE, CHUTE_PARAM_OPTIONAL, 0.01, 3, 0, NULL,
     offsetof(pilot_config, cd0)},
    {"porosity", "effective porosity C of Eqn 8 (not printed in the report; Table II implies "
                 "0.07)",
     CHUTE_PARAM_REAL, CHUTE_DIM_NONE, CHUTE_PARAM_OPTIONAL, 0, 0.38, 0, NULL,
     offsetof(pilot_config, porosity)},
    {"filling_time", "eqn8: the pilot chute fills in t_fp of Eqn 8; neglected: no time passes "
                     "(Section IX)",
     CHUTE_PARAM_ENUM, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, 0, 1, FILL_EQN8, filling_choices,
     offsetof(pilot_config, filling_time)},
    {"drag_joins_pack", "yes: the pilot chute's drag area is added to the pack's in J_c during "
                        "line deployment (Sections III, IX); no: it is not (reproduces Table II)",
     CHUTE_PARAM_BOOL, CHUTE_DIM_NONE, CHUTE_PARAM_REQUIRED, 0, 1, 0, NULL,
     offsetof(pilot_config, drag_joins_pack)},
    {"deploying_mass", "complete_parachute: J_c on W_p, J_b on W_b (Table II); canopy: J_c on "
                       "W_c plus the pilot chute's weight, J_b on W_b + W_p, as on a platform "
                       "(Sections VIII, IX)",
     CHUTE_PARAM_ENUM, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, 0, 1, MASS_COMPLETE_PARACHUTE,
     mass_choices, offsetof(pilot_config, deploying_mass)},
    {"weight", "deploying_mass = canopy: weight of the pilot parachute, joining W_c in J_c "
               "(none when absent)",
     CHUTE_PARAM_REAL, CHUTE_DIM_MASS, CHUTE_PARAM_OPTIONAL, 0, 1e5, 0, NULL,
     offsetof(pilot_config, weight_kg)},
    CHUTE_PARAM_END};

typedef struct pilot {
    chute_stage stage; /* the lifecycle helper's: the host, the system, the config */
    int filling_time;
    double diameter_m, porosity;
    double pilot_cds_m2;  /* C_Do pi D_o^2 / 4 if it joins J_c, else 0 */
    double mass_kg;       /* m_{b+c} of Eqn 2 */
    double load_cds_m2, load_mass_kg;
    double pack_cds_m2, pack_mass_kg;
    int canopy_masses;    /* deploying_mass = canopy: set the two masses below */
    double canopy_pack_mass_kg, canopy_primary_mass_kg; /* W_c + pilot, W_b + W_p */
    double sim_t_fp; /* simulate: the pilot chute's filling time, 0 where neglected */
} pilot;

/* The checks and what is derived from the system and the config: from
 * create (host given) and update (host NULL: no service is called). */
static int pc_setup(pilot *s, const chute_host *host, char *err, size_t errlen)
{
    const pilot_config *c = s->stage.config;
    const chute_system *sys = s->stage.sys;
    if (c->filling_time == FILL_EQN8 && isnan(c->porosity)) {
        CHUTE_REFUSE_KEY(host, "porosity");
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT, "required for filling_time = eqn8 "
                                                           "(the effective porosity C of Eqn 8)");
    }
    if (c->drag_joins_pack && isnan(c->cd0)) {
        CHUTE_REFUSE_KEY(host, "drag_coefficient");
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT, "required for drag_joins_pack = yes");
    }
    if (c->deploying_mass == MASS_COMPLETE_PARACHUTE && !isnan(c->weight_kg)) {
        CHUTE_REFUSE_KEY(host, "weight");
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                            "does not apply to deploying_mass = complete_parachute (W_p is the "
                            "whole parachute)");
    }
    if (isnan(sys->load_mass_kg)) {
        snprintf(err, errlen, "the pilot chute deploys from a load: the file has no [load]");
        return CHUTE_ERR_INPUT;
    }
    s->filling_time = c->filling_time;
    s->diameter_m = c->diameter_m;
    s->porosity = c->porosity;
    s->pilot_cds_m2 =
        c->drag_joins_pack ? c->cd0 * CHUTE_PI * c->diameter_m * c->diameter_m / 4.0 : 0.0;
    s->mass_kg = sys->load_mass_kg + sys->parachute_mass_kg;
    s->load_cds_m2 = sys->load_drag_area_m2;
    s->load_mass_kg = sys->load_mass_kg;
    s->pack_cds_m2 = sys->pack_drag_area_m2;
    s->pack_mass_kg = sys->parachute_mass_kg;
    s->canopy_masses = 0;
    if (c->deploying_mass == MASS_CANOPY) {
        /* Section VIII's reading (extraction, role = platform): the bag carries
         * the canopy and its puller, the load carries the parachute. */
        s->canopy_masses = 1;
        s->canopy_pack_mass_kg =
            sys->canopy_mass_kg + (isnan(c->weight_kg) ? 0.0 : c->weight_kg);
        s->canopy_primary_mass_kg = sys->load_mass_kg + sys->parachute_mass_kg;
    }
    return CHUTE_OK;
}

/* create, update and destroy around the setup (<chuteperf/lifecycle.h>). */
CHUTE_STAGE_LIFECYCLE(pc, pilot, pc_setup)

static int pc_run(void *self, chute_state *st, char *err, size_t errlen)
{
    const pilot *s = self;
    if (st->phase == CHUTE_PHASE_RELEASED) {
        /* The pilot chute opens the pack: the load and the parachute separate. */
        st->pack_drag_area_m2 = s->pack_cds_m2;
        st->pack_mass_kg = s->pack_mass_kg;
        st->primary_drag_area_m2 = s->load_cds_m2;
        st->primary_mass_kg = s->load_mass_kg;
    }
    if (s->canopy_masses) {
        /* In either phase: after a static line too (Section IX). */
        st->pack_mass_kg = s->canopy_pack_mass_kg;
        st->primary_mass_kg = s->canopy_primary_mass_kg;
    }
    if (s->filling_time == FILL_EQN8) {
        double v0 = st->v_load_ms;
        double t_fp = chute_pilot_filling_time(s->diameter_m, v0, s->porosity); /* Eqn 8 */
        if (!(t_fp > 0.0)) {
            snprintf(err, errlen, "Eqn 8 has no positive filling time at %g m/s", v0);
            return CHUTE_ERR_PHYSICS;
        }
        double j1 = chute_ballistic_j(st->rho_kgm3, s->load_cds_m2, s->mass_kg);
        double v_d = chute_decelerated_speed(v0, j1, t_fp); /* Eqn 2 */
        st->t_s += t_fp;
        st->v_load_ms = v_d;
        st->v_pack_ms = v_d;
        st->v_deploy_ms = v_d;
    }
    st->pack_drag_area_m2 += s->pilot_cds_m2;
    st->phase = CHUTE_PHASE_DEPLOYING;
    chute_record_event(st,
                       s->filling_time == FILL_EQN8 ? "pilot chute open"
                                                    : "pilot chute open (its filling neglected)",
                       st->t_s, st->v_load_ms, st->v_pack_ms, NAN);
    return CHUTE_OK;
}

/* simulate: the pilot chute fills in t_fp (Eqn 8) with the pack still on
 * the load, the two slowing as one on the load's drag (as Eqn 2); then it
 * has the pack off, and line deployment follows.  Where its filling is
 * neglected, that is at once. */
static int pc_sim_begin(void *self, const chute_state *st, chute_sim_point *p, char *err,
                        size_t errlen)
{
    (void)st;
    pilot *s = self;
    s->sim_t_fp = 0.0;
    if (s->filling_time == FILL_EQN8) {
        double v = sqrt(p->load.vx_ms * p->load.vx_ms + p->load.vz_ms * p->load.vz_ms);
        s->sim_t_fp = chute_pilot_filling_time(s->diameter_m, v, s->porosity);
        if (!(s->sim_t_fp > 0.0))
            return chute_refuse(err, errlen, CHUTE_ERR_PHYSICS,
                                "Eqn 8 has no positive filling time at %g m/s", v);
    }
    return CHUTE_OK;
}

static int pc_sim_bodies(void *self, const chute_sim_point *p, chute_sim_bodies *b, char *err,
                         size_t errlen)
{
    (void)err;
    (void)errlen;
    const pilot *s = self;
    b->link = CHUTE_SIM_TOGETHER;
    b->load_mass_kg = s->load_mass_kg;
    b->load_drag_area_m2 = s->load_cds_m2;
    b->pack_mass_kg = s->mass_kg - s->load_mass_kg > 0.0 ? s->mass_kg - s->load_mass_kg
                                                         : s->pack_mass_kg;
    b->event = p->t_stage_s - s->sim_t_fp;
    b->event_name = s->filling_time == FILL_EQN8 ? "pilot chute open"
                                                 : "pilot chute open (its filling neglected)";
    return CHUTE_OK;
}

static const chute_simulation pc_simulation = {.hdr = CHUTE_ABI_HEADER(chute_simulation),
                                               .begin = pc_sim_begin,
                                               .bodies = pc_sim_bodies};

/* At release (it opens the pack) or after a static line pulled it out; it
 * leaves the pack off the load, line deployment next. */
CHUTE_FIXED_CONTRACT_INPUTS(pc_contract,
                            /* accepts */ CHUTE_PHASE_BIT(CHUTE_PHASE_RELEASED) |
                                CHUTE_PHASE_BIT(CHUTE_PHASE_DEPLOYING),
                            /* leaves */ CHUTE_PHASE_DEPLOYING,
                            /* needs */ 0,
                            /* provides */ 0,
                            /* ignores */ CHUTE_INPUT_K_FACTOR,
                            /* replaces */ 0)

/* What describe and new say beyond the table: when a key becomes required,
 * a typical value and its source (ABI 1.5). */
static const chute_param_note pc_notes[] = {
    {"diameter", NULL, "40 in",
     "Haak 1966, Section V-A (HALO)"},
    {"drag_coefficient", "drag_joins_pack = yes", "0.75",
     "Haak 1966, Section IX-A (G-12D)"},
    {"drag_joins_pack", NULL, "no", "Haak 1966, Table II (T-10 reserve)"},
    {"porosity", "filling_time = eqn8", "0.07",
     "what Haak 1966, Table II implies (method notes)"},
    CHUTE_NOTE_END};

CHUTE_PLUGIN_DEFINE(.id = "pilot_chute",
                    .summary = "pilot parachute: fills in t_fp (Eqn 8) and pulls the pack off; "
                               "V_d from Eqn 2",
                    .params = params, .config_size = sizeof(pilot_config),
                    CHUTE_STAGE_CALLBACKS(pc), .run = pc_run,
                    .contract = pc_contract, .simulation = &pc_simulation, .notes = pc_notes);
