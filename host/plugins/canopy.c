/* The built-in canopy types.  Constants: Knacke, Parachute Recovery Systems
 * Design Manual, NWC TP 6575 (1991), as docs/opening-methods.md collects them
 * (C_D0 and C_x from Tables 5-1 and 5-2, the fill constant n from Table 5-6,
 * the growth exponent j from Fig. 5-51); where Knacke prints a range, the
 * value is its midpoint and the source says so.  Filling laws: Haak's
 * equation where the report gives one (Eqn 3: 10 % extended skirt, and the
 * hemispherical canopy as Section VII fills it; Eqn 18: flat circular),
 * Knacke's t_f = n D_o / V_s for the other types, and none for the ringslot
 * canopy, which the report models under infinite mass only. */
#include "plugins/canopy.h"

#include "chuteperf/physics.h"

#include <math.h>
#include <string.h>

#define K51 "Knacke 1991, Table 5-1"
#define K52 "Knacke 1991, Table 5-2"
#define K56 "Knacke 1991, Table 5-6"
#define KJ "Knacke 1991, Fig. 5-51"
#define NOT_GIVEN(what) {NAN, "Knacke 1991 " what}
#define S_O "S_o = pi D_o^2 / 4, the nominal area: Knacke's C_D0 and C_x refer to it"
/* The enclosed and added air of a solid-cloth canopy: Ibrahim's apparent
 * mass of a cup, 1.068 (1 - 1.465 p - 0.25975 p^2 + 1.2626 p^3) times rho
 * (2/3) pi R_p^3, at porosity p = 0 (the larger, for the loads): 0.534 on
 * this model's volume (pi / 6) D_p^3.  A slotted canopy's depends on its
 * porosity, which the type does not fix. */
#define KA_SOLID {0.534, "Ibrahim (1965) as Guglieri 2012 (Int. J. Aerospace Eng. 182907) " \
                         "gives it: 1.068 rho (2/3) pi R_p^3 at porosity 0"}
#define KA_SLOTTED {NAN, "not given: a slotted canopy's depends on its porosity p (give " \
                         "added_mass_coefficient = 0.534 (1 - 1.465 p - 0.25975 p^2 + " \
                         "1.2626 p^3), Ibrahim 1965)"}
#define DP(v, what) {v, K51 ", D_p/D_o " what}
#define DP2(v, what) {v, K52 ", D_p/D_o " what}
#define HDR {CHUTE_ABI_MAJOR, CHUTE_ABI_MINOR, (uint32_t)sizeof(chute_canopy_constants)}

static const chute_canopy_constants extended_skirt = {
    HDR, "extended_skirt", CHUTE_FILL_HAAK, &chute_filling_eqn3,
    {2.0, KJ}, {1.4, K51}, {10.0, K56},
    {0.825, K51 ": 0.78-0.87 as printed; the midpoint"}, S_O, KA_SOLID,
    DP(0.68, "0.66-0.70 as printed; the midpoint")};

static const chute_canopy_constants flat_circular = {
    HDR, "flat_circular", CHUTE_FILL_HAAK, &chute_filling_eqn18,
    {2.0, KJ}, {1.7, K51}, {8.0, K56},
    {0.775, K51 ": 0.75-0.80 as printed; the midpoint"}, S_O, KA_SOLID,
    DP(0.685, "0.67-0.70 as printed; the midpoint")};

static const chute_canopy_constants hemispherical = {
    HDR, "hemispherical", CHUTE_FILL_HAAK, &chute_filling_eqn3,
    NOT_GIVEN("gives no j for the hemispherical canopy"), {1.6, K51},
    NOT_GIVEN("gives no fill constant for the hemispherical canopy"),
    {0.695, K51 ": 0.62-0.77 as printed; the midpoint"}, S_O, KA_SOLID,
    DP(0.66, "as printed")};

static const chute_canopy_constants ringslot = {
    HDR, "ringslot", CHUTE_FILL_NONE, NULL,
    {1.0, KJ}, {1.05, K52}, {14.0, K56},
    {0.605, K52 ": 0.56-0.65 as printed; the midpoint"}, S_O, KA_SLOTTED,
    DP2(0.685, "0.67-0.70 as printed; the midpoint")};

static const chute_canopy_constants extended_skirt_14 = {
    HDR, "extended_skirt_14", CHUTE_FILL_CONSTANT_N, NULL,
    {2.0, KJ}, {1.4, K51}, {12.0, K56},
    {0.825, K51 ": 0.75-0.90 as printed; the midpoint"}, S_O, KA_SOLID,
    DP(0.68, "0.66-0.70 as printed; the midpoint")};

static const chute_canopy_constants conical = {
    HDR, "conical", CHUTE_FILL_CONSTANT_N, NULL,
    {2.0, KJ}, {1.8, K51}, NOT_GIVEN("gives no fill constant for the conical canopy"),
    {0.825, K51 ": 0.75-0.90 as printed; the midpoint"}, S_O, KA_SOLID,
    DP(0.70, "as printed")};

