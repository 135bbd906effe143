/* Each unit system for every output field: the imperial and the SI run of
 * the same system, converted into each other number by number.
 *  - CSV: every column, by its name's unit suffix (_ft/_m, _fts/_ms,
 *    _lbf/_n, _s, none), to 1e-9 relative (both printed with %.10g);
 *  - JSON: every {"value", "unit"} quantity converted to SI by its unit
 *    label, every other number and string equal, walking both documents;
 *  - the table: every number of a row against the CSV of the same unit
 *    system, within the table's rounding (the margins: the weakest member's,
 *    the smallest of the CSV's).
 * An output that is left in SI under an imperial label (or converted twice)
 * fails here.
 *
 * usage: test_conversion CHUTEPERF FILE... */
#include "check.h"

#include <jansson.h>
#include <stdlib.h>

#define FT 0.3048
#define LBF 4.4482216152605
#define LB 0.45359237
#define KT (1852.0 / 3600.0)

static char *run(const char *exe, const char *file, const char *fmt, const char *units)
{
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "'%s' run '%s' --format %s --units %s 2>/dev/null", exe, file, fmt,
             units);
    FILE *p = popen(cmd, "r");
    if (!p)
        return NULL;
    size_t cap = 1 << 16, n = 0, got;
    char *buf = malloc(cap);
    while (buf && (got = fread(buf + n, 1, cap - n - 1, p)) > 0) {
        n += got;
        if (cap - n < 2) {
            char *nb = realloc(buf, cap *= 2);
            if (!nb)
                free(buf);
            buf = nb;
        }
    }
    if (buf)
        buf[n] = '\0';
    pclose(p);
    return buf;
}

/* Split one CSV line in place (quoted fields may hold commas). */
static int csv_fields(char *line, char **f, int cap)
{
    int n = 0;
    char *s = line;
    while (n < cap) {
        if (*s == '"') {
            f[n++] = ++s;
            while (*s && !(*s == '"' && s[1] != '"'))
                s += *s == '"' ? 2 : 1;
            if (*s)
                *s++ = '\0';
        } else {
            f[n++] = s;
        }
        char *c = strchr(s, ',');
        if (!c)
            break;
        *c = '\0';
        s = c + 1;
    }
    return n;
}

/* The columns' unit suffixes, imperial and SI, and SI per imperial unit. */
static const struct {
    const char *imperial, *si;
    double factor;
} sfx[] = {{"_fts", "_ms", FT},        {"_ft2", "_m2", FT * FT}, {"_ft", "_m", FT},
           {"_lbf", "_n", LBF},        {"_lb", "_kg", LB},       {"_degf", "_k", 1.0 / 1.8}};

/* SI per unit of a column, from its name's suffix; its SI name into si. */
static double column_factor(const char *name, char *si, size_t len)
{
    size_t n = strlen(name);
    for (size_t i = 0; i < sizeof sfx / sizeof sfx[0]; i++) {
        size_t k = strlen(sfx[i].imperial);
        if (n > k && strcmp(name + n - k, sfx[i].imperial) == 0) {
            snprintf(si, len, "%.*s%s", (int)(n - k), name, sfx[i].si);
            return sfx[i].factor;
        }
    }
    snprintf(si, len, "%s", name);
    return 1.0;
}

static int close_enough(double a, double b, double rel)
{
    return (isnan(a) && isnan(b)) || fabs(a - b) <= rel * fmax(fabs(a), fabs(b)) + 1e-300;
}

static double field(const char *s)
{
    return *s ? strtod(s, NULL) : NAN;
}

typedef struct csv {
    char *text;
    char *head[64];
    int n_head;
    char *rows[4096][64];
    int n_rows;
} csv;

static void csv_parse(csv *c, char *text)
{
    c->text = text;
    c->n_rows = 0;
    char *save = NULL;
    char *line = strtok_r(text, "\n", &save);
    c->n_head = line ? csv_fields(line, c->head, 64) : 0;
    while ((line = strtok_r(NULL, "\n", &save)) != NULL && c->n_rows < 4096)
        csv_fields(line, c->rows[c->n_rows++], 64);
}

static int column_of(const csv *c, const char *name)
{
    for (int h = 0; h < c->n_head; h++)
        if (strcmp(c->head[h], name) == 0)
            return h;
    return -1;
}

/* Every imperial column against the SI one of the same quantity (its name
 * with the SI suffix, in the same place but for imperial's v0_kt, which
 * is checked against v0_fts). */
