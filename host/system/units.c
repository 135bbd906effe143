#include "system/units.h"
#include "system/units_internal.h"

#include "plugins/loader.h"

#include "chuteperf/physics.h"
#include "base/suggest.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <udunits2.h>
#include <unistd.h>

/* ---- Tables --------------------------------------------------------------- */

static const char *const dim_names[CHUTE_DIM_COUNT_] = {
    "dimensionless", "length", "area", "mass", "force", "speed", "time", "angle"};
static const char *const dim_articles[CHUTE_DIM_COUNT_] = {
    "a dimensionless value", "a length", "an area", "a mass", "a force", "a speed", "a time",
    "an angle"};
static const char *const si_symbols[CHUTE_DIM_COUNT_] = {
    "1", "m", "m^2", "kg", "N", "m/s", "s", "rad"};
/* Examples shown when a unit is missing. */
static const char *const dim_examples[CHUTE_DIM_COUNT_] = {
    "0.7", "'35 ft' or '10.7 m'", "'6 ft^2' or '0.56 m^2'", "'250 lb' or '113 kg'",
    "'375 lbf' or '1668 N'", "'60 kt', '101 ft/s' or '30.9 m/s'", "'2 s'", "'45 deg'"};
/* The units engineers use for each dimension, as a user writes them. */
static const char *const dim_common[CHUTE_DIM_COUNT_] = {
    "a plain number or a percentage ('32 %')",
    "ft, in, yd, mi, nmi, m, cm, mm, km",
    "ft^2, sq ft, in^2, sq in, m^2, cm^2",
    "lb, oz, slug, kg, g, or a weight as a force: lbf, N",
    "lbf, kip, N, kN, daN, kgf",
    "kt, mph, ft/s, fps, km/h, m/s",
    "s, ms, min, h",
    "deg, degree, rad, radian"};
/* The unit names those are made of: the candidates of "did you mean". */
#define MAX_WORDS 16
static const char *const dim_words[CHUTE_DIM_COUNT_][MAX_WORDS] = {
    {"%", "percent", NULL},
    {"ft", "feet", "foot", "in", "inch", "yd", "mi", "mile", "nmi", "m", "cm", "mm", "km", NULL},
    {"ft", "feet", "in", "yd", "m", "cm", "mm", "sqft", "sqin", NULL},
    {"lb", "lbs", "oz", "slug", "kg", "g", "lbf", "N", NULL},
    {"lbf", "kip", "N", "kN", "daN", "kgf", NULL},
    {"kt", "kn", "kts", "knots", "mph", "fps", "ft", "m", "km", "mi", "s", "sec", "h", "hr", NULL},
    {"s", "sec", "ms", "min", "h", "hr", NULL},
    {"deg", "degree", "rad", "radian", NULL}};

/* Spellings of the field that udunits2 does not know, or knows as something
 * else ("mph" is a milli-phot, "nmi" a nano-mile, "oz" a fluid ounce), and
 * the udunits2 unit an engineer means by them. */
static const struct {
    const char *spelling, *udunits;
} field_spellings[] = {
    {"lbs", "lb"},         {"lbm", "lb"},
    {"kn", "knot"},        {"kts", "knot"},
    {"knots", "knot"},     {"fps", "ft/s"},
    {"mph", "mile/hour"},  {"kph", "km/hour"},
    {"nmi", "nautical_mile"}, {"NM", "nautical_mile"},
    {"oz", "lb/16"},       {"slug", "lbf*s^2/ft"},
    {"slugs", "lbf*s^2/ft"}, {"sqft", "ft^2"},
    {"sqin", "in^2"}};
#define N_FIELD (sizeof field_spellings / sizeof field_spellings[0])

struct units {
    ut_system *sys;
    ut_unit *si[CHUTE_DIM_COUNT_];
    ut_unit *newton; /* a weight may be given as a force */
    ut_unit *field[N_FIELD];
};

