/* The closed form's drift and landing (drift.h; docs/wind.md). */
#include "engine/drift.h"

#include "chuteperf/physics.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The wind at z (east, north), or -1 with why. */
static int wind_at(const drift_case *c, double z, double *e, double *n, char *err,
                   size_t errlen)
{
    if (sounding_wind(c->wind, z, e, n) == 0)
        return 0;
    const sounding_series *q = &c->wind->wind;
    if (q->n)
        snprintf(err, errlen, "no wind at %.0f m (%.0f ft) above mean sea level: the wind's "
                              "levels cover %.0f m (%.0f ft) to %.0f m (%.0f ft)",
                 z, z / 0.3048, q->z_m[0], q->z_m[0] / 0.3048, q->z_m[q->n - 1],
                 q->z_m[q->n - 1] / 0.3048);
    else
        snprintf(err, errlen, "no wind at %.0f m (%.0f ft) above mean sea level", z,
                 z / 0.3048);
    return -1;
}

/* One layer from z_hi down to z_lo: Eqn 6 at the layer's mean density (the
 * report's rho_ave, here of the layer's ends), the mean of its ends' winds
 * (exact for a wind linear in altitude, which the load descends at a
 * constant rate). */
static int layer(const drift_case *c, double z_hi, double z_lo, drift_result *r, char *err,
                 size_t errlen)
{
    double rho = 0.5 * (c->density(c->density_ctx, z_hi) + c->density(c->density_ctx, z_lo));
    if (!(rho > 0.0)) {
        snprintf(err, errlen, "no density from %.0f m to %.0f m", z_lo, z_hi);
        return -1;
    }
    double v = chute_descent_velocity(c->weight_n, c->d_o_m, c->cd0, rho);
    double dt = (z_hi - z_lo) / v;
    double e1, n1, e2, n2;
    if (wind_at(c, z_hi, &e1, &n1, err, errlen) != 0 ||
        wind_at(c, z_lo, &e2, &n2, err, errlen) != 0)
        return -1;
    r->east_m += 0.5 * (e1 + e2) * dt;
    r->north_m += 0.5 * (n1 + n2) * dt;
    r->t_descent_s += dt;
    r->layers++;
    return 0;
}

int drift_closed_form(const drift_case *c, drift_result *r, char *err, size_t errlen)
{
    memset(r, 0, sizeof *r);
    double top = c->release_altitude_m, bottom = c->landing_altitude_m;
    if (!(top >= bottom)) {
        snprintf(err, errlen, "the release is below the landing zone");
        return -1;
    }
    /* the opening phase at the release altitude's wind (the closed form
     * loses no altitude while the canopy opens: Eqn 7) */
    double e, n;
    if (wind_at(c, top, &e, &n, err, errlen) != 0)
        return -1;
    r->east_m = e * c->t_o_s;
    r->north_m = n * c->t_o_s;
    r->opening_drift_m = hypot(r->east_m, r->north_m);
    /* the layers: between the profile's levels inside the drop, one when
     * it has none there (a constant wind: Eqn 6 and 7 as the report has them) */
    const sounding_series *q = &c->wind->wind;
    double z = top;
    for (size_t i = q->n; i-- > 0;) {
        if (!(q->z_m[i] < z && q->z_m[i] > bottom) || (q->n == 1 && !c->wind->path))
            continue;
        if (layer(c, z, q->z_m[i], r, err, errlen) != 0)
            return -1;
        z = q->z_m[i];
    }
    if (top > bottom && layer(c, z, bottom, r, err, errlen) != 0)
        return -1;
    double s, co;
    sounding_sincos(c->heading_rad, &s, &co);
    r->downrange_m = r->east_m * s + r->north_m * co;
    r->crossrange_m = r->east_m * co - r->north_m * s;
    /* touchdown: Eqn 6 at the landing zone's density, and the wind there */
    double rho_lz = c->density(c->density_ctx, bottom);
    if (!(rho_lz > 0.0) || wind_at(c, bottom, &e, &n, err, errlen) != 0) {
        if (!(rho_lz > 0.0))
            snprintf(err, errlen, "no density at the landing zone");
        return -1;
    }
    r->v_vertical_ms = chute_descent_velocity(c->weight_n, c->d_o_m, c->cd0, rho_lz);
    r->v_horizontal_ms = hypot(e, n);
    r->v_landing_ms = hypot(r->v_vertical_ms, r->v_horizontal_ms);
    double m = c->load_mass_kg;
    r->energy_vertical_j = 0.5 * m * r->v_vertical_ms * r->v_vertical_ms;
    r->energy_horizontal_j = 0.5 * m * r->v_horizontal_ms * r->v_horizontal_ms;
    r->energy_j = r->energy_vertical_j + r->energy_horizontal_j;
    return 0;
}
