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
 * calls chute_system_filling_time. */
int chute_canopy_filling_time(chute_workspace *ws, const chute_canopy_fill *f,
                              double rho_kgm3, double v_s_ms, double *t_f_s, char *err,
                              size_t errlen);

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
 *     static const char *const design[] = {CHUTE_OPENING_METHOD_NAMES, "max", NULL};
 * (an `opening_force` of kind CHUTE_PARAM_CHOICES and a `design_load` ENUM
 * whose last choice, CHUTE_OPENING_METHOD_COUNT_, is max).  The arrays below
 * are libchuteperf's, for messages and the host. */
#define CHUTE_OPENING_METHOD_NAMES "haak", "infinite_mass", "pflanz", "ludtke", "momentum_impulse"
extern const char *const chute_opening_method_ids[CHUTE_OPENING_METHOD_COUNT_ + 1];

/* The two parameters of a stage that computes the opening, for its table:
 *     CHUTE_OPENING_PARAMS(my_config, methods, design, methods, design),
 * with an `unsigned` field for opening_force and an `int` for design_load,
 * and the plugin's own choices arrays above. */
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
 * constant, its source and the [canopy] key that gives it. */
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
 * *design_n.  With methods = haak alone, *design_n = haak_n and nothing
 * else happens. */
int chute_opening_publish(const struct chute_host *host, const chute_opening_results *r,
                          const chute_canopy_fill *f, const struct chute_system *sys,
                          double rho_kgm3, double v_s_ms, double t_f_s, double haak_n,
                          double *design_n, char *err, size_t errlen);

/* The design load of a case: the force of method `design` (or, for
 * CHUTE_OPENING_METHOD_COUNT_, the largest computed), and which method it is
 * in *which. */
double chute_opening_design_load(const chute_opening_case *c, int design, int *which);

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

struct chute_sim_bodies;
struct chute_sim_point;

/* The lines and risers of sys as the simulation's spring-damper, into b:
 * link LINE, the length L_s + L_R, the stiffness Z P' / (L_s xi' + L_R
 * xi'_riser) (the stretch of Eqn 16 at the lines' strength; the risers'
 * where their elongation is given), and the damping of a ratio 0.1 of the
 * critical for the two bodies' reduced mass (load_mass_kg, canopy_mass_kg:
 * the canopy's with its air; load_mass_kg INFINITY for a held load, the
 * aircraft: the canopy's mass alone). */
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

#ifdef __cplusplus
}
#endif

#endif /* CHUTEPERF_STAGE_H */
