/* The G-12D with the A-22 container (Section IX, Table VIII), whose rows this
 * copy of the report withholds: the program's chain `static_line
 * (canopy_first), pilot_chute (deploying_mass = canopy), line_deployment,
 * inflation, descent` is checked against an independent hand calculation of
 * the reading in conf/systems/g12d-a22.ini and docs/method-notes.md ("G-12D
 * with the A-22 container").  The deployment is written out here in the
 * report's units (ft, s, lbf, slug) with a plain bisection, sharing no code
 * with libchuteperf; the filling time (Eqn 18) and the opening force (Eqn 4)
 * use libchuteperf's pure functions on the hand-calculated V_s.  The air
 * density is the program's at the release altitude.  The inputs are the
 * report's Section IX-A, not read from the system file.
 *
 *   t_1:  Eqn 1 over L_1 = 15 + 5.5 + 9.25 ft, J_1 = rho (C_D S)_b / (2 (W_b + W_p)/g)
 *   V_d = V_o / (J_1 V_o t_1 + 1)                                    (Eqn 2)
 *   J_b = rho (C_D S)_b / (2 (W_b + W_p)/g)        (as Section VIII's platform)
 *   J_c = rho ((C_D S)_c + C_Do pi D_p^2/4) / (2 (W_c + W_pilot)/g)
 *                             (the bag and the pilot chute, IX-D-1; W_c: m_c)
 *   t_2:  ln(1 + J_b V_d t)/J_b - ln(1 + J_c V_d t)/J_c = L_s       (Eqn 9)
 *   V_s = V_I,2 = V_d / (J_b V_d t_2 + 1);  V_II,2 = V_d / (J_c V_d t_2 + 1)
 *   F_s = sqrt(W_c/g V_rel^2 Z P' / (L_s xi')) + rho/2 (C_D S)_c (V_II,2^2 + V_s^2)/2
 *   t_Dt = t_1 + t_2;  t_f from Eqn 18 at V_s;  F_o = C_Do S_o rho V_s^2/2 x K;
 *   t_o = t_Dt + t_f;  V_e = (2/D_o) sqrt(2 W_total / (pi C_Do rho_ave)) */
#include "check.h"

#include "engine/chain.h"
#include "chuteperf/physics.h"
#include "system/config.h"
#include "plugins/loader.h"
#include "system/units.h"

#include <stdlib.h>

/* Standard gravity in ft/s^2: exactly the g of 1 lbf = 1 lb x g */
#define G (9.80665 / 0.3048)
#define FT 0.3048
#define LBF 4.4482216152605
#define LB 0.45359237
#define SLUG_FT3 515.378818

/* Section IX-A-1, -2 */
static const double W_B = 2200, W_C = 76.79, W_P = 109.5; /* lb */
static const double CDS_B = 16.31, CDS_C = 7.146;         /* ft^2 */
static const double D_O = 64, CD_O = 0.75, K = 1.4;
static const double Z = 64, P_LINE = 1000, L_S = 51, XI = 0.20;
static const double L_R = 5 + 5 / 12.0;              /* the risers: not paid out */
static const double L_1 = 15 + 5.5 + 9.25;           /* Section IX-D-1 */
static const double D_PILOT = 5.66, CD_PILOT = 0.75; /* Section IX-A-2 */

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
    double vert = G * t * t / 2, horiz = k[1] * t - log1p(k[2] * k[1] * t) / k[2];
    return sqrt(vert * vert + horiz * horiz) - k[0];
}

/* k: L, V_d, J_b, J_c */
static double eqn9(double t, const double *k)
{
    return log1p(k[2] * k[1] * t) / k[2] - log1p(k[3] * k[1] * t) / k[3] - k[0];
}

typedef struct hand {
    double t_dt, v_s, f_s;
} hand;

/* The deployment by hand: J_c on the mass m_c_lb, J_b on m_b_lb, over length
 * line_ft; the snatch mass is W_c. */
