#include "cli/cli_internal.h"

static const char usage_text[] =
    "usage: chuteperf [OPTIONS] COMMAND [ARGS]\n"
    "\n"
    "Transient and steady-state performance of parachute systems by the method of\n"
    "E. L. Haak, AFFDL-TR-66-103 (1966).\n"
    "\n"
    "Commands:\n"
    "  run FILE...        compute every case (release altitude x launch speed) of\n"
    "                     each system file\n"
    "  sweep FILE --vary 'SECTION.KEY=FROM:TO:STEP' [--vary ...]\n"
    "                     run every variant (the full factorial of the --vary's; a\n"
    "                     key's values also as ='V1, V2, ...', each with its unit),\n"
    "                     one row per variant and case, a column per varied key\n"
    "  montecarlo FILE [--samples N] [--seed S] [--threads T] [--raw F.csv]\n"
    "                     N samples (default 10000, seed 1) of the file's\n"
    "                     [dispersion] for each case: mean, sd, min, max,\n"
    "                     percentiles, and the probabilities that a load exceeds\n"
    "                     its member's strength or its margin is negative;\n"
    "                     --shard K/N -o STATE runs shard K of N\n"
    "  merge STATE...     the report of the shards' states, as one run gives it\n"
    "  check FILE...      validate system files and the plugins they name; compute\n"
    "                     nothing\n"
    "  list               list the deployment methods found, with their summaries,\n"
    "                     and the canopy types\n"
    "  new --chain A,B,... [--canopy TYPE (default extended_skirt)] [--units si]\n"
    "                     write a complete system file to start from: every section\n"
    "                     the chain needs, every required key with a typical value\n"
    "                     (the canopy type's own first) and its source, optional\n"
    "                     keys commented out; --units si: in SI units\n"
    "  describe SECTION   print an INI template for a method (static_line, ...) or a\n"
    "                     host section (system, conditions, atmosphere, load,\n"
    "                     canopy, lines, strength, dispersion); describe canopy:TYPE,\n"
    "                     a canopy type's constants with their sources; describe\n"
    "                     alone, the list of sections\n"
    "  simulate FILE      integrate the two bodies (load, canopy) in time through\n"
    "                     every stage, with gravity and the path angle: the run\n"
    "                     columns plus altitude lost to full open, path angles,\n"
    "                     each stage's peak line tension and whether the canopy\n"
    "                     opens above the ground (every case, or --altitude and\n"
    "                     --speed for one)\n"
    "  timeline FILE      the events of one case in order, with times, speeds and\n"
    "                     forces (--altitude, --speed; default the file's first case)\n"
    "  plot FILE... -o F.svg|F.png\n"
    "                     chart of F_o and F_s against launch speed, one curve per\n"
    "                     system and release altitude, the file's cases as points,\n"
    "                     the strengths as references; --script F.gp also writes\n"
    "                     the gnuplot script; with --timeline (one file),\n"
    "                     the speeds of load and canopy against time for one case;\n"
    "                     with --opening, the opening-shock factor C_k of each\n"
    "                     opening-force method against Pflanz's A\n"
    "                     (needs gnuplot: Debian package gnuplot-nox)\n"
    "\n"
    "Options:\n"
    "  --format table|csv|json  output format of run, sweep, montecarlo, simulate and\n"
    "                         timeline\n"
    "                         (default: table)\n"
    "  --units imperial|si    output units (default: imperial: ft, ft/s, s, lbf;\n"
    "                         si: m, m/s, s, N)\n"
    "  -o, --output FILE      write the results to FILE instead of standard output;\n"
    "                         a regular FILE is replaced once all is written (also\n"
    "                         when a case failed: its row has the error); a device\n"
    "                         or FIFO is written through; an input file, another\n"
    "                         output of the command, a read-only FILE and a link\n"
    "                         others planted in a sticky directory are refused\n"
    "  --force                replace a read-only output file\n"
    "  --set SECTION.KEY=VALUE\n"
    "                         use VALUE for that key in place of the file's\n"
    "                         (repeatable; read as the file's line would be:\n"
    "                         --set load.weight='300 lb'; a [dispersion] key whole:\n"
    "                         --set dispersion.load.weight='normal(300 lb, 9 lb)')\n"
    "  --vary SECTION.KEY=FROM:TO:STEP | SECTION.KEY='V1, V2, ...'\n"
    "                         a key sweep varies ('200 lb:300 lb:50 lb': TO is\n"
    "                         included when it lies on the grid)\n"
    "  --samples N, --seed S, --threads T (default: the online CPUs)\n"
    "                         montecarlo's sample count, seed and threads; the\n"
    "                         report is the same bytes whatever T\n"
    "  --raw FILE             montecarlo: every sample, as CSV\n"
    "  --shard K/N            montecarlo: shard K of N, its state to -o STATE\n"
    "  --quiet                no progress bar (drawn on a terminal only)\n"
    "  --fail-on-sample-error montecarlo, merge: exit 1 when a sample failed (by\n"
    "                         default the report counts the failed samples and\n"
    "                         bounds each probability with them, and exits 0)\n"
    "  --history FILE         simulate: the time history of the one case as CSV\n"
    "  --tolerance REL        simulate (and timeline --simulate, run --ground-check):\n"
    "                         the integrator's relative tolerance (default 1e-10)\n"
    "  --max-steps N          the same: the steps a case may take (default 1000000);\n"
    "                         a case that needs more fails, naming its stage\n"
    "  --simulate             timeline, plot --timeline: the simulated case (its\n"
    "                         events; the chart draws its history)\n"
    "  --ground-check         run: each case also simulated, for its altitude lost\n"
    "                         to full open and whether it opens above the ground\n"
    "  --script F.gp          plot: also write the gnuplot script it ran\n"
    "  --chain A,B,...        new: the chain of the file to write\n"
    "  --canopy TYPE          new: its canopy type\n"
    "  --fail-on-negative-margin\n"
    "                         run: exit 4 when every case was computed and some\n"
    "                         margin of safety is negative (after printing all)\n"
    "  --require-margin M     run: the same for margins below M (0.25: MS >= 0.25)\n"
    "  --altitudes LIST       release altitudes for run, overriding [conditions]\n"
    "                         (e.g. \"6500 ft, 11500 ft\", or FROM:TO:STEP as\n"
    "                         --vary takes it, \"5000 ft:9000 ft:2000 ft\")\n"
    "  --speeds LIST          launch speeds for run, overriding [conditions]\n"
    "                         (e.g. \"60 kt, 90 kt\" or \"100 kt:140 kt:20 kt\")\n"
    "  --altitude H           release altitude of the timeline's (or simulate's) case\n"
    "                         (\"6500 ft\")\n"
    "  --speed V              launch speed of the timeline's (or simulate's) case\n"
    "                         (\"90 kt\")\n"
    "  --timeline             plot the timeline of one case instead of the forces\n"
    "  --opening              plot C_k of each opening-force method against A\n"
    "  --x SECTION.KEY        plot F_o and F_s against a key --vary varies\n"
    "  -h, --help             show this help\n"
    "  -V, --version          show the version\n"
    "\n"
    "Plugins are looked up in CHUTEPERF_PLUGIN_PATH (absolute directories separated\n"
    "by ':'), then next to the executable, then in the installed plugin directory.\n"
    "\n"
    "Exit status: 0 all cases computed; 1 a case failed (the others are printed),\n"
    "or montecarlo --fail-on-sample-error: a sample failed;\n"
    "2 bad usage, system file or plugin (nothing is printed); 3 output not written;\n"
    "4 run --fail-on-negative-margin or --require-margin: all computed, a margin\n"
    "below the bound (1 wins over 4).\n";

