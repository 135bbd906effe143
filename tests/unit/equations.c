/* Unit tests of libchuteperf's equations against hand values.
 *
 * The reference values are the "checkpoints from an independent
 * implementation of the text" in docs/method-notes.md (T-10 at 60 kt and
 * 6,500 ft; T-10 reserve, Eqn 18), in the report's units, computed with
 * 1 kt = 1.689 ft/s as the report rounds it.  They are converted to SI here
 * with exact factors; each function gets the checkpoint's own inputs. */
#include "check.h"

#include <chuteperf/physics.h>
#include <chuteperf/plugin.h>
#include <gsl/gsl_errno.h>


/* Brent's method on the same equations, for the comparison with Newton's. */
static double brent_filling(double t, void *p)
{
    return chute_filling_residual(p, t);
}

struct eqn1_brent {
    double len, v0, j;
};

static double eqn1_minus(double t, void *p)
{
    const struct eqn1_brent *e = p;
    return chute_eqn1_distance(e->v0, e->j, 9.80665, t) - e->len;
}

#define FT 0.3048
#define LBF 4.4482216152605
#define SLUG_FT3 515.378818 /* kg/m^3 per slug/ft^3 */
#define G_FT 32.174

static double slug_from_lbf(double w)
{
    return w / G_FT * 14.5939029; /* slug -> kg */
}

static void test_atmosphere(void)
{
    /* method-notes.md, "Constants and atmosphere": slug/ft^3 */
    static const double alt_ft[] = {0, 5000, 6500, 10000, 11500, 18500, 20000};
    static const double rho[] = {0.0023769, 0.0020482, 0.0019567, 0.0017555,
                                 0.0016744, 0.0013329, 0.0012673};
    for (size_t i = 0; i < sizeof rho / sizeof rho[0]; i++) {
        char what[64];
        snprintf(what, sizeof what, "density at %.0f ft", alt_ft[i]);
        /* the notes print 5 significant figures */
        CHECK_REL(chute_density_ussa1976(alt_ft[i] * FT) / SLUG_FT3, rho[i], 5e-5, what);
    }
    /* 1976 standard, above the troposphere: 1.2250 at 0; 0.088035 at 20 km
     * geopotential (published table value for 20 063 m geometric) */
    CHECK_REL(chute_density_ussa1976(0.0), 1.2250, 1e-4, "sea-level density");
    CHECK_REL(chute_density_ussa1976(20063.1), 0.088035, 5e-4, "density at 20 km");
    CHECK(isnan(chute_density_ussa1976(90000.0)), "density above the model is NaN");
    CHECK(isnan(chute_density_ussa1976(NAN)), "density of NaN is NaN");

    /* Each layer's base and top up to the ceiling, against the published
     * USSA 1976 densities (kg/m^3, 5 significant figures): at the layer
     * bases, given in geopotential altitude H (geometric z = r0 H / (r0 -
     * H), r0 = 6,356,766 m), and inside the layers at round geometric
     * altitudes; 86 km geometric is the model's ceiling (H = 84,852 m). */
    static const struct {
        double h_geopotential, z_geometric, rho;
    } table[] = {{0, -1, 1.2250},        {11000, -1, 0.36392},   {20000, -1, 0.088035},
                 {32000, -1, 0.013225},  {47000, -1, 0.0014275}, {51000, -1, 8.6160e-4},
                 {71000, -1, 6.4211e-5}, {84852, -1, 6.9578e-6}, {-1, 5000, 0.73643},
                 {-1, 10000, 0.41351},   {-1, 15000, 0.19476},   {-1, 25000, 0.040084},
                 {-1, 30000, 0.018410},  {-1, 40000, 0.0039957}, {-1, 50000, 0.0010269},
                 {-1, 60000, 3.0968e-4}, {-1, 70000, 8.2829e-5}, {-1, 86000, 6.958e-6}};
    const double r0 = 6356766.0;
    for (size_t i = 0; i < sizeof table / sizeof table[0]; i++) {
        double h = table[i].h_geopotential;
        double z = h >= 0 ? r0 * h / (r0 - h) : table[i].z_geometric;
        char what[96];
        snprintf(what, sizeof what, "USSA 1976 density at %.1f m geometric", z);
        CHECK_REL(chute_density_ussa1976(z), table[i].rho, 5e-5, what);
        if (h > 0 && h < 84852) {
            /* No jump at a layer base: the layers below and above meet. */
            double below = chute_density_ussa1976(z * (1 - 1e-12));
            double above = chute_density_ussa1976(z * (1 + 1e-12));
            snprintf(what, sizeof what, "density continuous at H = %.0f m", h);
            CHECK_REL(above, below, 1e-9, what);
        }
    }
    CHECK(!isnan(chute_density_ussa1976(CHUTE_ATMOSPHERE_MAX_M)), "density at the ceiling");
    CHECK(isnan(chute_density_ussa1976(nextafter(CHUTE_ATMOSPHERE_MAX_M, INFINITY))),
          "density just above the ceiling is NaN");
    CHECK(!isnan(chute_density_ussa1976(CHUTE_ATMOSPHERE_MIN_M)), "density at the floor");
    CHECK(isnan(chute_density_ussa1976(nextafter(CHUTE_ATMOSPHERE_MIN_M, -INFINITY))),
          "density just below the floor is NaN");
}

