/* simulate and timeline: the two-body simulation of each case, its
 * history and events; the timeline of one case. */
#include "cli/cli_internal.h"

/* The simulation's events as the report's (their names r's). */
/* A case whose events or peaks did not all fit is said so: nothing is
 * dropped without a word. */
static void sim_dropped_warning(const char *path, units_system us, const report_case *c,
                                const sim_result *r)
{
    if (!r->events_dropped && !r->peaks_dropped)
        return;
    char name[96], msg[700];
    report_case_name(name, sizeof name, us, c);
    snprintf(msg, sizeof msg, "%s: case %s: %zu events and %zu tension "
                              "peaks beyond the %d and %d kept are not shown (the smallest "
                              "peaks go first; f_max is never one of them)",
             path, name, r->events_dropped, r->peaks_dropped, SIM_EVENTS, SIM_PEAKS);
    warn_print(stderr, us, msg);
}

static void sim_events(const sim_result *r, chute_event *events)
{
    for (size_t i = 0; i < r->n_events; i++) {
        const sim_event *e = &r->events[i];
        memset(&events[i], 0, sizeof events[i]);
        events[i].what = e->what;
        events[i].t_s = e->t_s;
        events[i].v_load_ms = e->v_load_ms;
        events[i].v_canopy_ms = e->v_pack_ms;
        events[i].force_n = e->tension_n;
    }
}

/* The quantities simulate adds to the contract's, in its columns' order:
 * n_reef reefed stages' columns where the case has cutters. */
#define SIM_EXTRAS (6 + 2 * CONFIG_MAX_CHAIN + 3 * SIM_REEF_WINDOWS + 1)
static size_t sim_extras(const chain *ch, size_t n_reef, report_extra *x, size_t max)
{
    size_t n = 0;
    x[n++] = (report_extra){.name = "f_max", .dim = CHUTE_DIM_FORCE};
    x[n++] = (report_extra){.name = "f_max_cause", .dim = CHUTE_DIM_NONE, .labels = sim_peak_cause_ids};
    x[n++] = (report_extra){.name = "t_f_max_from_release", .dim = CHUTE_DIM_TIME};
    x[n++] = (report_extra){.name = "altitude_loss", .dim = CHUTE_DIM_LENGTH};
    x[n++] = (report_extra){.name = "path_angle_line_stretch", .dim = CHUTE_DIM_ANGLE};
    x[n++] = (report_extra){.name = "path_angle_open", .dim = CHUTE_DIM_ANGLE};
    for (size_t i = 0; i < chain_stage_count(ch) && n + 3 <= max; i++) {
        x[n] = (report_extra){.name = "", .dim = CHUTE_DIM_FORCE};
        snprintf(x[n++].name, sizeof x->name, "peak_tension_%s", chain_stage_id(ch, i));
        x[n] = (report_extra){.name = "", .dim = CHUTE_DIM_TIME};
        snprintf(x[n++].name, sizeof x->name, "t_peak_tension_%s_from_release", chain_stage_id(ch, i));
    }
    for (size_t w = 0; w < n_reef && n + 4 <= max; w++) {
        x[n] = (report_extra){.name = "", .dim = CHUTE_DIM_FORCE};
        snprintf(x[n++].name, sizeof x->name, "reefed_stage_%zu_load", w + 1);
        x[n] = (report_extra){.name = "", .dim = CHUTE_DIM_TIME};
        snprintf(x[n++].name, sizeof x->name, "t_reefed_stage_%zu_load_from_line_stretch", w + 1);
        if (w + 1 < n_reef) {
            x[n] = (report_extra){.name = "", .dim = CHUTE_DIM_FORCE};
            snprintf(x[n++].name, sizeof x->name, "tension_at_cut_%zu", w + 1);
        }
    }
    x[n++] = (report_extra){.name = "opens_above_ground", .dim = CHUTE_DIM_NONE, .yes_no = 1, .labels = NULL};
    return n;
}

