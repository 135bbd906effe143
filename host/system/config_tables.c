/* The host's own sections: their parameter tables (the keys of each, with
 * their kinds, units, ranges and fields), their notes and summaries for
 * describe and new, and the keys of [strength]'s members. */
#include "system/config_tables_internal.h"

#include "system/materials.h"

#include "plugins/canopy.h"

#include "chuteperf/physics.h"

#include <stddef.h>
#include <string.h>

/* ---- The host's own sections ------------------------------------------- */

#define SYS_OFF(field) offsetof(chute_system, field)

#define CS_OFF(field) offsetof(config_system, field)

static const chute_param load_table[] = {
    {"weight", "weight of the suspended load, W_b (a mass: lb, kg; or a force: lbf, N)",
     CHUTE_PARAM_REAL, CHUTE_DIM_MASS, CHUTE_PARAM_REQUIRED, 1e-3, 1e7, 0, NULL,
     SYS_OFF(load_mass_kg)},
    {"drag_area", "drag area of the suspended load, (C_D S)_b", CHUTE_PARAM_REAL,
     CHUTE_DIM_AREA, CHUTE_PARAM_REQUIRED, 0, 1e4, 0, NULL, SYS_OFF(load_drag_area_m2)},
    CHUTE_PARAM_END};

static const char *const growth_by_choices[] = {"distance", "time", NULL};

static const chute_param canopy_table[] = {
    {"type", "canopy type: its filling law and constants (extended_skirt, hemispherical: "
             "Eqn 3; flat_circular: Eqn 18; ringslot: infinite mass only; the others: "
             "t_f = n D_o / V_s), or a canopy module's (<type>.canopy.so); `chuteperf "
             "describe canopy:<type>` gives its constants",
     CONFIG_PARAM_CANOPY, CHUTE_DIM_NONE, CHUTE_PARAM_REQUIRED, 0, CANOPY_TYPES - 1, 0,
     canopy_type_ids, 0},
    {"nominal_diameter", "nominal canopy diameter, D_o = sqrt(4 S_o / pi)", CHUTE_PARAM_REAL,
     CHUTE_DIM_LENGTH, CHUTE_PARAM_REQUIRED, 0.01, 1000, 0, NULL, CS_OFF(system.nominal_diameter_m)},
    {"drag_coefficient", "drag coefficient on the surface area S_o, C_Do", CHUTE_PARAM_REAL,
     CHUTE_DIM_NONE, CHUTE_PARAM_REQUIRED, CANOPY_RANGE_CD0, 0, NULL, CS_OFF(system.cd0)},
    {"canopy_weight", "weight of the canopy only, W_c", CHUTE_PARAM_REAL, CHUTE_DIM_MASS,
     CHUTE_PARAM_REQUIRED, 1e-4, 1e6, 0, NULL, CS_OFF(system.canopy_mass_kg)},
    {"parachute_weight", "weight of the complete parachute, W_p", CHUTE_PARAM_REAL,
     CHUTE_DIM_MASS, CHUTE_PARAM_REQUIRED, 1e-4, 1e6, 0, NULL, CS_OFF(system.parachute_mass_kg)},
    {"pack_drag_area", "drag area of the deployment bag or uninflated canopy, (C_D S)_c",
     CHUTE_PARAM_REAL, CHUTE_DIM_AREA, CHUTE_PARAM_REQUIRED, 0, 1e4, 0, NULL,
     CS_OFF(system.pack_drag_area_m2)},
    {"k_factor", "dimensionless factor K of the opening force, Eqn 4 (finite mass; an "
                 "extraction chute gives x K in [inflation])",
     CHUTE_PARAM_REAL, CHUTE_DIM_NONE, CHUTE_PARAM_OPTIONAL, 0.01, 10, 0, NULL,
     CS_OFF(system.k_factor)},
    {"fill_constant", "fill constant n = V_s t_f / D_o of a canopy type that fills by t_f = "
                      "n D_o / V_s, in place of the type's (published values 4 to 14)",
     CHUTE_PARAM_REAL, CHUTE_DIM_NONE, CHUTE_PARAM_OPTIONAL, CANOPY_RANGE_FILL_CONSTANT, 0, NULL,
     CS_OFF(canopy_fill_constant)},
    {"growth_exponent", "exponent j of the drag-area growth (C_D S)_0 (t/t_f)^j, in place of the "
                        "type's, for the opening-force methods beside Eqn 4 (1: slotted, 2: "
                        "solid cloth, Knacke Fig. 5-51)",
     CHUTE_PARAM_REAL, CHUTE_DIM_NONE, CHUTE_PARAM_OPTIONAL, CANOPY_RANGE_GROWTH_EXPONENT, 0, NULL,
     CS_OFF(canopy_growth_exponent)},
    {"cx", "opening-force coefficient at infinite mass C_x, in place of the type's, for the "
           "opening-force methods beside Eqn 4 (1.05 to 1.8, Knacke Tables 5-1, 5-2)",
     CHUTE_PARAM_REAL, CHUTE_DIM_NONE, CHUTE_PARAM_OPTIONAL, CANOPY_RANGE_CX, 0, NULL,
     CS_OFF(canopy_cx)},
    {"added_mass_coefficient", "k_a of the air the canopy encloses and carries, m_a = k_a rho "
                               "(pi / 6) D_p^3 (simulate), in place of the type's",
     CHUTE_PARAM_REAL, CHUTE_DIM_NONE, CHUTE_PARAM_OPTIONAL, CANOPY_RANGE_ADDED_MASS, 0, NULL,
     CS_OFF(canopy_added_mass)},
    {"projected_diameter_ratio", "D_p / D_o of the inflated canopy (simulate: the enclosed "
                                 "air), in place of the type's",
     CHUTE_PARAM_REAL, CHUTE_DIM_NONE, CHUTE_PARAM_OPTIONAL,
     CANOPY_RANGE_PROJECTED_DIAMETER_RATIO, 0, NULL, CS_OFF(canopy_dp_ratio)},
    {"growth_by", "what drives the drag area's growth in simulate: distance (the distance the "
                  "canopy flies through the air, over V_s: a canopy fills over a distance) or "
                  "time (the clock, as Pflanz's and Haak's closed forms assume)",
     CHUTE_PARAM_ENUM, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, 0, 1, 0, growth_by_choices,
     CS_OFF(system.growth_by)},
    CHUTE_PARAM_END};

