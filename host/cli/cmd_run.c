/* run and check: each case of each system file through its chain, as a
 * table, CSV or JSON, with margins and the closed form's validity. */
#include "cli/cli_internal.h"

/* What run keeps per file: its parsed system and its chain; the cases are
 * streamed. */
typedef struct run_files {
    int n;
    config_system **systems;
    chain **chains;
} run_files;

/* The margin gate's tally (--fail-on-negative-margin, --require-margin). */
typedef struct margin_gate {
    size_t n_low, n_cases; /* cases with a margin below the gate's bound */
    double lowest;
} margin_gate;

/* files[i] given before, as files[k < i]: CLI_BAD_INPUT, said. */
static int given_twice(char **files, int i)
{
    for (int k = 0; k < i; k++) {
        if (strcmp(files[i], "-") == 0 && strcmp(files[k], "-") == 0) {
            fputs("chuteperf: '-' (standard input) is given twice: it can be read once\n",
                  stderr);
            return CLI_BAD_INPUT;
        }
        /* the same file twice (by its name, or another name for it):
         * its cases would be printed twice, a slip of the command line */
        if (!(strcmp(files[i], "-") == 0 && strcmp(files[k], "-") == 0) &&
            same_file(files[i], files[k])) {
            fputs("chuteperf: ", stderr);
            text_fputs_clean(files[i], stderr);
            if (strcmp(files[i], files[k]) == 0)
                fputs(" is given twice: give each system file once\n", stderr);
            else {
                fputs(" and ", stderr);
                text_fputs_clean(files[k], stderr);
                fputs(" are the same file, given twice: give each system file once\n",
                      stderr);
            }
            return CLI_BAD_INPUT;
        }
    }
    return CLI_OK;
}

/* One system file read, its chain made and what run would refuse of it
 * checked: CLI_OK, or CLI_BAD_INPUT (said; *cs and *ch as far as they got). */
static int run_file_open(const options *o, const session *ses, const char *file,
                         config_system **cs, chain **ch, int check_only)
{
    char err[2048];
    int status = session_system(o, ses, file, cs, ch);
    if (status != CLI_OK)
        return status;
    /* [dispersion] is montecarlo's; a malformed one is an error here too */
    dispersion d;
    if (dispersion_parse(*cs, ses->u, &d, err, sizeof err) != 0) {
        print_error(err);
        dispersion_free(&d);
        return CLI_BAD_INPUT;
    }
    dispersion_free(&d);
    if (!isnan(o->margin_bound) && isnan((*cs)->design_factor)) {
        fprintf(stderr, "chuteperf: ");
        text_fputs_clean((*cs)->path, stderr);
        fprintf(stderr, ": %s: the file has no [strength] section, so no margin of safety "
                        "to check (give [strength] design_factor and the strengths)\n",
                o->margin_option);
        return CLI_BAD_INPUT;
    }
    if (o->ground_check && !check_only && sim_check(*ch, err, sizeof err) != 0) {
        char msg[2400];
        snprintf(msg, sizeof msg, "chuteperf: %s: --ground-check simulates every case: %s",
                 (*cs)->path, err);
        print_error(msg);
        return CLI_BAD_INPUT;
    }
    return CLI_OK;
}

/* check: one line for a system file that reads and makes its chain. */
static void print_check(FILE *f, const config_system *cs, const chain *ch)
{
    text_fputs_clean(cs->path, f);
    fputs(": ok: ", f);
    text_fputs_clean(cs->name, f);
    fprintf(f, "; chain %zu stages; %zu cases", cs->n_stages, config_case_count(cs));
    /* and where each plugin stage came from */
    for (size_t k = 0, n = 0; ch && k < chain_stage_count(ch); k++) {
        const char *file = chain_stage_file(ch, k);
        if (!file)
            continue;
        fprintf(f, "%s%s from ", n++ ? ", " : "; ", chain_stage_id(ch, k));
        text_fputs_clean(file, f);
    }
    fputc('\n', f);
}

/* Does a file of the run have a wind (the landing's columns)? */
static int run_has_wind(const run_files *rf)
{
    for (int i = 0; i < rf->n; i++)
        if (rf->systems[i]->wind)
            return 1;
    return 0;
}

/* The report of every file's cases, and with --ground-check the workspace
 * of its simulations (*ws): NULL when out of memory. */
