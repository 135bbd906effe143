/* The simulation's opening force against a second model of the same
 * opening: the load and the canopy one body from line stretch (rigid lines,
 * the snatch plastic), the same drag-area law on the same filling clock
 * (the stage kit's chute_growth_law and chute_fill_clock over the canopy
 * type's law's t_f at the load's speed at line stretch), the same enclosed
 * air (chute_sim_air_mass), gravity, the atmosphere along the path,
 * integrated here by RK4 at a fixed step.  Its F_o, the largest force the
 * lines put on the load from line stretch to the end of the opening, and
 * simulate's (the elastic lines) agree within 15 % at every case of the
 * T-10, T-10 reserve, HALO, G-12D platform and low-altitude cargo files
 * (docs/simulation.md gives each difference and its cause), and for the
 * T-10 at 150, 250 and 350 lb, whose F_o rises with the weight.
 *
 * usage: test_rigid_lines PLUGIN_PATH REPO_ROOT */
#include "check.h"

#include "chuteperf/physics.h"
#include "chuteperf/stage.h"

#include "engine/chain.h"
#include "system/config.h"
#include "plugins/loader.h"
#include "engine/simulate.h"
#include "output/sim_history.h"
#include "system/units.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static units *u;
static loader *ld;

typedef struct body {
    double x, z, vx, vz, s; /* position, velocity, the distance flown */
} body;

typedef struct model {
    chain *ch;
    const chute_system *sys;
    double ml, mc, cds1, g;
    chute_growth_law law;
    chute_fill_clock clock;
} model;

static double rigid_ratio(double t, void *ctx)
{
    return chute_growth_ratio(ctx, t, NULL);
}

/* The body's rates and the lines' force on the load. */
static void rates(const model *m, const body *b, body *d, double *tension, double *theta)
{
    double v = hypot(b->vx, b->vz), rho = chain_system_density(m->ch, b->z);
    double dt_ds, th = chute_fill_clock_time(&m->clock, b->s, &dt_ds), dr;
    double r = chute_growth_ratio(&m->law, th, &dr), per;
    double air = chute_sim_air_mass(m->sys, rho, r, &per);
    double air_rate = per * dr * dt_ds * v;
    double kl = 0.5 * rho * v * m->sys->load_drag_area_m2, kc = 0.5 * rho * v * r * m->cds1;
    double inertia = m->ml + m->mc + air;
    double ax = (-(kl + kc) * b->vx - air_rate * b->vx) / inertia;
    double az = (-(kl + kc) * b->vz - air_rate * b->vz - (m->ml + m->mc) * m->g) / inertia;
    d->x = b->vx;
    d->z = b->vz;
    d->vx = ax;
    d->vz = az;
    d->s = v;
    /* the load: m_l a = its weight and drag plus the lines' pull */
    double tx = m->ml * ax + kl * b->vx, tz = m->ml * az + m->ml * m->g + kl * b->vz;
    *tension = hypot(tx, tz);
    *theta = th;
}

static body step(const body *b, const body *d, double h)
{
    return (body){b->x + h * d->x, b->z + h * d->z, b->vx + h * d->vx, b->vz + h * d->vz,
                  b->s + h * d->s};
}

/* One case: the rigid lines' F_o, from the simulation's state at line
 * stretch (its history there); the simulation's own F_o into *sim. */
