/* Unit tests of the opening-force methods beside Eqn 4 (M1-M4 of
 * docs/opening-methods.md): hand values, limits, continuity, and the closed
 * forms against an independent integration of the equation of motion
 * dv/dtau = -(1/A) tau^j v^2 (v in units of V_s, no gravity), whose force
 * coefficient is tau^j v^2. */
#include "check.h"

#include <chuteperf/physics.h>
#include <chuteperf/plugin.h>
#include <chuteperf/stage.h>

#include <math.h>

#include <string.h>

/* The peak of tau^j v^2 over [0, tau_end] and v at tau_end, by RK4 in s =
 * sqrt(tau) (dv/ds = -(2/A) s^(2j+1) v^2: smooth at 0 for every j, where
 * tau^j is not) on 200,000 steps; the peak is the grid's largest value. */
static void integrate(double j, double a, double tau_end, double *peak, double *v_end)
{
    const int steps = 200000;
    double h = sqrt(tau_end) / steps, v = 1.0, best = 0.0;
    for (int i = 0;; i++) {
        double s = i * h, c = pow(s, 2 * j) * v * v;
        if (c > best)
            best = c;
        if (i == steps)
            break;
#define D(x, w) (-(2.0 / a) * pow((x), 2 * j + 1) * (w) * (w))
        double k1 = D(s, v), k2 = D(s + h / 2, v + h / 2 * k1);
        double k3 = D(s + h / 2, v + h / 2 * k2), k4 = D(s + h, v + h * k3);
#undef D
        v += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    *peak = best;
    *v_end = v;
}

static void test_hand_values(void)
{
    /* From the closed forms by hand (j, A, X_1, M3's C_k with C_x = 1.7). */
    static const double cases[][4] = {
        {0.5, 0.2, 0.2718658084145045, 0.2718658084145045},
        {1.0, 0.5, 0.3247595264191645, 0.3247595264191645},
        {2.0, 0.5, 0.36688080543273627, 0.36688080543273627},
        {2.0, 3.0, 0.81, 1.0945030781300233},
        {1.0, 10.0, 0.9070294784580498, 1.2978285610459428},
        {0.5, 5.0, 0.7785467128027682, 0.7949404462175916},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        double j = cases[i][0], a = cases[i][1];
        char what[96];
        snprintf(what, sizeof what, "M2 X_1 at j = %g, A = %g", j, a);
        CHECK_REL(chute_pflanz_x(j, a), cases[i][2], 1e-13, what);
        snprintf(what, sizeof what, "M3 C_k at j = %g, A = %g, C_x = 1.7", j, a);
        CHECK_REL(chute_ludtke_ck(j, a, 1.7), cases[i][3], 1e-13, what);
    }
    /* M4 by hand: j = 2, A = 0.5, R_m = 10^-1.5 (I_F = 0.35), level flight:
     * V_f/V_s = 1 / (1 + 1/1.5) = 0.6, C_k = 0.5 x 0.4 / 0.35 */
    CHECK_REL(chute_impulse_shape_factor(pow(10.0, -1.5)), 0.35, 1e-14, "I_F midway");
    CHECK_REL(chute_pflanz_speed_ratio(2.0, 0.5), 0.6, 1e-15, "V_f / V_s");
    CHECK_REL(chute_momentum_impulse_ck(2.0, 0.5, pow(10.0, -1.5), 0.0, 1.0, 50.0, 1.7),
              0.2 / 0.35, 1e-13, "M4 C_k, level");
    /* Vertical, t_f = 1 s, V_s = 50 m/s: + g t_f / V_s in the bracket */
    CHECK_REL(chute_momentum_impulse_ck(2.0, 0.5, pow(10.0, -1.5), CHUTE_PI / 2, 1.0, 50.0, 1.7),
              0.5 * (0.4 + CHUTE_G0 / 50.0) / 0.35, 1e-13, "M4 C_k, vertical");
}

static void test_against_integration(void)
{
    static const double js[] = {0.5, 1.0, 2.0, 3.0};
    static const double as[] = {0.05, 0.3, 1.0, 4.0, 30.0};
    for (size_t p = 0; p < 4; p++)
        for (size_t q = 0; q < 5; q++) {
            double j = js[p], a = as[q], peak, v1, peak_x, vx;
            char what[96];
            integrate(j, a, 1.0, &peak, &v1);
            snprintf(what, sizeof what, "M2 X_1 = the integrated peak, j = %g, A = %g", j, a);
            CHECK_REL(chute_pflanz_x(j, a), peak, 1e-9, what);
            snprintf(what, sizeof what, "V_f / V_s = the integrated speed, j = %g, A = %g", j, a);
            CHECK_REL(chute_pflanz_speed_ratio(j, a), v1, 1e-9, what);
            /* M3: the growth goes on to C_x (C_D S)_0 at tau_x = C_x^(1/j) */
            double cx = 1.4;
            integrate(j, a, pow(cx, 1.0 / j), &peak_x, &vx);
            snprintf(what, sizeof what, "M3 C_k = the integrated peak, j = %g, A = %g", j, a);
            CHECK_REL(chute_ludtke_ck(j, a, cx), peak_x, 1e-9, what);
            /* M4: A (1 - V_f/V_s) / I_F from the integrated V_f, capped */
            double rm = 0.03, i_f = 0.2 + 0.3 * (log10(rm) + 2.0);
            double ck = a * (1.0 - v1) / i_f;
            snprintf(what, sizeof what, "M4 C_k from the integrated V_f, j = %g, A = %g", j, a);
            CHECK_REL(chute_momentum_impulse_ck(j, a, rm, 0.0, 2.0, 40.0, cx),
                      ck < cx ? ck : cx, 1e-8, what);
        }
}

static void test_limits(void)
{
    static const double js[] = {0.5, 1.0, 2.0};
    static const double as[] = {0.01, 0.2, 0.7, 2.0, 9.0, 100.0};
    for (size_t p = 0; p < 3; p++) {
        double j = js[p];
        char what[96];
        for (size_t q = 0; q < 6; q++) {
            double a = as[q];
            snprintf(what, sizeof what, "M3 with C_x = 1 is M2, j = %g, A = %g", j, a);
            CHECK_REL(chute_ludtke_ck(j, a, 1.0), chute_pflanz_x(j, a), 1e-12, what);
            snprintf(what, sizeof what, "M3 >= M2's X_1, j = %g, A = %g", j, a);
            CHECK(chute_ludtke_ck(j, a, 1.6) >= chute_pflanz_x(j, a) * (1 - 1e-15), "%s", what);
            snprintf(what, sizeof what, "M4 at most C_x, j = %g, A = %g", j, a);
            CHECK(chute_momentum_impulse_ck(j, a, 1e-4, 0.3, 1.0, 30.0, 1.4) <= 1.4, "%s", what);
        }
        /* M2 tends to C_x q (C_D S)_0 as A grows: X_1 -> 1 */
        double prev = 0.0;
        for (double a = 1.0; a <= 1e12; a *= 10.0) {
            double x = chute_pflanz_x(j, a);
            CHECK(x > prev && x < 1.0, "X_1 grows towards 1 with A (j = %g, A = %g: %.17g)", j, a,
                  x);
            prev = x;
        }
        CHECK_REL(chute_pflanz_x(j, 1e12), 1.0, 1e-11, "X_1 at A = 1e12");
        double cds = 3.0, rho = 1.1, v = 60.0, cx = 1.7;
        CHECK_REL(chute_opening_force(cds, rho, v, chute_pflanz_x(j, 1e12), cx),
                  cx * 0.5 * rho * v * v * cds, 1e-11, "M2 F_o -> C_x q (C_D S)_0");
        /* X_1 continuous where tau_m = 1: A* = (j+2) / (j (j+1)) */
        double a_star = (j + 2.0) / (j * (j + 1.0));
        double below = chute_pflanz_x(j, a_star * (1 - 1e-12));
        double above = chute_pflanz_x(j, a_star * (1 + 1e-12));
        snprintf(what, sizeof what, "X_1 continuous at tau_m = 1, j = %g", j);
        CHECK_REL(below, above, 1e-11, what);
        CHECK_REL(below, pow((j + 2.0) / (2.0 * (j + 1.0)), 2.0), 1e-11, what);
        /* M3 continuous where its peak meets tau_x */
        double cx3 = 1.5, a_x = (j + 2.0) / (j * (j + 1.0)) * pow(cx3, (j + 1.0) / j);
        snprintf(what, sizeof what, "M3 continuous where the peak reaches tau_x, j = %g", j);
        CHECK_REL(chute_ludtke_ck(j, a_x * (1 - 1e-12), cx3), chute_ludtke_ck(j, a_x * (1 + 1e-12), cx3),
                  1e-11, what);
        /* M3 tends to C_x as A grows */
        CHECK_REL(chute_ludtke_ck(j, 1e12, cx3), cx3, 1e-11, "M3 -> C_x at infinite mass");
        /* M4 capped at C_x exactly where the estimate exceeds it */
        CHECK(chute_momentum_impulse_ck(j, 1e9, 1e-5, 0.0, 1.0, 30.0, 1.05) == 1.05,
              "M4 capped at C_x (j = %g)", j);
    }
    /* I_F at and past its ends, continuous between */
    CHECK(chute_impulse_shape_factor(0.1) == 0.5 && chute_impulse_shape_factor(7.0) == 0.5,
          "I_F = 0.5 from R_m = 0.1");
    CHECK(chute_impulse_shape_factor(0.01) == 0.2 && chute_impulse_shape_factor(1e-6) == 0.2,
          "I_F = 0.2 to R_m = 0.01");
    CHECK_REL(chute_impulse_shape_factor(0.1 * (1 - 1e-12)), 0.5, 1e-11, "I_F continuous at 0.1");
    CHECK_REL(chute_impulse_shape_factor(0.01 * (1 + 1e-12)), 0.2, 1e-11, "I_F continuous at 0.01");
    /* each bound exactly where it is: just past 0.1 it stays 0.5, just
     * inside 0.01 it is already the log law (docs/opening-methods.md, M4) */
    CHECK(chute_impulse_shape_factor(0.12) == 0.5 && chute_impulse_shape_factor(0.149) == 0.5,
          "I_F is 0.5 from 0.1 on");
    CHECK_REL(chute_impulse_shape_factor(0.012), 0.2 + 0.3 * (log10(0.012) + 2.0), 1e-14,
              "I_F between the bounds follows log10 R_m");
    CHECK(chute_impulse_shape_factor(0.0149) > 0.2, "I_F above 0.2 past 0.01");
    /* Regime indicators: R_m t* = 2 / A */
    double rho = 1.0, cds = 4.0, m = 100.0, v = 50.0, tf = 2.0;
    double rm = chute_mass_ratio(rho, cds, m), a = chute_ballistic_parameter(m, rho, cds, v, tf);
    CHECK_REL(rm, 0.08, 1e-15, "R_m = rho (C_D S)^1.5 / m");
    CHECK_REL(rm * v * tf / sqrt(cds), 2.0 / a, 1e-14, "R_m t* = 2 / A");
    CHECK_REL(chute_froude_number(v, cds), v * v / (CHUTE_G0 * 2.0), 1e-15, "Froude number");
    /* Out of domain: NaN, never a number */
    CHECK(isnan(chute_ludtke_ck(2.0, 1.0, 0.9)), "M3 with C_x < 1 is NaN");
    CHECK(isnan(chute_ludtke_ck(0.0, 1.0, 1.2)) && isnan(chute_ludtke_ck(2.0, 0.0, 1.2)),
          "M3 with j or A zero is NaN");
    CHECK(isnan(chute_momentum_impulse_ck(2.0, 1.0, 0.0, 0.0, 1.0, 30.0, 1.2)), "M4 with R_m 0");
    CHECK(isnan(chute_momentum_impulse_ck(2.0, 1.0, 0.1, 2.0, 1.0, 30.0, 1.2)),
          "M4 with a path angle past the vertical");
    CHECK(isnan(chute_mass_ratio(1.0, -1.0, 1.0)) && isnan(chute_froude_number(0.0, 1.0)),
          "indicators of impossible inputs are NaN");
}

/* The stage kit's refusals by the canopy type's law, whatever legacy type a
 * 1.1 stage would see: ringslot named as the report does, another type
 * without a law not called a ringslot. */
static void fill_law_refusals(void)
{
    chute_canopy_constants k = {.hdr = {CHUTE_ABI_MAJOR, CHUTE_ABI_MINOR, sizeof k},
                                .id = "ringslot", .fill_law = CHUTE_FILL_NONE,
                                .fill_constant = {NAN, "none"}};
    chute_system sys = {.hdr = {CHUTE_ABI_MAJOR, CHUTE_ABI_MINOR, sizeof sys},
                        .load_mass_kg = 100, .k_factor = 1.2,
                        .canopy_type = CHUTE_CANOPY_RINGSLOT, .canopy = &k};
    const char *why = chute_finite_mass_refusal(&sys);
    CHECK(why && strstr(why, "for a ringslot canopy"), "ringslot: %s", why ? why : "none");
    k.id = "guide_surface";
    why = chute_finite_mass_refusal(&sys);
    CHECK(why && !strstr(why, "ringslot") && strstr(why, "has no finite-mass filling law"),
          "another type without a law: %s", why ? why : "none");
    k.fill_law = CHUTE_FILL_CONSTANT_N;
    why = chute_finite_mass_refusal(&sys);
    CHECK(why && strstr(why, "give [canopy] fill_constant"), "no n: %s", why ? why : "none");
    k.fill_constant.value = 9;
    CHECK(chute_finite_mass_refusal(&sys) == NULL, "n given: no refusal");
}

/* The stage kit's methods side by side (chute_opening_methods): each
 * against its formula computed here from the case's own numbers, the regime
 * indicators against theirs, the design load, and the refusal of a constant
 * the type does not give. */
static void methods_side_by_side(void)
{
    chute_canopy_constants k = {.hdr = {CHUTE_ABI_MAJOR, CHUTE_ABI_MINOR, sizeof k},
                                .id = "flat_circular", .fill_law = CHUTE_FILL_HAAK,
                                .filling = &chute_filling_eqn18,
                                .growth_exponent = {2.0, "test"}, .cx = {1.7, "test"},
                                .fill_constant = {8.0, "test"}};
    chute_system sys = {.hdr = {CHUTE_ABI_MAJOR, CHUTE_ABI_MINOR, sizeof sys},
                        .load_mass_kg = 226.8, .k_factor = 1.0, .nominal_diameter_m = 8.5344,
                        .cd0 = 0.75, .parachute_mass_kg = 10.0, .load_drag_area_m2 = 0.93,
                        .canopy_type = CHUTE_CANOPY_FLAT_CIRCULAR, .canopy = &k};
    chute_canopy_fill f;
    chute_canopy_fill_init(&f, &sys);
    const double rho = 1.19, v = 53.4, t_f = 0.95, haak = 12345.0;
    const double cds = 0.75 * CHUTE_PI * 8.5344 * 8.5344 / 4.0, q = 0.5 * rho * v * v;
    const double m = 226.8 + 10.0, a = 2.0 * m / (rho * cds * v * t_f);
    chute_opening_case oc;
    char err[400] = "";
    int rc = chute_opening_methods(0x1F, &f, &sys, rho, v, t_f, haak, &oc, err, sizeof err);
    CHECK(rc == CHUTE_OK, "all methods: %s", err);
    CHECK(fabs(oc.a - a) <= 1e-12 * a, "A %.15g, by hand %.15g", oc.a, a);
    CHECK(fabs(oc.r_m - rho * pow(cds, 1.5) / m) <= 1e-12 * oc.r_m, "R_m %.15g", oc.r_m);
    CHECK(fabs(oc.fill_distance_n - v * t_f / 8.5344) <= 1e-12 * oc.fill_distance_n, "n %.15g",
          oc.fill_distance_n);
    CHECK(fabs(oc.froude - v * v / (CHUTE_G0 * sqrt(cds))) <= 1e-12 * oc.froude, "Fr %.15g",
          oc.froude);
    CHECK(oc.force_n[CHUTE_OPENING_HAAK] == haak, "haak's force is the stage's, unchanged");
    CHECK(fabs(oc.force_n[CHUTE_OPENING_INFINITE_MASS] - 1.7 * q * cds) <= 1e-9 * 1.7 * q * cds,
          "M1 = C_x q (C_D S)_0");
    /* X_1 of M2 by its closed form, written out here (j = 2) */
    double tau = pow(3.0 * 2.0 * a / 4.0, 1.0 / 3.0);
    double x1 = tau <= 1.0 ? tau * tau * (4.0 / 6.0) * (4.0 / 6.0)
                           : 1.0 / ((1.0 + 1.0 / (3.0 * a)) * (1.0 + 1.0 / (3.0 * a)));
    CHECK(fabs(oc.ck[CHUTE_OPENING_PFLANZ] - 1.7 * x1) <= 1e-12, "M2 C_k %.15g, by hand %.15g",
          oc.ck[CHUTE_OPENING_PFLANZ], 1.7 * x1);
    CHECK(fabs(oc.ck[CHUTE_OPENING_LUDTKE] - chute_ludtke_ck(2.0, a, 1.7)) <= 1e-15 &&
              fabs(oc.ck[CHUTE_OPENING_MOMENTUM_IMPULSE] -
                   chute_momentum_impulse_ck(2.0, a, oc.r_m, 0.0, t_f, v, 1.7)) <= 1e-15,
          "M3, M4 as their functions give them");
    for (int i = 0; i < CHUTE_OPENING_METHOD_COUNT_; i++)
        CHECK(fabs(oc.force_n[i] - oc.ck[i] * q * cds) <= 1e-9 * oc.force_n[i],
              "%s: F_o = C_k q (C_D S)_0", chute_opening_method_ids[i]);
    int which = -1;
    double d = chute_opening_design_load(&oc, CHUTE_OPENING_METHOD_COUNT_, &which);
    CHECK(which == CHUTE_OPENING_INFINITE_MASS && d == oc.force_n[which],
          "max: infinite mass's, the largest (%d)", which);
    d = chute_opening_design_load(&oc, CHUTE_OPENING_PFLANZ, &which);
    CHECK(which == CHUTE_OPENING_PFLANZ && d == oc.force_n[CHUTE_OPENING_PFLANZ], "pflanz");
    /* Only the methods asked: the others NaN; haak needs no constant. */
    k.growth_exponent.value = NAN;
    k.growth_exponent.source = "not in the test's tables";
    rc = chute_opening_methods(1u << CHUTE_OPENING_HAAK | 1u << CHUTE_OPENING_INFINITE_MASS, &f,
                               &sys, rho, v, t_f, haak, &oc, err, sizeof err);
    CHECK(rc == CHUTE_OK && isnan(oc.force_n[CHUTE_OPENING_PFLANZ]) &&
              !isnan(oc.force_n[CHUTE_OPENING_INFINITE_MASS]),
          "haak and infinite_mass need no j");
    rc = chute_opening_methods(1u << CHUTE_OPENING_LUDTKE, &f, &sys, rho, v, t_f, haak, &oc, err,
                               sizeof err);
    CHECK(rc == CHUTE_ERR_INPUT &&
              strstr(err, "ludtke needs the growth exponent j, which canopy type "
                          "'flat_circular' does not give (not in the test's tables): give "
                          "[canopy] growth_exponent"),
          "j not given: %s", err);
    k.cx.value = NAN;
    k.cx.source = "none";
    rc = chute_opening_methods(1u << CHUTE_OPENING_INFINITE_MASS, &f, &sys, rho, v, t_f, haak,
                               &oc, err, sizeof err);
    CHECK(rc == CHUTE_ERR_INPUT && strstr(err, "give [canopy] cx"), "C_x not given: %s", err);
}

int main(void)
{
    methods_side_by_side();
    test_hand_values();
    test_against_integration();
    test_limits();
    fill_law_refusals();
    return check_summary("test_opening");
}
