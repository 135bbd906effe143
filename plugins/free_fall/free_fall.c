/* Deployment method `free_fall`: the load falls at its terminal velocity to
 * the opening altitude (AFFDL-TR-66-103, Section V, the HALO parachute).
 *
 * The case's release altitude is the opening altitude (Table IV's "release
 * altitude, h = 9,000 ft" for an aircraft at 11,000 ft) and time 0 is the
 * ripcord pull.  The speed there is the terminal velocity: either the case's
 * launch speed, as the report's Table IV prints V_T in its V_o column (give
 * the terminal velocities as the speeds of a `combine = paired` condition),
 * or computed from the load's drag area and the total weight at the opening
 * altitude, V_T = sqrt(2 W / (rho (C_D S)_b)). */
#include <chuteperf/plugin.h>

#include <math.h>

enum { VT_FROM_CONDITIONS = 0, VT_COMPUTED = 1 };

typedef struct free_fall_config { int terminal_velocity; } free_fall_config;

static const char *const vt_choices[] = {"from_conditions", "computed", NULL};

static const chute_param params[] = {
    CHUTE_PARAM_CHOICE("terminal_velocity", CHUTE_PARAM_REQUIRED, 0, vt_choices, free_fall_config,
                       terminal_velocity, "from_conditions: the case's speed is the terminal "
                       "velocity (Section V-B); computed: sqrt(2 W / (rho (C_D S)_b)) at the "
                       "opening altitude"),
    CHUTE_PARAM_END};

/* The instance: the lifecycle's head (the host, the system, the config),
 * whether the terminal velocity is computed, the total weight W and the
 * load's drag area (C_D S)_b. */
typedef struct free_fall {
    chute_stage stage;
    int computed;
    double weight_n, drag_area_m2;
} free_fall;

/* The checks and what is derived from the system and the config: from
 * create (host given) and update (host NULL: no service is called). */
static int ff_setup(free_fall *s, const chute_host *host, char *err, size_t errlen)
{
    const chute_system *sys = s->stage.sys;
    s->computed = ((const free_fall_config *)s->stage.config)->terminal_velocity == VT_COMPUTED;
    if (isnan(sys->load_mass_kg))
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                            "a free fall needs the load: the file has no [load]");
    if (s->computed && !(sys->load_drag_area_m2 > 0.0))
        return chute_refuse_key(host, "terminal_velocity", err, errlen, "a computed terminal "
                                "velocity needs a positive [load] 'drag_area' (it is 0)");
    s->weight_n = (sys->load_mass_kg + sys->parachute_mass_kg) * CHUTE_G0;
    s->drag_area_m2 = sys->load_drag_area_m2;
    return CHUTE_OK;
}

CHUTE_STAGE_LIFECYCLE(ff, free_fall, ff_setup)

static int ff_run(void *self, chute_state *st, char *err CHUTE_UNUSED, size_t errlen CHUTE_UNUSED)
{
    const free_fall *s = self;
    double vt = chute_terminal_velocity(s->weight_n, st->rho_kgm3, s->drag_area_m2);
    double v = s->computed ? vt : st->v0_ms;
    /* a terminal velocity given as the case's speed that the load's own
     * drag area does not give: said, naming both (Section V-B's V_T) */
    if (!s->computed && s->drag_area_m2 > 0.0 && isfinite(vt) && fabs(v / vt - 1.0) > 0.1)
        chute_case_warningf(s->stage.host, "the terminal velocity given as the case's speed, "
                            "%.4g ft/s (%.4g m/s), differs by %+.0f %% from the %.4g ft/s "
                            "(%.4g m/s) the load's drag area gives, sqrt(2 W / (rho (C_D S)_b))",
                            v / 0.3048, v, 100.0 * (v / vt - 1.0), vt / 0.3048, vt);
    st->v_load_ms = st->v_pack_ms = st->v_deploy_ms = v;
    if (s->computed && st->hdr.size >= CHUTE_STATE_SIZE_1_5)
        st->v0_used_ms = v; /* the speed it deploys at, in place of the case's */
    chute_record_event(st, "ripcord pulled at terminal velocity", st->t_s, v, v, NAN);
    return CHUTE_OK;
}

/* simulate: the case starts in the free fall, at its terminal speed (or the
 * case's), straight down, at the opening altitude: the ripcord is pulled
 * there, at once. */
static int ff_sim_begin(void *self, const chute_state *st, chute_sim_point *p,
                        char *err CHUTE_UNUSED, size_t errlen CHUTE_UNUSED)
{
    const free_fall *s = self;
    double vt = chute_terminal_velocity(s->weight_n, p->rho_load_kgm3, s->drag_area_m2);
    p->load.vx_ms = p->pack.vx_ms = 0.0;
    p->load.vz_ms = p->pack.vz_ms = -(s->computed ? vt : st->v0_ms);
    return CHUTE_OK;
}

static int ff_sim_bodies(void *self, const chute_sim_point *p, chute_sim_bodies *b,
                         char *err CHUTE_UNUSED, size_t errlen CHUTE_UNUSED)
{
    const free_fall *s = self;
    chute_sim_together(b, s->stage.sys->load_mass_kg, s->drag_area_m2,
                       s->stage.sys->parachute_mass_kg);
    b->event = p->t_stage_s; /* at once */
    b->event_name = "ripcord pulled at terminal velocity";
    return CHUTE_OK;
}

CHUTE_SIMULATION_DEFINE(ff_simulation, .begin = ff_sim_begin, .bodies = ff_sim_bodies);

/* At release, which it leaves at the opening altitude and terminal speed:
 * a pilot chute next.  A computed terminal velocity replaces the case's
 * launch speed (which it does not read). */
CHUTE_CONTRACT_OF(ff_contract, free_fall, s, .accepts = CHUTE_PHASE_BIT(CHUTE_PHASE_RELEASED),
                  .leaves = CHUTE_PHASE_RELEASED, .replaces = s->computed ? CHUTE_INPUT_SPEED : 0,
                  .ignores = CHUTE_INPUT_K_FACTOR | (s->computed ? CHUTE_INPUT_SPEED : 0))

/* What describe and new say beyond the table: when a key becomes required,
 * a typical value and its source (ABI 1.5). */
static const chute_param_note ff_notes[] = {
    {"terminal_velocity", NULL, "from_conditions", "Haak 1966, Section V-B (HALO)"},
    CHUTE_NOTE_END};

CHUTE_PLUGIN_DEFINE(.id = "free_fall",
                    .summary = "free fall at terminal velocity to the opening altitude "
                               "(Section V)",
                    .params = params, .config_size = sizeof(free_fall_config),
                    CHUTE_STAGE_CALLBACKS(ff), .run = ff_run, .contract = ff_contract,
                    .simulation = &ff_simulation, .notes = ff_notes);