static double rigid_case(const char *path, const char *set, double alt, double v0, double *sim)
{
    char err[2048];
    config_set sets[1] = {{set, "--set"}};
    config_system *cs = config_load_with(path, NULL, sets, set ? 1 : 0, u, ld, err, sizeof err);
    CHECK(cs != NULL, "%s: %s", path, err);
    if (!cs)
        return NAN;
    chain *ch = chain_new(cs, err, sizeof err);
    CHECK(ch != NULL, "%s: %s", path, err);
    if (!ch) {
        config_free(cs);
        return NAN;
    }
    char *rows = NULL;
    size_t len = 0;
    FILE *h = open_memstream(&rows, &len);
    sim_history_csv hc = {h, UNITS_SI};
    sim_options o = {.rel_tol = 1e-10, .abs_tol = 1e-9, .gravity_ms2 = NAN,
                     .history = sim_history_row, .history_ctx = &hc};
    sim_result *r = calloc(1, sizeof *r);
    double land = alt - cs->height_above_ground_m;
    int rc = r ? sim_case(ch, cs, alt, land, v0, &o, r, err, sizeof err) : CHUTE_ERR_MEMORY;
    fclose(h);
    CHECK(rc == CHUTE_OK, "%s: simulate: %s", path, err);
    double ref = NAN;
    if (rc == CHUTE_OK) {
        *sim = r->st.f_o_n;
        /* the history's row at line stretch */
        double t_ls = r->st.t_dt_s, c[14] = {0};
        int found = 0;
        for (char *line = strtok(rows, "\n"); line && !found; line = strtok(NULL, "\n")) {
            char *p = line;
            for (int k = 0; k < 14; k++) {
                c[k] = strtod(p, &p);
                if (*p == ',')
                    p++;
            }
            found = c[0] >= t_ls - 1e-9;
        }
        CHECK(found, "%s: no history row at line stretch", path);
        const chute_system *sys = &cs->system;
        model m = {.ch = ch, .sys = sys, .g = CHUTE_G0};
        m.ml = sys->load_mass_kg + sys->parachute_mass_kg - sys->canopy_mass_kg;
        m.mc = sys->canopy_mass_kg;
        m.cds1 = sys->cd0 * CHUTE_PI * sys->nominal_diameter_m * sys->nominal_diameter_m / 4.0;
        /* the plastic snatch: momentum kept */
        body b = {c[1], c[2], (m.ml * c[10] + m.mc * c[12]) / (m.ml + m.mc),
                  (m.ml * c[11] + m.mc * c[13]) / (m.ml + m.mc), 0.0};
        double v_ls = hypot(c[10], c[11]), rho0 = chain_system_density(ch, c[2]), t_f;
        chute_workspace *ws = chute_workspace_new();
        chute_canopy_fill fill;
        chute_canopy_fill_init(&fill, sys);
        rc = chute_system_filling_time(ws, &fill, sys, rho0, v_ls, &t_f, err, sizeof err);
        chute_workspace_free(ws);
        CHECK(rc == CHUTE_OK, "%s: t_f: %s", path, err);
        const chute_canopy_constants *k = sys->canopy;
        rc = rc == CHUTE_OK ? chute_growth_law_init(&m.law, sys->pack_drag_area_m2 / m.cds1,
                                                    k->growth_exponent.value, k->cx.value, t_f)
                            : rc;
        CHECK(rc == CHUTE_OK, "%s: no drag-area law", path);
        double kpm = rho0 * m.cds1 / (2.0 * (sys->load_mass_kg + sys->parachute_mass_kg));
        if (rc == CHUTE_OK && chute_fill_clock_init(&m.clock, rigid_ratio, &m.law,
                                                    m.law.t_x + m.law.t_k, v_ls, kpm) ==
                                  CHUTE_OK) {
            const double hstep = 2e-4;
            double end = m.law.t_x + m.law.t_k, tension, theta = 0.0;
            ref = 0.0;
            for (int i = 0; i < 10000000 && theta < end; i++) {
                body k1, k2, k3, k4, tmp;
                rates(&m, &b, &k1, &tension, &theta);
                if (tension > ref)
                    ref = tension;
                tmp = step(&b, &k1, hstep / 2);
                rates(&m, &tmp, &k2, &tension, &theta);
                tmp = step(&b, &k2, hstep / 2);
                rates(&m, &tmp, &k3, &tension, &theta);
                tmp = step(&b, &k3, hstep);
                rates(&m, &tmp, &k4, &tension, &theta);
                b = (body){b.x + hstep / 6 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x),
                           b.z + hstep / 6 * (k1.z + 2 * k2.z + 2 * k3.z + k4.z),
                           b.vx + hstep / 6 * (k1.vx + 2 * k2.vx + 2 * k3.vx + k4.vx),
                           b.vz + hstep / 6 * (k1.vz + 2 * k2.vz + 2 * k3.vz + k4.vz),
                           b.s + hstep / 6 * (k1.s + 2 * k2.s + 2 * k3.s + k4.s)};
                rates(&m, &b, &k1, &tension, &theta);
                if (tension > ref)
                    ref = tension;
            }
        }
    }
    free(rows);
    free(r);
    chain_free(ch);
    config_free(cs);
    return ref;
}


