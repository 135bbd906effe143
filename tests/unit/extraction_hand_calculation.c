/* The extraction chutes' t_Dt and F_s, which no reading of the report's text
 * reproduces in its Tables X-XIII (docs/method-notes.md): the program's
 * values are checked against an independent hand calculation of the text's
 * equations instead (Section XI-D-1 to -5), written out here in the report's
 * units (ft, s, lbf, slug) with a plain bisection, sharing no code with
 * libchuteperf.  The air density is the program's at the release altitude.
 *
 *   t_1:  Eqn 1 over L_ex = 60 ft with the bag's J_c = rho (C_D S)_c / (2 W_p/g)
 *   V_II,1 = V_o / (J_c V_o t_1 + 1)
 *   t_2:  V_o t - ln(1 + J_c V_II,1 t) / J_c = L_s + adapter web (Eqn 9, the
 *         aircraft at constant V_o)
 *   V_II,2 = V_II,1 / (J_c V_II,1 t_2 + 1);  V_rel = V_o - V_II,2
 *   F_s = sqrt(W_p/g V_rel^2 Z P' / (L_s xi')) + rho/2 (C_D S)_c (V_II,2^2 + V_o^2)/2
 *   t_Dt = t_1 + t_2 */
#include "check.h"

#include "chuteperf/physics.h"

#include "engine/chain.h"
#include "system/config.h"
#include "plugins/loader.h"
#include "system/units.h"

/* Standard gravity in ft/s^2: exactly the g of 1 lbf = 1 lb x g (the report
 * rounds it to 32.174) */
#define G (9.80665 / 0.3048)
#define FT 0.3048
#define LBF 4.4482216152605
#define SLUG_FT3 515.378818

typedef struct chute_spec {
    const char *file;
    double wp, cds_c, z, p, ls, xi, web;
} chute_spec;

typedef double (*fn)(double, const double *);

static double bisect(fn f, const double *k, double lo, double hi)
{
    for (int i = 0; i < 200; i++) {
        double m = 0.5 * (lo + hi);
        if ((f(lo, k) < 0) == (f(m, k) < 0))
            lo = m;
        else
            hi = m;
    }
    return 0.5 * (lo + hi);
}

/* k: L, V_o, J */
static double eqn1(double t, const double *k)
{
    double vert = G * t * t / 2, horiz = k[1] * t - log(1 + k[2] * k[1] * t) / k[2];
    return sqrt(vert * vert + horiz * horiz) - k[0];
}

/* k: L, V_o, J, V_II,1 */
static double eqn9(double t, const double *k)
{
    return k[1] * t - log(1 + k[2] * k[3] * t) / k[2] - k[0];
}

static void check_case(const char *root, const chute_spec *c, double alt_ft, double kt)
{
    char err[2048], path[4096];
    snprintf(path, sizeof path, "%s/%s", root, c->file);
    units *u = units_open(err, sizeof err);
    loader *ld = loader_new(NULL, err, sizeof err);
    config_system *cs = u && ld ? config_load(path, u, ld, err, sizeof err) : NULL;
    chain *ch = cs ? chain_new(cs, err, sizeof err) : NULL;
    CHECK(ch != NULL, "%s: %s", c->file, err);
    if (ch) {
        chute_state st;
        double v0 = kt * 1852.0 / 3600.0;
        int rc = chain_run(ch, alt_ft * FT, alt_ft * FT - 1500 * FT, v0, &st, err, sizeof err);
        CHECK(rc == CHUTE_OK, "%s: %s", c->file, err);
        double rho = st.rho_kgm3 / SLUG_FT3, vo = v0 / FT, m = c->wp / G;
        double j = rho * c->cds_c / (2 * m);
        double k1[3] = {60.0, vo, j};
        double t1 = bisect(eqn1, k1, 0, 10);
        double v_ii1 = vo / (j * vo * t1 + 1);
        double k9[4] = {c->ls + c->web, vo, j, v_ii1};
        double t2 = bisect(eqn9, k9, 0, 10);
        double v_ii2 = v_ii1 / (j * v_ii1 * t2 + 1), v_rel = vo - v_ii2;
        double f_s = sqrt(m * v_rel * v_rel * c->z * c->p / (c->ls * c->xi)) +
                     rho / 2 * c->cds_c * (v_ii2 * v_ii2 + vo * vo) / 2;
        char what[160];
        snprintf(what, sizeof what, "%s %.0f ft %.0f kt t_Dt", c->file, alt_ft, kt);
        CHECK_REL(st.t_dt_s, t1 + t2, 1e-9, what);
        snprintf(what, sizeof what, "%s %.0f ft %.0f kt F_s (lbf)", c->file, alt_ft, kt);
        CHECK_REL(st.f_s_n / LBF, f_s, 1e-9, what);
        snprintf(what, sizeof what, "%s %.0f ft %.0f kt V_s = V_o", c->file, alt_ft, kt);
        CHECK_REL(st.v_s_ms, v0, 1e-12, what);
        printf("%s %5.0f ft %3.0f kt: t_1 %.4f s, t_2 %.4f s, t_Dt %.4f s, F_s %.1f lbf\n",
               c->file, alt_ft, kt, t1, t2, t1 + t2, f_s);
    }
    chain_free(ch);
    config_free(cs);
    loader_free(ld);
    units_close(u);
}

int main(int argc, char **argv)
{
    chute_numerics_init(); /* the application sets GSL's handler, once */
    if (argc != 2) {
        fprintf(stderr, "usage: test_extraction REPO_ROOT\n");
        return 2;
    }
    /* Section XI-A; the 28 ft bag's (C_D S)_c is the system file's assumption. */
    static const chute_spec chutes[] = {
        {"conf/systems/extraction-15ft.ini", 8.06, 1.425, 16, 1000, 15, 0.20, 0},
        {"conf/systems/extraction-15ft-reefed.ini", 8.06, 1.425, 16, 1000, 15, 0.20, 0},
        {"conf/systems/extraction-22ft.ini", 27.5, 1.425, 28, 1500, 22, 0.25, 5},
        {"conf/systems/extraction-28ft.ini", 36.55, 2.549, 30, 2000, 28, 0.30, 9},
    };
    for (size_t i = 0; i < sizeof chutes / sizeof chutes[0]; i++) {
        check_case(argv[1], &chutes[i], 6500, 60);
        check_case(argv[1], &chutes[i], 20000, 150);
    }
    return check_summary("test_extraction");
}
