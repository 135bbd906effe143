/* Property tests over wide ranges: load 1-50,000 lbf, canopy 1-200 ft (the
 * canopy's size sets the load it carries, at a rate of descent of 3-9 m/s),
 * launch speed 20-400 kt, release altitude 1,500-40,000 ft, for every shape
 * of chain the shipped systems use.  Each case either gives physically ordered results
 * (0 < t_Dt < t_o, V_s > 0, t_f > 0, F_o > 0, F_s > 0 where computed, V_e > 0
 * and t_T > t_o where the chain descends, every number finite) or fails with
 * a status and a message; never a silent NaN.  And at a fixed altitude F_o
 * rises with the launch speed.  At most 5 % of a shape's cases may fail.
 *
 * The samples come from a fixed-seed generator, so a failure repeats. */
#include "check.h"

#include "chuteperf/physics.h"

#include "engine/chain.h"
#include "system/config.h"
#include "plugins/loader.h"
#include "system/units.h"

#include <stdint.h>
#include <stdlib.h>

static uint64_t rng = 0x9E3779B97F4A7C15ull;

static double uniform(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) / 9007199254740992.0;
}

static double log_uniform(double lo, double hi)
{
    return lo * pow(hi / lo, uniform());
}

enum { N_SPEEDS = 5 };

/* The most cases of one chain shape that may fail (all of them today come
 * from 20-30 kt deployments slower than the system's rate of descent). */
#define MAX_FAILED_FRACTION 0.05

typedef struct shape {
    const char *name;
    const char *chain;
    const char *extra; /* sections of the chain's methods */
    const char *canopy_type;
    int descends;
    int snatch;
} shape;

static const shape shapes[] = {
    {"static line, bag on load", "static_line, inflation, descent",
     "[static_line]\nlength = 15 ft\nmode = bag_on_load\n", "extended_skirt", 1, 0},
    {"static line, canopy first", "static_line, line_deployment, inflation, descent",
     "[static_line]\nlength = 15 ft\nmode = canopy_first\n[line_deployment]\nsnatch_force = yes\n",
     "flat_circular", 1, 1},
    {"pilot chute", "pilot_chute, line_deployment, inflation, descent",
     "[pilot_chute]\ndiameter = 3 ft\nporosity = 0.07\ndrag_joins_pack = no\n", "flat_circular", 1,
     1},
    {"platform, hemispherical", "extraction, line_deployment, inflation, descent",
     "[extraction]\nrole = platform\nchute_drag_area = 62.2 ft^2\nchute_weight = 6.06 lb\n"
     "[line_deployment]\nsnatch_mass = canopy\n",
     "hemispherical", 1, 1},
    {"platform, reefed", "extraction, line_deployment, reefed, descent",
     "[extraction]\nrole = platform\nchute_drag_area = 62.2 ft^2\nchute_weight = 6.06 lb\n"
     "[reefed]\nreefing_line_length = 0.205 D\ndelay = 0.02 D s\ninlet_curve_time = 0, 0.113, 1\n"
     "inlet_curve_area = 0, 0.004258, 1\n",
     "flat_circular", 1, 1},
    {"extraction chute", "extraction, line_deployment, inflation",
     "[extraction]\nrole = extraction_chute\nline_length = 60 ft\n[inflation]\nmass = infinite\n"
     "xk = 1.05\n",
     "ringslot", 0, 1},
};

