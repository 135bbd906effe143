/* run and check: each case of each system file through its chain, as a
 * table, CSV or JSON, with margins and the closed form's validity. */
#include "cli/cli_internal.h"

int cmd_run(const options *o, int nfiles, char **files, int check_only)
{
    char err[2048];
    session ses;
    if (session_open(&ses) != CLI_OK)
        return CLI_BAD_INPUT;
    units *u = ses.u;
    loader *ld = ses.ld;
    int status = CLI_OK;
    config_system **systems = calloc((size_t)nfiles, sizeof *systems);
    chain **chains = calloc((size_t)nfiles, sizeof *chains);
    output *out = NULL;
    outputs os = {0};
    if (!systems || !chains) {
        status = CLI_IO_ERROR;
        goto done;
    }
    /* Every file is parsed and every stage created before anything is
     * computed: bad input never leaves partial output.  What is kept per
     * file is its parsed system and its chain; the cases are streamed. */
    for (int i = 0; i < nfiles; i++) {
        for (int k = 0; k < i; k++) {
            if (strcmp(files[i], "-") == 0 && strcmp(files[k], "-") == 0) {
                fputs("chuteperf: '-' (standard input) is given twice: it can be read once\n",
                      stderr);
                status = CLI_BAD_INPUT;
                goto done;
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
                status = CLI_BAD_INPUT;
                goto done;
            }
        }
        if ((status = session_system(o, &ses, files[i], &systems[i], &chains[i])) != CLI_OK)
            goto done;
        /* [dispersion] is montecarlo's; a malformed one is an error here too */
        dispersion d;
        if (dispersion_parse(systems[i], u, &d, err, sizeof err) != 0) {
            print_error(err);
            dispersion_free(&d);
            status = CLI_BAD_INPUT;
            goto done;
        }
        dispersion_free(&d);
        if (!isnan(o->margin_bound) && isnan(systems[i]->design_factor)) {
            fprintf(stderr, "chuteperf: ");
            text_fputs_clean(systems[i]->path, stderr);
            fprintf(stderr, ": %s: the file has no [strength] section, so no margin of safety "
                            "to check (give [strength] design_factor and the strengths)\n",
                    o->margin_option);
            status = CLI_BAD_INPUT;
            goto done;
        }
        if (o->ground_check && !check_only && sim_check(chains[i], err, sizeof err) != 0) {
            char msg[2400];
            snprintf(msg, sizeof msg, "chuteperf: %s: --ground-check simulates every case: %s",
                     systems[i]->path, err);
            print_error(msg);
            status = CLI_BAD_INPUT;
            goto done;
        }
    }
    status = open_output(o, files, (size_t)nfiles, ld, &os, &out);
    if (status != CLI_OK)
        goto done;
    FILE *f = output_stream(out);
    if (check_only) {
        for (int i = 0; i < nfiles; i++) {
            text_fputs_clean(systems[i]->path, f);
            fputs(": ok: ", f);
            text_fputs_clean(systems[i]->name, f);
            fprintf(f, "; chain %zu stages; %zu cases", systems[i]->n_stages,
                    config_case_count(systems[i]));
            /* and where each plugin stage came from */
            for (size_t k = 0, n = 0; chains && chains[i] && k < chain_stage_count(chains[i]);
                 k++) {
                const char *file = chain_stage_file(chains[i], k);
                if (!file)
                    continue;
                fprintf(f, "%s%s from ", n++ ? ", " : "; ", chain_stage_id(chains[i], k));
                text_fputs_clean(file, f);
            }
            fputc('\n', f);
        }
    } else {
        /* The CSV's header has the declared results of every file. */
        report_column *cols = NULL;
        size_t n_cols = 0;
        for (int i = 0; i < nfiles; i++)
            n_cols = report_columns_add(&cols, n_cols, chains[i]);
        report *r = report_begin(f, stderr, o->format, o->units, cols, n_cols);
        free(cols);
        /* the closed form's indicators of its own range, then
         * --ground-check's simulated quantities */
        report_extra extras[CLOSED_FORM_EXTRAS + 3];
        memcpy(extras, closed_form_extras, sizeof closed_form_extras);
        extras[CLOSED_FORM_EXTRAS] =
            (report_extra){.name = "altitude_loss", .dim = CHUTE_DIM_LENGTH};
        extras[CLOSED_FORM_EXTRAS + 1] =
            (report_extra){.name = "opens_above_ground", .dim = CHUTE_DIM_NONE, .yes_no = 1};
        extras[CLOSED_FORM_EXTRAS + 2] =
            (report_extra){.name = "t_t_ground_checked", .dim = CHUTE_DIM_TIME};
        size_t n_extras = CLOSED_FORM_EXTRAS + (o->ground_check ? 3 : 0);
        sim_workspace *ws = o->ground_check ? sim_workspace_new() : NULL;
        for (int i = 0; r && i < nfiles; i++)
            if (chain_replaces(chains[i]) & CHUTE_INPUT_SPEED)
                report_set_v0_input(r);
        if (!r || (o->ground_check && !ws) || report_set_extras(r, extras, n_extras) != 0) {
            report_end(r);
            sim_workspace_free(ws);
            status = CLI_IO_ERROR;
            goto done;
        }
        size_t n_low = 0, n_cases = 0; /* cases with a margin below the gate's bound */
        double lowest = INFINITY;
        for (int i = 0; i < nfiles; i++) {
            const config_system *cs = systems[i];
            report_system_begin(r, cs, chains[i]);
            if (o->ground_check)
                sim_model_warnings(cs, stderr);
            size_t n = config_case_count(cs);
            outside_count outside = {0};
            for (size_t k = 0; k < n; k++) {
                report_case c;
                config_case_at(cs, k, &c.release_altitude_m, &c.landing_altitude_m, &c.v0_ms);
                /* --ground-check's simulation first: its closed-form hand-over
                 * runs the chain, whose events and declared results are then
                 * the case's own again */
                double values[CLOSED_FORM_EXTRAS + 3] = {NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN};
                char ground_why[480] = "", note[700];
                int grc = CHUTE_OK;
                if (o->ground_check)
                    grc = ground_check_case(o, cs, chains[i], ws, &c,
                                            values + CLOSED_FORM_EXTRAS, ground_why,
                                            sizeof ground_why);
                compute_case(o, cs, chains[i], &c);
                n_cases++;
                /* Eqn 7's t_T descends the whole height at V_e after t_o;
                 * the opening already lost the simulated altitude_loss, so
                 * the time down with it: t_o + (t_T - t_o) (H - loss) / H */
                const unsigned ot = CHUTE_HAVE_T_O | CHUTE_HAVE_T_T;
                double h = c.release_altitude_m - c.landing_altitude_m,
                       loss = values[CLOSED_FORM_EXTRAS];
                if (o->ground_check && grc == CHUTE_OK && c.status == CHUTE_OK &&
                    (c.st.have & ot) == ot && values[CLOSED_FORM_EXTRAS + 1] == 1.0 &&
                    loss < h && h > 0.0)
                    values[CLOSED_FORM_EXTRAS + 2] =
                        c.st.t_o_s + (c.st.t_t_s - c.st.t_o_s) * (h - (loss > 0.0 ? loss : 0.0)) / h;
                /* where the closed form stops holding */
                case_validity(o, cs, chains[i], &c, values, note, sizeof note, &outside);
                c.extra = values;
                if (c.status != CHUTE_OK)
                    status = CLI_CASE_FAILED;
                else if (!isnan(o->margin_bound)) {
                    double m = case_min_margin(&c.margin);
                    if (m < lowest)
                        lowest = m;
                    if (m < o->margin_bound)
                        n_low++;
                }
                if (o->ground_check && c.status == CHUTE_OK) {
                    char name[96], msg[1400];
                    report_case_name(name, sizeof name, o->units, &c);
                    if (grc != CHUTE_OK) {
                        /* the case fails: its row says why */
                        snprintf(msg, sizeof msg, "chuteperf: %s: case %s: --ground-check: %s",
                                 cs->path, name, ground_why);
                        print_error(msg);
                        status = CLI_CASE_FAILED;
                        c.status = grc;
                        snprintf(c.error, sizeof c.error, "--ground-check: %s", ground_why);
                    } else if (values[CLOSED_FORM_EXTRAS + 1] == 0.0) {
                        snprintf(msg, sizeof msg, "%s: case %s: the canopy is not open before "
                                                  "the load reaches the ground (simulated)",
                                 cs->path, name);
                        warn_print(stderr, o->units, msg);
                    }
                }
                report_case_row(r, &c);
            }
            report_system_end(r);
            warn_outside(cs, &outside, n);
        }
        report_end(r);
        sim_workspace_free(ws);
        /* A failed case still leaves the output complete: its row carries
         * the error (exit 1); a write error is exit 3, and wins: the gate
         * is said only of results that were written. */
        int rc = outputs_commit(&os);
        if (rc != CLI_OK) {
            status = rc;
        } else if (n_low) {
            /* after everything is printed; a failed case's 1 wins */
            fprintf(stderr, "chuteperf: %s: %zu of %zu cases have a margin of safety below %g "
                            "(the lowest %.3g): %s\n",
                    o->margin_option, n_low, n_cases, o->margin_bound, lowest,
                    status == CLI_OK ? "exit 4" : "exit 1, for the failed case, wins");
            if (status == CLI_OK)
                status = CLI_MARGIN;
        }
    }
    if (check_only) {
        int rc = outputs_commit(&os);
        if (rc != CLI_OK)
            status = rc;
    }
done:
    outputs_abort(&os);
    for (int i = 0; i < nfiles; i++) {
        if (chains)
            chain_free(chains[i]);
        if (systems)
            config_free(systems[i]);
    }
    free(chains);
    free(systems);
    session_close(&ses); /* after every instance is destroyed */
    return status;
}
