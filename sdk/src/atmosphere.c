/* US Standard Atmosphere 1976, density against geometric altitude.
 * Below 32 km it is identical to the 1962 standard the report uses
 * (AFFDL-TR-66-103, Section I: true-airspeed conditions at 6,500 to 20,000 ft). */
#include "chuteperf/physics.h"

#include <math.h>
#include <stddef.h>

/* Constants of the 1976 standard. */
#define EARTH_RADIUS_M 6356766.0    /* r_0, for geopotential altitude */
#define GAS_CONSTANT_AIR CHUTE_GAS_CONSTANT_AIR /* R* / M_0, J/(kg K) */
#define G0_M_OVER_R 0.0341631947    /* g_0 M_0 / R*, K/m */

/* Base geopotential altitude (m) and lapse rate (K/m) of each layer. */
static const double layer_base_m[] = {0.0, 11000.0, 20000.0, 32000.0,
                                      47000.0, 51000.0, 71000.0, 84852.0};
static const double layer_lapse[] = {-0.0065, 0.0, 0.001, 0.0028,
                                     0.0, -0.0028, -0.002};
#define LAYERS 7

/* Temperature (K) and pressure (Pa) at geopotential height hp within layer i,
 * given the layer's base values. */
static void layer_state(int i, double t_base, double p_base, double hp,
                        double *t, double *p)
{
    double dh = hp - layer_base_m[i];
    double lapse = layer_lapse[i];
    if (lapse == 0.0) {
        *t = t_base;
        *p = p_base * exp(-G0_M_OVER_R * dh / t_base);
    } else {
        *t = t_base + lapse * dh;
        *p = p_base * pow(t_base / *t, G0_M_OVER_R / lapse);
    }
}

double chute_density_ussa1976(double altitude_m)
{
    return chute_atmosphere_ussa1976(altitude_m, NULL, NULL);
}

double chute_atmosphere_ussa1976(double altitude_m, double *t_k, double *p_pa)
{
    if (!(altitude_m >= CHUTE_ATMOSPHERE_MIN_M && altitude_m <= CHUTE_ATMOSPHERE_MAX_M)) {
        if (t_k)
            *t_k = NAN;
        if (p_pa)
            *p_pa = NAN;
        return NAN;
    }
    double hp = EARTH_RADIUS_M * altitude_m / (EARTH_RADIUS_M + altitude_m);
    double t = 288.15, p = 101325.0;
    int i = 0;
    /* Walk up the layers, carrying base temperature and pressure. */
    while (i < LAYERS - 1 && hp > layer_base_m[i + 1]) {
        layer_state(i, t, p, layer_base_m[i + 1], &t, &p);
        i++;
    }
    double tl, pl;
    layer_state(i, t, p, hp, &tl, &pl);
    if (t_k)
        *t_k = tl;
    if (p_pa)
        *p_pa = pl;
    return pl / (GAS_CONSTANT_AIR * tl);
}
