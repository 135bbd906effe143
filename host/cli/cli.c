#include "cli/cli_internal.h"

/* The usage (--help): this head, each command's text from the command
 * table, each option's from the option table in the order its `shown`
 * says, then this tail. */
static const char usage_head[] =
    "usage: chuteperf [OPTIONS] COMMAND [ARGS]\n"
    "\n"
    "Transient and steady-state performance of parachute systems by the method of\n"
    "E. L. Haak, AFFDL-TR-66-103 (1966).\n"
    "\n"
    "Commands:\n";
static const char usage_tail[] =
    "\n"
    "Plugins are looked up in CHUTEPERF_PLUGIN_PATH (absolute directories separated\n"
    "by ':'), then next to the executable, then in the installed plugin directory.\n"
    "\n"
    "Exit status: 0 all cases computed; 1 a case failed (the others are printed),\n"
    "or montecarlo --fail-on-sample-error: a sample failed;\n"
    "2 bad usage, system file or plugin (nothing is printed); 3 output not written;\n"
    "4 run --fail-on-negative-margin or --require-margin: all computed, a margin\n"
    "below the bound (1 wins over 4).\n";


/* ---- The options -------------------------------------------------------------
 * One row an option: its name, whether it takes a value, the commands it
 * applies to, and what it does with its value.  The table drives getopt,
 * "given twice" (an option with a value may be given once, but for the
 * lists --set and --vary) and "does not apply to". */

typedef enum { TAKE_STRING, TAKE_FLAG, TAKE_FN } take_kind;
typedef int (*take_fn)(options *o, const char *val, const char *arg);

typedef struct option_def {
    const char *name; /* --name */
    int has_arg;      /* getopt's no_argument, required_argument */
    int many;         /* a list: may be given more than once */
    /* the commands it applies to (" run check "), NULL: every command; and
     * where it comes in the order "does not apply" is checked (1, 2, ...) */
    const char *commands;
    int check;
    take_kind kind;
    size_t field; /* TAKE_STRING: a const char *, TAKE_FLAG: an int of options */
    take_fn take;
    /* its text in the usage, and where it comes there (1, 2, ...; 0: none
     * of its own, another's text names it) */
    int shown;
    const char *help;
} option_def;

/* A value that names a file may not be empty. */
static int take_file(const char *option, const char *val, const char **to)
{
    if (!*val) {
        char msg[64];
        snprintf(msg, sizeof msg, "%s needs a file name", option);
        return usage_error("%s", msg);
    }
    *to = val;
    return CLI_OK;
}

static int take_format(options *o, const char *val, const char *arg)
{
    (void)arg;
    if (!strcmp(val, "table"))
        o->format = REPORT_TABLE;
    else if (!strcmp(val, "csv"))
        o->format = REPORT_CSV;
    else if (!strcmp(val, "json"))
        o->format = REPORT_JSON;
    else {
        const char *meant = suggest_better(
            val, "table", suggest_better(val, "csv", suggest_better(val, "json", NULL)));
        char msg[200];
        snprintf(msg, sizeof msg, "--format: '%.60s' is not one of: table, csv, json%s%s%s", val,
                 meant ? " (did you mean " : "", meant ? meant : "", meant ? "?)" : "");
        return usage_error("%s", msg);
    }
    return CLI_OK;
}

static int take_units(options *o, const char *val, const char *arg)
{
    (void)arg;
    if (!strcmp(val, "imperial")) {
        o->units = UNITS_IMPERIAL;
        return CLI_OK;
    }
    if (!strcmp(val, "si")) {
        o->units = UNITS_SI;
        return CLI_OK;
    }
    /* the likely slip: a name of either system, or a misspelling */
    static const struct {
        const char *word, *means;
    } names[] = {{"metric", "si"},     {"mks", "si"},          {"SI", "si"},
                 {"Si", "si"},         {"international", "si"}, {"us", "imperial"},
                 {"US", "imperial"},   {"english", "imperial"}, {"fps", "imperial"},
                 {"customary", "imperial"}, {"Imperial", "imperial"},
                 {"british", "imperial"}, {"ft", "imperial"}, {"m", "si"}};
    const char *meant = NULL;
    for (size_t i = 0; i < sizeof names / sizeof names[0] && !meant; i++)
        if (strcasecmp(val, names[i].word) == 0)
            meant = names[i].means;
    if (!meant)
        meant = suggest_better(val, "imperial", suggest_better(val, "si", NULL));
    char msg[200];
    if (meant)
        snprintf(msg, sizeof msg, "--units: '%.60s' is not one of: imperial, si (did "
                                  "you mean %s?)", val, meant);
    else
        snprintf(msg, sizeof msg, "--units: '%.60s' is not one of: imperial (ft, "
                                  "ft/s, lbf), si (m, m/s, N)", val);
    return usage_error("%s", msg);
}