static const chute_param lines_table[] = {
    {"count", "number of suspension lines, Z", CHUTE_PARAM_INT, CHUTE_DIM_NONE,
     CHUTE_PARAM_REQUIRED, 1, 10000, 0, NULL, CS_OFF(system.line_count)},
    {"strength", "breaking strength of one suspension line, P'", CHUTE_PARAM_REAL,
     CHUTE_DIM_FORCE, CHUTE_PARAM_REQUIRED, 1e-3, 1e8, 0, NULL, CS_OFF(system.line_strength_n)},
    {"length", "suspension line length, L_s", CHUTE_PARAM_REAL, CHUTE_DIM_LENGTH,
     CHUTE_PARAM_REQUIRED, 0.01, 1000, 0, NULL, CS_OFF(system.line_length_m)},
    {"elongation", "elongation of the lines at rated strength, xi' (\"32 %\")",
     CHUTE_PARAM_REAL, CHUTE_DIM_NONE, CHUTE_PARAM_REQUIRED, 1e-4, 2, 0, NULL,
     CS_OFF(system.line_elongation)},
    {"riser_length", "riser length L_R, added to the lines during deployment",
     CHUTE_PARAM_REAL, CHUTE_DIM_LENGTH, CHUTE_PARAM_DEFAULT, 0, 1000, 0, NULL,
     CS_OFF(system.riser_length_m)},
    {"riser_elongation", "elongation of the risers at their rated strength, xi'_riser",
     CHUTE_PARAM_REAL, CHUTE_DIM_NONE, CHUTE_PARAM_OPTIONAL, 1e-4, 2, 0, NULL,
     CS_OFF(system.riser_elongation)},
    {"material", "the lines' material, for the energy a snatch loses in them (simulate): its "
                 "hysteresis sets the lines' damping (custom: give hysteresis or damping_ratio)",
     CHUTE_PARAM_ENUM, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, 0, LINE_MATERIALS - 1, 0,
     line_material_ids, CS_OFF(line_material)},
    {"hysteresis", "the share of the energy a load cycle puts into the lines that they do not "
                   "give back (simulate), in place of the material's",
     CHUTE_PARAM_REAL, CHUTE_DIM_NONE, CHUTE_PARAM_OPTIONAL, 0, 0.95, 0, NULL,
     CS_OFF(line_hysteresis)},
    {"damping_ratio", "the lines' damping as a fraction of the critical (simulate), in place "
                      "of the one the hysteresis gives",
     CHUTE_PARAM_REAL, CHUTE_DIM_NONE, CHUTE_PARAM_OPTIONAL, 1e-3, 0.9, 0, NULL,
     CS_OFF(line_damping_ratio)},
    CHUTE_PARAM_END};