static const chute_canopy_constants ringsail = {
    HDR, "ringsail", CHUTE_FILL_CONSTANT_N, NULL,
    NOT_GIVEN("gives no j for the ringsail canopy"), {1.10, K52}, {7.0, K56},
    {0.80, K52 ": 0.75-0.85 as printed; the midpoint"}, S_O, KA_SLOTTED,
    DP2(0.69, "as printed")};

static const chute_canopy_constants ribbon = {
    HDR, "ribbon", CHUTE_FILL_CONSTANT_N, NULL,
    {1.0, KJ}, {1.05, K52}, {14.0, K56},
    {0.50, K52 ": 0.45-0.55 as printed; the midpoint"}, S_O, KA_SLOTTED,
    DP2(0.685, "0.67 (flat) to 0.70 (conical) as printed; the midpoint")};

static const chute_canopy_constants cross = {
    HDR, "cross", CHUTE_FILL_CONSTANT_N, NULL,
    NOT_GIVEN("gives no j for the cross canopy"),
    {1.15, K51 ": 1.1-1.2 as printed; the midpoint"}, {11.7, K56},
    {0.725, K51 ": 0.60-0.85 as printed; the midpoint"}, S_O, KA_SOLID,
    DP(0.69, "0.66-0.72 as printed; the midpoint")};

static const chute_canopy_constants annular = {
    HDR, "annular", CHUTE_FILL_CONSTANT_N, NULL,
    NOT_GIVEN("gives no j for the annular canopy"), {1.4, K51},
    NOT_GIVEN("gives no fill constant for the annular canopy"),
    {0.90, K51 ": 0.85-0.95 as printed; the midpoint"}, S_O, KA_SOLID,
    DP(0.94, "as printed")};

static const canopy_module modules[] = {
    {"extended_skirt", "10 % flat extended skirt (solid cloth): Haak's Eqn 3",
     CHUTE_CANOPY_EXTENDED_SKIRT, &extended_skirt, 0},
    {"flat_circular", "flat circular (solid cloth): Haak's Eqn 18", CHUTE_CANOPY_FLAT_CIRCULAR,
     &flat_circular, 0},
    {"hemispherical", "hemispherical (solid cloth): Haak's Eqn 3, as Section VII fills the G-13",
     CHUTE_CANOPY_HEMISPHERICAL, &hemispherical, 0},
    {"ringslot", "ringslot (slotted): no finite-mass filling law; infinite mass (Section XI)",
     CHUTE_CANOPY_RINGSLOT, &ringslot, 1},
    {"extended_skirt_14", "14.3 % flat extended skirt (solid cloth): t_f = n D_o / V_s",
     CHUTE_CANOPY_RINGSLOT, &extended_skirt_14, 0},
    {"conical", "conical (solid cloth): t_f = n D_o / V_s", CHUTE_CANOPY_RINGSLOT, &conical, 0},
    {"ringsail", "ringsail (slotted): t_f = n D_o / V_s", CHUTE_CANOPY_RINGSLOT, &ringsail, 1},
    {"ribbon", "flat or conical ribbon (slotted): t_f = n D_o / V_s", CHUTE_CANOPY_RINGSLOT,
     &ribbon, 1},
    {"cross", "cross, or cruciform (solid cloth): t_f = n D_o / V_s", CHUTE_CANOPY_RINGSLOT,
     &cross, 0},
    {"annular", "annular (solid cloth): t_f = n D_o / V_s", CHUTE_CANOPY_RINGSLOT, &annular, 0},
};

#define N_MODULES (sizeof modules / sizeof modules[0])
_Static_assert(N_MODULES == CANOPY_TYPES, "one id per module");

const char *const canopy_type_ids[CANOPY_TYPES + 1] = {
    "extended_skirt", "flat_circular", "hemispherical", "ringslot", "extended_skirt_14",
    "conical",        "ringsail",      "ribbon",        "cross",    "annular",
    NULL};

size_t canopy_count(void)
{
    return N_MODULES;
}

const canopy_module *canopy_at(size_t i)
{
    return i < N_MODULES ? &modules[i] : NULL;
}

const canopy_module *canopy_find(const char *id)
{
    for (size_t i = 0; i < N_MODULES; i++)
        if (strcmp(modules[i].id, id) == 0)
            return &modules[i];
    return NULL;
}

int canopy_legacy_type(const chute_canopy_constants *c)
{
    if (c->fill_law != CHUTE_FILL_HAAK)
        return CHUTE_CANOPY_RINGSLOT;
    return c->filling == &chute_filling_eqn18 ? CHUTE_CANOPY_FLAT_CIRCULAR
                                              : CHUTE_CANOPY_EXTENDED_SKIRT;
}