static int take_output(options *o, const char *val, const char *arg)
{
    if (!*val)
        return usage_error("%s needs a file name", arg);
    if (val[0] == '=') {
        /* -o=x.csv: the '=' of a long option, on the short one */
        char msg[800];
        snprintf(msg, sizeof msg, "-o '%.200s': a file name that begins with '=': give "
                                  "-o %.200s or --output=%.200s", val, val + 1, val + 1);
        return usage_error("%s", msg);
    }
    o->output = val;
    return CLI_OK;
}

static int take_set(options *o, const char *val, const char *arg)
{
    (void)arg;
    o->sets[o->n_sets++] = (config_set){val, "--set"};
    return CLI_OK;
}

static int take_vary(options *o, const char *val, const char *arg)
{
    (void)arg;
    o->vary[o->n_vary++] = val;
    return CLI_OK;
}

static int take_raw(options *o, const char *val, const char *arg)
{
    (void)arg;
    return take_file("--raw", val, &o->raw);
}

static int take_history(options *o, const char *val, const char *arg)
{
    (void)arg;
    return take_file("--history", val, &o->history);
}

static int take_script(options *o, const char *val, const char *arg)
{
    (void)arg;
    return take_file("--script", val, &o->script);
}

static int take_tolerance(options *o, const char *val, const char *arg)
{
    (void)arg;
    char *end = NULL;
    double tol = strtod(val, &end);
    if (!plain_decimal(val) || end == val || *end || !(tol >= 1e-12 && tol <= 1e-3))
        return usage_error("--tolerance '%s': expected the integrator's relative tolerance, "
                           "a number from 1e-12 to 1e-3 (default 1e-10)", val);
    o->tolerance = tol;
    return CLI_OK;
}

static int take_max_steps(options *o, const char *val, const char *arg)
{
    (void)arg;
    char *end = NULL;
    errno = 0;
    unsigned long long n = strtoull(val, &end, 10);
    if (!(*val >= '0' && *val <= '9') || *end || errno || n < 1000 || n > 1000000000ull)
        return usage_error("--max-steps '%s': expected the simulation's step budget of a "
                           "case, a whole number from 1000 to 1000000000 (default "
                           "1000000)", val);
    o->max_steps = (size_t)n;
    return CLI_OK;
}

static int take_require_margin(options *o, const char *val, const char *arg)
{
    (void)arg;
    char *end = NULL;
    errno = 0;
    double m = strtod(val, &end);
    while (end && (*end == ' ' || *end == '\t'))
        end++;
    if (!plain_decimal(val) || !end || *end || errno || !(m >= -1.0 && m <= 100.0))
        return usage_error("--require-margin: '%s' is not a margin of safety from -1 to "
                           "100 (a plain number: 0.25 for MS >= 0.25)", val);
    o->margin_bound = m;
    o->margin_option = "--require-margin";
    return CLI_OK;
}

/* after the options, with --require-margin */
static int take_nothing(options *o, const char *val, const char *arg)
{
    (void)o, (void)val, (void)arg;
    return CLI_OK;
}

#define CASES " run check timeline plot sweep montecarlo simulate "
#define STRING(f) TAKE_STRING, offsetof(options, f), NULL
#define FLAG(f) TAKE_FLAG, offsetof(options, f), NULL
#define FN(fn) TAKE_FN, 0, fn