const char *units_dimension_name(chute_dimension dim)
{
    return (unsigned)dim < CHUTE_DIM_COUNT_ ? dim_names[dim] : "unknown";
}

const char *units_si_symbol(chute_dimension dim)
{
    return (unsigned)dim < CHUTE_DIM_COUNT_ ? si_symbols[dim] : "?";
}

const char *units_common(chute_dimension dim)
{
    return (unsigned)dim < CHUTE_DIM_COUNT_ ? dim_common[dim] : "";
}

static int output_factors(units *u);

#ifndef CHUTEPERF_UNITS_DB
#define CHUTEPERF_UNITS_DB ""
#endif

/* The first of: <dir of the program>/share/chuteperf/units.xml (the build
 * tree), <dir>/../share/chuteperf/units.xml and CHUTEPERF_UNITS_DB (the
 * installed one) that is a file.  Returns 1 with its path. */
static int units_db_path(char *path, size_t len)
{
    char exe[4096];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    const char *candidates[3] = {"/share/chuteperf/units.xml", "/../share/chuteperf/units.xml",
                                 NULL};
    if (n > 0) {
        exe[n] = '\0';
        char *slash = strrchr(exe, '/');
        if (slash)
            *slash = '\0';
        for (int i = 0; candidates[i]; i++) {
            snprintf(path, len, "%s%s", exe, candidates[i]);
            if (access(path, R_OK) == 0)
                return 1;
        }
    }
    snprintf(path, len, "%s", CHUTEPERF_UNITS_DB);
    return path[0] && access(path, R_OK) == 0;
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
    /* chuteperf's own part of udunits2's database (share/chuteperf-units.xml)
     * next to the program, in the build tree or installed, read in a
     * fraction of the time of the whole one; the whole one where it is not
     * there, or where UDUNITS2_XML_PATH names another. */
    const char *env = getenv("UDUNITS2_XML_PATH");
    char path[4200];
    /* The database is trusted as a plugin is (it turns every value of a
     * file into SI: a copy another user could write is refused, naming it). */
    const char *chosen = NULL;
    if (!env && units_db_path(path, sizeof path))
        chosen = path;
    else {
        ut_status st;
        chosen = ut_get_path_xml(NULL, &st);
    }
    char why[4400];
    if (chosen && loader_trusted_file(chosen, why, sizeof why) != 0) {
        snprintf(err, errlen, "the unit database: %s", why);
        free(u);
        return NULL;
    }
    if (!env && chosen == path)
        u->sys = ut_read_xml(path);
    if (!u->sys)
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
    for (size_t i = 0; i < N_FIELD; i++) {
        u->field[i] = ut_parse(u->sys, field_spellings[i].udunits, UT_ASCII);
        if (!u->field[i]) {
            snprintf(err, errlen, "udunits2 does not know the unit '%s'",
                     field_spellings[i].udunits);
            units_close(u);
            return NULL;
        }
    }
    if (output_factors(u) != 0) {
        snprintf(err, errlen, "udunits2 cannot convert into the output units (ft, lb, lbf, kt)");
        units_close(u);
        return NULL;
    }
    return u;
}

void units_close(units *u)
{
    if (!u)
        return;
    for (int d = 0; d < CHUTE_DIM_COUNT_; d++)
        ut_free(u->si[d]);
    for (size_t i = 0; i < N_FIELD; i++)
        ut_free(u->field[i]);
    ut_free_system(u->sys);
    free(u);
}

/* ---- The unit's names, judged by udunits2 ----------------------------------- */

/* What a unit of udunits2 is made of. */
typedef struct probe {
    int offset, angle, log, timestamp;
} probe;

static ut_status visit_basic(const ut_unit *unit, void *arg)
{
    /* The one dimensionless basic unit is the radian. */
    if (ut_is_dimensionless(unit))
        ((probe *)arg)->angle = 1;
    return UT_SUCCESS;
}

