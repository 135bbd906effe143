#include "units.h"

#include "chuteperf/physics.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <udunits2.h>

struct units {
    ut_system *sys;
    ut_unit *si[CHUTE_DIM_COUNT_];
    ut_unit *newton; /* a weight may be given as a force */
};

static const char *const dim_names[CHUTE_DIM_COUNT_] = {
    "dimensionless", "length", "area", "mass", "force", "speed", "time"};
static const char *const si_symbols[CHUTE_DIM_COUNT_] = {
    "1", "m", "m^2", "kg", "N", "m/s", "s"};
/* Examples shown when a unit is missing. */
static const char *const dim_examples[CHUTE_DIM_COUNT_] = {
    "0.7", "'35 ft' or '10.7 m'", "'6 ft^2' or '0.56 m^2'", "'250 lb' or '113 kg'",
    "'375 lbf' or '1668 N'", "'60 kt', '101 ft/s' or '30.9 m/s'", "'2 s'"};

const char *units_dimension_name(chute_dimension dim)
{
    return (unsigned)dim < CHUTE_DIM_COUNT_ ? dim_names[dim] : "unknown";
}

const char *units_si_symbol(chute_dimension dim)
{
    return (unsigned)dim < CHUTE_DIM_COUNT_ ? si_symbols[dim] : "?";
}

units *units_open(char *err, size_t errlen)
{
    /* udunits2 prints to stderr by default; its statuses are checked instead. */
    ut_set_error_message_handler(ut_ignore);
    units *u = calloc(1, sizeof *u);
    if (!u) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    u->sys = ut_read_xml(NULL);
    if (!u->sys) {
        snprintf(err, errlen, "cannot read the udunits2 unit database (is udunits-data installed?)");
        free(u);
        return NULL;
    }
    for (int d = 0; d < CHUTE_DIM_COUNT_; d++) {
        u->si[d] = ut_parse(u->sys, si_symbols[d], UT_ASCII);
        if (!u->si[d]) {
            snprintf(err, errlen, "udunits2 does not know the SI unit '%s'", si_symbols[d]);
            units_close(u);
            return NULL;
        }
    }
    u->newton = u->si[CHUTE_DIM_FORCE];
    return u;
}

void units_close(units *u)
{
    if (!u)
        return;
    for (int d = 0; d < CHUTE_DIM_COUNT_; d++)
        ut_free(u->si[d]);
    ut_free_system(u->sys);
    free(u);
}

/* Strict decimal grammar: [+-]digits[.digits][(e|E)[+-]digits], or with the
 * digits only after the point.  No hex, no "nan", no "inf".  Returns the
 * length scanned, 0 if no number starts here. */
static size_t scan_number(const char *s)
{
    size_t i = 0, digits = 0;
    if (s[i] == '+' || s[i] == '-')
        i++;
    while (isdigit((unsigned char)s[i])) {
        i++;
        digits++;
    }
    if (s[i] == '.') {
        i++;
        while (isdigit((unsigned char)s[i])) {
            i++;
            digits++;
        }
    }
    if (digits == 0)
        return 0;
    if (s[i] == 'e' || s[i] == 'E') {
        size_t j = i + 1;
        if (s[j] == '+' || s[j] == '-')
            j++;
        if (isdigit((unsigned char)s[j])) {
            while (isdigit((unsigned char)s[j]))
                j++;
            i = j;
        }
    }
    return i;
}

static const char *skip_space(const char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    return s;
}

/* Parses the number at the start of text; *rest points after it. */
static int parse_leading_number(const char *text, double *value, const char **rest,
                                char *err, size_t errlen)
{
    const char *s = skip_space(text);
    size_t n = scan_number(s);
    if (n == 0) {
        snprintf(err, errlen, "'%s' is not a number", text);
        return -1;
    }
    char buf[128];
    if (n >= sizeof buf) {
        snprintf(err, errlen, "'%.40s...' is too long for a number", text);
        return -1;
    }
    memcpy(buf, s, n);
    buf[n] = '\0';
    errno = 0;
    double v = strtod(buf, NULL);
    if (errno == ERANGE && !isfinite(v)) {
        snprintf(err, errlen, "'%s' is out of the range of a number", buf);
        return -1;
    }
    if (errno == ERANGE && v == 0.0 && strspn(buf, "+-0.eE") != n) {
        snprintf(err, errlen, "'%s' is too small to represent", buf);
        return -1;
    }
    *value = v;
    *rest = skip_space(s + n);
    return 0;
}

