/* libchuteperf: the equations of E. L. Haak, AFFDL-TR-66-103 (1966), as small
 * pure functions, plus the atmosphere and the numerics they need.  They know
 * nothing of system files or of a case's state: arguments in, results out
 * (the stage kit, <chuteperf/stage.h>, is what knows the state).
 *
 * Every quantity is SI (m, kg, s, N, kg/m^3) unless a function says otherwise.
 * Equation numbers are the report's.  Where the printed equation carries a
 * print error, the function implements the corrected form and says so.
 *
 * A declaration an ABI minor added says so ("ABI 1.3") and is hidden from a
 * plugin built for an older minor (CHUTE_TARGET_MINOR, <chuteperf/abi.h>).
 */
#include "chuteperf/plugin.h" /* CHUTE_TARGET_MINOR */

#ifndef CHUTEPERF_PHYSICS_H
#define CHUTEPERF_PHYSICS_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* pi, spelled out: M_PI is not C11. */
#define CHUTE_PI 3.14159265358979323846

/* Standard gravity, m/s^2 (the report's g = 32.174 ft/s^2). */
#define CHUTE_G0 9.80665

/* ---- Atmosphere --------------------------------------------------------- */

/* Lowest and highest geometric altitudes the atmosphere covers, m. */
#define CHUTE_ATMOSPHERE_MIN_M (-5000.0)
#define CHUTE_ATMOSPHERE_MAX_M 86000.0

/* Air density of the US Standard Atmosphere 1976 at a geometric altitude,
 * kg/m^3.  Identical to the 1962 standard the report uses below 32 km.
 * NaN outside [CHUTE_ATMOSPHERE_MIN_M, CHUTE_ATMOSPHERE_MAX_M]. */
double chute_density_ussa1976(double altitude_m);

#if CHUTE_TARGET_MINOR >= 3
/* ABI 1.3: the same atmosphere's temperature (K) and pressure (Pa) at a
 * geometric altitude, into *t_k and *p_pa (either may be NULL); returns the
 * density, NaN (and NaN in both) outside the altitudes it covers.  A day
 * warmer by dT at the same pressure has density p / (R (T + dT)). */
double chute_atmosphere_ussa1976(double altitude_m, double *t_k, double *p_pa);

/* ABI 1.3: the specific gas constant of air the atmosphere uses, J/(kg K). */
#define CHUTE_GAS_CONSTANT_AIR 287.052874
#endif

/* ---- Numerics ----------------------------------------------------------- */

/* Preallocated numerics (GSL root solver and Gauss-Legendre table), so that
 * the per-case path allocates nothing.  One per stage instance; not shared
 * between threads. */
typedef struct chute_workspace chute_workspace;

/* Once per process, by the application (the chuteperf host does it): GSL's
 * default error handler aborts; every GSL status is checked instead, so it
 * is turned off.  (ABI 1.0 turned it off in every chute_workspace_new.) */
void chute_numerics_init(void);

chute_workspace *chute_workspace_new(void);
void chute_workspace_free(chute_workspace *ws);

/* Points of the 24-point Gauss-Legendre rule on [a, b]: node i (0..23). */
#define CHUTE_GL_POINTS 24
void chute_gauss_legendre_point(const chute_workspace *ws, double a, double b,
                                size_t i, double *x, double *w);

#if CHUTE_TARGET_MINOR >= 3
/* ABI 1.3: the root of a smooth f in [lo, hi] by Newton's method kept
 * inside a bracket that shrinks: f(x, params, &df) gives f and f' at x;
 * a step that leaves the bracket, or a bracket that does not shrink by a
 * quarter in a step, is a bisection instead.  From x0 (its middle when x0
 * is outside).  Converged when the step or the bracket is below abs_tol +
 * rel_tol |x|.  f(lo) and f(hi) must have opposite signs (or one be zero):
 * else CHUTE_ERR_PHYSICS; CHUTE_ERR_NUMERIC when f is not finite or the
 * iteration does not converge in max_iter steps.  It is the exception to
 * "numerics from GSL" (DESIGN.md): GSL's Brent keeps bookkeeping that costs
 * a fifth of a case, and its results agree to the tolerance (tests).
 * x0 may be lo or hi: the iteration then starts from that end. */
int chute_solve_newton(double (*f)(double, void *, double *), void *params, double lo,
                       double hi, double x0, double abs_tol, double rel_tol, int max_iter,
                       double *root, char *err, size_t errlen);
#endif