static ut_status visit_product(const ut_unit *unit, int count, const ut_unit *const *basics,
                               const int *powers, void *arg)
{
    (void)unit;
    (void)powers;
    for (int i = 0; i < count; i++)
        visit_basic(basics[i], arg);
    return UT_SUCCESS;
}

static ut_status visit_galilean(const ut_unit *unit, double scale, const ut_unit *under,
                                double offset, void *arg);

static ut_status visit_timestamp(const ut_unit *unit, const ut_unit *time_unit, double origin,
                                 void *arg)
{
    (void)unit;
    (void)time_unit;
    (void)origin;
    ((probe *)arg)->timestamp = 1;
    return UT_SUCCESS;
}

static ut_status visit_logarithmic(const ut_unit *unit, double base, const ut_unit *reference,
                                   void *arg)
{
    (void)unit;
    (void)base;
    (void)reference;
    ((probe *)arg)->log = 1;
    return UT_SUCCESS;
}

static const ut_visitor prober = {visit_basic, visit_product, visit_galilean, visit_timestamp,
                                  visit_logarithmic};

static ut_status visit_galilean(const ut_unit *unit, double scale, const ut_unit *under,
                                double offset, void *arg)
{
    (void)unit;
    (void)scale;
    if (offset != 0)
        ((probe *)arg)->offset = 1;
    return ut_accept_visitor(under, &prober, arg);
}

/* The unit of one name: a field spelling, or udunits2's unit of that name
 * alone.  NULL if unknown. */
static ut_unit *name_unit(units *u, const char *name)
{
    for (size_t i = 0; i < N_FIELD; i++)
        if (strcmp(name, field_spellings[i].spelling) == 0)
            return ut_clone(u->field[i]);
    return ut_parse(u->sys, name, UT_ASCII);
}

/* "did you mean" among the units of a dimension: a match but for case
 * first, then the nearest by edit distance. */
static const char *suggest_unit(const char *word, chute_dimension dim)
{
    const char *best = NULL;
    for (int i = 0; dim_words[dim][i]; i++)
        if (strcasecmp(word, dim_words[dim][i]) == 0 && strcmp(word, dim_words[dim][i]) != 0)
            return dim_words[dim][i];
    for (int i = 0; dim_words[dim][i]; i++)
        best = suggest_better(word, dim_words[dim][i], best);
    return best;
}

static int unknown_name(value *v, const factor *x, chute_dimension dim)
{
    const char *s = suggest_unit(x->name, dim);
    if (dim == CHUTE_DIM_NONE)
        return s ? units_bad(v, "unknown unit '%s' (did you mean '%s'?); a dimensionless value is %s",
                       x->name, s, dim_common[dim])
                 : units_bad(v, "unknown unit '%s'; a dimensionless value is %s", x->name,
                       dim_common[dim]);
    if (s)
        return units_bad(v, "unknown unit '%s' (did you mean '%s'?)", x->name, s);
    return units_bad(v, "unknown unit '%s' (units of %s: %s)", x->name, dim_names[dim],
               dim_common[dim]);
}

/* A unit udunits2 knows by that name or symbol itself (not by a prefix on
 * another). */
static ut_unit *direct_unit(units *u, const char *name)
{
    ut_unit *d = ut_get_unit_by_name(u->sys, name);
    return d ? d : ut_get_unit_by_symbol(u->sys, name);
}

/* Whether a unit is a power of ten of its SI units (its definition's factor
 * 1, 10, 0.001, ...): the units an SI prefix may go on. */
static int decimal_unit(const ut_unit *unit)
{
    char def[256];
    int n = ut_format(unit, def, sizeof def, UT_ASCII | UT_DEFINITION);
    if (n <= 0 || (size_t)n >= sizeof def)
        return 1; /* cannot say: not refused on this ground */
    char *end;
    double f = strtod(def, &end);
    if (end == def)
        return 1; /* no factor: a coherent SI unit */
    double e = log10(fabs(f));
    return f > 0.0 && fabs(e - floor(e + 0.5)) < 1e-9;
}