static void compare_csv(const char *file, const csv *imp, const csv *si)
{
    int kt = column_of(imp, "v0_kt");
    CHECK(kt >= 0 && column_of(si, "v0_kt") < 0, "%s: v0_kt in the imperial CSV alone", file);
    CHECK(imp->n_head == si->n_head + 1 && imp->n_rows == si->n_rows && imp->n_rows > 0,
          "%s: CSV shapes %d x %d and %d x %d", file, imp->n_rows, imp->n_head, si->n_rows,
          si->n_head);
    int fts = column_of(imp, "v0_fts");
    for (int r = 0; kt >= 0 && fts >= 0 && r < imp->n_rows; r++)
        CHECK(close_enough(field(imp->rows[r][kt]) * KT, field(imp->rows[r][fts]) * FT, 1e-9),
              "%s row %d: v0_kt %s is not v0_fts %s", file, r, imp->rows[r][kt],
              imp->rows[r][fts]);
    for (int k = 0; k < imp->n_head; k++) {
        if (k == kt)
            continue;
        char si_name[128];
        double factor = column_factor(imp->head[k], si_name, sizeof si_name);
        int j = column_of(si, si_name);
        CHECK(j == (kt >= 0 && k > kt ? k - 1 : k), "%s: column %s has no SI twin %s in its "
              "place", file, imp->head[k], si_name);
        if (j < 0)
            continue;
        for (int r = 0; r < imp->n_rows && r < si->n_rows; r++) {
            const char *a = imp->rows[r][k], *b = si->rows[r][j];
            char *end;
            double x = strtod(a, &end);
            if (!*a || *end) { /* empty or text: the same in both */
                CHECK(strcmp(a, b) == 0, "%s row %d %s: '%s' and '%s'", file, r, imp->head[k], a,
                      b);
                continue;
            }
            CHECK(close_enough(x * factor, field(b), 1e-9),
                  "%s row %d %s/%s: imperial %s x %.12g is not SI %s", file, r, imp->head[k],
                  si->head[k], a, factor, b);
        }
    }
}

static double unit_factor(const char *u)
{
    static const struct {
        const char *unit;
        double factor;
    } units[] = {{"", 1},          {"s", 1},        {"m", 1},          {"m/s", 1},
                 {"N", 1},         {"kg", 1},       {"m^2", 1},        {"deg", 1},
                 {"K", 1},         {"ft", FT},      {"ft/s", FT},      {"lbf", LBF},
                 {"lb", LB},       {"ft^2", FT * FT}, {"kt", KT},      {"degF", 1.0 / 1.8}};
    for (size_t i = 0; i < sizeof units / sizeof units[0]; i++)
        if (strcmp(u, units[i].unit) == 0)
            return units[i].factor;
    return NAN;
}

static int n_json_compared;

