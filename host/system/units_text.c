/* The text of a quantity: the messages that quote it, its number, and its
 * unit's names, powers, products and one '/' (udunits2 judges the names,
 * units.c). */
#include "system/units.h"
#include "system/units_internal.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- Messages --------------------------------------------------------------- */

/* A printable excerpt of s[0..len) for a message: control bytes become '?',
 * and a long text is cut at a character boundary and ends in "...". */
const char *excerpt(char *buf, size_t cap, const char *s, size_t len)
{
    const size_t keep = cap - 4;
    size_t n = len;
    int cut = 0;
    if (n > keep) {
        n = keep;
        while (n > 0 && ((unsigned char)s[n] & 0xC0) == 0x80)
            n--;
        cut = 1;
    }
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)s[i];
        buf[i] = c < 0x20 || c == 0x7F ? '?' : (char)c;
    }
    if (cut) {
        memcpy(buf + n, "...", 4);
    } else {
        buf[n] = '\0';
    }
    return buf;
}

void value_init(value *v, const char *text, char *err, size_t errlen)
{
    v->text = text;
    excerpt(v->q, sizeof v->q, text, strlen(text));
    v->err = err;
    v->errlen = errlen;
}

/* "'TEXT': " and the message; returns -1. */
int units_bad(value *v, const char *fmt, ...)
{
    int n = snprintf(v->err, v->errlen, "'%s': ", v->q);
    if (n < 0 || (size_t)n >= v->errlen)
        return -1;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(v->err + n, v->errlen - (size_t)n, fmt, ap);
    va_end(ap);
    return -1;
}

/* ---- Numbers ---------------------------------------------------------------- */

static int is_digit(char c)
{
    return c >= '0' && c <= '9';
}

