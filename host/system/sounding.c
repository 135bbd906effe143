/* A sounding or a wind profile read from a file, or a wind profile from the
 * [wind] section's layers (sounding.h; the method and formats:
 * docs/wind.md). */
#include "system/sounding.h"

#include "base/text.h"
#include "chuteperf/physics.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#define SOUNDING_MAX_BYTES (16L << 20) /* a sounding of every level is under 1 MB */
#define SOUNDING_MAX_COLUMNS 32

/* r_0 of the U.S. Standard Atmosphere, 1976 (sdk/src/atmosphere.c's) */
#define EARTH_RADIUS_M 6356766.0
/* epsilon = M_w / M_d: water's molar mass over dry air's (18.015 and
 * 28.9644 g/mol, the latter the 1976 standard's M_0): the virtual
 * temperature T_v = T (1 + r / epsilon) / (1 + r) of air of mixing ratio r
 * (kg/kg), whose density is p / (R_d T_v) (Wallace and Hobbs, Atmospheric
 * Science, 2nd ed., 2006, Section 3.1.1). */
#define EPSILON_WATER (18.015 / 28.9644)

double sounding_geometric_m(double geopotential_m)
{
    return EARTH_RADIUS_M * geopotential_m / (EARTH_RADIUS_M - geopotential_m);
}

/* ---- Levels ------------------------------------------------------------------ */

/* The quantities of one row, NAN where the row has none. */
typedef struct row {
    unsigned long line;
    double z_m;    /* geometric, above mean sea level */
    double z_given; /* as the file gives it, in rows.z_unit */
    double p_pa, t_k, r_kgkg;
    double speed_ms, from_deg;
} row;

typedef struct rows {
    row *v;
    size_t n, cap;
    const char *z_unit; /* the file's altitude unit, for messages */
} rows;

static int say(char *err, size_t errlen, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
    return -1;
}

static int rows_add(rows *r, const row *x)
{
    if (r->n == r->cap) {
        size_t cap = r->cap ? 2 * r->cap : 64;
        row *v = realloc(r->v, cap * sizeof *v);
        if (!v)
            return -1;
        r->v = v;
        r->cap = cap;
    }
    r->v[r->n++] = *x;
    return 0;
}

static int series_alloc(sounding_series *q, size_t n)
{
    q->n = 0;
    q->z_m = malloc((n ? n : 1) * sizeof *q->z_m);
    q->a = malloc((n ? n : 1) * sizeof *q->a);
    q->b = malloc((n ? n : 1) * sizeof *q->b);
    q->line = malloc((n ? n : 1) * sizeof *q->line);
    return q->z_m && q->a && q->b && q->line ? 0 : -1;
}

static void series_free(sounding_series *q)
{
    free(q->z_m);
    free(q->a);
    free(q->b);
    free(q->line);
}

void sounding_free(sounding *s)
{
    if (!s)
        return;
    series_free(&s->thermo);
    series_free(&s->wind);
    free(s->path);
    free(s);
}

/* The wind toward east and north of a wind blowing FROM `from` (radians
 * true, clockwise from north) at speed v. */
void sounding_sincos(double rad, double *s, double *c)
{
    double q = rad / (M_PI / 2.0), k = round(q);
    if (fabs(q - k) < 1e-12) {
        static const double sin_q[4] = {0.0, 1.0, 0.0, -1.0}, cos_q[4] = {1.0, 0.0, -1.0, 0.0};
        int i = (int)fmod(fmod(k, 4.0) + 4.0, 4.0);
        *s = sin_q[i];
        *c = cos_q[i];
        return;
    }
    *s = sin(rad);
    *c = cos(rad);
}

static void wind_vector(double v, double from_rad, double *east, double *north)
{
    double s, c;
    sounding_sincos(from_rad, &s, &c);
    *east = -v * s;
    *north = -v * c;
}

/* The rows, in increasing altitude, into the sounding's two series: a row
 * with a temperature and a pressure is a level of the thermodynamics, one
 * with a wind speed and direction a level of the wind. */