static hand deploy(double rho, double vo, double m_c_lb, double m_b_lb, double line_ft)
{
    double j1 = rho * CDS_B / (2 * (W_B + W_P) / G);
    double k1[3] = {L_1, vo, j1};
    double t1 = bisect(eqn1, k1, 0, 10);
    double v_d = vo / (j1 * vo * t1 + 1);
    double cds_pilot = CD_PILOT * CHUTE_PI * D_PILOT * D_PILOT / 4;
    double j_b = rho * CDS_B / (2 * m_b_lb / G);
    double j_c = rho * (CDS_C + cds_pilot) / (2 * m_c_lb / G);
    double k9[4] = {line_ft, v_d, j_b, j_c};
    double t2 = bisect(eqn9, k9, 0, 20);
    double v_s = v_d / (j_b * v_d * t2 + 1), v_ii2 = v_d / (j_c * v_d * t2 + 1);
    double v_rel = v_s - v_ii2;
    hand h;
    h.t_dt = t1 + t2;
    h.v_s = v_s;
    h.f_s = sqrt(W_C / G * v_rel * v_rel * Z * P_LINE / (L_S * XI)) +
            rho / 2 * CDS_C * (v_ii2 * v_ii2 + v_s * v_s) / 2;
    return h;
}

static chain *open_chain(const char *path, const char *text, units **u, loader **ld,
                         config_system **cs, char *err, size_t errlen)
{
    *u = units_open(err, errlen);
    *ld = *u ? loader_new(NULL, err, errlen) : NULL;
    *cs = NULL;
    if (*ld) {
        if (text) {
            FILE *f = fmemopen((void *)text, strlen(text), "r");
            *cs = f ? config_load_stream(path, f, *u, *ld, err, errlen) : NULL;
            if (f)
                fclose(f);
        } else {
            *cs = config_load(path, *u, *ld, err, errlen);
        }
    }
    return *cs ? chain_new(*cs, err, errlen) : NULL;
}

static void close_chain(chain *ch, units *u, loader *ld, config_system *cs)
{
    chain_free(ch);
    config_free(cs);
    loader_free(ld);
    units_close(u);
}

/* The whole of one case: the program's chain against the hand calculation. */
static void check_case(const char *path, const char *text, double w_pilot_lb, double alt_ft,
                       double kt)
{
    char err[2048];
    units *u;
    loader *ld;
    config_system *cs;
    chain *ch = open_chain(path, text, &u, &ld, &cs, err, sizeof err);
    CHECK(ch != NULL, "%s: %s", path, err);
    if (ch) {
        chute_state st;
        double v0 = kt * 1852.0 / 3600.0;
        int rc = chain_run(ch, alt_ft * FT, alt_ft * FT - 1500 * FT, v0, &st, err, sizeof err);
        CHECK(rc == CHUTE_OK, "%s: %s", path, err);
        double rho = st.rho_kgm3 / SLUG_FT3, vo = v0 / FT;
        hand h = deploy(rho, vo, W_C + w_pilot_lb, W_B + W_P, L_S);

        /* Eqn 18 and Eqn 4 at the hand's V_s (libchuteperf, SI) */
        chute_workspace *ws = chute_workspace_new();
        double cds_max = CD_O * CHUTE_PI * D_O * D_O / 4 * FT * FT;
        double m_total = (W_B + W_P) * LB, t_f = NAN;
        rc = chute_filling_time(ws, &chute_filling_eqn18, m_total, st.rho_kgm3, D_O * FT,
                                cds_max, CDS_B * FT * FT, h.v_s * FT, &t_f, err, sizeof err);
        CHECK(rc == CHUTE_OK, "Eqn 18: %s", err);
        chute_workspace_free(ws);
        double a = chute_ballistic_parameter(m_total, st.rho_kgm3, cds_max, h.v_s * FT, t_f);
        double f_o = chute_opening_force(cds_max, st.rho_kgm3, h.v_s * FT,
                                         chute_pflanz_x(2.0, a), K) / LBF;
        /* Eqn 6, by hand */
        double rho_ave = 0.5 * (rho + chain_density(alt_ft * FT - 1500 * FT) / SLUG_FT3);
        double v_e = 2 / D_O * sqrt(2 * (W_B + W_P) / (CHUTE_PI * CD_O * rho_ave));

        char what[200];
#define CHECK_COL(got, want, name)                                                        \
    do {                                                                                 \
        snprintf(what, sizeof what, "%s%s %.0f ft %.0f kt %s", path,                     \
                 w_pilot_lb > 0 ? " (2 lb pilot chute)" : "", alt_ft, kt, name);          \
        CHECK_REL(got, want, 1e-9, what);                                                \
    } while (0)
        CHECK_COL(st.t_dt_s, h.t_dt, "t_Dt");
        CHECK_COL(st.v_s_ms / FT, h.v_s, "V_s (ft/s)");
        CHECK_COL(st.f_s_n / LBF, h.f_s, "F_s (lbf)");
        CHECK_COL(st.t_f_s, t_f, "t_f");
        CHECK_COL(st.t_o_s, h.t_dt + t_f, "t_o");
        CHECK_COL(st.f_o_n / LBF, f_o, "F_o (lbf)");
        CHECK_COL(st.v_e_ms / FT, v_e, "V_e (ft/s)");
#undef CHECK_COL

        /* The readings this one replaced are far from it: a change of the
         * reading is caught above, and these say which way it went. */
        hand old = deploy(rho, vo, W_P, W_B, L_S + L_R); /* J_c on W_p, J_b on W_b */
        hand risers = deploy(rho, vo, W_C, W_B + W_P, L_S + L_R);
        CHECK(st.t_dt_s < 0.95 * old.t_dt && st.f_s_n / LBF > 1.05 * old.f_s,
              "%s %.0f ft %.0f kt: t_Dt %.4f s, F_s %.1f lbf: not below the old reading's "
              "%.4f s, %.1f lbf", path, alt_ft, kt, st.t_dt_s, st.f_s_n / LBF, old.t_dt,
              old.f_s);
        CHECK(st.t_dt_s < 0.98 * risers.t_dt,
              "%s %.0f ft %.0f kt: t_Dt %.4f s is L_s + L_R's %.4f s", path, alt_ft, kt,
              st.t_dt_s, risers.t_dt);
        printf("%s%s %5.0f ft %3.0f kt: t_Dt %.4f s, V_s %.3f ft/s, F_s %.1f lbf, t_f %.4f s, "
               "F_o %.1f lbf (old reading t_Dt %.4f s, F_s %.1f lbf)\n",
               path, w_pilot_lb > 0 ? " (2 lb pilot chute)" : "", alt_ft, kt, h.t_dt, h.v_s,
               h.f_s, t_f, f_o, old.t_dt, old.f_s);
    }
    close_chain(ch, u, ld, cs);
}