/* Walk the imperial and the SI document side by side. */
static void compare_json(const char *file, const char *path, json_t *a, json_t *b)
{
    if (json_is_object(a) && json_is_array(json_object_get(a, "value")) &&
        json_object_get(a, "unit")) {
        /* a list of quantities in one unit */
        const char *ua = json_string_value(json_object_get(a, "unit"));
        const char *ub = json_string_value(json_object_get(b, "unit"));
        double fa = ua ? unit_factor(ua) : NAN, fb = ub ? unit_factor(ub) : NAN;
        json_t *la = json_object_get(a, "value"), *lb = json_object_get(b, "value");
        CHECK(!isnan(fa) && !isnan(fb) && json_is_array(lb) &&
                  json_array_size(la) == json_array_size(lb),
              "%s %s: unknown units '%s', '%s', or lists of different lengths", file, path,
              ua ? ua : "?", ub ? ub : "?");
        for (size_t i = 0; json_is_array(lb) && i < json_array_size(la) && i < json_array_size(lb); i++) {
            double va = json_number_value(json_array_get(la, i)), vb = json_number_value(json_array_get(lb, i));
            CHECK(close_enough(va * fa, vb * fb, 1e-9), "%s %s[%zu]: %.10g %s is not %.10g %s",
                  file, path, i, va, ua ? ua : "?", vb, ub ? ub : "?");
            n_json_compared++;
        }
        return;
    }
    if (json_is_object(a) && json_object_get(a, "value") && json_object_get(a, "unit") &&
        json_is_number(json_object_get(a, "value"))) {
        const char *ua = json_string_value(json_object_get(a, "unit"));
        const char *ub = json_string_value(json_object_get(b, "unit"));
        double fa = ua ? unit_factor(ua) : NAN, fb = ub ? unit_factor(ub) : NAN;
        CHECK(!isnan(fa) && !isnan(fb), "%s %s: unknown units '%s', '%s'", file, path,
              ua ? ua : "?", ub ? ub : "?");
        double va = json_number_value(json_object_get(a, "value"));
        double vb = json_number_value(json_object_get(b, "value"));
        CHECK(close_enough(va * fa, vb * fb, 1e-9), "%s %s: %.10g %s is not %.10g %s", file, path,
              va, ua ? ua : "?", vb, ub ? ub : "?");
        n_json_compared++;
        return;
    }
    CHECK(json_typeof(a) == json_typeof(b), "%s %s: types differ", file, path);
    if (json_typeof(a) != json_typeof(b))
        return;
    char sub[512];
    if (json_is_object(a)) {
        const char *key;
        json_t *va;
        /* imperial's v0_kt (the table's knots) has no SI twin: it is v0 */
        json_t *kt = json_object_get(a, "v0_kt");
        CHECK(json_object_size(a) == json_object_size(b) + (kt != NULL), "%s %s: keys differ",
              file, path);
        if (kt) {
            double v_kt = json_number_value(json_object_get(kt, "value"));
            double v_ft = json_number_value(json_object_get(json_object_get(a, "v0"), "value"));
            CHECK(!json_object_get(b, "v0_kt") && close_enough(v_kt * KT, v_ft * FT, 1e-9),
                  "%s %s: v0_kt %.10g is not v0 %.10g ft/s", file, path, v_kt, v_ft);
        }
        json_object_foreach(a, key, va) {
            snprintf(sub, sizeof sub, "%s.%s", path, key);
            if (strcmp(sub, ".units") == 0 || strcmp(key, "v0_kt") == 0)
                continue; /* the unit system itself, by design; v0_kt above */
            json_t *vb = json_object_get(b, key);
            CHECK(vb != NULL, "%s %s: missing in SI", file, sub);
            if (vb)
                compare_json(file, sub, va, vb);
        }
    } else if (json_is_array(a)) {
        CHECK(json_array_size(a) == json_array_size(b), "%s %s: lengths differ", file, path);
        for (size_t i = 0; i < json_array_size(a) && i < json_array_size(b); i++) {
            snprintf(sub, sizeof sub, "%s[%zu]", path, i);
            compare_json(file, sub, json_array_get(a, i), json_array_get(b, i));
        }
    } else if (json_is_number(a)) {
        CHECK(json_number_value(a) == json_number_value(b), "%s %s: %.10g and %.10g (a bare "
              "number must not depend on the units)", file, path, json_number_value(a),
              json_number_value(b));
        n_json_compared++;
    } else if (json_is_string(a)) {
        CHECK(strcmp(json_string_value(a), json_string_value(b)) == 0, "%s %s: '%s' and '%s'",
              file, path, json_string_value(a), json_string_value(b));
    }
}

/* The table's rows against the CSV of the same unit system.  Columns of a
 * row: V_o, V_s, V_e, t_Dt, t_f, t_o, t_T, F_s, F_o [, MS F_s, MS F_o];
 * '-' where the CSV's field is empty; V_o in kt (imperial) or m/s. */