static int levels_from_rows(sounding *s, rows *r, int want_thermo, int may_descend,
                            const char *path, char *err, size_t errlen)
{
    if (r->n == 0)
        return say(err, errlen, "%s: no levels (no row of numbers)", path);
    /* in increasing altitude: a CSV from the top down is reversed (the
     * Wyoming listing runs up) */
    int down = may_descend && r->n > 1 && r->v[1].z_m < r->v[0].z_m;
    if (down)
        for (size_t i = 0, j = r->n - 1; i < j; i++, j--) {
            row t = r->v[i];
            r->v[i] = r->v[j];
            r->v[j] = t;
        }
    for (size_t i = 1; i < r->n; i++)
        if (!(r->v[i].z_m > r->v[i - 1].z_m))
            return say(err, errlen, "%s:%lu: altitude %.10g %s after %.10g %s (line %lu): the "
                       "altitudes must %s strictly, row by row", path, r->v[i].line,
                       r->v[i].z_given, r->z_unit, r->v[i - 1].z_given, r->z_unit,
                       r->v[i - 1].line, may_descend ? "increase (or decrease)" : "increase");
    if (series_alloc(&s->thermo, r->n) != 0 || series_alloc(&s->wind, r->n) != 0)
        return say(err, errlen, "%s: out of memory", path);
    for (size_t i = 0; i < r->n; i++) {
        const row *x = &r->v[i];
        if (!isnan(x->t_k) && !isnan(x->p_pa)) {
            sounding_series *q = &s->thermo;
            double t = x->t_k;
            if (!isnan(x->r_kgkg)) {
                t = x->t_k * (1.0 + x->r_kgkg / EPSILON_WATER) / (1.0 + x->r_kgkg);
                s->humidity = 1;
            }
            q->z_m[q->n] = x->z_m;
            q->a[q->n] = t;
            q->b[q->n] = log(x->p_pa);
            q->line[q->n++] = x->line;
        }
        if (!isnan(x->speed_ms)) {
            sounding_series *q = &s->wind;
            q->z_m[q->n] = x->z_m;
            wind_vector(x->speed_ms, x->from_deg * (M_PI / 180.0), &q->a[q->n], &q->b[q->n]);
            q->line[q->n++] = x->line;
        }
    }
    if (want_thermo && s->thermo.n == 0)
        return say(err, errlen, "%s: no level has both a temperature and a pressure", path);
    if (!want_thermo && s->wind.n == 0)
        return say(err, errlen, "%s: no level has a wind speed and direction", path);
    return 0;
}

/* One row's values, checked: a temperature above 0 K, a pressure above 0,
 * a mixing ratio from 0 to 0.1 kg/kg, a speed of 0 or more, a direction
 * from 0 to 360 degrees, and the wind's two given together. */
static int row_check(const row *x, const char *path, char *err, size_t errlen)
{
    if (!isfinite(x->z_m) || fabs(x->z_m) > 1e6)
        return say(err, errlen, "%s:%lu: no altitude (or one beyond 1,000 km)", path, x->line);
    if (!isnan(x->t_k) && !(x->t_k > 0.0 && x->t_k < 400.0))
        return say(err, errlen, "%s:%lu: temperature %.10g K: expected above 0 K and below "
                   "400 K", path, x->line, x->t_k);
    if (!isnan(x->p_pa) && !(x->p_pa > 0.0 && x->p_pa < 2e5))
        return say(err, errlen, "%s:%lu: pressure %.10g Pa: expected above 0 and below "
                   "2000 hPa", path, x->line, x->p_pa);
    if (!isnan(x->r_kgkg) && !(x->r_kgkg >= 0.0 && x->r_kgkg <= 0.1))
        return say(err, errlen, "%s:%lu: mixing ratio %.10g g/kg: expected 0 to 100 g/kg",
                   path, x->line, 1000.0 * x->r_kgkg);
    if (isnan(x->speed_ms) != isnan(x->from_deg))
        return say(err, errlen, "%s:%lu: a wind %s without its %s", path, x->line,
                   isnan(x->speed_ms) ? "direction" : "speed",
                   isnan(x->speed_ms) ? "speed" : "direction");
    if (!isnan(x->speed_ms) && !(x->speed_ms >= 0.0 && x->speed_ms < 300.0))
        return say(err, errlen, "%s:%lu: wind speed %.10g m/s: expected 0 to 300 m/s", path,
                   x->line, x->speed_ms);
    if (!isnan(x->from_deg) && !(x->from_deg >= 0.0 && x->from_deg <= 360.0))
        return say(err, errlen, "%s:%lu: wind direction %.10g deg: expected 0 to 360 deg "
                   "(the direction it blows from, true)", path, x->line, x->from_deg);
    return 0;
}

/* ---- The file ----------------------------------------------------------------- */

typedef struct text {
    char *buf;
    size_t len;
    char **line; /* each line, NUL-terminated, without its end */
    size_t n;
} text;