int cmd_simulate(const options *o, const char *file)
{
    if ((o->altitude || o->speed) && (o->altitudes || o->speeds)) {
        fputs("chuteperf: simulate: give either --altitude and --speed (one case) or "
              "--altitudes and --speeds (a grid), not both\nTry 'chuteperf --help'.\n",
              stderr);
        return CLI_BAD_INPUT;
    }
    double tol = o->tolerance;
    one_system x;
    int rc = one_open(o, file, &x);
    if (rc != CLI_OK)
        return rc;
    char err[2048];
    if (sim_check(x.ch, err, sizeof err) != 0) {
        char msg[2400];
        snprintf(msg, sizeof msg, "chuteperf: %s: simulate: %s", x.cs->path, err);
        print_error(msg);
        one_close(&x);
        return CLI_BAD_INPUT;
    }
    /* the cases: the file's grid, or the one of --altitude and --speed */
    size_t n_cases = (o->altitude || o->speed) ? 1 : config_case_count(x.cs);
    report_case first;
    if ((o->altitude || o->speed) && one_case_conditions(o, &x, &first) != CLI_OK) {
        one_close(&x);
        return CLI_BAD_INPUT;
    }
    if (o->history && n_cases != 1) {
        fprintf(stderr, "chuteperf: simulate: --history writes the history of one case, and "
                        "the file has %zu: give --altitude H and --speed V\nTry 'chuteperf "
                        "--help'.\n", n_cases);
        one_close(&x);
        return CLI_BAD_INPUT;
    }
    report_extra extras[SIM_EXTRAS];
    size_t n_extras = 0;
    output *out = NULL, *hist = NULL;
    outputs os = {0};
    char *inputs[] = {(char *)file};
    rc = open_output(o, inputs, 1, x.ld, &os, &out);
    if (rc == CLI_OK && o->history)
        rc = outputs_add(&os, "--history", o->history, &hist);
    /* the declared results of the chain, as its closed form gives them */
    report_column *cols = NULL;
    size_t n_cols = report_columns_add(&cols, 0, x.ch);
    report *r = rc == CLI_OK ? report_begin(output_stream(out), stderr, o->format, o->units,
                                            cols, n_cols)
                             : NULL;
    free(cols);
    if (rc == CLI_OK && !r) {
        fputs("chuteperf: out of memory\n", stderr);
        rc = CLI_IO_ERROR;
    }
    if (r)
        report_set_margin_note(r, n_cols ? "MS F_o: against f_max, the largest line tension of "
                                           "the whole deployment (simulate); the stages' own "
                                           "results are their closed form's, for the case"
                                         : "MS F_o: against f_max, the largest line tension of "
                                           "the whole deployment (simulate)");
    int failed = 0;
    if (rc == CLI_OK) {
        sim_model_warnings(x.cs, stderr);
        sim_history_csv rows = {hist ? output_stream(hist) : NULL, o->units};
        sim_options so = {.rel_tol = tol, .abs_tol = tol * 10.0,
                          .history = hist ? sim_history_row : NULL, .history_ctx = &rows,
                          .gravity_ms2 = NAN, .ws = sim_workspace_new(),
                          .max_steps = o->max_steps};
        if (hist)
            sim_history_header(rows.f, o->units);
        size_t n_reef = 0; /* the reefed stages' columns: the first case's */
        for (size_t k = 0; k < n_cases; k++) {
            report_case c;
            memset(&c, 0, sizeof c);
            if (o->altitude || o->speed) {
                c.release_altitude_m = first.release_altitude_m;
                c.landing_altitude_m = first.landing_altitude_m;
                c.v0_ms = first.v0_ms;
            } else {
                config_case_at(x.cs, k, &c.release_altitude_m, &c.landing_altitude_m, &c.v0_ms);
            }
            /* the closed form's declared results for the case, kept around
             * the simulation (whose hand-over runs the chain again) */
            chute_state closed;
            char cerr[512];
            chain_declared_saved kept;
            if (n_cols)
                chain_run(x.ch, c.release_altitude_m, c.landing_altitude_m, c.v0_ms, &closed,
                          cerr, sizeof cerr);
            chain_declared_keep(x.ch, &kept);
            static sim_result res;
            c.status = sim_case(x.ch, x.cs, c.release_altitude_m, c.landing_altitude_m, c.v0_ms,
                                &so, &res, c.error, sizeof c.error);
            chain_declared_restore(x.ch, &kept);
            c.ch = x.ch;
            memcpy(&c.st, &res.st, sizeof c.st);
            margin_compute_peak(x.cs, x.ch, &c.st, c.status == CHUTE_OK ? res.f_max_n : NAN,
                                &c.margin);
            if (k == 0) {
                /* the reefed stages of the first case (its cutters) set the
                 * columns; the simulation's quantities, then the system */
                n_reef = c.status == CHUTE_OK && res.n_reef_windows > 1 ? res.n_reef_windows : 0;
                n_extras = sim_extras(x.ch, n_reef, extras, SIM_EXTRAS);
                if (report_set_extras(r, extras, n_extras) != 0) {
                    fputs("chuteperf: out of memory\n", stderr);
                    rc = CLI_IO_ERROR;
                    break;
                }
                report_system_begin(r, x.cs, x.ch);
            }
            chute_event events[SIM_EVENTS];
            sim_events(&res, events);
            c.events = events;
            c.n_events = res.n_events;
            sim_dropped_warning(x.cs->path, o->units, &c, &res);
            double values[SIM_EXTRAS];
            size_t v = 0;
            int ok = c.status == CHUTE_OK;
            int peak = ok && res.f_max_cause >= 0;
            values[v++] = peak ? res.f_max_n : NAN;
            values[v++] = peak ? (double)res.f_max_cause : NAN;
            values[v++] = peak ? res.t_f_max_s : NAN;
            values[v++] = ok ? res.altitude_loss_m : NAN;
            values[v++] = ok && (c.st.have & CHUTE_HAVE_T_DT) ? res.angle_line_stretch_rad : NAN;
            values[v++] = ok && res.opens_above_ground ? res.angle_open_rad : NAN;
            for (size_t i = 0; i < chain_stage_count(x.ch); i++) {
                int any = ok && res.peak_tension_n[i] > 0.0;
                values[v++] = any ? res.peak_tension_n[i] : NAN;
                values[v++] = any ? res.t_peak_tension_s[i] : NAN;
            }
            for (size_t w = 0; w < n_reef; w++) {
                int any = ok && w < res.n_reef_windows && res.reef_peak_n[w] > 0.0;
                values[v++] = any ? res.reef_peak_n[w] : NAN;
                values[v++] = any ? res.reef_t_s[w] : NAN;
                if (w + 1 < n_reef)
                    values[v++] = ok && w + 1 < res.n_reef_windows ? res.cut_tension_n[w] : NAN;
            }
            values[v++] = ok ? res.opens_above_ground : NAN;
            c.extra = values;
            char name[96], msg[1400];
            report_case_name(name, sizeof name, o->units, &c);
            if (!ok) {
                failed = 1;
                snprintf(msg, sizeof msg, "chuteperf: %s: case %s: %s", x.cs->path, name,
                         c.error);
                print_error(msg);
            } else if (!res.opens_above_ground) {
                snprintf(msg, sizeof msg, "%s: case %s: the canopy is not open before the load "
                                          "reaches the ground",
                         x.cs->path, name);
                warn_print(stderr, o->units, msg);
            }
            report_case_row(r, &c);
        }
        sim_workspace_free(so.ws);
        report_system_end(r);
        report_end(r);
        r = NULL;
        /* The history of a failed case is not kept (it would stop part way);
         * one that cannot be written leaves the report unwritten too. */
        if (hist && failed) {
            fputs("chuteperf: simulate: the case failed: no history is written\n", stderr);
            output_drop(hist);
            hist = NULL;
        }
        if (rc == CLI_OK)
            rc = outputs_commit(&os);
        if (rc == CLI_OK && failed)
            rc = CLI_CASE_FAILED;
    }
    report_end(r);
    outputs_abort(&os);
    one_close(&x);
    return rc;
}