static const char *const combine_choices[] = {"cross", "paired", NULL};


/* [system] and [conditions] hold strings and lists: parsed by hand below,
 * described by these tables. */
static const chute_param system_table[] = {
    {"name", "the system's name, as the report names it", CONFIG_PARAM_TEXT, CHUTE_DIM_NONE,
     CHUTE_PARAM_REQUIRED, 0, 0, 0, NULL, 0},
    {"chain", "the stages in deployment order, comma-separated method ids ([a-z0-9_]+)",
     CONFIG_PARAM_TEXT, CHUTE_DIM_NONE, CHUTE_PARAM_REQUIRED, 0, 0, 0, NULL, 0},
    CHUTE_PARAM_END};

static const chute_param conditions_table[] = {
    {"release_altitudes", "release altitudes above mean sea level",
     CHUTE_PARAM_LIST, CHUTE_DIM_LENGTH, CHUTE_PARAM_REQUIRED, -1000, 80000, 0, NULL, 0},
    {"height_above_ground", "height of release above the landing zone (1500 ft in the report; "
                            "or landing_zone_elevation in its place)",
     CHUTE_PARAM_REAL, CHUTE_DIM_LENGTH, CHUTE_PARAM_REQUIRED, 0, 80000, 0, NULL, 0},
    {"speeds", "launch speeds V_o (true airspeed)", CHUTE_PARAM_LIST, CHUTE_DIM_SPEED,
     CHUTE_PARAM_OPTIONAL, 0.1, 2000, 0, NULL, 0},
    {"combine", "cross: every altitude with every speed; paired: the n-th altitude with the "
                "n-th speed (a free fall's terminal velocity per opening altitude)",
     CHUTE_PARAM_ENUM, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, 0, 1, 0, combine_choices,
     offsetof(config_system, paired)},
    {"path_angle", "the flight path's angle below the horizontal at release (deg or rad; "
                   "negative: climbing), for simulate and momentum_impulse (M4); the "
                   "closed-form stages fly horizontally",
     CONFIG_PARAM_ANGLE, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, -90, 90, 0, NULL,
     offsetof(config_system, system.path_angle_rad)},
    {"landing_zone_elevation", "the landing zone's elevation above mean sea level, in place of "
                               "height_above_ground: the drop zone stays where it is as the "
                               "release altitude changes (a sweep or dispersion of it)",
     CHUTE_PARAM_REAL, CHUTE_DIM_LENGTH, CHUTE_PARAM_OPTIONAL, CONFIG_LOWEST_LAND_M, 9000, 0,
     NULL, 0},
    {"heading", "the aircraft's ground track at release (deg true): the landing point is given "
                "along it and across it (required with a wind: docs/wind.md)",
     CONFIG_PARAM_ANGLE, CHUTE_DIM_NONE, CHUTE_PARAM_OPTIONAL, 0, 360, 0, NULL, 0},
    CHUTE_PARAM_END};
/* (landing_zone_elevation, row CONDITIONS_ELEVATION: config_tables.h) */

#define CS_OFF(field) offsetof(config_system, field)

static const chute_param strength_table[] = {
    {"design_factor", "design factor of the margins of safety, MS = strength / (factor x load) - 1",
     CHUTE_PARAM_REAL, CHUTE_DIM_NONE, CHUTE_PARAM_REQUIRED, 1, 20, 0, NULL,
     CS_OFF(design_factor)},
    {"riser_strength", "breaking strength of all the risers together", CHUTE_PARAM_REAL,
     CHUTE_DIM_FORCE, CHUTE_PARAM_OPTIONAL, 1e-3, 1e9, 0, NULL, CS_OFF(riser_strength_n)},
    {"extraction_line_strength", "breaking strength of the extraction line", CHUTE_PARAM_REAL,
     CHUTE_DIM_FORCE, CHUTE_PARAM_OPTIONAL, 1e-3, 1e9, 0, NULL,
     CS_OFF(extraction_line_strength_n)},
    CHUTE_PARAM_END};