static void text_free(text *t)
{
    free(t->buf);
    free(t->line);
}

/* The whole file, split into lines; every line printable text. */
static int text_read(const char *path, text *t, char *err, size_t errlen)
{
    memset(t, 0, sizeof *t);
    /* O_NONBLOCK: a FIFO is refused below, not waited on */
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        return say(err, errlen, "%s: cannot open: %s", path, strerror(errno));
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        close(fd);
        return say(err, errlen, "%s: not a regular file", path);
    }
    if (st.st_size > SOUNDING_MAX_BYTES) {
        close(fd);
        return say(err, errlen, "%s: %lld bytes: a sounding is at most %ld", path,
                   (long long)st.st_size, SOUNDING_MAX_BYTES);
    }
    t->buf = malloc((size_t)st.st_size + 1);
    if (!t->buf) {
        close(fd);
        return say(err, errlen, "%s: out of memory", path);
    }
    size_t got = 0;
    while (got < (size_t)st.st_size) {
        ssize_t n = read(fd, t->buf + got, (size_t)st.st_size - got);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            break;
        got += (size_t)n;
    }
    int bad = got < (size_t)st.st_size;
    close(fd);
    if (bad)
        return say(err, errlen, "%s: cannot read all of it", path);
    t->len = got;
    t->buf[t->len] = '\0';
    size_t lines = 1;
    for (size_t i = 0; i < t->len; i++)
        lines += t->buf[i] == '\n';
    t->line = malloc(lines * sizeof *t->line);
    if (!t->line)
        return say(err, errlen, "%s: out of memory", path);
    char *p = t->buf, *end = t->buf + t->len;
    if (t->len >= 3 && !memcmp(p, "\xEF\xBB\xBF", 3))
        p += 3; /* a byte-order mark may open it, as it may a system file */
    while (p < end) {
        char *nl = memchr(p, '\n', (size_t)(end - p));
        char *e = nl ? nl : end;
        *e = '\0';
        char *last = e;
        if (last > p && last[-1] == '\r')
            *--last = '\0'; /* a CRLF line end (a Windows export) */
        for (char *c = p; c < last; c++)
            if (*c == '\t')
                *c = ' '; /* a tab is a blank, as in a system file */
        if (strlen(p) != (size_t)(last - p) || !text_is_clean(p))
            return say(err, errlen, "%s:%zu: a byte that is not printable text (a control "
                       "character, a NUL or invalid UTF-8)", path, t->n + 1);
        t->line[t->n++] = p;
        p = e + 1;
    }
    return 0;
}

static char *trim(char *s)
{
    while (isspace((unsigned char)*s))
        s++;
    char *e = s + strlen(s);
    while (e > s && isspace((unsigned char)e[-1]))
        *--e = '\0';
    return s;
}

/* A field: NAN when empty, the number, or -1 (said) when it is not one. */
static int field_number(char *s, double *v, const char *path, size_t line,
                        const char *column, char *err, size_t errlen)
{
    s = trim(s);
    if (!*s) {
        *v = NAN;
        return 0;
    }
    char *end;
    errno = 0;
    /* decimal only (strtod would read 0x1e as 30): digits, a sign, a point
     * and an exponent */
    int decimal = strspn(s, "0123456789+-.eE") == strlen(s);
    *v = strtod(s, &end);
    if (errno == ERANGE && fabs(*v) < 1.0)
        errno = 0; /* underflow: as near 0 as a double goes */
    if (!decimal || end == s || *end || errno == ERANGE || !isfinite(*v))
        return say(err, errlen, "%s:%zu: %s '%s': expected a number (or nothing)", path, line,
                   column, s);
    return 0;
}

/* ---- The University of Wyoming's listing --------------------------------------- */

/* The listing's columns (weather.uwyo.edu's "Description of Sounding
 * Columns") with their units; the first six are read, the others checked. */
enum { W_PRES, W_HGHT, W_TEMP, W_MIXR, W_DRCT, W_SKNT, W_READ, W_KNOWN = 13 };
static const char *const w_name[W_KNOWN] = {"PRES", "HGHT", "TEMP", "MIXR", "DRCT", "SKNT",
                                            "DWPT", "FRPT", "RELH", "RELI", "THTA", "THTE",
                                            "THTV"};
static const char *const w_unit[W_KNOWN] = {"hPa", "m", "C", "g/kg", "deg", "knot", "C", "C",
                                            "%", "%", "K", "K", "K"};
#define W_MAX_COLUMNS 16
#define W_MAX_WIDTH 24 /* a column of the listing is 7 characters wide */

