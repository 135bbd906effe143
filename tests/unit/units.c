/* The grammar of a value (docs/ini-format.md, "Values and units"): every spelling the
 * program accepts, to its exact SI value, and every class it refuses, with
 * the part of the message that names the reason. */
#include "check.h"

#include "system/config.h"
#include "system/units.h"

#include <stdlib.h>

static units *u;

#define FT 0.3048
#define IN 0.0254
#define LB 0.45359237
#define LBF 4.4482216152605
#define KT (1852.0 / 3600.0)

typedef struct accepted {
    const char *text;
    chute_dimension dim;
    double si;
} accepted;

static const accepted accepted_values[] = {
    /* numbers */
    {"0.7", CHUTE_DIM_NONE, 0.7},
    {"+2", CHUTE_DIM_NONE, 2},
    {"-2.5", CHUTE_DIM_NONE, -2.5},
    {".5", CHUTE_DIM_NONE, 0.5},
    {"5.", CHUTE_DIM_NONE, 5},
    {"1e3", CHUTE_DIM_NONE, 1000},
    {"1E3", CHUTE_DIM_NONE, 1000},
    {"2.5e-3", CHUTE_DIM_NONE, 0.0025},
    {"2.5E+3", CHUTE_DIM_NONE, 2500},
    {"  0.7\t", CHUTE_DIM_NONE, 0.7},
    /* percentages */
    {"32 %", CHUTE_DIM_NONE, 0.32},
    {"32%", CHUTE_DIM_NONE, 0.32},
    {"32 percent", CHUTE_DIM_NONE, 0.32},
    /* lengths */
    {"1 ft", CHUTE_DIM_LENGTH, FT},
    {"35ft", CHUTE_DIM_LENGTH, 35 * FT},
    {" 35\tft ", CHUTE_DIM_LENGTH, 35 * FT},
    {"1e3 ft", CHUTE_DIM_LENGTH, 1000 * FT},
    {"1E3 ft", CHUTE_DIM_LENGTH, 1000 * FT},
    {"1 feet", CHUTE_DIM_LENGTH, FT},
    {"1 foot", CHUTE_DIM_LENGTH, FT},
    {"1 in", CHUTE_DIM_LENGTH, IN},
    {"1 inch", CHUTE_DIM_LENGTH, IN},
    {"1 yd", CHUTE_DIM_LENGTH, 0.9144},
    {"1 mi", CHUTE_DIM_LENGTH, 1609.344},
    {"1 mile", CHUTE_DIM_LENGTH, 1609.344},
    {"1 nmi", CHUTE_DIM_LENGTH, 1852},
    {"1 NM", CHUTE_DIM_LENGTH, 1852},
    {"1 nautical_mile", CHUTE_DIM_LENGTH, 1852},
    {"1 m", CHUTE_DIM_LENGTH, 1},
    {"1 cm", CHUTE_DIM_LENGTH, 0.01},
    {"1 mm", CHUTE_DIM_LENGTH, 0.001},
    {"1 km", CHUTE_DIM_LENGTH, 1000},
    {"1 ft^2/ft", CHUTE_DIM_LENGTH, FT},
    /* areas */
    {"1 ft^2", CHUTE_DIM_AREA, FT * FT},
    {"1 ft**2", CHUTE_DIM_AREA, FT * FT},
    {"1 ft^+2", CHUTE_DIM_AREA, FT * FT},
    {"1 ft\xC2\xB2", CHUTE_DIM_AREA, FT * FT},        /* ft² */
    {"1 sq ft", CHUTE_DIM_AREA, FT * FT},
    {"1 sqft", CHUTE_DIM_AREA, FT * FT},
    {"1 square feet", CHUTE_DIM_AREA, FT * FT},
    {"1 sq in", CHUTE_DIM_AREA, 0.00064516},
    {"1 sqin", CHUTE_DIM_AREA, 0.00064516},
    {"1 in^2", CHUTE_DIM_AREA, 0.00064516},
    {"1 in\xC2\xB2", CHUTE_DIM_AREA, 0.00064516},
    {"1 m^2", CHUTE_DIM_AREA, 1},
    {"1 m\xC2\xB2", CHUTE_DIM_AREA, 1},
    {"1 cm^2", CHUTE_DIM_AREA, 1e-4},
    {"1 ft ft", CHUTE_DIM_AREA, FT * FT},
    {"1 ft*ft", CHUTE_DIM_AREA, FT * FT},
    {"1 ft * ft", CHUTE_DIM_AREA, FT * FT},
    {"1 ft.ft", CHUTE_DIM_AREA, FT * FT},
    {"1 ft\xC2\xB7" "ft", CHUTE_DIM_AREA, FT * FT},   /* ft·ft */
    {"1 ft\xC2\xB3/ft", CHUTE_DIM_AREA, FT * FT},     /* ft³/ft */
    {"1 ft\xC2\xB3 ft\xE2\x81\xBB\xC2\xB9", CHUTE_DIM_AREA, FT * FT}, /* ft³ ft⁻¹ */
    {"1 ft^3 / ft", CHUTE_DIM_AREA, FT * FT},
    /* masses, and weights given as forces */
    {"1 lb", CHUTE_DIM_MASS, LB},
    {"1 lbs", CHUTE_DIM_MASS, LB},
    {"1 lbm", CHUTE_DIM_MASS, LB},
    {"1 pound", CHUTE_DIM_MASS, LB},
    {"16 oz", CHUTE_DIM_MASS, LB},
    {"1 oz", CHUTE_DIM_MASS, 0.028349523125},
    {"1 slug", CHUTE_DIM_MASS, LBF / FT},
    {"1 kg", CHUTE_DIM_MASS, 1},
    {"1 g", CHUTE_DIM_MASS, 0.001},
    {"1 lbf", CHUTE_DIM_MASS, LB},
    {"9.80665 N", CHUTE_DIM_MASS, 1},
    {"1 kgf", CHUTE_DIM_MASS, 1},
    /* forces */
    {"1 lbf", CHUTE_DIM_FORCE, LBF},
    {"1 kip", CHUTE_DIM_FORCE, 1000 * LBF},
    {"1 N", CHUTE_DIM_FORCE, 1},
    {"1 kN", CHUTE_DIM_FORCE, 1000},
    {"1 daN", CHUTE_DIM_FORCE, 10},
    {"1 kgf", CHUTE_DIM_FORCE, 9.80665},
    {"1 kg m/s^2", CHUTE_DIM_FORCE, 1},
    {"1 kg*m*s**-2", CHUTE_DIM_FORCE, 1},
    {"1 slug ft/s^2", CHUTE_DIM_FORCE, LBF},
    /* speeds */
    {"1 kt", CHUTE_DIM_SPEED, KT},
    {"1 kn", CHUTE_DIM_SPEED, KT},
    {"1 kts", CHUTE_DIM_SPEED, KT},
    {"1 knot", CHUTE_DIM_SPEED, KT},
    {"1 knots", CHUTE_DIM_SPEED, KT},
    {"1 nmi/h", CHUTE_DIM_SPEED, KT},
    {"1 mph", CHUTE_DIM_SPEED, 0.44704},
    {"1 mi/h", CHUTE_DIM_SPEED, 0.44704},
    {"1 fps", CHUTE_DIM_SPEED, FT},
    {"1 ft/s", CHUTE_DIM_SPEED, FT},
    {"1 ft/sec", CHUTE_DIM_SPEED, FT},
    {"1 ft / s", CHUTE_DIM_SPEED, FT},
    {"1 ft s^-1", CHUTE_DIM_SPEED, FT},
    {"1 ft s\xE2\x81\xBB\xC2\xB9", CHUTE_DIM_SPEED, FT}, /* ft s⁻¹ */
    {"1 ft\xE2\x81\xBA\xC2\xB2", CHUTE_DIM_AREA, FT * FT}, /* ft⁺² */
    {"1 ft\xE2\x81\xB0\xC2\xB2", CHUTE_DIM_AREA, FT * FT}, /* ft⁰²: a leading zero */
    {"1 m\xE2\x81\xB4 m\xE2\x81\xBB\xC2\xB3", CHUTE_DIM_LENGTH, 1.0}, /* m⁴ m⁻³ */
    {"1 ft/min", CHUTE_DIM_SPEED, FT / 60},
    {"1 kph", CHUTE_DIM_SPEED, 1 / 3.6},
    {"1 km/h", CHUTE_DIM_SPEED, 1 / 3.6},
    {"1 m/s", CHUTE_DIM_SPEED, 1},
    {"60kt", CHUTE_DIM_SPEED, 60 * KT},
    /* times */
    {"1 s", CHUTE_DIM_TIME, 1},
    {"1 sec", CHUTE_DIM_TIME, 1},
    {"1 ms", CHUTE_DIM_TIME, 0.001},
    {"1 min", CHUTE_DIM_TIME, 60},
    {"1 h", CHUTE_DIM_TIME, 3600},
    {"1 hr", CHUTE_DIM_TIME, 3600},
    {"1 hour", CHUTE_DIM_TIME, 3600},
};

