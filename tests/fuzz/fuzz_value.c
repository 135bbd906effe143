/* Fuzz target (b): one value with its unit, a count, and a list of values.
 * The first byte picks the dimension (low bits) and how the rest is read
 * (high bit): as the text itself, or as a number and a sequence of tokens of
 * the value grammar (unit names, powers, operators, and what the grammar
 * refuses: '@', "lg(", angles, constants, glued comments).  Once per process
 * every unit of one or two tokens is checked in every dimension, so that a
 * short run from an empty corpus covers the grammar's corners.
 *
 * Properties of an accepted value: it is finite; its text holds no '@', no
 * parenthesis (so no "lg(", "ln(", "log("), no comment, no comma, at most
 * one '/', and no number after the leading one but the digits of a power
 * ("^2", "**-1") from -4 to 4, not 0; a dimensional value has a unit with no
 * angle, constant, percentage or offset among its names; a dimensionless
 * value is the number itself or a percentage of it; the SI value written
 * back with the SI symbol reads the same; as a one-item list it gives the
 * same value.  An accepted count is a whole number and nothing else.  A
 * refused text has a message without a control character. */
#include "fuzz_common.h"

#include <float.h>
#include <stdint.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static const char *const vocabulary[] = {
    "0", "1", "35", "2.5", ".5", "1e3", "1E3", "-", "+", ".", " ", " ", "\t", "e", "E",
    "ft", "lb", "lbs", "lbm", "lbf", "kg", "g", "N", "kN", "m", "km", "s", "sec", "min", "h",
    "kt", "kn", "kts", "knots", "fps", "mph", "kph", "in", "nmi", "oz", "slug", "sq", "sq ft",
    "sqft", "\xC2\xB2", "\xC2\xB3", "\xE2\x81\xBB", "\xC2\xB9", "\xE2\x81\xB5", "^", "**", "*",
    "\xC2\xB7", "/", "%", "percent", "degree", "rad", "sr", "rpm", "pi", "ppm", "count",
    "degC", "degF", "K", "@", "lg(", "ln(", "log(", "lb(", "re", "(", ")", ",", ";", "#", "x",
    "0x", "nan", "inf", "4294967297", "_", "\xC2\xB5", "\x01", "since", "FT", "Ft", "lbz",
    "a", "kgf", "daN", "kip", "hr", "ms", "ft/s", "2", "3", "5", "-1", "+2", "-4", "^5", "^-3",
    "ft^5", "m^-4",
};
#define N_VOCABULARY (sizeof vocabulary / sizeof vocabulary[0])

/* The leading number of the strict grammar; returns its length. */
static size_t number_length(const char *s)
{
    size_t i = 0, digits = 0;
    if (s[i] == '+' || s[i] == '-')
        i++;
    for (; s[i] >= '0' && s[i] <= '9'; i++)
        digits++;
    if (s[i] == '.')
        for (i++; s[i] >= '0' && s[i] <= '9'; i++)
            digits++;
    if (digits && (s[i] == 'e' || s[i] == 'E')) {
        size_t j = i + 1;
        if (s[j] == '+' || s[j] == '-')
            j++;
        if (s[j] >= '0' && s[j] <= '9') {
            while (s[j] >= '0' && s[j] <= '9')
                j++;
            i = j;
        }
    }
    return digits ? i : 0;
}

