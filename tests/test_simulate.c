/* The simulation against the closed forms where they are exact, and against
 * the laws of motion:
 *   - a static line over a horizontal path without gravity: the time to
 *     line stretch is Eqn 1's with g = 0, V t - ln(1 + J V t)/J = L, and the
 *     load's speed there Eqn 2's, within 0.1 %; with gravity, a load of
 *     little drag (where Eqn 1's separate fall and drag lag are exact) lines
 *     stretched at Eqn 1's time within 0.1 %;
 *   - line deployment without gravity (the pack off the load at once, by the
 *     ABI 1.4 test stage sim_probe): Eqn 9's time, Eqn 10's V_s and Eqn 11's
 *     pack speed, within 0.1 %;
 *   - two bodies in free flight under gravity alone keep their energy to
 *     1e-9;
 *   - the T-10's descent reaches Eqn 6's V_e at the landing zone's density
 *     (the same weight and drag areas: the canopy's and the load's) within
 *     0.5 %.
 *
 * usage: test_simulate PLUGIN_PATH (the directories of the shipped plugins
 * and of sim_probe, ':'-separated) */
#include "check.h"

#include "chuteperf/physics.h"

#include "chain.h"
#include "config.h"
#include "loader.h"
#include "simulate.h"
#include "units.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static units *u;
static loader *ld;

static const char base[] =
    "[system]\nname = verification\nchain = %s\n"
    "[conditions]\nrelease_altitudes = 6500 ft\nheight_above_ground = 1500 ft\n"
    "speeds = 120 kt\n[load]\nweight = 250 lb\ndrag_area = %s\n"
    "[canopy]\ntype = extended_skirt\nnominal_diameter = 35 ft\ndrag_coefficient = 0.7\n"
    "k_factor = 1.3\ncanopy_weight = 11.7 lb\nparachute_weight = 14.13 lb\n"
    "pack_drag_area = 1.925 ft^2\n"
    "[lines]\ncount = 30\nstrength = 375 lbf\nlength = 25.5 ft\nelongation = 32 %%\n%s";

static int simulate(const char *chain_text, const char *load_area, const char *extra,
                    double gravity, sim_result *r, config_system **cs_out, chain **ch_out)
{
    char ini[4096], err[2048];
    snprintf(ini, sizeof ini, base, chain_text, load_area, extra);
    FILE *f = fmemopen(ini, strlen(ini), "r");
    config_system *cs = config_load_stream("verification.ini", f, u, ld, err, sizeof err);
    fclose(f);
    CHECK(cs != NULL, "%s: %s", chain_text, err);
    chain *ch = cs ? chain_new(cs, err, sizeof err) : NULL;
    CHECK(ch != NULL, "%s: chain: %s", chain_text, err);
    if (!ch) {
        config_free(cs);
        return -1;
    }
    double alt, land, v0;
    config_case_at(cs, 0, &alt, &land, &v0);
    sim_options o = {.rel_tol = 1e-11, .abs_tol = 1e-10, .us = UNITS_SI, .gravity_ms2 = gravity};
    int rc = sim_case(ch, cs, alt, land, v0, &o, r, err, sizeof err);
    CHECK(rc == CHUTE_OK, "%s: %s", chain_text, err);
    *cs_out = cs;
    *ch_out = ch;
    return rc == CHUTE_OK ? 0 : -1;
}

static int within(double got, double want, double rel)
{
    return fabs(got - want) <= rel * fabs(want);
}