typedef struct refused {
    const char *text;
    chute_dimension dim;
    const char *fragment;
} refused;

static const refused refused_values[] = {
    /* an SI prefix on a unit that is not SI: '35 mft' is no 0.035 ft */
    {"35 mft", CHUTE_DIM_LENGTH, "'mft' is the SI prefix 'm' on 'ft', which is not an SI unit"},
    {"1 kft", CHUTE_DIM_LENGTH, "'kft' is the SI prefix 'k' on 'ft', which is not an SI unit"},
    {"2 kilofoot", CHUTE_DIM_LENGTH, "the SI prefix 'kilo' on 'foot'"},
    {"1 klbf", CHUTE_DIM_FORCE, "'klbf' is the SI prefix 'k' on 'lbf'"},
    {"3 Mlb", CHUTE_DIM_MASS, "the SI prefix 'M' on 'lb'"},
    {"5 mkt", CHUTE_DIM_SPEED, "the SI prefix 'm' on 'kt'"},
    {"2 kmin", CHUTE_DIM_TIME, "the SI prefix 'k' on 'min'"},
    {"1 cft^2", CHUTE_DIM_AREA, "the SI prefix 'c' on 'ft'"},
    /* reciprocals: udunits2 converts a unit into its inverse */
    {"25 ft^-1", CHUTE_DIM_LENGTH, "'ft^-1' is not a unit of length"},
    {"25 ft/ft*ft", CHUTE_DIM_LENGTH, "'ft/ft*ft' is not a unit of length"},
    {"0.01 s/m", CHUTE_DIM_SPEED, "'s/m' is not a unit of speed"},
    {"0.5 Hz", CHUTE_DIM_TIME, "'Hz' is not a unit of time"},
    {"2 m^-2", CHUTE_DIM_AREA, "'m^-2' is not a unit of area"},
    {"0.01 kg^-1", CHUTE_DIM_MASS, "'kg^-1' is not a unit of mass"},
    {"0.01 N^-1", CHUTE_DIM_MASS, "'N^-1' is not a unit of mass"},
    {"3 lbf^-1", CHUTE_DIM_FORCE, "'lbf^-1' is not a unit of force"},
    /* numbers */
    {"high", CHUTE_DIM_NONE, "'high' is not a number"},
    {"nan", CHUTE_DIM_NONE, "'nan' is not a number"},
    {"NaN ft", CHUTE_DIM_LENGTH, "'NaN ft' is not a number"},
    {"inf", CHUTE_DIM_NONE, "'inf' is not a number"},
    {"-infinity ft", CHUTE_DIM_LENGTH, "is not a number"},
    {"0x10", CHUTE_DIM_NONE, "'0x10' is a hexadecimal number"},
    {"-0X1p3 ft", CHUTE_DIM_LENGTH, "is a hexadecimal number"},
    {"1e999 ft", CHUTE_DIM_LENGTH, "'1e999' is out of the range of a number"},
    {"1e-999 ft", CHUTE_DIM_LENGTH, "'1e-999' is too small to represent"},
    {"1e308 mi", CHUTE_DIM_LENGTH, "out of range once converted to m"},
    {"35", CHUTE_DIM_LENGTH, "'35' has no unit; a length needs one"},
    {"6..0 ft^2", CHUTE_DIM_AREA, "expected one number followed by a unit, found a second number '.0 ft^2'"},
    {"250 2", CHUTE_DIM_MASS, "found a second number '2'"},
    {"0.5 0.7", CHUTE_DIM_NONE, "found a second number '0.7'"},
    /* numbers in the unit: udunits2 would multiply */
    {"35 ft 2", CHUTE_DIM_LENGTH, "'35 ft 2': a number after the unit ('2')"},
    {"35 ft/2", CHUTE_DIM_LENGTH, "a number after the unit ('2')"},
    {"35 ft*2", CHUTE_DIM_LENGTH, "a number after the unit ('2')"},
    {"35 ft .5", CHUTE_DIM_LENGTH, "a number after the unit ('.5')"},
    {"35 ft.5", CHUTE_DIM_LENGTH, "a number after the unit ('.5')"},
    {"35 ft\xC2\xB2" "3", CHUTE_DIM_AREA, "a number after the unit ('3')"},
    {"35 ft2", CHUTE_DIM_AREA, "a number inside the unit ('ft2'): a power is written 'ft^2'"},
    {"35 x10 ft", CHUTE_DIM_LENGTH, "a number inside the unit ('x10')"},
    {"35 ft since 1970", CHUTE_DIM_LENGTH, "a number after the unit ('1970')"},
    /* two quantities in one value */
    {"1000 ft 2000 ft", CHUTE_DIM_LENGTH, "two values, '1000 ft' and '2000 ft': is a comma missing?"},
    {"60 kt 90 kt", CHUTE_DIM_SPEED, "two values, '60 kt' and '90 kt': is a comma missing?"},
    {"1000 ft 2000 ft 3000 ft", CHUTE_DIM_LENGTH, "two values, '1000 ft' and '2000 ft 3000 ft': is a comma missing?"},
    {"5 ft 6 in", CHUTE_DIM_LENGTH, "two quantities, '5 ft' and '6 in': a value is one number followed by one unit"},
    {"35,5 ft", CHUTE_DIM_LENGTH, "a comma in a single value (',5 ft')"},
    /* a comment without a blank before it */
    {"15 ft;note", CHUTE_DIM_LENGTH, "';note' looks like a comment without a blank before its ';': write '15 ft ;note'"},
    {"15 ft#note", CHUTE_DIM_LENGTH, "'#note' looks like a comment without a blank before its '#'"},
    {"0.7;C_D", CHUTE_DIM_NONE, "';C_D' looks like a comment"},
    /* offsets, logarithms, constants */
    {"25 ft @ 10", CHUTE_DIM_LENGTH, "'25 ft @ 10': '@ 10' is an offset"},
    {"25 ft@10", CHUTE_DIM_LENGTH, "'@10' is an offset"},
    {"3 lg(re 1 m)", CHUTE_DIM_LENGTH, "'lg(re 1 m)' is a logarithm"},
    {"3 ln(re 1 m)", CHUTE_DIM_LENGTH, "'ln(re 1 m)' is a logarithm"},
    {"3 log(re 1 m)", CHUTE_DIM_LENGTH, "'log(re 1 m)' is a logarithm"},
    {"3 lb(re 1 kg)", CHUTE_DIM_MASS, "'lb(re 1 kg)' is a logarithm"},
    {"3 lg (re 1 m)", CHUTE_DIM_LENGTH, "parentheses are not part of a unit"},
    {"250 (lb)", CHUTE_DIM_MASS, "'(lb)': parentheses are not part of a unit"},
    {"250 lb)", CHUTE_DIM_MASS, "')': parentheses are not part of a unit"},
    {"35 pi ft", CHUTE_DIM_LENGTH, "'pi' is a pure number, not a unit"},
    {"35 ft pi", CHUTE_DIM_LENGTH, "'pi' is a pure number, not a unit"},
    {"35 % ft", CHUTE_DIM_LENGTH, "'%' is a pure number, not a unit"},
    {"35 percent ft", CHUTE_DIM_LENGTH, "'percent' is a pure number, not a unit"},
    {"35 ppm ft", CHUTE_DIM_LENGTH, "'ppm' is a pure number, not a unit"},
    {"35 count ft", CHUTE_DIM_LENGTH, "'count' is a pure number, not a unit"},
    {"250 degC", CHUTE_DIM_MASS, "'degC' is not a unit of mass: it is a unit with an offset"},
    {"1500 degF", CHUTE_DIM_LENGTH, "'degF' is not a unit of length: it is a unit with an offset"},
    {"20 degC", CHUTE_DIM_NONE, "'degC' is a unit with an offset"},
    {"20 celsius", CHUTE_DIM_NONE, "'celsius' is a unit with an offset"},
    /* angles */
    {"40 degree", CHUTE_DIM_NONE, "'degree' is an angular unit: a dimensionless value is a plain number or a percentage"},
    {"0.7 rad", CHUTE_DIM_NONE, "'rad' is an angular unit"},
    {"0.7 radian", CHUTE_DIM_NONE, "'radian' is an angular unit"},
    {"1 arc_minute", CHUTE_DIM_NONE, "'arc_minute' is an angular unit"},
    {"1 sr", CHUTE_DIM_NONE, "'sr' is an angular unit"},
    {"40\xC2\xB0", CHUTE_DIM_NONE, "'\xC2\xB0': '\xC2\xB0' marks an angle or a temperature scale"},
    {"20 \xC2\xB0" "C", CHUTE_DIM_LENGTH, "'\xC2\xB0" "C': '\xC2\xB0' marks an angle"},
    {"35 ft rad", CHUTE_DIM_LENGTH, "'rad' is an angular unit, never part of a length"},
    {"35 degree ft", CHUTE_DIM_LENGTH, "'degree' is an angular unit"},
    {"1 rpm min ft", CHUTE_DIM_LENGTH, "'rpm' is an angular unit"},
    {"1 rpm ft", CHUTE_DIM_SPEED, "'rpm' is an angular unit"},
    /* powers */
    {"250 lb^4294967297", CHUTE_DIM_MASS, "the power in 'lb^4294967297' is out of range"},
    {"250 lb**4294967297", CHUTE_DIM_MASS, "the power in 'lb**4294967297' is out of range"},
    {"6 ft^5", CHUTE_DIM_AREA, "the power in 'ft^5' is out of range: a power is a whole number from -4 to 4, not 0"},
    {"6 ft^-5", CHUTE_DIM_AREA, "the power in 'ft^-5' is out of range"},
    {"6 ft^0", CHUTE_DIM_AREA, "the power in 'ft^0' is out of range"},
    {"6 ft\xE2\x81\xB5", CHUTE_DIM_AREA, "is out of range"}, /* ft⁵ */
    {"6 ft\xE2\x81\xB9", CHUTE_DIM_AREA, "is out of range"}, /* ft⁹: the last superscript digit */
    /* powers of several superscript digits, read as one number: ft¹² is 12 (out of
     * range), not 2 nor 1; ft⁰² is 2 with a leading zero; ft¹⁰⁰⁰⁰⁰ stays out of range */
    {"6 ft\xC2\xB9\xC2\xB2", CHUTE_DIM_AREA, "is out of range"},
    {"6 ft\xE2\x81\xBB\xC2\xB9\xC2\xB2", CHUTE_DIM_AREA, "is out of range"}, /* ft⁻¹² */
    {"6 ft\xC2\xB9\xE2\x81\xB0\xE2\x81\xB0\xE2\x81\xB0\xE2\x81\xB0\xE2\x81\xB0",
     CHUTE_DIM_AREA, "is out of range"}, /* ft¹⁰⁰⁰⁰⁰ */
    {"6 ft^2.5", CHUTE_DIM_AREA, "the power in 'ft^2.5' is not a whole number"},
    {"6 ft^", CHUTE_DIM_AREA, "'ft^' needs a whole number after its '^'"},
    {"6 ft**", CHUTE_DIM_AREA, "'ft**' needs a whole number after its '**'"},
    {"6 ft^x", CHUTE_DIM_AREA, "'ft^' needs a whole number"},
    {"6 ft ^2", CHUTE_DIM_AREA, "a power follows its unit without a blank"},
    {"6 ^2", CHUTE_DIM_AREA, "'^' needs a unit before it"},
    {"6 ft\xE2\x81\xBB", CHUTE_DIM_AREA, "has a superscript sign without a digit"},
    {"6 \xC2\xB2", CHUTE_DIM_AREA, "a superscript power follows its unit"},
    {"6 sq ft^2", CHUTE_DIM_AREA, "'sq' squares its unit, which then takes no power"},
    {"6 sq ft\xE2\x81\xB0", CHUTE_DIM_AREA, "'sq' squares its unit, which then takes no power"},
    {"6 sq ft\xC2\xB2", CHUTE_DIM_AREA, "'sq' squares its unit, which then takes no power"},
    /* a lead byte of no UTF-8 sequence, with continuation bytes after it */
    {"60 \xF8\x88\x80\x80\x80", CHUTE_DIM_SPEED, "unexpected byte 0xF8 in the unit"},
    /* a name longer than any unit's, the longest the grammar reads whole and
     * one beyond (the suggestions list only for the shorter) */
    {"60 kkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkk", CHUTE_DIM_SPEED,
     "unknown unit 'kkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkk' (units of speed: kt,"},
    {"60 kkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkk", CHUTE_DIM_SPEED,
     "unknown unit 'kkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkk'"},
    {"6 sq", CHUTE_DIM_AREA, "'sq' needs a unit after it, as in 'sq ft'"},
    {"6 sq 2", CHUTE_DIM_AREA, "'sq' needs a unit after it"},
    /* products and the '/' */
    {"1 ft/s/s", CHUTE_DIM_SPEED, "a second '/' ('/s'): a unit has at most one '/'"},
    {"35 ft/", CHUTE_DIM_LENGTH, "the unit ends in '/'"},
    {"35 ft*", CHUTE_DIM_LENGTH, "the unit ends in '*'"},
    {"35 ft.", CHUTE_DIM_LENGTH, "the unit ends in '.'"},
    {"35 ft \xC2\xB7", CHUTE_DIM_LENGTH, "the unit ends in '\xC2\xB7'"},
    {"35 /ft", CHUTE_DIM_LENGTH, "'/' needs a unit before it"},
    {"35 *ft", CHUTE_DIM_LENGTH, "'*' needs a unit before it"},
    {"35 ft**ft", CHUTE_DIM_LENGTH, "'ft**' needs a whole number"},
    {"35 ft\xC2\xB2s", CHUTE_DIM_LENGTH, "separate the units of a product by a blank, '*' or '.'"},
    {"1 m m m m m m m m m", CHUTE_DIM_LENGTH, "more than 8 units in a product"},
    /* characters outside the grammar */
    {"35 ft!", CHUTE_DIM_LENGTH, "unexpected '!' in the unit"},
    {"35 \xC2\xB5m", CHUTE_DIM_LENGTH, "unexpected '\xC2\xB5' in the unit"},
    /* one character whole, at each lead byte's lowest value: 3 and 4 bytes */
    {"35 \xE0\xA0\x80m", CHUTE_DIM_LENGTH, "unexpected '\xE0\xA0\x80' in the unit"},
    {"35 \xF0\x90\x80\x80m", CHUTE_DIM_LENGTH, "unexpected '\xF0\x90\x80\x80' in the unit"},
    {"35 \xC2\xA9m", CHUTE_DIM_LENGTH, "unexpected '\xC2\xA9' in the unit"},
    {"35 ft\x01", CHUTE_DIM_LENGTH, "unexpected byte 0x01 in the unit"},
    {"35 ft\r", CHUTE_DIM_LENGTH, "unexpected byte 0x0D in the unit"},
    {"35 ft\xC2", CHUTE_DIM_LENGTH, "unexpected byte 0xC2 in the unit"},
    {"35 ft \xB2", CHUTE_DIM_LENGTH, "unexpected byte 0xB2 in the unit"},
    {"35 ft \xE2\x81", CHUTE_DIM_LENGTH, "unexpected byte 0xE2 in the unit"},
    {"35 _ft", CHUTE_DIM_LENGTH, "unexpected '_' in the unit"},
    {"35 \"ft\"", CHUTE_DIM_LENGTH, "unexpected '\"' in the unit"},
    {"35 'ft'", CHUTE_DIM_LENGTH, "unexpected ''' in the unit"},
    /* unknown units: "did you mean" among the units of the dimension */
    {"250 lbz", CHUTE_DIM_MASS, "'250 lbz': unknown unit 'lbz' (did you mean 'lb'?)"},
    {"35 fr", CHUTE_DIM_LENGTH, "unknown unit 'fr' (did you mean 'ft'?)"},
    {"35 FT", CHUTE_DIM_LENGTH, "unknown unit 'FT' (did you mean 'ft'?)"},
    {"35 Ft", CHUTE_DIM_LENGTH, "unknown unit 'Ft' (did you mean 'ft'?)"},
    {"60 KTS", CHUTE_DIM_SPEED, "unknown unit 'KTS' (did you mean 'kts'?)"},
    {"60 ft/sex", CHUTE_DIM_SPEED, "unknown unit 'sex' (did you mean 'sec'?)"},
    {"375 lbff", CHUTE_DIM_FORCE, "unknown unit 'lbff' (did you mean 'lbf'?)"},
    {"2 sex", CHUTE_DIM_TIME, "unknown unit 'sex' (did you mean 'sec'?)"},
    {"6 sqm", CHUTE_DIM_AREA, "unknown unit 'sqm' (units of area: ft^2, sq ft, in^2, sq in, m^2, cm^2)"},
    {"250 zzz", CHUTE_DIM_MASS, "unknown unit 'zzz' (units of mass: lb, oz, slug, kg, g, or a weight as a force: lbf, N)"},
    {"375 zzz", CHUTE_DIM_FORCE, "unknown unit 'zzz' (units of force: lbf, kip, N, kN, daN, kgf)"},
    {"60 zzz", CHUTE_DIM_SPEED, "unknown unit 'zzz' (units of speed: kt, mph, ft/s, fps, km/h, m/s)"},
    {"2 zzz", CHUTE_DIM_TIME, "unknown unit 'zzz' (units of time: s, ms, min, h)"},
    {"35 zzz", CHUTE_DIM_LENGTH, "unknown unit 'zzz' (units of length: ft, in, yd, mi, nmi, m, cm, mm, km)"},
    {"32 percnt", CHUTE_DIM_NONE, "unknown unit 'percnt' (did you mean 'percent'?)"},
    {"0.7 foo", CHUTE_DIM_NONE, "unknown unit 'foo'; a dimensionless value is a plain number or a percentage"},
    {"35 ftttttttttttttttttttttttttttttttttttttttttttttttttttttttt", CHUTE_DIM_LENGTH, "unknown unit 'fttttttt"},
    /* units of another dimension */
    {"35 lbf", CHUTE_DIM_LENGTH, "'35 lbf': 'lbf' is not a unit of length but of force"},
    {"35 mph", CHUTE_DIM_LENGTH, "'mph' is not a unit of length but of speed"},
    {"35 ft/s", CHUTE_DIM_LENGTH, "'ft/s' is not a unit of length but of speed"},
    {"35 ft ft", CHUTE_DIM_LENGTH, "'ft ft' is not a unit of length but of area"},
    {"375 lb", CHUTE_DIM_FORCE, "'lb' is not a unit of force but of mass (did you mean 'lbf'?)"},
    {"375 lbs", CHUTE_DIM_FORCE, "'lbs' is not a unit of force but of mass (did you mean 'lbf'?)"},
    {"375 kg", CHUTE_DIM_FORCE, "'kg' is not a unit of force but of mass (did you mean 'kgf'?)"},
    {"375 kn", CHUTE_DIM_FORCE, "'kn' is not a unit of force but of speed (did you mean 'kN'?)"},
    {"60 s", CHUTE_DIM_SPEED, "'s' is not a unit of speed but of time"},
    {"1 mph^2", CHUTE_DIM_SPEED, "'mph^2' is not a unit of speed (units of speed:"},
    {"250 K", CHUTE_DIM_MASS, "'K' is not a unit of mass (units of mass:"},
    {"250 oz/s", CHUTE_DIM_MASS, "'oz/s' is not a unit of mass"},
    /* a dimensionless value: a plain number or a percentage */
    {"0.7 ft", CHUTE_DIM_NONE, "a dimensionless value takes no unit ('ft')"},
    {"0.7 pi", CHUTE_DIM_NONE, "a dimensionless value takes no unit ('pi')"},
    {"0.7 ppm", CHUTE_DIM_NONE, "a dimensionless value takes no unit ('ppm')"},
    {"0.7 sq ft", CHUTE_DIM_NONE, "a dimensionless value takes no unit ('sq ft')"},
    {"32 %^2", CHUTE_DIM_NONE, "a percentage is written '32 %' or '32 percent'"},
    {"32 % %", CHUTE_DIM_NONE, "a percentage is written '32 %'"},
    {"32 %/%", CHUTE_DIM_NONE, "a percentage is written '32 %'"},
    {"32 % ft", CHUTE_DIM_NONE, "a dimensionless value takes no unit ('ft')"},
};