/* In getopt's order (an ambiguous prefix names its options in it). */
static const option_def option_table[] = {
    {"format", required_argument, 0, NULL, 0, FN(take_format),
     1,
     "  --format table|csv|json  output format of run, sweep, montecarlo, simulate and\n"
     "                         timeline\n"
     "                         (default: table)\n"},
    {"units", required_argument, 0, NULL, 0, FN(take_units),
     2,
     "  --units imperial|si    output units (default: imperial: ft, ft/s, s, lbf;\n"
     "                         si: m, m/s, s, N)\n"},
    {"output", required_argument, 0, NULL, 0, FN(take_output),
     3,
     "  -o, --output FILE      write the results to FILE instead of standard output;\n"
     "                         a regular FILE is replaced once all is written (also\n"
     "                         when a case failed: its row has the error); a device\n"
     "                         or FIFO is written through; an input file, another\n"
     "                         output of the command, a read-only FILE and a link\n"
     "                         others planted in a sticky directory are refused\n"},
    /* (timeline's and run's say which of the two they take) */
    {"altitudes", required_argument, 0, CASES, 23, STRING(altitudes),
     22,
     "  --altitudes LIST       release altitudes for run, overriding [conditions]\n"
     "                         (e.g. \"6500 ft, 11500 ft\", or FROM:TO:STEP as\n"
     "                         --vary takes it, \"5000 ft:9000 ft:2000 ft\")\n"},
    {"speeds", required_argument, 0, CASES, 24, STRING(speeds),
     23,
     "  --speeds LIST          launch speeds for run, overriding [conditions]\n"
     "                         (e.g. \"60 kt, 90 kt\" or \"100 kt:140 kt:20 kt\")\n"},
    {"altitude", required_argument, 0, CASES, 25, STRING(altitude),
     24,
     "  --altitude H           release altitude of the timeline's (or simulate's) case\n"
     "                         (\"6500 ft\")\n"},
    {"speed", required_argument, 0, CASES, 26, STRING(speed),
     25,
     "  --speed V              launch speed of the timeline's (or simulate's) case\n"
     "                         (\"90 kt\")\n"},
    {"timeline", no_argument, 0, " plot ", 21, FLAG(timeline),
     26,
     "  --timeline             plot the timeline of one case instead of the forces\n"},
    {"opening", no_argument, 0, " plot ", 22, FLAG(opening),
     27,
     "  --opening              plot C_k of each opening-force method against A\n"},
    {"set", required_argument, 1, CASES, 1, FN(take_set),
     5,
     "  --set SECTION.KEY=VALUE\n"
     "                         use VALUE for that key in place of the file's\n"
     "                         (repeatable; read as the file's line would be:\n"
     "                         --set load.weight='300 lb'; a [dispersion] key whole:\n"
     "                         --set dispersion.load.weight='normal(300 lb, 9 lb)')\n"},
    {"vary", required_argument, 1, " sweep plot ", 12, FN(take_vary),
     6,
     "  --vary SECTION.KEY=FROM:TO:STEP | SECTION.KEY='V1, V2, ...'\n"
     "                         a key sweep varies ('200 lb:300 lb:50 lb': TO is\n"
     "                         included when it lies on the grid)\n"},
    {"samples", required_argument, 0, " montecarlo ", 14, STRING(samples),
     7,
     "  --samples N, --seed S, --threads T (default: the online CPUs)\n"
     "                         montecarlo's sample count, seed and threads; the\n"
     "                         report is the same bytes whatever T\n"},
    {"seed", required_argument, 0, " montecarlo ", 15, STRING(seed), 0, NULL},
    {"threads", required_argument, 0, " montecarlo ", 16, STRING(threads), 0, NULL},
    {"raw", required_argument, 0, " montecarlo ", 17, FN(take_raw),
     8,
     "  --raw FILE             montecarlo: every sample, as CSV\n"},
    {"shard", required_argument, 0, " montecarlo ", 18, STRING(shard),
     9,
     "  --shard K/N            montecarlo: shard K of N, its state to -o STATE\n"},
    {"quiet", no_argument, 0, " montecarlo ", 19, FLAG(quiet),
     10,
     "  --quiet                no progress bar (drawn on a terminal only)\n"},
    {"history", required_argument, 0, " simulate ", 2, FN(take_history),
     12,
     "  --history FILE         simulate: the time history of the one case as CSV\n"},
    {"tolerance", required_argument, 0, " simulate timeline plot run ", 3, FN(take_tolerance),
     13,
     "  --tolerance REL        simulate (and timeline --simulate, run --ground-check):\n"
     "                         the integrator's relative tolerance (default 1e-10)\n"},
    {"ground-check", no_argument, 0, " run ", 5, FLAG(ground_check),
     16,
     "  --ground-check         run: each case also simulated, for its altitude lost\n"
     "                         to full open and whether it opens above the ground\n"},
    {"simulate", no_argument, 0, " timeline plot ", 11, FLAG(simulate),
     15,
     "  --simulate             timeline, plot --timeline: the simulated case (its\n"
     "                         events; the chart draws its history)\n"},
    {"fail-on-negative-margin", no_argument, 0, " run ", 6, FN(take_nothing),
     20,
     "  --fail-on-negative-margin\n"
     "                         run: exit 4 when every case was computed and some\n"
     "                         margin of safety is negative (after printing all)\n"},
    {"require-margin", required_argument, 0, " run ", 7, FN(take_require_margin),
     21,
     "  --require-margin M     run: the same for margins below M (0.25: MS >= 0.25)\n"},
    {"script", required_argument, 0, " plot ", 8, FN(take_script),
     17,
     "  --script F.gp          plot: also write the gnuplot script it ran\n"},
    {"chain", required_argument, 0, " new ", 9, STRING(chain),
     18,
     "  --chain A,B,...        new: the chain of the file to write\n"},
    {"canopy", required_argument, 0, " new ", 10, STRING(canopy),
     19,
     "  --canopy TYPE          new: its canopy type\n"},
    {"x", required_argument, 0, " plot ", 13, STRING(x_key),
     28,
     "  --x SECTION.KEY        plot F_o and F_s against a key --vary varies\n"},
    {"force", no_argument, 0, NULL, 0, FLAG(force),
     4,
     "  --force                replace a read-only output file\n"},
    {"max-steps", required_argument, 0, " simulate timeline plot run ", 4, FN(take_max_steps),
     14,
     "  --max-steps N          the same: the steps a case may take (default 1000000);\n"
     "                         a case that needs more fails, naming its stage\n"},
    {"fail-on-sample-error", no_argument, 0, " montecarlo merge ", 20,
     FLAG(fail_on_sample_error),
     11,
     "  --fail-on-sample-error montecarlo, merge: exit 1 when a sample failed (by\n"
     "                         default the report counts the failed samples and\n"
     "                         bounds each probability with them, and exits 0)\n"},
    {"help", no_argument, 0, NULL, 0, FN(take_nothing),
     29,
     "  -h, --help             show this help\n"},
    {"version", no_argument, 0, NULL, 0, FN(take_nothing),
     30,
     "  -V, --version          show the version\n"},
};
#define N_OPTIONS (sizeof option_table / sizeof option_table[0])

