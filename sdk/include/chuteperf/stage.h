/* libchuteperf's stage kit: what the stages share besides the equations of
 * <chuteperf/physics.h>.  These functions know the system and the case's
 * state (chuteperf/plugin.h); the equations do not.
 *
 *   - the canopy's finite-mass filling worked out once from the system in
 *     create (chute_canopy_fill_init), why a system cannot fill under
 *     finite mass, and per case its filling time and x;
 *   - the opened canopy (results, event and phase in one call);
 *   - events, given to the host without a limit;
 *   - refusals with a message, for create and run. */
#ifndef CHUTEPERF_STAGE_H
#define CHUTEPERF_STAGE_H

#include "chuteperf/physics.h"
#include "chuteperf/plugin.h" /* ABI 1.6: chute_abi_header, for chute_fill_clock */

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Why a system cannot fill under finite-mass conditions (no [load], no K,
 * a canopy type without a finite-mass filling equation), or NULL if it can.
 * For a stage's create(). */
struct chute_system;
const char *chute_finite_mass_refusal(const struct chute_system *sys);

/* What a finite-mass filling needs of a system, worked out once in create:
 * the filling equation of its canopy type, W_total / g, D_o, (C_D S)_max,
 * (C_D S)_b and K. */
typedef struct chute_canopy_fill {
    const chute_filling_model *model; /* Eqn 3, or Eqn 18 for a flat circular canopy */
    double total_mass_kg;             /* load plus complete parachute */
    double d_o_m;                     /* D_o */
    double cds_max_m2;                /* C_Do pi D_o^2 / 4 */
    double cds_load_m2;               /* (C_D S)_b */
    double k;                         /* K of Eqn 4 */
} chute_canopy_fill;

void chute_canopy_fill_init(chute_canopy_fill *f, const struct chute_system *sys);

/* t_f of Eqn 3 or 18 for the canopy at density rho and snatch velocity v_s.
 * From ABI 1.2 a canopy type may fill by another law (chute_system.canopy):
 * then f->model is NULL, this fails with a message, and a stage of 1.2
 * calls chute_system_filling_time (deprecated, ABI 1.0's, from there on). */
int chute_canopy_filling_time(chute_workspace *ws, const chute_canopy_fill *f,
                              double rho_kgm3, double v_s_ms, double *t_f_s, char *err,
                              size_t errlen)
#if CHUTE_TARGET_MINOR >= 2
    CHUTE_DEPRECATED("ABI 1.0's Eqn 3 or 18 only: call chute_system_filling_time (1.2)")
#endif
    ;

#if CHUTE_TARGET_MINOR >= 2
/* ABI 1.2.  t_f by the canopy type's own law (chute_system.canopy):
 * Haak's equation with its constants, or t_f = n D_o / V_s; f from
 * chute_canopy_fill_init of the same system. */
int chute_system_filling_time(chute_workspace *ws, const chute_canopy_fill *f,
                              const struct chute_system *sys, double rho_kgm3, double v_s_ms,
                              double *t_f_s, char *err, size_t errlen);

/* ABI 1.2.  From run, after chute_system_filling_time: Knacke states t_f = n
 * D_o / V_s for 150-500 ft/s only (NWC TP 6575, 1991, p. 5-44), so a case
 * the canopy type fills by that law outside that range is warned about
 * (chute_host.case_warning).  Nothing for another law. */
struct chute_host;
void chute_filling_range_warning(const struct chute_host *host, const struct chute_system *sys,
                                 double v_s_ms);
#endif

/* x of Eqn 4 for a filling time t_f: x_given where it is not NaN, else the
 * Pflanz x with exponent n. */
double chute_canopy_x(const chute_canopy_fill *f, double rho_kgm3, double v_s_ms, double t_f_s,
                      double pflanz_n, double x_given);

/* The canopy is open: t_f, x and F_o recorded, t_o = t_Dt + t_f (Eqn 5)
 * counted from the state's time, the full-open event, the phase.  For every
 * inflation stage. */
struct chute_state;
void chute_canopy_opened(struct chute_state *st, double t_f_s, double x, double f_o_n);

/* ---- Opening-force methods side by side (ABI 1.2) ------------------------ */

#if CHUTE_TARGET_MINOR >= 2