/* Counts (CHUTE_PARAM_INT): a plain whole number. */
static const accepted accepted_counts[] = {
    {"30", CHUTE_DIM_NONE, 30}, {"3e1", CHUTE_DIM_NONE, 30}, {"1E2", CHUTE_DIM_NONE, 100},
    {"+4", CHUTE_DIM_NONE, 4},  {"30.0", CHUTE_DIM_NONE, 30}, {" 30 ", CHUTE_DIM_NONE, 30},
};

static const refused refused_counts[] = {
    {"3000 %", CHUTE_DIM_NONE, "'3000 %': a count is a plain whole number, never a percentage"},
    {"30%", CHUTE_DIM_NONE, "never a percentage"},
    {"30 percent", CHUTE_DIM_NONE, "never a percentage"},
    {"30 lines", CHUTE_DIM_NONE, "'30 lines': a count is a plain whole number, without a unit ('lines')"},
    {"30 degree", CHUTE_DIM_NONE, "without a unit ('degree')"},
    {"30 2", CHUTE_DIM_NONE, "a count is one plain whole number, found a second number '2'"},
    {"30.5", CHUTE_DIM_NONE, "'30.5' is not a whole number"},
    {"0x1e", CHUTE_DIM_NONE, "'0x1e' is a hexadecimal number"},
    {"nan", CHUTE_DIM_NONE, "'nan' is not a number"},
    {"30;x", CHUTE_DIM_NONE, "';x' looks like a comment without a blank before its ';'"},
};