static void test_ballistics(void)
{
    double rho = 0.00195673 * SLUG_FT3;
    double m = slug_from_lbf(264.13);
    double j = chute_ballistic_j(rho, 6.0 * FT * FT, m);
    CHECK_REL(j * FT, 0.000715055, 1e-5, "J_1 (load + parachute), 1/ft");

    /* Eqn 2 by hand: 100 / (0.01 * 100 * 2 + 1) = 33.33 */
    CHECK_REL(chute_decelerated_speed(100.0, 0.01, 2.0), 100.0 / 3.0, 1e-15, "Eqn 2");
    /* A body of infinite mass keeps its speed and flies V t. */
    CHECK_REL(chute_drag_distance(50.0, 0.0, 3.0), 150.0, 1e-15, "distance at J = 0");
    /* ln(1 + 0.01*100*2)/0.01 = 100 ln 3 */
    CHECK_REL(chute_drag_distance(100.0, 0.01, 2.0), 100.0 * log(3.0), 1e-14,
              "distance ln(1+JVt)/J");
    /* The drag lag V t - ln(1 + J V t)/J, on both sides of the switch to its
     * series near u = J V t = 1e-3, against the same difference in long
     * double. */
    for (double u = 0.5e-3; u < 2e-3; u *= 1.1) {
        long double vt = 10.0L, jl = (long double)u / vt;
        double want = (double)(vt - log1pl((long double)u) / jl);
        char what[64];
        snprintf(what, sizeof what, "Eqn 1 drag lag at u = %.3g", u);
        CHECK_REL(chute_eqn1_distance(10.0, u / 10.0, 0.0, 1.0), want, 1e-9, what);
    }
    /* Vertical part alone: J = 0 keeps pace with the aircraft. */
    CHECK_REL(chute_eqn1_distance(50.0, 0.0, 9.8, 2.0), 0.5 * 9.8 * 4.0, 1e-15,
              "Eqn 1 at J = 0 is the free fall");

    chute_workspace *ws = chute_workspace_new();
    char err[256];
    double t = 0;
    int rc = chute_eqn1_time(ws, 58.0 * FT, 60 * 1.689 * FT, j, G_FT * FT, &t, err, sizeof err);
    CHECK(rc == CHUTE_OK, "Eqn 1a solved: %s", err);
    CHECK_REL(t, 1.87852, 2e-6, "t_Dt (Eqn 1a, T-10 60 kt 6500 ft)");
    CHECK_REL(chute_decelerated_speed(60 * 1.689 * FT, j, t) / FT, 89.198, 2e-5,
              "V_s (Eqn 2a)");
    rc = chute_eqn1_time(ws, -1.0, 10.0, j, 9.8, &t, err, sizeof err);
    CHECK(rc == CHUTE_ERR_INPUT, "Eqn 1 refuses a negative length");
    chute_workspace_free(ws);
}