/* The methods of docs/opening-methods.md, each a force model for the same
 * case (v_s and rho from the chain, the chain's t_f, j and C_x from the
 * canopy type or the file): haak, Eqn 4 as the stage computes it (x K);
 * infinite_mass, M1 (C_x q_s (C_D S)_0); pflanz, M2 (C_x X_1); ludtke, M3
 * (Pflanz-Ludtke, over-inflation to C_x); momentum_impulse, M4 (capped at
 * C_x; theta the system's path angle, 0 unless [conditions] path_angle gives
 * one). */
typedef enum chute_opening_method {
    CHUTE_OPENING_HAAK = 0,
    CHUTE_OPENING_INFINITE_MASS = 1,
    CHUTE_OPENING_PFLANZ = 2,
    CHUTE_OPENING_LUDTKE = 3,
    CHUTE_OPENING_MOMENTUM_IMPULSE = 4,
    CHUTE_OPENING_METHOD_COUNT_
} chute_opening_method;

/* The methods' ids in the order of chute_opening_method.  A plugin's
 * parameter table must point into the plugin itself, so it makes its own
 * choices of them:
 *     static const char *const methods[] = {CHUTE_OPENING_METHOD_NAMES, NULL};
 *     static const char *const design[] = {CHUTE_OPENING_METHOD_NAMES, "max",
 *                                          "max_finite", NULL};
 * (an `opening_force` of kind CHUTE_PARAM_CHOICES and a `design_load` ENUM
 * whose last two choices, CHUTE_OPENING_METHOD_COUNT_ and
 * CHUTE_DESIGN_MAX_FINITE, are max, the largest computed, and max_finite,
 * the largest but infinite_mass's, which bounds the others and would always
 * win max).  The arrays below are libchuteperf's, for messages and the
 * host. */
#define CHUTE_OPENING_METHOD_NAMES "haak", "infinite_mass", "pflanz", "ludtke", "momentum_impulse"
#if CHUTE_TARGET_MINOR >= 6
#define CHUTE_DESIGN_MAX_FINITE (CHUTE_OPENING_METHOD_COUNT_ + 1)
#endif
extern const char *const chute_opening_method_ids[CHUTE_OPENING_METHOD_COUNT_ + 1];

/* The two parameters of a stage that computes the opening, for its table:
 *     CHUTE_OPENING_PARAMS(my_config, methods, design, methods, design),
 * with an `unsigned` field for opening_force and an `int` for design_load,
 * and the plugin's own choices arrays above. */
#if CHUTE_TARGET_MINOR >= 6
#define CHUTE_OPENING_PARAMS(type, methods_field, design_field, methods_choices,          \
                             design_choices)                                            \
    {"opening_force", "the opening-force methods computed side by side (haak, Eqn 4; "    \
                      "infinite_mass, M1; pflanz, M2; ludtke, M3; momentum_impulse, M4), " \
                      "each a result f_o_<method>",                                     \
     CHUTE_PARAM_CHOICES, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, 0, 0,                     \
     1u << CHUTE_OPENING_HAAK, methods_choices, offsetof(type, methods_field)},          \
    {"design_load", "the method whose F_o is the table's F_o and the margins' load (one "   \
                    "of opening_force's), max: the largest of them, or max_finite: the "   \
                    "largest but infinite_mass's",                                       \
     CHUTE_PARAM_ENUM, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, 0, CHUTE_DESIGN_MAX_FINITE,  \
     CHUTE_OPENING_HAAK, design_choices, offsetof(type, design_field)}
extern const char *const chute_design_load_ids[CHUTE_OPENING_METHOD_COUNT_ + 3];
#else
/* (Before ABI 1.6 design_load had no max_finite: its last choice is max.) */
#define CHUTE_OPENING_PARAMS(type, methods_field, design_field, methods_choices,          \
                             design_choices)                                            \
    {"opening_force", "the opening-force methods computed side by side (haak, Eqn 4; "    \
                      "infinite_mass, M1; pflanz, M2; ludtke, M3; momentum_impulse, M4), " \
                      "each a result f_o_<method>",                                     \
     CHUTE_PARAM_CHOICES, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, 0, 0,                     \
     1u << CHUTE_OPENING_HAAK, methods_choices, offsetof(type, methods_field)},          \
    {"design_load", "the method whose F_o is the table's F_o and the margins' load (one "   \
                    "of opening_force's), or max: the largest of them",                  \
     CHUTE_PARAM_ENUM, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, 0, CHUTE_OPENING_METHOD_COUNT_, \
     CHUTE_OPENING_HAAK, design_choices, offsetof(type, design_field)}
