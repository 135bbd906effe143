/* sweep: one system over the values of --vary's keys, one variant at a
 * time. */
#include "cli/cli_internal.h"

/* Standard input, read whole once: a sweep reads its system once per
 * variant.  Returns the text (NUL-ended, *len bytes), or NULL. */
char *slurp_stdin(size_t *len)
{
    size_t cap = 65536, n = 0;
    char *buf = malloc(cap);
    while (buf) {
        size_t got = fread(buf + n, 1, cap - n - 1, stdin);
        n += got;
        if (got == 0)
            break;
        if (n + 1 == cap) {
            if (cap > ((size_t)CONFIG_MAX_TEXT + (size_t)CONFIG_MAX_LINE) * 2) {
                fputs("chuteperf: <stdin>: more than a system file holds\n", stderr);
                free(buf);
                return NULL;
            }
            char *more = realloc(buf, cap * 2);
            if (!more)
                free(buf);
            buf = more;
            cap *= 2;
        }
    }
    if (buf) {
        buf[n] = '\0';
        *len = n;
    }
    return buf;
}

/* Every --vary against the base system, into ax[0..*n-1] (freed by the
 * caller, *n of them parsed), and the variants they make (*total, at most
 * SWEEP_MAX_VARIANTS).  Returns CLI_OK, or CLI_BAD_INPUT said on stderr. */
int parse_axes(const options *o, units *u, config_system *base, sweep_axis *ax,
               size_t *n, size_t *total)
{
    *total = 1;
    for (size_t k = 0; k < o->n_vary; k++) {
        char msg[1024];
        if (sweep_axis_parse(&ax[k], o->vary[k], u, base, msg, sizeof msg) != 0) {
            fputs("chuteperf: --vary '", stderr);
            text_fputs_clean(o->vary[k], stderr);
            fputs("': ", stderr);
            print_error(msg);
            return CLI_BAD_INPUT;
        }
        (*n)++;
        for (size_t j = 0; j < k; j++)
            if (!strcmp(ax[j].target.section, ax[k].target.section) &&
                !strcmp(ax[j].target.key, ax[k].target.key)) {
                fprintf(stderr, "chuteperf: --vary: %s.%s is varied twice\n",
                        ax[k].target.section, ax[k].target.key);
                return CLI_BAD_INPUT;
            }
        if (*total > SWEEP_MAX_VARIANTS / ax[k].n) {
            fprintf(stderr, "chuteperf: more than %d variants\n", SWEEP_MAX_VARIANTS);
            return CLI_BAD_INPUT;
        }
        *total *= ax[k].n;
    }
    return CLI_OK;
}

/* One variant of a sweep: the system with the --set values and the
 * variant's, its chain, and the varied keys' values (SI). */
int sweep_variant(const options *o, const char *file, const char *text, size_t text_len,
                  const sweep_axis *ax, size_t n_ax, size_t v, units *u, loader *ld,
                  config_set *sets, config_system **cs, chain **ch, double *values)
{
    char err[4400];
    *cs = NULL;
    *ch = NULL;
    size_t idx = v;
    for (size_t k = n_ax; k-- > 0;) {
        sets[o->n_sets + k] = (config_set){ax[k].texts[idx % ax[k].n], "--vary"};
        idx /= ax[k].n;
    }
    size_t n_sets = o->n_sets + n_ax;
    if (text) {
        FILE *f = fmemopen((void *)text, text_len ? text_len : 1, "r");
        if (!f)
            return CLI_IO_ERROR;
        *cs = config_load_with(stdin_name, f, sets, n_sets, u, ld, err, sizeof err);
        fclose(f);
    } else {
        *cs = config_load_with(file, NULL, sets, n_sets, u, ld, err, sizeof err);
    }
    if (!*cs || override_conditions(o, u, *cs) != 0 ||
        !(*ch = chain_new(*cs, err, sizeof err))) {
        if (!*cs || !*ch)
            print_error(err);
        return CLI_BAD_INPUT;
    }
    if (v == 0)
        chain_warn_unread(*ch, stderr); /* once, for the first variant */
    settle_speeds(*cs, *ch, v == 0 && o->speeds); /* warned once, for the first variant */
    for (size_t k = 0; k < n_ax; k++) {
        config_target t = {0};
        char msg[512];
        if (config_find_target(*cs, ax[k].spec, strcspn(ax[k].spec, "="), &t, msg, sizeof msg))
            return CLI_BAD_INPUT;
        values[k] = t.param->kind == CHUTE_PARAM_INT ? (double)*(int *)t.field
                                                     : *(double *)t.field;
    }
    return CLI_OK;
}