/* A name that is an SI prefix on a unit not an SI one ('mft', 'kilofoot'):
 * 1 with the prefix and the unit written into pre and base. */
static int prefix_on_non_si(units *u, const char *name, char *pre, size_t plen, char *base,
                            size_t blen)
{
    static const char *const prefixes[] = {
        "yotta", "zetta", "exa", "peta", "tera", "giga", "mega", "kilo", "hecto", "deka",
        "deca", "deci", "centi", "milli", "micro", "nano", "pico", "femto", "atto", "zepto",
        "yocto", "da", "Y", "Z", "E", "P", "T", "G", "M", "k", "h", "d", "c", "m", "u", "n",
        "p", "f", "a", "z", "y", NULL};
    for (size_t i = 0; i < N_FIELD; i++)
        if (strcmp(name, field_spellings[i].spelling) == 0)
            return 0;
    ut_unit *d = direct_unit(u, name);
    if (d) {
        ut_free(d);
        return 0;
    }
    for (int i = 0; prefixes[i]; i++) {
        size_t n = strlen(prefixes[i]);
        if (strncmp(name, prefixes[i], n) != 0 || !name[n])
            continue;
        ut_unit *rest = direct_unit(u, name + n);
        if (!rest)
            continue;
        int decimal = decimal_unit(rest);
        ut_free(rest);
        if (decimal)
            return 0;
        snprintf(pre, plen, "%s", prefixes[i]);
        snprintf(base, blen, "%s", name + n);
        return 1;
    }
    return 0;
}

/* Refuses a name that has no place in a value of `dim`: unknown, with an
 * offset, logarithmic, an angle, or a pure number, or an SI prefix on a
 * unit that is not SI. */
static int check_name(units *u, value *v, const factor *x, chute_dimension dim)
{
    char q[64];
    ut_unit *unit = name_unit(u, x->name);
    if (!unit)
        return unknown_name(v, x, dim);
    char pre[16], base[64];
    if (prefix_on_non_si(u, x->name, pre, sizeof pre, base, sizeof base)) {
        ut_free(unit);
        return units_bad(v, "'%s' is the SI prefix '%s' on '%s', which is not an SI unit: an SI "
                      "prefix goes on SI units only (write the value in %s)",
                   x->name, pre, base, base);
    }
    probe p = {0, 0, 0, 0};
    ut_status st = ut_accept_visitor(unit, &prober, &p);
    int pure = ut_is_dimensionless(unit);
    ut_free(unit);
    if (st != UT_SUCCESS)
        return units_bad(v, "cannot analyse the unit '%s'", x->name);
    if (p.offset)
        return dim == CHUTE_DIM_NONE
                   ? units_bad(v, "'%s' is a unit with an offset (a scale whose 0 is not zero): a "
                            "dimensionless value is %s",
                         x->name, dim_common[dim])
                   : units_bad(v, "'%s' is not a unit of %s: it is a unit with an offset (a scale "
                            "whose 0 is not zero)",
                         x->name, dim_names[dim]);
    if (p.log || p.timestamp)
        return units_bad(v, "'%s' is a %s unit, never %s", x->name,
                   p.log ? "logarithmic" : "time-stamp", dim_articles[dim]);
    if (p.angle)
        return dim == CHUTE_DIM_NONE
                   ? units_bad(v, "'%s' is an angular unit: a dimensionless value is %s, never an angle",
                         x->name, dim_common[dim])
                   : units_bad(v, "'%s' is an angular unit, never part of %s", x->name,
                         dim_articles[dim]);
    if (dim == CHUTE_DIM_NONE)
        return units_bad(v, "a dimensionless value takes no unit ('%s'): it is %s",
                   excerpt(q, sizeof q, x->at, x->len), dim_common[dim]);
    if (pure)
        return units_bad(v, "'%s' is a pure number, not a unit: %s is one number followed by its "
                      "unit",
                   x->name, dim_articles[dim]);
    return 0;
}

