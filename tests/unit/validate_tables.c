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

#include "chuteperf/physics.h"

#include "engine/chain.h"
#include "system/config.h"
#include "plugins/loader.h"
#include "system/units.h"

#include <stdlib.h>

#define KNOT (1852.0 / 3600.0) /* m/s */
#define FT 0.3048
#define LBF 4.4482216152605

enum { V_S, V_E, T_DT, T_F, T_O, T_T, F_S, F_O, N_COLS };
static const char *const col_names[N_COLS] = {"v_s_fts", "v_e_fts", "t_dt_s", "t_f_s",
                                              "t_o_s", "t_t_s", "f_s_lbf", "f_o_lbf"};

typedef struct table_spec {
    const char *table;
    const char *title;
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

/* Tolerances.  Table I: the foundation issue's; the others: the systems
 * issue's (G-11A and the extraction chutes with their own t_f, t_o, F_o).
 * A column with tolerance 0 is not compared, for the reason given: a
 * departure of the table from its own text (docs/method-notes.md, "Where the
 * visible tables depart from the text"), or a column the table leaves
 * blank. */
#define DEPART_VE_II_V "departure: the table's V_e uses the mean of the sea-level and release densities, not the text's rho_ave (method notes)"
#define DEPART_TT_II "departure: follows from the table's V_e rule (method notes)"
#define DEPART_TT_V "departure: the table's t_T uses a V_e at the release density (method notes)"
#define DEPART_TF_II_V "departure: the table's t_f follows t_f = 6.07 D_o / V_s, 2-4 % above Eqn 18 (method notes)"
#define DEPART_TDT_EX "departure: no reading of the text reproduces the extraction t_Dt (19-31 % above the text's); test_extraction checks the text's value by hand (method notes)"
#define DEPART_FS_EX "departure: no reading of the text reproduces the extraction F_s (14-32 % off); test_extraction checks the text's value by hand (method notes)"
#define DEPART_TO_EX "departure: t_o = t_Dt + t_f carries the table's t_Dt (method notes)"
#define NO_FS "the table prints no F_s: the method neglects it"
#define NO_DESCENT "the table prints no V_e or t_T: not computed for extraction chutes (Section XI-D-8)"

static const table_spec specs[] = {
    {"I", "T-10 personnel parachute",
     {0.015, 0.01, 0.02, 0.03, 0.02, 0.01, 0, 0.10},
     {NULL, NULL, NULL, NULL, NULL, NULL, NO_FS, NULL}},
    {"II", "T-10 reserve parachute",
     {0.015, 0, 0.03, 0, 0.03, 0, 0.03, 0.10},
     {NULL, DEPART_VE_II_V, NULL, DEPART_TF_II_V, NULL, DEPART_TT_II, NULL, NULL}},
    {"III", "Maneuverable personnel parachute",
     {0.015, 0.01, 0.03, 0.03, 0.03, 0.01, 0, 0.10},
     {NULL, NULL, NULL, NULL, NULL, NULL, NO_FS, NULL}},
    {"V", "T-7A cargo parachute",
     {0.015, 0, 0.03, 0, 0.03, 0, 0, 0},
     {NULL, DEPART_VE_II_V, NULL, DEPART_TF_II_V, NULL, DEPART_TT_V, NO_FS,
      "departure: the table's F_o is about 32 % below what any x of the chart family gives (method notes)"}},
    {"VII", "G-12D cargo parachute, platform load",
     {0.015, 0.01, 0.03, 0.03, 0.03, 0.01, 0.03, 0.10},
     {NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL}},
    {"IX", "G-11A cargo parachute",
     {0.015, 0.01, 0.03, 0.12, 0.10, 0.01, 0.03, 0.17},
     {NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL}},
    {"X", "15 ft ringslot extraction parachute",
     {0.015, 0, 0, 0.03, 0, 0, 0, 0.02},
     {NULL, NO_DESCENT, DEPART_TDT_EX, NULL, DEPART_TO_EX, NO_DESCENT, DEPART_FS_EX, NULL}},
    {"XI", "15 ft ringslot extraction parachute, reefed",
     {0.015, 0, 0, 0.03, 0, 0, 0, 0.02},
     {NULL, NO_DESCENT, DEPART_TDT_EX, NULL, DEPART_TO_EX, NO_DESCENT, DEPART_FS_EX, NULL}},
    {"XIII", "28 ft ringslot extraction parachute",
     {0.015, 0, 0, 0.03, 0, 0, 0, 0.02},
     {NULL, NO_DESCENT, DEPART_TDT_EX, NULL, DEPART_TO_EX, NO_DESCENT, DEPART_FS_EX, NULL}},
};

/* Known print errors (docs/method-notes.md, "Print errors inside the visible
 * tables"), each exposed by t_o = t_Dt + t_f, by Table I = Table III, or by
 * a table's own pattern. */
static const exclusion exclusions[] = {
    {"I", 6500, 120, T_F,
     "print error: 1.56 printed, but t_o - t_Dt = 3.03 - 1.67 = 1.36 and Table III prints 1.36"},
    {"I", 11500, 90, T_T,
     "print error: 75.60 printed, but t_o + 1500/V_e = 3.51 + 1500/21.4 = 73.60 and Table III "
     "prints 73.60"},
    {"II", 6500, 90, T_DT, "print error: 0.648 printed, t_o - t_f = 1.655 - 1.03 = 0.625"},
    {"II", 20000, 90, T_DT, "print error: 0.799 printed, t_o - t_f = 1.750 - 1.01 = 0.740"},
    {"II", 20000, 120, T_DT, "print error: 0.544 printed, t_o - t_f = 1.312 - 0.76 = 0.552"},
    {"III", 6500, 150, T_O, "print error: 2.52 printed, t_Dt + t_f = 1.50 + 1.12 = 2.62 (Table I)"},
    {"V", 6500, 60, V_E, "print error: 31.4 printed at 6500 ft, 32.1 by the table's own rule"},
    {"V", 6500, 90, V_E, "print error: 31.4 printed at 6500 ft, 32.1 by the table's own rule"},
    {"V", 6500, 120, V_E, "print error: 31.4 printed at 6500 ft, 32.1 by the table's own rule"},
    {"V", 6500, 150, V_E, "print error: 31.4 printed at 6500 ft, 32.1 by the table's own rule"},
    {"VII", 6500, 150, T_F, "print error: t_f at 150 kt is 5-7 % above the V_s t_f = const scaling of the other speeds"},
    {"VII", 6500, 150, T_O, "follows the 150 kt t_f print error"},
    {"VII", 11500, 150, T_F, "print error: t_f at 150 kt is 5-7 % above the V_s t_f = const scaling of the other speeds"},
    {"VII", 11500, 150, T_O, "follows the 150 kt t_f print error"},
    {"VII", 20000, 150, T_F, "print error: t_f at 150 kt is 5-7 % above the V_s t_f = const scaling of the other speeds"},
    {"VII", 20000, 150, T_O, "follows the 150 kt t_f print error"},
    {"X", 6500, 60, T_O, "print error: 4.53 printed, t_Dt + t_f = 2.48 + 1.55 = 4.03"},
    {"X", 6500, 150, F_O, "print error: 5419 printed, about 6400 by the V^2 scaling of the other speeds"},
    {"XI", 20000, 60, T_F, "print error: 0.90 printed, 0.80 by t_o - t_Dt and the V^0.9 scaling"},
    {"XI", 20000, 60, T_O, "print error: 2.41 printed, t_Dt + t_f = 2.61 + 0.80 = 3.41"},
    {"XI", 20000, 150, F_O, "print error: 3652 printed, 2652 by the V^2 scaling of the other speeds"},
    {"XIII", 6500, 90, F_O, "print error: 5234 printed, about 8040 by the V^2 scaling of the other speeds"},
    {"XIII", 20000, 60, V_S, "print error: 101.2 printed, 101.3 = 1.689 x 60 as in every other row"},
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

/* Runs one table: prints a line per cell, counts checks; with md non-NULL
 * also writes the table's section of docs/validation.md. */
static int run_table(const table_spec *spec, const char *root, units *u, loader *ld, FILE *md)
{
    const char *table = spec->table;
    char path[4096];
    snprintf(path, sizeof path, "%s/tests/reference/haak-1966-tables.csv", root);
    FILE *f = fopen(path, "r");
    if (!f) {
        perror(path);
        return -1;
    }
    char err[2048];
    config_system *cs = NULL;
    chain *ch = NULL;
    char line[1024];
    int rows = 0, excluded = 0, compared = 0;
    double worst[N_COLS] = {0};
    if (!fgets(line, sizeof line, f)) { /* header */
        fclose(f);
        return -1;
    }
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
                fclose(f);
                config_free(cs);
                return -1;
            }
            if (md) {
                fprintf(md, "## Table %s: %s\n\n`%s`\n\n", table, spec->title, fld[1]);
                fprintf(md, "| release alt. | V_o | quantity | report | chuteperf | deviation | tolerance |\n");
                fprintf(md, "| ---: | ---: | --- | ---: | ---: | ---: | --- |\n");
            }
        }
        double alt_ft = atof(fld[2]), v0 = atof(fld[3]);
        if (strcmp(fld[4], "kt") != 0) {
            fprintf(stderr, "validate_tables: unit '%s' of V_o not handled\n", fld[4]);
            fclose(f);
            return -1;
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
            int have;
            double got = ours(&st, c, &have);
            if (!*cell)
                continue; /* the table prints nothing here */
            double want = atof(cell);
            char ours_txt[32] = "-";
            if (rc == CHUTE_OK && have)
                snprintf(ours_txt, sizeof ours_txt, "%.4g", got);
            if (ex || spec->tol[c] == 0) {
                const char *why = ex ? ex->reason : spec->uncompared_reason[c];
                printf("Table %s %6.0f ft %4.0f kt %-8s report %9.4g ours %9s  %s: %s\n", table,
                       alt_ft, v0, col_names[c], want, ours_txt, ex ? "EXCLUDED" : "NOT COMPARED",
                       why);
                if (md)
                    fprintf(md, "| %.0f ft | %.0f kt | %s | %g | %s | | not compared: %s |\n",
                            alt_ft, v0, col_names[c], want, ours_txt, why);
                excluded++;
                continue;
            }
            double dev = rc == CHUTE_OK && have ? (got - want) / want : NAN;
            int ok = fabs(dev) <= spec->tol[c];
            if (fabs(dev) > worst[c])
                worst[c] = fabs(dev);
            compared++;
            printf("Table %s %6.0f ft %4.0f kt %-8s report %9.4g ours %9s  %+6.2f %% (tol %.1f %%) %s\n",
                   table, alt_ft, v0, col_names[c], want, ours_txt, 100 * dev, 100 * spec->tol[c],
                   ok ? "ok" : "FAIL");
            if (md)
                fprintf(md, "| %.0f ft | %.0f kt | %s | %g | %s | %+.2f %% | %g %% |\n", alt_ft, v0,
                        col_names[c], want, ours_txt, 100 * dev, 100 * spec->tol[c]);
            CHECK(ok, "Table %s %.0f ft %.0f kt %s: report %g, ours %g", table, alt_ft, v0,
                  col_names[c], want, got);
        }
    }
    fclose(f);
    CHECK(rows > 0, "Table %s has rows in the reference CSV", table);
    printf("Table %s: %d rows, %d cells compared, %d excluded or not compared\n", table, rows,
           compared, excluded);
    if (md) {
        fprintf(md, "\n%d cells compared, %d not compared. Largest deviation per quantity:", compared,
                excluded);
        const char *sep = " ";
        for (int c = 0; c < N_COLS; c++)
            if (spec->tol[c] > 0) {
                fprintf(md, "%s%s %.2f %%", sep, col_names[c], 100 * worst[c]);
                sep = ", ";
            }
        fprintf(md, ".\n\n");
    }
    chain_free(ch);
    config_free(cs);
    return 0;
}

