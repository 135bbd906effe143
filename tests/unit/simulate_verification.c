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

#include "engine/chain.h"
#include "system/config.h"
#include "plugins/loader.h"
#include "engine/simulate.h"
#include "system/units.h"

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
    sim_options o = {.rel_tol = 1e-11, .abs_tol = 1e-10, .gravity_ms2 = gravity};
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

/* A whole system file's text simulated, the first case. */
static int simulate_text(const char *ini, double gravity, double rel_tol, sim_result *r,
                         config_system **cs_out, chain **ch_out)
{
    char err[2048];
    FILE *f = fmemopen((void *)ini, strlen(ini), "r");
    config_system *cs = config_load_stream("verification.ini", f, u, ld, err, sizeof err);
    fclose(f);
    CHECK(cs != NULL, "%s", err);
    chain *ch = cs ? chain_new(cs, err, sizeof err) : NULL;
    CHECK(ch != NULL, "chain: %s", err);
    if (!ch) {
        config_free(cs);
        return -1;
    }
    double alt, land, v0;
    config_case_at(cs, 0, &alt, &land, &v0);
    sim_options o = {.rel_tol = rel_tol, .abs_tol = rel_tol * 10.0, .gravity_ms2 = gravity};
    int rc = sim_case(ch, cs, alt, land, v0, &o, r, err, sizeof err);
    CHECK(rc == CHUTE_OK, "%s", err);
    *cs_out = cs;
    *ch_out = ch;
    if (rc != CHUTE_OK) {
        chain_free(ch);
        config_free(cs);
    }
    return rc == CHUTE_OK ? 0 : -1;
}

/* The lines' models of the stage kit against direct calculations:
 *   - chute_line_restitution: two bodies meeting through a spring k and a
 *     damper c = 2 zeta sqrt(k mu) that pull only while k x + c x' > 0,
 *     integrated here by RK4 (1e5 steps over the contact): they part at e
 *     times their closing speed, within 1e-6; chute_line_damping_of_hysteresis
 *     inverts it (the energy kept 1 - h) to 1e-9;
 *   - the filling's clock: at constant speed (k 0) the distance over the
 *     speed; for a body that slows as the nominal law says (integrated here
 *     by RK4) the time itself, within 1e-6 of the filling time;
 *   - Ludtke's drag-area law: C_x reached at t_f C_x^(1/j), 1 again after as
 *     long. */
static double contact_restitution(double zeta)
{
    const double mu = 1.0, k = 1.0, c = 2.0 * zeta * sqrt(k * mu);
    double x = 0.0, v = 1.0, h = 1e-5; /* closing at 1 */
    for (int i = 0; i < 2000000; i++) {
        double k1x = v, k1v = -(k * x + c * v) / mu;
        double k2x = v + 0.5 * h * k1v, k2v = -(k * (x + 0.5 * h * k1x) + c * k2x) / mu;
        double k3x = v + 0.5 * h * k2v, k3v = -(k * (x + 0.5 * h * k2x) + c * k3x) / mu;
        double k4x = v + h * k3v, k4v = -(k * (x + h * k3x) + c * k4x) / mu;
        double xn = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
        double vn = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
        if (k * xn + c * vn <= 0.0) {
            /* the tension reaches zero within the step: linear between */
            double t0 = k * x + c * v, t1 = k * xn + c * vn, f = t0 / (t0 - t1);
            return -(v + f * (vn - v));
        }
        x = xn;
        v = vn;
    }
    return NAN;
}

static double nominal_ratio(double t, void *ctx)
{
    const chute_growth_law *g = ctx;
    return chute_growth_ratio(g, t, NULL);
}

