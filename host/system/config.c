#include "system/config.h"

#include "system/materials.h"

#include "plugins/canopy.h"

#include "chuteperf/physics.h"
#include "base/suggest.h"
#include "base/text.h"

#include <ctype.h>
#include <errno.h>
#include <ini.h>
#include <math.h>
#include <stdio.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* ---- The host's own sections ------------------------------------------- */

#define SYS_OFF(field) offsetof(chute_system, field)

#define CS_OFF(field) offsetof(config_system, field)

/* Host-only kinds, outside the ABI's enumeration on purpose (no plugin can
 * declare them): free text of the [system] table, parsed by hand; and
 * [canopy] type, a built-in type (`choices`) or a canopy module's, which
 * resolve_canopy looks up through the loader. */
#define CONFIG_PARAM_TEXT ((chute_param_kind)100)
#define CONFIG_PARAM_CANOPY ((chute_param_kind)101)
/* [conditions] path_angle: an angle with its unit (deg or rad), which no
 * plugin parameter has (the chute_dimension enumeration has no angle). */
#define CONFIG_PARAM_ANGLE ((chute_param_kind)102)
/* [atmosphere] temperature_offset: a temperature difference (K, degC, degF),
 * which the chute_dimension enumeration does not have either. */
#define CONFIG_PARAM_TEMPERATURE ((chute_param_kind)103)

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
    CHUTE_PARAM_END};
#define CONDITIONS_ELEVATION 5 /* conditions_table's landing_zone_elevation */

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
    CHUTE_PARAM_END};

/* [dispersion]: its keys are section.key (or section.key[i]) of the other
 * sections, each a distribution (montecarlo); read by dispersion.c. */
static const chute_param dispersion_table[] = {CHUTE_PARAM_END};

static const struct {
    const char *name;
    const chute_param *table;
} host_sections[] = {
    {"atmosphere", atmosphere_table}, {"dispersion", dispersion_table},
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
    {"atmosphere", NULL, "the standard atmosphere, warmer or colder by an offset"},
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

const char *config_canopy_suggest(loader *ld, const char *id)
{
    const char *best = ld && loader_valid_id(id) ? loader_suggest_canopy(ld, id) : NULL;
    for (size_t i = 0; i < canopy_count(); i++)
        best = suggest_better(id, canopy_at(i)->id, best);
    /* a prefix of one type's name ("flat" for flat_circular) */
    for (size_t i = 0; !best && i < canopy_count(); i++)
        if (strncmp(canopy_at(i)->id, id, strlen(id)) == 0 && strlen(id) >= 3)
            best = canopy_at(i)->id;
    return best;
}

const chute_param *config_host_table(const char *section)
{
    for (size_t i = 0; i < N_HOST_SECTIONS; i++)
        if (strcmp(host_sections[i].name, section) == 0)
            return host_sections[i].table;
    return NULL;
}

/* ---- Reading the file --------------------------------------------------- */

typedef struct entry {
    char *section, *key, *value;
    int line;
    int consumed; /* taken by a parser other than its section's table */
} entry;

typedef struct section_rec {
    char *name;
    int line;
} section_rec;

/* Open-addressing doc_index of strings (entries by "section\0key", sections by
 * name), so that parsing stays linear however many keys a file holds: the
 * duplicate checks and every look-up are one probe sequence, not a scan. */
typedef struct doc_index {
    size_t *slot; /* position + 1 in the entries or sections, 0 = empty */
    size_t cap;   /* a power of two, at least twice the count */
} doc_index;

static uint64_t hash_pair(const char *a, const char *b)
{
    uint64_t h = 1469598103934665603ull; /* FNV-1a */
    for (const unsigned char *p = (const unsigned char *)a; *p; p++)
        h = (h ^ *p) * 1099511628211ull;
    h = (h ^ 0xFF) * 1099511628211ull; /* a byte no text holds separates the two */
    for (const unsigned char *p = (const unsigned char *)b; b && *p; p++)
        h = (h ^ *p) * 1099511628211ull;
    return h;
}

typedef struct ini_doc {
    const char *path;
    FILE *f;
    int line;         /* line the reader last returned */
    char *err;        /* first error, "path:line: ..." */
    size_t errlen;
    int failed;
    entry *entries;
    size_t n_entries, cap_entries;
    section_rec *sections;
    size_t n_sections, cap_sections;
    doc_index by_key, by_section;
    size_t text_bytes;     /* of the entries stored */
    size_t stage_sections; /* sections that are not the host's */
    /* --set: line -(k + 1) is the k-th of these, "section.key=VALUE" */
    const config_set *sets;
    size_t n_sets;
} ini_doc;

static char *xstrdup(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d)
        memcpy(d, s, n);
    return d;
}