static const char md_head[] =
    "# Validation against AFFDL-TR-66-103\n"
    "\n"
    "Generated by `build/tests/validate_tables --markdown . docs/validation.md` (the test\n"
    "`validation_doc` fails when this file is stale). For every system whose table this\n"
    "copy of the report prints, each printed cell beside the program's value (imperial\n"
    "units: ft, ft/s, s, lbf), the deviation and the tolerance. A cell not compared says\n"
    "why: a print error of the report, or a departure of the table from its own text\n"
    "recorded in `docs/method-notes.md`. The report's values are those of\n"
    "`tests/reference/haak-1966-tables.csv`.\n"
    "\n";

int main(int argc, char **argv)
{
    chute_numerics_init(); /* the application sets GSL's handler, once */
    int markdown = argc == 4 && !strcmp(argv[1], "--markdown");
    if (argc != 3 && !markdown) {
        fprintf(stderr, "usage: validate_tables TABLE REPO_ROOT\n"
                        "       validate_tables --markdown REPO_ROOT OUT.md\n");
        return 2;
    }
    const char *root = argv[2];
    char err[2048];
    /* The plugins of the build tree: this program is build/tests/, they are
     * build/plugins/ (CHUTEPERF_PLUGIN_PATH, where set, comes first). */
    char exe[4096], build[4096 + 8];
    snprintf(exe, sizeof exe, "%s", argv[0]);
    char *slash = strrchr(exe, '/');
    if (slash)
        *slash = '\0';
    snprintf(build, sizeof build, "%s/..", slash ? exe : ".");
    units *u = units_open(err, sizeof err);
    loader *ld = u ? loader_new(build, err, sizeof err) : NULL;
    if (!u || !ld) {
        fprintf(stderr, "validate_tables: %s\n", err);
        return 2;
    }
    int rc = 0, found = 0;
    FILE *md = NULL;
    if (markdown) {
        md = fopen(argv[3], "w");
        if (!md) {
            perror(argv[3]);
            return 2;
        }
        fputs(md_head, md);
    }
    for (size_t i = 0; i < sizeof specs / sizeof specs[0] && rc == 0; i++)
        if (markdown || !strcmp(specs[i].table, argv[1])) {
            found = 1;
            rc = run_table(&specs[i], root, u, ld, md);
        }
    if (md && fclose(md) != 0)
        rc = -1;
    loader_free(ld);
    units_close(u);
    if (!found)
        fprintf(stderr, "validate_tables: no tolerances for Table %s\n", argv[1]);
    if (rc != 0 || !found)
        return 2;
    return check_summary("validate_tables");
}