static void test_filling(void)
{
    chute_workspace *ws = chute_workspace_new();
    char err[256] = "";
    double t_f = 0;
    /* T-10, Eqn 3 */
    double rho = 0.00195673 * SLUG_FT3;
    double cds_max = 0.7 * CHUTE_PI * 35.0 * 35.0 / 4.0;
    CHECK_REL(cds_max, 673.479, 1e-6, "(C_D S)_max of the T-10, ft^2");
    int rc = chute_filling_time(ws, &chute_filling_eqn3, slug_from_lbf(264.13), rho, 35.0 * FT,
                                cds_max * FT * FT, 6.0 * FT * FT, 89.198 * FT, &t_f, err,
                                sizeof err);
    CHECK(rc == CHUTE_OK, "Eqn 3 solved: %s", err);
    CHECK_REL(t_f, 2.46866, 2e-5, "t_f (Eqn 3, T-10 60 kt 6500 ft)");

    /* T-10 reserve, Eqn 18: W_total = 250 + 8.06 lb, D_o = 24 ft, C_Do 0.75 */
    double cds18 = 0.75 * CHUTE_PI * 24.0 * 24.0 / 4.0;
    rc = chute_filling_time(ws, &chute_filling_eqn18, slug_from_lbf(258.06), rho, 24.0 * FT,
                            cds18 * FT * FT, 6.0 * FT * FT, 94.5425 * FT, &t_f, err, sizeof err);
    CHECK(rc == CHUTE_OK, "Eqn 18 solved: %s", err);
    CHECK_REL(t_f, 1.51393, 2e-5, "t_f (Eqn 18, T-10 reserve 60 kt 6500 ft)");

    /* The residual rises strictly with t_f (method notes: unique root). */
    chute_filling_case c;
    chute_filling_prepare(ws, &chute_filling_eqn3, slug_from_lbf(264.13), rho, 35.0 * FT,
                          cds_max * FT * FT, 6.0 * FT * FT, 89.198 * FT, &c);
    double prev = chute_filling_residual(&c, 0.0);
    CHECK_REL(prev, -35.0 * FT, 1e-15, "residual at t_f = 0 is -D_o");
    int rising = 1;
    for (double tf = 0.05; tf < 100.0; tf *= 1.3) {
        double r = chute_filling_residual(&c, tf);
        rising &= r > prev;
        prev = r;
    }
    CHECK(rising, "Eqn 3 residual rises with t_f");

    /* The solve's tolerance: t_f is the root to 1e-12 relative, so the
     * residual there is zero to the same order (a looser tolerance, such as
     * 1e-3 s, leaves a residual of 1e-4 m and more), at both equations and
     * over speeds and canopies. */
    static const chute_filling_model *const models[] = {&chute_filling_eqn3,
                                                        &chute_filling_eqn18};
    for (int m = 0; m < 2; m++)
        for (double d = 5.0; d <= 100.0; d *= 2.0)
            for (double v = 15.0; v <= 150.0; v *= 1.7) {
                double cds = 0.7 * CHUTE_PI * d * d / 4.0, w = 0.02 * d * d * d;
                rc = chute_filling_time(ws, models[m], w, 1.1, d, cds, 0.5, v, &t_f, err,
                                        sizeof err);
                if (rc != CHUTE_OK)
                    continue;
                chute_filling_prepare(ws, models[m], w, 1.1, d, cds, 0.5, v, &c);
                double slope = (chute_filling_residual(&c, t_f * (1 + 1e-6)) -
                                chute_filling_residual(&c, t_f * (1 - 1e-6))) /
                               (2e-6 * t_f);
                CHECK(fabs(chute_filling_residual(&c, t_f)) <= 1e-10 * slope * t_f + 1e-12 * d,
                      "%s at D_o %g m, V_s %g m/s: residual %g m at t_f %.15g s",
                      models[m]->equation, d, v, chute_filling_residual(&c, t_f), t_f);
            }

    /* The safeguarded Newton iteration that solves Eqns 3/18 and Eqn 1
     * (chute_solve_newton, DESIGN's exception to "numerics from GSL") gives
     * GSL's Brent roots (chute_solve_bracketed) to the solvers' tolerance,
     * over masses, densities, canopies and speeds, and for Eqn 1 over
     * lengths, speeds and ballistic coefficients; the cache of the altitude
     * terms does not change a root (the same case solved after another). */
    double worst = 0.0;
    int compared = 0;
    for (int m = 0; m < 2; m++)
        for (double d = 3.0; d <= 120.0; d *= 1.9)
            for (double dens = 0.3; dens <= 1.3; dens += 0.25)
                for (double v = 12.0; v <= 200.0; v *= 1.45) {
                    double cds = 0.7 * CHUTE_PI * d * d / 4.0, w = 0.03 * d * d * d + 50.0;
                    double newton, brent;
                    if (chute_filling_time(ws, models[m], w, dens, d, cds, 0.5, v, &newton, err,
                                           sizeof err) != CHUTE_OK)
                        continue;
                    chute_filling_prepare(ws, models[m], w, dens, d, cds, 0.5, v, &c);
                    double hi = 1.0;
                    while (chute_filling_residual(&c, hi) <= 0.0)
                        hi *= 2.0;
                    CHECK(chute_solve_bracketed(ws, brent_filling, &c, 0.0, hi, 1e-13, 1e-13,
                                                400, &brent, err, sizeof err) == CHUTE_OK,
                          "Brent solves %s at D_o %g", models[m]->equation, d);
                    /* each within abs 1e-12 + rel 1e-12 of the root: within twice that
                     * of each other */
                    double rel = fabs(newton - brent) / (2e-12 + 2e-12 * brent);
                    worst = rel > worst ? rel : worst;
                    compared++;
                    /* solved again after another case: the cache gives the same root */
                    double again, other;
                    chute_filling_time(ws, models[m], w, dens * 0.9, d, cds, 0.5, v, &other, err,
                                       sizeof err);
                    chute_filling_time(ws, models[m], w, dens, d, cds, 0.5, v, &again, err,
                                       sizeof err);
                    CHECK(again == newton, "%s: the same root after another case (%.17g, %.17g)",
                          models[m]->equation, again, newton);
                }
    CHECK(compared > 300 && worst <= 1.0,
          "Newton's t_f is Brent's to within the two solvers' tolerances (%.3g of them) over %d "
          "cases", worst, compared);
    worst = 0.0;
    compared = 0;
    for (double len = 1.0; len <= 200.0; len *= 1.7)
        for (double v0 = 0.0; v0 <= 150.0; v0 += 12.5)
            for (double jj = 0.0; jj <= 0.5; jj += 0.05) {
                double newton, brent;
                if (chute_eqn1_time(ws, len, v0, jj, 9.80665, &newton, err, sizeof err) != CHUTE_OK)
                    continue;
                struct eqn1_brent e = {len, v0, jj};
                double hi = sqrt(2.0 * len / 9.80665);
                while (eqn1_minus(hi, &e) < 0.0)
                    hi *= 2.0;
                CHECK(chute_solve_bracketed(ws, eqn1_minus, &e, 0.0, hi, 1e-13, 1e-13, 400,
                                            &brent, err, sizeof err) == CHUTE_OK,
                      "Brent solves Eqn 1");
                double rel = fabs(newton - brent) / (2e-12 + 2e-12 * brent);
                worst = rel > worst ? rel : worst;
                compared++;
            }
    CHECK(compared > 500 && worst <= 1.0,
          "Newton's Eqn 1 time is Brent's to within the two solvers' tolerances (%.3g of them) "
          "over %d cases", worst, compared);

    /* No root: a 1 kg load under a 60 m canopy can never fill it as modelled
     * (the right side tends to a limit below D_o). */
    rc = chute_filling_time(ws, &chute_filling_eqn3, 1.0, 1.2, 60.0, 1500.0, 0.1, 100.0, &t_f,
                            err, sizeof err);
    CHECK(rc == CHUTE_ERR_PHYSICS, "Eqn 3 with no root is a physics error (rc %d)", rc);
    CHECK_CONTAINS(err, "no root", "no-root message");
    rc = chute_filling_time(ws, &chute_filling_eqn3, 100.0, 1.2, 10.0, 50.0, 0.5, -3.0, &t_f,
                            err, sizeof err);
    CHECK(rc == CHUTE_ERR_INPUT, "Eqn 3 refuses a negative V_s");
    chute_workspace_free(ws);
}

