/* What the commands share: outputs, loading, the conditions the command
 * line overrides, the cases' checks and warnings (cli/cli_internal.h). */
#include "cli/cli_internal.h"

/* 1 if s is a plain decimal number: blanks, a sign, digits with at most one
 * '.', an exponent e[+-]digits, blanks; never strtod's hexadecimal, inf or
 * nan. */
int plain_decimal(const char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    if (*s == '+' || *s == '-')
        s++;
    int digits = 0, dot = 0;
    for (; (*s >= '0' && *s <= '9') || *s == '.'; s++) {
        if (*s == '.' && dot++)
            return 0;
        digits += *s != '.';
    }
    if (!digits)
        return 0;
    if (*s == 'e' || *s == 'E') {
        s++;
        if (*s == '+' || *s == '-')
            s++;
        if (!(*s >= '0' && *s <= '9'))
            return 0;
        while (*s >= '0' && *s <= '9')
            s++;
    }
    while (*s == ' ' || *s == '\t')
        s++;
    return *s == '\0';
}

/* The name standard input has in messages ("run -"). */
const char stdin_name[] = "<stdin>";

/* A name that is a chart's or a script's, not a system file's: the slip of
 * `plot t10.ini t10.svg` without -o. */
int chart_name(const char *name)
{
    static const char *const ext[] = {".svg", ".png", ".gp", ".pdf", ".eps", ".jpg", ".jpeg"};
    const char *dot = strrchr(name, '.');
    for (size_t i = 0; dot && i < sizeof ext / sizeof ext[0]; i++)
        if (strcasecmp(dot, ext[i]) == 0)
            return 1;
    return 0;
}

/* Read a system file ("-": standard input) with the --set values. */
config_system *load_system(const options *o, const char *file, units *u, loader *ld,
                           char *err, size_t errlen)
{
    if (chart_name(file)) {
        snprintf(err, errlen, "'%.300s' is the name of a chart or a script, not of a system file",
                 file);
        return NULL;
    }
    if (strcmp(file, "-") == 0)
        return config_load_with(stdin_name, stdin, o->sets, o->n_sets, u, ld, err, errlen);
    return config_load_with(file, NULL, o->sets, o->n_sets, u, ld, err, errlen);
}

/* An option the command would not use is refused, with the one it takes. */
int refuse_case_options(const options *o, const char *cmd, int one_case)
{
    const char *bad = one_case ? (o->altitudes ? "--altitudes" : o->speeds ? "--speeds" : NULL)
                               : (o->altitude ? "--altitude" : o->speed ? "--speed" : NULL);
    if (!bad)
        return 0;
    if (one_case)
        fprintf(stderr, "chuteperf: %s computes one case: %s is for run; give --altitude H "
                        "and --speed V (\"6500 ft\", \"90 kt\")\n", cmd, bad);
    else
        fprintf(stderr, "chuteperf: %s takes lists: %s is for timeline; give %ss\n", cmd, bad,
                bad);
    fputs("Try 'chuteperf --help'.\n", stderr);
    return -1;
}

int usage_error(const char *fmt, const char *arg)
{
    fputs("chuteperf: ", stderr);
    fprintf(stderr, fmt, arg);
    fputs("\nTry 'chuteperf --help'.\n", stderr);
    return CLI_BAD_INPUT;
}

static char *exe_dir(void)
{
    char buf[4096];
    ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
    if (n <= 0)
        return NULL;
    buf[n] = '\0';
    return strdup(dirname(buf));
}

loader *open_loader(void)
{
    char err[1024];
    char *dir = exe_dir();
    loader *ld = loader_new(dir, err, sizeof err);
    free(dir);
    if (!ld)
        fprintf(stderr, "chuteperf: %s\n", err);
    return ld;
}

int session_open(session *s)
{
    char err[2048];
    s->ld = NULL;
    s->u = units_open(err, sizeof err);
    if (!s->u) {
        fprintf(stderr, "chuteperf: %s\n", err);
        return CLI_BAD_INPUT;
    }
    if (!(s->ld = open_loader())) {
        units_close(s->u);
        s->u = NULL;
        return CLI_BAD_INPUT;
    }
    return CLI_OK;
}

void session_close(session *s)
{
    loader_free(s->ld);
    units_close(s->u);
    s->u = NULL;
    s->ld = NULL;
}