int units_parse_number(const char *text, double *value, char *err, size_t errlen)
{
    const char *rest;
    if (parse_leading_number(text, value, &rest, err, errlen) != 0)
        return -1;
    if (*rest) {
        snprintf(err, errlen, "'%s' is not a number (unexpected '%s')", text, rest);
        return -1;
    }
    return 0;
}

int units_parse_quantity(units *u, const char *text, chute_dimension dim,
                         double *si, char *err, size_t errlen)
{
    double v;
    const char *unit;
    if ((unsigned)dim >= CHUTE_DIM_COUNT_) {
        snprintf(err, errlen, "unknown dimension %d", (int)dim);
        return -1;
    }
    if (parse_leading_number(text, &v, &unit, err, errlen) != 0)
        return -1;
    if (*unit == '\0') {
        if (dim == CHUTE_DIM_NONE) {
            *si = v;
            return 0;
        }
        snprintf(err, errlen, "'%s' has no unit; a %s needs one, for example %s", text,
                 dim_names[dim], dim_examples[dim]);
        return -1;
    }
    /* A unit never starts with a number: "35 2" would otherwise be read as
     * 35 scaled by 2. */
    if (isdigit((unsigned char)*unit) || *unit == '+' || *unit == '-' || *unit == '.') {
        snprintf(err, errlen, "'%s': expected one number followed by a unit", text);
        return -1;
    }
    ut_unit *given = ut_parse(u->sys, unit, UT_ASCII);
    if (!given) {
        snprintf(err, errlen, "'%s': unknown unit '%s'", text, unit);
        return -1;
    }
    ut_unit *target = u->si[dim];
    double scale = 1.0;
    if (!ut_are_convertible(given, target)) {
        /* A weight given as a force: m = W / g0, exact by definition. */
        if (dim == CHUTE_DIM_MASS && ut_are_convertible(given, u->newton)) {
            target = u->newton;
            scale = 1.0 / CHUTE_G0;
        } else {
            snprintf(err, errlen, "'%s': '%s' is not a unit of %s (expected a unit convertible to %s)",
                     text, unit, dim_names[dim], si_symbols[dim]);
            ut_free(given);
            return -1;
        }
    }
    cv_converter *cv = ut_get_converter(given, target);
    ut_free(given);
    if (!cv) {
        snprintf(err, errlen, "'%s': cannot convert '%s' to %s", text, unit, si_symbols[dim]);
        return -1;
    }
    double out = cv_convert_double(cv, v) * scale;
    cv_free(cv);
    if (!isfinite(out)) {
        snprintf(err, errlen, "'%s' is out of range once converted to %s", text, si_symbols[dim]);
        return -1;
    }
    *si = out;
    return 0;
}

/* Exact definitions: 1 ft = 0.3048 m, 1 lbf = 4.4482216152605 N. */
#define FT 0.3048
#define LBF 4.4482216152605
#define LB 0.45359237

double units_out_factor(units_system sys, chute_dimension dim)
{
    if (sys == UNITS_SI)
        return 1.0;
    switch (dim) {
    case CHUTE_DIM_LENGTH:
        return 1.0 / FT;
    case CHUTE_DIM_AREA:
        return 1.0 / (FT * FT);
    case CHUTE_DIM_MASS:
        return 1.0 / LB;
    case CHUTE_DIM_FORCE:
        return 1.0 / LBF;
    case CHUTE_DIM_SPEED:
        return 1.0 / FT;
    default:
        return 1.0;
    }
}

const char *units_out_symbol(units_system sys, chute_dimension dim)
{
    static const char *const imperial[CHUTE_DIM_COUNT_] = {"", "ft", "ft^2", "lb", "lbf", "ft/s", "s"};
    static const char *const si[CHUTE_DIM_COUNT_] = {"", "m", "m^2", "kg", "N", "m/s", "s"};
    if ((unsigned)dim >= CHUTE_DIM_COUNT_)
        return "?";
    return sys == UNITS_SI ? si[dim] : imperial[dim];
}
