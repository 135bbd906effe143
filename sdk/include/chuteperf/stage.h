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

/* x of Eqn 4 for a filling time t_f: x_given where it is not NaN, else the
 * Pflanz x with exponent n. */
double chute_canopy_x(const chute_canopy_fill *f, double rho_kgm3, double v_s_ms, double t_f_s,
                      double pflanz_n, double x_given);

/* The canopy is open: t_f, x and F_o recorded, t_o = t_Dt + t_f (Eqn 5)
 * counted from the state's time, the full-open event, the phase.  For every
 * inflation stage. */
struct chute_state;
void chute_canopy_opened(struct chute_state *st, double t_f_s, double x, double f_o_n);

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

#ifdef __cplusplus
}
#endif

#endif /* CHUTEPERF_STAGE_H */