int session_system(const options *o, const session *s, const char *file, config_system **cs,
                   chain **ch)
{
    char err[2048];
    *ch = NULL;
    if (!(*cs = load_system(o, file, s->u, s->ld, err, sizeof err))) {
        print_error(err);
        return CLI_BAD_INPUT;
    }
    if (override_conditions(o, s->u, *cs) != 0)
        return CLI_BAD_INPUT;
    if (!(*ch = chain_new(*cs, err, sizeof err))) {
        print_error(err);
        return CLI_BAD_INPUT;
    }
    chain_warn_unread(*ch, stderr);
    settle_speeds(*cs, *ch, o->speeds != NULL);
    return CLI_OK;
}

/* A message on stderr, cleaned of control characters and bytes that are not
 * UTF-8 (file names from the command line may hold anything). */
void print_error(const char *msg)
{
    text_fputs_clean(msg, stderr);
    fputc('\n', stderr);
}

static int outputs_begin(const options *o, char *const *inputs, size_t n_inputs,
                         const loader *ld, outputs *os)
{
    size_t n_plugins = ld ? loader_file_count(ld) : 0, n = 0;
    os->set = NULL;
    os->inputs = calloc(n_inputs + n_plugins + 2, sizeof *os->inputs);
    if (!os->inputs) {
        fputs("chuteperf: out of memory\n", stderr);
        return CLI_IO_ERROR;
    }
    for (size_t i = 0; i < n_inputs; i++)
        os->inputs[n++] = strcmp(inputs[i], "-") != 0
                              ? inputs[i]
                              : (char *)"/dev/stdin"; /* the file on it, if any */
    for (size_t i = 0; i < n_plugins; i++)
        os->inputs[n++] = (char *)loader_file(ld, i);
    os->inputs[n++] = "/proc/self/exe";
    if (loader_library_file())
        os->inputs[n++] = (char *)loader_library_file();
    os->set = output_set_new(os->inputs, n, o->force ? OUTPUT_FORCE : 0);
    if (!os->set) {
        free(os->inputs);
        os->inputs = NULL;
        fputs("chuteperf: out of memory\n", stderr);
        return CLI_IO_ERROR;
    }
    return CLI_OK;
}

/* One more output: dest of the option `option` (NULL or "-": standard
 * output, as '-' is standard input for a system file). */
int outputs_add(outputs *os, const char *option, const char *dest, output **out)
{
    char err[4400];
    const char *path = dest && strcmp(dest, "-") == 0 ? NULL : dest;
    int rc = output_add(os->set, option, path, out, err, sizeof err);
    if (rc != 0) {
        fputs("chuteperf: ", stderr);
        print_error(err);
    }
    return rc;
}

/* Every output complete: all installed together.  Ends the set. */
int outputs_commit(outputs *os)
{
    char err[4400];
    int rc = output_set_commit(os->set, err, sizeof err);
    os->set = NULL;
    free(os->inputs);
    os->inputs = NULL;
    if (rc != 0) {
        fputs("chuteperf: ", stderr);
        print_error(err);
    }
    return rc;
}

/* Give up: every destination left as it was.  Ends the set (if begun). */
void outputs_abort(outputs *os)
{
    output_set_abort(os->set);
    os->set = NULL;
    free(os->inputs);
    os->inputs = NULL;
}

/* The one output -o of a command. */
int open_output(const options *o, char *const *inputs, size_t n_inputs, const loader *ld,
                outputs *os, output **out)
{
    int rc = outputs_begin(o, inputs, n_inputs, ld, os);
    if (rc == CLI_OK && (rc = outputs_add(os, "-o", o->output, out)) != CLI_OK)
        outputs_abort(os);
    return rc;
}

/* Write a finished buffer (list, describe) to the output. */
int write_buffer(const options *o, const loader *ld, const char *data, size_t len)
{
    outputs os;
    output *out;
    int rc = open_output(o, NULL, 0, ld, &os, &out);
    if (rc != 0)
        return rc;
    fwrite(data, 1, len, output_stream(out));
    return outputs_commit(&os);
}

/* A landing zone that height_above_ground puts below sea level is more
 * likely a slip than a drop zone by the Dead Sea: said once per file (a
 * sweep's variants share it), in the output's units. */