/* Find the root of f in [lo, hi] with Brent's method.  f(lo) and f(hi) must
 * have opposite signs (or one be zero).  Converged when the bracket is below
 * abs_tol + rel_tol |root|; at most max_iter iterations.  Returns CHUTE_OK,
 * CHUTE_ERR_PHYSICS if [lo, hi] does not bracket a root, CHUTE_ERR_NUMERIC if
 * it did not converge; the message goes to err. */
int chute_solve_bracketed(chute_workspace *ws, double (*f)(double, void *),
                          void *params, double lo, double hi, double abs_tol,
                          double rel_tol, int max_iter, double *root,
                          char *err, size_t errlen);

/* ---- Ballistics of one body --------------------------------------------- */

/* J = rho (C_D S) / (2 m), 1/m: the ballistic coefficient of Eqns 1, 2, 9-11.
 * A body of infinite mass (an aircraft) has J = 0. */
double chute_ballistic_j(double rho_kgm3, double drag_area_m2, double mass_kg);

/* Eqn 2 (also 2a, 10, 11): speed after time t of a body decelerated by its
 * own drag from v0: V = v0 / (J v0 t + 1). */
double chute_decelerated_speed(double v0_ms, double j_per_m, double t_s);

/* Distance flown in time t by such a body, ln(1 + J v0 t) / J (Eqns 1, 9);
 * the limit v0 t when J = 0. */
double chute_drag_distance(double v0_ms, double j_per_m, double t_s);

/* Eqn 1 (and 1a): distance of the load from the aircraft, which keeps V_o,
 * after time t: the horizontal drag lag combined with the vertical free fall:
 * sqrt((g t^2 / 2)^2 + (v0 t - ln(1 + J v0 t) / J)^2). */
double chute_eqn1_distance(double v0_ms, double j_per_m, double g_ms2, double t_s);

/* Eqn 1 solved for t: the time at which the distance reaches `length_m`. */
int chute_eqn1_time(chute_workspace *ws, double length_m, double v0_ms,
                    double j_per_m, double g_ms2, double *t_s, char *err,
                    size_t errlen);

/* Terminal velocity of a body falling under its own drag: V_T =
 * sqrt(2 W / (rho (C_D S))), W in N (Section V: the free-fall load). */
double chute_terminal_velocity(double weight_n, double rho_kgm3, double drag_area_m2);

/* Piecewise-linear interpolation in a table x[0..n-1] (strictly increasing)
 * of y.  CHUTE_ERR_INPUT, with the range in err, when xq lies outside
 * [x[0], x[n-1]]: a table is never extrapolated. */
int chute_interpolate(const double *x, const double *y, int n, double xq, double *yq,
                      char *err, size_t errlen);

/* ---- Pilot parachute (Eqn 8) -------------------------------------------- */

/* Eqn 8: t_fp = 2 D_o / (3 pi V_o (9/70 - C/3)), the filling time of a pilot
 * parachute of nominal diameter D_o and effective porosity C (Ref 7).  NaN
 * when C >= 27/70, where the formula has no positive value. */
double chute_pilot_filling_time(double d_o_m, double v0_ms, double porosity);

/* ---- Suspension-line deployment (Eqns 9-16) ----------------------------- */

/* Eqn 9 solved for t_2: the primary body (speed v1, J_b) and the deploying
 * pack (speed v2, J_c) separate by `length_m`:
 *   L = ln(1 + J_b v1 t)/J_b - ln(1 + J_c v2 t)/J_c.
 * With v1 = v2 = V_d this is the report's Eqn 9; a primary body at constant
 * speed (the aircraft, Section XI) has J_b = 0 and v1 = V_o.
 * CHUTE_ERR_PHYSICS when the pack never falls `length_m` behind (it
 * decelerates no faster than the primary body): the lines never stretch. */
int chute_eqn9_time(chute_workspace *ws, double length_m, double v1_ms, double j_b,
                    double v2_ms, double j_c, double *t2_s, char *err, size_t errlen);

/* Eqn 16: tractive force in the lines at line stretch,
 * P = sqrt(m_c V_rel^2 Z P' / (L_s xi')), with Z P' the total line strength
 * (N) and L_s xi' the stretch of the lines at their rated strength (m): the
 * line length times the elongation at P' as a fraction (plus, where risers
 * are in series, their length times their own elongation). */
double chute_snatch_tractive_force(double m_c_kg, double v_rel_ms, double total_strength_n,
                                   double stretch_m);

/* Eqn 15: mean drag of the uninflated canopy during the snatch,
 * F_c = rho/2 (C_D S)_c (V_II,2^2 + V_II,3^2) / 2. */