static void check_accepted(void)
{
    char err[512];
    for (size_t i = 0; i < sizeof accepted_values / sizeof accepted_values[0]; i++) {
        const accepted *a = &accepted_values[i];
        double v = NAN;
        err[0] = '\0';
        int rc = units_parse_quantity(u, a->text, a->dim, &v, err, sizeof err);
        CHECK(rc == 0, "'%s' (%s) refused: %s", a->text, units_dimension_name(a->dim), err);
        if (rc == 0)
            CHECK_REL(v, a->si, 1e-13, a->text);
    }
    for (size_t i = 0; i < sizeof accepted_counts / sizeof accepted_counts[0]; i++) {
        double v = NAN;
        err[0] = '\0';
        int rc = units_parse_count(accepted_counts[i].text, &v, err, sizeof err);
        CHECK(rc == 0 && v == accepted_counts[i].si, "count '%s': rc %d, %g (%s)",
              accepted_counts[i].text, rc, v, err);
    }
}

/* A refused value: -1, the fragment in the message, the output untouched,
 * and no control character in the message. */
static void check_one_refused(int rc, double v, const char *err, const refused *r,
                              const char *what)
{
    CHECK(rc == -1, "%s '%s' (%s) accepted as %.17g", what, r->text,
          units_dimension_name(r->dim), v);
    CHECK(v == 12345.0, "%s '%s': the output was written on failure", what, r->text);
    CHECK_CONTAINS(err, r->fragment, r->text);
    int clean = 1;
    for (const char *p = err; *p; p++)
        clean &= (unsigned char)*p >= 0x20 && *p != 0x7F;
    CHECK(clean, "%s '%s': a control character in the message '%s'", what, r->text, err);
}