static void warn_below_sea_level(const options *o, const config_system *cs)
{
    static char warned[1024];
    if (!isnan(cs->landing_elevation_m) || !strncmp(warned, cs->path, sizeof warned - 1))
        return;
    double fl = units_out_factor(o->units, CHUTE_DIM_LENGTH);
    const char *ul = units_out_symbol(o->units, CHUTE_DIM_LENGTH);
    for (size_t i = 0; i < cs->n_altitudes; i++) {
        double r = cs->release_altitudes_m[i], landing = r - cs->height_above_ground_m;
        if (!(landing < 0.0))
            continue;
        snprintf(warned, sizeof warned, "%s", cs->path);
        fputs("chuteperf: warning: ", stderr);
        text_fputs_clean(cs->path, stderr);
        fprintf(stderr, ": the release at %.6g %s, %.6g %s above its landing zone ([conditions] "
                        "height_above_ground), puts the landing zone at %.6g %s, below sea level; "
                        "for a drop zone at a fixed elevation give [conditions] "
                        "landing_zone_elevation in place of height_above_ground\n",
                r * fl, ul, cs->height_above_ground_m * fl, ul, landing * fl, ul);
        return;
    }
}

/* Values that parse and lie in their ranges but that a user most likely
 * did not mean (issue 24, item 14), warned about once per file: a canopy
 * loading far outside the shipped systems' (W / S_o from 0.26 lb/ft^2, the
 * T-10, to 0.81, the T-7A and the 28 ft cargo canopy: a factor of 4 either
 * side), and a line elongation above 1 (a fraction: 1.5 is 150 %). */
static void warn_plausible(const options *o, const config_system *cs)
{
    static char warned[1024];
    if (!strncmp(warned, cs->path, sizeof warned - 1))
        return;
    snprintf(warned, sizeof warned, "%s", cs->path);
    const chute_system *sy = &cs->system;
    double fl = units_out_factor(o->units, CHUTE_DIM_LENGTH);
    const char *ul = units_out_symbol(o->units, CHUTE_DIM_LENGTH);
    const double lbft2 = 4.4482216152605 / (0.3048 * 0.3048); /* N/m^2 per lb/ft^2 */
    double d = sy->nominal_diameter_m, s_o = CHUTE_PI * d * d / 4.0;
    double w = sy->load_mass_kg * CHUTE_G0, loading = w / s_o / lbft2;
    const double lo = 0.26 / 4.0, hi = 0.81 * 4.0;
    if (d > 0.0 && sy->load_mass_kg > 0.0 && isfinite(loading) && (loading < lo || loading > hi)) {
        /* the diameter that gives the loading nearest the shipped range */
        double target = loading < lo ? 0.26 : 0.81;
        /* in the output's units: lb/ft^2, or N/m^2 */
        double pa = o->units == UNITS_SI ? lbft2 : 1.0;
        const char *lu = o->units == UNITS_SI ? "N/m^2" : "lb/ft^2";
        double d_typ = sqrt(4.0 * w / (target * lbft2) / CHUTE_PI);
        char msg[900];
        snprintf(msg, sizeof msg,
                 "%s: [canopy] nominal_diameter %.4g %s under a load of %.4g %s is a canopy "
                 "loading W / S_o of %.3g %s, %s the shipped systems' %.3g to %.3g %s "
                 "by more than 4 times (a diameter near %.3g %s would give %.3g %s): check "
                 "the diameter, its unit and [load] weight",
                 cs->path, d * fl, ul, sy->load_mass_kg * units_out_factor(o->units, CHUTE_DIM_MASS),
                 units_out_symbol(o->units, CHUTE_DIM_MASS), loading * pa, lu,
                 loading < lo ? "below" : "above", 0.26 * pa, 0.81 * pa, lu, d_typ * fl, ul,
                 target * pa, lu);
        warn_print(stderr, o->units, msg);
    }
    static const char *const which[] = {"elongation", "riser_elongation"};
    double e[2] = {sy->line_elongation, sy->riser_elongation};
    for (int i = 0; i < 2; i++)
        if (isfinite(e[i]) && e[i] > 1.0) {
            char msg[600];
            snprintf(msg, sizeof msg,
                     "%s: [lines] %s %.4g is %.4g %%: textile lines stretch some 10 to 40 %% at "
                     "their rated strength (did you mean %.4g %%?)",
                     cs->path, which[i], e[i], 100.0 * e[i], e[i]);
            warn_print(stderr, o->units, msg);
        }
}

/* --altitudes / --speeds: a list, or FROM:TO:STEP as --vary takes it,
 * parsed as a list ("cannot" a -1 with the message on stderr). */