/* The header's columns: each one's kind (an index of w_name) and span, from
 * the end of the name before it to the end of its own (the listing
 * right-aligns every value under its name). */
typedef struct w_layout {
    int n;
    int kind[W_MAX_COLUMNS];
    long from[W_MAX_COLUMNS], to[W_MAX_COLUMNS];
    int at[W_READ]; /* the column of each read kind, -1: none */
} w_layout;

/* Is this line a listing's header: its first word PRES, then capitals? */
static int w_is_header(const char *s)
{
    while (*s == ' ')
        s++;
    if (strncmp(s, "PRES", 4) != 0 || (s[4] != ' ' && s[4] != '\0'))
        return 0;
    for (s += 4; *s; s++)
        if (*s != ' ' && !(*s >= 'A' && *s <= 'Z'))
            return 0;
    return 1;
}

static int w_header(const char *hdr, w_layout *w, const char *path, size_t line, char *err,
                    size_t errlen)
{
    memset(w, 0, sizeof *w);
    for (int k = 0; k < W_READ; k++)
        w->at[k] = -1;
    long prev_end = 0;
    for (const char *p = hdr; *p;) {
        while (*p == ' ')
            p++;
        if (!*p)
            break;
        const char *q = p;
        while (*q && *q != ' ')
            q++;
        int kind = -1;
        for (int k = 0; k < W_KNOWN; k++)
            if ((size_t)(q - p) == strlen(w_name[k]) && !strncmp(p, w_name[k], (size_t)(q - p)))
                kind = k;
        if (kind < 0)
            return say(err, errlen, "%s:%zu: the listing's column '%.*s' is none of PRES HGHT "
                       "TEMP DWPT FRPT RELH RELI MIXR DRCT SKNT THTA THTE THTV", path, line,
                       (int)(q - p < 16 ? q - p : 16), p);
        if (w->n == W_MAX_COLUMNS || (kind < W_READ && w->at[kind] >= 0) ||
            q - hdr - prev_end > W_MAX_WIDTH)
            return say(err, errlen, "%s:%zu: the listing's column %s is %s", path, line,
                       w_name[kind], w->n == W_MAX_COLUMNS ? "one too many"
                       : q - hdr - prev_end > W_MAX_WIDTH ? "wider than a listing's columns"
                                                          : "given twice");
        if (kind < W_READ)
            w->at[kind] = w->n;
        w->kind[w->n] = kind;
        w->from[w->n] = prev_end;
        w->to[w->n++] = q - hdr;
        prev_end = q - hdr;
        p = q;
    }
    static const int needed[] = {W_PRES, W_HGHT, W_TEMP, W_DRCT, W_SKNT};
    for (size_t i = 0; i < sizeof needed / sizeof needed[0]; i++)
        if (w->at[needed[i]] < 0)
            return say(err, errlen, "%s:%zu: the listing has no %s column", path, line,
                       w_name[needed[i]]);
    return 0;
}

/* Column c's cell of a line, right-aligned under its name: into cell
 * (blanks trimmed, "" where it has none); -1 (said) where a value crosses
 * into it from the column before or does not end at its name's end. */
static int w_cell(const char *s, const w_layout *w, int c, char *cell, const char *path,
                  size_t line, char *err, size_t errlen)
{
    size_t len = strlen(s), from = (size_t)w->from[c], to = (size_t)w->to[c];
    cell[0] = '\0';
    if (from >= len)
        return 0;
    size_t end = to < len ? to : len;
    snprintf(cell, W_MAX_WIDTH + 2, "%.*s", (int)(end - from), s + from);
    char *v = trim(cell);
    if (!*v)
        return 0;
    if (to > len || s[to - 1] == ' ' || (from > 0 && s[from - 1] != ' ' && s[from] != ' '))
        return say(err, errlen, "%s:%zu: column %s's value '%s' is not right-aligned under its "
                   "name (a value shifted into the next column?)", path, line,
                   w_name[w->kind[c]], v);
    memmove(cell, v, strlen(v) + 1);
    return 0;
}

/* The units line: each column's unit under its name. */
static int w_units(const char *u, const w_layout *w, const char *path, size_t line, char *err,
                   size_t errlen)
{
    for (int c = 0; c < w->n; c++) {
        char cell[W_MAX_WIDTH + 2] = "";
        size_t len = strlen(u), from = (size_t)w->from[c];
        if (from < len)
            snprintf(cell, sizeof cell, "%.*s", (int)(w->to[c] - w->from[c]), u + from);
        char *v = trim(cell);
        if (strcmp(v, w_unit[w->kind[c]]) != 0)
            return say(err, errlen, "%s:%zu: column %s's unit '%s': the listing gives it in %s",
                       path, line, w_name[w->kind[c]], v, w_unit[w->kind[c]]);
    }
    return 0;
}