/* The file's text with `line` inserted after the line `after`; NULL if
 * `after` is not in it.  Free the result. */
static char *with_line(const char *path, const char *after, const char *line)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    static char buf[65536];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = '\0';
    const char *at = strstr(buf, after);
    if (!at)
        return NULL;
    size_t head = (size_t)(at - buf) + strlen(after);
    char *out = malloc(n + strlen(line) + 1);
    if (!out)
        return NULL;
    memcpy(out, buf, head);
    strcpy(out + head, line);
    strcat(out, buf + head);
    return out;
}

int main(int argc, char **argv)
{
    chute_numerics_init(); /* the application sets GSL's handler, once */
    if (argc != 2) {
        fprintf(stderr, "usage: test_a22 REPO_ROOT\n");
        return 2;
    }
    char path[4096];
    snprintf(path, sizeof path, "%s/conf/systems/g12d-a22.ini", argv[1]);
    static const double cases[][2] = {{6500, 60}, {6500, 150}, {11500, 90}, {20000, 60},
                                      {20000, 150}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
        check_case(path, NULL, 0, cases[i][0], cases[i][1]);

    /* [pilot_chute] weight joins W_c in J_c. */
    char *text = with_line(path, "deploying_mass = canopy\n", "weight = 2 lb\n");
    CHECK(text != NULL, "%s: no line 'deploying_mass = canopy'", path);
    if (text)
        check_case(path, text, 2, 6500, 60);
    free(text);

    /* ... and does not apply to the complete parachute (T-10 reserve). */
    snprintf(path, sizeof path, "%s/conf/systems/t10-reserve.ini", argv[1]);
    text = with_line(path, "drag_joins_pack = no\n", "weight = 1 lb\n");
    CHECK(text != NULL, "%s: no line 'drag_joins_pack = no'", path);
    if (text) {
        char err[2048] = "";
        units *u;
        loader *ld;
        config_system *cs;
        chain *ch = open_chain(path, text, &u, &ld, &cs, err, sizeof err);
        CHECK(ch == NULL, "%s with [pilot_chute] weight: accepted", path);
        CHECK_CONTAINS(err, "'weight'", "the refusal");
        close_chain(ch, u, ld, cs);
    }
    free(text);
    return check_summary("test_a22");
}
