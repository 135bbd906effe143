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

/* One simulate run: its system, report and simulation options, and what
 * its cases found. */
typedef struct sim_run {
    const options *o;
    one_system *x;
    report *r;
    sim_options so;
    size_t n_cols; /* the chain's declared results */
    size_t n_reef; /* the reefed stages' columns: the first case's */
    int failed;    /* some case failed */
} sim_run;

/* The cases, and the options that make them: the file's grid, or the one of
 * --altitude and --speed (its conditions in *first): CLI_OK, or
 * CLI_BAD_INPUT (said). */
static int simulate_cases_given(const options *o, one_system *x, size_t *n_cases,
                                report_case *first)
{
    char err[2048];
    if (sim_check(x->ch, err, sizeof err) != 0) {
        char msg[2400];
        snprintf(msg, sizeof msg, "chuteperf: %s: simulate: %s", x->cs->path, err);
        print_error(msg);
        return CLI_BAD_INPUT;
    }
    /* the cases: the file's grid, or the one of --altitude and --speed */
    *n_cases = (o->altitude || o->speed) ? 1 : config_case_count(x->cs);
    if ((o->altitude || o->speed) && cli_one_case_conditions(o, x, first) != CLI_OK)
        return CLI_BAD_INPUT;
    if (o->history && *n_cases != 1) {
        fprintf(stderr, "chuteperf: simulate: --history writes the history of one case, and "
                        "the file has %zu: give --altitude H and --speed V\nTry 'chuteperf "
                        "--help'.\n", *n_cases);
        return CLI_BAD_INPUT;
    }
    return CLI_OK;
}

/* The report of simulate into f, with the declared results of the chain
 * (*n_cols, as its closed form gives them): NULL when out of memory. */
static report *simulate_report_begin(const options *o, const chain *ch, FILE *f,
                                     size_t *n_cols)
{
    /* the declared results of the chain, as its closed form gives them */
    report_column *cols = NULL;
    *n_cols = report_columns_add(&cols, 0, ch);
    report *r = report_begin(f, stderr, o->format, o->units, cols, *n_cols);
    free(cols);
    if (r)
        report_set_margin_note(r, *n_cols ? "MS F_o: against f_max, the largest line tension of "
                                            "the whole deployment (simulate); the stages' own "
                                            "results are their closed form's, for the case"
                                          : "MS F_o: against f_max, the largest line tension of "
                                            "the whole deployment (simulate)");
    return r;
}

/* The report's columns, set by the first case, and the system begun:
 * CLI_OK, or CLI_IO_ERROR (said). */
static int simulate_columns(sim_run *s, const report_case *c, const sim_result *res)
{
    /* the reefed stages of the first case (its cutters) set the
     * columns; the simulation's quantities, then the system */
    report_extra extras[SIM_EXTRAS];
    s->n_reef = c->status == CHUTE_OK && res->n_reef_windows > 1 ? res->n_reef_windows : 0;
    size_t n_extras = sim_extras(s->x->ch, s->n_reef, extras, SIM_EXTRAS);
    if (report_set_extras(s->r, extras, n_extras) != 0) {
        fputs("chuteperf: out of memory\n", stderr);
        return CLI_IO_ERROR;
    }
    report_system_begin(s->r, s->x->cs, s->x->ch);
    return CLI_OK;
}

/* The simulated quantities of case c into values, in sim_extras' order
 * (NaN where the case has none). */
static void sim_values(const chain *ch, size_t n_reef, const report_case *c,
                       const sim_result *res, double *values)
{
    size_t v = 0;
    int ok = c->status == CHUTE_OK;
    int peak = ok && res->f_max_cause >= 0;
    values[v++] = peak ? res->f_max_n : NAN;
    values[v++] = peak ? (double)res->f_max_cause : NAN;
    values[v++] = peak ? res->t_f_max_s : NAN;
    values[v++] = ok ? res->altitude_loss_m : NAN;
    values[v++] = ok && (c->st.have & CHUTE_HAVE_T_DT) ? res->angle_line_stretch_rad : NAN;
    values[v++] = ok && res->opens_above_ground ? res->angle_open_rad : NAN;
    for (size_t i = 0; i < chain_stage_count(ch); i++) {
        int any = ok && res->peak_tension_n[i] > 0.0;
        values[v++] = any ? res->peak_tension_n[i] : NAN;
        values[v++] = any ? res->t_peak_tension_s[i] : NAN;
    }
    for (size_t w = 0; w < n_reef; w++) {
        int any = ok && w < res->n_reef_windows && res->reef_peak_n[w] > 0.0;
        values[v++] = any ? res->reef_peak_n[w] : NAN;
        values[v++] = any ? res->reef_t_s[w] : NAN;
        if (w + 1 < n_reef)
            values[v++] = ok && w + 1 < res->n_reef_windows ? res->cut_tension_n[w] : NAN;
    }
    values[v++] = ok ? res->opens_above_ground : NAN;
}

/* A failed case (said, counted) or a canopy not open before the ground. */
static void simulate_said(sim_run *s, const report_case *c, const sim_result *res)
{
    const char *path = s->x->cs->path;
    char name[96], msg[1400];
    report_case_name(name, sizeof name, s->o->units, c);
    if (c->status != CHUTE_OK) {
        s->failed = 1;
        snprintf(msg, sizeof msg, "chuteperf: %s: case %s: %s", path, name, c->error);
        print_error(msg);
    } else if (!res->opens_above_ground) {
        snprintf(msg, sizeof msg, "%s: case %s: the canopy is not open before the load "
                                  "reaches the ground",
                 path, name);
        warn_print(stderr, s->o->units, msg);
    }
}