/* getopt's value of option i: its short letter (-o, -h, -V), else 256 + i */
static int option_value(size_t i)
{
    const char *n = option_table[i].name;
    if (!strcmp(n, "output"))
        return 'o';
    if (!strcmp(n, "help"))
        return 'h';
    return !strcmp(n, "version") ? 'V' : 256 + (int)i;
}

static size_t option_index(const char *name)
{
    for (size_t i = 0; i < N_OPTIONS; i++)
        if (!strcmp(option_table[i].name, name))
            return i;
    return N_OPTIONS;
}

/* The value (val) of option i into o; CLI_OK or a usage error (said). */
static int take_option(options *o, size_t i, const char *val, const char *arg)
{
    const option_def *d = &option_table[i];
    if (d->kind == TAKE_STRING)
        *(const char **)((char *)o + d->field) = val;
    else if (d->kind == TAKE_FLAG)
        *(int *)((char *)o + d->field) = 1;
    else
        return d->take(o, val, arg);
    return CLI_OK;
}

static void usage_print(FILE *to);

/* --help and --version: printed, and the process is done. */
static int print_and_exit(const char *option)
{
    if (!strcmp(option, "help"))
        usage_print(stdout);
    else
        printf("chuteperf %s (plugin ABI %d.%d)\n", CHUTEPERF_VERSION, CHUTE_ABI_MAJOR,
               CHUTE_ABI_MINOR);
    int rc = fflush(stdout) == 0 && !ferror(stdout) ? CLI_OK : CLI_IO_ERROR;
    if (rc != CLI_OK)
        fprintf(stderr, "chuteperf: --%s: the %s could not be written\n", option,
                !strcmp(option, "help") ? "usage" : "version");
    return rc;
}