static report *run_report_begin(const options *o, FILE *f, const run_files *rf,
                                sim_workspace **ws)
{
    /* The CSV's header has the declared results of every file. */
    report_column *cols = NULL;
    size_t n_cols = 0;
    for (int i = 0; i < rf->n; i++)
        n_cols = report_columns_add(&cols, n_cols, rf->chains[i]);
    report *r = report_begin(f, stderr, o->format, o->units, cols, n_cols);
    free(cols);
    /* the closed form's indicators of its own range, then
     * --ground-check's simulated quantities */
    report_extra extras[CLOSED_FORM_EXTRAS + 3 + LANDING_EXTRAS];
    memcpy(extras, closed_form_extras, sizeof closed_form_extras);
    extras[CLOSED_FORM_EXTRAS] =
        (report_extra){.name = "altitude_loss", .dim = CHUTE_DIM_LENGTH};
    extras[CLOSED_FORM_EXTRAS + 1] =
        (report_extra){.name = "opens_above_ground", .dim = CHUTE_DIM_NONE, .yes_no = 1};
    extras[CLOSED_FORM_EXTRAS + 2] =
        (report_extra){.name = "t_t_ground_checked", .dim = CHUTE_DIM_TIME};
    size_t n_extras = CLOSED_FORM_EXTRAS + (o->ground_check ? 3 : 0);
    /* and where a file has a wind, the landing's (after them all: the
     * columns of a system without one are today's) */
    if (run_has_wind(rf)) {
        memcpy(extras + n_extras, landing_extras, sizeof landing_extras);
        n_extras += LANDING_EXTRAS;
    }
    *ws = o->ground_check ? sim_workspace_new() : NULL;
    for (int i = 0; r && i < rf->n; i++)
        if (chain_replaces(rf->chains[i]) & CHUTE_INPUT_SPEED)
            report_set_v0_input(r);
    if (!r || (o->ground_check && !*ws) || report_set_extras(r, extras, n_extras) != 0) {
        report_end(r);
        sim_workspace_free(*ws);
        *ws = NULL;
        return NULL;
    }
    return r;
}

/* --ground-check's t_t: Eqn 7's t_T descends the whole height at V_e after
 * t_o; the opening already lost the simulated altitude_loss, so the time
 * down with it: t_o + (t_T - t_o) (H - loss) / H (NaN where not had). */
static double ground_checked_t_t(const options *o, int grc, const report_case *c,
                                 const double *values)
{
    const unsigned ot = CHUTE_HAVE_T_O | CHUTE_HAVE_T_T;
    double h = c->release_altitude_m - c->landing_altitude_m,
           loss = values[CLOSED_FORM_EXTRAS];
    if (o->ground_check && grc == CHUTE_OK && c->status == CHUTE_OK &&
        (c->st.have & ot) == ot && values[CLOSED_FORM_EXTRAS + 1] == 1.0 &&
        loss < h && h > 0.0)
        return c->st.t_o_s + (c->st.t_t_s - c->st.t_o_s) * (h - (loss > 0.0 ? loss : 0.0)) / h;
    return values[CLOSED_FORM_EXTRAS + 2];
}

#define RUN_EXTRAS (CLOSED_FORM_EXTRAS + 3 + LANDING_EXTRAS)

/* What --ground-check found of a computed case: its failure (the case
 * fails, its row says why) or a canopy not open above the ground. */
static void ground_check_said(const options *o, const config_system *cs, report_case *c,
                              int grc, const char *ground_why, double *values,
                              int *status)
{
    char name[96], msg[1400];
    report_case_name(name, sizeof name, o->units, c);
    if (grc != CHUTE_OK) {
        /* the case fails: its row says why */
        snprintf(msg, sizeof msg, "chuteperf: %s: case %s: --ground-check: %s",
                 cs->path, name, ground_why);
        print_error(msg);
        *status = CLI_CASE_FAILED;
        char why[520];
        snprintf(why, sizeof why, "--ground-check: %s", ground_why);
        cli_case_fails(c, grc, why, values, RUN_EXTRAS);
    } else if (values[CLOSED_FORM_EXTRAS + 1] == 0.0) {
        snprintf(msg, sizeof msg, "%s: case %s: the canopy is not open before "
                                  "the load reaches the ground (simulated)",
                 cs->path, name);
        warn_print(stderr, o->units, msg);
    }
}