static int has_letter(const char *s)
{
    for (; *s; s++)
        if ((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z'))
            return 1;
    return 0;
}

/* Every digit of the unit part belongs to a power "^n" or "**n" from -4 to
 * 4, not 0. */
static void check_unit_digits(const char *text, const char *unit)
{
    const char *p = unit;
    while (*p) {
        if (*p < '0' || *p > '9') {
            p++;
            continue;
        }
        const char *sign = p;
        if (sign > unit && (sign[-1] == '+' || sign[-1] == '-'))
            sign--;
        int power_op = (sign > unit && sign[-1] == '^') ||
                       (sign - unit >= 2 && sign[-1] == '*' && sign[-2] == '*');
        FUZZ_ASSERT(power_op, "'%s' accepted with a number in its unit", text);
        long n = 0;
        for (; *p >= '0' && *p <= '9'; p++)
            n = n > 1000 ? n : n * 10 + (*p - '0');
        FUZZ_ASSERT(n >= 1 && n <= 4, "'%s' accepted with the power %ld", text, n);
    }
}

/* The names (runs of letters and '_') of the unit part: none an angle, a
 * constant or an offset in a dimensional value. */
static void check_unit_names(const char *text, const char *unit)
{
    static const char *const refused[] = {"degree", "degrees", "rad", "radian", "sr", "rpm",
                                          "pi", "ppm", "count", "percent", "degC", "degF",
                                          "celsius", "turn", "cycle", "lg", "ln", "log"};
    const char *p = unit;
    while (*p) {
        if (!((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z'))) {
            p++;
            continue;
        }
        const char *e = p;
        while ((*e >= 'a' && *e <= 'z') || (*e >= 'A' && *e <= 'Z') || *e == '_')
            e++;
        for (size_t i = 0; i < sizeof refused / sizeof refused[0]; i++)
            FUZZ_ASSERT(strlen(refused[i]) != (size_t)(e - p) ||
                            memcmp(refused[i], p, (size_t)(e - p)) != 0,
                        "'%s' accepted with '%s' in its unit", text, refused[i]);
        p = e;
    }
    FUZZ_ASSERT(!strchr(unit, '%'), "'%s' accepted with a '%%' in a dimensional unit", text);
}

static void check_message(const char *text, const char *err)
{
    FUZZ_ASSERT(err[0] != '\0', "'%s' refused without a message", text);
    for (const char *p = err; *p; p++)
        FUZZ_ASSERT((unsigned char)*p >= 0x20 && *p != 0x7F,
                    "a control character in the message of '%s'", text);
}

static void check_value(const char *text, chute_dimension dim)
{
    char err[1024] = "";
    double v = 0;
    if (units_parse_quantity(fuzz_units, text, dim, &v, err, sizeof err) != 0) {
        check_message(text, err);
        return;
    }
    FUZZ_ASSERT(isfinite(v), "'%s' parsed to %g", text, v);
    FUZZ_ASSERT(!strpbrk(text, "@();#,"), "'%s' accepted with one of @();#,", text);
    const char *slash = strchr(text, '/');
    FUZZ_ASSERT(!slash || !strchr(slash + 1, '/'), "'%s' accepted with two '/'", text);
    const char *s = text + strspn(text, " \t");
    size_t n = number_length(s);
    FUZZ_ASSERT(n > 0, "'%s' accepted without a leading number", text);
    char num[160];
    FUZZ_ASSERT(n < sizeof num, "'%s' accepted with an overlong number", text);
    memcpy(num, s, n);
    num[n] = '\0';
    double x = strtod(num, NULL);
    const char *unit = s + n;
    unit += strspn(unit, " \t");
    check_unit_digits(text, unit);
    if (dim == CHUTE_DIM_NONE) {
        size_t ul = strlen(unit);
        while (ul && (unit[ul - 1] == ' ' || unit[ul - 1] == '\t'))
            ul--;
        int percent = (ul == 1 && unit[0] == '%') || (ul == 7 && memcmp(unit, "percent", 7) == 0);
        FUZZ_ASSERT(ul == 0 || percent, "'%s' accepted as dimensionless with a unit", text);
        FUZZ_ASSERT(v == (percent ? x / 100.0 : x), "'%s' is %.17g, not %.17g", text, v,
                    percent ? x / 100.0 : x);
    } else if (dim == CHUTE_DIM_ANGLE) {
        /* ABI 1.4's angle: a number and one of the angle's units, nothing else */
        static const char *const angle_units[] = {"deg", "degree", "degrees", "\xC2\xB0",
                                                  "rad", "radian", "radians"};
        int known = 0;
        for (size_t i = 0; i < sizeof angle_units / sizeof angle_units[0]; i++)
            known |= strcmp(unit, angle_units[i]) == 0;
        FUZZ_ASSERT(known, "'%s' accepted as an angle with the unit '%s'", text, unit);
    } else {
        FUZZ_ASSERT(has_letter(unit), "'%s' accepted without a unit", text);
        check_unit_names(text, unit);
    }
    /* Written back in SI, the value reads the same. */
    char back[128];
    if (dim == CHUTE_DIM_NONE)
        snprintf(back, sizeof back, "%.17g", v);
    else
        snprintf(back, sizeof back, "%.17g %s", v, units_si_symbol(dim));
    double w = 0;
    err[0] = '\0';
    int rc = units_parse_quantity(fuzz_units, back, dim, &w, err, sizeof err);
    FUZZ_ASSERT(rc == 0 || (v != 0 && fabs(v) < 1e-300),
                "'%s' (from '%s') refused: %s", back, text, err);
    if (rc == 0)
        FUZZ_ASSERT(fabs(w - v) <= 1e-12 * fabs(v), "'%s' reads %.17g, '%s' %.17g", text, v,
                    back, w);
    /* A list of one item: the same value. */
    if (strlen(text) < 200) {
        double list[4];
        err[0] = '\0';
        int k = config_parse_list(fuzz_units, text, dim, -DBL_MAX, DBL_MAX, list, 4, err,
                                  sizeof err);
        FUZZ_ASSERT(k == 1 && list[0] == v, "'%s' as a list: %d items (%s)", text, k, err);
    }
}

static void check_count(const char *text)
{
    char err[1024] = "";
    double v = 0;
    if (units_parse_count(text, &v, err, sizeof err) != 0) {
        check_message(text, err);
        return;
    }
    FUZZ_ASSERT(isfinite(v) && v == floor(v), "count '%s' is %g", text, v);
    const char *s = text + strspn(text, " \t");
    s += number_length(s);
    FUZZ_ASSERT(s[strspn(s, " \t")] == '\0', "count '%s' accepted with more than a number",
                text);
}

/* Once per process: every unit of one or two tokens, in every dimension, so
 * that the properties cover the grammar's corners before the first input. */
static void sweep_tokens(void)
{
    static int done;
    if (done)
        return;
    done = 1;
    char text[128];
    for (size_t i = 0; i < N_VOCABULARY; i++)
        for (size_t j = 0; j < N_VOCABULARY; j++)
            for (int blank = 0; blank < 2; blank++) {
                snprintf(text, sizeof text, "2.5 %s%s%s", vocabulary[i], blank ? " " : "",
                         vocabulary[j]);
                for (int d = 0; d < CHUTE_DIM_COUNT_; d++)
                    check_value(text, (chute_dimension)d);
                check_count(text);
            }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_setup();
    sweep_tokens();
    if (size < 1 || size > 4096)
        return 0;
    chute_dimension dim = (chute_dimension)((data[0] & 0x7F) % CHUTE_DIM_COUNT_);
    char text[8192];
    size_t n = 0;
    if (data[0] & 0x80) {
        /* A number first, as most values start. */
        n = (size_t)snprintf(text, sizeof text, "%d ", size > 1 ? data[1] % 100 : 1);
        for (size_t i = 2; i < size; i++) {
            const char *t = vocabulary[data[i] % N_VOCABULARY];
            size_t l = strlen(t);
            if (n + l >= sizeof text)
                break;
            memcpy(text + n, t, l);
            n += l;
        }
    } else {
        memcpy(text, data + 1, size - 1);
        n = size - 1;
    }
    text[n] = '\0';
    check_value(text, dim);
    check_count(text);
    double *list = NULL;
    char err[1024] = "";
    long k = config_parse_list_alloc(fuzz_units, text, dim, -1e300, 1e300, CONFIG_MAX_ITEMS,
                                     &list, err, sizeof err);
    if (k >= 0)
        for (long i = 0; i < k; i++)
            FUZZ_ASSERT(isfinite(list[i]), "list item %ld of '%s' is %g", i, text, list[i]);
    else
        FUZZ_ASSERT(err[0] != '\0', "list '%s' refused without a message", text);
    free(list);
    return 0;
}