static int ordered(const shape *sh, const chute_state *st, char *why, size_t len)
{
    const unsigned need = CHUTE_HAVE_T_DT | CHUTE_HAVE_V_S | CHUTE_HAVE_T_F | CHUTE_HAVE_F_O |
                          CHUTE_HAVE_T_O | (sh->descends ? CHUTE_HAVE_V_E | CHUTE_HAVE_T_T : 0) |
                          (sh->snatch ? CHUTE_HAVE_F_S : 0);
    if ((st->have & need) != need)
        return snprintf(why, len, "results missing (have %#x, need %#x)", st->have, need), 0;
    double v[] = {st->t_dt_s, st->v_s_ms, st->t_f_s, st->f_o_n, st->t_o_s,
                  sh->descends ? st->v_e_ms : 1, sh->descends ? st->t_t_s : 1,
                  sh->snatch ? st->f_s_n : 1};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        if (!isfinite(v[i]) || !(v[i] > 0))
            return snprintf(why, len, "result %zu is %g", i, v[i]), 0;
    if (!(st->t_dt_s < st->t_o_s))
        return snprintf(why, len, "t_Dt %g >= t_o %g", st->t_dt_s, st->t_o_s), 0;
    if (sh->descends && !(st->t_t_s > st->t_o_s))
        return snprintf(why, len, "t_T %g <= t_o %g", st->t_t_s, st->t_o_s), 0;
    return 1;
}