/* getopt's '?': an unknown option, a value given to one that takes none, or
 * an ambiguous prefix (named with its options). */
static int unknown_option(const struct option *longopts, const char *arg)
{
    if (optopt && strncmp(arg, "--", 2) == 0 && strchr(arg, '=')) {
        /* --help=x: a long option that takes no value, given one */
        char name[64];
        snprintf(name, sizeof name, "%s", arg);
        *strchr(name, '=') = '\0';
        return usage_error("option '%s' takes no value", name);
    }
    if (optopt && optopt < 256) {
        char shown[3] = {'-', (char)optopt, '\0'};
        return usage_error("unknown option '%s'", shown);
    }
    size_t len = strncmp(arg, "--", 2) == 0 ? strcspn(arg + 2, "=") : 0;
    char which[256] = "";
    int n = 0;
    for (int i = 0; len && longopts[i].name; i++)
        if (strncmp(longopts[i].name, arg + 2, len) == 0) {
            size_t w = strlen(which);
            snprintf(which + w, sizeof which - w, "%s--%s", n++ ? ", " : "", longopts[i].name);
        }
    if (n > 1) {
        char msg[384];
        snprintf(msg, sizeof msg, "ambiguous option '%.*s': %s?", (int)len + 2, arg, which);
        return usage_error("%s", msg);
    }
    return usage_error("unknown option '%s'", arg);
}

/* Every option into o, counted in given (by table index); CLI_OK, or an
 * exit status with what was said (a usage error).  --help and --version
 * print and set *done: the status is then the command's. */
static int parse_options(int argc, char **argv, options *o, int *given, int *done)
{
    static struct option longopts[N_OPTIONS + 1];
    for (size_t i = 0; i < N_OPTIONS; i++)
        longopts[i] = (struct option){option_table[i].name, option_table[i].has_arg, NULL,
                                      option_value(i)};
    /* Options anywhere among the arguments, as --opt=value or --opt value;
     * getopt_long's own messages are replaced by ours (opterr = 0, ':'). */
    opterr = 0;
    optind = 0; /* a fresh scan: cli_main may run more than once in a process */
    int opt;
    while ((opt = getopt_long(argc, argv, ":ho:V", longopts, NULL)) != -1) {
        if (opt == ':') {
            char name[64];
            snprintf(name, sizeof name, "%s", argv[optind - 1]);
            char *eq = strchr(name, '=');
            if (eq)
                *eq = '\0';
            return usage_error("option '%s' needs a value", name);
        }
        size_t i = opt == 'o'   ? option_index("output")
                   : opt == 'h' ? option_index("help")
                   : opt == 'V' ? option_index("version")
                   : opt >= 256 && opt < 256 + (int)N_OPTIONS ? (size_t)(opt - 256)
                                                             : N_OPTIONS;
        if (i == N_OPTIONS) /* '?' */
            return unknown_option(longopts, argv[optind - 1]);
        const option_def *d = &option_table[i];
        /* one that takes one value may not be given twice */
        if (++given[i] == 2 && d->has_arg != no_argument && !d->many) {
            char name[64];
            snprintf(name, sizeof name, "--%s", d->name);
            return usage_error("option '%s' is given twice: give it once", name);
        }
        if (opt == 'h' || opt == 'V') {
            *done = 1;
            return print_and_exit(d->name);
        }
        int rc = take_option(o, i, optarg, argv[optind - 1]);
        if (rc != CLI_OK)
            return rc;
    }
    return CLI_OK;
}

