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

/* Parse "35 ft", "1.925 ft^2", "32 %", "0.7" into SI for `dim`.  A value of
 * a dimension other than NONE must carry a unit.  Returns 0, or -1 with a
 * message (without file or key: the caller adds those) in err. */
int units_parse_quantity(units *u, const char *text, chute_dimension dim,
                         double *si, char *err, size_t errlen);

/* Parse a plain number (no unit) with the same strict grammar. */
int units_parse_number(const char *text, double *value, char *err, size_t errlen);

/* "length", "area", ... and the SI symbol "m", "m^2", ... of a dimension. */
const char *units_dimension_name(chute_dimension dim);
const char *units_si_symbol(chute_dimension dim);

/* Output systems. */
typedef enum units_system { UNITS_IMPERIAL = 0, UNITS_SI = 1 } units_system;

/* Factor that turns an SI value of `dim` into the output system's unit, and
 * that unit's symbol ("ft", "ft/s", "lbf", ...).  Speeds and lengths in the
 * imperial system are ft and ft/s, forces lbf, as in the report's tables. */
double units_out_factor(units_system sys, chute_dimension dim);
const char *units_out_symbol(units_system sys, chute_dimension dim);

#endif