static void test_opening_force(void)
{
    double a = chute_ballistic_parameter(264.13 / G_FT, 0.00195673, 673.479, 89.198, 2.46866);
    CHECK_REL(a, 0.0565812, 1e-5, "ballistic parameter A");
    double x = chute_pflanz_x(2.0, 0.0565812);
    CHECK_REL(x, 0.085834, 1e-5, "Pflanz x, n = 2");
    /* By hand at tau = 1 (A = (n+2)/(n(n+1)) = 2/3): both branches give 4/9. */
    CHECK_REL(chute_pflanz_x(2.0, 2.0 / 3.0), 4.0 / 9.0, 1e-12, "Pflanz x at tau = 1");
    CHECK_REL(chute_pflanz_x(2.0, 2.0 / 3.0 * 1.0000001), 4.0 / 9.0, 1e-6,
              "Pflanz x just past tau = 1");
    /* Large A (infinite-mass limit): x -> 1 */
    CHECK_REL(chute_pflanz_x(2.0, 1e9), 1.0, 1e-8, "Pflanz x at infinite mass");
    CHECK(isnan(chute_pflanz_x(2.0, -1.0)), "Pflanz x of a negative A is NaN");
    /* Eqn 4 in the report's units (lbf) with the checkpoint's x and K = 1.3 */
    double f = chute_opening_force(673.479, 0.00195673, 89.198, 0.085834, 1.3);
    CHECK_REL(f, 584.975, 1e-5, "F_o (Eqn 4), lbf");
}