/* A data line of the listing: its first field a number. */
static int w_is_data(const char *s)
{
    while (*s == ' ')
        s++;
    return isdigit((unsigned char)*s) || (*s == '-' && isdigit((unsigned char)s[1])) ||
           (*s == '.' && isdigit((unsigned char)s[1]));
}

/* One level of the listing: every cell a number or blank, nothing beyond
 * the last column. */
static int w_level(const char *s, const w_layout *w, size_t line, rows *r, const char *path,
                   char *err, size_t errlen)
{
    double v[W_READ];
    for (int k = 0; k < W_READ; k++)
        v[k] = NAN;
    const char *moist = NULL; /* a humidity or a potential temperature given */
    for (int c = 0; c < w->n; c++) {
        char cell[W_MAX_WIDTH + 2];
        double x;
        if (w_cell(s, w, c, cell, path, line, err, errlen) != 0 ||
            field_number(cell, &x, path, line, w_name[w->kind[c]], err, errlen) != 0)
            return -1;
        if (w->kind[c] < W_READ)
            v[w->kind[c]] = x;
        if ((w->kind[c] >= W_READ || w->kind[c] == W_MIXR) && !isnan(x))
            moist = w_name[w->kind[c]];
    }
    if (moist && isnan(v[W_TEMP]))
        return say(err, errlen, "%s:%zu: a level with %s but no TEMP (a value shifted out of "
                   "its column?)", path, line, moist);
    if (strlen(s) > (size_t)w->to[w->n - 1] && s[strspn(s + w->to[w->n - 1], " ") +
                                                (size_t)w->to[w->n - 1]])
        return say(err, errlen, "%s:%zu: text after the listing's last column", path, line);
    if (isnan(v[W_HGHT]))
        return say(err, errlen, "%s:%zu: a level without its HGHT", path, line);
    row x = {.line = line,
             .z_m = sounding_geometric_m(v[W_HGHT]),
             .z_given = v[W_HGHT],
             .p_pa = 100.0 * v[W_PRES],
             .t_k = v[W_TEMP] + 273.15,
             .r_kgkg = v[W_MIXR] / 1000.0,
             .speed_ms = v[W_SKNT] * (1852.0 / 3600.0),
             .from_deg = v[W_DRCT]};
    if (row_check(&x, path, err, errlen) != 0)
        return -1;
    return rows_add(r, &x) == 0 ? 0 : say(err, errlen, "%s: out of memory", path);
}

static int w_rows(const text *t, rows *r, const char *path, char *err, size_t errlen)
{
    size_t h = 0;
    while (h < t->n && !w_is_header(t->line[h]))
        h++;
    w_layout w;
    if (w_header(t->line[h], &w, path, h + 1, err, errlen) != 0)
        return -1;
    if (h + 1 >= t->n)
        return say(err, errlen, "%s:%zu: the units line after the header is missing", path,
                   h + 2);
    if (w_units(t->line[h + 1], &w, path, h + 2, err, errlen) != 0)
        return -1;
    r->z_unit = "gpm";
    size_t i = h + 2;
    if (i < t->n && strspn(t->line[i], "-") == strlen(t->line[i]) && t->line[i][0])
        i++;
    for (; i < t->n && w_is_data(t->line[i]); i++)
        if (w_level(t->line[i], &w, i + 1, r, path, err, errlen) != 0)
            return -1;
    if (r->n == 0)
        return say(err, errlen, "%s:%zu: no level follows the listing's header", path, h + 1);
    for (; i < t->n; i++)
        if (w_is_header(t->line[i]))
            return say(err, errlen, "%s:%zu: a second listing (the first's header is line "
                       "%zu): a file holds one sounding", path, i + 1, h + 1);
    return 0;
}

/* ---- CSV ------------------------------------------------------------------------ */

enum { C_ALT, C_GEOPOT, C_PRES, C_TEMP, C_MIXR, C_SPEED, C_FROM, C_KINDS };
static const char *const c_kind[C_KINDS] = {"altitude", "geopotential_height", "pressure",
                                            "temperature", "mixing_ratio", "wind_speed",
                                            "wind_direction"};

