/* Where the load lands, by the closed form: the drift of the descent by
 * the ballistic-wind method (each layer's wind times the time the load
 * spends in it at that layer's Eqn 6 rate of descent), plus the opening
 * phase at the release altitude's wind; the landing point along and across
 * the aircraft's ground track; the landing speed and energy (docs/wind.md). */
#ifndef CHUTEPERF_DRIFT_H
#define CHUTEPERF_DRIFT_H

#include "system/sounding.h"

#include <stddef.h>

typedef struct drift_case {
    const sounding *wind;   /* the wind profile (its wind series) */
    double (*density)(void *ctx, double altitude_m); /* the system's atmosphere */
    void *density_ctx;
    double release_altitude_m, landing_altitude_m; /* MSL */
    double t_o_s;        /* release to full open (the opening phase) */
    double weight_n;     /* W_total of Eqn 6: load and parachute */
    double d_o_m, cd0;   /* Eqn 6's D_o and C_Do */
    double load_mass_kg; /* what lands: the load */
    double heading_rad;  /* the aircraft's ground track, true */
} drift_case;

typedef struct drift_result {
    double east_m, north_m;           /* the landing point from the release point */
    double downrange_m, crossrange_m; /* along the track; right of it */
    double opening_drift_m;           /* of which the opening phase's, horizontal */
    double t_descent_s;               /* the layers' time, full open to touchdown */
    size_t layers;
    double v_vertical_ms, v_horizontal_ms, v_landing_ms; /* at touchdown */
    double energy_j, energy_vertical_j, energy_horizontal_j;
} drift_result;

/* 0, or -1 with why in err (a density outside the atmosphere, a wind that
 * does not cover the drop). */
int drift_closed_form(const drift_case *c, drift_result *r, char *err, size_t errlen);

#endif