int cli_main(int argc, char **argv)
{
    /* Once, for the process: GSL's statuses are checked, never aborted on. */
    chute_numerics_init();
    options o = {.format = REPORT_TABLE, .units = UNITS_IMPERIAL, .margin_bound = NAN,
                 .tolerance = 1e-10};
    char **args = calloc((size_t)argc + 1, sizeof *args);
    o.sets = calloc((size_t)argc + 1, sizeof *o.sets);
    o.vary = calloc((size_t)argc + 1, sizeof *o.vary);
    int nargs = 0;
    if (!args || !o.sets || !o.vary) {
        free(args);
        free(o.sets);
        free(o.vary);
        return CLI_IO_ERROR;
    }
    int rc = CLI_BAD_INPUT;
    enum { OPT_FORMAT = 256, OPT_UNITS, OPT_ALTITUDES, OPT_SPEEDS, OPT_ALTITUDE, OPT_SPEED,
           OPT_TIMELINE, OPT_OPENING, OPT_SET, OPT_VARY, OPT_SAMPLES, OPT_SEED, OPT_THREADS,
           OPT_RAW, OPT_SHARD, OPT_QUIET, OPT_X, OPT_HISTORY, OPT_TOLERANCE, OPT_GROUND_CHECK,
           OPT_SIMULATE, OPT_FAIL_NEGATIVE, OPT_REQUIRE_MARGIN, OPT_SCRIPT, OPT_CHAIN,
           OPT_CANOPY, OPT_FORCE, OPT_MAX_STEPS, OPT_FAIL_SAMPLE, OPT_LAST_ };
    static const struct option longopts[] = {
        {"format", required_argument, NULL, OPT_FORMAT},
        {"units", required_argument, NULL, OPT_UNITS},
        {"output", required_argument, NULL, 'o'},
        {"altitudes", required_argument, NULL, OPT_ALTITUDES},
        {"speeds", required_argument, NULL, OPT_SPEEDS},
        {"altitude", required_argument, NULL, OPT_ALTITUDE},
        {"speed", required_argument, NULL, OPT_SPEED},
        {"timeline", no_argument, NULL, OPT_TIMELINE},
        {"opening", no_argument, NULL, OPT_OPENING},
        {"set", required_argument, NULL, OPT_SET},
        {"vary", required_argument, NULL, OPT_VARY},
        {"samples", required_argument, NULL, OPT_SAMPLES},
        {"seed", required_argument, NULL, OPT_SEED},
        {"threads", required_argument, NULL, OPT_THREADS},
        {"raw", required_argument, NULL, OPT_RAW},
        {"shard", required_argument, NULL, OPT_SHARD},
        {"quiet", no_argument, NULL, OPT_QUIET},
        {"history", required_argument, NULL, OPT_HISTORY},
        {"tolerance", required_argument, NULL, OPT_TOLERANCE},
        {"ground-check", no_argument, NULL, OPT_GROUND_CHECK},
        {"simulate", no_argument, NULL, OPT_SIMULATE},
        {"fail-on-negative-margin", no_argument, NULL, OPT_FAIL_NEGATIVE},
        {"require-margin", required_argument, NULL, OPT_REQUIRE_MARGIN},
        {"script", required_argument, NULL, OPT_SCRIPT},
        {"chain", required_argument, NULL, OPT_CHAIN},
        {"canopy", required_argument, NULL, OPT_CANOPY},
        {"x", required_argument, NULL, OPT_X},
        {"force", no_argument, NULL, OPT_FORCE},
        {"max-steps", required_argument, NULL, OPT_MAX_STEPS},
        {"fail-on-sample-error", no_argument, NULL, OPT_FAIL_SAMPLE},
        {"help", no_argument, NULL, 'h'},
        {"version", no_argument, NULL, 'V'},
        {NULL, 0, NULL, 0}};
    /* Options anywhere among the arguments, as --opt=value or --opt value;
     * getopt_long's own messages are replaced by ours (opterr = 0, ':'). */
    opterr = 0;
    optind = 0; /* a fresh scan: cli_main may run more than once in a process */
    int opt;
    /* how often each option was given: one that takes one value may not be
     * given twice, and each is refused by a command it does not apply to */
    int given[OPT_LAST_] = {0};
    while ((opt = getopt_long(argc, argv, ":ho:V", longopts, NULL)) != -1) {
        const char *val = optarg;
        if (opt >= 0 && opt < OPT_LAST_)
            given[opt]++;
        if (opt != OPT_SET && opt != OPT_VARY && opt >= 0 && opt < OPT_LAST_ && given[opt] == 2 &&
            opt != 'h' && opt != 'V' && opt != OPT_TIMELINE && opt != OPT_OPENING &&
            opt != OPT_QUIET && opt != OPT_GROUND_CHECK && opt != OPT_SIMULATE &&
            opt != OPT_FAIL_NEGATIVE && opt != OPT_FORCE && opt != OPT_FAIL_SAMPLE) {
            char name[64] = "-o";
            for (int i = 0; longopts[i].name; i++)
                if (longopts[i].val == opt)
                    snprintf(name, sizeof name, "--%s", longopts[i].name);
            rc = usage_error("option '%s' is given twice: give it once", name);
            goto out;
        }
        switch (opt) {
        case 'h':
            fputs(usage_text, stdout);
            rc = fflush(stdout) == 0 && !ferror(stdout) ? CLI_OK : CLI_IO_ERROR;
            if (rc != CLI_OK)
                fputs("chuteperf: --help: the usage could not be written\n", stderr);
            goto out;
        case 'V':
            printf("chuteperf %s (plugin ABI %d.%d)\n", CHUTEPERF_VERSION, CHUTE_ABI_MAJOR,
                   CHUTE_ABI_MINOR);
            rc = fflush(stdout) == 0 && !ferror(stdout) ? CLI_OK : CLI_IO_ERROR;
            if (rc != CLI_OK)
                fputs("chuteperf: --version: the version could not be written\n", stderr);
            goto out;
        case OPT_FORMAT:
            if (!strcmp(val, "table"))
                o.format = REPORT_TABLE;
            else if (!strcmp(val, "csv"))
                o.format = REPORT_CSV;
            else if (!strcmp(val, "json"))
                o.format = REPORT_JSON;
            else {
                const char *meant = suggest_better(
                    val, "table", suggest_better(val, "csv", suggest_better(val, "json", NULL)));
                char msg[200];
                snprintf(msg, sizeof msg, "--format: '%.60s' is not one of: table, csv, json%s%s%s",
                         val, meant ? " (did you mean " : "", meant ? meant : "",
                         meant ? "?)" : "");
                rc = usage_error("%s", msg);
                goto out;
            }
            break;
        case OPT_UNITS:
            if (!strcmp(val, "imperial"))
                o.units = UNITS_IMPERIAL;
            else if (!strcmp(val, "si"))
                o.units = UNITS_SI;
            else {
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
                rc = usage_error("%s", msg);
                goto out;
            }
            break;
        case 'o':
            if (!*val) {
                rc = usage_error("%s needs a file name", argv[optind - 1]);
                goto out;
            }
            if (val[0] == '=') {
                /* -o=x.csv: the '=' of a long option, on the short one */
                char msg[800];
                snprintf(msg, sizeof msg, "-o '%.200s': a file name that begins with '=': give "
                                          "-o %.200s or --output=%.200s", val, val + 1, val + 1);
                rc = usage_error("%s", msg);
                goto out;
            }
            o.output = val;
            break;
        case OPT_ALTITUDES:
            o.altitudes = val;
            break;
        case OPT_SPEEDS:
            o.speeds = val;
            break;
        case OPT_ALTITUDE:
            o.altitude = val;
            break;
        case OPT_SPEED:
            o.speed = val;
            break;
        case OPT_TIMELINE:
            o.timeline = 1;
            break;
        case OPT_OPENING:
            o.opening = 1;
            break;
        case OPT_SET:
            o.sets[o.n_sets++] = (config_set){val, "--set"};
            break;
        case OPT_VARY:
            o.vary[o.n_vary++] = val;
            break;
        case OPT_SAMPLES:
            o.samples = val;
            break;
        case OPT_SEED:
            o.seed = val;
            break;
        case OPT_THREADS:
            o.threads = val;
            break;
        case OPT_RAW:
            if (!*val) {
                rc = usage_error("%s", "--raw needs a file name");
                goto out;
            }
            o.raw = val;
            break;
        case OPT_SHARD:
            o.shard = val;
            break;
        case OPT_QUIET:
            o.quiet = 1;
            break;
        case OPT_X:
            o.x_key = val;
            break;
        case OPT_HISTORY:
            if (!*val) {
                rc = usage_error("%s", "--history needs a file name");
                goto out;
            }
            o.history = val;
            break;
        case OPT_TOLERANCE: {
            char *end = NULL;
            double tol = strtod(val, &end);
            if (!plain_decimal(val) || end == val || *end || !(tol >= 1e-12 && tol <= 1e-3)) {
                rc = usage_error("--tolerance '%s': expected the integrator's relative tolerance, "
                                 "a number from 1e-12 to 1e-3 (default 1e-10)", val);
                goto out;
            }
            o.tolerance = tol;
            break;
        }
        case OPT_GROUND_CHECK:
            o.ground_check = 1;
            break;
        case OPT_FORCE:
            o.force = 1;
            break;
        case OPT_MAX_STEPS: {
            char *end = NULL;
            errno = 0;
            unsigned long long n = strtoull(val, &end, 10);
            if (!(*val >= '0' && *val <= '9') || *end || errno || n < 1000 || n > 1000000000ull) {
                rc = usage_error("--max-steps '%s': expected the simulation's step budget of a "
                                 "case, a whole number from 1000 to 1000000000 (default "
                                 "1000000)", val);
                goto out;
            }
            o.max_steps = (size_t)n;
            break;
        }
        case OPT_SIMULATE:
            o.simulate = 1;
            break;
        case OPT_FAIL_NEGATIVE:
            break; /* after the loop, with --require-margin */
        case OPT_FAIL_SAMPLE:
            o.fail_on_sample_error = 1;
            break;
        case OPT_CHAIN:
            o.chain = val;
            break;
        case OPT_CANOPY:
            o.canopy = val;
            break;
        case OPT_SCRIPT:
            if (!*val) {
                rc = usage_error("%s", "--script needs a file name");
                goto out;
            }
            o.script = val;
            break;
        case OPT_REQUIRE_MARGIN: {
            char *end = NULL;
            errno = 0;
            double m = strtod(val, &end);
            while (end && (*end == ' ' || *end == '\t'))
                end++;
            if (!plain_decimal(val) || !end || *end || errno || !(m >= -1.0 && m <= 100.0)) {
                rc = usage_error("--require-margin: '%s' is not a margin of safety from -1 to "
                                 "100 (a plain number: 0.25 for MS >= 0.25)", val);
                goto out;
            }
            o.margin_bound = m;
            o.margin_option = "--require-margin";
            break;
        }
        case ':': {
            char name[64];
            snprintf(name, sizeof name, "%s", argv[optind - 1]);
            char *eq = strchr(name, '=');
            if (eq)
                *eq = '\0';
            rc = usage_error("option '%s' needs a value", name);
            goto out;
        }
        default: /* '?' */
            if (optopt && strncmp(argv[optind - 1], "--", 2) == 0 &&
                strchr(argv[optind - 1], '=')) {
                /* --help=x: a long option that takes no value, given one */
                char name[64];
                snprintf(name, sizeof name, "%s", argv[optind - 1]);
                *strchr(name, '=') = '\0';
                rc = usage_error("option '%s' takes no value", name);
            } else if (optopt && optopt < 256) {
                char shown[3] = {'-', (char)optopt, '\0'};
                rc = usage_error("unknown option '%s'", shown);
            } else {
                /* A prefix of several long options: name them. */
                const char *arg = argv[optind - 1];
                size_t len = strncmp(arg, "--", 2) == 0 ? strcspn(arg + 2, "=") : 0;
                char which[256] = "";
                int n = 0;
                for (int i = 0; len && longopts[i].name; i++)
                    if (strncmp(longopts[i].name, arg + 2, len) == 0) {
                        size_t w = strlen(which);
                        snprintf(which + w, sizeof which - w, "%s--%s", n++ ? ", " : "",
                                 longopts[i].name);
                    }
                if (n > 1) {
                    char msg[384];
                    snprintf(msg, sizeof msg, "ambiguous option '%.*s': %s?", (int)len + 2, arg,
                             which);
                    rc = usage_error("%s", msg);
                } else
                    rc = usage_error("unknown option '%s'", arg);
            }
            goto out;
        }
    }
    /* a condition given twice, by its option and by --set: neither would
     * win silently */
    for (size_t i = 0; i < o.n_sets; i++) {
        const char *t = o.sets[i].text;
        while (*t == ' ' || *t == '\t')
            t++;
        size_t n = strcspn(t, "= \t");
        static const struct {
            const char *key, *options;
        } conds[] = {{"conditions.speeds", "--speeds or --speed"},
                     {"conditions.release_altitudes", "--altitudes or --altitude"}};
        for (size_t k = 0; k < 2; k++) {
            int by_option = k == 0 ? (o.speeds || o.speed) : (o.altitudes || o.altitude);
            if (by_option && n == strlen(conds[k].key) && !strncmp(t, conds[k].key, n)) {
                char msg[300];
                snprintf(msg, sizeof msg, "--set %s and %s both give the case's %s: give one "
                                          "of them", conds[k].key, conds[k].options,
                         k == 0 ? "launch speeds" : "release altitudes");
                rc = usage_error("%s", msg);
                goto out;
            }
        }
    }
    if (given[OPT_FAIL_NEGATIVE] && given[OPT_REQUIRE_MARGIN]) {
        rc = usage_error("%s", "--fail-on-negative-margin is --require-margin 0: give one of "
                               "the two");
        goto out;
    }
    if (given[OPT_FAIL_NEGATIVE]) {
        o.margin_bound = 0.0;
        o.margin_option = "--fail-on-negative-margin";
    }
    for (int i = optind; i < argc; i++)
        args[nargs++] = argv[i];
    if (nargs == 0) {
        rc = usage_error("%s", "no command given");
        goto out;
    }
    const char *cmd = args[0];
    {
        /* the options that apply to some commands only */
        static const struct {
            int opt;
            const char *name, *commands;
        } only[] = {
            {OPT_SET, "--set", " run check timeline plot sweep montecarlo simulate "},
            {OPT_HISTORY, "--history", " simulate "},
            {OPT_TOLERANCE, "--tolerance", " simulate timeline plot run "},
            {OPT_MAX_STEPS, "--max-steps", " simulate timeline plot run "},
            {OPT_GROUND_CHECK, "--ground-check", " run "},
            {OPT_FAIL_NEGATIVE, "--fail-on-negative-margin", " run "},
            {OPT_REQUIRE_MARGIN, "--require-margin", " run "},
            {OPT_SCRIPT, "--script", " plot "},
            {OPT_CHAIN, "--chain", " new "},
            {OPT_CANOPY, "--canopy", " new "},
            {OPT_SIMULATE, "--simulate", " timeline plot "},
            {OPT_VARY, "--vary", " sweep plot "},
            {OPT_X, "--x", " plot "},
            {OPT_SAMPLES, "--samples", " montecarlo "},
            {OPT_SEED, "--seed", " montecarlo "},
            {OPT_THREADS, "--threads", " montecarlo "},
            {OPT_RAW, "--raw", " montecarlo "},
            {OPT_SHARD, "--shard", " montecarlo "},
            {OPT_QUIET, "--quiet", " montecarlo "},
            {OPT_FAIL_SAMPLE, "--fail-on-sample-error", " montecarlo merge "},
            {OPT_TIMELINE, "--timeline", " plot "},
            {OPT_OPENING, "--opening", " plot "},
            /* (timeline's and run's say which of the two they take) */
            {OPT_ALTITUDES, "--altitudes", " run check timeline plot sweep montecarlo simulate "},
            {OPT_SPEEDS, "--speeds", " run check timeline plot sweep montecarlo simulate "},
            {OPT_ALTITUDE, "--altitude", " run check timeline plot sweep montecarlo simulate "},
            {OPT_SPEED, "--speed", " run check timeline plot sweep montecarlo simulate "},
        };
        char padded[80];
        snprintf(padded, sizeof padded, " %.60s ", cmd);
        int known = strstr(" run check timeline plot sweep montecarlo merge list describe "
                           "simulate new ",
                           padded) != NULL;
        for (size_t i = 0; known && i < sizeof only / sizeof only[0]; i++)
            if (given[only[i].opt] && !strstr(only[i].commands, padded)) {
                char msg[256];
                snprintf(msg, sizeof msg, "%s does not apply to %s (it is for:%s)", only[i].name,
                         cmd, only[i].commands);
                msg[strlen(msg) - 2] = ')';
                msg[strlen(msg) - 1] = '\0';
                rc = usage_error("%s", msg);
                goto out;
            }
    }
    if (o.output && strcmp(cmd, "plot") != 0 && chart_name(o.output)) {
        rc = usage_error("-o '%s': a chart's or script's name, and this command writes text "
                         "(plot writes charts)", o.output);
        goto out;
    }
    if (given[OPT_MAX_STEPS] && strcmp(cmd, "simulate") != 0 && !o.simulate && !o.ground_check) {
        rc = usage_error("%s", "--max-steps is the simulation's: for simulate, timeline "
                               "--simulate, plot --timeline --simulate and run --ground-check");
        goto out;
    }
    if (given[OPT_TOLERANCE] && strcmp(cmd, "simulate") != 0 && !o.simulate && !o.ground_check) {
        rc = usage_error("%s", "--tolerance is the simulation's: for simulate, timeline "
                               "--simulate, plot --timeline --simulate and run --ground-check");
        goto out;
    }
    if (!strcmp(cmd, "run") || !strcmp(cmd, "check")) {
        if (nargs < 2) {
            rc = usage_error("%s: no system file given", cmd);
            goto out;
        }
        if (refuse_case_options(&o, cmd, 0) != 0)
            goto out;
        rc = cmd_run(&o, nargs - 1, args + 1, !strcmp(cmd, "check"));
    } else if (!strcmp(cmd, "sweep")) {
        if (nargs != 2) {
            rc = usage_error("%s", "sweep takes one system file");
            goto out;
        }
        if (refuse_case_options(&o, cmd, 0) != 0)
            goto out;
        rc = cmd_sweep(&o, args[1]);
    } else if (!strcmp(cmd, "montecarlo")) {
        if (nargs != 2) {
            rc = usage_error("%s", "montecarlo takes one system file");
            goto out;
        }
        if (refuse_case_options(&o, cmd, 0) != 0)
            goto out;
        rc = cmd_montecarlo(&o, args[1]);
    } else if (!strcmp(cmd, "merge")) {
        if (nargs < 2) {
            rc = usage_error("%s", "merge: no state file given");
            goto out;
        }
        rc = cmd_merge(&o, nargs - 1, args + 1);
    } else if (!strcmp(cmd, "list")) {
        if (nargs != 1) {
            rc = usage_error("list takes no arguments, got '%s'", args[1]);
            goto out;
        }
        rc = cmd_list(&o);
    } else if (!strcmp(cmd, "simulate")) {
        if (nargs != 2) {
            rc = usage_error("%s", "simulate takes one system file");
            goto out;
        }
        rc = cmd_simulate(&o, args[1]);
    } else if (!strcmp(cmd, "timeline")) {
        if (nargs != 2) {
            rc = usage_error("%s", "timeline takes one system file");
            goto out;
        }
        if (refuse_case_options(&o, cmd, 1) != 0)
            goto out;
        rc = cmd_timeline(&o, args[1]);
    } else if (!strcmp(cmd, "plot")) {
        if (nargs < 2) {
            rc = usage_error("%s", "plot: no system file given");
            goto out;
        }
        if (refuse_case_options(&o, o.timeline ? "plot --timeline" : "plot", o.timeline) != 0)
            goto out;
        rc = cmd_plot(&o, nargs - 1, args + 1);
    } else if (!strcmp(cmd, "new")) {
        if (nargs != 1) {
            rc = usage_error("new takes no file: it writes one (to standard output, or -o "
                             "FILE), got '%s'", args[1]);
            goto out;
        }
        rc = cmd_new(&o);
    } else if (!strcmp(cmd, "describe")) {
        if (nargs > 2) {
            rc = usage_error("%s", "describe takes one method or section name, or "
                                   "canopy:TYPE (none: the list of sections)");
            goto out;
        }
        rc = cmd_describe(&o, nargs == 2 ? args[1] : NULL);
    } else {
        rc = usage_error("unknown command '%s'", cmd);
    }
out:
    warn_summary(stderr); /* the warnings of a kind counted past the first few */
    free(args);
    free(o.sets);
    free(o.vary);
    return rc;
}
