/* What libchuteperf's sources share and no plugin sees: not installed, not
 * exported. */
#ifndef CHUTEPERF_INTERNAL_H
#define CHUTEPERF_INTERNAL_H

#include "chuteperf/physics.h"

/* The parts of the integrand that do not depend on V_s, kept in
 * a workspace from one case to the next (the cases of one altitude share
 * them): the inputs they were made from, and M(T_i)/R, den1 and num. */
typedef struct chute_filling_cache {
    int valid;
    const void *model;
    double total_mass_kg, rho_kgm3, d_o_m, cds_max_m2, cds_load_m2;
    double m_over_r[CHUTE_GL_POINTS];
    double num[CHUTE_GL_POINTS];
    double den1[CHUTE_GL_POINTS];
    double limit; /* sum num/den1 */
} chute_filling_cache;

/* The workspace's cache (chute_filling_time's; not exported). */
__attribute__((visibility("hidden"))) chute_filling_cache *
chute_workspace_filling_cache(chute_workspace *ws);

#endif