/* ---- What the options say together --------------------------------------- */

/* A condition given twice, by its option and by --set: neither would win
 * silently.  --fail-on-negative-margin is --require-margin 0. */
static int options_agree(options *o, const int *given)
{
    for (size_t i = 0; i < o->n_sets; i++) {
        const char *t = o->sets[i].text;
        while (*t == ' ' || *t == '\t')
            t++;
        size_t n = strcspn(t, "= \t");
        static const struct {
            const char *key, *options;
        } conds[] = {{"conditions.speeds", "--speeds or --speed"},
                     {"conditions.release_altitudes", "--altitudes or --altitude"}};
        for (size_t k = 0; k < 2; k++) {
            int by_option = k == 0 ? (o->speeds || o->speed) : (o->altitudes || o->altitude);
            if (by_option && n == strlen(conds[k].key) && !strncmp(t, conds[k].key, n)) {
                char msg[300];
                snprintf(msg, sizeof msg, "--set %s and %s both give the case's %s: give one "
                                          "of them", conds[k].key, conds[k].options,
                         k == 0 ? "launch speeds" : "release altitudes");
                return usage_error("%s", msg);
            }
        }
    }
    int negative = given[option_index("fail-on-negative-margin")];
    if (negative && given[option_index("require-margin")])
        return usage_error("%s", "--fail-on-negative-margin is --require-margin 0: give one of "
                                 "the two");
    if (negative) {
        o->margin_bound = 0.0;
        o->margin_option = "--fail-on-negative-margin";
    }
    return CLI_OK;
}

/* ---- The commands ------------------------------------------------------------ */

typedef struct command_def {
    const char *name;
    int min_args, max_args; /* after the command's name (-1: any number) */
    /* the usage error when their number is wrong: a printf format of one
     * %s, the command's name where too few, the first extra argument where
     * too many (a text without %s is said as it is) */
    const char *too_few, *too_many;
    int (*run)(const options *o, const char *cmd, int n, char **args);
    const char *usage; /* its text in the usage (--help), in the table's order */
} command_def;

static int run_run(const options *o, const char *cmd, int n, char **args)
{
    if (refuse_case_options(o, cmd, 0) != 0)
        return CLI_BAD_INPUT;
    return cmd_run(o, n, args, !strcmp(cmd, "check"));
}

static int run_sweep(const options *o, const char *cmd, int n, char **args)
{
    (void)n;
    return refuse_case_options(o, cmd, 0) != 0 ? CLI_BAD_INPUT : cmd_sweep(o, args[0]);
}

static int run_montecarlo(const options *o, const char *cmd, int n, char **args)
{
    (void)n;
    return refuse_case_options(o, cmd, 0) != 0 ? CLI_BAD_INPUT : cmd_montecarlo(o, args[0]);
}

static int run_merge(const options *o, const char *cmd, int n, char **args)
{
    (void)cmd;
    return cmd_merge(o, n, args);
}

static int run_list(const options *o, const char *cmd, int n, char **args)
{
    (void)cmd, (void)n, (void)args;
    return cmd_list(o);
}

static int run_simulate(const options *o, const char *cmd, int n, char **args)
{
    (void)cmd, (void)n;
    return cmd_simulate(o, args[0]);
}

static int run_timeline(const options *o, const char *cmd, int n, char **args)
{
    (void)n;
    return refuse_case_options(o, cmd, 1) != 0 ? CLI_BAD_INPUT : cmd_timeline(o, args[0]);
}

static int run_plot(const options *o, const char *cmd, int n, char **args)
{
    (void)cmd;
    if (refuse_case_options(o, o->timeline ? "plot --timeline" : "plot", o->timeline) != 0)
        return CLI_BAD_INPUT;
    return cmd_plot(o, n, args);
}

static int run_new(const options *o, const char *cmd, int n, char **args)
{
    (void)cmd, (void)n, (void)args;
    return cmd_new(o);
}

static int run_describe(const options *o, const char *cmd, int n, char **args)
{
    (void)cmd;
    return cmd_describe(o, n == 1 ? args[0] : NULL);
}