/* A pressure unit: Pa in one (offset 0). */
static int pressure_factor(const char *u, double *k)
{
    static const struct { const char *name; double pa; } tab[] = {
        {"Pa", 1.0}, {"hPa", 100.0}, {"kPa", 1000.0}, {"mb", 100.0}, {"mbar", 100.0},
        /* the conventional inch of mercury (NIST SP 811, 2008, Appendix B.8) */
        {"inHg", 3386.389}};
    for (size_t i = 0; i < sizeof tab / sizeof tab[0]; i++)
        if (!strcmp(u, tab[i].name)) {
            *k = tab[i].pa;
            return 0;
        }
    return -1;
}

/* A temperature unit: K = k * value + offset. */
static int temperature_factor(const char *u, double *k, double *off)
{
    if (!strcmp(u, "K")) {
        *k = 1.0, *off = 0.0;
    } else if (!strcmp(u, "degC") || !strcmp(u, "C") || !strcmp(u, "\xC2\xB0" "C")) {
        *k = 1.0, *off = 273.15;
    } else if (!strcmp(u, "degF") || !strcmp(u, "F") || !strcmp(u, "\xC2\xB0" "F")) {
        *k = 5.0 / 9.0, *off = 273.15 - 32.0 * 5.0 / 9.0;
    } else {
        return -1;
    }
    return 0;
}

typedef struct csv_col {
    int kind;     /* C_ALT ..., -1: none */
    double k, off; /* SI = k * value + off */
    const char *unit;
} csv_col;

/* A header field "name (unit)" or "name [unit]" into its kind and factor. */
static int csv_header_field(char *f, units *u, csv_col *c, const char *path, size_t line,
                            char *err, size_t errlen)
{
    f = trim(f);
    char *open = strpbrk(f, "([");
    char close = open && *open == '(' ? ')' : ']';
    char *shut = open ? strchr(open, close) : NULL;
    if (!open || !shut || *trim(shut + 1))
        return say(err, errlen, "%s:%zu: column '%s': expected a name and its unit, as "
                   "'altitude (ft)'", path, line, f);
    *open = '\0';
    *shut = '\0';
    char *name = trim(f), *unit = trim(open + 1);
    c->unit = unit;
    for (char *p = name; *p; p++)
        *p = *p == ' ' ? '_' : (char)tolower((unsigned char)*p);
    c->kind = -1;
    for (int k = 0; k < C_KINDS; k++)
        if (!strcmp(name, c_kind[k]))
            c->kind = k;
    if (c->kind < 0)
        return say(err, errlen, "%s:%zu: unknown column '%s': expected altitude (or "
                   "geopotential_height), pressure, temperature, mixing_ratio, wind_speed, "
                   "wind_direction", path, line, name);
    c->k = 1.0, c->off = 0.0;
    int bad = 0;
    if (c->kind == C_PRES) {
        bad = pressure_factor(unit, &c->k);
    } else if (c->kind == C_TEMP) {
        bad = temperature_factor(unit, &c->k, &c->off);
    } else if (c->kind == C_FROM) {
        bad = strcmp(unit, "deg") && strcmp(unit, "degree") && strcmp(unit, "degrees") &&
              strcmp(unit, "\xC2\xB0");
    } else if (c->kind == C_MIXR) {
        bad = !strcmp(unit, "g/kg") ? (c->k = 1e-3, 0) : strcmp(unit, "kg/kg");
    } else {
        char one[80], why[160];
        snprintf(one, sizeof one, "1 %s", unit);
        bad = units_parse_quantity(u, one, c->kind == C_SPEED ? CHUTE_DIM_SPEED
                                                               : CHUTE_DIM_LENGTH,
                                   &c->k, why, sizeof why);
    }
    if (bad)
        return say(err, errlen, "%s:%zu: column %s: unit '%s' is not one of %s", path, line,
                   name, unit,
                   c->kind == C_PRES   ? "Pa, hPa, kPa, mb, mbar, inHg"
                   : c->kind == C_TEMP ? "K, degC, degF"
                   : c->kind == C_FROM ? "deg (true, the direction it blows from)"
                   : c->kind == C_MIXR ? "g/kg, kg/kg"
                   : c->kind == C_SPEED ? units_common(CHUTE_DIM_SPEED)
                                        : units_common(CHUTE_DIM_LENGTH));
    return 0;
}

/* The fields of a CSV line, split in place at commas. */
static size_t csv_split(char *s, char **f, size_t max)
{
    size_t n = 0;
    for (;;) {
        if (n == max)
            return max + 1;
        f[n++] = s;
        char *c = strchr(s, ',');
        if (!c)
            return n;
        *c = '\0';
        s = c + 1;
    }
}