static void compare_table(const char *file, const char *units, char *table, const csv *c)
{
    static const char *const cols[] = {"v0_", "v_s_", "v_e_", "t_dt_s", "t_f_s", "t_o_s",
                                       "t_t_s", "f_s_", "f_o_"};
    static const double half[] = {5e-5, 0.05, 0.05, 5e-4, 5e-3, 5e-3, 5e-3, 0.5, 0.5};
    int idx[9];
    for (int k = 0; k < 9; k++) {
        idx[k] = -1;
        /* the contract's columns come first (v0_fts before v0_kt, f_o_lbf
         * before the closed form's f_o_over_weight) */
        for (int h = 0; h < c->n_head && idx[k] < 0; h++)
            if (strncmp(c->head[h], cols[k], strlen(cols[k])) == 0)
                idx[k] = h;
    }
    int margin_cols[2][3] = {{-1, -1, -1}, {-1, -1, -1}};
    static const char *const mnames[2][3] = {
        {"margin_f_s", "riser_margin_f_s", "extraction_line_margin_f_s"},
        {"margin_f_o", "riser_margin_f_o", "extraction_line_margin_f_o"}};
    for (int w = 0; w < 2; w++)
        for (int m = 0; m < 3; m++)
            for (int h = 0; h < c->n_head; h++)
                if (strcmp(c->head[h], mnames[w][m]) == 0)
                    margin_cols[w][m] = h;
    int si = !strcmp(units, "si");
    int row = 0;
    char *save = NULL;
    for (char *line = strtok_r(table, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
        char *end;
        double v0 = strtod(line, &end);
        if (line[0] != ' ' || end == line || row >= c->n_rows)
            continue; /* a title, a header, a note: rows alone start with a blank */
        char *const *f = c->rows[row];
        /* The significant digits of V_o (%9.4g) decide its tolerance. */
        double want_v0 = field(f[idx[0]]) * (si ? 1.0 : FT / KT);
        CHECK(fabs(v0 - want_v0) <= 5e-4 * fabs(want_v0), "%s %s table row %d: V_o %g, CSV %g",
              file, units, row, v0, want_v0);
        if (strstr(end, "error:")) {
            int ie = -1;
            for (int h = 0; h < c->n_head; h++)
                if (strcmp(c->head[h], "error") == 0)
                    ie = h;
            CHECK(ie >= 0 && *f[ie] != '\0', "%s %s row %d: a table error without a CSV error",
                  file, units, row);
            row++;
            continue;
        }
        char *p = end;
        for (int k = 1; k < 9; k++) {
            while (*p == ' ')
                p++;
            double want = field(f[idx[k]]);
            if (*p == '-' && (p[1] == ' ' || p[1] == '\0')) {
                CHECK(isnan(want), "%s %s row %d column %s: '-' but the CSV has %g", file, units,
                      row, cols[k], want);
                p++;
                continue;
            }
            double got = strtod(p, &end);
            CHECK(end != p && fabs(got - want) <= half[k] * (1 + 1e-9) + 1e-9 * fabs(want),
                  "%s %s row %d column %s: table %g, CSV %g", file, units, row, cols[k], got,
                  want);
            p = end;
        }
        /* The weakest member's margins, where computed. */
        for (int w = 0; w < 2 && margin_cols[w][0] >= 0; w++) {
            while (*p == ' ')
                p++;
            if (!*p)
                break;
            double min = NAN;
            for (int m = 0; m < 3; m++) {
                double v = field(f[margin_cols[w][m]]);
                if (!isnan(v) && !(v >= min))
                    min = v;
            }
            if (*p == '-' && (p[1] == ' ' || p[1] == '\0')) {
                CHECK(isnan(min), "%s %s row %d: MS '-' but the CSV's smallest is %g", file, units,
                      row, min);
                p++;
                continue;
            }
            double got = strtod(p, &end);
            CHECK(fabs(got - min) <= 0.005 + 1e-9, "%s %s row %d: MS %g, the weakest member's %g",
                  file, units, row, got, min);
            p = end;
            if (*p == '!') {
                CHECK(min < 0, "%s %s row %d: '!' on a margin of %g", file, units, row, min);
                p++;
            }
        }
        row++;
    }
    CHECK(row == c->n_rows, "%s %s: %d table rows, %d CSV rows", file, units, row, c->n_rows);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: test_conversion CHUTEPERF FILE...\n");
        return 2;
    }
    static csv imp, si;
    for (int i = 2; i < argc; i++) {
        const char *file = argv[i];
        char *ci = run(argv[1], file, "csv", "imperial"), *cs = run(argv[1], file, "csv", "si");
        char *ji = run(argv[1], file, "json", "imperial"), *js = run(argv[1], file, "json", "si");
        char *ti = run(argv[1], file, "table", "imperial"), *ts = run(argv[1], file, "table", "si");
        CHECK(ci && cs && ji && js && ti && ts, "%s: no output", file);
        if (ci && cs && ji && js && ti && ts) {
            json_error_t e;
            json_t *a = json_loads(ji, 0, &e), *b = json_loads(js, 0, &e);
            CHECK(a && b, "%s: JSON does not parse", file);
            if (a && b) {
                /* the unit system, said once */
                const char *sa = json_string_value(json_object_get(json_object_get(a, "units"), "system"));
                const char *sb = json_string_value(json_object_get(json_object_get(b, "units"), "system"));
                CHECK(sa && sb && !strcmp(sa, "imperial") && !strcmp(sb, "si"),
                      "%s: JSON units.system '%s' and '%s'", file, sa ? sa : "?", sb ? sb : "?");
                compare_json(file, "", a, b);
            }
            json_decref(a);
            json_decref(b);
            csv_parse(&imp, ci);
            csv_parse(&si, cs);
            compare_table(file, "imperial", ti, &imp);
            compare_table(file, "si", ts, &si);
            /* csv_parse cut the texts into fields: compare last. */
            compare_csv(file, &imp, &si);
        }
        free(ci);
        free(cs);
        free(ji);
        free(js);
        free(ti);
        free(ts);
    }
    printf("%d JSON numbers compared\n", n_json_compared);
    return check_summary("test_conversion");
}
