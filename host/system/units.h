/* Quantities with units at the edges of the program: INI values in, reports
 * out.  Input goes through udunits2; internally everything is SI. */
#ifndef CHUTEPERF_UNITS_H
#define CHUTEPERF_UNITS_H

#include "chuteperf/plugin.h"

#include <stddef.h>

typedef struct units units;

/* Load the udunits2 database.  Returns NULL and fills err on failure. */
units *units_open(char *err, size_t errlen);
void units_close(units *u);

/* Parse one quantity into SI for `dim`: a number, then one unit (the grammar
 * is in docs/ini-format.md, "Values and units"):
 *   - a value of a dimension other than NONE must carry a unit: names or
 *     symbols of udunits2 (with a prefix), or a field spelling (lbs, kn,
 *     kts, knots, fps, mph, sq ft, sq in, ...), each with an optional
 *     integer power from -4 to 4 (^2, **2, ²); a product by blank, '*', '.'
 *     or '·'; at most one '/'.  No numbers, constants, offsets ('@', degC),
 *     logarithms, angles or percentages in the unit.  A MASS may be given as
 *     a force (divided by g0).
 *   - a NONE value is a plain number, or a percentage ("32 %", "32
 *     percent"), never an angle.
 * Returns 0, or -1 with a message (without file or key: the caller adds
 * those) in err.  A value of a CHUTE_PARAM_INT parameter goes to
 * units_parse_count instead. */
int units_parse_quantity(units *u, const char *text, chute_dimension dim,
                         double *si, char *err, size_t errlen);

/* Parse a count (CHUTE_PARAM_INT): a plain whole number, with no unit and no
 * percentage ("3000 %" is refused).  The range is the caller's to check.
 * On error err gets "'30.5' is not a whole number" and the like. */
int units_parse_count(const char *text, double *value, char *err, size_t errlen);

/* The units engineers use for a dimension, for messages and help:
 * "ft, in, yd, mi, nmi, m, cm, mm, km", ... */
const char *units_common(chute_dimension dim);

/* "length", "area", ... and the SI symbol "m", "m^2", ... of a dimension. */
const char *units_dimension_name(chute_dimension dim);
const char *units_si_symbol(chute_dimension dim);

/* Energy (the landing energy): an output dimension of the host's only, which
 * no plugin's parameter or result has (outside chute_dimension's values on
 * purpose): J in SI, ft lbf in imperial (units_out_factor and the rest). */
#define UNITS_DIM_ENERGY ((chute_dimension)100)

/* Output systems. */
typedef enum units_system { UNITS_IMPERIAL = 0, UNITS_SI = 1 } units_system;

/* Factor that turns an SI value of `dim` into the output system's unit (from
 * udunits2's definitions, once units_open has read them), and that unit's
 * symbol ("ft", "ft/s", "lbf", ...).  Speeds and lengths in the
 * imperial system are ft and ft/s, forces lbf, as in the report's tables. */
double units_out_factor(units_system sys, chute_dimension dim);

/* Knots in one m/s (the table's V_o), from udunits2 as the factors above.
 * Both are worked out by units_open: NaN before it. */
double units_knots_per_ms(void);
const char *units_out_symbol(units_system sys, chute_dimension dim);
/* A temperature difference (the atmosphere's offset) in the output's units:
 * K for si, degF for imperial (1.8 per K); the symbol, and a column's
 * suffix. */
double units_out_temp_factor(units_system sys);
const char *units_out_temp_symbol(units_system sys);
const char *units_out_temp_suffix(units_system sys);

/* An angle: a number and deg, degree(s), the degree sign, rad or
 * radian(s); radians into *rad, or -1 with why in err.  The one reading of
 * an angle: [conditions] path_angle's and a plugin's CHUTE_DIM_ANGLE. */
int units_parse_angle(const char *text, double *rad, char *err, size_t errlen);

/* The suffix of a CSV column of that dimension: ft, fts, lbf, ms, n, ... */
const char *units_column_suffix(units_system us, chute_dimension dim);

#endif