/* Whether two units measure the same dimension.  Not ut_are_convertible:
 * udunits2 also converts a unit into its reciprocal (ft^-1 "into" m gives
 * 1/x), which would turn '25 ft^-1' into a length of 0.012 m. */
static int same_dimension(const ut_unit *a, const ut_unit *b)
{
    ut_unit *q = ut_divide(a, b);
    int same = q && ut_is_dimensionless(q);
    ut_free(q);
    return same;
}

/* The dimension of a unit among the program's, or -1. */
static int dimension_of(units *u, const ut_unit *given)
{
    /* not the angle: udunits2's radian is dimensionless */
    for (int d = 1; d < CHUTE_DIM_ANGLE; d++)
        if (same_dimension(given, u->si[d]))
            return d;
    return -1;
}

static int wrong_dimension(units *u, value *v, const ut_unit *given, const char *unit_text,
                           const factor *f, size_t nf, chute_dimension dim)
{
    char q[64];
    excerpt(q, sizeof q, unit_text, strlen(unit_text));
    int is = dimension_of(u, given);
    const char *mean = NULL;
    if (nf == 1) {
        mean = suggest_unit(f[0].name, dim);
        if (mean && strcasecmp(mean, f[0].name) != 0)
            mean = NULL; /* only a slip of case: "kn" is a knot, "kN" a force */
        if (dim == CHUTE_DIM_FORCE && is == (int)CHUTE_DIM_MASS)
            mean = strncmp(f[0].name, "lb", 2) == 0 || strncmp(f[0].name, "pound", 5) == 0
                       ? "lbf"
                       : strcmp(f[0].name, "kg") == 0 ? "kgf" : NULL;
    }
    char but[64] = "";
    if (is > 0)
        snprintf(but, sizeof but, " but of %s", dim_names[is]);
    if (mean)
        return units_bad(v, "'%s' is not a unit of %s%s (did you mean '%s'?)", q, dim_names[dim], but,
                   mean);
    return units_bad(v, "'%s' is not a unit of %s%s (units of %s: %s)", q, dim_names[dim], but,
               dim_names[dim], dim_common[dim]);
}

/* An angle (ABI 1.4's CHUTE_DIM_ANGLE): a number and deg or rad (udunits2
 * takes a radian for a pure number, so the two are read here); radians. */
int units_parse_angle(const char *text, double *rad, char *err, size_t errlen)
{
    static const struct {
        const char *name;
        double factor;
    } names[] = {{"deg", CHUTE_PI / 180.0},    {"degree", CHUTE_PI / 180.0},
                 {"degrees", CHUTE_PI / 180.0}, {"\xC2\xB0", CHUTE_PI / 180.0},
                 {"rad", 1.0},                 {"radian", 1.0},
                 {"radians", 1.0}};
    char q[64];
    excerpt(q, sizeof q, text, strlen(text)); /* the text as a message may show it */
    char *end;
    errno = 0;
    double v = strtod(text, &end);
    if (end == text || errno || !isfinite(v)) {
        snprintf(err, errlen, "'%s' is not an angle: a number and its unit, as in '30 deg'", q);
        return -1;
    }
    while (*end == ' ' || *end == '\t')
        end++;
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (strcmp(end, names[i].name) == 0) {
            *rad = v * names[i].factor;
            return 0;
        }
    snprintf(err, errlen, "'%s': %s", q,
             *end ? "an angle's unit is deg or rad"
                  : "an angle needs its unit: deg or rad (30 deg, 0.5 rad)");
    return -1;
}