static void test_descent(void)
{
    double v = chute_descent_velocity(264.13 * LBF, 35.0 * FT, 0.7, 0.00200245 * SLUG_FT3);
    CHECK_REL(v / FT, 19.7916, 1e-5, "V_e (Eqn 6)");
    CHECK_REL(chute_time_down(1.87852 + 2.46866, 1500.0 * FT, 19.7916 * FT), 80.1369, 1e-5,
              "t_T (Eqn 7)");
}

/* The T-10 reserve checkpoint of docs/method-notes.md (60 kt, 6,500 ft,
 * C = 0.07, pilot chute drag not in J_c), in the report's units: every
 * function here is unit-consistent. */
static void test_line_deployment(void)
{
    double rho = 0.00195673, v0 = 60 * 1.689;
    double t_fp = chute_pilot_filling_time(3.0, v0, 0.07);
    CHECK_REL(t_fp, 0.0596934, 1e-5, "t_fp (Eqn 8)");
    CHECK(isnan(chute_pilot_filling_time(3.0, v0, 0.5)), "Eqn 8 without a positive value is NaN");
    double j1 = chute_ballistic_j(rho, 6.0, 258.06 / G_FT);
    double v_d = chute_decelerated_speed(v0, j1, t_fp);
    CHECK_REL(v_d, 100.893, 1e-5, "V_d (Eqn 2)");
    double j_b = chute_ballistic_j(rho, 6.0, 250.0 / G_FT);
    double j_c = chute_ballistic_j(rho, 2.2, 8.06 / G_FT);
    CHECK_REL(j_b, 0.000755469, 1e-5, "J_b, 1/ft");
    CHECK_REL(j_c, 0.00859198, 1e-5, "J_c, 1/ft");
    chute_workspace *ws = chute_workspace_new();
    char err[256] = "";
    double t2 = 0;
    int rc = chute_eqn9_time(ws, 20.0, v_d, j_b, v_d, j_c, &t2, err, sizeof err);
    CHECK(rc == CHUTE_OK, "Eqn 9 solved: %s", err);
    CHECK_REL(t2, 0.881299, 1e-5, "t_2 (Eqn 9)");
    double v_i2 = chute_decelerated_speed(v_d, j_b, t2);
    double v_ii2 = chute_decelerated_speed(v_d, j_c, t2);
    CHECK_REL(v_i2, 94.5425, 1e-5, "V_I,2 = V_s (Eqn 10)");
    CHECK_REL(v_ii2, 57.1966, 1e-5, "V_II,2 (Eqn 11 with t_2)");
    double p = chute_snatch_tractive_force(8.06 / G_FT, v_i2 - v_ii2, 24 * 550.0, 20.0 * 0.35);
    double f_c = chute_snatch_canopy_drag(rho, 2.2, v_ii2, v_i2);
    CHECK_REL(p, 811.701, 1e-5, "P (Eqn 16), lbf");
    CHECK_REL(f_c, 13.1401, 1e-5, "F_c (Eqn 15), lbf");
    /* The pack decelerating no faster than the load: the lines never stretch. */
    rc = chute_eqn9_time(ws, 20.0, v_d, j_c, v_d, j_b, &t2, err, sizeof err);
    CHECK(rc == CHUTE_ERR_PHYSICS, "Eqn 9 with J_c <= J_b is a physics error");
    CHECK_CONTAINS(err, "the lines never stretch", "Eqn 9 no-root message");
    /* Against a body at constant speed (J_b = 0, V_o = 100, J_c = 0.01): the
     * root satisfies 100 t - ln(1 + t) / 0.01 = 20. */
    rc = chute_eqn9_time(ws, 20.0, 100.0, 0.0, 100.0, 0.01, &t2, err, sizeof err);
    CHECK(rc == CHUTE_OK, "Eqn 9 against the aircraft: %s", err);
    CHECK_REL(100.0 * t2 - log1p(t2) / 0.01, 20.0, 1e-9, "Eqn 9 root against the aircraft");
    chute_workspace_free(ws);
}