static int csv_is_blank(const char *s)
{
    s += strspn(s, " \t");
    return !*s || *s == '#';
}

static int csv_rows(text *t, units *u, rows *r, const char *path, char *err, size_t errlen)
{
    size_t h = 0;
    while (h < t->n && csv_is_blank(t->line[h]))
        h++;
    if (h == t->n)
        return say(err, errlen, "%s: empty: expected a header line naming the columns", path);
    char *f[SOUNDING_MAX_COLUMNS + 1];
    size_t nc = csv_split(t->line[h], f, SOUNDING_MAX_COLUMNS);
    if (nc > SOUNDING_MAX_COLUMNS)
        return say(err, errlen, "%s:%zu: more than %d columns", path, h + 1,
                   SOUNDING_MAX_COLUMNS);
    csv_col col[SOUNDING_MAX_COLUMNS];
    int have[C_KINDS] = {0};
    for (size_t k = 0; k < nc; k++) {
        if (csv_header_field(f[k], u, &col[k], path, h + 1, err, errlen) != 0)
            return -1;
        if (have[col[k].kind]++)
            return say(err, errlen, "%s:%zu: column %s given twice", path, h + 1,
                       c_kind[col[k].kind]);
    }
    if (have[C_ALT] + have[C_GEOPOT] != 1)
        return say(err, errlen, "%s:%zu: expected one altitude column (altitude, or "
                   "geopotential_height)", path, h + 1);
    for (size_t i = h + 1; i < t->n; i++) {
        if (csv_is_blank(t->line[i]))
            continue;
        char *v[SOUNDING_MAX_COLUMNS + 1];
        size_t n = csv_split(t->line[i], v, SOUNDING_MAX_COLUMNS);
        if (n != nc)
            return say(err, errlen, "%s:%zu: %zu fields, the header has %zu", path, i + 1,
                       n > SOUNDING_MAX_COLUMNS ? (size_t)SOUNDING_MAX_COLUMNS + 1 : n, nc);
        double q[C_KINDS], z_given = NAN;
        for (int k = 0; k < C_KINDS; k++)
            q[k] = NAN;
        for (size_t k = 0; k < nc; k++) {
            double x;
            if (field_number(v[k], &x, path, i + 1, c_kind[col[k].kind], err, errlen) != 0)
                return -1;
            q[col[k].kind] = col[k].k * x + col[k].off;
            if (col[k].kind == C_ALT || col[k].kind == C_GEOPOT) {
                z_given = x;
                r->z_unit = col[k].unit;
            }
        }
        double z = have[C_ALT] ? q[C_ALT] : sounding_geometric_m(q[C_GEOPOT]);
        row x = {.line = i + 1, .z_m = z, .z_given = z_given, .p_pa = q[C_PRES],
                 .t_k = q[C_TEMP], .r_kgkg = q[C_MIXR], .speed_ms = q[C_SPEED],
                 .from_deg = q[C_FROM]};
        if (row_check(&x, path, err, errlen) != 0)
            return -1;
        if (rows_add(r, &x) != 0)
            return say(err, errlen, "%s: out of memory", path);
    }
    return 0;
}

sounding *sounding_read(const char *path, units *u, int want_thermo, char *err,
                        size_t errlen)
{
    err[0] = '\0';
    text t;
    rows r = {0};
    sounding *s = calloc(1, sizeof *s);
    if (!s || !(s->path = strdup(path))) {
        say(err, errlen, "%s: out of memory", path);
        goto fail;
    }
    if (text_read(path, &t, err, errlen) != 0)
        goto fail_text;
    int listing = 0;
    for (size_t i = 0; i < t.n && !listing; i++)
        listing = w_is_header(t.line[i]);
    if ((listing ? w_rows(&t, &r, path, err, errlen)
                 : csv_rows(&t, u, &r, path, err, errlen)) != 0 ||
        levels_from_rows(s, &r, want_thermo, !listing, path, err, errlen) != 0)
        goto fail_text;
    text_free(&t);
    free(r.v);
    return s;
fail_text:
    text_free(&t);
fail:
    free(r.v);
    sounding_free(s);
    return NULL;
}