int main(int argc, char **argv)
{
    chute_numerics_init();
    if (argc != 2) {
        fprintf(stderr, "usage: test_simulate PLUGIN_PATH\n");
        return 2;
    }
    setenv("CHUTEPERF_PLUGIN_PATH", argv[1], 1);
    char err[2048];
    u = units_open(err, sizeof err);
    ld = u ? loader_new(NULL, err, sizeof err) : NULL;
    if (!ld) {
        fprintf(stderr, "test_simulate: %s\n", err);
        return 2;
    }
    sim_result r;
    config_system *cs;
    chain *ch;

    /* Eqn 1 (g = 0) and Eqn 2: the static line, bag on the load. */
    if (simulate("static_line", "6 ft^2", "[static_line]\nlength = 15 ft\nmode = bag_on_load\n",
                 0.0, &r, &cs, &ch) == 0) {
        const chute_system *sys = &cs->system;
        double rho = chain_system_density(ch, 6500 * 0.3048);
        double m = sys->load_mass_kg + sys->parachute_mass_kg;
        double j = rho * sys->load_drag_area_m2 / (2.0 * m);
        double v0 = 120 * 1852.0 / 3600.0;
        double len = 15 * 0.3048 + sys->line_length_m + sys->nominal_diameter_m / 2.0;
        /* V t - ln(1 + J V t)/J = L, by bisection */
        double lo = 0.0, hi = 100.0;
        for (int i = 0; i < 200; i++) {
            double t = 0.5 * (lo + hi), lag = v0 * t - log1p(j * v0 * t) / j;
            if (lag < len)
                lo = t;
            else
                hi = t;
        }
        double t1 = 0.5 * (lo + hi), v2 = v0 / (1.0 + j * v0 * t1);
        CHECK(within(r.st.t_dt_s, t1, 1e-3), "Eqn 1 (g = 0): t %.9g s, want %.9g s",
              r.st.t_dt_s, t1);
        CHECK(within(r.st.v_s_ms, v2, 1e-3), "Eqn 2: V_s %.9g m/s, want %.9g m/s", r.st.v_s_ms,
              v2);
        printf("Eqn 1 (g = 0): t %.9g s (closed form %.9g); Eqn 2: V %.9g m/s (%.9g)\n",
               r.st.t_dt_s, t1, r.st.v_s_ms, v2);
        chain_free(ch);
        config_free(cs);
    }

    /* Eqn 1 with its fall: a heavy load of little drag, whose vertical speed
     * the drag hardly touches (the limit where Eqn 1's separate fall and
     * drag lag are exact). */
    if (simulate("static_line", "0.05 ft^2", "[static_line]\nlength = 15 ft\nmode = bag_on_load\n",
                 NAN, &r, &cs, &ch) == 0) {
        chute_state st;
        double alt, land, v0;
        config_case_at(cs, 0, &alt, &land, &v0);
        int rc = chain_run(ch, alt, land, v0, &st, err, sizeof err);
        CHECK(rc == CHUTE_OK, "closed form: %s", err);
        CHECK(within(r.st.t_dt_s, st.t_dt_s, 1e-3), "Eqn 1 with its fall: t %.9g s, want %.9g s",
              r.st.t_dt_s, st.t_dt_s);
        printf("Eqn 1 with its fall: t %.9g s (closed form %.9g)\n", r.st.t_dt_s, st.t_dt_s);
        chain_free(ch);
        config_free(cs);
    }

    /* Eqns 9-11: line deployment of the pack off the load, without gravity. */
    if (simulate("sim_probe, line_deployment", "6 ft^2", "[sim_probe]\nmode = deploy\n", 0.0, &r,
                 &cs, &ch) == 0) {
        chute_state st;
        double alt, land, v0;
        config_case_at(cs, 0, &alt, &land, &v0);
        int rc = chain_run(ch, alt, land, v0, &st, err, sizeof err);
        CHECK(rc == CHUTE_OK, "closed form: %s", err);
        double rho = chain_system_density(ch, alt);
        double jc = rho * cs->system.pack_drag_area_m2 / (2.0 * cs->system.parachute_mass_kg);
        double v_pack = v0 / (1.0 + jc * v0 * st.t_dt_s); /* Eqn 11 */
        double got_pack = hypot(r.pack_end.vx_ms, r.pack_end.vz_ms);
        CHECK(within(r.st.t_dt_s, st.t_dt_s, 1e-3), "Eqn 9: t %.9g s, want %.9g s", r.st.t_dt_s,
              st.t_dt_s);
        CHECK(within(r.st.v_s_ms, st.v_s_ms, 1e-3), "Eqn 10: V_s %.9g m/s, want %.9g m/s",
              r.st.v_s_ms, st.v_s_ms);
        CHECK(within(got_pack, v_pack, 1e-3), "Eqn 11: the pack at %.9g m/s, want %.9g m/s",
              got_pack, v_pack);
        printf("Eqn 9: t %.9g s (%.9g); Eqn 10: V_s %.9g m/s (%.9g); Eqn 11: %.9g m/s (%.9g)\n",
               r.st.t_dt_s, st.t_dt_s, r.st.v_s_ms, st.v_s_ms, got_pack, v_pack);
        chain_free(ch);
        config_free(cs);
    }

    /* Free flight under gravity alone: the energy of the two bodies kept. */
    if (simulate("sim_probe", "0 ft^2", "[sim_probe]\nmode = free\nduration = 5 s\n"
                                        "throw_speed = 10 m/s\n",
                 NAN, &r, &cs, &ch) == 0) {
        const chute_system *sys = &cs->system;
        double g = 9.80665, ml = sys->load_mass_kg, mp = sys->parachute_mass_kg;
        double v0 = 120 * 1852.0 / 3600.0, z0 = 6500 * 0.3048;
        double e0 = 0.5 * ml * v0 * v0 + ml * g * z0 + 0.5 * mp * (v0 * v0 + 100.0) + mp * g * z0;
        const chute_sim_body *a = &r.load_end, *b = &r.pack_end;
        double e1 = 0.5 * ml * (a->vx_ms * a->vx_ms + a->vz_ms * a->vz_ms) + ml * g * a->z_m +
                    0.5 * mp * (b->vx_ms * b->vx_ms + b->vz_ms * b->vz_ms) + mp * g * b->z_m;
        CHECK(fabs(r.t_end_s - 5.0) <= 1e-6, "free flight ended at %.12g s, not 5 s (events "
              "are located to 1e-6 s)", r.t_end_s);
        CHECK(fabs(e1 - e0) <= 1e-9 * e0, "energy %.15g J, then %.15g J (%.3g relative)", e0,
              e1, (e1 - e0) / e0);
        CHECK(within(a->z_m, z0 - 0.5 * g * r.t_end_s * r.t_end_s, 1e-12),
              "the load fell to %.12g m", a->z_m);
        printf("free flight, 5 s: energy %.15g J -> %.15g J (%.2g relative)\n", e0, e1,
               (e1 - e0) / e0);
        chain_free(ch);
        config_free(cs);
    }

    /* The descent: Eqn 6's V_e at the landing zone's density. */
    if (simulate("static_line, inflation, descent", "6 ft^2",
                 "[static_line]\nlength = 15 ft\nmode = bag_on_load\n", NAN, &r, &cs, &ch) == 0) {
        const chute_system *sys = &cs->system;
        double rho = chain_system_density(ch, 5000 * 0.3048);
        double w = (sys->load_mass_kg + sys->parachute_mass_kg) * 9.80665;
        /* Eqn 6 with the simulation's drag area: the canopy's and the load's */
        double cds = sys->cd0 * M_PI * 0.25 * sys->nominal_diameter_m * sys->nominal_diameter_m +
                     sys->load_drag_area_m2;
        double ve = sqrt(2.0 * w / (rho * cds));
        CHECK(r.st.have & CHUTE_HAVE_V_E, "no rate of descent");
        CHECK(within(r.st.v_e_ms, ve, 5e-3), "V_e %.9g m/s at touchdown, Eqn 6 %.9g m/s",
              r.st.v_e_ms, ve);
        CHECK(within(r.load_end.z_m, 5000 * 0.3048, 1e-6), "touchdown at %.9g m", r.load_end.z_m);
        printf("descent: %.9g m/s at touchdown, Eqn 6 at its density %.9g m/s\n", r.st.v_e_ms, ve);
        chain_free(ch);
        config_free(cs);
    }
    loader_free(ld);
    units_close(u);
    return check_summary("test_simulate");
}