int units_parse_quantity(units *u, const char *text, chute_dimension dim,
                         double *si, char *err, size_t errlen)
{
    value v;
    double x;
    const char *unit_text;
    if ((unsigned)dim >= CHUTE_DIM_COUNT_) {
        snprintf(err, errlen, "unknown dimension %d", (int)dim);
        return -1;
    }
    if (dim == CHUTE_DIM_ANGLE)
        return units_parse_angle(text, si, err, errlen);
    value_init(&v, text, err, errlen);
    if (check_comment(&v) != 0 || parse_leading_number(&v, &x, &unit_text) != 0)
        return -1;
    if (*unit_text == '\0') {
        if (dim == CHUTE_DIM_NONE) {
            *si = x;
            return 0;
        }
        snprintf(err, errlen, "'%s' has no unit; %s needs one, for example %s", v.q,
                 dim_articles[dim], dim_examples[dim]);
        return -1;
    }
    factor f[MAX_FACTORS];
    size_t nf = 0;
    if (units_tokenize(&v, unit_text, f, &nf) != 0)
        return -1;
    if (dim == CHUTE_DIM_NONE) {
        if (nf == 1 && f[0].power == 1 && f[0].len == strlen(f[0].name) &&
            (strcmp(f[0].name, "%") == 0 || strcmp(f[0].name, "percent") == 0)) {
            *si = x / 100.0;
            return 0;
        }
        for (size_t i = 0; i < nf; i++)
            if (strcmp(f[i].name, "%") != 0 && strcmp(f[i].name, "percent") != 0 &&
                check_name(u, &v, &f[i], dim) != 0)
                return -1;
        return units_bad(&v, "a percentage is written '32 %%' or '32 percent', without a power or "
                       "other units");
    }
    /* Each name alone first, then the product of their powers. */
    for (size_t i = 0; i < nf; i++)
        if (check_name(u, &v, &f[i], dim) != 0)
            return -1;
    ut_unit *given = NULL;
    for (size_t i = 0; i < nf; i++) {
        ut_unit *base = name_unit(u, f[i].name);
        ut_unit *raised = base ? ut_raise(base, f[i].power) : NULL;
        ut_free(base);
        ut_unit *product = raised && given ? ut_multiply(given, raised) : NULL;
        if (given && raised) {
            ut_free(given);
            ut_free(raised);
            given = product;
        } else if (raised) {
            given = raised;
        } else {
            ut_free(given);
            given = NULL;
        }
        if (!given)
            return units_bad(&v, "udunits2 cannot form the unit (status %d)", (int)ut_get_status());
    }
    /* The unit's text for messages: the unit part, trailing blanks off. */
    char ut_text[128];
    size_t ul = strlen(unit_text);
    while (ul && (unit_text[ul - 1] == ' ' || unit_text[ul - 1] == '\t'))
        ul--;
    excerpt(ut_text, sizeof ut_text, unit_text, ul);
    ut_unit *target = u->si[dim];
    double scale = 1.0;
    if (!same_dimension(given, target)) {
        /* A weight given as a force: m = W / g0, exact by definition. */
        if (dim == CHUTE_DIM_MASS && same_dimension(given, u->newton)) {
            target = u->newton;
            scale = 1.0 / CHUTE_G0;
        } else {
            int rc = wrong_dimension(u, &v, given, ut_text, f, nf, dim);
            ut_free(given);
            return rc;
        }
    }
    cv_converter *cv = ut_get_converter(given, target);
    ut_free(given);
    if (!cv)
        return units_bad(&v, "cannot convert '%s' to %s", ut_text, si_symbols[dim]);
    double out = cv_convert_double(cv, x) * scale;
    cv_free(cv);
    if (!isfinite(out)) {
        snprintf(err, errlen, "'%s' is out of range once converted to %s", v.q, si_symbols[dim]);
        return -1;
    }
    *si = out;
    return 0;
}

/* ---- Output ------------------------------------------------------------------ */