/* In the usage's order. */
static const command_def command_table[] = {
    {"run", 1, -1, "%s: no system file given", NULL, run_run,
     "  run FILE...        compute every case (release altitude x launch speed) of\n"
     "                     each system file\n"},
    {"sweep", 1, 1, "sweep takes one system file", "sweep takes one system file", run_sweep,
     "  sweep FILE --vary 'SECTION.KEY=FROM:TO:STEP' [--vary ...]\n"
     "                     run every variant (the full factorial of the --vary's; a\n"
     "                     key's values also as ='V1, V2, ...', each with its unit),\n"
     "                     one row per variant and case, a column per varied key\n"},
    {"montecarlo", 1, 1, "montecarlo takes one system file", "montecarlo takes one system file",
     run_montecarlo,
     "  montecarlo FILE [--samples N] [--seed S] [--threads T] [--raw F.csv]\n"
     "                     N samples (default 10000, seed 1) of the file's\n"
     "                     [dispersion] for each case: mean, sd, min, max,\n"
     "                     percentiles, and the probabilities that a load exceeds\n"
     "                     its member's strength or its margin is negative;\n"
     "                     --shard K/N -o STATE runs shard K of N\n"},
    {"merge", 1, -1, "merge: no state file given", NULL, run_merge,
     "  merge STATE...     the report of the shards' states, as one run gives it\n"},
    {"check", 1, -1, "%s: no system file given", NULL, run_run,
     "  check FILE...      validate system files and the plugins they name; compute\n"
     "                     nothing\n"},
    {"list", 0, 0, NULL, "list takes no arguments, got '%s'", run_list,
     "  list               list the deployment methods found, with their summaries,\n"
     "                     and the canopy types\n"},
    {"new", 0, 0, NULL,
     "new takes no file: it writes one (to standard output, or -o FILE), got '%s'", run_new,
     "  new --chain A,B,... [--canopy TYPE (default extended_skirt)] [--units si]\n"
     "                     write a complete system file to start from: every section\n"
     "                     the chain needs, every required key with a typical value\n"
     "                     (the canopy type's own first) and its source, optional\n"
     "                     keys commented out; --units si: in SI units\n"},
    {"describe", 0, 1, NULL,
     "describe takes one method or section name, or canopy:TYPE (none: the list of sections)",
     run_describe,
     "  describe SECTION   print an INI template for a method (static_line, ...) or a\n"
     "                     host section (system, conditions, atmosphere, load,\n"
     "                     canopy, lines, strength, dispersion); describe canopy:TYPE,\n"
     "                     a canopy type's constants with their sources; describe\n"
     "                     alone, the list of sections\n"},
    {"simulate", 1, 1, "simulate takes one system file", "simulate takes one system file",
     run_simulate,
     "  simulate FILE      integrate the two bodies (load, canopy) in time through\n"
     "                     every stage, with gravity and the path angle: the run\n"
     "                     columns plus altitude lost to full open, path angles,\n"
     "                     each stage's peak line tension and whether the canopy\n"
     "                     opens above the ground (every case, or --altitude and\n"
     "                     --speed for one)\n"},
    {"timeline", 1, 1, "timeline takes one system file", "timeline takes one system file",
     run_timeline,
     "  timeline FILE      the events of one case in order, with times, speeds and\n"
     "                     forces (--altitude, --speed; default the file's first case)\n"},
    {"plot", 1, -1, "plot: no system file given", NULL, run_plot,
     "  plot FILE... -o F.svg|F.png\n"
     "                     chart of F_o and F_s against launch speed, one curve per\n"
     "                     system and release altitude, the file's cases as points,\n"
     "                     the strengths as references; --script F.gp also writes\n"
     "                     the gnuplot script; with --timeline (one file),\n"
     "                     the speeds of load and canopy against time for one case;\n"
     "                     with --opening, the opening-shock factor C_k of each\n"
     "                     opening-force method against Pflanz's A\n"
     "                     (needs gnuplot: Debian package gnuplot-nox)\n"},
};
#define N_COMMANDS (sizeof command_table / sizeof command_table[0])

/* The usage: its head, the commands in the table's order, the options in
 * their `shown` order, its tail. */
