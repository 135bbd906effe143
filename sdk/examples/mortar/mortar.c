/* Example chuteperf plugin: `mortar`, a deployment method.  A mortar on the
 * load fires the packed parachute rearward at `ejection_speed` relative to
 * the load, `fire_delay` after release (a drone's or a rocket's recovery
 * system, a reserve).  The pack then flies off under its own drag while the
 * load keeps its own: that is the start of the two-body line deployment of
 * Eqns 9-16, which the built-in stage `line_deployment` computes.  So the
 * stage leaves the hand-off of chute_state (chuteperf/state.h): the speeds
 * of the two bodies, and the drag areas and masses behind J_b and J_c.
 *
 *     [system]
 *     chain = mortar, line_deployment, inflation, descent
 *     [mortar]
 *     ejection_speed = 30 m/s
 *
 * During the delay the load slows by its own drag (Eqn 2, load plus
 * parachute); gravity is neglected, as everywhere in the method's
 * deployment (Section II-D).  The reaction of the mortar on the load is
 * neglected too (the pack is light against the load).
 *
 * Beside the mandatory callbacks (create, run, destroy) and its contract,
 * it has the optional ones a complete stage has: update (ABI 1.3), which
 * lets a Monte Carlo sample change the stage's values without a new create,
 * and the simulation callbacks (ABI 1.4: begin, bodies, event), which let
 * `chuteperf simulate` integrate the stage in time.  Its create, update and
 * destroy are written by the SDK's lifecycle helper (CHUTE_STAGE_LIFECYCLE,
 * chuteperf/lifecycle.h) around one setup function.
 *
 * Build it against the installed SDK with CMake (CMakeLists.txt beside this
 * file: find_package(chuteperf) and chute_add_plugin) or pkg-config.
 */
#include <chuteperf/plugin.h>

#include <math.h>

typedef struct mortar_config { double ejection_speed_ms, fire_delay_s; } mortar_config;

static const chute_param mortar_params[] = {
    {"ejection_speed", "speed of the pack leaving the mortar, relative to the load",
     CHUTE_PARAM_REAL, CHUTE_DIM_SPEED, CHUTE_PARAM_REQUIRED, 0.1, 300, 0, NULL,
     offsetof(mortar_config, ejection_speed_ms)},
    {"fire_delay", "time from release to the mortar firing", CHUTE_PARAM_REAL, CHUTE_DIM_TIME,
     CHUTE_PARAM_DEFAULT, 0, 60, 0, NULL, offsetof(mortar_config, fire_delay_s)},
    CHUTE_PARAM_END};

/* The instance: the lifecycle helper's head first (the host, the system
 * and the config: valid until destroy, and changed in place between Monte
 * Carlo samples), then what the stage derives from them: the mass that
 * slows during the delay, the load plus the complete parachute. */
typedef struct mortar { chute_stage stage; double mass_kg; } mortar;

/* The checks and what is derived from the system and the config: once in
 * create (host given), again in update (host NULL: no service may be called
 * then) after a Monte Carlo sample wrote its draws into them. */
static int mortar_setup(mortar *s, const chute_host *host CHUTE_UNUSED, char *err, size_t errlen)
{
    const chute_system *sys = s->stage.sys;
    if (isnan(sys->load_mass_kg))
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                            "a mortar fires from a load: the file has no [load]");
    s->mass_kg = sys->load_mass_kg + sys->parachute_mass_kg;
    return CHUTE_OK;
}

/* create, update (ABI 1.3, optional: a Monte Carlo sample's values without
 * a new create) and destroy, around mortar_setup. */
CHUTE_STAGE_LIFECYCLE(mortar, mortar, mortar_setup)

