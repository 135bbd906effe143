/* Example chuteperf canopy module: `triconical`, a canopy type the host does
 * not build in.
 *
 * A canopy module has no code the host calls: it names the filling law of
 * libchuteperf that applies to the canopy and gives the canopy's constants,
 * each with its source.  Knacke's tables (Parachute Recovery Systems Design
 * Manual, NWC TP 6575, 1991) give the triconical canopy a C_D0 of
 * 0.80-0.96 on S_o, C_x = 1.8 and j = 2, but no fill constant: the module
 * says "not given", and a system file of this type must give
 * `[canopy] fill_constant`.
 *
 *     [canopy]
 *     type = triconical
 *     fill_constant = 10
 *
 * Build it against the installed SDK with the Makefile beside this file; it
 * is loaded from triconical.canopy.so in a plugin search directory
 * (CHUTEPERF_PLUGIN_PATH).
 */
#include <chuteperf/plugin.h>

#include <math.h>

#define KNACKE "Knacke 1991, Table 5-1"

static const chute_canopy_constants triconical = {
    .hdr = CHUTE_ABI_HEADER(chute_canopy_constants),
    .id = "triconical",
    .fill_law = CHUTE_FILL_CONSTANT_N, /* t_f = n D_o / V_s */
    .filling = NULL,                   /* only Haak's law takes a model */
    .growth_exponent = {2.0, "Knacke 1991, Fig. 5-51"},
    .cx = {1.8, KNACKE},
    .fill_constant = {NAN, "Knacke 1991 gives no fill constant for the triconical canopy"},
    .cd0 = {0.88, KNACKE ": 0.80-0.96 as printed; the midpoint"},
    .reference_area = "S_o = pi D_o^2 / 4, the nominal area: Knacke's C_D0 and C_x refer to it",
    .added_mass_coefficient = {NAN, "not in Knacke 1991's tables"},
    .projected_diameter_ratio = {NAN, "not in Knacke 1991's tables"},
};

CHUTE_CANOPY_DEFINE(.id = "triconical",
                    .summary = "triconical (solid cloth): t_f = n D_o / V_s, n from the file",
                    .constants = &triconical);