/* The output units' factors, from udunits2's own definitions (a foot of
 * 0.3048 m, a pound-force of 4.4482216152605 N, a knot of 1852/3600 m/s),
 * worked out once when the unit database is read (units_open): the report
 * holds no conversion constants of its own. */
/* An angle is reported in degrees in both systems. */
static const char *const imperial_out[CHUTE_DIM_COUNT_] = {"1", "ft", "ft^2", "lb", "lbf", "ft/s",
                                                           "s", "arc_degree"};
static double imperial_factor[CHUTE_DIM_COUNT_] = {NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN};
static double knot_factor = NAN;
static double energy_factor = NAN; /* ft lbf in one J */

/* The factor from SI into `to`: how many `to` one SI unit of dim is. */
static double si_into(units *u, chute_dimension dim, const char *to)
{
    ut_unit *target = ut_parse(u->sys, to, UT_ASCII);
    cv_converter *cv = target ? ut_get_converter(u->si[dim], target) : NULL;
    double f = cv ? cv_convert_double(cv, 1.0) : NAN;
    cv_free(cv);
    ut_free(target);
    return f;
}

static int output_factors(units *u)
{
    for (int d = 0; d < CHUTE_DIM_COUNT_; d++) {
        imperial_factor[d] = si_into(u, (chute_dimension)d, imperial_out[d]);
        if (!(imperial_factor[d] > 0))
            return -1;
    }
    knot_factor = si_into(u, CHUTE_DIM_SPEED, "knot");
    /* 1 J = 1 N m: the pound-force's and the foot's factors together */
    energy_factor = imperial_factor[CHUTE_DIM_FORCE] * imperial_factor[CHUTE_DIM_LENGTH];
    return knot_factor > 0 && energy_factor > 0 ? 0 : -1;
}

double units_out_factor(units_system sys, chute_dimension dim)
{
    if (sys == UNITS_SI && dim != CHUTE_DIM_ANGLE)
        return 1.0;
    if (dim == UNITS_DIM_ENERGY)
        return energy_factor;
    return (unsigned)dim < CHUTE_DIM_COUNT_ ? imperial_factor[dim] : NAN;
}

double units_knots_per_ms(void)
{
    return knot_factor;
}

const char *units_out_symbol(units_system sys, chute_dimension dim)
{
    static const char *const imperial[CHUTE_DIM_COUNT_] = {"", "ft", "ft^2", "lb", "lbf", "ft/s", "s",
                                                           "deg"};
    static const char *const si[CHUTE_DIM_COUNT_] = {"", "m", "m^2", "kg", "N", "m/s", "s", "deg"};
    if (dim == UNITS_DIM_ENERGY)
        return sys == UNITS_SI ? "J" : "ft lbf";
    if ((unsigned)dim >= CHUTE_DIM_COUNT_)
        return "?";
    return sys == UNITS_SI ? si[dim] : imperial[dim];
}

double units_out_temp_factor(units_system sys)
{
    return sys == UNITS_SI ? 1.0 : 1.8;
}

const char *units_out_temp_symbol(units_system sys)
{
    return sys == UNITS_SI ? "K" : "degF";
}

const char *units_out_temp_suffix(units_system sys)
{
    return sys == UNITS_SI ? "k" : "degf";
}

/* The suffix of a column of that dimension: _fts, _ms, _lbf, _n, _s, ... */
const char *units_column_suffix(units_system us, chute_dimension dim)
{
    static const char *const imperial[CHUTE_DIM_COUNT_] = {"", "ft", "ft2", "lb", "lbf", "fts",
                                                           "s", "deg"};
    static const char *const si[CHUTE_DIM_COUNT_] = {"", "m", "m2", "kg", "n", "ms", "s", "deg"};
    if (dim == UNITS_DIM_ENERGY)
        return us == UNITS_SI ? "j" : "ftlbf";
    return (unsigned)dim >= CHUTE_DIM_COUNT_ ? "" : us == UNITS_SI ? si[dim] : imperial[dim];
}