/* What one sweep reads once and goes through variant by variant. */
typedef struct sweep_run {
    const options *o;
    const char *file;
    char *text; /* standard input, read whole once (NULL: the file) */
    size_t text_len;
    units *u;
    loader *ld;
    sweep_axis *ax;
    size_t n_ax, total; /* the axes parsed, the variants they make */
    config_set *sets;   /* the --set values, then a --vary's per axis */
    double *values;     /* the varied keys' values of the variant (SI) */
} sweep_run;

/* The base system, the file's with the --set values, read once (standard
 * input kept in s->text for every variant): CLI_OK, or CLI_BAD_INPUT said. */
static int sweep_base(sweep_run *s, config_system **base)
{
    char err[4400];
    const options *o = s->o;
    if (!strcmp(s->file, "-") && !(s->text = slurp_stdin(&s->text_len)))
        return CLI_BAD_INPUT;
    if (s->text) {
        FILE *f = fmemopen(s->text, s->text_len ? s->text_len : 1, "r");
        *base = f ? config_load_with(stdin_name, f, o->sets, o->n_sets, s->u, s->ld, err,
                                     sizeof err)
                  : NULL;
        if (f)
            fclose(f);
    } else {
        *base = load_system(o, s->file, s->u, s->ld, err, sizeof err);
    }
    if (!*base) {
        print_error(err);
        return CLI_BAD_INPUT;
    }
    return CLI_OK;
}

/* The report's columns of the varied keys, one per axis. */
static void sweep_inputs(const sweep_axis *ax, size_t n_ax, report_input *in)
{
    for (size_t k = 0; k < n_ax; k++) {
        snprintf(in[k].key, sizeof in[k].key, "%s.%s", ax[k].target.section, ax[k].target.key);
        snprintf(in[k].name, sizeof in[k].name, "%s_%s", ax[k].target.section,
                 ax[k].target.key);
        in[k].dim = ax[k].target.param->dim;
        in[k].temperature = config_param_is_temperature(ax[k].target.param);
        in[k].angle = config_param_is_angle(ax[k].target.param);
    }
}

static int sweep_run_variant(const sweep_run *s, size_t v, config_system **cs, chain **ch)
{
    return sweep_variant(s->o, s->file, s->text, s->text_len, s->ax, s->n_ax, v, s->u, s->ld,
                         s->sets, cs, ch, s->values);
}

/* Every variant is valid before any is printed: CLI_OK, and the declared
 * results of them all in *cols (*n_cols), or the first variant's failure. */
static int sweep_check_variants(const sweep_run *s, report_column **cols, size_t *n_cols)
{
    for (size_t v = 0; v < s->total; v++) {
        config_system *cs;
        chain *ch;
        int rc = sweep_run_variant(s, v, &cs, &ch);
        if (rc == CLI_OK)
            *n_cols = report_columns_add(cols, *n_cols, ch);
        chain_free(ch);
        config_free(cs);
        if (rc != CLI_OK)
            return rc;
    }
    return CLI_OK;
}

/* Every case of one variant's system, as run prints them, counted in
 * *n_swept. */
static void sweep_variant_cases(const options *o, report *r, const config_system *cs,
                                chain *ch, outside_count *outside, size_t *n_swept,
                                int *status)
{
    report_system_begin(r, cs, ch);
    size_t n = config_case_count(cs);
    for (size_t k = 0; k < n; k++) {
        report_case c;
        config_case_at(cs, k, &c.release_altitude_m, &c.landing_altitude_m, &c.v0_ms);
        compute_case(o, cs, ch, &c);
        if (c.status != CHUTE_OK)
            *status = CLI_CASE_FAILED;
        double indicators[CLOSED_FORM_EXTRAS + LANDING_EXTRAS];
        char note[700];
        case_validity(o, cs, ch, &c, indicators, note, sizeof note, outside);
        c.extra = indicators;
        /* where the file has a wind, the landing's (a variant's as the base's) */
        if (cs->wind) {
            cli_case_landing(o, cs, ch, &c, indicators, CLOSED_FORM_EXTRAS,
                             CLOSED_FORM_EXTRAS + LANDING_EXTRAS);
            if (c.status != CHUTE_OK)
                *status = CLI_CASE_FAILED;
        }
        report_case_row(r, &c);
        (*n_swept)++;
    }
    report_system_end(r);
}