static void line_and_clock_models(void)
{
    const double zetas[] = {0.0, 0.05, 0.1185, 0.3, 0.6};
    for (size_t i = 0; i < sizeof zetas / sizeof zetas[0]; i++) {
        double e = chute_line_restitution(zetas[i]), want = contact_restitution(zetas[i]);
        CHECK(fabs(e - want) <= 1e-6, "restitution at zeta %g: %.9g, integrated %.9g", zetas[i],
              e, want);
        double h = 1.0 - e * e, z = chute_line_damping_of_hysteresis(h);
        CHECK(fabs(z - zetas[i]) <= 1e-9, "damping of hysteresis %.6g: %.12g, want %g", h, z,
              zetas[i]);
    }
    CHECK(isnan(chute_line_restitution(1.0)) && isnan(chute_line_damping_of_hysteresis(1.0)),
          "out of range: not NaN");
    printf("restitution of the lines' contact within 1e-6 of its integration, zeta 0 to 0.6\n");

    chute_growth_law g;
    CHECK(chute_growth_law_init(&g, 0.01, 2.0, 1.4, 2.0) == CHUTE_OK, "growth law");
    CHECK(fabs(g.t_x - 2.0 * sqrt((1.4 - 0.01) / 0.99)) < 1e-12 && fabs(g.t_k - (g.t_x - 2.0)) < 1e-15,
          "growth law: t_x %.12g, t_k %.12g", g.t_x, g.t_k);
    CHECK(fabs(chute_growth_ratio(&g, 2.0, NULL) - 1.0) < 1e-12 &&
              fabs(chute_growth_ratio(&g, g.t_x, NULL) - 1.4) < 1e-12 &&
              fabs(chute_growth_ratio(&g, g.t_x + g.t_k, NULL) - 1.0) < 1e-12 &&
              chute_growth_ratio(&g, 100.0, NULL) == 1.0,
          "growth law: 1 at t_f, C_x at t_x, 1 after the decay");
    CHECK(chute_growth_law_init(&g, 1.0, 2.0, 1.4, 2.0) != CHUTE_OK &&
              chute_growth_law_init(&g, 0.1, 2.0, 0.9, 2.0) != CHUTE_OK,
          "growth law: lambda0 1 or C_x below 1 refused");

    chute_fill_clock c;
    chute_growth_law_init(&g, 0.01, 2.0, 1.4, 1.5);
    CHECK(chute_fill_clock_init(&c, nominal_ratio, &g, g.t_x + g.t_k, 50.0, 0.0) == CHUTE_OK,
          "clock, k 0");
    double rate;
    CHECK(fabs(chute_fill_clock_time(&c, 60.0, &rate) - 1.2) < 1e-15 && fabs(rate - 0.02) < 1e-15,
          "clock at constant speed: distance over speed");
    const double k = 0.02; /* 1/m: a light load, the speed falls to a tenth */
    CHECK(chute_fill_clock_init(&c, nominal_ratio, &g, g.t_x + g.t_k, 50.0, k) == CHUTE_OK,
          "clock");
    double v = 50.0, sd = 0.0, worst = 0.0, dt = 1e-5;
    for (int i = 1; i <= 400000; i++) {
        double t0 = (i - 1) * dt;
        /* dv/dt = -k v^2 r(t), ds/dt = v: RK4 */
#define F(tt, vv) (-k * (vv) * (vv) * chute_growth_ratio(&g, (tt), NULL))
        double a1 = F(t0, v), a2 = F(t0 + dt / 2, v + dt / 2 * a1);
        double a3 = F(t0 + dt / 2, v + dt / 2 * a2), a4 = F(t0 + dt, v + dt * a3);
#undef F
        double vn = v + dt / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
        sd += dt / 6 * (v + 2 * (v + dt / 2 * a1) + 2 * (v + dt / 2 * a2) + (v + dt * a3));
        v = vn;
        double got = chute_fill_clock_time(&c, sd, NULL), d = fabs(got - i * dt);
        if (d > worst)
            worst = d;
    }
    CHECK(worst < 1e-6 * g.t_f, "clock of a body slowing as the nominal law: off the time by "
          "%.3g s", worst);
    printf("the filling's clock: the time within %.2g s for a body slowing as the closed form's "
           "(4 s, to a tenth of its speed)\n", worst);
}

/* Pflanz's limit: a finite-mass canopy (t_f = n D_o / V_s, the drag area
 * from the pack's, near nothing, to (C_D S)_0 as tau^j) on stiff lines
 * damped at 0.7 of critical, a canopy a hundredth of the load, no air
 * carried, no gravity, no drag on the load, a horizontal path: the
 * simulated F_o is the Pflanz/Ludtke closed form's C_k (chute_pflanz_x:
 * X_1 for j and A; Ludtke's with C_x = 1, the drag area stopping at (C_D
 * S)_0) times q_s (C_D S)_0, the load's share of it, m_l / (m_l + m_c),
 * within 1 % for A from 0.05 to 20, j 1 and 2, with the growth driven by
 * the clock and by the distance (whose clock is the time where the canopy
 * slows as Pflanz's does). */
