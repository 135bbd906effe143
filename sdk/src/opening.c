/* Opening-force methods beside Haak's Eqn 4: the formulas are those of the
 * sources cited in <chuteperf/physics.h>, in the notation of
 * docs/opening-methods.md. */
#include "chuteperf/physics.h"

#include <math.h>

double chute_filling_time_constant_n(double n, double d_o_m, double v_s_ms)
{
    if (!(n > 0.0) || !(d_o_m > 0.0) || !(v_s_ms > 0.0) || isinf(n) || isinf(d_o_m))
        return NAN;
    return n * d_o_m / v_s_ms;
}

double chute_mass_ratio(double rho_kgm3, double cds_m2, double mass_kg)
{
    if (!(rho_kgm3 > 0.0) || !(cds_m2 > 0.0) || !(mass_kg > 0.0))
        return NAN;
    return rho_kgm3 * cds_m2 * sqrt(cds_m2) / mass_kg;
}

double chute_froude_number(double v_s_ms, double cds_m2)
{
    if (!(v_s_ms > 0.0) || !(cds_m2 > 0.0))
        return NAN;
    return v_s_ms * v_s_ms / (CHUTE_G0 * sqrt(cds_m2));
}

double chute_ludtke_ck(double j, double a, double cx)
{
    if (!(j > 0.0) || !(a > 0.0) || !(cx >= 1.0) || isinf(cx))
        return NAN;
    /* The peak of tau^j (V/V_s)^2 lies at tau_m^(j+1) = j (j+1) A / (j+2);
     * the growth stops at tau_x^(j+1) = C_x^((j+1)/j). */
    double peak = j * (j + 1.0) * a / (j + 2.0), grown = pow(cx, (j + 1.0) / j);
    if (peak <= grown) {
        double f = (j + 2.0) / (2.0 * (j + 1.0));
        return pow(peak, j / (j + 1.0)) * f * f;
    }
    double d = 1.0 + grown / ((j + 1.0) * a);
    return cx / (d * d);
}

double chute_pflanz_speed_ratio(double j, double a)
{
    if (!(j > 0.0) || !(a > 0.0))
        return NAN;
    return 1.0 / (1.0 + 1.0 / ((j + 1.0) * a));
}

double chute_impulse_shape_factor(double r_m)
{
    if (!(r_m > 0.0) || isinf(r_m))
        return NAN;
    if (r_m >= 0.1) /* mutate: '>=' -> '>' is the same program: the line below gives 0.5 at 0.1 */
        return 0.5;
    if (r_m <= 0.01) /* mutate: '<=' -> '<' is the same program: the line below gives 0.2 at 0.01 */
        return 0.2;
    /* log10 R_m from -2 to -1: 0.2 to 0.5 */
    return 0.2 + 0.3 * (log10(r_m) + 2.0);
}

double chute_momentum_impulse_ck(double j, double a, double r_m, double theta_rad,
                                 double t_f_s, double v_s_ms, double cx)
{
    double vf = chute_pflanz_speed_ratio(j, a), i_f = chute_impulse_shape_factor(r_m);
    if (isnan(vf) || isnan(i_f) || !(t_f_s > 0.0) || !(v_s_ms > 0.0) || !(cx > 0.0) ||
        !(fabs(theta_rad) <= CHUTE_PI / 2.0))
        return NAN;
    double ck = a * ((1.0 - vf) + CHUTE_G0 * t_f_s * sin(theta_rad) / v_s_ms) / i_f;
    return ck < cx ? ck : cx;
}