static long parse_case_list(const char *option, const char *text, chute_dimension dim,
                            const chute_param *t, units *u, double **v, char *msg, size_t msglen)
{
    char *range = NULL;
    if (strchr(text, ':')) {
        if (!(range = sweep_range_list(text, dim, u, msg, msglen))) {
            fprintf(stderr, "chuteperf: %s: '", option);
            text_fputs_clean(text, stderr);
            fprintf(stderr, "': %s\n", msg);
            return -1;
        }
        text = range;
    }
    long n = config_parse_list_alloc(u, text, dim, t->min, t->max, CONFIG_MAX_ITEMS, v, msg,
                                     msglen);
    free(range);
    if (n < 0)
        fprintf(stderr, "chuteperf: %s: %s\n", option, msg);
    return n;
}

/* Apply --altitudes / --speeds. */
int override_conditions(const options *o, units *u, config_system *cs)
{
    char msg[512];
    const chute_param *t = config_host_table("conditions");
    if (o->altitudes) {
        double *v = NULL;
        long n = parse_case_list("--altitudes", o->altitudes, CHUTE_DIM_LENGTH, &t[0], u, &v,
                                 msg, sizeof msg);
        if (n < 0)
            return -1;
        free(cs->release_altitudes_m);
        cs->release_altitudes_m = v;
        cs->n_altitudes = (size_t)n;
        for (size_t i = 0; i < cs->n_altitudes; i++) {
            double landing;
            if (config_landing(cs, cs->release_altitudes_m[i], &landing, msg, sizeof msg) != 0) {
                fprintf(stderr, "chuteperf: --altitudes: item %zu: %s\n", i + 1, msg);
                return -1;
            }
        }
    }
    if (o->speeds) {
        double *v = NULL;
        long n = parse_case_list("--speeds", o->speeds, CHUTE_DIM_SPEED, &t[2], u, &v, msg,
                                 sizeof msg);
        if (n < 0)
            return -1;
        free(cs->speeds_ms);
        cs->speeds_ms = v;
        cs->n_speeds = (size_t)n;
        cs->speeds_given = 1;
    } else if (o->speed) {
        cs->speeds_given = 1; /* the one case's, --speed */
    } else if (!cs->speeds_given && cs->paired && cs->n_speeds != cs->n_altitudes) {
        /* no speeds (the chain finds its own): one per altitude, as before */
        double *v = malloc(cs->n_altitudes * sizeof *v);
        if (!v)
            return -1;
        for (size_t i = 0; i < cs->n_altitudes; i++)
            v[i] = NAN;
        free(cs->speeds_ms);
        cs->speeds_ms = v;
        cs->n_speeds = cs->n_altitudes;
    }
    if (cs->paired && cs->n_altitudes != cs->n_speeds) {
        fputs("chuteperf: ", stderr);
        text_fputs_clean(cs->path, stderr);
        fprintf(stderr, " pairs altitudes with speeds ([conditions] combine = "
                        "paired): give as many speeds as altitudes (%zu and %zu)\n",
                cs->n_speeds, cs->n_altitudes);
        return -1;
    }
    if ((o->altitudes || o->speeds) && config_check_duplicate_cases(cs, msg, sizeof msg) != 0) {
        fprintf(stderr, "chuteperf: %s: %s\n", o->altitudes ? "--altitudes" : "--speeds", msg);
        return -1;
    }
    warn_below_sea_level(o, cs);
    warn_plausible(o, cs);
    return 0;
}

/* One case through the chain, its margins, and its failure on stderr. */
void compute_case(const options *o, const config_system *cs, chain *ch,
                  report_case *c)
{
    c->extra = NULL;  /* the chain's events, no extra quantities */
    c->events = NULL;
    c->n_events = 0;
    c->note = NULL;
    c->status = chain_run(ch, c->release_altitude_m, c->landing_altitude_m, c->v0_ms, &c->st,
                          c->error, sizeof c->error);
    /* an opening the load cannot finish above the landing zone */
    if (c->status == CHUTE_OK && validity_check_ground(cs, ch, &c->st, c->error,
                                                       sizeof c->error) != 0) {
        c->status = CHUTE_ERR_PHYSICS;
        c->st.have = 0; /* a failed case shows no numbers */
    }
    c->ch = ch;
    margin_compute(cs, ch, &c->st, &c->margin);
    size_t n_warn = 0, dropped = 0;
    const char *w;
    for (size_t i = 0; (w = chain_warning(ch, i, &n_warn, &dropped)) != NULL; i++) {
        char name[96], msg[1200];
        report_case_name(name, sizeof name, o->units, c);
        snprintf(msg, sizeof msg, "%s: case %s: %s", cs->path, name, w);
        warn_print(stderr, o->units, msg);
    }
    if (dropped) {
        char name[96], msg[600];
        report_case_name(name, sizeof name, o->units, c);
        snprintf(msg, sizeof msg, "%s: case %s: %zu more warnings", cs->path, name, dropped);
        warn_print(stderr, o->units, msg);
    }
    if (c->status != CHUTE_OK) {
        char name[96], msg[1200];
        warn_units_first(c->error, sizeof c->error, o->units); /* the output's units first */
        report_case_name(name, sizeof name, o->units, c);
        snprintf(msg, sizeof msg, "chuteperf: %s: case %s: %s", cs->path, name, c->error);
        print_error(msg);
    }
}