extern const char *const chute_design_load_ids[CHUTE_OPENING_METHOD_COUNT_ + 2];
#endif

/* One case's opening forces by method and its regime indicators. */
typedef struct chute_opening_case {
    double force_n[CHUTE_OPENING_METHOD_COUNT_]; /* F_o by method, NaN where not asked */
    double ck[CHUTE_OPENING_METHOD_COUNT_];      /* C_k = F_o / (q_s (C_D S)_0): for
                                                    haak, x K; for pflanz, C_x X_1 */
    double a;               /* A, Pflanz's ballistic parameter */
    double r_m;             /* R_m = rho (C_D S)_0^1.5 / m */
    double fill_distance_n; /* V_s t_f / D_o */
    double froude;          /* V_s^2 / (g sqrt((C_D S)_0)) */
} chute_opening_case;

/* The forces of the methods in `methods` (bit i for chute_opening_method
 * i) for a case whose canopy filled in t_f_s at rho and v_s: f is the
 * system's chute_canopy_fill (its total mass, D_o, (C_D S)_0) and haak_n the
 * stage's Eqn 4 force.  j and C_x come from the canopy
 * type's constants as the file resolved them (sys->canopy); a method that
 * needs one the type does not give fails with CHUTE_ERR_INPUT, naming the
 * constant, its source and the [canopy] key that gives it.  A method with no
 * value at this case (outside its range: momentum-impulse's C_k not
 * positive on a climbing path, say) is NaN and the others stand; the return
 * is then CHUTE_OK with the first such method's reason in err. */
int chute_opening_methods(unsigned methods, const chute_canopy_fill *f,
                          const struct chute_system *sys, double rho_kgm3, double v_s_ms,
                          double t_f_s, double haak_n, chute_opening_case *out, char *err,
                          size_t errlen);

/* The results a stage publishes for opening_force: F_o and C_k of each
 * method asked (f_o_<method>, ck_<method>), and, for a finite mass, the
 * regime indicators mass_ratio_a, mass_ratio_rm, fill_distance_n and froude
 * (chute_host.declare_result's handles; -1 where not declared). */
enum { CHUTE_REGIME_A, CHUTE_REGIME_RM, CHUTE_REGIME_N, CHUTE_REGIME_FROUDE,
       CHUTE_REGIME_COUNT_ };
typedef struct chute_opening_results {
    unsigned methods;
    int design;
    int force[CHUTE_OPENING_METHOD_COUNT_], ck[CHUTE_OPENING_METHOD_COUNT_];
    int regime[CHUTE_REGIME_COUNT_];
} chute_opening_results;

/* In create: check `methods` (an opening_force) and `design` (a
 * design_load) and declare the results.  With methods = haak alone nothing
 * is declared: the output is the report's.  design must be one of methods
 * or max; finite_mass 0 allows haak and infinite_mass only.  Refusals name
 * the key (host->refuse_key). */
struct chute_host;
int chute_opening_declare(const struct chute_host *host, unsigned methods, int design,
                          int finite_mass, chute_opening_results *r, char *err, size_t errlen);

/* In run, after the stage's Eqn 4 force haak_n: the methods' forces (as
 * chute_opening_methods), their results set, and the design load in
 * *design_n.  A method with no value at the case leaves its result empty
 * and warns (chute_host.case_warning) naming it and why; the case fails
 * (CHUTE_ERR_PHYSICS) only when the design load has no value.  With
 * methods = haak alone, *design_n = haak_n and nothing else happens. */
int chute_opening_publish(const struct chute_host *host, const chute_opening_results *r,
                          const chute_canopy_fill *f, const struct chute_system *sys,
                          double rho_kgm3, double v_s_ms, double t_f_s, double haak_n,
                          double *design_n, char *err, size_t errlen);

/* The design load of a case: the force of method `design` (or, for
 * CHUTE_OPENING_METHOD_COUNT_, the largest computed; for
 * CHUTE_DESIGN_MAX_FINITE, the largest computed but infinite_mass's), and
 * which method it is in *which. */
double chute_opening_design_load(const chute_opening_case *c, int design, int *which);
#endif /* CHUTE_TARGET_MINOR >= 2 */