/* Case k (or the one of --altitude and --speed, *first) simulated and
 * written, the first setting the columns: CLI_OK, or CLI_IO_ERROR (said). */
static int simulate_case(sim_run *s, size_t k, const report_case *first)
{
    const options *o = s->o;
    one_system *x = s->x;
    report_case c;
    memset(&c, 0, sizeof c);
    if (o->altitude || o->speed) {
        c.release_altitude_m = first->release_altitude_m;
        c.landing_altitude_m = first->landing_altitude_m;
        c.v0_ms = first->v0_ms;
    } else {
        config_case_at(x->cs, k, &c.release_altitude_m, &c.landing_altitude_m, &c.v0_ms);
    }
    /* the closed form's declared results for the case, kept around
     * the simulation (whose hand-over runs the chain again) */
    chute_state closed;
    char cerr[512];
    chain_declared_saved kept;
    if (s->n_cols)
        chain_run(x->ch, c.release_altitude_m, c.landing_altitude_m, c.v0_ms, &closed,
                  cerr, sizeof cerr);
    chain_declared_keep(x->ch, &kept);
    static sim_result res;
    c.status = sim_case(x->ch, x->cs, c.release_altitude_m, c.landing_altitude_m, c.v0_ms,
                        &s->so, &res, c.error, sizeof c.error);
    chain_declared_restore(x->ch, &kept);
    c.ch = x->ch;
    memcpy(&c.st, &res.st, sizeof c.st);
    margin_compute_peak(x->cs, x->ch, &c.st, c.status == CHUTE_OK ? res.f_max_n : NAN,
                        &c.margin);
    if (k == 0 && simulate_columns(s, &c, &res) != CLI_OK)
        return CLI_IO_ERROR;
    chute_event events[SIM_EVENTS];
    sim_events(&res, events);
    c.events = events;
    c.n_events = res.n_events;
    sim_dropped_warning(x->cs->path, o->units, &c, &res);
    double values[SIM_EXTRAS];
    sim_values(x->ch, s->n_reef, &c, &res, values);
    c.extra = values;
    simulate_said(s, &c, &res);
    report_case_row(s->r, &c);
    return CLI_OK;
}

/* Every case simulated into the report (ended here) and the history, the
 * outputs committed: the exit status. */
static int simulate_cases(sim_run *s, size_t n_cases, const report_case *first, outputs *os,
                          output *hist)
{
    const options *o = s->o;
    int rc = CLI_OK;
    sim_model_warnings(s->x->cs, stderr);
    sim_history_csv rows = {hist ? output_stream(hist) : NULL, o->units};
    s->so = (sim_options){.rel_tol = o->tolerance, .abs_tol = o->tolerance * 10.0,
                          .history = hist ? sim_history_row : NULL, .history_ctx = &rows,
                          .gravity_ms2 = NAN, .ws = sim_workspace_new(),
                          .max_steps = o->max_steps};
    if (hist)
        sim_history_header(rows.f, o->units);
    for (size_t k = 0; k < n_cases && rc == CLI_OK; k++)
        rc = simulate_case(s, k, first);
    sim_workspace_free(s->so.ws);
    report_system_end(s->r);
    report_end(s->r);
    s->r = NULL;
    /* The history of a failed case is not kept (it would stop part way);
     * one that cannot be written leaves the report unwritten too. */
    if (hist && s->failed) {
        fputs("chuteperf: simulate: the case failed: no history is written\n", stderr);
        output_drop(hist);
    }
    if (rc == CLI_OK)
        rc = outputs_commit(os);
    if (rc == CLI_OK && s->failed)
        rc = CLI_CASE_FAILED;
    return rc;
}

int cmd_simulate(const options *o, const char *file)
{
    if ((o->altitude || o->speed) && (o->altitudes || o->speeds)) {
        fputs("chuteperf: simulate: give either --altitude and --speed (one case) or "
              "--altitudes and --speeds (a grid), not both\nTry 'chuteperf --help'.\n",
              stderr);
        return CLI_BAD_INPUT;
    }
    one_system x;
    int rc = one_open(o, file, &x);
    if (rc != CLI_OK)
        return rc;
    size_t n_cases;
    report_case first;
    if (simulate_cases_given(o, &x, &n_cases, &first) != CLI_OK) {
        one_close(&x);
        return CLI_BAD_INPUT;
    }
    output *out = NULL, *hist = NULL;
    outputs os = {0};
    char *inputs[] = {(char *)file};
    rc = open_output(o, inputs, 1, x.ld, &os, &out);
    if (rc == CLI_OK && o->history)
        rc = outputs_add(&os, "--history", o->history, &hist);
    sim_run s = {.o = o, .x = &x};
    if (rc == CLI_OK && !(s.r = simulate_report_begin(o, x.ch, output_stream(out), &s.n_cols))) {
        fputs("chuteperf: out of memory\n", stderr);
        rc = CLI_IO_ERROR;
    }
    if (rc == CLI_OK)
        rc = simulate_cases(&s, n_cases, &first, &os, hist);
    report_end(s.r);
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
    int rc = cli_one_case_conditions(o, x, c);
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
        rc = cli_one_case(o, &x, &c);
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