/* Every variant's cases into the report (ended here), the warning of those
 * outside the closed form's range after them (a failed case sets *status to
 * CLI_CASE_FAILED): CLI_OK, or the status of a variant that no longer
 * reads. */
static int sweep_report(const sweep_run *s, report *r, const config_system *base, int *status)
{
    outside_count outside = {0};
    size_t n_swept = 0;
    for (size_t v = 0; v < s->total; v++) {
        config_system *cs;
        chain *ch;
        int rc = sweep_run_variant(s, v, &cs, &ch);
        if (rc == CLI_OK) {
            report_variant(r, s->values);
            sweep_variant_cases(s->o, r, cs, ch, &outside, &n_swept, status);
        }
        chain_free(ch);
        config_free(cs);
        if (rc != CLI_OK) { /* the files changed under the sweep */
            report_end(r);
            return rc;
        }
    }
    report_end(r);
    if (base)
        warn_outside(base, &outside, n_swept);
    return CLI_OK;
}

/* sweep FILE --vary ...: every variant (the full factorial of the axes, the
 * first the slowest), each with every case of the file's grid, as run
 * prints them, with a column per varied key.  Every variant is read and its
 * chain made before anything is printed. */
int cmd_sweep(const options *o, const char *file)
{
    if (o->n_vary == 0) {
        fputs("chuteperf: sweep: give at least one --vary 'section.key=FROM:TO:STEP' (or "
              "='V1, V2, ...')\nTry 'chuteperf --help'.\n", stderr);
        return CLI_BAD_INPUT;
    }
    session ses;
    if (session_open(&ses) != CLI_OK)
        return CLI_BAD_INPUT;
    int status = CLI_OK;
    sweep_run s = {.o = o, .file = file, .u = ses.u, .ld = ses.ld, .total = 1,
                   .ax = calloc(o->n_vary, sizeof *s.ax),
                   .sets = calloc(o->n_sets + o->n_vary, sizeof *s.sets),
                   .values = calloc(o->n_vary, sizeof *s.values)};
    report_input *in = calloc(o->n_vary, sizeof *in);
    report_column *cols = NULL;
    size_t n_cols = 0;
    config_system *base = NULL;
    output *out = NULL;
    outputs os = {0};
    if (!s.ld || !s.ax || !s.sets || !in || !s.values) {
        status = s.ld ? CLI_IO_ERROR : CLI_BAD_INPUT;
        goto done;
    }
    memcpy(s.sets, o->sets, o->n_sets * sizeof *s.sets);
    if ((status = sweep_base(&s, &base)) != CLI_OK ||
        (status = parse_axes(o, s.u, base, s.ax, &s.n_ax, &s.total)) != CLI_OK)
        goto done;
    sweep_inputs(s.ax, s.n_ax, in);
    if ((status = sweep_check_variants(&s, &cols, &n_cols)) != CLI_OK)
        goto done;
    char *inputs[] = {(char *)file};
    status = open_output(o, inputs, 1, s.ld, &os, &out);
    if (status != CLI_OK)
        goto done;
    report *r = report_begin_inputs(output_stream(out), stderr, o->format, o->units, cols,
                                    n_cols, in, s.n_ax);
    report_extra extras[CLOSED_FORM_EXTRAS + LANDING_EXTRAS];
    memcpy(extras, closed_form_extras, sizeof closed_form_extras);
    memcpy(extras + CLOSED_FORM_EXTRAS, landing_extras, sizeof landing_extras);
    if (!r || report_set_extras(r, extras, CLOSED_FORM_EXTRAS +
                                               (base->wind ? LANDING_EXTRAS : 0)) != 0) {
        report_end(r);
        status = CLI_IO_ERROR;
        goto done;
    }
    int rc = sweep_report(&s, r, base, &status);
    if (rc != CLI_OK) {
        status = rc;
        goto done;
    }
    if ((rc = outputs_commit(&os)) != CLI_OK)
        status = rc;
done:
    outputs_abort(&os);
    for (size_t k = 0; k < s.n_ax; k++)
        sweep_axis_free(&s.ax[k]);
    config_free(base);
    free(cols);
    free(s.values);
    free(in);
    free(s.sets);
    free(s.ax);
    free(s.text);
    session_close(&ses);
    return status;
}
