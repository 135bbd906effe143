/* chuteperf plugin ABI 1.2: a canopy type's laws and constants with their
 * sources, and canopy modules, the second kind of shared object, which give
 * them.  Included by <chuteperf/plugin.h>; a stage reads the system's
 * resolved copy (chute_system.canopy, <chuteperf/system.h>). */
#include "chuteperf/plugin.h"

#ifndef CHUTEPERF_SDK_CANOPY_H
#define CHUTEPERF_SDK_CANOPY_H

#if CHUTE_TARGET_MINOR >= 2

/* A constant of a canopy type and where it comes from.  value NaN: the
 * literature gives none, and `source` says so; a method that needs it then
 * fails unless the system file gives it. */
typedef struct chute_constant {
    double value;       /* SI, or dimensionless */
    const char *source; /* one line, no trailing full stop: "Knacke 1991, Table 5-1" */
} chute_constant;

/* How a canopy type fills under finite-mass conditions. */
typedef enum chute_fill_law {
    CHUTE_FILL_NONE = 0,       /* no finite-mass law: `inflation` with mass = infinite only */
    CHUTE_FILL_HAAK = 1,       /* Haak's filling equation (Eqns 3, 18) with the constants
                                  of `filling` (chute_filling_eqn3, chute_filling_eqn18) */
    CHUTE_FILL_CONSTANT_N = 2, /* t_f = n D_o / V_s, n the fill constant (Knacke 1991,
                                  5.5: for 150-500 ft/s) */
    CHUTE_FILL_LAW_COUNT_
} chute_fill_law;

struct chute_filling_model; /* <chuteperf/physics.h> */

/* What a canopy type gives the stages: the laws that depend on the canopy and
 * their constants, each with its source.  A canopy module holds one; the
 * host gives stages a copy resolved for the system (the file's overrides
 * applied, their sources naming the file's line): chute_system.canopy. */
typedef struct chute_canopy_constants {
    chute_abi_header hdr;
    const char *id;        /* the canopy type (the module's id) */
    int fill_law;          /* chute_fill_law */
    const struct chute_filling_model *filling; /* CHUTE_FILL_HAAK: the equation's
                                                  constants; otherwise NULL */
    chute_constant growth_exponent; /* j: the drag area grows as (C_D S)_0 (t/t_f)^j */
    chute_constant cx;              /* C_x: opening-force coefficient at infinite mass */
    chute_constant fill_constant;   /* n = V_s t_f / D_o */
    chute_constant cd0;             /* a typical C_D0, on reference_area */
    const char *reference_area;     /* the area its coefficients refer to */
    chute_constant added_mass_coefficient; /* k_a of the enclosed air mass
                                              m_a = k_a rho (pi / 6) D_p^3 */
    chute_constant projected_diameter_ratio; /* D_p / D_o of the inflated canopy */
} chute_canopy_constants;

#define CHUTE_CANOPY_CONSTANTS_SIZE_1_2 \
    CHUTE_SIZE_THROUGH(chute_canopy_constants, projected_diameter_ratio)

/* A canopy module is a shared object `<id>.canopy.so`, in the directories
 * deployment-method plugins are searched in, that exports exactly one data
 * symbol, `chute_canopy_entry_v1`, of type `chute_canopy_module`, declared
 * with CHUTE_CANOPY_DEFINE.  It has no code the host calls: it names the
 * filling law of libchuteperf that applies and gives the canopy's constants,
 * each with its source, which are its parameter table ([canopy]
 * growth_exponent, cx and fill_constant override them in a system file).
 * `[canopy] type = <id>` selects it.  The host checks it as it checks a
 * method plugin (the entry symbol's size, every pointer inside the module's
 * own segments, strings terminated and clean), and then its constants:
 *   - `constants->id` equals `id`, which equals the file name without
 *     ".canopy.so" and is not a built-in canopy type's;
 *   - `fill_law` is one of chute_fill_law; for CHUTE_FILL_HAAK `filling` is
 *     one of libchuteperf's models (&chute_filling_eqn3 or
 *     &chute_filling_eqn18: a module selects the library's equations, it
 *     does not copy them), for the other laws NULL;
 *   - each value is NaN ("not given", with a source saying so) or within
 *     its range: growth_exponent (0, 12], cx [1, 5], fill_constant (0, 30],
 *     cd0 (0, 3], added_mass_coefficient [0, 10],
 *     projected_diameter_ratio (0, 2]; every source is one non-empty line. */
typedef struct chute_canopy_module {
    chute_abi_header hdr;
    const char *id;      /* [a-z0-9_]+ */
    const char *summary; /* one line, shown by `chuteperf list` */
    const chute_canopy_constants *constants;
} chute_canopy_module;

#define CHUTE_CANOPY_MODULE_SIZE_1_2 CHUTE_SIZE_THROUGH(chute_canopy_module, constants)

/* The one symbol a canopy module exports. */
#define CHUTE_CANOPY_ENTRY chute_canopy_entry_v1

/* Declares the module, as CHUTE_PLUGIN_DEFINE declares a plugin:
 *     static const chute_canopy_constants disk_gap_band = {
 *         CHUTE_ABI_HEADER(chute_canopy_constants), "disk_gap_band",
 *         CHUTE_FILL_CONSTANT_N, NULL, {2.0, "..."}, ...};
 *     CHUTE_CANOPY_DEFINE(.id = "disk_gap_band", .summary = "...",
 *                         .constants = &disk_gap_band);                  */
#define CHUTE_CANOPY_DEFINE(...)                                                      \
    CHUTE_EXPORT const chute_canopy_module CHUTE_CANOPY_ENTRY = {                     \
        .hdr = CHUTE_ABI_HEADER(chute_canopy_module), __VA_ARGS__}

#endif /* CHUTE_TARGET_MINOR >= 2 */

#endif /* CHUTEPERF_SDK_CANOPY_H */