static const chute_param atmosphere_table[] = {
    {"temperature_offset", "the day's temperature less the standard atmosphere's at every "
                           "altitude, at the standard pressure (a hot day: +15 K); the density "
                           "is p / (R (T + offset))",
     CONFIG_PARAM_TEMPERATURE, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, -100, 100, 0, NULL,
     offsetof(config_system, temperature_offset_k)},
    {"sounding", "a sounding in place of the standard atmosphere: a University of Wyoming "
                 "listing or a CSV with units (docs/wind.md); its temperature and pressure "
                 "give the density, its winds the drift where there is no [wind]",
     CONFIG_PARAM_FILE, CHUTE_DIM_NONE, CHUTE_PARAM_OPTIONAL, 0, 0, 0, NULL, 0},
    CHUTE_PARAM_END};

/* [wind]: parsed by config_wind.c, described by this table */
static const chute_param wind_table[] = {
    {"speed", "a constant wind's speed, at every altitude", CHUTE_PARAM_REAL, CHUTE_DIM_SPEED,
     CHUTE_PARAM_OPTIONAL, 0, 300, 0, NULL, 0},
    {"from", "the direction the wind blows from (deg true): one for a constant wind, one a "
             "layer for layers", CONFIG_PARAM_DIRECTIONS, CHUTE_DIM_NONE, CHUTE_PARAM_OPTIONAL, 0, 0,
     0, NULL, 0},
    {"altitudes", "layers: the altitudes above mean sea level of the winds given (linear in "
                  "between; the drop must lie within them)",
     CHUTE_PARAM_LIST, CHUTE_DIM_LENGTH, CHUTE_PARAM_OPTIONAL, -1000, 80000, 0, NULL, 0},
    {"speeds", "layers: the wind's speed at each altitude", CHUTE_PARAM_LIST, CHUTE_DIM_SPEED,
     CHUTE_PARAM_OPTIONAL, 0, 300, 0, NULL, 0},
    {"profile", "a file of winds by altitude in place of the keys above: a University of "
                "Wyoming listing or a CSV with units (docs/wind.md)",
     CONFIG_PARAM_FILE, CHUTE_DIM_NONE, CHUTE_PARAM_OPTIONAL, 0, 0, 0, NULL, 0},
    CHUTE_PARAM_END};

/* [dispersion]: its keys are section.key (or section.key[i]) of the other
 * sections, each a distribution (montecarlo); read by dispersion.c. */
static const chute_param dispersion_table[] = {CHUTE_PARAM_END};

static const struct {
    const char *name;
    const chute_param *table;
} host_sections[] = {
    {"atmosphere", atmosphere_table}, {"wind", wind_table}, {"dispersion", dispersion_table},
    {"system", system_table}, {"conditions", conditions_table}, {"load", load_table},
    {"canopy", canopy_table}, {"lines", lines_table},  {"strength", strength_table}};
#define N_HOST_SECTIONS (sizeof host_sections / sizeof host_sections[0])

/* The host sections' notes: when a key becomes required, a typical value
 * and its source (describe, new).  The typical values are the T-10's. */
static const chute_param_note conditions_notes[] = {
    {"release_altitudes", NULL, "6500 ft, 11500 ft, 20000 ft", "Haak 1966, Section II-B"},
    {"height_above_ground", NULL, "1500 ft", "Haak 1966, Section II-B"},
    {"speeds", "a stage of the chain reads the launch speed (all but free_fall with "
               "terminal_velocity = computed)", "60 kt, 90 kt, 120 kt, 150 kt",
     "Haak 1966, Section II-B"},
    CHUTE_NOTE_END};
static const chute_param_note load_notes[] = {
    {"weight", NULL, "250 lb", "Haak 1966, Section II-A (T-10)"},
    {"drag_area", NULL, "6.0 ft^2", "Haak 1966, Section II-A (T-10)"},
    CHUTE_NOTE_END};