static void check_refused(void)
{
    char err[512];
    for (size_t i = 0; i < sizeof refused_values / sizeof refused_values[0]; i++) {
        const refused *r = &refused_values[i];
        double v = 12345.0;
        err[0] = '\0';
        int rc = units_parse_quantity(u, r->text, r->dim, &v, err, sizeof err);
        check_one_refused(rc, v, err, r, "value");
    }
    for (size_t i = 0; i < sizeof refused_counts / sizeof refused_counts[0]; i++) {
        const refused *r = &refused_counts[i];
        double v = 12345.0;
        err[0] = '\0';
        int rc = units_parse_count(r->text, &v, err, sizeof err);
        check_one_refused(rc, v, err, r, "count");
    }
}

/* What udunits2 would compute from an accepted text, made into arithmetic,
 * is refused: a second number, an offset, a logarithm, a comment glued on. */
static void check_no_arithmetic(void)
{
    static const char *const suffixes[] = {" 2", " 2 ft", "@10", " @ 10", "/2", "*2", "^2^2",
                                           ";x", "#x", " lg(re 1 m)", " pi", " degree", ")"};
    char text[256], err[512];
    for (size_t i = 0; i < sizeof accepted_values / sizeof accepted_values[0]; i++) {
        const accepted *a = &accepted_values[i];
        for (size_t j = 0; j < sizeof suffixes / sizeof suffixes[0]; j++) {
            snprintf(text, sizeof text, "%s%s", a->text, suffixes[j]);
            double v = 12345.0;
            int rc = units_parse_quantity(u, text, a->dim, &v, err, sizeof err);
            CHECK(rc == -1, "'%s' (%s) accepted as %.17g", text, units_dimension_name(a->dim), v);
        }
        if (a->dim != CHUTE_DIM_NONE) {
            /* The value again with its unit under a logarithm. */
            const char *unit = a->text + strspn(a->text, " \t+-.0123456789eE");
            snprintf(text, sizeof text, "3 lg(re 1 %s)", unit);
            double v = 12345.0;
            CHECK(units_parse_quantity(u, text, a->dim, &v, err, sizeof err) == -1,
                  "'%s' accepted", text);
        }
    }
    /* Angles never stand for dimensionless values, and percentages never
     * for counts. */
    static const char *const angles[] = {"degree", "degrees", "rad", "radian", "arc_minute",
                                         "arc_second", "sr", "turn", "revolution", "cycle"};
    for (size_t i = 0; i < sizeof angles / sizeof angles[0]; i++) {
        snprintf(text, sizeof text, "40 %s", angles[i]);
        double v = 12345.0;
        err[0] = '\0';
        int rc = units_parse_quantity(u, text, CHUTE_DIM_NONE, &v, err, sizeof err);
        CHECK(rc == -1 && strstr(err, "is an angular unit"), "'%s' dimensionless: rc %d, %s",
              text, rc, err);
    }
}