int main(int argc, char **argv)
{
    chute_numerics_init();
    if (argc != 3) {
        fprintf(stderr, "usage: test_rigid_lines PLUGIN_PATH REPO_ROOT\n");
        return 2;
    }
    setenv("CHUTEPERF_PLUGIN_PATH", argv[1], 1);
    char err[2048];
    u = units_open(err, sizeof err);
    ld = u ? loader_new(NULL, err, sizeof err) : NULL;
    if (!ld) {
        fprintf(stderr, "test_rigid_lines: %s\n", err);
        return 2;
    }
    static const char *const files[] = {"conf/systems/t10.ini", "conf/systems/t10-reserve.ini",
                                        "conf/systems/halo.ini", "conf/systems/g12d-platform.ini",
                                        "conf/examples/cargo-low-altitude.ini"};
    for (size_t f = 0; f < sizeof files / sizeof files[0]; f++) {
        char path[1024];
        snprintf(path, sizeof path, "%s/%s", argv[2], files[f]);
        config_system *cs = config_load(path, u, ld, err, sizeof err);
        CHECK(cs != NULL, "%s: %s", path, err);
        if (!cs)
            continue;
        size_t n = config_case_count(cs);
        double worst = 0.0, lo = INFINITY, hi = -INFINITY;
        for (size_t k = 0; k < n; k++) {
            double alt, land, v0, sim = NAN;
            config_case_at(cs, k, &alt, &land, &v0);
            double ref = rigid_case(path, NULL, alt, v0, &sim), d = sim / ref - 1.0;
            CHECK(fabs(d) <= 0.15, "%s at %.0f ft, %.1f kt: simulate's F_o %.1f lbf, the rigid "
                  "lines' %.1f lbf (%+.1f %%)", files[f], alt / 0.3048, v0 * 3600.0 / 1852.0,
                  sim / 4.4482216152605, ref / 4.4482216152605, 100.0 * d);
            if (fabs(d) > worst)
                worst = fabs(d);
            lo = fmin(lo, d);
            hi = fmax(hi, d);
        }
        printf("%s: simulate's F_o %+.1f to %+.1f %% of the rigid lines' over %zu cases\n",
               files[f], 100.0 * lo, 100.0 * hi, n);
        config_free(cs);
    }
    /* the T-10's F_o rises with the jumper's weight, in both models */
    char path[1024];
    snprintf(path, sizeof path, "%s/conf/systems/t10.ini", argv[2]);
    const char *const weights[] = {"load.weight=150 lb", "load.weight=250 lb",
                                   "load.weight=350 lb"};
    double last_sim = 0.0, last_ref = 0.0;
    for (int w = 0; w < 3; w++) {
        double sim = NAN, ref = rigid_case(path, weights[w], 6500 * 0.3048, 120 * 1852.0 / 3600.0,
                                           &sim);
        CHECK(sim > last_sim && ref > last_ref, "T-10 %s: F_o %.1f lbf (rigid %.1f) does not "
              "rise with the weight", weights[w], sim / 4.4482216152605, ref / 4.4482216152605);
        CHECK(fabs(sim / ref - 1.0) <= 0.15, "T-10 %s: %.1f lbf against the rigid lines' %.1f",
              weights[w], sim / 4.4482216152605, ref / 4.4482216152605);
        printf("T-10 at 6500 ft, 120 kt, %s: F_o %.0f lbf, rigid lines %.0f lbf\n", weights[w] + 12,
               sim / 4.4482216152605, ref / 4.4482216152605);
        last_sim = sim;
        last_ref = ref;
    }
    loader_free(ld);
    units_close(u);
    return check_summary("test_rigid_lines");
}