/* Case k of cs computed, checked against the margin gate and written. */
static void run_case(const options *o, report *r, sim_workspace *ws, const config_system *cs,
                     chain *ch, size_t k, outside_count *outside, margin_gate *gate,
                     int *status)
{
    report_case c;
    config_case_at(cs, k, &c.release_altitude_m, &c.landing_altitude_m, &c.v0_ms);
    /* --ground-check's simulation first: its closed-form hand-over
     * runs the chain, whose events and declared results are then
     * the case's own again */
    double values[RUN_EXTRAS];
    for (size_t i = 0; i < sizeof values / sizeof values[0]; i++)
        values[i] = NAN;
    char ground_why[480] = "", note[700];
    int grc = CHUTE_OK;
    if (o->ground_check)
        grc = ground_check_case(o, cs, ch, ws, &c, values + CLOSED_FORM_EXTRAS, ground_why,
                                sizeof ground_why);
    compute_case(o, cs, ch, &c);
    gate->n_cases++;
    values[CLOSED_FORM_EXTRAS + 2] = ground_checked_t_t(o, grc, &c, values);
    /* where the closed form stops holding */
    case_validity(o, cs, ch, &c, values, note, sizeof note, outside);
    c.extra = values;
    cli_case_landing(o, cs, ch, &c, values, CLOSED_FORM_EXTRAS + (o->ground_check ? 3 : 0),
                     RUN_EXTRAS);
    if (c.status != CHUTE_OK)
        *status = CLI_CASE_FAILED;
    else if (!isnan(o->margin_bound)) {
        double m = case_min_margin(&c.margin);
        if (m < gate->lowest)
            gate->lowest = m;
        if (m < o->margin_bound)
            gate->n_low++;
    }
    if (o->ground_check && c.status == CHUTE_OK)
        ground_check_said(o, cs, &c, grc, ground_why, values, status);
    report_case_row(r, &c);
}

/* Every case of one system file, and its warning of the cases outside the
 * closed form's range. */
static void run_system(const options *o, report *r, sim_workspace *ws, const config_system *cs,
                       chain *ch, margin_gate *gate, int *status)
{
    report_system_begin(r, cs, ch);
    if (o->ground_check)
        sim_model_warnings(cs, stderr);
    size_t n = config_case_count(cs);
    outside_count outside = {0};
    for (size_t k = 0; k < n; k++)
        run_case(o, r, ws, cs, ch, k, &outside, gate, status);
    report_system_end(r);
    warn_outside(cs, &outside, n);
}

/* The report of run, its outputs committed: the exit status. */
static int run_report(const options *o, FILE *f, const run_files *rf, outputs *os)
{
    sim_workspace *ws;
    report *r = run_report_begin(o, f, rf, &ws);
    if (!r)
        return CLI_IO_ERROR;
    int status = CLI_OK;
    margin_gate gate = {0, 0, INFINITY};
    for (int i = 0; i < rf->n; i++)
        run_system(o, r, ws, rf->systems[i], rf->chains[i], &gate, &status);
    report_end(r);
    sim_workspace_free(ws);
    /* A failed case still leaves the output complete: its row carries
     * the error (exit 1); a write error is exit 3, and wins: the gate
     * is said only of results that were written. */
    int rc = outputs_commit(os);
    if (rc != CLI_OK) {
        status = rc;
    } else if (gate.n_low) {
        /* after everything is printed; a failed case's 1 wins */
        fprintf(stderr, "chuteperf: %s: %zu of %zu cases have a margin of safety below %g "
                        "(the lowest %.3g): %s\n",
                o->margin_option, gate.n_low, gate.n_cases, o->margin_bound, gate.lowest,
                status == CLI_OK ? "exit 4" : "exit 1, for the failed case, wins");
        if (status == CLI_OK)
            status = CLI_MARGIN;
    }
    return status;
}

int cmd_run(const options *o, int nfiles, char **files, int check_only)
{
    session ses;
    if (session_open(&ses) != CLI_OK)
        return CLI_BAD_INPUT;
    int status = CLI_OK;
    run_files rf = {nfiles, calloc((size_t)nfiles, sizeof *rf.systems),
                    calloc((size_t)nfiles, sizeof *rf.chains)};
    output *out = NULL;
    outputs os = {0};
    if (!rf.systems || !rf.chains) {
        status = CLI_IO_ERROR;
        goto done;
    }
    /* Every file is parsed and every stage created before anything is
     * computed: bad input never leaves partial output.  What is kept per
     * file is its parsed system and its chain; the cases are streamed. */
    for (int i = 0; i < nfiles; i++)
        if ((status = given_twice(files, i)) != CLI_OK ||
            (status = run_file_open(o, &ses, files[i], &rf.systems[i], &rf.chains[i],
                                    check_only)) != CLI_OK)
            goto done;
    status = open_output(o, files, (size_t)nfiles, ses.ld, &os, &out);
    if (status != CLI_OK)
        goto done;
    FILE *f = output_stream(out);
    if (check_only) {
        for (int i = 0; i < nfiles; i++)
            print_check(f, rf.systems[i], rf.chains[i]);
        int rc = outputs_commit(&os);
        if (rc != CLI_OK)
            status = rc;
    } else {
        status = run_report(o, f, &rf, &os);
    }
done:
    outputs_abort(&os);
    for (int i = 0; i < nfiles; i++) {
        if (rf.chains)
            chain_free(rf.chains[i]);
        if (rf.systems)
            config_free(rf.systems[i]);
    }
    free(rf.chains);
    free(rf.systems);
    session_close(&ses); /* after every instance is destroyed */
    return status;
}