/* The closed form's indicators of its own range (validity.h), as run's and
 * sweep's trailing columns: CLOSED_FORM_EXTRAS of them. */
#define CF(n) .name = n, .dim = CHUTE_DIM_NONE, .table_hide = 1, .trailing = 1, .group = "closed_form"
const report_extra closed_form_extras[CLOSED_FORM_EXTRAS] = {
    {CF("froude_number")},
    {CF("gravity_speed_change")},
    {CF("f_o_over_weight")},
    {CF("closed_form_valid"), .yes_no = 1},
    {CF("closed_form_reason"), .labels = validity_reason_ids}};
#undef CF

/* Case c's indicators into values[0..CLOSED_FORM_EXTRAS - 1], the table's
 * note under it into note (c->note where outside the range), counted. */
void case_validity(const options *o, const config_system *cs, const chain *ch,
                   report_case *c, double *values, char *note, size_t note_len,
                   outside_count *out)
{
    for (int k = 0; k < CLOSED_FORM_EXTRAS; k++)
        values[k] = NAN;
    c->note = NULL;
    if (c->status != CHUTE_OK)
        return;
    validity va;
    validity_assess(cs, ch, &c->st, &va);
    values[0] = va.froude;
    values[1] = va.gravity_change;
    values[2] = va.f_o_over_weight;
    if (va.assessed) {
        values[3] = va.reasons == 0;
        values[4] = (double)va.reasons;
    }
    if (!va.reasons)
        return;
    char why[600];
    validity_describe(&va, why, sizeof why);
    snprintf(note, note_len, "closed form outside its range: %s", why);
    c->note = note;
    if (out->n++ == 0) {
        report_case_name(out->first, sizeof out->first, o->units, c);
        snprintf(out->why, sizeof out->why, "%s", why);
    }
}

/* The warning, once per system, that some of its cases lie outside the
 * closed form's range. */
void warn_outside(const config_system *cs, const outside_count *out, size_t n_cases)
{
    if (!out->n)
        return;
    char msg[1600];
    snprintf(msg, sizeof msg,
             "chuteperf: warning: %s: %zu of %zu cases lie outside the range where the closed "
             "form holds (closed_form_valid = no), case %s first: %s; check them with "
             "`chuteperf simulate` or `run --ground-check` (docs/simulation.md)",
             cs->path, out->n, n_cases, out->first, out->why);
    print_error(msg); /* (once per system: no tally) */
}

/* --ground-check: the altitude lost to full open and whether the canopy
 * opens above the ground, from a simulation of the case c, into values[0]
 * and values[1]; CHUTE_OK, or the failing status with why in err.  Nothing
 * is printed: the case's own closed form, run after it, says first. */
int ground_check_case(const options *o, const config_system *cs, chain *ch,
                      sim_workspace *ws, const report_case *c, double values[2],
                      char *err, size_t errlen)
{
    static sim_result res; /* large; one case at a time */
    sim_options so = {.rel_tol = o->tolerance, .abs_tol = o->tolerance * 10.0,
                      .gravity_ms2 = NAN, .ws = ws, .max_steps = o->max_steps};
    int rc = sim_case(ch, cs, c->release_altitude_m, c->landing_altitude_m, c->v0_ms, &so, &res,
                      err, errlen);
    if (rc != CHUTE_OK)
        return rc;
    values[0] = res.altitude_loss_m;
    values[1] = res.opens_above_ground;
    return CHUTE_OK;
}

/* Where no stage of the chain reads the launch speed (a free fall's own
 * terminal velocity), each altitude is one case, whatever speeds the file
 * or --speeds gives (warned about): not one row per ignored speed. */
