/* Canopy modules for the loader's checks (tests/e2e/canopy_types.sh): one good module
 * and one per defect, chosen by a -D at build time; each is built as
 * build/tests/canopies/<name>.canopy.so. */
#include <chuteperf/physics.h>
#include <chuteperf/plugin.h>

#include <math.h>
#include <stddef.h>

#ifndef MODULE_ID
#define MODULE_ID "good_module"
#endif

#if defined(COPY_MODEL)
/* A copy of Eqn 18's constants: the module must select the library's. */
static const chute_filling_model copy = {"Eqn 18", 1.873, 2.96, 0.0886, 0.3, 0.020624,
                                         0.0000264, 0.003733, 0.12237};
#define FILL_LAW CHUTE_FILL_HAAK
#define FILLING (&copy)
#elif defined(HAAK_EQN18)
#define FILL_LAW CHUTE_FILL_HAAK
#define FILLING (&chute_filling_eqn18)
#elif defined(HAAK_NULL)
#define FILL_LAW CHUTE_FILL_HAAK
#define FILLING NULL
#elif defined(LAW_UNKNOWN)
#define FILL_LAW 7
#define FILLING NULL
#else
#define FILL_LAW CHUTE_FILL_CONSTANT_N
#define FILLING NULL
#endif

#ifdef BAD_CX
#define CX 0.5
#else
#define CX 1.5
#endif

/* constants inside the old hard-coded ranges, outside the [canopy] keys'
 * (growth_exponent 0.1 to 12, drag_coefficient 0.01 to 3) */
#ifdef LOW_GROWTH
#define GROWTH 0.05
#else
#define GROWTH 2.0
#endif
#ifdef LOW_CD0
#define CD0 0.005
#else
#define CD0 0.8
#endif

#ifdef OLD_CONSTANTS
#define CONSTANTS_HDR {CHUTE_ABI_MAJOR, 1, (uint32_t)sizeof(chute_canopy_constants)}
#else
#define CONSTANTS_HDR CHUTE_ABI_HEADER(chute_canopy_constants)
#endif

#ifdef NO_SOURCE
#define CX_SOURCE NULL
#else
#define CX_SOURCE "test value"
#endif

#ifdef OTHER_CONSTANTS_ID
#define CONSTANTS_ID "someone_else"
#else
#define CONSTANTS_ID MODULE_ID
#endif

#ifndef METHOD_SYMBOL
static const chute_canopy_constants constants = {
    .hdr = CONSTANTS_HDR,
    .id = CONSTANTS_ID,
    .fill_law = FILL_LAW,
    .filling = FILLING,
    .growth_exponent = {GROWTH, "test value"},
    .cx = {CX, CX_SOURCE},
    .fill_constant = {9.0, "test value"},
    .cd0 = {CD0, "test value"},
    .reference_area = "S_o",
    .added_mass_coefficient = {NAN, "not given"},
    .projected_diameter_ratio = {NAN, "not given"},
};
#endif

#ifdef METHOD_SYMBOL
/* A deployment-method plugin's entry symbol, in a file named as a module. */
CHUTE_EXPORT const int chute_plugin_entry_v1 = 0;
#else
CHUTE_CANOPY_DEFINE(.id = MODULE_ID, .summary = "a test canopy module", .constants = &constants);
#endif