static void usage_print(FILE *to)
{
    fputs(usage_head, to);
    for (size_t i = 0; i < N_COMMANDS; i++)
        fputs(command_table[i].usage, to);
    fputs("\nOptions:\n", to);
    for (int k = 1; k <= (int)N_OPTIONS; k++)
        for (size_t i = 0; i < N_OPTIONS; i++)
            if (option_table[i].shown == k)
                fputs(option_table[i].help, to);
    fputs(usage_tail, to);
}

static const command_def *find_command(const char *name)
{
    for (size_t i = 0; i < N_COMMANDS; i++)
        if (!strcmp(command_table[i].name, name))
            return &command_table[i];
    return NULL;
}

/* Each option given is one the command takes (known: cmd is a command). */
static int options_apply(const options *o, const int *given, const char *cmd, int known)
{
    char padded[80];
    snprintf(padded, sizeof padded, " %.60s ", cmd);
    for (int k = 1; known && k <= (int)N_OPTIONS; k++)
        for (size_t i = 0; i < N_OPTIONS; i++) {
            const option_def *d = &option_table[i];
            if (d->check != k || !given[i] || strstr(d->commands, padded))
                continue;
            char msg[256];
            snprintf(msg, sizeof msg, "--%s does not apply to %s (it is for:%s)", d->name, cmd,
                     d->commands);
            msg[strlen(msg) - 2] = ')';
            msg[strlen(msg) - 1] = '\0';
            return usage_error("%s", msg);
        }
    if (o->output && strcmp(cmd, "plot") != 0 && chart_name(o->output))
        return usage_error("-o '%s': a chart's or script's name, and this command writes text "
                           "(plot writes charts)", o->output);
    const char *sim_only[] = {"max-steps", "tolerance"};
    for (int k = 0; k < 2; k++)
        if (given[option_index(sim_only[k])] && strcmp(cmd, "simulate") != 0 && !o->simulate &&
            !o->ground_check) {
            char msg[200];
            snprintf(msg, sizeof msg, "--%s is the simulation's: for simulate, timeline "
                                      "--simulate, plot --timeline --simulate and run "
                                      "--ground-check", sim_only[k]);
            return usage_error("%s", msg);
        }
    return CLI_OK;
}

/* The command args[0] with its arguments, after its checks. */
static int dispatch(const options *o, const int *given, int nargs, char **args)
{
    if (nargs == 0)
        return usage_error("%s", "no command given");
    const char *cmd = args[0];
    const command_def *c = find_command(cmd);
    int rc = options_apply(o, given, cmd, c != NULL);
    if (rc != CLI_OK)
        return rc;
    if (!c)
        return usage_error("unknown command '%s'", cmd);
    int n = nargs - 1;
    if (n < c->min_args)
        return strstr(c->too_few, "%s") ? usage_error(c->too_few, cmd)
                                        : usage_error("%s", c->too_few);
    if (c->max_args >= 0 && n > c->max_args)
        return strstr(c->too_many, "%s") ? usage_error(c->too_many, args[1])
                                         : usage_error("%s", c->too_many);
    return c->run(o, cmd, n, args + 1);
}

int cli_main(int argc, char **argv)
{
    /* Once, for the process: GSL's statuses are checked, never aborted on. */
    chute_numerics_init();
    options o = {.format = REPORT_TABLE, .units = UNITS_IMPERIAL, .margin_bound = NAN,
                 .tolerance = 1e-10};
    o.sets = calloc((size_t)argc + 1, sizeof *o.sets);
    o.vary = calloc((size_t)argc + 1, sizeof *o.vary);
    int given[N_OPTIONS] = {0}, done = 0, rc = CLI_IO_ERROR;
    if (o.sets && o.vary) {
        rc = parse_options(argc, argv, &o, given, &done);
        if (rc == CLI_OK && !done && (rc = options_agree(&o, given)) == CLI_OK)
            rc = dispatch(&o, given, argc - optind, argv + optind);
        warn_summary(stderr); /* the warnings of a kind counted past the first few */
    }
    free(o.sets);
    free(o.vary);
    return rc;
}