/* The units every message lists for a dimension are accepted for it. */
static void check_common_units(void)
{
    char err[512];
    for (int d = CHUTE_DIM_LENGTH; d < CHUTE_DIM_COUNT_; d++) {
        char list[256];
        snprintf(list, sizeof list, "%s", units_common((chute_dimension)d));
        int n = 0;
        for (char *item = strtok(list, ","); item; item = strtok(NULL, ",")) {
            const char *colon = strrchr(item, ':');
            const char *unit = colon ? colon + 1 : item;
            if (strncmp(unit, " or ", 4) == 0)
                continue;
            char text[64];
            snprintf(text, sizeof text, "2%s", unit);
            double v = NAN;
            CHECK(units_parse_quantity(u, text, (chute_dimension)d, &v, err, sizeof err) == 0 &&
                      v > 0,
                  "'%s', listed for %s, refused: %s", text, units_dimension_name((chute_dimension)d),
                  err);
            n++;
        }
        CHECK(n >= 4, "%s lists only %d units", units_dimension_name((chute_dimension)d), n);
    }
}

/* A list: the missing comma named; each item under the same grammar. */
static void check_lists(void)
{
    char err[512];
    double out[8];
    int n = config_parse_list(u, "1000 ft 2000 ft", CHUTE_DIM_LENGTH, -1e9, 1e9, out, 8, err,
                              sizeof err);
    CHECK(n == -1, "the list '1000 ft 2000 ft' gave %d items", n);
    CHECK_CONTAINS(err, "is a comma missing?", "missing comma");
    n = config_parse_list(u, "60 kt, 90 kts, 101 fps, 70 mph", CHUTE_DIM_SPEED, 0, 1e9, out, 8,
                          err, sizeof err);
    CHECK(n == 4, "the list of speeds gave %d items: %s", n, err);
    if (n == 4) {
        CHECK_REL(out[0], 60 * KT, 1e-13, "60 kt");
        CHECK_REL(out[1], 90 * KT, 1e-13, "90 kts");
        CHECK_REL(out[2], 101 * FT, 1e-13, "101 fps");
        CHECK_REL(out[3], 70 * 0.44704, 1e-13, "70 mph");
    }
    n = config_parse_list(u, "60 kt, 90 kt 2", CHUTE_DIM_SPEED, 0, 1e9, out, 8, err, sizeof err);
    CHECK(n == -1, "the list '60 kt, 90 kt 2' gave %d items", n);
    CHECK_CONTAINS(err, "'90 kt 2': a number after the unit ('2')", "list item with a factor");
}