static void test_infinite_mass(void)
{
    /* 15 ft ringslot extraction chute, 60 kt, 6,500 ft (method notes) */
    double rho = 0.00195673 * SLUG_FT3, v = 60 * 1.689 * FT;
    CHECK_REL(chute_filling_time_infinite_mass(15.0 * FT, rho, v), 1.54703, 1e-4,
              "t_f = 8 D_o (rho/rho_0) / V_s^0.9");
    double cds = 0.55 * CHUTE_PI * 15.0 * 15.0 / 4.0 * FT * FT;
    CHECK_REL(chute_opening_force(cds, rho, v, 1.05, 1.0) / LBF, 1025.38, 1e-5,
              "F_o (x K = 1.05), lbf");
    /* V_T by hand: sqrt(2 x 1000 N / (1.0 kg/m^3 x 2 m^2)) = sqrt(1000) */
    CHECK_REL(chute_terminal_velocity(1000.0, 1.0, 2.0), sqrt(1000.0), 1e-15, "V_T");
    double x[] = {0.0, 0.5, 1.0}, y[] = {0.0, 0.1, 1.0}, out = 0;
    char err[128];
    CHECK(chute_interpolate(x, y, 3, 0.75, &out, err, sizeof err) == CHUTE_OK, "interpolate");
    CHECK_REL(out, 0.55, 1e-15, "interpolated value");
    CHECK(chute_interpolate(x, y, 3, 1.5, &out, err, sizeof err) == CHUTE_ERR_INPUT,
          "no extrapolation");
    CHECK(strcmp(err, "1.5 is outside the table's range [0, 1]") == 0, "message: '%s'", err);
    /* A table of one point, and a step (two points at one x): never 0/0. */
    double x1[] = {2.0, 9.0}, y1[] = {7.0, NAN}; /* past the end: never read */
    out = 0;
    CHECK(chute_interpolate(x1, y1, 1, 2.0, &out, err, sizeof err) == CHUTE_OK && out == 7.0,
          "a one-point table gives its value: %g", out);
    double xs[] = {0.0, 1.0, 1.0, 2.0}, ys[] = {0.0, 1.0, 3.0, 4.0};
    CHECK(chute_interpolate(xs, ys, 4, 1.0, &out, err, sizeof err) == CHUTE_OK && out == 1.0,
          "at a step, the value before it: %g", out);
    CHECK(chute_interpolate(xs, ys, 4, 1.5, &out, err, sizeof err) == CHUTE_OK && out == 3.5,
          "after a step, the line after it: %g", out);
    double xf[] = {1.0, 1.0, 2.0}, yf[] = {5.0, 6.0, 8.0};
    CHECK(chute_interpolate(xf, yf, 3, 1.0, &out, err, sizeof err) == CHUTE_OK && out == 5.0,
          "a table that starts with a step, at it: %g", out);
}

static double cubic(double x, void *p)
{
    (void)p;
    return x * x * x - 2.0;
}

static double minus_two(double x, void *p)
{
    (void)p;
    return x - 2.0;
}

static int evaluations;

static double counted_cubic(double x, void *p)
{
    (void)p;
    evaluations++;
    return x * x * x - 2.0;
}

