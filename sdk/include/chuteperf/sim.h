/* chuteperf plugin ABI 1.4: the time-domain simulation (`chuteperf
 * simulate`) and a stage's part in it (chute_plugin.simulation).  Included
 * by <chuteperf/plugin.h>; the stage kit's helpers for it (chute_sim_lines,
 * chute_sim_distance, ...) are in <chuteperf/stage.h>. */
#include "chuteperf/plugin.h"

#ifndef CHUTEPERF_SDK_SIM_H
#define CHUTEPERF_SDK_SIM_H

#include <stddef.h>

#if CHUTE_TARGET_MINOR >= 4

/* `chuteperf simulate` integrates two bodies in the vertical plane through
 * every stage of the chain: the load (the primary body) and the pack, which
 * becomes the canopy.  The host owns the equations of motion: gravity on
 * each body's own mass, the air along the path (each body's density at its
 * own altitude, the system's atmosphere), each body's drag against its
 * velocity (the air at rest), the momentum of the air a canopy takes in,
 * and the lines as a spring-damper that pulls only when stretched.  A stage
 * that takes part says, at any point of its phase, what its two bodies are
 * (chute_sim_bodies) and where it ends: an event function that rises
 * through zero there (the host locates it within 1e-6 s, and ends the case
 * where the load reaches the ground first).
 *
 * Where the closed form flies a stage with the aircraft as the primary body
 * (chute_state.primary_constant_speed set as the stage begins, or by the
 * stage itself: an extraction), the load is held: it flies on at its
 * velocity, no force moves it, and its mass and drag area are not read (the
 * lines pull on the pack alone).  A stage may move the held point, as the
 * extraction moves it to the end of the taut extraction line.
 *
 * The host calls a stage's simulation callbacks from one thread, between
 * create and destroy, outside run; they may write the instance, and must
 * not allocate, print, log or call a host service. */

typedef struct chute_sim_body {
    double x_m;   /* horizontal distance from the release point, along the path */
    double z_m;   /* altitude, MSL */
    double vx_ms; /* velocity: horizontal (along the path) */
    double vz_ms; /* and vertical, up positive */
} chute_sim_body;

/* How the two bodies move, as a stage says at a point. */
typedef enum chute_sim_link {
    CHUTE_SIM_TOGETHER = 0, /* one body: the pack on the load (or the canopy and the load
                               descending as one): masses and drag areas add, the pack
                               moves with the load */
    CHUTE_SIM_HELD = 1,     /* the pack held by the aircraft (a static line): it flies on
                               at its speed, no force on it */
    CHUTE_SIM_APART = 2,    /* apart, no force between them (the lines paying out) */
    CHUTE_SIM_LINE = 3      /* joined by the lines: a spring-damper when stretched */
} chute_sim_link;

#define CHUTE_SIM_AUX 4 /* a stage's own states, integrated with the bodies */

/* A point of the simulation as a stage sees it. */
typedef struct chute_sim_point {
    chute_abi_header hdr;
    double t_s;       /* since release */
    double t_stage_s; /* since the stage began */
    chute_sim_body load, pack;
    double rho_load_kgm3, rho_pack_kgm3; /* the air at each body */
    double aux[CHUTE_SIM_AUX];           /* the stage's states */
#if CHUTE_TARGET_MINOR >= 6
    /* ABI 1.6: the distance the pack (the canopy) has flown through the air
     * since this stage began, m, and its speed through the air now, m/s
     * (the air at rest: its speed) */
    double pack_air_distance_m;
    double pack_airspeed_ms;
#endif
} chute_sim_point;

/* What a stage says at a point: the host zeroes it (and fills the header)
 * before each call.  Masses in kg, drag areas in m^2, all finite; a mass
 * above zero. */
typedef struct chute_sim_bodies {
    chute_abi_header hdr;
    int link;                 /* chute_sim_link */
    double load_mass_kg;      /* the primary body */
    double load_drag_area_m2;
    double pack_mass_kg;      /* the pack or canopy's own mass: gravity acts on it */
    double pack_drag_area_m2;
    double air_mass_kg;       /* the air the canopy encloses: inertia, no weight */
    double air_mass_rate_kgs; /* its rate of growth: the momentum of the air taken in */
    double line_length_m;     /* LINE: unstretched, the load to the canopy */
    double line_stiffness_npm; /* LINE: of the lines and risers together, N/m */
    double line_damping_nspm;  /* LINE: N s/m, 0 for none */
    double aux_rate[CHUTE_SIM_AUX]; /* d/dt of the stage's states */
    /* The event function: the stage's next event is where it rises through
     * zero (from below); event_name names it (a string of the plugin's, or
     * NULL for none: a stage that ends only at the ground) */
    double event;
    const char *event_name;
#if CHUTE_TARGET_MINOR >= 6
    /* ABI 1.6: what the event is (chute_sim_event_kind; the host zeroes it:
     * a plain event), so that the host tells the peaks that follow it apart
     * and where the canopy is first fully open */
    int event_kind;
#endif
} chute_sim_bodies;