/* A long value is quoted in part, cut at a character boundary. */
static void check_long_text(void)
{
    char text[1200], err[512];
    size_t n = (size_t)snprintf(text, sizeof text, "35 ft ");
    while (n + 2 < 1100) {
        text[n++] = '\xC2';
        text[n++] = '\xB2';
    }
    text[n] = '\0';
    double v = 12345.0;
    int rc = units_parse_quantity(u, text, CHUTE_DIM_LENGTH, &v, err, sizeof err);
    CHECK(rc == -1, "the long text was accepted");
    CHECK(strlen(err) < 400, "the message of a long text is %zu bytes", strlen(err));
    CHECK_CONTAINS(err, "...'", "long text cut");
    const char *cut = strstr(err, "...'");
    CHECK(cut && (unsigned char)cut[-1] == 0xB2, "the cut is not at a character boundary: %s",
          err);
}

/* A unit name of 48 letters and more is read no further than the grammar's
 * buffer: "unknown unit", with no suggestions; 47 letters are looked up. */
static void check_long_names(void)
{
    char text[80], err[512];
    for (int letters = 46; letters <= 49; letters++) {
        int n = snprintf(text, sizeof text, "60 ");
        for (int i = 0; i < letters; i++)
            text[n++] = 'k';
        text[n] = '\0';
        double v = 0;
        CHECK(units_parse_quantity(u, text, CHUTE_DIM_SPEED, &v, err, sizeof err) == -1,
              "%d letters accepted", letters);
        const char *end = err + strlen(err);
        int listed = strstr(err, "(units of speed:") != NULL;
        CHECK(listed == (letters < 48) && (listed || end[-1] == '\''),
              "%d letters: '%s'", letters, err);
    }
}

