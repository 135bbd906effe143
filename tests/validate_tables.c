/* Validation against the tables of AFFDL-TR-66-103.
 *
 * usage: validate_tables TABLE REPO_ROOT
 *
 * Runs the table's system file through the host's core (config, plugins,
 * chain) and compares every printed cell that the text determines with the
 * program's value, within the tolerance the project set for that column.
 * The printed values come from tests/reference/haak-1966-tables.csv (a copy
 * of the report's tables).  A cell is skipped only if it is named in the
 * exclusion list below, with its reason; the list must agree with the CSV's
 * report_errors column, so neither can drift from the other.
 *
 * Prints one line per cell and the summary "N passed, N failed". */
#include "check.h"

#include "chain.h"
#include "config.h"
#include "loader.h"
#include "units.h"

#include <stdlib.h>

#define KNOT (1852.0 / 3600.0) /* m/s */
#define FT 0.3048
#define LBF 4.4482216152605

enum { V_S, V_E, T_DT, T_F, T_O, T_T, F_S, F_O, N_COLS };
static const char *const col_names[N_COLS] = {"v_s_fts", "v_e_fts", "t_dt_s", "t_f_s",
                                              "t_o_s", "t_t_s", "f_s_lbf", "f_o_lbf"};

typedef struct table_spec {
    const char *table;
    double tol[N_COLS]; /* relative; 0 = column not compared (see reason) */
    const char *uncompared_reason[N_COLS];
} table_spec;

typedef struct exclusion {
    const char *table;
    double altitude_ft;
    double speed_kt;
    int col;
    const char *reason;
} exclusion;

/* Tolerances: issue "Foundation" (Table I). */
static const table_spec specs[] = {
    {"I",
     {0.015, 0.01, 0.02, 0.03, 0.02, 0.01, 0, 0.10},
     {NULL, NULL, NULL, NULL, NULL, NULL,
      "F_s is neglected for the T-10 (Section II-D, Assumption 1): the table prints none", NULL}},
};

/* Known print errors (docs/method-notes.md, "Print errors inside the visible
 * tables"), each exposed by t_o = t_Dt + t_f or by Table I = Table III. */
static const exclusion exclusions[] = {
    {"I", 6500, 120, T_F,
     "print error: 1.56 printed, but t_o - t_Dt = 3.03 - 1.67 = 1.36 and Table III prints 1.36"},
    {"I", 11500, 90, T_T,
     "print error: 75.60 printed, but t_o + 1500/V_e = 3.51 + 1500/21.4 = 73.60 and Table III "
     "prints 73.60"},
};

static const exclusion *find_exclusion(const char *table, double alt, double kt, int col)
{
    for (size_t i = 0; i < sizeof exclusions / sizeof exclusions[0]; i++) {
        const exclusion *e = &exclusions[i];
        if (!strcmp(e->table, table) && e->altitude_ft == alt && e->speed_kt == kt &&
            e->col == col)
            return e;
    }
    return NULL;
}

/* Split a CSV line (no quoting in the reference file) into fields. */
static int split(char *line, char **f, int cap)
{
    int n = 0;
    char *s = line;
    for (;;) {
        if (n == cap)
            return -1;
        f[n++] = s;
        char *c = strchr(s, ',');
        if (!c)
            break;
        *c = '\0';
        s = c + 1;
    }
    char *nl = strpbrk(f[n - 1], "\r\n");
    if (nl)
        *nl = '\0';
    return n;
}