/* ---- Events ------------------------------------------------------------ */

/* Record an event of the sequence at time t_s: `what` must be a string in
 * the plugin's own object (a literal), which the host copies; speeds and
 * force are NaN where the method does not model them.  Every event reaches
 * the host (ABI 1.1; in 1.0 the first CHUTE_MAX_EVENTS were kept in the
 * state and the rest dropped). */
struct chute_state;
void chute_record_event(struct chute_state *st, const char *what, double t_s,
                        double v_load_ms, double v_canopy_ms, double force_n);

/* ---- Refusals ------------------------------------------------------------ */

/* Write the message (printf-style) into err and return the status: for
 * `return chute_refuse(err, errlen, CHUTE_ERR_INPUT, "...", ...);`. */
int chute_refuse(char *err, size_t errlen, int status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* ---- The simulation (ABI 1.4) ------------------------------------------ */

#if CHUTE_TARGET_MINOR >= 4

struct chute_sim_bodies;
struct chute_sim_point;

/* The lines and risers of sys as the simulation's spring-damper, into b:
 * link LINE, the length L_s + L_R, the stiffness Z P' / (L_s xi' + L_R
 * xi'_riser) (the stretch of Eqn 16 at the lines' strength; the risers'
 * where their elongation is given), and the damping c = 2 zeta sqrt(k mu)
 * for the two bodies' reduced mass mu (load_mass_kg, canopy_mass_kg: the
 * canopy's with its air; load_mass_kg INFINITY for a held load, the
 * aircraft: the canopy's mass alone).  zeta is the system's
 * line_damping_ratio (ABI 1.6: from the lines' material, so that a snatch
 * bounce loses the material's hysteresis whatever the masses); 0.1 for a
 * system before 1.6. */
void chute_sim_lines(const struct chute_system *sys, double load_mass_kg, double canopy_mass_kg,
                     struct chute_sim_bodies *b);

/* The distance between p's load and pack, m. */
double chute_sim_distance(const struct chute_sim_point *p);

/* The air a canopy of sys encloses when its drag area is `fraction` of the
 * inflated one (0 to 1): k_a rho (pi / 6) D_p^3 fraction^(3/2), with k_a and
 * D_p / D_o the canopy type's (0 where the type gives either none); and, into
 * *per_fraction, its derivative by the fraction. */
double chute_sim_air_mass(const struct chute_system *sys, double rho_kgm3, double fraction,
                          double *per_fraction);
#endif /* CHUTE_TARGET_MINOR >= 4 */

#if CHUTE_TARGET_MINOR >= 6
/* ABI 1.6.  The filling's clock: what drives a canopy's drag-area growth
 * in the simulation.  The closed forms give the growth in time, (t/t_f)^j
 * from line stretch (Haak's Eqn 4 with its x, Pflanz 1942), for a canopy
 * that slows as their own equation of motion says, dV/dt = -rho V^2 (C_D
 * S)_0 r(t) / (2 m) without gravity (r the drag-area ratio of the law).  A
 * canopy fills by the air it takes in, so by the distance it travels
 * through the air, not by the clock (Knacke 1991, 5.5: the fill constant n
 * = V_s t_f / D_o is a distance; Haak's Eqns 3 and 18 integrate the inflow
 * over the filling).  The clock is therefore the time at which a canopy
 * slowing as the closed form's would have flown the distance this one has
 * flown through the air (chute_sim_point.pack_air_distance_m).  Where the
 * canopy flies as the closed form says (Pflanz's limit: no gravity, rigid
 * lines) it is the time exactly; at constant speed (infinite mass: k_per_m
 * 0) it is the distance over the speed, the time; where the canopy slows
 * faster (after a snatch, with slack lines) or stops, its filling slows or
 * stops, and where gravity speeds it up the filling is the quicker.
 *
 * chute_fill_clock_init tabulates the closed form's distance s(t) over [0,
 * t_end] for the ratio law r(t) (a callback of the stage, t from the
 * filling's start; beyond t_end r(t_end) is taken), the speed v_ms at the
 * start and k_per_m = rho (C_D S)_0 / (2 m) (0: no slowing).  CHUTE_OK, or
 * CHUTE_ERR_INPUT for a value that is not finite and positive (k_per_m may
 * be 0) or a ratio below zero.  chute_fill_clock_time is its inverse: the
 * time at distance s (s / v_ms before 0), and d t / d s into *dt_ds.  The
 * table is the caller's (in its instance), filled here. */
#define CHUTE_FILL_CLOCK_NODES 129
typedef struct chute_fill_clock {
    chute_abi_header hdr; /* set by chute_fill_clock_init */
    double v_ms, k_per_m, t_end, r_end;
    double t[CHUTE_FILL_CLOCK_NODES], s[CHUTE_FILL_CLOCK_NODES], v[CHUTE_FILL_CLOCK_NODES];
} chute_fill_clock;

int chute_fill_clock_init(chute_fill_clock *c, double (*ratio)(double t_s, void *ctx), void *ctx,
                          double t_end_s, double v_ms, double k_per_m);
double chute_fill_clock_time(const chute_fill_clock *c, double s_m, double *dt_ds);

/* ABI 1.6.  The filling's clock at point p, s: with sys->growth_by
 * CHUTE_GROWTH_BY_DISTANCE (the default) chute_fill_clock_time of clock c
 * at the distance flown through the air since the filling began; with
 * CHUTE_GROWTH_BY_TIME (or c NULL) the time since it began.  since_t_s and
 * since_distance_m are p's t_stage_s and pack_air_distance_m where the
 * filling began (0 and 0 at the stage's start).  *rate, where not NULL: the
 * clock's rate (1, or d t / d s times the airspeed). */
double chute_sim_fill_clock(const struct chute_system *sys, const struct chute_sim_point *p,
                            double since_t_s, double since_distance_m, const chute_fill_clock *c,
                            double *rate);

/* ABI 1.6.  A canopy's drag-area law in the simulation, as a ratio to
 * (C_D S)_0 against the filling's clock u from the filling's start: from
 * lambda0 (the pack's drag area over (C_D S)_0) as lambda0 + (1 - lambda0)
 * (u / t_f)^j, on past 1 to C_x at t_x, then back to 1 linearly by t_x +
 * t_k, t_k = t_x - t_f (as long as it rose past 1), and 1 after.  The
 * over-inflation is Ludtke's (NOLTR 72-146, 1972; docs/opening-methods.md
 * M3): the opening-force coefficient C_x at infinite mass is the drag
 * area's peak over the steady one, so that an infinitely heavy load meets
 * the force C_x q (C_D S)_0 (Knacke 1991, 5.5); C_x 1: none.  Init: CHUTE_OK,
 * or CHUTE_ERR_INPUT for lambda0 outside [0, 1), j or t_f not above 0, or C_x
 * below 1.  chute_growth_ratio: the ratio at u and, into *rate (NULL: none),
 * its rate by u. */
typedef struct chute_growth_law {
    chute_abi_header hdr; /* set by chute_growth_law_init */
    double lambda0, j, cx, t_f, t_x, t_k;
} chute_growth_law;

int chute_growth_law_init(chute_growth_law *g, double lambda0, double j, double cx, double t_f_s);
double chute_growth_ratio(const chute_growth_law *g, double u_s, double *rate);

/* ABI 1.6.  The coefficient of restitution e of a snatch: two free bodies
 * that meet through the lines (a spring k, a damper c = 2 zeta sqrt(k mu)
 * that pull only while the tension k x + c x' is above zero) part again at
 * e times their closing speed.  With beta = zeta / sqrt(1 - zeta^2) the
 * tension first returns to zero at the phase phi of the damped oscillation
 * where tan(phi) = -2 zeta sqrt(1 - zeta^2) / (1 - 2 zeta^2) (phi in (0,
 * pi]), where e = exp(-beta phi) |cos phi - beta sin phi|; the energy kept
 * is e^2.  zeta in [0, 1): NaN outside. */
double chute_line_restitution(double zeta);

/* ABI 1.6.  The damping ratio whose snatch keeps 1 - h of the energy
 * (chute_line_restitution(zeta)^2 = 1 - h), for the hysteresis h of a line
 * material (the share of the energy a load cycle absorbs that the unloading
 * does not give back), h in [0, 0.99]: NaN outside. */
double chute_line_damping_of_hysteresis(double hysteresis);
#endif /* CHUTE_TARGET_MINOR >= 6 */

#ifdef __cplusplus
}
#endif

#endif /* CHUTEPERF_STAGE_H */