static int mortar_run(void *self, chute_state *st, char *err, size_t errlen)
{
    const mortar *s = self;
    const chute_system *sys = s->stage.sys;
    const mortar_config *c = s->stage.config;
    /* the load's speed when the mortar fires: Eqn 2 over the delay */
    double v = c->fire_delay_s > 0
                   ? chute_decelerated_speed(st->v0_ms, chute_ballistic_j(st->rho_kgm3,
                                             sys->load_drag_area_m2, s->mass_kg), c->fire_delay_s)
                   : st->v0_ms;
    /* Fired rearward: the pack's speed along the path is the load's less the
     * ejection speed; fired faster than the load flies, it would move
     * backwards, which the method's one-dimensional deployment cannot. */
    double v_pack = v - c->ejection_speed_ms;
    if (!(v_pack > 0))
        return chute_refuse(err, errlen, CHUTE_ERR_PHYSICS,
                            "the mortar fires the pack at %g m/s, no slower than the load "
                            "flies (%g m/s): the pack would move backwards",
                            c->ejection_speed_ms, v);
    st->t_s += c->fire_delay_s;
    /* J_c behind the pack, the complete parachute; J_b behind the load */
    chute_hand_off_deploying(st, v, v_pack, v, sys->pack_drag_area_m2, sys->parachute_mass_kg,
                             sys->load_drag_area_m2, sys->load_mass_kg);
    chute_record_event(st, "mortar fired", st->t_s, v, v_pack, NAN);
    return CHUTE_OK;
}

/* simulate (ABI 1.4, optional).  The host integrates the two bodies; the
 * stage says what they are.  It keeps nothing where it begins: the bodies
 * start at the release point at V_o along the path
 * (chute_sim_begin_in_place).  Until the mortar fires, the pack rides on
 * the load (one body: the masses add, the load's drag area alone, as Eqn 2
 * has it); the event function rises through zero at fire_delay.  At the
 * event the pack leaves the load rearward, ejection_speed slower along the
 * load's velocity, and the stage ends: line_deployment flies the two apart
 * from the masses and drag areas run left in the state. */
static int mortar_sim_bodies(void *self, const chute_sim_point *p, chute_sim_bodies *b,
                             char *err CHUTE_UNUSED, size_t errlen CHUTE_UNUSED)
{
    const mortar *s = self;
    const chute_system *sys = s->stage.sys;
    chute_sim_together(b, sys->load_mass_kg, sys->load_drag_area_m2, sys->parachute_mass_kg);
    /* at once when there is no delay */
    b->event = p->t_stage_s - ((const mortar_config *)s->stage.config)->fire_delay_s;
    b->event_name = "mortar fired";
    return CHUTE_OK;
}

static int mortar_sim_event(void *self, chute_sim_point *p, int *ends, char *err, size_t errlen)
{
    const mortar_config *c = ((const mortar *)self)->stage.config;
    double vx = p->load.vx_ms, vz = p->load.vz_ms;
    double v = sqrt(vx * vx + vz * vz);
    if (!(v > c->ejection_speed_ms))
        return chute_refuse(err, errlen, CHUTE_ERR_PHYSICS,
                            "the mortar fires the pack at %g m/s, no slower than the load "
                            "flies (%g m/s): the pack would move backwards",
                            c->ejection_speed_ms, v);
    double k = 1.0 - c->ejection_speed_ms / v;
    p->pack = p->load;      /* where the load is, */
    p->pack.vx_ms = k * vx; /* ejection_speed slower along its velocity */
    p->pack.vz_ms = k * vz;
    *ends = 1; /* the stage ends here (the host's default) */
    return CHUTE_OK;
}

CHUTE_SIMULATION_DEFINE(mortar_simulation, .begin = chute_sim_begin_in_place,
                        .bodies = mortar_sim_bodies, .event = mortar_sim_event);

/* At release; it leaves the lines paying out (line_deployment next).  The
 * fields not named are 0: it needs and provides no result, reads every
 * input. */
CHUTE_CONTRACT(mortar_contract, .accepts = CHUTE_PHASE_BIT(CHUTE_PHASE_RELEASED),
               .leaves = CHUTE_PHASE_DEPLOYING)

CHUTE_PLUGIN_DEFINE(.id = "mortar", .params = mortar_params, .config_size = sizeof(mortar_config),
                    .summary = "example: a mortar fires the pack off the load, line deployment "
                               "next",
                    CHUTE_STAGE_CALLBACKS(mortar), .run = mortar_run, .contract = mortar_contract,
                    .simulation = &mortar_simulation);