sounding *sounding_wind_layers(const double *z_m, const double *speed_ms,
                               const double *from_rad, size_t n, char *err, size_t errlen)
{
    sounding *s = calloc(1, sizeof *s);
    if (!s || series_alloc(&s->wind, n) != 0 || series_alloc(&s->thermo, 0) != 0) {
        say(err, errlen, "out of memory");
        sounding_free(s);
        return NULL;
    }
    for (size_t i = 0; i < n; i++) {
        if (i > 0 && !(z_m[i] > z_m[i - 1])) {
            say(err, errlen, "the altitudes must increase strictly (altitude %zu, %.10g m, "
                "after %.10g m)", i + 1, z_m[i], z_m[i - 1]);
            sounding_free(s);
            return NULL;
        }
        s->wind.z_m[i] = z_m[i];
        wind_vector(speed_ms[i], from_rad[i], &s->wind.a[i], &s->wind.b[i]);
        s->wind.line[i] = 0;
    }
    s->wind.n = n;
    return s;
}

/* ---- Interpolation -------------------------------------------------------------- */

/* The interval [i, i + 1] of the series holding z, with its fraction; -1
 * outside (a series of one level holds at its one altitude only). */
static int locate(const sounding_series *q, double z, size_t *i, double *f)
{
    if (q->n == 0 || !(z >= q->z_m[0] && z <= q->z_m[q->n - 1]))
        return -1;
    if (q->n == 1) {
        *i = 0;
        *f = 0.0;
        return 0;
    }
    size_t lo = 0, hi = q->n - 1;
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (q->z_m[mid] <= z)
            lo = mid;
        else
            hi = mid;
    }
    *i = lo;
    *f = (z - q->z_m[lo]) / (q->z_m[hi] - q->z_m[lo]);
    return 0;
}

static double lerp(const double *v, size_t i, double f, size_t n)
{
    return n == 1 || f == 0.0 ? v[i] : v[i] + f * (v[i + 1] - v[i]);
}

double sounding_density(const sounding *s, double z_m, double *t_k, double *p_pa)
{
    size_t i;
    double f;
    if (locate(&s->thermo, z_m, &i, &f) != 0) {
        if (t_k)
            *t_k = NAN;
        if (p_pa)
            *p_pa = NAN;
        return NAN;
    }
    double t = lerp(s->thermo.a, i, f, s->thermo.n);
    double p = exp(lerp(s->thermo.b, i, f, s->thermo.n));
    if (t_k)
        *t_k = t;
    if (p_pa)
        *p_pa = p;
    return p / (CHUTE_GAS_CONSTANT_AIR * t);
}

int sounding_wind(const sounding *s, double z_m, double *east_ms, double *north_ms)
{
    const sounding_series *q = &s->wind;
    size_t i;
    double f;
    if (q->n == 1 && !s->path) { /* the [wind] section's constant wind */
        *east_ms = q->a[0];
        *north_ms = q->b[0];
        return 0;
    }
    if (locate(q, z_m, &i, &f) != 0) {
        *east_ms = *north_ms = 0.0;
        return -1;
    }
    *east_ms = lerp(q->a, i, f, q->n);
    *north_ms = lerp(q->b, i, f, q->n);
    return 0;
}

/* "3,047 m" style for the coverage message. */
static void metres(double z, char *buf, size_t len)
{
    snprintf(buf, len, "%.0f m (%.0f ft)", z, z / 0.3048);
}

int sounding_covers(const sounding *s, const sounding_series *q, const char *what,
                    double lo_m, double hi_m, char *err, size_t errlen)
{
    if (q == &s->wind && q->n == 1 && !s->path)
        return 0;
    if (q->n > 0 && lo_m >= q->z_m[0] && hi_m <= q->z_m[q->n - 1])
        return 0;
    char a[48], b[48], c[48], d[48];
    metres(lo_m, c, sizeof c);
    metres(hi_m, d, sizeof d);
    if (q->n == 0)
        return say(err, errlen, "%s: no %s: the drop needs them from %s to %s",
                   s->path ? s->path : "[wind]", what, c, d);
    metres(q->z_m[0], a, sizeof a);
    metres(q->z_m[q->n - 1], b, sizeof b);
    if (s->path)
        return say(err, errlen, "%s:%lu: its %s cover %s to %s above mean sea level (lines "
                   "%lu to %lu); the drop falls from %s to %s", s->path,
                   lo_m < q->z_m[0] ? q->line[0] : q->line[q->n - 1], what, a, b, q->line[0],
                   q->line[q->n - 1], d, c);
    return say(err, errlen, "the %s cover %s to %s above mean sea level; the drop falls from "
               "%s to %s", what, a, b, d, c);
}