static void test_solver(void)
{
    chute_workspace *ws = chute_workspace_new();
    char err[256] = "";
    double r = 0;
    int rc = chute_solve_bracketed(ws, cubic, NULL, 0.0, 2.0, 1e-14, 1e-14, 100, &r, err,
                                   sizeof err);
    CHECK(rc == CHUTE_OK, "cube root of 2 solved: %s", err);
    CHECK_REL(r, cbrt(2.0), 1e-13, "cube root of 2");
    rc = chute_solve_bracketed(ws, cubic, NULL, 2.0, 3.0, 1e-14, 1e-14, 100, &r, err, sizeof err);
    CHECK(rc == CHUTE_ERR_PHYSICS, "a bracket without a sign change is refused");
    rc = chute_solve_bracketed(ws, cubic, NULL, 0.0, 2.0, 1e-300, 0.0, 2, &r, err, sizeof err);
    CHECK(rc == CHUTE_ERR_NUMERIC, "two iterations do not converge");
    CHECK_CONTAINS(err, "did not converge", "non-convergence message");
    /* Gauss-Legendre: integral of x^5 on [0, 1] is exact with 24 points */
    double sum = 0;
    for (size_t i = 0; i < CHUTE_GL_POINTS; i++) {
        double x, w;
        chute_gauss_legendre_point(ws, 0.0, 1.0, i, &x, &w);
        sum += w * pow(x, 5);
    }
    CHECK_REL(sum, 1.0 / 6.0, 1e-14, "24-point Gauss-Legendre of x^5");

    /* A root at either end of the bracket is that end, exactly. */
    rc = chute_solve_bracketed(ws, minus_two, NULL, 2.0, 3.0, 1e-14, 1e-14, 100, &r, err,
                               sizeof err);
    CHECK(rc == CHUTE_OK && r == 2.0, "a root at the lower end: %.17g", r);
    rc = chute_solve_bracketed(ws, minus_two, NULL, 1.0, 2.0, 1e-14, 1e-14, 100, &r, err,
                               sizeof err);
    CHECK(rc == CHUTE_OK && r == 2.0, "a root at the upper end: %.17g", r);

    /* The iteration limit is the number of solver iterations, exactly:
     * each iterate evaluates f once (GSL's Brent skips the evaluation only
     * once the bracket has converged), besides the 2 of the wrapper and the
     * 2 of GSL's set-up.  So a solve that does not converge within a limit
     * of n has evaluated f exactly n + 4 times: one iteration more than the
     * limit shows as n + 5. */
    for (int limit = 1; limit <= 7; limit++) {
        evaluations = 0;
        rc = chute_solve_bracketed(ws, counted_cubic, NULL, 0.0, 2.0, 1e-10, 0.0, limit, &r,
                                   err, sizeof err);
        CHECK(rc == CHUTE_ERR_NUMERIC && evaluations == limit + 4,
              "a limit of %d iterations: status %d after %d evaluations", limit, rc,
              evaluations);
    }
    rc = chute_solve_bracketed(ws, counted_cubic, NULL, 0.0, 2.0, 1e-10, 0.0, 8, &r, err,
                               sizeof err);
    CHECK(rc == CHUTE_OK && fabs(r - cbrt(2.0)) < 1e-10, "8 iterations converge: %s", err);
    chute_workspace_free(ws);
}

/* Eqn 9 at J_c = J_b: the lines never stretch (refused); a pack that
 * decelerates faster stretches them. */
static void test_eqn9_edges(void)
{
    chute_workspace *ws = chute_workspace_new();
    char err[256] = "";
    double t = 0;
    int rc = chute_eqn9_time(ws, 15.0, 30.0, 1e-3, 30.0, 1e-3, &t, err, sizeof err);
    CHECK(rc == CHUTE_ERR_PHYSICS, "J_c = J_b refused (status %d)", rc);
    CHECK_CONTAINS(err, "the pack decelerates no faster than the load", "J_c = J_b message");
    rc = chute_eqn9_time(ws, 15.0, 30.0, 1e-3, 30.0, 2e-3, &t, err, sizeof err);
    CHECK(rc == CHUTE_OK && t > 0, "J_c = 2 J_b stretches the lines: %s", err);
    /* The root satisfies Eqn 9 to the solver's tolerance. */
    double sep = chute_drag_distance(30.0, 1e-3, t) - chute_drag_distance(30.0, 2e-3, t);
    CHECK_REL(sep, 15.0, 1e-10, "Eqn 9's separation at its root");
    rc = chute_eqn9_time(ws, 15.0, 30.0, 2e-3, 30.0, 1e-3, &t, err, sizeof err);
    CHECK(rc == CHUTE_ERR_PHYSICS, "J_c < J_b refused");
    chute_workspace_free(ws);
}