double chute_snatch_canopy_drag(double rho_kgm3, double cds_c_m2, double v_ii2_ms,
                                double v_ii3_ms);

/* ---- Filling under finite-mass conditions (Eqns 3 and 18) --------------- */

/* The constants of one canopy type's filling equation (Ref 3): the drag area
 * grows as poly(T) = a2 T^2 + a1 T + a0 over T = t/t_f in [0, t_end]. */
typedef struct chute_filling_model {
    const char *equation; /* "Eqn 3" or "Eqn 18", for messages */
    double a2, a1, a0;    /* numerator polynomial */
    double t_end;         /* upper limit of T */
    double k_n;           /* N = k_n rho D_o^3; M = W/g + rho D_o^3 (k_n T + k_0) */
    double k_0;           /* R = W/g + k_0 rho D_o^3 (= M at T = 0) */
    double p_coeff;       /* P = p_coeff (C_D S)_max + (C_D S)_b */
    double s_coeff;       /* S = s_coeff (C_D S)_max */
} chute_filling_model;

/* Eqn 3: 10 % flat extended skirt (also the G-13 hemispherical canopy). */
extern const chute_filling_model chute_filling_eqn3;
/* Eqn 18: circular flat canopy. */
extern const chute_filling_model chute_filling_eqn18;

/* The integrand of Eqn 3/18 split into its parts that do not depend on t_f,
 * computed once per case at the 24 Gauss-Legendre nodes. */
typedef struct chute_filling_case {
    double d_o_m;                       /* D_o */
    double num[CHUTE_GL_POINTS];        /* w_i poly(T_i) */
    double den0[CHUTE_GL_POINTS];       /* M/(R V_s), s/m */
    double den1[CHUTE_GL_POINTS];       /* rho/2 {S/N (M/N ln(M/R) - T) + P T/R}, 1/m */
} chute_filling_case;

/* Prepare the integrand for one case: total mass W_total/g, density, D_o,
 * (C_D S)_max, (C_D S)_b of the load, V_s. */
void chute_filling_prepare(const chute_workspace *ws, const chute_filling_model *m,
                           double total_mass_kg, double rho_kgm3, double d_o_m,
                           double cds_max_m2, double cds_load_m2, double v_s_ms,
                           chute_filling_case *c);

/* Right side of Eqn 3/18 minus D_o for a trial t_f, m.  Rises strictly with
 * t_f (the braced term is >= 0). */
double chute_filling_residual(const chute_filling_case *c, double t_f_s);

/* Eqn 3 / Eqn 18 in the corrected form (method notes: rho multiplies t_f/2,
 * the log is ln(M/R), the last term is P T/R, R uses the same constant as M
 * at T = 0) solved for t_f.  CHUTE_ERR_PHYSICS when there is no root (D_o
 * beyond what any filling time reaches). */
int chute_filling_time(chute_workspace *ws, const chute_filling_model *m,
                       double total_mass_kg, double rho_kgm3, double d_o_m,
                       double cds_max_m2, double cds_load_m2, double v_s_ms,
                       double *t_f_s, char *err, size_t errlen);

#if CHUTE_TARGET_MINOR >= 2
/* ABI 1.2.  t_f = n D_o / V_s with the fill constant n (Knacke 1991, 5.5,
 * who gives it for 150-500 ft/s); NaN for arguments that are not positive. */
double chute_filling_time_constant_n(double n, double d_o_m, double v_s_ms);
#endif

/* ---- Filling under infinite-mass conditions (Section XI) --------------- */

/* Sea-level density of the standard atmosphere, kg/m^3 (rho_0 of Section XI). */
#define CHUTE_RHO0 1.225

/* t_f = 8 D_o (rho / rho_0) / V_s^0.9 (Ref 4), the extraction chute's filling
 * time.  The law is dimensional, in ft and ft/s: it is evaluated in those
 * units whatever the caller's; D_o in m, V_s in m/s in, seconds out. */
double chute_filling_time_infinite_mass(double d_o_m, double rho_kgm3, double v_s_ms);

/* ---- Opening force (Eqn 4) ---------------------------------------------- */

/* Ballistic parameter A = 2 m / (rho (C_D S)_max V_s t_f) of the Pflanz
 * method, dimensionless. */
double chute_ballistic_parameter(double mass_kg, double rho_kgm3,
                                 double cds_max_m2, double v_s_ms, double t_f_s);