static void doc_fail(ini_doc *d, int line, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

#include <stdarg.h>
static void doc_fail(ini_doc *d, int line, const char *fmt, ...)
{
    if (d->failed)
        return;
    d->failed = 1;
    int n = line > 0   ? snprintf(d->err, d->errlen, "%s:%d: ", d->path, line)
            : line < 0 && (size_t)-line <= d->n_sets
                ? snprintf(d->err, d->errlen, "%s: %s '%.200s%s': ", d->path,
                           d->sets[-line - 1].option, d->sets[-line - 1].text,
                           strlen(d->sets[-line - 1].text) > 200 ? "..." : "")
                : snprintf(d->err, d->errlen, "%s: ", d->path);
    if (n < 0 || (size_t)n >= d->errlen)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(d->err + n, d->errlen - (size_t)n, fmt, ap);
    va_end(ap);
}

/* The slot of (a, b) in ix: where it is, or the empty slot where it would
 * go.  `at` gives the pair of the item in a slot. */
static size_t *doc_index_find(const doc_index *ix, const char *a, const char *b,
                          void (*at)(const ini_doc *, size_t, const char **, const char **),
                          const ini_doc *d)
{
    size_t mask = ix->cap - 1;
    for (size_t i = (size_t)hash_pair(a, b) & mask;; i = (i + 1) & mask) {
        size_t *slot = &ix->slot[i];
        if (!*slot)
            return slot;
        const char *x, *y;
        at(d, *slot - 1, &x, &y);
        if (strcmp(x, a) == 0 && (!b || strcmp(y, b) == 0))
            return slot;
    }
}

static void entry_pair(const ini_doc *d, size_t i, const char **a, const char **b)
{
    *a = d->entries[i].section;
    *b = d->entries[i].key;
}

static void section_pair(const ini_doc *d, size_t i, const char **a, const char **b)
{
    *a = d->sections[i].name;
    *b = NULL;
}

/* Room for one more item: grow (and rehash the n items) at half full. */
static int doc_index_reserve(doc_index *ix, size_t n, const ini_doc *d,
                         void (*at)(const ini_doc *, size_t, const char **, const char **))
{
    if (2 * (n + 1) <= ix->cap)
        return 0;
    doc_index grown = {NULL, ix->cap ? 2 * ix->cap : 64};
    grown.slot = calloc(grown.cap, sizeof *grown.slot);
    if (!grown.slot)
        return -1;
    for (size_t i = 0; i < n; i++) {
        const char *a, *b;
        at(d, i, &a, &b);
        *doc_index_find(&grown, a, b, at, d) = i + 1;
    }
    free(ix->slot);
    *ix = grown;
    return 0;
}

static const char *trim_left(const char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    return s;
}

/* What a line may hold: valid UTF-8 without control characters (a tab is
 * a blank; CR only as part of a CRLF line end).  Returns 0, or -1 with the
 * failure recorded. */
static int check_text(ini_doc *d, const char *str, int len)
{
    const unsigned char *p = (const unsigned char *)str;
    int end = len;
    while (end > 0 && (p[end - 1] == '\n' || p[end - 1] == '\r'))
        end--;
    for (int i = 0; i < end;) {
        size_t n = text_utf8_length(p + i, (size_t)(end - i));
        if (n == 0) {
            doc_fail(d, d->line, "byte 0x%02X at column %d is not UTF-8: a system file is "
                                 "UTF-8 text", p[i], i + 1);
            return -1;
        }
        unsigned long code = text_utf8_code(p + i, n);
        if (code == '\r') {
            doc_fail(d, d->line, "a carriage return at column %d, not at a line's end: lines "
                                 "that end in CR alone (old Mac OS) make the file one line; "
                                 "a system file's lines end in LF or CR LF (convert it: tr "
                                 "'\\r' '\\n')", i + 1);
            return -1;
        }
        /* A tab is a blank; a byte-order mark may open the file. */
        if (text_is_control(code) && code != '\t' && !(code == 0xFEFF && d->line == 1 && i == 0)) {
            doc_fail(d, d->line, "%s character U+%04lX at column %d: a system file is text",
                     code < 0xA0 ? "control" : "invisible formatting", code, i + 1);
            return -1;
        }
        i += (int)n;
    }
    return 0;
}

/* Record section `name` (a new one) at `line`.  Returns 0, or -1 with the
 * failure recorded. */
static int doc_add_section(ini_doc *d, const char *name, int line)
{
    if (doc_index_reserve(&d->by_section, d->n_sections, d, section_pair) != 0) {
        doc_fail(d, line, "out of memory");
        return -1;
    }
    size_t *slot = doc_index_find(&d->by_section, name, NULL, section_pair, d);
    if (*slot) {
        doc_fail(d, line, "duplicate section [%s] (first at line %d)", name,
                 d->sections[*slot - 1].line);
        return -1;
    }
    /* Besides the host's, a section configures a stage of the chain:
     * a file has no more of them than a chain has stages. */
    if (!config_host_table(name) && ++d->stage_sections > CONFIG_MAX_CHAIN) {
        doc_fail(d, line, "section [%s]: more than %d sections besides the host's "
                          "(one per stage of a chain at most)", name, CONFIG_MAX_CHAIN);
        return -1;
    }
    if (d->n_sections == d->cap_sections) {
        size_t cap = d->cap_sections ? 2 * d->cap_sections : 16;
        section_rec *ns = realloc(d->sections, cap * sizeof *ns);
        if (!ns) {
            doc_fail(d, line, "out of memory");
            return -1;
        }
        d->sections = ns;
        d->cap_sections = cap;
    }
    d->sections[d->n_sections].name = xstrdup(name);
    d->sections[d->n_sections].line = line;
    if (!d->sections[d->n_sections].name) {
        doc_fail(d, line, "out of memory");
        return -1;
    }
    *slot = ++d->n_sections;
    return 0;
}

/* The line-counting reader that gives inih's handler its line numbers (the
 * packaged inih passes none).  It also catches what inih would let through
 * silently: NUL bytes, text that is not UTF-8 or holds control characters,
 * overlong lines (inih would split them), overlong or duplicate section
 * names (inih truncates them), and more lines than a system file has (inih
 * counts lines in an int). */
static char *doc_reader(char *str, int num, void *stream)
{
    ini_doc *d = stream;
    if (d->failed)
        return NULL;
    int i = 0, c = 0;
    while (i < num - 1 && (c = getc(d->f)) != EOF) {
        if (c == '\0') {
            doc_fail(d, d->line + 1, "NUL byte in the file: a system file is text");
            return NULL;
        }
        str[i++] = (char)c;
        if (c == '\n')
            break;
    }
    if (i == 0 && c == EOF) {
        if (ferror(d->f))
            doc_fail(d, 0, "read error: %s", strerror(errno));
        return NULL;
    }
    str[i] = '\0';
    if (d->line == CONFIG_MAX_LINES) {
        doc_fail(d, 0, "more than %d lines: not a system file", CONFIG_MAX_LINES);
        return NULL;
    }
    d->line++;
    if (str[i - 1] != '\n' && i == num - 1) {
        int next = getc(d->f);
        if (next != EOF && next != '\n') {
            doc_fail(d, d->line, "line is longer than %d characters", CONFIG_MAX_LINE);
            return NULL;
        }
    }
    if (check_text(d, str, i) != 0)
        return NULL;
    /* the limit exact, in characters (the line valid UTF-8 by now), its
     * line end aside */
    {
        int end = i, chars = 0;
        if (end > 0 && str[end - 1] == '\n')
            end--;
        if (end > 0 && str[end - 1] == '\r')
            end--;
        for (int k = 0; k < end; k++)
            chars += ((unsigned char)str[k] & 0xC0) != 0x80;
        if (chars > CONFIG_MAX_LINE) {
            doc_fail(d, d->line, "line is longer than %d characters", CONFIG_MAX_LINE);
            return NULL;
        }
    }
    const char *s = trim_left(str);
    if (*s && *s != '[' && *s != ';' && *s != '#' && *s != '\n' && *s != '\r') {
        /* a key's line: key = value (inih also takes ':', which a system
         * file does not) */
        size_t eq = strcspn(s, "="), colon = strcspn(s, ":");
        if (colon < eq) {
            doc_fail(d, d->line, "'%.*s': a key and its value are joined by '=' (key = value), "
                                 "not ':'", (int)strcspn(s, "\r\n") > 60 ? 60 : (int)strcspn(s, "\r\n"), s);
            return NULL;
        }
    }
    if (*s == '[') {
        const char *end = strchr(s, ']');
        if (end) {
            /* nothing after the ']' but blanks or a comment */
            const char *after = trim_left(end + 1);
            if (*after && *after != ';' && *after != '#' && *after != '\n' && *after != '\r') {
                doc_fail(d, d->line, "text after the section's name: '%.*s' (a section line is "
                                     "[name] alone, or with a comment)",
                         (int)strcspn(s, "\r\n") > 60 ? 60 : (int)strcspn(s, "\r\n"), s);
                return NULL;
            }
            if (memchr(s + 1, '[', (size_t)(end - s - 1))) {
                doc_fail(d, d->line, "a section's name holds '[': '%.*s'",
                         (int)strcspn(s, "\r\n") > 60 ? 60 : (int)strcspn(s, "\r\n"), s);
                return NULL;
            }
            size_t len = (size_t)(end - s - 1);
            if (len > 48) {
                doc_fail(d, d->line, "section name is longer than 48 characters");
                return NULL;
            }
            char name[64];
            memcpy(name, s + 1, len);
            name[len] = '\0';
            if (doc_add_section(d, name, d->line) != 0)
                return NULL;
        }
    }
    return str;
}

static int is_member_key(const char *key);

static int known_key(const chute_param *table, const char *key)
{
    for (const chute_param *p = table; p->key; p++)
        if (strcmp(p->key, key) == 0)
            return 1;
    return 0;
}

static void fail_unknown_key(ini_doc *d, int line, const char *section, const char *key,
                             const chute_param *table)
{
    const char *best = NULL;
    for (const chute_param *p = table; p->key; p++)
        best = suggest_better(key, p->key, best);
    if (best)
        doc_fail(d, line, "[%s] unknown key '%s' (did you mean '%s'?)", section, key, best);
    else
        doc_fail(d, line, "[%s] unknown key '%s' (see 'chuteperf describe %s')", section, key,
                 section);
}

/* Store section.key = value, read at `line` (a --set's: negative).  Returns
 * 0, or -1 with the failure recorded. */
static int doc_add_entry(ini_doc *d, const char *section, const char *key, const char *value,
                         int line)
{
    /* What a file may hold is bounded as it is read, not after: a key that
     * a host section does not have is refused at once, and the keys and
     * values stored (those of the stages' sections, whose tables are known
     * only once the chain is) are at most CONFIG_MAX_TEXT bytes. */
    const chute_param *host = config_host_table(section);
    if (host && !known_key(host, key) && strcmp(section, "dispersion") != 0 &&
        !(strcmp(section, "strength") == 0 && is_member_key(key))) {
        fail_unknown_key(d, line, section, key, host);
        return -1;
    }
    d->text_bytes += strlen(section) + strlen(key) + strlen(value) + 3;
    if (d->text_bytes > CONFIG_MAX_TEXT) {
        doc_fail(d, line, "the keys and values up to here exceed %d MiB: not a system file",
                 CONFIG_MAX_TEXT >> 20);
        return -1;
    }
    if (doc_index_reserve(&d->by_key, d->n_entries, d, entry_pair) != 0) {
        doc_fail(d, line, "out of memory");
        return -1;
    }
    size_t *slot = doc_index_find(&d->by_key, section, key, entry_pair, d);
    if (*slot && line < 0 && d->entries[*slot - 1].line > 0) {
        /* --set: the file's value is replaced, and the option answers for it */
        entry *e = &d->entries[*slot - 1];
        char *v = xstrdup(value);
        if (!v) {
            doc_fail(d, line, "out of memory");
            return -1;
        }
        free(e->value);
        e->value = v;
        e->line = line;
        return 0;
    }
    if (*slot) {
        int first = d->entries[*slot - 1].line;
        if (first < 0)
            doc_fail(d, line, "[%s] '%s' is set twice (first by %s '%s')", section, key,
                     d->sets[-first - 1].option, d->sets[-first - 1].text);
        else
            doc_fail(d, line, "[%s] duplicate key '%s' (first given at line %d)", section, key,
                     first);
        return -1;
    }
    if (d->n_entries == d->cap_entries) {
        size_t cap = d->cap_entries ? 2 * d->cap_entries : 32;
        entry *ne = realloc(d->entries, cap * sizeof *ne);
        if (!ne) {
            doc_fail(d, line, "out of memory");
            return -1;
        }
        d->entries = ne;
        d->cap_entries = cap;
    }
    entry *e = &d->entries[d->n_entries];
    e->section = xstrdup(section);
    e->key = xstrdup(key);
    e->value = xstrdup(value);
    e->line = line;
    e->consumed = 0;
    d->n_entries++;
    if (!e->section || !e->key || !e->value) {
        doc_fail(d, line, "out of memory");
        return -1;
    }
    *slot = d->n_entries;
    return 0;
}

static int doc_handler(void *user, const char *section, const char *key, const char *value)
{
    ini_doc *d = user;
    if (d->failed)
        return 0;
    if (!*key) {
        doc_fail(d, d->line, "a key is missing before '='");
        return 0;
    }
    if (!*section) {
        doc_fail(d, d->line, "'%s' is outside any section: start the file with [system]", key);
        return 0;
    }
    if (strlen(key) > 64) {
        doc_fail(d, d->line, "[%s] key '%.20s...' is longer than 64 characters", section, key);
        return 0;
    }
    return doc_add_entry(d, section, key, value, d->line) == 0;
}

static void doc_free(ini_doc *d)
{
    for (size_t i = 0; i < d->n_entries; i++) {
        free(d->entries[i].section);
        free(d->entries[i].key);
        free(d->entries[i].value);
    }
    free(d->entries);
    for (size_t i = 0; i < d->n_sections; i++)
        free(d->sections[i].name);
    free(d->sections);
    free(d->by_key.slot);
    free(d->by_section.slot);
}

/* Parse d->f (already open) into entries and sections. */
static int doc_read(ini_doc *d)
{
    /* inih's options are process-wide variables in Debian's build. */
    ini_allow_multiline = false;     /* an indented line is not a continuation */
    ini_stop_on_first_error = true;
    /* room for a line of CONFIG_MAX_LINE characters of 4 bytes and "\r\n\0":
     * the limit is counted in characters (doc_reader) */
    ini_max_line = 4 * CONFIG_MAX_LINE + 3;
    ini_inline_comment_prefixes = (char *)";#";
    int rc = ini_parse_stream(doc_reader, d, doc_handler, d);
    if (d->failed)
        return -1;
    if (rc > 0) {
        /* inih stops at the first error, the line the reader gave it last;
         * its own count is an int, so ours names the line. */
        doc_fail(d, d->line, "syntax error: expected '[section]', 'key = value' or a comment");
        return -1;
    }
    if (rc < 0) {
        doc_fail(d, 0, "cannot parse (inih error %d)", rc);
        return -1;
    }
    if (d->n_sections == 0) {
        doc_fail(d, 0, "no sections: not a system file (see 'chuteperf describe')");
        return -1;
    }
    return 0;
}

static const section_rec *doc_section(const ini_doc *d, const char *name)
{
    if (!d->by_section.cap)
        return NULL;
    size_t *slot = doc_index_find(&d->by_section, name, NULL, section_pair, d);
    return *slot ? &d->sections[*slot - 1] : NULL;
}

static entry *doc_get(ini_doc *d, const char *section, const char *key)
{
    if (!d->by_key.cap)
        return NULL;
    size_t *slot = doc_index_find(&d->by_key, section, key, entry_pair, d);
    return *slot ? &d->entries[*slot - 1] : NULL;
}

/* A --set without the dot between section and key, as in
 * "canopy_nominal_diameter=30 ft": where what comes before '=' starts with a
 * section's name (the host's, or one the file has) and a '_', '-', ':' or a
 * blank, the spelling that was meant, into out; else 0. */
static int set_slip(const ini_doc *d, const char *text, const char *eq, char *out, size_t outlen)
{
    const char *s0 = trim_left(text);
    size_t n = (size_t)(eq - s0), best = 0;
    const char *sec = NULL;
    for (size_t i = 0; i < N_HOST_SECTIONS + d->n_sections; i++) {
        const char *name = i < N_HOST_SECTIONS ? host_sections[i].name
                                               : d->sections[i - N_HOST_SECTIONS].name;
        size_t len = strlen(name);
        if (len > best && len + 1 < n && strncmp(s0, name, len) == 0 &&
            strchr("_-: \t", s0[len])) {
            best = len;
            sec = name;
        }
    }
    if (!sec)
        return 0;
    const char *k = s0 + best + 1;
    while (*k == ' ' || *k == '\t')
        k++;
    size_t klen = (size_t)(eq - k);
    while (klen && (k[klen - 1] == ' ' || k[klen - 1] == '\t'))
        klen--;
    snprintf(out, outlen, "%s.%.*s=%.60s", sec, (int)(klen < 64 ? klen : 64), k, trim_left(eq + 1));
    return klen > 0;
}

/* --set section.key=VALUE, each in place of the file's value (or beside
 * the file's keys), read as a line of the file would be; its messages name
 * the option (line -(k + 1)). */
static int doc_apply_sets(ini_doc *d)
{
    for (size_t k = 0; k < d->n_sets; k++) {
        int line = -(int)(k + 1);
        const char *text = d->sets[k].text;
        size_t len = strlen(text);
        if (len > CONFIG_MAX_LINE) {
            doc_fail(d, line, "longer than %d characters, as no line of a system file may be",
                     CONFIG_MAX_LINE);
            return -1;
        }
        int saved = d->line;
        d->line = line;
        int bad = check_text(d, text, (int)len);
        d->line = saved;
        if (bad)
            return -1;
        const char *eq = strchr(text, '=');
        const char *dot = eq ? memchr(text, '.', (size_t)(eq - text)) : NULL;
        char section[64], key[72];
        const char *s0 = trim_left(text), *k0 = dot ? trim_left(dot + 1) : NULL;
        size_t slen = dot ? (size_t)(dot - s0) : 0, klen = dot ? (size_t)(eq - k0) : 0;
        while (slen && (s0[slen - 1] == ' ' || s0[slen - 1] == '\t'))
            slen--;
        while (klen && (k0[klen - 1] == ' ' || k0[klen - 1] == '\t'))
            klen--;
        if (!eq || !dot || dot < s0 || slen == 0 || klen == 0) {
            char meant[200];
            if (eq && !dot && set_slip(d, text, eq, meant, sizeof meant))
                doc_fail(d, line, "expected section.key=VALUE: did you mean '%s'?", meant);
            else
                doc_fail(d, line, "expected section.key=VALUE, as in load.weight=250 lb");
            return -1;
        }
        if (s0 + slen != dot || k0 != dot + 1) {
            /* 'load .weight=...': the key is one word, section.key */
            doc_fail(d, line, "a blank around the '.' of section.key: write '%.*s.%.*s' with "
                              "none", (int)(slen < 48 ? slen : 48), s0, (int)(klen < 64 ? klen : 64),
                     k0);
            return -1;
        }
        if (slen > 48) {
            doc_fail(d, line, "section name is longer than 48 characters");
            return -1;
        }
        if (klen > 64) {
            doc_fail(d, line, "key '%.20s...' is longer than 64 characters", k0);
            return -1;
        }
        memcpy(section, s0, slen);
        section[slen] = '\0';
        memcpy(key, k0, klen);
        key[klen] = '\0';
        /* [dispersion]'s keys are section.key (or section.key[i]) themselves:
         * --set dispersion.load.weight='normal(250 lb, 15 lb)' */
        int dispersion = !strcmp(section, "dispersion");
        if ((!dispersion && memchr(key, '.', klen)) || strchr(section, '[') ||
            strchr(section, ']')) {
            doc_fail(d, line, "expected section.key=VALUE, as in load.weight=250 lb");
            return -1;
        }
        char value[CONFIG_MAX_LINE + 1];
        const char *v0 = trim_left(eq + 1);
        size_t vlen = strlen(v0);
        /* an inline comment, as in the file: ';' or '#' after a blank */
        for (size_t i = 1; i < vlen; i++)
            if ((v0[i] == ';' || v0[i] == '#') && (v0[i - 1] == ' ' || v0[i - 1] == '\t')) {
                vlen = i;
                break;
            }
        while (vlen && (v0[vlen - 1] == ' ' || v0[vlen - 1] == '\t'))
            vlen--;
        memcpy(value, v0, vlen);
        value[vlen] = '\0';
        if (!doc_section(d, section) && doc_add_section(d, section, line) != 0)
            return -1;
        if (doc_add_entry(d, section, key, value, line) != 0)
            return -1;
    }
    return 0;
}


/* ---- Values ------------------------------------------------------------- */

static void format_si(char *buf, size_t len, double v, chute_dimension dim)
{
    if (dim == CHUTE_DIM_NONE)
        snprintf(buf, len, "%g", v);
    else
        snprintf(buf, len, "%g %s", v, units_si_symbol(dim));
}

/* Convert one value of a parameter and check its range.  msg gets the reason
 * (without position) on failure. */
static int next_item(const char **s, const char **item, size_t *len);

/* An angle (units_parse_angle), from -90 deg to 90 deg; radians out. */
static int parse_angle(const char *value, double *rad, char *msg, size_t msglen)
{
    double r;
    if (units_parse_angle(value, &r, msg, msglen) != 0)
        return -1;
    if (!(fabs(r) <= CHUTE_PI / 2.0 * (1.0 + 1e-15))) {
        snprintf(msg, msglen, "'%s' is outside -90 deg to 90 deg below the horizontal", value);
        return -1;
    }
    *rad = r;
    return 0;
}

/* A temperature difference: a number and K or degC (the same step) or degF
 * (5/9 of it); kelvins out. */
static int parse_temperature_difference(const char *value, double *k, char *msg, size_t msglen)
{
    char *end;
    errno = 0;
    double v = strtod(value, &end);
    if (end == value || errno || !isfinite(v)) {
        snprintf(msg, msglen, "'%s' is not a temperature difference: a number and its unit, "
                              "as in '5 K'", value);
        return -1;
    }
    while (*end == ' ' || *end == '\t')
        end++;
    double factor;
    if (!strcmp(end, "K") || !strcmp(end, "degC") || !strcmp(end, "\xC2\xB0" "C"))
        factor = 1.0;
    else if (!strcmp(end, "degF") || !strcmp(end, "\xC2\xB0" "F"))
        factor = 5.0 / 9.0;
    else {
        snprintf(msg, msglen, "'%s': %s", value,
                 *end ? "a temperature difference's unit is K, degC or degF"
                      : "a temperature difference needs its unit: K, degC or degF (5 K)");
        return -1;
    }
    *k = v * factor;
    return 0;
}

int config_param_is_temperature(const chute_param *p)
{
    return p->kind == CONFIG_PARAM_TEMPERATURE;
}

int config_simulate_only(const char *section, const char *key)
{
    static const char *const keys[] = {"lines.material", "lines.hysteresis",
                                       "lines.damping_ratio", "canopy.added_mass_coefficient",
                                       "canopy.projected_diameter_ratio", "canopy.growth_by",
                                       NULL};
    char sk[160];
    snprintf(sk, sizeof sk, "%s.%s", section, key);
    for (int i = 0; keys[i]; i++)
        if (strcmp(sk, keys[i]) == 0)
            return 1;
    return 0;
}

int config_param_is_angle(const chute_param *p)
{
    return p->kind == CONFIG_PARAM_ANGLE;
}

int config_parse_angle(const char *value, double *rad, char *msg, size_t msglen)
{
    return parse_angle(value, rad, msg, msglen);
}

int config_parse_temperature_difference(const char *value, double *k, char *msg,
                                        size_t msglen)
{
    return parse_temperature_difference(value, k, msg, msglen);
}

/* A set of choices: "all", or a comma-separated list of them, each once. */
static int parse_choices(const chute_param *p, const char *value, unsigned *bits, char *msg,
                         size_t msglen)
{
    int n = 0;
    while (p->choices[n])
        n++;
    if (strcmp(value, "all") == 0) {
        *bits = n == 32 ? 0xFFFFFFFFu : (1u << n) - 1u;
        return 0;
    }

    unsigned set = 0;
    const char *s = value, *it;
    size_t len;
    while (next_item(&s, &it, &len)) {
        int k = -1;
        const char *best = NULL;
        char word[72];
        snprintf(word, sizeof word, "%.*s", (int)(len < 64 ? len : 64), it);
        for (int i = 0; i < n && k < 0; i++) {
            if (strlen(p->choices[i]) == len && memcmp(p->choices[i], it, len) == 0)
                k = i;
            best = suggest_better(word, p->choices[i], best);
        }
        best = suggest_better(word, "all", best);
        if (len == 0) {
            snprintf(msg, msglen, "an empty item in '%s'", value);
            return -1;
        }
        if (len == 3 && memcmp(it, "all", 3) == 0) {
            snprintf(msg, msglen, "'all' stands alone: it means every one of them");
            return -1;
        }
        if (k < 0) {
            size_t m = (size_t)snprintf(msg, msglen, "'%s' is not one of:", word);
            for (int i = 0; i < n && m < msglen; i++)
                m += (size_t)snprintf(msg + m, msglen - m, "%s %s", i ? "," : "", p->choices[i]);
            if (m < msglen)
                m += (size_t)snprintf(msg + m, msglen - m, ", or all");
            if (best && m < msglen)
                snprintf(msg + m, msglen - m, " (did you mean '%s'?)", best);
            return -1;
        }
        if (set & (1u << k)) {
            snprintf(msg, msglen, "'%s' is given twice", p->choices[k]);
            return -1;
        }
        set |= 1u << k;
    }
    *bits = set;
    return 0;
}

static int parse_param_value(units *u, const chute_param *p, int minor, const char *value,
                             void *field, char *msg, size_t msglen)
{
    char lo[64], hi[64];
    double v = 0;
    if (*value == '\0') {
        snprintf(msg, msglen, "no value given");
        return -1;
    }
    if (p->kind == CONFIG_PARAM_TEMPERATURE) {
        if (parse_temperature_difference(value, &v, msg, msglen) != 0)
            return -1;
        if (v < p->min || v > p->max) {
            snprintf(msg, msglen, "'%s' is outside %g K to %g K", value, p->min, p->max);
            return -1;
        }
        *(double *)field = v;
        return 0;
    }
    switch (p->kind) {
    case CHUTE_PARAM_REAL:
    case CHUTE_PARAM_INT:
        /* A count is a plain whole number: no unit, no percentage. */
        if ((p->kind == CHUTE_PARAM_INT
                 ? units_parse_count(value, &v, msg, msglen)
                 : units_parse_quantity(u, value, p->dim, &v, msg, msglen)) != 0)
            return -1;
        format_si(lo, sizeof lo, p->min, p->dim);
        format_si(hi, sizeof hi, p->max, p->dim);
        if (v < p->min) {
            snprintf(msg, msglen, "'%s' is below the minimum %s", value, lo);
            return -1;
        }
        if (v > p->max) {
            /* a fraction given as a per cent without its '%' (elongation = 32) */
            int plain = p->dim == CHUTE_DIM_NONE && p->kind == CHUTE_PARAM_REAL &&
                        !strchr(value, '%') && p->max <= 2.0 && v <= 100.0 * p->max;
            snprintf(msg, msglen, "'%s' is above the maximum %s%s%s%s", value, hi,
                     plain ? " (a fraction: did you mean '" : "", plain ? value : "",
                     plain ? " %'?)" : "");
            return -1;
        }
        if (p->kind == CHUTE_PARAM_INT)
            *(int *)field = (int)v;
        else
            *(double *)field = v;
        return 0;
    case CHUTE_PARAM_ENUM: {
        const char *best = NULL;
        for (int i = 0; p->choices[i]; i++) {
            if (strcmp(p->choices[i], value) == 0) {
                *(int *)field = i;
                return 0;
            }
            best = suggest_better(value, p->choices[i], best);
        }
        size_t n = (size_t)snprintf(msg, msglen, "'%s' is not one of:", value);
        for (int i = 0; p->choices[i] && n < msglen; i++)
            n += (size_t)snprintf(msg + n, msglen - n, "%s %s", i ? "," : "", p->choices[i]);
        if (best && n < msglen)
            snprintf(msg + n, msglen - n, " (did you mean '%s'?)", best);
        return -1;
    }
    case CHUTE_PARAM_LIST: {
        if (minor == 0) { /* ABI 1.0's list, in place */
            chute_list_1_0 *l = field;
            int n = config_parse_list(u, value, p->dim, p->min, p->max, l->v,
                                      CHUTE_LIST_MAX_1_0, msg, msglen);
            if (n < 0)
                return -1;
            l->n = n;
            return 0;
        }
        double *values = NULL;
        long n = config_parse_list_alloc(u, value, p->dim, p->min, p->max, CONFIG_MAX_ITEMS,
                                         &values, msg, msglen);
        if (n < 0)
            return -1;
        chute_list *l = field;
        l->n = (int)n;
        l->v = values;
        return 0;
    }
    case CHUTE_PARAM_BOOL: {
        static const char *const yes[] = {"yes", "true", "on", "1"};
        static const char *const no[] = {"no", "false", "off", "0"};
        for (size_t i = 0; i < 4; i++) {
            if (strcmp(value, yes[i]) == 0) {
                *(int *)field = 1;
                return 0;
            }
            if (strcmp(value, no[i]) == 0) {
                *(int *)field = 0;
                return 0;
            }
        }
        snprintf(msg, msglen, "'%s' is not a boolean: expected yes or no", value);
        return -1;
    }
    case CHUTE_PARAM_CHOICES:
        return parse_choices(p, value, (unsigned *)field, msg, msglen);
    default:
        snprintf(msg, msglen, "parameter has an unknown kind %d", (int)p->kind);
        return -1;
    }
}

int config_parse_param(units *u, const chute_param *p, int minor, const char *value,
                       void *field, char *msg, size_t msglen)
{
    return parse_param_value(u, p, minor, value, field, msg, msglen);
}

static void set_default(const chute_param *p, void *field)
{
    if (p->kind == CHUTE_PARAM_LIST)
        ((chute_list *)field)->n = 0; /* n leads both layouts; v is NULL */
    else if (p->kind == CHUTE_PARAM_REAL || p->kind == CONFIG_PARAM_TEMPERATURE)
        *(double *)field = p->need == CHUTE_PARAM_OPTIONAL ? NAN : p->default_value;
    else if (p->kind == CHUTE_PARAM_CHOICES)
        *(unsigned *)field = (unsigned)p->default_value;
    else
        *(int *)field = (int)p->default_value;
}

static int reject_unknown_keys(ini_doc *d, const char *section, const chute_param *table);

/* Fill `base` from [section] through a parameter table; for a stage, record
 * its keys' lines and own its lists' values. */
static int fill_table(ini_doc *d, units *u, const char *section, const chute_param *table,
                      void *base, const char *owner, int minor, config_stage *st)
{
    const section_rec *sec = doc_section(d, section);
    /* A misspelt key is reported before the required key it leaves out. */
    if (reject_unknown_keys(d, section, table) != 0)
        return -1;
    for (const chute_param *p = table; p->key; p++) {
        if (p->kind == CONFIG_PARAM_CANOPY)
            continue; /* resolve_canopy's */
        void *field = (char *)base + p->offset;
        entry *e = doc_get(d, section, p->key);
        if (!e) {
            if (p->need == CHUTE_PARAM_REQUIRED) {
                if (sec)
                    doc_fail(d, sec->line, "[%s] missing required key '%s' (%s)", section,
                             p->key, p->help);
                else
                    doc_fail(d, 0, "missing section [%s]: %s requires '%s' (%s)", section,
                             owner, p->key, p->help);
                return -1;
            }
            set_default(p, field);
            continue;
        }
        char msg[512];
        if (parse_param_value(u, p, minor, e->value, field, msg, sizeof msg) != 0) {
            doc_fail(d, e->line, "[%s] '%s': %s", section, p->key, msg);
            return -1;
        }
        if (st) {
            config_key *k = &st->keys[st->n_keys++];
            snprintf(k->key, sizeof k->key, "%s", p->key);
            k->line = e->line;
            if (p->kind == CHUTE_PARAM_LIST && minor >= 1 && ((chute_list *)field)->v)
                st->lists[st->n_lists++] = (double *)((chute_list *)field)->v;
        }
    }
    return 0;
}

/* Any key of [section] that the table does not declare is an error. */
static int reject_unknown_keys(ini_doc *d, const char *section, const chute_param *table)
{
    for (size_t i = 0; i < d->n_entries; i++) {
        entry *e = &d->entries[i];
        if (strcmp(e->section, section) == 0 && !e->consumed && !known_key(table, e->key)) {
            fail_unknown_key(d, e->line, section, e->key, table);
            return -1;
        }
    }
    return 0;
}

/* The next item of a comma-separated value, blanks trimmed: *item and *len
 * (0 for an empty item); *s moves past its comma.  Returns 0 after the last
 * item. */
static int next_item(const char **s, const char **item, size_t *len)
{
    if (!*s)
        return 0;
    const char *p = *s;
    const char *comma = strchr(p, ',');
    size_t n = comma ? (size_t)(comma - p) : strlen(p);
    while (n && (*p == ' ' || *p == '\t')) {
        p++;
        n--;
    }
    while (n && (p[n - 1] == ' ' || p[n - 1] == '\t'))
        n--;
    *item = p;
    *len = n;
    *s = comma ? comma + 1 : NULL;
    return 1;
}

/* The items of a list into fixed[0..cap-1], or (grow not NULL) into a new
 * array *grow of at most cap items.  Returns the count, or -1 with err. */
static long list_items(units *u, const char *text, chute_dimension dim, double min, double max,
                       double *fixed, size_t cap, double **grow, char *err, size_t errlen)
{
    size_t n = 0, room = 0;
    double *out = fixed;
    const char *s = text;
    char lo[64], hi[64];
    format_si(lo, sizeof lo, min, dim);
    format_si(hi, sizeof hi, max, dim);
    const char *it;
    size_t len;
    if (grow)
        *grow = NULL;
    while (next_item(&s, &it, &len)) {
        char item[256];
        if (len == 0) {
            snprintf(err, errlen, "empty item %zu in the list '%.60s%s'", n + 1, text,
                     strlen(text) > 60 ? "..." : "");
            goto fail;
        }
        if (len >= sizeof item) {
            snprintf(err, errlen, "item %zu of the list is too long", n + 1);
            goto fail;
        }
        if (n == cap) {
            snprintf(err, errlen, "the list has more than %zu items", cap);
            goto fail;
        }
        if (grow && n == room) {
            room = room ? 2 * room : 16;
            double *bigger = realloc(out, room * sizeof *bigger);
            if (!bigger) {
                snprintf(err, errlen, "out of memory for the list");
                goto fail;
            }
            out = *grow = bigger;
        }
        memcpy(item, it, len);
        item[len] = '\0';
        double v;
        if (units_parse_quantity(u, item, dim, &v, err, errlen) != 0)
            goto fail;
        if (v < min) {
            snprintf(err, errlen, "'%s' is below the minimum %s", item, lo);
            goto fail;
        }
        if (v > max) {
            snprintf(err, errlen, "'%s' is above the maximum %s", item, hi);
            goto fail;
        }
        out[n++] = v;
    }
    return (long)n;
fail:
    if (grow) {
        free(*grow);
        *grow = NULL;
    }
    return -1;
}

int config_parse_list(units *u, const char *text, chute_dimension dim, double min,
                      double max, double *out, size_t cap, char *err, size_t errlen)
{
    return (int)list_items(u, text, dim, min, max, out, cap, NULL, err, errlen);
}

long config_parse_list_alloc(units *u, const char *text, chute_dimension dim, double min,
                             double max, size_t max_items, double **out, char *err,
                             size_t errlen)
{
    return list_items(u, text, dim, min, max, NULL, max_items, out, err, errlen);
}

/* ---- The system --------------------------------------------------------- */

static entry *require(ini_doc *d, const char *section, const char *key)
{
    entry *e = doc_get(d, section, key);
    if (!e) {
        const section_rec *sec = doc_section(d, section);
        const chute_param *t = config_host_table(section);
        const char *help = "";
        for (; t && t->key; t++)
            if (strcmp(t->key, key) == 0)
                help = t->help;
        if (sec)
            doc_fail(d, sec->line, "[%s] missing required key '%s' (%s)", section, key, help);
        else
            doc_fail(d, 0, "missing section [%s] with '%s' (%s)", section, key, help);
    }
    return e;
}

static int parse_list_entry(ini_doc *d, units *u, const char *section, const char *key,
                            double **out, size_t *n)
{
    const chute_param *p = NULL;
    for (const chute_param *t = config_host_table(section); t->key; t++)
        if (strcmp(t->key, key) == 0)
            p = t;
    entry *e = require(d, section, key);
    if (!e)
        return -1;
    char msg[512];
    long k = config_parse_list_alloc(u, e->value, p->dim, p->min, p->max, CONFIG_MAX_ITEMS, out,
                                     msg, sizeof msg);
    if (k < 0) {
        doc_fail(d, e->line, "[%s] '%s': %s", section, key, msg);
        return -1;
    }
    *n = (size_t)k;
    return 0;
}

static int parse_chain(ini_doc *d, loader *ld, config_system *cs)
{
    entry *e = require(d, "system", "chain");
    if (!e)
        return -1;
    const char *s = e->value;
    size_t items = 1;
    for (const char *c = s; *c; c++)
        items += *c == ',';
    if (items > CONFIG_MAX_CHAIN) {
        doc_fail(d, e->line, "[system] 'chain': %zu stages, more than the %d a chain may have",
                 items, CONFIG_MAX_CHAIN);
        return -1;
    }
    const char *it;
    size_t len;
    while (next_item(&s, &it, &len)) {
        if (len == 0) {
            doc_fail(d, e->line, "[system] 'chain': empty item %zu in '%s'", cs->n_stages + 1,
                     e->value);
            return -1;
        }
        config_stage *st = &cs->stages[cs->n_stages];
        if (len >= sizeof st->id) {
            doc_fail(d, e->line, "[system] 'chain': '%.20s...' is not a method id: too long", it);
            return -1;
        }
        memcpy(st->id, it, len);
        st->id[len] = '\0';
        st->line = e->line;
        if (!loader_valid_id(st->id)) {
            doc_fail(d, e->line,
                     "[system] 'chain': '%s' is not a method id: an id is [a-z0-9_]+, never a path",
                     st->id);
            return -1;
        }
        for (size_t i = 0; i < cs->n_stages; i++)
            if (strcmp(cs->stages[i].id, st->id) == 0) {
                doc_fail(d, e->line, "[system] 'chain': '%s' appears twice", st->id);
                return -1;
            }
        char msg[1024];
        if (loader_find(ld, st->id, &st->plugin, msg, sizeof msg) != 0) {
            doc_fail(d, e->line, "[system] 'chain': %s", msg);
            return -1;
        }
        cs->n_stages++;
    }
    return 0;
}

/* Every section must be a host section or a stage of the chain. */
static int check_sections(ini_doc *d, loader *ld, const config_system *cs)
{
    for (size_t i = 0; i < d->n_sections; i++) {
        const char *name = d->sections[i].name;
        if (config_host_table(name))
            continue;
        int in_chain = 0;
        for (size_t k = 0; k < cs->n_stages; k++)
            if (strcmp(cs->stages[k].id, name) == 0)
                in_chain = 1;
        if (in_chain)
            continue;
        const char *best = NULL;
        for (size_t k = 0; k < N_HOST_SECTIONS; k++)
            best = suggest_better(name, host_sections[k].name, best);
        for (size_t k = 0; k < cs->n_stages; k++)
            best = suggest_better(name, cs->stages[k].id, best);
        const char *method = loader_valid_id(name) ? loader_suggest(ld, name) : NULL;
        if (method && strcmp(method, name) == 0) {
            char chain_ids[400] = "";
            for (size_t k = 0; k < cs->n_stages; k++) {
                size_t w = strlen(chain_ids);
                snprintf(chain_ids + w, sizeof chain_ids - w, "%s%s", k ? ", " : "",
                         cs->stages[k].id);
            }
            doc_fail(d, d->sections[i].line,
                     "section [%s] configures a method that is not in the chain (%s)", name,
                     chain_ids);
        }
        else if (best)
            doc_fail(d, d->sections[i].line, "unknown section [%s] (did you mean [%s]?)", name,
                     best);
        else
            doc_fail(d, d->sections[i].line,
                     "unknown section [%s]: expected [system], [conditions], [atmosphere], "
                     "[load], [canopy], [lines], [strength], [dispersion] or a stage of the "
                     "chain", name);
        return -1;
    }
    return 0;
}

/* [strength] <member>_strength = FORCE: the strength of a member that a
 * stage's declared load is on; the chain checks that one is (chain_new). */
#define MEMBER_SUFFIX "_strength"

static int is_member_key(const char *key)
{
    size_t n = strlen(key), k = strlen(MEMBER_SUFFIX);
    return n > k && strcmp(key + n - k, MEMBER_SUFFIX) == 0 &&
           !known_key(strength_table, key);
}

/* The canopy type's constants, with the fill constant the file gives in
 * place of the type's (its source then the file's line); the type 1.0 and
 * 1.1 stages see.  A fill constant is refused where the type's filling law
 * has none: it would change nothing. */
static void given_source(char *buf, size_t len, int line)
{
    if (line < 0)
        snprintf(buf, len, "given on the command line");
    else
        snprintf(buf, len, "given in the system file, line %d", line);
}

static int resolve_canopy(ini_doc *d, config_system *cs, loader *ld)
{
    const section_rec *sec = doc_section(d, "canopy");
    cs->canopy_line = sec ? sec->line : 0;
    for (size_t i = 0; canopy_table[i].key && i < 16; i++) {
        entry *e = doc_get(d, "canopy", canopy_table[i].key);
        cs->canopy_key_line[i] = e ? e->line : 0;
    }
    entry *te = doc_get(d, "canopy", "type");
    if (!te) {
        doc_fail(d, cs->canopy_line, "[canopy] missing required key 'type' (%s)",
                 canopy_table[0].help);
        return -1;
    }
    te->consumed = 1;
    const canopy_module *m = NULL;
    char msg[3000];
    if (!*te->value) {
        doc_fail(d, te->line, "[canopy] 'type': no value given");
        return -1;
    }
    if (!(m = canopy_find(te->value)) &&
        (!ld || loader_find_canopy(ld, te->value, &m, msg, sizeof msg) != 0)) {
        const char *meant = ld && strstr(msg, "did you mean") ? NULL
                                                              : config_canopy_suggest(ld, te->value);
        doc_fail(d, te->line, "[canopy] 'type': %s%s%s%s", ld ? msg : "unknown canopy type",
                 meant ? " (did you mean '" : "", meant ? meant : "", meant ? "'?)" : "");
        return -1;
    }
    cs->canopy_module = m;
    cs->canopy = *m->constants;
    if (!isnan(cs->canopy_fill_constant)) {
        entry *e = doc_get(d, "canopy", "fill_constant");
        int line = e ? e->line : 0;
        if (cs->canopy.fill_law != CHUTE_FILL_CONSTANT_N) {
            doc_fail(d, line, "[canopy] 'fill_constant': canopy type '%s' %s, which has no fill "
                              "constant",
                     m->id, cs->canopy.fill_law == CHUTE_FILL_HAAK
                                ? "fills by Haak's filling equation"
                                : "has no finite-mass filling law");
            return -1;
        }
        given_source(cs->canopy_source, sizeof cs->canopy_source, line);
        cs->canopy.fill_constant.value = cs->canopy_fill_constant;
        cs->canopy.fill_constant.source = cs->canopy_source;
    }
    /* As used: what the JSON's parameters show (none where the law takes
     * no fill constant). */
    /* j and C_x the file gives, for the methods beside Eqn 4 */
    const struct {
        const char *key;
        double v;
        chute_constant *k;
        char *source;
    } given[] = {{"growth_exponent", cs->canopy_growth_exponent, &cs->canopy.growth_exponent,
                  cs->canopy_source_j},
                 {"cx", cs->canopy_cx, &cs->canopy.cx, cs->canopy_source_cx},
                 {"added_mass_coefficient", cs->canopy_added_mass,
                  &cs->canopy.added_mass_coefficient, cs->canopy_source_ka},
                 {"projected_diameter_ratio", cs->canopy_dp_ratio,
                  &cs->canopy.projected_diameter_ratio, cs->canopy_source_dp}};
    for (size_t i = 0; i < sizeof given / sizeof given[0]; i++) {
        if (isnan(given[i].v))
            continue;
        entry *e = doc_get(d, "canopy", given[i].key);
        given_source(given[i].source, sizeof cs->canopy_source, e ? e->line : 0);
        given[i].k->value = given[i].v;
        given[i].k->source = given[i].source;
    }
    cs->canopy_fill_constant = cs->canopy.fill_law == CHUTE_FILL_CONSTANT_N
                                   ? cs->canopy.fill_constant.value
                                   : NAN;
    cs->system.canopy_type = m->legacy_type;
    cs->system.canopy = &cs->canopy;
    return 0;
}

/* chute_system.line_damping_ratio from [lines]: damping_ratio as given,
 * else the one whose snatch loses the hysteresis given, else the
 * material's (chute_line_damping_of_hysteresis). */
static void lines_damping(config_system *cs)
{
    const line_material *m = line_material_at(cs->line_material);
    double h = !isnan(cs->line_hysteresis) ? cs->line_hysteresis : m ? m->hysteresis : NAN;
    cs->system.line_damping_ratio = !isnan(cs->line_damping_ratio)
                                        ? cs->line_damping_ratio
                                        : chute_line_damping_of_hysteresis(h);
    cs->line_damping_estimated = isnan(cs->line_damping_ratio) && isnan(cs->line_hysteresis) &&
                                 m && !m->measured;
}

static int resolve_lines(ini_doc *d, config_system *cs)
{
    entry *eh = doc_get(d, "lines", "hysteresis"), *ez = doc_get(d, "lines", "damping_ratio");
    if (eh && ez) {
        doc_fail(d, ez->line > eh->line ? ez->line : eh->line,
                 "[lines] 'damping_ratio' and 'hysteresis' both set the lines' damping: give "
                 "one of them");
        return -1;
    }
    if (cs->line_material == LINE_CUSTOM && !eh && !ez) {
        entry *em = doc_get(d, "lines", "material");
        doc_fail(d, em ? em->line : 0,
                 "[lines] 'material': custom needs 'hysteresis' (the share of a load cycle's "
                 "energy the lines do not give back) or 'damping_ratio'");
        return -1;
    }
    lines_damping(cs);
    return 0;
}

static int parse_members(ini_doc *d, units *u, config_system *cs)
{
    static const chute_param member = {"member_strength", "breaking strength of a member",
                                       CHUTE_PARAM_REAL, CHUTE_DIM_FORCE, CHUTE_PARAM_REQUIRED,
                                       1e-3, 1e9, 0, NULL, 0};
    for (size_t i = 0; i < d->n_entries; i++) {
        entry *e = &d->entries[i];
        if (strcmp(e->section, "strength") != 0 || !is_member_key(e->key))
            continue;
        config_member m = {"", NAN, e->line};
        snprintf(m.name, sizeof m.name, "%.*s", (int)(strlen(e->key) - strlen(MEMBER_SUFFIX)),
                 e->key);
        char msg[512];
        if (!loader_valid_id(m.name)) {
            doc_fail(d, e->line, "[strength] '%s': '%s' is not a member's name ([a-z0-9_]+)",
                     e->key, m.name);
            return -1;
        }
        if (parse_param_value(u, &member, 1, e->value, &m.strength_n, msg, sizeof msg) != 0) {
            doc_fail(d, e->line, "[strength] '%s': %s", e->key, msg);
            return -1;
        }
        config_member *nm = realloc(cs->members, (cs->n_members + 1) * sizeof *nm);
        if (!nm) {
            doc_fail(d, e->line, "out of memory");
            return -1;
        }
        cs->members = nm;
        cs->members[cs->n_members++] = m;
        e->consumed = 1;
    }
    return 0;
}

config_system *config_load(const char *path, units *u, loader *ld, char *err, size_t errlen)
{
    return config_load_with(path, NULL, NULL, 0, u, ld, err, errlen);
}

config_system *config_load_stream(const char *path, FILE *f, units *u, loader *ld, char *err,
                                  size_t errlen)
{
    return config_load_with(path, f, NULL, 0, u, ld, err, errlen);
}

static config_system *load_stream(const char *path, FILE *f, const config_set *sets,
                                  size_t n_sets, units *u, loader *ld, char *err,
                                  size_t errlen);

config_system *config_load_with(const char *path, FILE *f, const config_set *sets,
                                size_t n_sets, units *u, loader *ld, char *err, size_t errlen)
{
    if (f)
        return load_stream(path, f, sets, n_sets, u, ld, err, errlen);
    struct stat st;
    if (stat(path, &st) != 0) {
        snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return NULL;
    }
    if (S_ISDIR(st.st_mode)) {
        snprintf(err, errlen, "%s: is a directory, not a system file", path);
        return NULL;
    }
    f = fopen(path, "rb");
    if (!f) {
        snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return NULL;
    }
    config_system *cs = load_stream(path, f, sets, n_sets, u, ld, err, errlen);
    fclose(f);
    return cs;
}

static config_system *load_stream(const char *path, FILE *f, const config_set *sets,
                                  size_t n_sets, units *u, loader *ld, char *err,
                                  size_t errlen)
{
    ini_doc d = {0};
    d.path = path;
    d.f = f;
    d.sets = sets;
    d.n_sets = n_sets;
    d.err = err;
    d.errlen = errlen;
    err[0] = '\0';
    config_system *cs = calloc(1, sizeof *cs);
    if (!cs) {
        snprintf(err, errlen, "%s: out of memory", path);
        return NULL;
    }
    cs->landing_elevation_m = NAN; /* (0 would be a landing zone at sea level) */
    if (doc_read(&d) != 0 || doc_apply_sets(&d) != 0)
        goto fail;
    cs->loader = ld;
    cs->path = xstrdup(path);
    if (n_sets && !(cs->sets = calloc(n_sets, sizeof *cs->sets)))
        goto fail;
    for (size_t k = 0; k < n_sets; k++)
    {
        size_t len = strlen(sets[k].option) + strlen(sets[k].text) + 4;
        if (!(cs->sets[k] = malloc(len)))
            goto fail;
        cs->n_sets++;
        snprintf(cs->sets[k], len, "%s '%s'", sets[k].option, sets[k].text);
    }
    entry *name = require(&d, "system", "name");
    if (!name)
        goto fail;
    if (!*name->value) {
        doc_fail(&d, name->line, "[system] 'name': no value given");
        goto fail;
    }
    cs->name = xstrdup(name->value);
    if (parse_chain(&d, ld, cs) != 0)
        goto fail;
    if (check_sections(&d, ld, cs) != 0)
        goto fail;
    if (reject_unknown_keys(&d, "system", system_table) != 0)
        goto fail;
    if (parse_list_entry(&d, u, "conditions", "release_altitudes", &cs->release_altitudes_m,
                         &cs->n_altitudes) != 0)
        goto fail;
    for (size_t i = 0; i < d.n_sections; i++)
        if (strcmp(d.sections[i].name, "conditions") == 0)
            cs->conditions_line = d.sections[i].line;
    {
        /* speeds: required by the chain where a stage reads the launch speed
         * (chain_new checks it, with the stages' contracts); without them,
         * each altitude has one speed the chain finds itself (NaN) */
        entry *e = doc_get(&d, "conditions", "speeds");
        if (e) {
            if (parse_list_entry(&d, u, "conditions", "speeds", &cs->speeds_ms, &cs->n_speeds) != 0)
                goto fail;
            cs->speeds_given = 1;
            cs->speeds_line = e->line;
        } else {
            int paired = 0;
            entry *c = doc_get(&d, "conditions", "combine");
            paired = c && strstr(c->value, "paired") != NULL;
            cs->n_speeds = paired ? cs->n_altitudes : 1;
            cs->speeds_ms = malloc(cs->n_speeds * sizeof *cs->speeds_ms);
            if (!cs->speeds_ms) {
                doc_fail(&d, 0, "out of memory");
                goto fail;
            }
            for (size_t i = 0; i < cs->n_speeds; i++)
                cs->speeds_ms[i] = NAN;
        }
    }
    {
        /* the landing zone: height_above_ground below each release, or a
         * fixed landing_zone_elevation (one of the two) */
        entry *e = doc_get(&d, "conditions", "landing_zone_elevation");
        entry *h = doc_get(&d, "conditions", "height_above_ground");
        char msg[512];
        cs->landing_elevation_m = NAN;
        cs->height_above_ground_m = NAN;
        if (e && h) {
            doc_fail(&d, e->line, "[conditions] 'landing_zone_elevation': give it or "
                                  "height_above_ground (line %d), not both", h->line);
            goto fail;
        }
        if (e) {
            if (parse_param_value(u, &conditions_table[CONDITIONS_ELEVATION], 1, e->value,
                                  &cs->landing_elevation_m, msg, sizeof msg) != 0) {
                doc_fail(&d, e->line, "[conditions] 'landing_zone_elevation': %s", msg);
                goto fail;
            }
        } else {
            if (!(h = require(&d, "conditions", "height_above_ground")))
                goto fail;
            const chute_param *p = &conditions_table[1];
            if (parse_param_value(u, p, 1, h->value, &cs->height_above_ground_m, msg,
                                  sizeof msg) != 0) {
                doc_fail(&d, h->line, "[conditions] 'height_above_ground': %s", msg);
                goto fail;
            }
        }
        for (size_t i = 0; i < cs->n_altitudes; i++) {
            double landing;
            if (config_landing(cs, cs->release_altitudes_m[i], &landing, msg, sizeof msg) != 0) {
                doc_fail(&d, e ? e->line : h->line, "[conditions] '%s': %s",
                         e ? "landing_zone_elevation" : "height_above_ground", msg);
                goto fail;
            }
        }
    }
    if (reject_unknown_keys(&d, "conditions", conditions_table) != 0)
        goto fail;
    {
        entry *e = doc_get(&d, "conditions", "combine");
        char msg[512];
        if (e && parse_param_value(u, &conditions_table[3], 1, e->value, &cs->paired, msg,
                                   sizeof msg) != 0) {
            doc_fail(&d, e->line, "[conditions] 'combine': %s", msg);
            goto fail;
        }
        if (cs->paired && cs->n_altitudes != cs->n_speeds) {
            doc_fail(&d, e->line,
                     "[conditions] 'combine': paired needs as many speeds as release altitudes "
                     "(%zu speeds, %zu altitudes)", cs->n_speeds, cs->n_altitudes);
            goto fail;
        }
    }
    {
        char msg[300];
        if (config_check_duplicate_cases(cs, msg, sizeof msg) != 0) {
            doc_fail(&d, cs->conditions_line, "[conditions]: %s", msg);
            goto fail;
        }
    }
    {
        entry *e = doc_get(&d, "conditions", "path_angle");
        char msg[512];
        if (e && parse_angle(e->value, &cs->system.path_angle_rad, msg, sizeof msg) != 0) {
            doc_fail(&d, e->line, "[conditions] 'path_angle': %s", msg);
            goto fail;
        }
    }
    chute_system *sys = &cs->system;
    sys->hdr = (chute_abi_header)CHUTE_ABI_HEADER(chute_system);
    sys->name = cs->name;
    sys->file = cs->path;
    /* [load] may be absent (an extraction chute's primary body is the
     * aircraft); when present, its keys are required. */
    if (!doc_section(&d, "load")) {
        sys->load_mass_kg = NAN;
        sys->load_drag_area_m2 = NAN;
    } else if (fill_table(&d, u, "load", load_table, sys, "every system", 1, NULL) != 0) {
        goto fail;
    }
    if (
        fill_table(&d, u, "canopy", canopy_table, cs, "every system", 1, NULL) != 0 ||
        resolve_canopy(&d, cs, ld) != 0 ||
        fill_table(&d, u, "lines", lines_table, cs, "every system", 1, NULL) != 0 ||
        resolve_lines(&d, cs) != 0)
        goto fail;
    /* [atmosphere] is optional: the standard day without it. */
    {
        const section_rec *sec = doc_section(&d, "atmosphere");
        cs->atmosphere_line = sec ? sec->line : 0;
        if (fill_table(&d, u, "atmosphere", atmosphere_table, cs, "the atmosphere", 1, NULL))
            goto fail;
    }
    /* [dispersion]: kept as given, for montecarlo (dispersion.c) */
    for (size_t i = 0; i < d.n_entries; i++) {
        entry *e = &d.entries[i];
        if (strcmp(e->section, "dispersion") != 0)
            continue;
        config_entry *more = realloc(cs->dispersion, (cs->n_dispersion + 1) * sizeof *more);
        if (!more)
            goto fail;
        cs->dispersion = more;
        config_entry *x = &cs->dispersion[cs->n_dispersion];
        x->key = xstrdup(e->key);
        x->value = xstrdup(e->value);
        x->line = e->line;
        cs->n_dispersion++;
        if (!x->key || !x->value)
            goto fail;
        e->consumed = 1;
    }
    /* [strength] is optional: without it no margins are computed. */
    if (!doc_section(&d, "strength")) {
        cs->design_factor = NAN;
        cs->riser_strength_n = NAN;
        cs->extraction_line_strength_n = NAN;
    } else if (parse_members(&d, u, cs) != 0 ||
               fill_table(&d, u, "strength", strength_table, cs, "the margins", 1, NULL) != 0) {
        goto fail;
    }
    if (sys->canopy_mass_kg > sys->parachute_mass_kg) {
        entry *e = doc_get(&d, "canopy", "canopy_weight");
        doc_fail(&d, e ? e->line : 0,
                 "[canopy] 'canopy_weight': the canopy cannot weigh more than the complete "
                 "parachute ('parachute_weight')");
        goto fail;
    }
    for (size_t i = 0; i < cs->n_stages; i++) {
        config_stage *st = &cs->stages[i];
        st->config = calloc(1, st->plugin->config_size ? st->plugin->config_size : 1);
        if (!st->config) {
            doc_fail(&d, st->line, "out of memory");
            goto fail;
        }
        const section_rec *sec = doc_section(&d, st->id);
        st->section_line = sec ? sec->line : st->line;
        char owner[128];
        snprintf(owner, sizeof owner, "the method '%s'", st->id);
        size_t n_params = 0;
        for (const chute_param *p = st->plugin->params; p->key; p++)
            n_params++;
        st->keys = calloc(n_params + 1, sizeof *st->keys);
        st->lists = calloc(n_params + 1, sizeof *st->lists);
        if (!st->keys || !st->lists) {
            doc_fail(&d, st->line, "out of memory");
            goto fail;
        }
        if (fill_table(&d, u, st->id, st->plugin->params, st->config, owner,
                       st->plugin->hdr.minor, st) != 0)
            goto fail;
    }
    doc_free(&d);
    return cs;
fail:
    if (!d.failed)
        snprintf(err, errlen, "%s: out of memory", path);
    doc_free(&d);
    config_free(cs);
    return NULL;
}

int config_check_duplicate_cases(const config_system *cs, char *err, size_t errlen)
{
    const double ft = 0.3048, kt = 1852.0 / 3600.0;
    if (cs->paired) {
        /* paired: an altitude may come again with another speed */
        for (size_t i = 0; i < cs->n_altitudes && i < cs->n_speeds; i++)
            for (size_t k = 0; k < i; k++)
                if (cs->release_altitudes_m[i] == cs->release_altitudes_m[k] &&
                    (cs->speeds_ms[i] == cs->speeds_ms[k] ||
                     (isnan(cs->speeds_ms[i]) && isnan(cs->speeds_ms[k])))) {
                    snprintf(err, errlen, "pairs %zu and %zu are the same case (%.6g ft at "
                                          "%.6g kt): give each case once",
                             k + 1, i + 1, cs->release_altitudes_m[i] / ft,
                             cs->speeds_ms[i] / kt);
                    return -1;
                }
        return 0;
    }
    for (size_t i = 0; i < cs->n_altitudes; i++)
        for (size_t k = 0; k < i; k++)
            if (cs->release_altitudes_m[i] == cs->release_altitudes_m[k]) {
                snprintf(err, errlen, "release altitudes %zu and %zu are both %.6g ft (%.6g m): "
                                      "each case would be computed twice; give each once",
                         k + 1, i + 1, cs->release_altitudes_m[i] / ft, cs->release_altitudes_m[i]);
                return -1;
            }
    for (size_t i = 0; cs->speeds_given && i < cs->n_speeds; i++)
        for (size_t k = 0; k < i; k++)
            if (cs->speeds_ms[i] == cs->speeds_ms[k]) {
                snprintf(err, errlen, "speeds %zu and %zu are both %.6g kt (%.6g m/s): each "
                                      "case would be computed twice; give each once",
                         k + 1, i + 1, cs->speeds_ms[i] / kt, cs->speeds_ms[i]);
                return -1;
            }
    return 0;
}

int config_check_landing(double release_altitude_m, double height_above_ground_m, char *err,
                         size_t errlen)
{
    if (!(height_above_ground_m > 0.0)) {
        snprintf(err, errlen, "the height of release above the landing zone must be above "
                              "zero (got %g m)", height_above_ground_m);
        return -1;
    }
    double landing = release_altitude_m - height_above_ground_m;
    if (landing < CONFIG_LOWEST_LAND_M) {
        const double ft = 0.3048;
        snprintf(err, errlen, "a release at %.6g ft (%.6g m) MSL, %.6g ft ([conditions] "
                              "height_above_ground) above the landing zone, puts the landing "
                              "zone at %.6g ft (%.6g m), below the lowest land on Earth (%g ft, "
                              "the Dead Sea shore): lower height_above_ground, or release higher",
                 release_altitude_m / ft, release_altitude_m, height_above_ground_m / ft,
                 landing / ft, landing, round(CONFIG_LOWEST_LAND_M / ft));
        return -1;
    }
    return 0;
}

int config_landing(const config_system *cs, double release_altitude_m, double *landing_m,
                   char *err, size_t errlen)
{
    if (isnan(cs->landing_elevation_m)) {
        *landing_m = release_altitude_m - cs->height_above_ground_m;
        return config_check_landing(release_altitude_m, cs->height_above_ground_m, err, errlen);
    }
    const double ft = 0.3048;
    *landing_m = cs->landing_elevation_m;
    if (!(release_altitude_m > cs->landing_elevation_m)) {
        snprintf(err, errlen, "a release at %.6g ft (%.6g m) MSL is not above the landing zone "
                              "at %.6g ft (%.6g m) ([conditions] landing_zone_elevation)",
                 release_altitude_m / ft, release_altitude_m, cs->landing_elevation_m / ft,
                 cs->landing_elevation_m);
        return -1;
    }
    return config_check_landing(release_altitude_m, release_altitude_m - cs->landing_elevation_m,
                                err, errlen);
}

size_t config_case_count(const config_system *cs)
{
    return cs->paired ? cs->n_altitudes : cs->n_altitudes * cs->n_speeds;
}

void config_case_at(const config_system *cs, size_t i, double *release_altitude_m,
                    double *landing_altitude_m, double *v0_ms)
{
    size_t a = cs->paired ? i : i / cs->n_speeds;
    size_t v = cs->paired ? i : i % cs->n_speeds;
    *release_altitude_m = cs->release_altitudes_m[a];
    *landing_altitude_m = isnan(cs->landing_elevation_m)
                              ? cs->release_altitudes_m[a] - cs->height_above_ground_m
                              : cs->landing_elevation_m;
    *v0_ms = cs->speeds_ms[v];
}

void config_free(config_system *cs)
{
    if (!cs)
        return;
    for (size_t i = 0; i < cs->n_stages; i++) {
        free(cs->stages[i].config);
        free(cs->stages[i].keys);
        for (size_t k = 0; k < cs->stages[i].n_lists; k++)
            free(cs->stages[i].lists[k]);
        free(cs->stages[i].lists);
    }
    for (size_t k = 0; k < cs->n_dispersion; k++) {
        free(cs->dispersion[k].key);
        free(cs->dispersion[k].value);
    }
    free(cs->dispersion);
    for (size_t k = 0; k < cs->n_sets; k++)
        free(cs->sets[k]);
    free(cs->sets);
    free(cs->release_altitudes_m);
    free(cs->speeds_ms);
    free(cs->members);
    free(cs->path);
    free(cs->name);
    free(cs);
}

const char *config_where(const config_system *cs, int line, char *buf, size_t len)
{
    if (line > 0)
        snprintf(buf, len, "%s:%d", cs->path, line);
    else if (line < 0 && (size_t)-line <= cs->n_sets)
        snprintf(buf, len, "%s: %s", cs->path, cs->sets[-line - 1]);
    else
        snprintf(buf, len, "%s", cs->path);
    return buf;
}

int config_host_line(const config_system *cs, const char *section, const char *key)
{
    if (strcmp(section, "canopy") != 0)
        return 0;
    for (size_t i = 0; canopy_table[i].key && i < 16; i++)
        if (strcmp(canopy_table[i].key, key) == 0 && cs->canopy_key_line[i] > 0)
            return cs->canopy_key_line[i];
    return cs->canopy_line;
}

/* ---- describe ----------------------------------------------------------- */

void choices_text(char *buf, size_t len, const chute_param *p, unsigned bits)
{
    size_t n = 0;
    buf[0] = '\0';
    for (int i = 0; p->choices[i] && i < 32 && n < len; i++)
        if (bits & (1u << i))
            n += (size_t)snprintf(buf + n, len - n, "%s%s", n ? ", " : "", p->choices[i]);
}

static const chute_param_note *note_of(const chute_param_note *notes, const char *key)
{
    for (const chute_param_note *n = notes; n && n->key; n++)
        if (strcmp(n->key, key) == 0)
            return n;
    return NULL;
}

static const char *given_value(const char *const *values, const char *key)
{
    for (size_t i = 0; values && values[i]; i += 2)
        if (strcmp(values[i], key) == 0)
            return values[i + 1];
    return NULL;
}

static int listed(const char *const *keys, const char *key)
{
    for (size_t i = 0; keys && keys[i]; i++)
        if (strcmp(keys[i], key) == 0)
            return 1;
    return 0;
}

/* A "key = value" condition of a note (required_when), held where the
 * section's written value of key is that value. */
static int condition_holds(const char *cond, const chute_param *params,
                           const chute_param_note *notes, const char *const *values)
{
    char key[64], want[96];
    if (cond && sscanf(cond, " %63[a-z0-9_] is give%1[n]", key, want) == 2) {
        /* "key is given": where new writes it (given, or typical with no
         * condition of its own) */
        const chute_param_note *kn = note_of(notes, key);
        return given_value(values, key) || (kn && kn->typical && !kn->required_when);
    }
    if (!cond || sscanf(cond, " %63[a-z0-9_] = %95[^\n]", key, want) != 2)
        return 0;
    size_t n = strlen(want);
    while (n && (want[n - 1] == ' ' || want[n - 1] == '\t'))
        want[--n] = '\0';
    const chute_param *p = NULL;
    for (const chute_param *q = params; q->key; q++)
        if (strcmp(q->key, key) == 0)
            p = q;
    if (!p)
        return 0;
    const char *v = given_value(values, key);
    const chute_param_note *nt = note_of(notes, key);
    if (!v && nt && nt->typical)
        v = nt->typical;
    char def[96] = "";
    if (!v && p->need == CHUTE_PARAM_DEFAULT) {
        if (p->kind == CHUTE_PARAM_ENUM)
            v = p->choices[(int)p->default_value];
        else if (p->kind == CHUTE_PARAM_BOOL)
            v = p->default_value != 0 ? "yes" : "no";
        else {
            snprintf(def, sizeof def, "%g", p->default_value);
            v = def;
        }
    }
    return v && strcmp(v, want) == 0;
}

/* The imperial units the notes and the help write quantities in, and their
 * dimensions (the longest spelling first where one begins another). */
static const struct {
    const char *unit;
    chute_dimension dim;
} imperial_units[] = {
    {"ft^2", CHUTE_DIM_AREA}, {"ft/s", CHUTE_DIM_SPEED}, {"ft", CHUTE_DIM_LENGTH},
    {"in", CHUTE_DIM_LENGTH}, {"lbf", CHUTE_DIM_FORCE},  {"lb", CHUTE_DIM_MASS},
    {"kt", CHUTE_DIM_SPEED},  {"mph", CHUTE_DIM_SPEED},
};

void config_si_text(units *u, const char *text, char *out, size_t len)
{
    size_t n = 0;
    if (!len)
        return;
    for (const char *p = text; *p && n + 1 < len;) {
        /* a number that starts a word, one blank, an imperial unit that ends one */
        int starts = p == text || !(isalnum((unsigned char)p[-1]) || p[-1] == '_' ||
                                    p[-1] == '.' || p[-1] == '-');
        char *end = NULL;
        double v = starts && (isdigit((unsigned char)*p) ||
                              (*p == '.' && isdigit((unsigned char)p[1])))
                       ? strtod(p, &end)
                       : NAN;
        size_t k = 0;
        int found = 0;
        if (end && end > p && *end == ' ' && isfinite(v)) {
            for (; k < sizeof imperial_units / sizeof imperial_units[0]; k++) {
                size_t ul = strlen(imperial_units[k].unit);
                if (strncmp(end + 1, imperial_units[k].unit, ul) != 0)
                    continue;
                /* read past the unit only once it matched: the text may end in it */
                char after = end[1 + ul];
                if (!(isalnum((unsigned char)after) || after == '^' || after == '/' ||
                      after == '_')) {
                    found = 1;
                    break;
                }
            }
        }
        double si;
        char q[96], err[256];
        if (found) {
            size_t ul = strlen(imperial_units[k].unit);
            snprintf(q, sizeof q, "%.*s", (int)(end + 1 + ul - p), p);
            if (units_parse_quantity(u, q, imperial_units[k].dim, &si, err, sizeof err) == 0) {
                int w = snprintf(out + n, len - n, "%.6g %s", si,
                                 units_si_symbol(imperial_units[k].dim));
                n = w < 0 ? n : n + (size_t)w >= len ? len - 1 : n + (size_t)w;
                p = end + 1 + ul;
                continue;
            }
        }
        out[n++] = *p++;
    }
    out[n] = '\0';
}

void config_describe(FILE *out, const char *section, const char *summary,
                     const chute_param *params, const chute_param_note *notes,
                     const config_template *t)
{
    fprintf(out, "[%s]\n", section);
    units *si = t ? t->si : NULL;
    char conv[2048];
    /* a text of the template, in SI units where they are asked for */
#define SI(text) (si ? (config_si_text(si, (text), conv, sizeof conv), conv) : (text))
    if (summary)
        fprintf(out, "; %s\n", SI(summary));
    for (const chute_param *p = params; p->key; p++) {
        const chute_param_note *nt = note_of(notes, p->key);
        char range[320] = "";
        char lo[64], hi[64];
        if (p->kind == CHUTE_PARAM_REAL || p->kind == CHUTE_PARAM_INT ||
            p->kind == CHUTE_PARAM_LIST) {
            format_si(lo, sizeof lo, p->min, p->dim);
            format_si(hi, sizeof hi, p->max, p->dim);
            if (p->kind == CHUTE_PARAM_LIST)
                snprintf(range, sizeof range, "comma-separated list of %s values, each from %s "
                                              "to %s", units_dimension_name(p->dim), lo, hi);
            else
                snprintf(range, sizeof range, "%s, from %s to %s",
                         p->kind == CHUTE_PARAM_INT ? "whole number"
                                                    : units_dimension_name(p->dim),
                         lo, hi);
        } else if (p->kind == CHUTE_PARAM_ENUM || p->kind == CONFIG_PARAM_CANOPY ||
                   p->kind == CHUTE_PARAM_CHOICES) {
            range[0] = '\0'; /* the choices are printed whole, below */
        } else if (p->kind == CONFIG_PARAM_TEXT) {
            snprintf(range, sizeof range, "text");
        } else if (p->kind == CONFIG_PARAM_ANGLE) {
            snprintf(range, sizeof range, "angle (deg or rad), from %g deg to %g deg", p->min,
                     p->max);
        } else if (p->kind == CONFIG_PARAM_TEMPERATURE) {
            snprintf(range, sizeof range, "temperature difference (K, degC or degF), from %g K "
                                          "to %g K", p->min, p->max);
        } else {
            snprintf(range, sizeof range, "yes or no");
        }
        char need_text[300];
        snprintf(need_text, sizeof need_text, "%s%s%s",
                 p->need == CHUTE_PARAM_REQUIRED   ? "required"
                 : p->need == CHUTE_PARAM_OPTIONAL ? "optional"
                                                   : t ? "default" : "default below",
                 nt && nt->required_when ? "; required when " : "",
                 nt && nt->required_when ? nt->required_when : "");
        const char *need = need_text;
        fprintf(out, "; %s\n", SI(p->help));
        if (p->kind == CHUTE_PARAM_ENUM || p->kind == CONFIG_PARAM_CANOPY ||
            p->kind == CHUTE_PARAM_CHOICES) {
            fputs(p->kind == CHUTE_PARAM_CHOICES ? ";   (comma-separated, any of:" : ";   (one of:",
                  out);
            for (int i = 0; p->choices[i]; i++)
                fprintf(out, "%s %s", i ? "," : "", p->choices[i]);
            fprintf(out, "%s; %s)\n",
                    p->kind == CONFIG_PARAM_CANOPY    ? ", or a canopy module's type"
                    : p->kind == CHUTE_PARAM_CHOICES ? "; or all"
                                                     : "",
                    SI(need));
        } else {
            fprintf(out, ";   (%s; %s)\n", range, SI(need));
        }
        char def[96];
        if (p->need != CHUTE_PARAM_DEFAULT)
            def[0] = '\0';
        else if (p->kind == CHUTE_PARAM_ENUM)
            snprintf(def, sizeof def, "%s", p->choices[(int)p->default_value]);
        else if (p->kind == CHUTE_PARAM_CHOICES)
            choices_text(def, sizeof def, p, (unsigned)p->default_value);
        else if (p->kind == CONFIG_PARAM_ANGLE)
            snprintf(def, sizeof def, "%g deg", p->default_value);
        else if (p->kind == CONFIG_PARAM_TEMPERATURE)
            snprintf(def, sizeof def, "%g K", p->default_value);
        else if (p->kind == CHUTE_PARAM_BOOL)
            snprintf(def, sizeof def, "%s", p->default_value != 0 ? "yes" : "no");
        else
            format_si(def, sizeof def, p->default_value, p->dim);
        /* the typical value and its source: the template's (a canopy
         * type's own), else the notes' */
        const char *typ = nt ? nt->typical : NULL, *src = nt ? nt->source : NULL;
        for (size_t i = 0; t && t->typical && t->typical[i]; i += 3)
            if (strcmp(t->typical[i], p->key) == 0) {
                typ = t->typical[i + 1];
                src = t->typical[i + 2];
            }
        char typ_si[512];
        if (typ && si) {
            config_si_text(si, typ, typ_si, sizeof typ_si);
            typ = typ_si;
        }
        if (typ)
            fprintf(out, ";   typical: %s%s%s\n", typ, src ? "; source: " : "", src ? SI(src) : "");
        if (!t) {
            fprintf(out, "%s = %s\n", p->key, def);
            continue;
        }
        /* new: the value given, or a required key's (or one whose condition
         * holds) typical value; the rest commented out */
        const char *v = given_value(t->values, p->key);
        /* given; required; required by a condition that holds; or an
         * optional key with a typical value and no condition (a staged
         * canopy's stages: what makes the method itself) */
        int wanted = v || listed(t->include, p->key) ||
                     ((p->need == CHUTE_PARAM_REQUIRED ||
                       condition_holds(nt ? nt->required_when : NULL, params, notes, t->values) ||
                       (p->need == CHUTE_PARAM_OPTIONAL && nt && nt->typical &&
                        !nt->required_when)) &&
                      !listed(t->omit, p->key));
        if (!v)
            v = typ ? typ : def;
        fprintf(out, "%s%s = %s\n", wanted && !listed(t->omit, p->key) ? "" : "; ", p->key, v);
    }
#undef SI
}

/* ---- Keys addressed from the command line --------------------------------- */

static void trim(const char **s, size_t *len)
{
    while (*len && (**s == ' ' || **s == '\t')) {
        (*s)++;
        (*len)--;
    }
    while (*len && ((*s)[*len - 1] == ' ' || (*s)[*len - 1] == '\t'))
        (*len)--;
}

int config_find_target(config_system *cs, const char *text, size_t len, config_target *t,
                       char *msg, size_t msglen)
{
    int whole = t->whole_list;
    memset(t, 0, sizeof *t);
    t->whole_list = whole;
    t->stage = -1;
    t->item = -1;
    trim(&text, &len);
    const char *dot = memchr(text, '.', len);
    if (!dot || dot == text || dot == text + len - 1) {
        snprintf(msg, msglen, "'%.*s' is not section.key (as in load.weight)", (int)len, text);
        return -1;
    }
    const char *sec = text, *key = dot + 1;
    size_t slen = (size_t)(dot - text), klen = len - slen - 1;
    trim(&sec, &slen);
    trim(&key, &klen);
    const char *br = memchr(key, '[', klen);
    if (br) {
        char *end;
        errno = 0;
        long i = strtol(br + 1, &end, 10);
        if (end == br + 1 || *end != ']' || end != key + klen - 1 || errno || i < 0) {
            snprintf(msg, msglen, "'%.*s': a list item is key[i], i from 0", (int)len, text);
            return -1;
        }
        t->item = i;
        klen = (size_t)(br - key);
        trim(&key, &klen);
    }
    if (slen == 0 || slen >= sizeof t->section || klen == 0 || klen >= sizeof t->key) {
        snprintf(msg, msglen, "'%.*s' is not section.key (as in load.weight)", (int)len, text);
        return -1;
    }
    memcpy(t->section, sec, slen);
    memcpy(t->key, key, klen);
    const chute_param *table = config_host_table(t->section);
    void *base = NULL;
    t->minor = 1;
    if (table) {
        int sys = !strcmp(t->section, "load");
        base = sys ? (void *)&cs->system : (void *)cs;
    } else {
        for (size_t i = 0; i < cs->n_stages; i++)
            if (strcmp(cs->stages[i].id, t->section) == 0) {
                t->stage = (int)i;
                table = cs->stages[i].plugin->params;
                base = cs->stages[i].config;
                t->minor = cs->stages[i].plugin->hdr.minor;
            }
    }
    if (!table) {
        const char *best = NULL;
        for (size_t k = 0; k < N_HOST_SECTIONS; k++)
            best = suggest_better(t->section, host_sections[k].name, best);
        for (size_t k = 0; k < cs->n_stages; k++)
            best = suggest_better(t->section, cs->stages[k].id, best);
        if (best)
            snprintf(msg, msglen, "unknown section [%s] (did you mean [%s]?)", t->section, best);
        else
            snprintf(msg, msglen, "unknown section [%s]: a host section or a stage of the "
                                  "chain", t->section);
        return -1;
    }
    const chute_param *p = NULL, *best = NULL;
    const char *best_key = NULL;
    for (const chute_param *q = table; q->key; q++) {
        if (strcmp(q->key, t->key) == 0)
            p = q;
        const char *b = suggest_better(t->key, q->key, best_key);
        if (b != best_key) {
            best_key = b;
            best = q;
        }
    }
    (void)best;
    if (!p) {
        if (best_key)
            snprintf(msg, msglen, "[%s] unknown key '%s' (did you mean '%s'?)", t->section,
                     t->key, best_key);
        else
            snprintf(msg, msglen, "[%s] unknown key '%s' (see 'chuteperf describe %s')",
                     t->section, t->key, t->section);
        return -1;
    }
    t->param = p;
    int list = p->kind == CHUTE_PARAM_LIST;
    if (!strcmp(t->section, "conditions")) {
        /* the host's lists: their items are the grid */
        if (list) {
            snprintf(msg, msglen, "[conditions] '%s' is the grid of cases, not a value to "
                                  "vary (a dispersion takes conditions.%s)", t->key,
                     !strcmp(t->key, "speeds") ? "speed" : "release_altitude");
            return -1;
        }
        if (!strcmp(t->key, "path_angle")) {
            t->field = &cs->system.path_angle_rad; /* an angle: deg or rad */
            return 0;
        }
        int elevation = !strcmp(t->key, "landing_zone_elevation");
        if (strcmp(t->key, "height_above_ground") != 0 && !elevation) {
            snprintf(msg, msglen, "[conditions] '%s' is a choice, not a value to vary", t->key);
            return -1;
        }
        /* the one of the two the file gives is the landing zone's */
        if (elevation != !isnan(cs->landing_elevation_m)) {
            snprintf(msg, msglen, "[conditions] '%s': the file gives the landing zone by '%s'",
                     t->key, elevation ? "height_above_ground" : "landing_zone_elevation");
            return -1;
        }
        t->field = elevation ? &cs->landing_elevation_m : &cs->height_above_ground_m;
        return 0;
    }
    if (t->item >= 0 && !list) {
        snprintf(msg, msglen, "[%s] '%s' is not a list: give it without [i]", t->section, t->key);
        return -1;
    }
    if (list && t->item < 0 && !t->whole_list) {
        snprintf(msg, msglen, "[%s] '%s' is a list: address one item, %s.%s[i]", t->section,
                 t->key, t->section, t->key);
        return -1;
    }
    if (p->kind != CHUTE_PARAM_REAL && p->kind != CHUTE_PARAM_INT &&
        p->kind != CONFIG_PARAM_TEMPERATURE && !list) {
        snprintf(msg, msglen, "[%s] '%s' is not a number", t->section, t->key);
        return -1;
    }
    void *field = (char *)base + p->offset;
    if (list) {
        if (t->minor < 1) {
            chute_list_1_0 *l = field;
            if (t->item >= l->n) {
                snprintf(msg, msglen, "[%s] '%s' has %d items: [%ld] is not one", t->section,
                         t->key, l->n, t->item);
                return -1;
            }
            t->field = &l->v[t->item];
        } else {
            chute_list *l = field;
            if (t->item >= l->n) {
                snprintf(msg, msglen, "[%s] '%s' has %d items: [%ld] is not one", t->section,
                         t->key, l->n, t->item);
                return -1;
            }
            t->field = (double *)l->v + t->item;
        }
    } else {
        t->field = field;
    }
    return 0;
}

int config_refresh(config_system *cs, char *msg, size_t msglen)
{
    if (cs->canopy.fill_law == CHUTE_FILL_CONSTANT_N)
        cs->canopy.fill_constant.value = cs->canopy_fill_constant;
    if (!isnan(cs->canopy_growth_exponent))
        cs->canopy.growth_exponent.value = cs->canopy_growth_exponent;
    if (!isnan(cs->canopy_cx))
        cs->canopy.cx.value = cs->canopy_cx;
    if (!isnan(cs->canopy_added_mass))
        cs->canopy.added_mass_coefficient.value = cs->canopy_added_mass;
    if (!isnan(cs->canopy_dp_ratio))
        cs->canopy.projected_diameter_ratio.value = cs->canopy_dp_ratio;
    lines_damping(cs);
    if (cs->system.canopy_mass_kg > cs->system.parachute_mass_kg) {
        snprintf(msg, msglen, "[canopy] 'canopy_weight': the canopy cannot weigh more than the "
                              "complete parachute ('parachute_weight')");
        return -1;
    }
    for (size_t i = 0; i < cs->n_altitudes; i++) {
        double landing;
        if (config_landing(cs, cs->release_altitudes_m[i], &landing, msg, msglen) != 0)
            return -1;
    }
    return 0;
}
