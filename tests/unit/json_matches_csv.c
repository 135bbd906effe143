/* --format json: the document parses (jansson) and holds, case by case, the
 * very numbers of the CSV of the same run (both printed with %.10g), with
 * the units the CSV's column names say.
 *
 * usage: test_json CHUTEPERF FILE... */
#include "check.h"

#include <jansson.h>
#include <stdlib.h>

static char *slurp(const char *cmd)
{
    FILE *p = popen(cmd, "r");
    if (!p)
        return NULL;
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap);
    size_t got;
    while (buf && (got = fread(buf + n, 1, cap - n - 1, p)) > 0) {
        n += got;
        if (cap - n < 2) {
            char *nb = realloc(buf, cap *= 2);
            if (!nb) {
                free(buf);
                buf = NULL;
            }
            buf = nb;
        }
    }
    if (buf)
        buf[n] = '\0';
    pclose(p);
    return buf;
}

/* The n-th comma-separated field of a CSV line (the tests' names hold no
 * quotes with commas only where quoted: handled). */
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

static double num_or_nan(const json_t *q)
{
    if (json_is_null(q))
        return NAN;
    const json_t *v = json_is_object(q) ? json_object_get(q, "value") : q;
    return json_is_number(v) ? json_number_value(v) : NAN;
}

/* The unit of a JSON quantity, or "" (null: not computed). */
static const char *json_dumps_unit(const json_t *q)
{
    const char *u = json_string_value(json_object_get(q, "unit"));
    return u ? u : "";
}

/* The CSV column of the JSON result `key`: "<key>_<suffix>" whose suffix is
 * the unit's, or "<key>" for a dimensionless one; for a result not computed
 * (null), whichever of those the header has.  -1 if none. */
static int result_column(char *const *header, int nh, const char *key, const json_t *q)
{
    static const char *const suffix[][2] = {{"lbf", "lbf"}, {"n", "N"}, {"fts", "ft/s"},
                                            {"ms", "m/s"}, {"s", "s"}, {"ft", "ft"},
                                            {"m", "m"}, {"", ""}};
    const char *unit = json_dumps_unit(q);
    size_t kl = strlen(key);
    for (int h = 0; h < nh; h++) {
        if (strncmp(header[h], key, kl) != 0)
            continue;
        const char *rest = header[h] + kl;
        for (size_t i = 0; i < sizeof suffix / sizeof suffix[0]; i++) {
            int match = *suffix[i][0] ? rest[0] == '_' && strcmp(rest + 1, suffix[i][0]) == 0
                                      : rest[0] == '\0';
            if (match && (json_is_null(q) || strcmp(unit, suffix[i][1]) == 0))
                return h;
        }
    }
    return -1;
}

static void compare(const char *exe, const char *file, const char *units)
{
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "'%s' run '%s' --format json --units %s", exe, file, units);
    char *js = slurp(cmd);
    snprintf(cmd, sizeof cmd, "'%s' run '%s' --format csv --units %s", exe, file, units);
    char *csv = slurp(cmd);
    CHECK(js && csv, "%s: no output", file);
    if (!js || !csv) {
        free(js);
        free(csv);
        return;
    }
    json_error_t jerr;
    json_t *doc = json_loads(js, 0, &jerr);
    CHECK(doc != NULL, "%s: JSON does not parse: line %d: %s", file, jerr.line, jerr.text);
    json_t *sys = doc ? json_array_get(json_object_get(doc, "systems"), 0) : NULL;
    json_t *cases = sys ? json_object_get(sys, "cases") : NULL;
    CHECK(json_is_array(cases), "%s: no cases", file);
    const char *ulen = json_string_value(json_object_get(json_object_get(doc, "units"), "force"));
    CHECK(ulen && !strcmp(ulen, !strcmp(units, "si") ? "N" : "lbf"), "%s: force unit", file);
    CHECK(json_is_string(json_object_get(sys, "name")) && json_is_array(json_object_get(sys, "chain")) &&
              json_is_object(json_object_get(sys, "parameters")),
          "%s: name, chain, parameters", file);
    /* CSV rows, in the same order as the JSON cases. */
    char *line = strtok(csv, "\n");
    char *header[40];
    char head_copy[2048];
    snprintf(head_copy, sizeof head_copy, "%s", line ? line : "");
    int nh = csv_fields(head_copy, header, 40);
    size_t row = 0;
    while ((line = strtok(NULL, "\n")) != NULL && cases) {
        char *f[40];
        int n = csv_fields(line, f, 40);
        CHECK(n == nh, "%s row %zu: %d fields for %d columns", file, row, n, nh);
        json_t *c = json_array_get(cases, row);
        CHECK(c != NULL, "%s: no JSON case %zu", file, row);
        if (!c)
            break;
        /* Every result of the JSON (built-in or declared) is the CSV's column
         * <name>_<unit suffix> (or <name> when dimensionless), in the unit
         * the suffix says. */
        json_t *r = json_object_get(c, "results");
        CHECK(json_is_object(r) && json_object_size(r) >= 9, "%s case %zu: %zu results", file,
              row, json_object_size(r));
        const char *key;
        json_t *q;
        json_object_foreach(r, key, q) {
            int h = result_column(header, nh, key, q);
            CHECK(h >= 0, "%s case %zu: JSON result '%s' (%s) has no CSV column of its unit", file,
                  row, key, json_dumps_unit(q));
            if (h < 0 || h >= n)
                continue;
            double want = *f[h] ? strtod(f[h], NULL) : NAN;
            double got = num_or_nan(q);
            CHECK((isnan(want) && isnan(got)) || want == got, "%s case %zu %s: CSV %s, JSON %.17g",
                  file, row, key, f[h], got);
        }
        double alt = num_or_nan(json_object_get(c, "release_altitude"));
        CHECK(alt == strtod(f[1], NULL), "%s case %zu altitude: CSV %s, JSON %.17g", file, row,
              f[1], alt);
        double v0 = num_or_nan(json_object_get(c, "v0"));
        CHECK(v0 == strtod(f[3], NULL), "%s case %zu v0", file, row);
        /* margins: CSV margin_f_o (column 14) against the JSON lines' f_o */
        json_t *m = json_object_get(c, "margins");
        double ms = json_is_object(m) ? num_or_nan(json_object_get(json_object_get(m, "lines"), "f_o"))
                                      : NAN;
        double ms_csv = *f[14] ? strtod(f[14], NULL) : NAN;
        CHECK((isnan(ms) && isnan(ms_csv)) || ms == ms_csv, "%s case %zu margin_f_o: CSV %s, JSON %g",
              file, row, f[14], ms);
        row++;
    }
    CHECK(row == json_array_size(cases), "%s: %zu CSV rows, %zu JSON cases", file, row,
          json_array_size(cases));
    json_decref(doc);
    free(js);
    free(csv);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: test_json CHUTEPERF FILE...\n");
        return 2;
    }
    for (int i = 2; i < argc; i++) {
        compare(argv[1], argv[i], "imperial");
        compare(argv[1], argv[i], "si");
    }
    return check_summary("test_json");
}