static int is_letter(char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

static const char *skip_space(const char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    return s;
}

/* Strict decimal grammar: [+-]digits[.digits][(e|E)[+-]digits], or with the
 * digits only after the point.  No hex, no "nan", no "inf".  Returns the
 * length scanned, 0 if no number starts here. */
static size_t scan_number(const char *s)
{
    size_t i = 0, digits = 0;
    if (s[i] == '+' || s[i] == '-')
        i++;
    while (is_digit(s[i])) {
        i++;
        digits++;
    }
    if (s[i] == '.') {
        i++;
        while (is_digit(s[i])) {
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
        if (is_digit(s[j])) {
            while (is_digit(s[j]))
                j++;
            i = j;
        }
    }
    return i;
}

/* A comment written without a blank before it reaches the value: the INI
 * reader only strips " ;..." and " #...". */
int check_comment(value *v)
{
    const char *c = strpbrk(v->text, ";#");
    if (!c)
        return 0;
    char before[64], after[64];
    excerpt(before, sizeof before, v->text, (size_t)(c - v->text));
    excerpt(after, sizeof after, c, strlen(c));
    return units_bad(v, "'%s' looks like a comment without a blank before its '%c': write '%s %s' "
                  "(a comment after a value starts with a blank)",
               after, *c, before, after);
}

/* Parses the number at the start of the text; *rest points after it and the
 * blanks that follow. */
int parse_leading_number(value *val, double *value_out, const char **rest)
{
    const char *s = skip_space(val->text);
    size_t sign = (*s == '+' || *s == '-') ? 1 : 0;
    if (s[sign] == '0' && (s[sign + 1] == 'x' || s[sign + 1] == 'X')) {
        snprintf(val->err, val->errlen,
                 "'%s' is a hexadecimal number: numbers are written in decimal", val->q);
        return -1;
    }
    size_t n = scan_number(s);
    if (n == 0) {
        snprintf(val->err, val->errlen, "'%s' is not a number", val->q);
        return -1;
    }
    char buf[128];
    if (n >= sizeof buf) {
        snprintf(val->err, val->errlen, "'%.40s...' is too long for a number", val->q);
        return -1;
    }
    memcpy(buf, s, n);
    buf[n] = '\0';
    errno = 0;
    double x = strtod(buf, NULL);
    if (errno == ERANGE && !isfinite(x)) {
        snprintf(val->err, val->errlen, "'%s' is out of the range of a number", buf);
        return -1;
    }
    if (errno == ERANGE && x == 0.0 && strspn(buf, "+-0.eE") != n) {
        snprintf(val->err, val->errlen, "'%s' is too small to represent", buf);
        return -1;
    }
    *value_out = x;
    *rest = skip_space(s + n);
    return 0;
}

int units_parse_count(const char *text, double *out, char *err, size_t errlen)
{
    value v;
    value_init(&v, text, err, errlen);
    const char *rest;
    double x;
    if (check_comment(&v) != 0 || parse_leading_number(&v, &x, &rest) != 0)
        return -1;
    if (*rest) {
        char r[64];
        excerpt(r, sizeof r, rest, strlen(rest));
        if (*rest == '%' || strncmp(rest, "percent", 7) == 0)
            return units_bad(&v, "a count is a plain whole number, never a percentage ('%s')", r);
        if (scan_number(rest) > 0)
            return units_bad(&v, "a count is one plain whole number, found a second number '%s'", r);
        return units_bad(&v, "a count is a plain whole number, without a unit ('%s')", r);
    }
    if (x != floor(x)) {
        snprintf(err, errlen, "'%s' is not a whole number", v.q);
        return -1;
    }
    *out = x;
    return 0;
}

/* ---- The unit: names, powers, products and one '/' ------------------------- */

/* The UTF-8 superscript at s: its digit, 10 for a minus, 11 for a plus, -1
 * for none; its length in *n. */
static int superscript(const char *s, size_t *n)
{
    const unsigned char *c = (const unsigned char *)s;
    if (c[0] == 0xC2 && (c[1] == 0xB2 || c[1] == 0xB3 || c[1] == 0xB9)) {
        *n = 2;
        return c[1] == 0xB2 ? 2 : c[1] == 0xB3 ? 3 : 1;
    }
    if (c[0] == 0xE2 && c[1] == 0x81) {
        *n = 3;
        if (c[2] == 0xB0)
            return 0;
        if (c[2] >= 0xB4 && c[2] <= 0xB9)
            return c[2] - 0xB0;
        if (c[2] == 0xBB)
            return 10;
        if (c[2] == 0xBA)
            return 11;
    }
    return -1;
}

/* The length of a product operator at s: '*', '.' (not before a digit) or
 * the middle dot; 0 if none. */
static size_t product_op(const char *s)
{
    if (*s == '*' || (*s == '.' && !is_digit(s[1])))
        return 1;
    if ((unsigned char)s[0] == 0xC2 && (unsigned char)s[1] == 0xB7)
        return 2;
    return 0;
}

static int is_log_name(const char *name)
{
    return strcmp(name, "lg") == 0 || strcmp(name, "ln") == 0 || strcmp(name, "lb") == 0 ||
           strcmp(name, "log") == 0 || strcmp(name, "log10") == 0;
}

/* Reads the power after a name at *s ("^2", "**-1", "²", "⁻¹"), 1 if none. */
static int parse_power(value *v, const char *name_at, const char **s, int *power)
{
    const char *p = *s;
    int sign = 1;
    long n = 0;
    size_t digits = 0, len;
    char q[64];
    if (*p == '^' || (p[0] == '*' && p[1] == '*')) {
        const char *op = p;
        p += *p == '^' ? 1 : 2;
        if (*p == '+' || *p == '-')
            sign = *p++ == '-' ? -1 : 1;
        for (; is_digit(*p); p++, digits++)
            n = n > 1000 ? n : n * 10 + (*p - '0');
        if (digits == 0)
            return units_bad(v, "'%s' needs a whole number after its '%.*s' (as in 'ft^2')",
                       excerpt(q, sizeof q, name_at, (size_t)(p - name_at)),
                       *op == '^' ? 1 : 2, op);
        if (*p == '.' && is_digit(p[1])) {
            const char *e = p + 1;
            while (is_digit(*e))
                e++;
            return units_bad(v, "the power in '%s' is not a whole number",
                       excerpt(q, sizeof q, name_at, (size_t)(e - name_at)));
        }
    } else {
        int d = superscript(p, &len);
        if (d < 0) {
            *power = 1;
            return 0;
        }
        if (d >= 10) {
            sign = d == 10 ? -1 : 1;
            p += len;
        }
        while ((d = superscript(p, &len)) >= 0 && d < 10) {
            n = n > 1000 ? n : n * 10 + d;
            digits++;
            p += len;
        }
        if (digits == 0)
            return units_bad(v, "'%s' has a superscript sign without a digit",
                       excerpt(q, sizeof q, name_at, (size_t)(p - name_at)));
    }
    if (n == 0 || n > MAX_POWER)
        return units_bad(v, "the power in '%s' is out of range: a power is a whole number from "
                      "-%d to %d, not 0",
                   excerpt(q, sizeof q, name_at, (size_t)(p - name_at)), MAX_POWER, MAX_POWER);
    *power = sign * (int)n;
    *s = p;
    return 0;
}

/* What stands where a unit name was expected, and is none: the slip named. */
static int not_a_name(value *v, const char *s, size_t n_factors, int after_op)
{
    char q[64];
    size_t rest = strlen(s);
    size_t num = scan_number(s);
    if (num > 0) {
        const char *after = skip_space(s + num);
        if (n_factors == 0)
            return units_bad(v, "expected one number followed by a unit, found a second number '%s'",
                       excerpt(q, sizeof q, s, rest));
        if (!after_op && (is_letter(*after) || *after == '%')) {
            /* "1000 ft 2000 ft": a list without its comma; "5 ft 6 in": a
             * length in two units. */
            char first[64];
            const char *start = skip_space(v->text), *e = s;
            while (e > start && (e[-1] == ' ' || e[-1] == '\t'))
                e--;
            excerpt(first, sizeof first, start, (size_t)(e - start));
            const char *u1 = start + scan_number(start);
            u1 = skip_space(u1);
            size_t l1 = (size_t)(e - u1), l2 = 0;
            while (after[l2] && !is_digit(after[l2]))
                l2++;
            while (l2 && (after[l2 - 1] == ' ' || after[l2 - 1] == '\t'))
                l2--;
            if (l1 == l2 && memcmp(u1, after, l1) == 0)
                return units_bad(v, "two values, '%s' and '%s': is a comma missing? (a list "
                              "separates its items with commas; a value is one number "
                              "followed by one unit)",
                           first, excerpt(q, sizeof q, s, rest));
            return units_bad(v, "two quantities, '%s' and '%s': a value is one number followed by "
                          "one unit (give it in one unit; a list separates its items with "
                          "commas)",
                       first, excerpt(q, sizeof q, s, rest));
        }
        return units_bad(v, "a number after the unit ('%s'): a value is one number followed by one "
                      "unit, and a unit holds no numbers",
                   excerpt(q, sizeof q, s, rest));
    }
    switch (*s) {
    case '@':
        return units_bad(v, "'%s' is an offset: a value is one number followed by one unit, "
                      "without '@'",
                   excerpt(q, sizeof q, s, rest));
    case '(':
    case ')':
        return units_bad(v, "'%s': parentheses are not part of a unit (a unit is names with "
                      "powers, products and one '/', as in 'ft/s' or 'ft^2')",
                   excerpt(q, sizeof q, s, rest));
    case ',':
        return units_bad(v, "a comma in a single value ('%s'): a decimal point is '.', and only a "
                      "list separates items with commas",
                   excerpt(q, sizeof q, s, rest));
    case '^':
        if (n_factors > 0 && !after_op)
            return units_bad(v, "a power follows its unit without a blank ('%s': write 'ft^2')",
                       excerpt(q, sizeof q, s, rest));
        /* fall through */
    case '/':
    case '*':
    case '.':
        return units_bad(v, "'%c' needs a unit before it ('%s')", *s, excerpt(q, sizeof q, s, rest));
    default:
        break;
    }
    if (product_op(s))
        return units_bad(v, "'%.2s' needs a unit before it ('%s')", s, excerpt(q, sizeof q, s, rest));
    size_t len;
    if (superscript(s, &len) >= 0)
        return units_bad(v, "a superscript power follows its unit without a blank ('%s')",
                   excerpt(q, sizeof q, s, rest));
    if ((unsigned char)s[0] == 0xC2 && (unsigned char)s[1] == 0xB0)
        return units_bad(v, "'%s': '\xC2\xB0' marks an angle or a temperature scale, neither of "
                      "which a value takes",
                   excerpt(q, sizeof q, s, rest));
    /* One character, whole, however many bytes its UTF-8 takes. */
    unsigned char c = (unsigned char)*s;
    len = c >= 0xF8 ? 0 : c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 ? 2 : c < 0x80 ? 1 : 0;
    for (size_t i = 1; i < len; i++)
        if (((unsigned char)s[i] & 0xC0) != 0x80)
            len = 0; /* not UTF-8 */
    if (len == 0 || c < 0x20 || c == 0x7F)
        return units_bad(v, "unexpected byte 0x%02X in the unit", (unsigned)c);
    return units_bad(v, "unexpected '%.*s' in the unit (a unit is names with powers, products "
                  "and one '/', as in 'ft/s' or 'ft^2')",
               (int)len, s);
}

/* Reads a name of letters (and '_' inside) or '%' at *s into buf. */
static int read_name(value *v, const char **s, char *buf)
{
    const char *p = *s, *at = *s;
    char q[64];
    if (*p == '%') {
        p++;
    } else {
        while (is_letter(*p) || (*p == '_' && p > at))
            p++;
    }
    size_t n = (size_t)(p - at);
    if (n >= MAX_NAME)
        return units_bad(v, "unknown unit '%s'", excerpt(q, sizeof q, at, n));
    memcpy(buf, at, n);
    buf[n] = '\0';
    *s = p;
    return 0;
}

/* Splits the unit part of a value into factors. */
int units_tokenize(value *v, const char *s, factor *f, size_t *nf)
{
    size_t n = 0;
    int denominator = 0;
    const char *after_op = NULL; /* the operator that needs a unit after it */
    char q[64];
    for (;;) {
        /* A factor is expected at s. */
        if (*s == '\0') {
            if (after_op)
                return units_bad(v, "the unit ends in '%.*s': it needs a unit after it",
                           (int)(product_op(after_op) ? product_op(after_op) : 1), after_op);
            break;
        }
        if (!is_letter(*s) && *s != '%')
            return not_a_name(v, s, n, after_op != NULL);
        if (n == MAX_FACTORS)
            return units_bad(v, "more than %d units in a product", MAX_FACTORS);
        factor *x = &f[n];
        x->at = s;
        if (read_name(v, &s, x->name) != 0)
            return -1;
        int power = 1;
        if (strcmp(x->name, "sq") == 0 || strcmp(x->name, "square") == 0) {
            /* "sq ft": the next name squared. */
            const char *t = skip_space(s);
            if (t == s || !is_letter(*t))
                return units_bad(v, "'%s' needs a unit after it, as in 'sq ft'", x->name);
            s = t;
            if (read_name(v, &s, x->name) != 0)
                return -1;
            if (*s == '^' || (s[0] == '*' && s[1] == '*') || superscript(s, &(size_t){0}) >= 0) {
                const char *e = s;
                while (*e && *e != ' ' && *e != '\t' && *e != '/')
                    e++;
                return units_bad(v, "'%s': 'sq' squares its unit, which then takes no power: write "
                              "'sq %s' or '%s^2'",
                           excerpt(q, sizeof q, x->at, (size_t)(e - x->at)), x->name, x->name);
            }
            power = 2;
        } else if (is_digit(*s)) {
            const char *e = s;
            while (is_digit(*e))
                e++;
            return units_bad(v, "a number inside the unit ('%s'): a power is written '%s^%.*s'",
                       excerpt(q, sizeof q, x->at, (size_t)(e - x->at)), x->name,
                       (int)(e - s), s);
        } else if (*s == '(' && is_log_name(x->name)) {
            return units_bad(v, "'%s' is a logarithm: a value is one number followed by one unit",
                       excerpt(q, sizeof q, x->at, strlen(x->at)));
        } else if (parse_power(v, x->at, &s, &power) != 0) {
            return -1;
        }
        x->len = (size_t)(s - x->at);
        x->power = denominator ? -power : power;
        n++;
        /* Then the end, or a separator: blanks, a product operator, '/'. */
        const char *b = s;
        s = skip_space(s);
        after_op = NULL;
        if (*s == '\0')
            break;
        size_t op = product_op(s);
        if (op) {
            after_op = s;
            s = skip_space(s + op);
        } else if (*s == '/') {
            if (denominator)
                return units_bad(v, "a second '/' ('%s'): a unit has at most one '/' (write "
                              "'ft/s^2', not 'ft/s/s')",
                           excerpt(q, sizeof q, s, strlen(s)));
            denominator = 1;
            after_op = s;
            s = skip_space(s + 1);
        } else if (s == b && (is_letter(*s) || *s == '%')) {
            return units_bad(v, "'%s': separate the units of a product by a blank, '*' or '.'",
                       excerpt(q, sizeof q, x->at, (size_t)(s - x->at) + 1));
        }
    }
    *nf = n;
    return 0;
}