static double ours(const chute_state *st, int col, int *have)
{
    static const unsigned bits[N_COLS] = {CHUTE_HAVE_V_S, CHUTE_HAVE_V_E, CHUTE_HAVE_T_DT,
                                          CHUTE_HAVE_T_F, CHUTE_HAVE_T_O, CHUTE_HAVE_T_T,
                                          CHUTE_HAVE_F_S, CHUTE_HAVE_F_O};
    *have = (st->have & bits[col]) != 0;
    switch (col) {
    case V_S: return st->v_s_ms / FT;
    case V_E: return st->v_e_ms / FT;
    case T_DT: return st->t_dt_s;
    case T_F: return st->t_f_s;
    case T_O: return st->t_o_s;
    case T_T: return st->t_t_s;
    case F_S: return st->f_s_n / LBF;
    default: return st->f_o_n / LBF;
    }
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: validate_tables TABLE REPO_ROOT\n");
        return 2;
    }
    const char *table = argv[1];
    const char *root = argv[2];
    const table_spec *spec = NULL;
    for (size_t i = 0; i < sizeof specs / sizeof specs[0]; i++)
        if (!strcmp(specs[i].table, table))
            spec = &specs[i];
    if (!spec) {
        fprintf(stderr, "validate_tables: no tolerances for Table %s\n", table);
        return 2;
    }
    char path[4096];
    snprintf(path, sizeof path, "%s/tests/reference/haak-1966-tables.csv", root);
    FILE *f = fopen(path, "r");
    if (!f) {
        perror(path);
        return 2;
    }
    char err[2048];
    units *u = units_open(err, sizeof err);
    loader *ld = loader_new(NULL, err, sizeof err);
    if (!u || !ld) {
        fprintf(stderr, "validate_tables: %s\n", err);
        return 2;
    }
    config_system *cs = NULL;
    chain *ch = NULL;
    char line[1024];
    int rows = 0, excluded = 0;
    if (!fgets(line, sizeof line, f)) /* header */
        return 2;
    while (fgets(line, sizeof line, f)) {
        char *fld[32];
        int n = split(line, fld, 32);
        if (n < 14 || strcmp(fld[0], table) != 0)
            continue;
        if (!cs) {
            char sys[4096];
            snprintf(sys, sizeof sys, "%s/%s", root, fld[1]);
            cs = config_load(sys, u, ld, err, sizeof err);
            if (!cs || !(ch = chain_new(cs, err, sizeof err))) {
                fprintf(stderr, "validate_tables: %s\n", err);
                return 2;
            }
        }
        double alt_ft = atof(fld[2]), v0 = atof(fld[3]);
        if (strcmp(fld[4], "kt") != 0) {
            fprintf(stderr, "validate_tables: unit '%s' of V_o not handled\n", fld[4]);
            return 2;
        }
        chute_state st;
        double alt = alt_ft * FT;
        int rc = chain_run(ch, alt, alt - cs->height_above_ground_m, v0 * KNOT, &st, err,
                           sizeof err);
        CHECK(rc == CHUTE_OK, "Table %s %.0f ft %.0f kt: case failed: %s", table, alt_ft, v0, err);
        rows++;
        const char *printed_errors = fld[13];
        for (int c = 0; c < N_COLS; c++) {
            const char *cell = fld[5 + c];
            const exclusion *ex = find_exclusion(table, alt_ft, v0, c);
            int listed = strstr(printed_errors, col_names[c]) != NULL;
            CHECK((ex != NULL) == listed,
                  "Table %s %.0f ft %.0f kt %s: the exclusion list and the CSV's report_errors "
                  "disagree", table, alt_ft, v0, col_names[c]);
            if (!*cell)
                continue; /* the table prints nothing here */
            double want = atof(cell);
            int have;
            double got = ours(&st, c, &have);
            if (ex) {
                printf("Table %s %6.0f ft %4.0f kt %-8s report %9.4g ours %9.4g  EXCLUDED: %s\n",
                       table, alt_ft, v0, col_names[c], want, got, ex->reason);
                excluded++;
                continue;
            }
            if (spec->tol[c] == 0) {
                printf("Table %s %6.0f ft %4.0f kt %-8s report %9.4g  NOT COMPARED: %s\n", table,
                       alt_ft, v0, col_names[c], want, spec->uncompared_reason[c]);
                excluded++;
                continue;
            }
            double dev = rc == CHUTE_OK && have ? (got - want) / want : NAN;
            int ok = fabs(dev) <= spec->tol[c];
            printf("Table %s %6.0f ft %4.0f kt %-8s report %9.4g ours %9.4g  %+6.2f %% (tol %.1f %%) %s\n",
                   table, alt_ft, v0, col_names[c], want, got, 100 * dev, 100 * spec->tol[c],
                   ok ? "ok" : "FAIL");
            CHECK(ok, "Table %s %.0f ft %.0f kt %s: report %g, ours %g", table, alt_ft, v0,
                  col_names[c], want, got);
        }
    }
    fclose(f);
    CHECK(rows > 0, "Table %s has rows in the reference CSV", table);
    printf("Table %s: %d rows, %d cells excluded or not compared\n", table, rows, excluded);
    chain_free(ch);
    config_free(cs);
    loader_free(ld);
    units_close(u);
    return check_summary("validate_tables");
}
