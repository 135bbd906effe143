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
    double limit; /* sum num/den1, NaN until asked for (filling_limit) */
    double slope_per_speed; /* sum num R/M: the residual's slope at 0 is V_s times it */
} chute_filling_cache;

/* The workspace's caches, one per recent altitude (or mass, or canopy), the
 * oldest replaced: the cases of a few altitudes, taken in any order (a
 * paired file, a sweep), each compute their terms once. */
#define CHUTE_FILLING_SLOTS 4
/* What depends on the model alone, at the nodes: the node T, the numerator
 * w (a2 T^2 + a1 T + a0), and k_n T + k_0 (M(T) = M + rho D_o^3 that). */
typedef struct chute_filling_nodes {
    const void *model; /* NULL: none yet */
    double t[CHUTE_GL_POINTS], num[CHUTE_GL_POINTS], k_t[CHUTE_GL_POINTS];
} chute_filling_nodes;
#define CHUTE_FILLING_MODELS 2
typedef struct chute_filling_memo {
    chute_filling_cache slot[CHUTE_FILLING_SLOTS];
    unsigned next; /* the slot replaced next */
    chute_filling_nodes nodes[CHUTE_FILLING_MODELS];
    unsigned next_nodes;
} chute_filling_memo;

/* The workspace's caches (chute_filling_time's; not exported). */
__attribute__((visibility("hidden"))) chute_filling_memo *
chute_workspace_filling_memo(chute_workspace *ws);

#endif