void settle_speeds(config_system *cs, const chain *ch, int warn_option)
{
    if (chain_inputs(ch) & CHUTE_INPUT_SPEED)
        return;
    if (warn_option)
        fprintf(stderr, "chuteperf: warning: --speeds is ignored: no stage of the chain reads "
                        "the launch speed\n");
    /* paired: one per altitude already (each its file's speed, v0_input);
     * one speed: one case per altitude too */
    if (cs->paired || cs->n_speeds <= 1)
        return;
    size_t n = 1;
    double *v = malloc(n * sizeof *v);
    if (!v)
        return; /* (the cases stay as given) */
    for (size_t i = 0; i < n; i++)
        v[i] = NAN;
    free(cs->speeds_ms);
    cs->speeds_ms = v;
    cs->n_speeds = n;
}

/* Two names of one file: the same name, or the same device and inode ('-'
 * is standard input, and the file on it, if any). */
static int stat_input(const char *name, struct stat *st)
{
    return strcmp(name, "-") == 0 ? fstat(0, st) : stat(name, st);
}

int same_file(const char *a, const char *b)
{
    struct stat sa, sb;
    return strcmp(a, b) == 0 || (stat_input(a, &sa) == 0 && stat_input(b, &sb) == 0 &&
                                 S_ISREG(sa.st_mode) && sa.st_dev == sb.st_dev &&
                                 sa.st_ino == sb.st_ino);
}

/* The smallest margin of a computed case: of its members against F_s and
 * F_o, and of the loads the stages declare (NaN where it has none). */
double case_min_margin(const margin_result *m)
{
    double v[3] = {m->min_f_s, m->min_f_o, m->min_declared}, lo = NAN;
    for (int k = 0; k < 3; k++)
        if (!isnan(v[k]) && (isnan(lo) || v[k] < lo))
            lo = v[k];
    return lo;
}


void one_close(one_system *x)
{
    chain_free(x->ch);
    config_free(x->cs);
    loader_free(x->ld); /* after the chain's instances */
    units_close(x->u);
}

int one_open(const options *o, const char *file, one_system *x)
{
    memset(x, 0, sizeof *x);
    session s;
    if (session_open(&s) != CLI_OK)
        return CLI_BAD_INPUT;
    x->u = s.u;
    x->ld = s.ld;
    if (session_system(o, &s, file, &x->cs, &x->ch) != CLI_OK) {
        one_close(x);
        return CLI_BAD_INPUT;
    }
    if (o->speed && !(chain_inputs(x->ch) & CHUTE_INPUT_SPEED))
        fprintf(stderr, "chuteperf: warning: --speed is ignored: no stage of the chain reads the "
                        "launch speed\n");
    return CLI_OK;
}

/* The case of --altitude and --speed (default: the file's first case),
 * computed. */
int cli_one_case(const options *o, one_system *x, report_case *c)
{
    int rc = cli_one_case_conditions(o, x, c);
    if (rc == CLI_OK)
        compute_case(o, x->cs, x->ch, c);
    return rc;
}

/* The conditions of that case. */
int cli_one_case_conditions(const options *o, one_system *x, report_case *c)
{
    char msg[512];
    const config_system *cs = x->cs;
    memset(c, 0, sizeof *c);
    config_case_at(cs, 0, &c->release_altitude_m, &c->landing_altitude_m, &c->v0_ms);
    /* The same parsing and range checks as the file's lists, one item. */
    const chute_param *t = config_host_table("conditions");
    if (o->altitude) {
        if (config_parse_list(x->u, o->altitude, CHUTE_DIM_LENGTH, t[0].min, t[0].max,
                              &c->release_altitude_m, 1, msg, sizeof msg) < 0) {
            fprintf(stderr, "chuteperf: --altitude: %s\n", msg);
            return CLI_BAD_INPUT;
        }
        if (config_landing(cs, c->release_altitude_m, &c->landing_altitude_m, msg, sizeof msg) !=
            0) {
            fprintf(stderr, "chuteperf: --altitude: %s\n", msg);
            return CLI_BAD_INPUT;
        }
    }
    if (o->speed && config_parse_list(x->u, o->speed, CHUTE_DIM_SPEED, t[2].min, t[2].max,
                                      &c->v0_ms, 1, msg, sizeof msg) < 0) {
        fprintf(stderr, "chuteperf: --speed: %s\n", msg);
        return CLI_BAD_INPUT;
    }
    if (!(chain_inputs(x->ch) & CHUTE_INPUT_SPEED))
        c->v0_ms = NAN; /* (warned in one_open): the chain finds its own */
    return CLI_OK;
}
