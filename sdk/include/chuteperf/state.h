/* chuteperf plugin ABI: the state of one case, which the host builds and
 * every stage of the chain reads and advances in turn.  Included by
 * <chuteperf/plugin.h>. */
#include "chuteperf/plugin.h"

#ifndef CHUTEPERF_SDK_STATE_H
#define CHUTEPERF_SDK_STATE_H

/* The two bodies of the method (load, deploying pack/canopy) and the results.
 * The host builds a fresh one per case; stages read and advance it.  A
 * stage that wrote the case conditions anyway (a 1.0 plugin could) fails
 * its case. */
typedef struct chute_state {
    chute_abi_header hdr;
    /* Case conditions: set by the host, read-only for stages. */
    const double release_altitude_m;  /* release (or opening) altitude, MSL */
    const double landing_altitude_m;  /* landing-zone elevation, MSL */
    const double v0_ms;               /* launch speed V_o, true airspeed */
    const double rho_kgm3;            /* density at the release altitude */
    /* Kinematics: advanced by stages.  This block is also the hand-off from
     * a deployment stage to `line_deployment` (Eqns 9-17): a stage that
     * leaves CHUTE_PHASE_DEPLOYING leaves in it the speeds at the start of
     * line deployment, v_load_ms (the primary body: the load, or the
     * aircraft) and v_pack_ms (the deploying pack), V_d in v_deploy_ms, and
     * behind J_b and J_c the drag areas and masses: pack_drag_area_m2 and
     * pack_mass_kg (what is being deployed), primary_drag_area_m2 and
     * primary_mass_kg (the primary body), or primary_constant_speed = 1
     * where the primary body is the aircraft at V_o (J_b = 0).
     *
     * The host starts v_load_ms, v_pack_ms and v_deploy_ms at the case's
     * v0_ms, which is NaN where no stage of the chain reads the launch speed
     * (CHUTE_INPUT_SPEED).  A stage that leaves the case at
     * CHUTE_PHASE_RELEASED (a free fall to the opening altitude, which sets
     * the speed the deployment starts at) sets all three to that speed:
     * v_load_ms and v_pack_ms are what the next stage starts from (a pilot
     * chute reads v_load_ms), and v_deploy_ms, which no later stage may
     * need, is still checked with them: after every stage each of these
     * fields must be finite and not negative, or the case fails, naming the
     * field ("the stage left a non-finite v_deploy_ms in the state"). */
    int phase;                  /* chute_phase reached */
    double t_s;                 /* time since release at the end of the last stage */
    double v_load_ms;           /* speed of the load (primary body) */
    double v_pack_ms;           /* speed of the deploying pack (secondary body) */
    double v_deploy_ms;         /* V_d: speed when line deployment began */
    double pack_drag_area_m2;   /* drag area of the deploying pack (J_c), m^2 */
    double pack_mass_kg;        /* mass of what is being deployed (J_c), kg */
    double primary_drag_area_m2; /* drag area of the primary body (J_b), m^2 */
    double primary_mass_kg;     /* mass of the primary body (J_b), kg */
    int primary_constant_speed; /* 1: the primary body is the aircraft, at V_o
                                   (J_b = 0, infinite mass: Section XI) */
    /* Results: valid where the matching CHUTE_HAVE_* bit is set. */
    unsigned have;
#define CHUTE_X_FIELD(id, name, symbol, dim, field, column, help) double field;
    CHUTE_RESULTS_1_0(CHUTE_X_FIELD)
#undef CHUTE_X_FIELD
    double x_factor;            /* x of Eqn 4 as used (computed or given), with F_O */
    /* Deprecated: ABI 1.0's events; the host does not read them. */
    int n_events CHUTE_DEPRECATED("ABI 1.0's events: call chute_record_event");
    chute_event events[CHUTE_EVENTS_1_0]
        CHUTE_DEPRECATED("ABI 1.0's events: call chute_record_event");
    /* ABI 1.1: where chute_record_event gives each event, without a limit
     * (the host's; a stage never calls it itself). */
    void (*event_sink)(void *ctx, const chute_event *event);
    void *event_ctx;
#if CHUTE_TARGET_MINOR >= 5
    /* ABI 1.5: the launch speed the chain deployed at in place of the
     * case's V_o, set by the stage that replaced it (its contract's
     * replaces has CHUTE_INPUT_SPEED: a free fall's computed terminal
     * velocity), which the report's V_o then shows; NaN (the host's) where
     * the case's V_o was used.  Only where hdr.size reaches it. */
    double v0_used_ms;
#endif
} chute_state;

#define CHUTE_STATE_SIZE_1_0 CHUTE_SIZE_THROUGH(chute_state, events)
#define CHUTE_STATE_SIZE_1_1 CHUTE_SIZE_THROUGH(chute_state, event_ctx)
#if CHUTE_TARGET_MINOR >= 5
#define CHUTE_STATE_SIZE_1_5 CHUTE_SIZE_THROUGH(chute_state, v0_used_ms)
#endif

/* The hand-off to `line_deployment` (Eqns 9-17), from a stage that leaves
 * the pack separated from the primary body and the lines paying out: the
 * block of the state above, and the phase CHUTE_PHASE_DEPLOYING. */
static inline void chute_hand_off_deploying(chute_state *st, double v_load_ms, double v_pack_ms,
                                            double v_deploy_ms, double pack_drag_area_m2,
                                            double pack_mass_kg, double primary_drag_area_m2,
                                            double primary_mass_kg)
{
    st->v_load_ms = v_load_ms;
    st->v_pack_ms = v_pack_ms;
    st->v_deploy_ms = v_deploy_ms;
    st->pack_drag_area_m2 = pack_drag_area_m2;
    st->pack_mass_kg = pack_mass_kg;
    st->primary_drag_area_m2 = primary_drag_area_m2;
    st->primary_mass_kg = primary_mass_kg;
    st->phase = CHUTE_PHASE_DEPLOYING;
}

#endif /* CHUTEPERF_SDK_STATE_H */