/* Out of range: a dimension past the last has no name or symbol. */
static void check_dimension_names(void)
{
    CHECK(strcmp(units_si_symbol(CHUTE_DIM_COUNT_), "?") == 0, "the symbol past the last");
    CHECK(strcmp(units_dimension_name(CHUTE_DIM_COUNT_), "unknown") == 0, "the name past the last");
    CHECK(strcmp(units_out_symbol(UNITS_IMPERIAL, CHUTE_DIM_COUNT_), "?") == 0,
          "the output symbol past the last");
    CHECK(strcmp(units_si_symbol(CHUTE_DIM_TIME), "s") == 0, "the last dimension's symbol");
    CHECK(strcmp(units_dimension_name(CHUTE_DIM_TIME), "time") == 0, "the last dimension's name");
}

int main(void)
{
    char err[512];
    check_dimension_names();
    u = units_open(err, sizeof err);
    if (!u) {
        printf("FAIL units_open: %s\n", err);
        return 1;
    }
    /* The output factors come from udunits2, and are the exact definitions. */
    CHECK_REL(units_out_factor(UNITS_IMPERIAL, CHUTE_DIM_LENGTH), 1 / 0.3048, 1e-15, "m in ft");
    CHECK_REL(units_out_factor(UNITS_IMPERIAL, CHUTE_DIM_AREA), 1 / (0.3048 * 0.3048), 1e-15,
              "m^2 in ft^2");
    CHECK_REL(units_out_factor(UNITS_IMPERIAL, CHUTE_DIM_MASS), 1 / 0.45359237, 1e-15, "kg in lb");
    CHECK_REL(units_out_factor(UNITS_IMPERIAL, CHUTE_DIM_FORCE), 1 / 4.4482216152605, 1e-15,
              "N in lbf");
    CHECK_REL(units_out_factor(UNITS_IMPERIAL, CHUTE_DIM_SPEED), 1 / 0.3048, 1e-15, "m/s in ft/s");
    CHECK(units_out_factor(UNITS_IMPERIAL, CHUTE_DIM_TIME) == 1.0, "s in s");
    CHECK(units_out_factor(UNITS_SI, CHUTE_DIM_FORCE) == 1.0, "SI is SI");
    CHECK_REL(units_knots_per_ms(), 3600.0 / 1852.0, 1e-15, "m/s in kt");
    check_accepted();
    check_refused();
    check_no_arithmetic();
    check_common_units();
    check_lists();
    check_long_text();
    check_long_names();
    units_close(u);
    return check_summary("units");
}