static void pflanz_limit(void)
{
    const double as[] = {0.05, 0.2, 1.0, 5.0, 20.0}, js[] = {1.0, 2.0}, cxs[] = {1.0, 1.4};
    const char *const by[] = {"time", "distance"};
    const double d_o = 10.0, cd0 = 0.825, n = 12.0, v0 = 100.0, alt = 3000.0;
    double worst = 0.0;
    for (size_t icx = 0; icx < 2; icx++)
    for (size_t b = 0; b < 2; b++)
        for (size_t ij = 0; ij < 2; ij++)
            for (size_t ia = 0; ia < sizeof as / sizeof as[0]; ia++) {
                double rho = chute_density_ussa1976(alt), cds0 = cd0 * M_PI * d_o * d_o / 4.0;
                /* A = 2 m / (rho (C_D S)_0 V_s t_f), t_f V_s = n D_o */
                double m = as[ia] * rho * cds0 * n * d_o / 2.0, mc = m / 101.0, ml = m - mc;
                char ini[2048];
                snprintf(ini, sizeof ini,
                         "[system]\nname = pflanz\nchain = sim_probe, line_deployment, inflation\n"
                         "[conditions]\nrelease_altitudes = %g m\nheight_above_ground = %g m\n"
                         "speeds = %g m/s\n[load]\nweight = %.9g kg\ndrag_area = 0 m^2\n"
                         "[canopy]\ntype = extended_skirt_14\nnominal_diameter = %g m\n"
                         "drag_coefficient = %g\nk_factor = 1\ncanopy_weight = %.9g kg\n"
                         "parachute_weight = %.9g kg\npack_drag_area = 0.001 m^2\n"
                         "fill_constant = %g\ngrowth_exponent = %g\ncx = %g\n"
                         "added_mass_coefficient = 0\ngrowth_by = %s\n"
                         "[lines]\ncount = 100\nstrength = %.9g N\nlength = 10 m\n"
                         "elongation = 1 %%\ndamping_ratio = 0.7\n[sim_probe]\nmode = deploy\n",
                         alt, alt, v0, ml, d_o, cd0, mc, mc, n, js[ij], cxs[icx], by[b],
                         /* k = Z P' / (L xi') = 9e4 m_c: 300 rad/s */
                         9e4 * mc * 10.0 * 0.01 / 100.0);
                sim_result *r = calloc(1, sizeof *r);
                config_system *cs;
                chain *ch;
                if (!r || simulate_text(ini, 0.0, 1e-10, r, &cs, &ch) != 0) {
                    free(r);
                    continue;
                }
                /* the snatch merges the two: the speed the filling starts at */
                double vp = NAN;
                for (size_t e = 0; e < r->n_events; e++)
                    if (strstr(r->events[e].what, "lines stretched"))
                        vp = r->events[e].v_pack_ms;
                double vl = r->st.v_s_ms, vm = (ml * vl + mc * vp) / m;
                double t_f = n * d_o / vl; /* the law's, at the load's V_s */
                double a = 2.0 * m / (rho * cds0 * vm * t_f);
                double want = chute_ludtke_ck(js[ij], a, cxs[icx]) * 0.5 * rho * vm * vm * cds0 *
                              ml / m;
                CHECK(fabs(chute_ludtke_ck(js[ij], a, 1.0) - chute_pflanz_x(js[ij], a)) < 1e-12,
                      "Ludtke with C_x = 1 is not Pflanz's X_1");
                double got = r->st.f_o_n, d = (got - want) / want;
                CHECK(fabs(d) <= 0.01, "Pflanz/Ludtke's limit, C_x %g, growth by %s, j %g, A %g: "
                      "F_o %.6g N, the closed form %.6g N (%+.3f %%)", cxs[icx], by[b], js[ij], a,
                      got, want, 100.0 * d);
                if (getenv("PFLANZ_VERBOSE"))
                    printf("  C_x %g, %s, j %g, A %.4g: F_o %.6g N, closed form %.6g N "
                           "(%+.3f %%)\n", cxs[icx], by[b], js[ij], a, got, want, 100.0 * d);
                if (fabs(d) > worst)
                    worst = fabs(d);
                chain_free(ch);
                config_free(cs);
                free(r);
            }
    printf("Pflanz's and Ludtke's limit: F_o within %.3f %% of the closed form over A 0.05 to 20, "
           "j 1 and 2, C_x 1 and 1.4, growth by time and by distance\n", 100.0 * worst);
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

    line_and_clock_models();
    pflanz_limit();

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