static const chute_param_note canopy_notes[] = {
    {"nominal_diameter", NULL, "35 ft", "Haak 1966, Section II-A (T-10)"},
    {"drag_coefficient", NULL, "0.70", "Haak 1966, Section II-A (T-10)"},
    {"canopy_weight", NULL, "11.70 lb", "Haak 1966, Section II-A (T-10)"},
    {"parachute_weight", NULL, "14.13 lb", "Haak 1966, Section II-A (T-10)"},
    {"pack_drag_area", NULL, "1.925 ft^2", "Haak 1966, Section II-A (T-10)"},
    {"k_factor", "a stage uses Eqn 4's K (inflation with mass = finite, reefed)", "1.3",
     "Haak 1966, Section II-A (T-10)"},
    {"fill_constant", "the canopy type gives no fill constant n (describe canopy:TYPE)", "7",
     "Knacke 1991, Table 5-6 (ringsail)"},
    {"growth_exponent", "the canopy type gives no growth exponent j and a method uses it "
                        "(staged_reefing, the opening-force methods beside Eqn 4)", "2",
     "Knacke 1991, Fig. 5-51 (solid cloth)"},
    CHUTE_NOTE_END};
static const chute_param_note lines_notes[] = {
    {"count", NULL, "30", "Haak 1966, Section II-A (T-10)"},
    {"strength", NULL, "375 lbf", "Haak 1966, Section II-A (T-10, MIL-C-5040 Type II)"},
    {"length", NULL, "25.5 ft", "Haak 1966, Section II-A (T-10)"},
    {"elongation", NULL, "32 %", "Haak 1966, Section II-A (T-10)"},
    {"riser_elongation", "[line_deployment] snatch_stretch = lines_and_risers", "21 %",
     "Haak 1966, Section X-A (G-11A risers, MIL-W-27265 Type XVIII)"},
    {"material", NULL, "nylon", "Haak 1966, Section II-A (T-10: MIL-C-5040 nylon cord)"},
    {"hysteresis", "[lines] material = custom", "0.5",
     "an estimate for nylon (docs/simulation.md)"},
    CHUTE_NOTE_END};
static const chute_param_note strength_notes[] = {
    {"design_factor", NULL, "1.5", "assumed: the report gives none (replace it with your "
                                   "programme's)"},
    CHUTE_NOTE_END};

static const struct {
    const char *name;
    const chute_param_note *notes;
    const char *summary;
} host_summaries[] = {
    {"system", NULL, "the system's name and its chain of stages"},
    {"conditions", conditions_notes, "the cases: release altitudes, height above the landing "
                                     "zone, launch speeds"},
    {"atmosphere", NULL, "the standard atmosphere, warmer or colder by an offset, or a "
                         "sounding"},
    {"wind", NULL, "the wind: constant, by layers or from a file (the drift and landing "
                   "point)"},
    {"load", load_notes, "the suspended load (the primary body)"},
    {"canopy", canopy_notes, "the main canopy: type, size, drag, weights, the pack"},
    {"lines", lines_notes, "the suspension lines and risers"},
    {"strength", strength_notes, "the margins of safety: the design factor, the members' "
                                 "strengths"},
    {"dispersion", NULL, "montecarlo's distributions of the other sections' keys"}};

const chute_param_note *config_host_notes(const char *section)
{
    for (size_t i = 0; i < sizeof host_summaries / sizeof host_summaries[0]; i++)
        if (strcmp(host_summaries[i].name, section) == 0)
            return host_summaries[i].notes;
    return NULL;
}

size_t config_host_section_count(void)
{
    return sizeof host_summaries / sizeof host_summaries[0];
}

const char *config_host_section(size_t i, const char **summary)
{
    if (i >= sizeof host_summaries / sizeof host_summaries[0])
        return NULL;
    if (summary)
        *summary = host_summaries[i].summary;
    return host_summaries[i].name;
}

const chute_param *config_host_table(const char *section)
{
    for (size_t i = 0; i < N_HOST_SECTIONS; i++)
        if (strcmp(host_sections[i].name, section) == 0)
            return host_sections[i].table;
    return NULL;
}

size_t host_section_count(void)
{
    return N_HOST_SECTIONS;
}

const char *host_section_name(size_t i)
{
    return host_sections[i].name;
}

int known_key(const chute_param *table, const char *key)
{
    for (const chute_param *p = table; p->key; p++)
        if (strcmp(p->key, key) == 0)
            return 1;
    return 0;
}

int is_member_key(const char *key)
{
    size_t n = strlen(key), k = strlen(MEMBER_SUFFIX);
    return n > k && strcmp(key + n - k, MEMBER_SUFFIX) == 0 &&
           !known_key(strength_table, key);
}