/* --simulate: the case of --altitude and --speed simulated into c, its
 * events (kept in *events, SIM_EVENTS of them) c's; with rows, the history
 * in the output's units (malloc'd).  CLI_OK, or an exit status (said). */
int one_simulated(const options *o, one_system *x, report_case *c, chute_event *events,
                  char **rows)
{
    char err[2048];
    if (sim_check(x->ch, err, sizeof err) != 0) {
        char msg[2400];
        snprintf(msg, sizeof msg, "chuteperf: %s: --simulate: %s", x->cs->path, err);
        print_error(msg);
        return CLI_BAD_INPUT;
    }
    int rc = one_case_conditions(o, x, c);
    if (rc != CLI_OK)
        return rc;
    sim_model_warnings(x->cs, stderr);
    static sim_result res; /* its events' names live on in it, for c */
    size_t len = 0;
    FILE *h = rows ? open_memstream(rows, &len) : NULL;
    if (rows && !h) {
        fputs("chuteperf: out of memory\n", stderr);
        return CLI_IO_ERROR;
    }
    sim_history_csv hrows = {h, o->units};
    sim_options so = {.rel_tol = o->tolerance, .abs_tol = o->tolerance * 10.0,
                      .history = h ? sim_history_row : NULL, .history_ctx = &hrows,
                      .gravity_ms2 = NAN, .max_steps = o->max_steps};
    c->status = sim_case(x->ch, x->cs, c->release_altitude_m, c->landing_altitude_m, c->v0_ms,
                         &so, &res, c->error, sizeof c->error);
    if (h)
        fclose(h);
    memcpy(&c->st, &res.st, sizeof c->st);
    margin_compute_peak(x->cs, NULL, &c->st, c->status == CHUTE_OK ? res.f_max_n : NAN,
                        &c->margin);
    c->ch = NULL; /* not the chain's events: the simulation's */
    sim_events(&res, events);
    c->events = events;
    c->n_events = res.n_events;
    sim_dropped_warning(x->cs->path, o->units, c, &res);
    if (c->status != CHUTE_OK) {
        char name[96], msg[1400];
        report_case_name(name, sizeof name, o->units, c);
        snprintf(msg, sizeof msg, "chuteperf: %s: case %s: %s", x->cs->path, name, c->error);
        print_error(msg);
    }
    return CLI_OK;
}

int cmd_timeline(const options *o, const char *file)
{
    one_system x;
    int rc = one_open(o, file, &x);
    if (rc != CLI_OK)
        return rc;
    report_case c;
    output *out = NULL;
    outputs os = {0};
    char *inputs[] = {(char *)file};
    chute_event events[SIM_EVENTS];
    if (o->simulate) {
        memset(&c, 0, sizeof c);
        rc = one_simulated(o, &x, &c, events, NULL);
    } else {
        rc = one_case(o, &x, &c);
    }
    if (rc == CLI_OK)
        rc = open_output(o, inputs, 1, x.ld, &os, &out);
    if (rc == CLI_OK) {
        report_timeline(output_stream(out), o->format, o->units, x.cs, &c);
        rc = outputs_commit(&os);
        if (rc == CLI_OK && c.status != CHUTE_OK)
            rc = CLI_CASE_FAILED;
    }
    one_close(&x);
    return rc;
}