/* Pflanz opening-force reduction factor x for a drag area growing as
 * (t/t_f)^n: tau = ((n+1) n A / (n+2))^(1/(n+1));
 * x = tau^n ((n+2)/(2n+2))^2 if tau <= 1, else 1 / (1 + 1/((n+1) A))^2.
 * Stands in for the chart of the report's Ref 4, which is not reproduced. */
double chute_pflanz_x(double n, double a);

/* Eqn 4: F_o = C_Do S_o q_s x K with q_s = rho V_s^2 / 2 (the main text's
 * extra rho is a print error). */
double chute_opening_force(double cds_max_m2, double rho_kgm3, double v_s_ms,
                           double x, double k);

/* ---- Opening-force methods beside Eqn 4 --------------------------------- */

#if CHUTE_TARGET_MINOR >= 2
/* ABI 1.2.
 *
 * Notation (docs/opening-methods.md): the drag area grows as (C_D S)_0 tau^j,
 * tau = t / t_f, with no gravity; A is chute_ballistic_parameter's; C_k =
 * F_max / (q_s (C_D S)_0), the opening-shock factor reached.  Each returns
 * NaN for an argument out of its domain.
 *
 * Mass ratio R_m = rho (C_D S)_0^(3/2) / m (Wolf, J. Aircraft 11(1), 1974;
 * Potvin and Peek), dimensionless; R_m t* = 2 / A with t* = V_s t_f /
 * sqrt((C_D S)_0). */
double chute_mass_ratio(double rho_kgm3, double cds_m2, double mass_kg);

/* Froude number V_s^2 / (g sqrt((C_D S)_0)), with g = CHUTE_G0. */
double chute_froude_number(double v_s_ms, double cds_m2);

/* M2, Pflanz (1942) as charted by Knacke (NWC TP 6575, 1991, Fig. 5-51):
 * F_o = C_x X_1 (C_D S)_0 q_s, X_1 = chute_pflanz_x(j, A).  M1 (infinite
 * mass, Knacke 5.5) is X_1 = 1: chute_opening_force(cds, rho, v, 1, C_x).
 *
 * M3, Pflanz-Ludtke with over-inflation (Ludtke, NOLTR 72-146, 1972): the
 * drag area grows on past (C_D S)_0 to C_x (C_D S)_0 at tau_x = C_x^(1/j);
 * C_k = X_1 where the peak comes before tau_x (A <= (j+2) / (j (j+1))
 * C_x^((j+1)/j)), else C_x [1 + C_x^((j+1)/j) / ((j+1) A)]^-2.  With C_x =
 * 1 it is X_1.  F_o = C_k (C_D S)_0 q_s. */
double chute_ludtke_ck(double j, double a, double cx);

/* M2's speed at full inflation: V_f / V_s = [1 + 1 / ((j+1) A)]^-1. */
double chute_pflanz_speed_ratio(double j, double a);

/* M4's shape factor I_F of the force history (the OSCALC manual, Potvin and
 * Peek, 2006): 0.5 for R_m >= 0.1, 0.2 for R_m <= 0.01, linear in log10 R_m
 * between. */
double chute_impulse_shape_factor(double r_m);

/* M4, momentum-impulse: the impulse over the filling is m (V_s - V_f) +
 * m g t_f sin(theta) = F_max t_f I_F, so C_k = A [(1 - V_f / V_s) + g t_f
 * sin(theta) / V_s] / I_F, with V_f from chute_pflanz_speed_ratio, I_F from
 * chute_impulse_shape_factor(R_m), and C_k capped at C_x.  theta: the path
 * angle below horizontal, radians. */
double chute_momentum_impulse_ck(double j, double a, double r_m, double theta_rad,
                                 double t_f_s, double v_s_ms, double cx);
#endif

/* ---- Descent (Eqns 5-7) ------------------------------------------------- */

/* Eqn 6: V_e = (2 / D_o) sqrt(2 W / (pi C_Do rho_ave)); W in N. */
double chute_descent_velocity(double weight_n, double d_o_m, double cd0,
                              double rho_ave_kgm3);

/* Eqn 7: t_T = t_o + height / V_e. */
double chute_time_down(double t_o_s, double height_m, double v_e_ms);

/* ---- The stage kit ------------------------------------------------------ */

/* What stages share besides the equations (the canopy's finite-mass filling
 * worked out from the system, the opened canopy, events) was declared here
 * in ABI 1.0 and is in <chuteperf/stage.h> now; this header still brings it
 * in, so that 1.0 sources build unchanged.  New code includes stage.h. */
#include "chuteperf/stage.h"

#ifdef __cplusplus
}
#endif

#endif /* CHUTEPERF_PHYSICS_H */