int main(int argc, char **argv)
{
    chute_numerics_init(); /* the application sets GSL's handler, once */
    (void)argv;
    if (argc != 1) {
        fprintf(stderr, "usage: test_properties\n");
        return 2;
    }
    char err[2048];
    units *u = units_open(err, sizeof err);
    loader *ld = u ? loader_new(NULL, err, sizeof err) : NULL;
    if (!ld) {
        fprintf(stderr, "test_properties: %s\n", err);
        return 2;
    }
    const int samples = 400;
    for (size_t k = 0; k < sizeof shapes / sizeof shapes[0]; k++) {
        const shape *sh = &shapes[k];
        int ok_cases = 0, failed_cases = 0, monotone_checked = 0;
        for (int i = 0; i < samples; i++) {
            /* A canopy of 1-200 ft carrying a load it lands at 3-9 m/s (Eqn 6
             * at sea level), 1-50,000 lbf: a system someone would build.  A
             * 50,000 lbf load under a 1 ft canopy is no parachute. */
            double d_ft = log_uniform(1, 200);
            double v_e = log_uniform(3, 9), d_m = d_ft * 0.3048;
            double w_lbf = fmin(50000, fmax(1, (v_e * d_m / 2) * (v_e * d_m / 2) * 3.14159265 *
                                                   0.7 * 1.225 / 2 / 4.4482216152605));
            double alt_ft = 1500 + 38500 * uniform(); /* the landing zone at or above sea level */
            /* The rest scales with the canopy and the load, as real ones do. */
            double wp = 0.012 * d_ft * d_ft + 0.1, wc = 0.7 * wp;
            double line_strength = fmax(50, 4 * w_lbf / fmax(4, d_ft));
            char ini[4096];
            snprintf(ini, sizeof ini,
                     "[system]\nname = property sample\nchain = %s\n"
                     "[conditions]\nrelease_altitudes = %.6g ft\nheight_above_ground = 1500 ft\n"
                     "speeds = 20 kt\n"
                     "%s"
                     "[canopy]\ntype = %s\nnominal_diameter = %.6g ft\ndrag_coefficient = 0.7\n"
                     "k_factor = 1.3\ncanopy_weight = %.6g lb\nparachute_weight = %.6g lb\n"
                     "pack_drag_area = %.6g ft^2\n"
                     "[lines]\ncount = %d\nstrength = %.6g lbf\nlength = %.6g ft\nelongation = 30 %%\n"
                     "%s",
                     sh->chain, alt_ft, sh->descends ? "" : "", sh->canopy_type, d_ft, wc, wp,
                     0.0015 * d_ft * d_ft + 0.05, (int)fmax(4, d_ft), line_strength, 0.8 * d_ft,
                     sh->extra);
            char load[160] = "";
            if (strcmp(sh->name, "extraction chute") != 0)
                snprintf(load, sizeof load, "[load]\nweight = %.6g lbf\ndrag_area = %.6g ft^2\n",
                         w_lbf, 0.1 * pow(w_lbf, 2.0 / 3.0));
            char full[4400];
            snprintf(full, sizeof full, "%s%s", ini, load);
            /* The G-11A's reefing line over its canopy, L_r = 0.205 D_o, and
             * its 2 s cutter delay for its 100 ft, scaled to this canopy. */
            char *mark = strstr(full, "0.205 D\n");
            if (mark) {
                char tail[200];
                snprintf(tail, sizeof tail, "%s", mark + 8);
                snprintf(mark, sizeof full - (size_t)(mark - full), "%.6g ft\n%s", 0.205 * d_ft, tail);
            }
            mark = strstr(full, "0.02 D s\n");
            if (mark) {
                char tail[200];
                snprintf(tail, sizeof tail, "%s", mark + 9);
                snprintf(mark, sizeof full - (size_t)(mark - full), "%.6g s\n%s", 0.02 * d_ft, tail);
            }
            FILE *f = fmemopen(full, strlen(full), "r");
            config_system *cs = config_load_stream("property.ini", f, u, ld, err, sizeof err);
            fclose(f);
            CHECK(cs != NULL, "%s: sample %d does not parse: %s", sh->name, i, err);
            if (!cs)
                continue;
            chain *c = chain_new(cs, err, sizeof err);
            CHECK(c != NULL, "%s: sample %d refused: %s", sh->name, i, err);
            if (!c) {
                config_free(cs);
                continue;
            }
            double prev_f_o = 0;
            int all_ok = 1;
            for (int s = 0; s < N_SPEEDS; s++) {
                double kt = 20.0 * pow(20.0, (s + uniform()) / N_SPEEDS); /* 20-400 kt */
                chute_state st;
                err[0] = '\0';
                int rc = chain_run(c, alt_ft * 0.3048, alt_ft * 0.3048 - 1500 * 0.3048,
                                   kt * 1852.0 / 3600.0, &st, err, sizeof err);
                if (rc != CHUTE_OK) {
                    failed_cases++;
                    all_ok = 0;
                    CHECK(err[0] != '\0', "%s: a failure without a message", sh->name);
                    if (getenv("PROPERTY_VERBOSE") || failed_cases <= 2)
                        printf("  %s: W %.4g lbf, D_o %.4g ft, %.0f ft, %.4g kt: %s\n", sh->name,
                               w_lbf, d_ft, alt_ft, kt, err);
                    continue;
                }
                char why[256];
                int good = ordered(sh, &st, why, sizeof why);
                CHECK(good, "%s: W %.4g lbf, D_o %.4g ft, %.0f ft, %.4g kt: %s", sh->name, w_lbf,
                      d_ft, alt_ft, kt, why);
                ok_cases++;
                if (all_ok && s > 0)
                    CHECK(st.f_o_n > prev_f_o,
                          "%s: W %.4g lbf, D_o %.4g ft, %.0f ft: F_o %.6g N at %.4g kt is not "
                          "above %.6g N at the lower speed", sh->name, w_lbf, d_ft, alt_ft, kt,
                          st.f_o_n, prev_f_o);
                monotone_checked += all_ok && s > 0;
                prev_f_o = st.f_o_n;
            }
            chain_free(c);
            config_free(cs);
        }
        printf("%-28s %5d cases computed, %5d reported an error, %5d F_o(V) pairs checked\n",
               sh->name, ok_cases, failed_cases, monotone_checked);
        /* An error is a right answer for a case the method does not describe
         * (a deployment slower than the rate of descent), not for the bulk
         * of realistic systems: a stage that fails every case fails here. */
        CHECK(failed_cases <= MAX_FAILED_FRACTION * (ok_cases + failed_cases),
              "%s: %d of %d cases failed, more than %.0f %%", sh->name, failed_cases,
              ok_cases + failed_cases, 100 * MAX_FAILED_FRACTION);
    }
    loader_free(ld);
    units_close(u);
    return check_summary("test_properties");
}