/* Eqn 1's bracket always holds the root: with no drag (J = 0, allowed by a
 * drag area of 0) the distance is g t^2 / 2 exactly and sqrt(2 L / g) can
 * fall an ulp short of the root; every length from 1 cm to 1 km, densely,
 * with and without drag, at several speeds, must solve, to the free-fall
 * time where J = 0. */
static void test_eqn1_dense(void)
{
    chute_workspace *ws = chute_workspace_new();
    char err[256];
    int failed = 0, checked = 0;
    const double speeds[] = {0.0, 0.1, 30.87, 77.2};
    const double js[] = {0.0, 1e-6, 7.15e-4 / FT};
    for (int i = 0; i <= 20000 && failed < 5; i++) {
        double length = 0.01 * pow(1e5, i / 20000.0);
        for (size_t v = 0; v < sizeof speeds / sizeof speeds[0]; v++)
            for (size_t k = 0; k < sizeof js / sizeof js[0]; k++) {
                double t = 0;
                int rc = chute_eqn1_time(ws, length, speeds[v], js[k], CHUTE_G0, &t, err,
                                         sizeof err);
                checked++;
                if (rc != CHUTE_OK || !(t > 0)) {
                    failed++;
                    CHECK(0, "Eqn 1 at L = %.17g m, V_o = %g m/s, J = %g 1/m: %s", length,
                          speeds[v], js[k], err);
                } else if (js[k] == 0.0 && fabs(t - sqrt(2 * length / CHUTE_G0)) >
                                               1e-9 * sqrt(2 * length / CHUTE_G0)) {
                    failed++;
                    CHECK(0, "Eqn 1 without drag at L = %.17g m: t = %.17g s", length, t);
                }
            }
    }
    /* The lengths the T-7A's report gives, in feet, with no drag area. */
    const double ft[] = {12, 15.5, 16, 33};
    for (size_t i = 0; i < sizeof ft / sizeof ft[0]; i++)
        for (int v = 40; v <= 400; v += 10) {
            double t;
            int rc = chute_eqn1_time(ws, ft[i] * FT, v * 1852.0 / 3600.0, 0.0, CHUTE_G0, &t, err,
                                     sizeof err);
            CHECK(rc == CHUTE_OK, "Eqn 1 at L_1 = %g ft, %d kt, no drag: %s", ft[i], v, err);
            checked++;
        }
    CHECK(failed == 0, "Eqn 1: %d of %d lengths failed", failed, checked);
    chute_workspace_free(ws);
}

static void custom_handler(const char *reason, const char *file, int line, int gsl_errno)
{
    (void)reason;
    (void)file;
    (void)line;
    (void)gsl_errno;
}

/* GSL's error handler is the application's, set once (chute_numerics_init):
 * creating a workspace (every stage's create) leaves it as it is. */
static void test_gsl_handler(void)
{
    gsl_error_handler_t *before = gsl_set_error_handler(custom_handler);
    chute_workspace *ws = chute_workspace_new();
    gsl_error_handler_t *now = gsl_set_error_handler(before);
    CHECK(now == custom_handler, "chute_workspace_new changed GSL's error handler");
    chute_workspace_free(ws);
    gsl_set_error_handler(custom_handler);
    chute_numerics_init();
    gsl_error_handler_t *installed = gsl_set_error_handler_off();
    gsl_error_handler_t *off = gsl_set_error_handler_off();
    CHECK(installed == off && installed != custom_handler,
          "chute_numerics_init installs GSL's handler that does nothing");
}

int main(void)
{
    test_gsl_handler();
    chute_numerics_init(); /* the application sets GSL's handler, once */
    test_eqn1_dense();
    test_atmosphere();
    test_ballistics();
    test_filling();
    test_opening_force();
    test_descent();
    test_line_deployment();
    test_infinite_mass();
    test_solver();
    test_eqn9_edges();
    return check_summary("test_equations");
}