void canopy_new_typicals(const canopy_module *m, const char **kv, char *buf, size_t len)
{
    const chute_canopy_constants *c = m->constants;
    const struct {
        const char *key;
        const chute_constant *k;
    } keys[] = {{"drag_coefficient", &c->cd0},
                {"fill_constant", &c->fill_constant},
                {"growth_exponent", &c->growth_exponent},
                {"cx", &c->cx},
                {"added_mass_coefficient", &c->added_mass_coefficient},
                {"projected_diameter_ratio", &c->projected_diameter_ratio}};
    size_t n = 0, used = 0;
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
        double v = keys[i].k->value;
        const char *src = keys[i].k->source;
        char why[120] = "";
        if (isnan(v) && keys[i].k == &c->growth_exponent && m->slotted) {
            v = 1.0; /* Knacke's j for slotted canopies */
            snprintf(why, sizeof why, "Knacke 1991, Fig. 5-51: 1 for slotted canopies (the "
                                      "type gives no j of its own)");
            src = why;
        }
        /* (a type whose law takes no fill constant refuses one: the generic
         * typical value stays, commented out) */
        if (isnan(v) || !src ||
            (keys[i].k == &c->fill_constant && c->fill_law != CHUTE_FILL_CONSTANT_N))
            continue;
        char *value = buf + used;
        int w = snprintf(value, len - used, "%g", v);
        if (w < 0 || (size_t)w + 1 >= len - used)
            break;
        used += (size_t)w + 1;
        char *source = buf + used;
        w = snprintf(source, len - used, "%s (canopy type %s)", src, m->id);
        if (w < 0 || (size_t)w + 1 >= len - used)
            break;
        used += (size_t)w + 1;
        kv[n++] = keys[i].key;
        kv[n++] = value;
        kv[n++] = source;
    }
    /* the diameter that gives the type's C_D0 the T-10's drag area (C_D S)_0
     * (its C_D 0.70 on 35 ft, the generic typical values): the load then
     * descends and opens as the T-10's does, whatever the type */
    const double t10_cd = 0.70, t10_d_ft = 35.0;
    if (c->cd0.value > 0.0 && n + 3 < 22) {
        char *value = buf + used;
        int w = snprintf(value, len - used, "%.3g ft", t10_d_ft * sqrt(t10_cd / c->cd0.value));
        if (w < 0 || (size_t)w + 1 >= len - used)
            goto end;
        used += (size_t)w + 1;
        char *source = buf + used;
        w = snprintf(source, len - used, "the T-10's drag area (C_D S)_0, 0.70 on 35 ft (Haak "
                                         "1966, Section II-A), at the C_D0 %g of canopy type %s",
                     c->cd0.value, m->id);
        if (w < 0 || (size_t)w + 1 >= len - used)
            goto end;
        kv[n++] = "nominal_diameter";
        kv[n++] = value;
        kv[n++] = source;
    }
end:
    kv[n] = NULL;
}

static const char *law_name(const chute_canopy_constants *c)
{
    switch (c->fill_law) {
    case CHUTE_FILL_HAAK:
        return c->filling == &chute_filling_eqn18 ? "Haak's filling equation with Eqn 18's "
                                                    "constants"
                                                  : "Haak's filling equation with Eqn 3's "
                                                    "constants";
    case CHUTE_FILL_CONSTANT_N:
        return "t_f = n D_o / V_s with the fill constant n (Knacke 1991, 5.5)";
    default:
        return "none under finite mass: inflation with mass = infinite only";
    }
}

static void constant_line(FILE *out, const char *what, const chute_constant *k)
{
    if (isnan(k->value))
        fprintf(out, ";   %-26s -      %s%s\n", what,
                strncmp(k->source, "not given", 9) ? "not given: " : "", k->source);
    else
        fprintf(out, ";   %-26s %-6g %s\n", what, k->value, k->source);
}

void canopy_describe(FILE *out, const canopy_module *m)
{
    const chute_canopy_constants *c = m->constants;
    fprintf(out, "; canopy type %s: %s\n", m->id, m->summary);
    fprintf(out, ";   %-26s %s\n", "filling law", law_name(c));
    constant_line(out, "growth exponent j", &c->growth_exponent);
    constant_line(out, "C_x", &c->cx);
    constant_line(out, "fill constant n", &c->fill_constant);
    constant_line(out, "typical C_D0", &c->cd0);
    fprintf(out, ";   %-26s %s\n", "reference area", c->reference_area);
    constant_line(out, "added-mass coefficient k_a", &c->added_mass_coefficient);
    constant_line(out, "D_p / D_o", &c->projected_diameter_ratio);
    fprintf(out, "; j and C_x are the opening-force methods' beside Eqn 4 ([inflation] "
                 "opening_force;\n; [canopy] growth_exponent and cx replace them); Eqn 4's Pflanz "
                 "x takes [inflation] pflanz_n\n; simulate grows the drag area as (c/t_f)^j past "
                 "(C_D S)_0 to C_x (Ludtke's over-inflation)\n; and carries the air k_a rho "
                 "(pi/6) D_p^3 ([canopy] added_mass_coefficient and\n; projected_diameter_ratio "
                 "replace them)\n[canopy]\ntype = %s\n",
            m->id);
    if (c->fill_law != CHUTE_FILL_CONSTANT_N)
        fprintf(out, "; (its filling law takes no fill constant: fill_constant is refused)\n");
    else if (isnan(c->fill_constant.value))
        fprintf(out, "; fill_constant is required: the type gives none (published values 4 "
                     "to 14)\nfill_constant = \n");
    else
        fprintf(out, "; fill_constant = %g      ; in place of the type's\n",
                c->fill_constant.value);
}
