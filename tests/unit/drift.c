/* The closed form's drift (host/engine/drift.c, docs/wind.md) against hand
 * calculations: a constant wind drifts the load by the wind times the
 * report's time down (Eqn 7's t_T, the opening phase included) exactly; a
 * layered wind by the sum over its layers of each one's mean wind times
 * the time at its own Eqn 6 rate; the landing point along and across the
 * track; the landing speed and energy. */
#include "check.h"

#include "chuteperf/physics.h"
#include "engine/drift.h"
#include "system/sounding.h"

static double ussa(void *ctx, double z)
{
    (void)ctx;
    return chute_density_ussa1976(z);
}

static drift_case base(const sounding *w)
{
    return (drift_case){.wind = w, .density = ussa, .release_altitude_m = 2438.4,
                        .landing_altitude_m = 1981.2, .t_o_s = 3.5, .weight_n = 1334.4,
                        .d_o_m = 10.67, .cd0 = 0.8, .load_mass_kg = 125.0,
                        .heading_rad = 0.0};
}

static void constant_wind(void)
{
    char err[256];
    double z = 0.0, v = 10.0, from = 1.5 * M_PI; /* from the west: toward the east */
    sounding *w = sounding_wind_layers(&z, &v, &from, 1, err, sizeof err);
    drift_case c = base(w);
    drift_result r;
    CHECK(drift_closed_form(&c, &r, err, sizeof err) == 0, "a constant wind: %s", err);
    double rho_ave = 0.5 * (chute_density_ussa1976(2438.4) + chute_density_ussa1976(1981.2));
    double v_e = chute_descent_velocity(1334.4, 10.67, 0.8, rho_ave);
    double t_t = chute_time_down(3.5, 2438.4 - 1981.2, v_e);
    CHECK_REL(r.east_m, 10.0 * t_t, 1e-14, "drift = wind x t_T");
    CHECK(fabs(r.north_m) < 1e-12, "no north drift, got %g", r.north_m);
    CHECK_REL(r.t_descent_s + 3.5, t_t, 1e-14, "the one layer's time is Eqn 7's");
    CHECK(r.layers == 1, "one layer, got %zu", r.layers);
    CHECK_REL(r.opening_drift_m, 35.0, 1e-14, "the opening phase: wind x t_o");
    /* a track toward the east: all downrange; toward the north: the east is to the right */
    c.heading_rad = M_PI / 2.0;
    drift_closed_form(&c, &r, err, sizeof err);
    CHECK_REL(r.downrange_m, 10.0 * t_t, 1e-14, "heading 90: downrange");
    CHECK(fabs(r.crossrange_m) < 1e-9, "heading 90: no crossrange, got %g", r.crossrange_m);
    c.heading_rad = 0.0;
    drift_closed_form(&c, &r, err, sizeof err);
    CHECK_REL(r.crossrange_m, 10.0 * t_t, 1e-14, "heading 0: the east is right of the track");
    c.heading_rad = M_PI;
    drift_closed_form(&c, &r, err, sizeof err);
    CHECK_REL(r.crossrange_m, -10.0 * t_t, 1e-14, "heading 180: the east is left");
    /* touchdown: Eqn 6 at the landing zone, the wind's 10 m/s */
    double v_lz = chute_descent_velocity(1334.4, 10.67, 0.8, chute_density_ussa1976(1981.2));
    CHECK_REL(r.v_vertical_ms, v_lz, 1e-15, "vertical landing speed");
    CHECK_REL(r.v_horizontal_ms, 10.0, 1e-15, "horizontal landing speed");
    CHECK_REL(r.v_landing_ms, sqrt(v_lz * v_lz + 100.0), 1e-15, "landing speed");
    CHECK_REL(r.energy_j, 0.5 * 125.0 * (v_lz * v_lz + 100.0), 1e-14, "landing energy");
    CHECK_REL(r.energy_horizontal_j, 0.5 * 125.0 * 100.0, 1e-14, "its horizontal part");
    sounding_free(w);
}

static void layered_wind(void)
{
    char err[256];
    /* toward the north, 4 m/s at 2000 m rising to 12 m/s at 2400 m, 20 at 3000 m */
    double z[] = {1900.0, 2100.0, 2300.0, 3000.0}, v[] = {4.0, 6.0, 10.0, 20.0};
    double from[] = {M_PI, M_PI, M_PI, M_PI};
    sounding *w = sounding_wind_layers(z, v, from, 4, err, sizeof err);
    drift_case c = base(w);
    drift_result r;
    CHECK(drift_closed_form(&c, &r, err, sizeof err) == 0, "a layered wind: %s", err);
    /* by hand: the layers 2438.4-2300, 2300-2100, 2100-1981.2 */
    double edge[] = {2438.4, 2300.0, 2100.0, 1981.2};
    double wind_at[4];
    wind_at[0] = 10.0 + (2438.4 - 2300.0) / 700.0 * 10.0;
    wind_at[1] = 10.0;
    wind_at[2] = 6.0;
    wind_at[3] = 4.0 + (1981.2 - 1900.0) / 200.0 * 2.0;
    double want = wind_at[0] * 3.5, t = 0.0;
    for (int i = 0; i < 3; i++) {
        double rho = 0.5 * (chute_density_ussa1976(edge[i]) + chute_density_ussa1976(edge[i + 1]));
        double dt = (edge[i] - edge[i + 1]) / chute_descent_velocity(1334.4, 10.67, 0.8, rho);
        want += 0.5 * (wind_at[i] + wind_at[i + 1]) * dt;
        t += dt;
    }
    CHECK_REL(r.north_m, want, 1e-13, "the sum over the layers");
    CHECK_REL(r.t_descent_s, t, 1e-13, "the layers' time");
    CHECK(r.layers == 3, "three layers, got %zu", r.layers);
    CHECK(fabs(r.east_m) < 1e-9, "no east drift, got %g", r.east_m);
    /* a wind that does not reach the release altitude is an error */
    c.release_altitude_m = 3100.0;
    CHECK(drift_closed_form(&c, &r, err, sizeof err) == -1, "above the profile: refused");
    CHECK_CONTAINS(err, "no wind at 3100 m", "above the profile");
    sounding_free(w);
}

int main(void)
{
    constant_wind();
    layered_wind();
    return check_summary("drift");
}