#if CHUTE_TARGET_MINOR >= 6
/* ABI 1.6: what a stage's event is. */
typedef enum chute_sim_event_kind {
    CHUTE_SIM_EVENT_PLAIN = 0,     /* nothing the host treats apart */
    CHUTE_SIM_EVENT_DISREEF = 1,   /* reefing cutters fire: the peak of the line tension
                                      that follows is the disreef peak */
    CHUTE_SIM_EVENT_FULL_OPEN = 2  /* the drag area first reaches (C_D S)_0, and the stage
                                      goes on through an over-inflation: the case's t_o and
                                      altitude loss are here, its F_o is searched on to the
                                      stage's end */
} chute_sim_event_kind;
#endif

/* The callbacks of a stage that takes part in `simulate`. */
typedef struct chute_simulation {
    chute_abi_header hdr;
    /* Mandatory.  The stage begins at point p (t_stage_s 0, aux zeroed): st
     * is the case as the closed form has it where this stage begins (its
     * conditions, and what the stages before it computed: the masses and
     * drag areas they hand over; where the closed form failed in the stage
     * that opens the canopy, or after it, a later stage gets the state that
     * stage began with).  Keep what bodies needs in the instance;
     * set p->aux's initial values; a stage that starts its bodies anew (a
     * free fall at its terminal speed) may set p->load and p->pack.  An
     * event function at or above zero here is an event at once. */
    int (*begin)(void *self, const chute_state *st, chute_sim_point *p, char *err,
                 size_t errlen);
    /* Mandatory.  The bodies, the states' rates and the event function at
     * point p (also at points the integrator then rejects). */
    int (*bodies)(void *self, const chute_sim_point *p, chute_sim_bodies *out, char *err,
                  size_t errlen);
    /* Optional (NULL: the event ends the stage).  The event function
     * reached zero at p (the host has recorded the event; *ends is 1): leave
     * it to end the stage there, set it 0 to go on (a disreef: the stage
     * changes what bodies says).  The stage may change p->aux, and p->load
     * and p->pack (the canopy let go at the static line's end). */
    int (*event)(void *self, chute_sim_point *p, int *ends, char *err, size_t errlen);
} chute_simulation;

/* Declares a stage's simulation callbacks with this header's version, as
 * CHUTE_PLUGIN_DEFINE declares the plugin:
 *     CHUTE_SIMULATION_DEFINE(my_simulation, .begin = my_begin, .bodies = my_bodies); */
#define CHUTE_SIMULATION_DEFINE(name, ...)                                            \
    static const chute_simulation name = {.hdr = CHUTE_ABI_HEADER(chute_simulation),  \
                                          __VA_ARGS__}

/* A begin for a stage that keeps nothing of where it begins: the bodies
 * start where the host put them (the release point at V_o along the path,
 * or where the stage before left them), its aux states at zero. */
static inline int chute_sim_begin_in_place(void *self, const chute_state *st, chute_sim_point *p,
                                           char *err, size_t errlen)
{
    (void)self, (void)st, (void)p, (void)err, (void)errlen;
    return CHUTE_OK;
}

/* The bodies as one (CHUTE_SIM_TOGETHER: the pack on the load), the load's
 * mass and drag area and the pack's mass; the pack's drag is in the load's. */
static inline void chute_sim_together(chute_sim_bodies *b, double load_mass_kg,
                                      double load_drag_area_m2, double pack_mass_kg)
{
    b->link = CHUTE_SIM_TOGETHER;
    b->load_mass_kg = load_mass_kg;
    b->load_drag_area_m2 = load_drag_area_m2;
    b->pack_mass_kg = pack_mass_kg;
}

#define CHUTE_SIMULATION_SIZE_1_4 CHUTE_SIZE_THROUGH(chute_simulation, event)
#define CHUTE_SIM_POINT_SIZE_1_4 CHUTE_SIZE_THROUGH(chute_sim_point, aux)
#define CHUTE_SIM_BODIES_SIZE_1_4 CHUTE_SIZE_THROUGH(chute_sim_bodies, event_name)
#if CHUTE_TARGET_MINOR >= 6
#define CHUTE_SIM_POINT_SIZE_1_6 CHUTE_SIZE_THROUGH(chute_sim_point, pack_airspeed_ms)
/* (event_kind, an int after a pointer, leaves the struct padded to the
 * pointer's alignment: 1.6's sizeof is the size through it so rounded) */
#define CHUTE_SIM_BODIES_SIZE_1_6                                                     \
    ((CHUTE_SIZE_THROUGH(chute_sim_bodies, event_kind) + sizeof(void *) - 1) /        \
     sizeof(void *) * sizeof(void *))
#endif

#endif /* CHUTE_TARGET_MINOR >= 4 */

#endif /* CHUTEPERF_SDK_SIM_H */
