#include "cli/cli.h"

#include "plugins/canopy.h"
#include "engine/chain.h"
#include "chuteperf/physics.h"
#include "system/config.h"
#include "plugins/loader.h"
#include "output/output.h"
#include "system/dispersion.h"
#include "engine/montecarlo.h"
#include "engine/opening.h"
#include "output/mc_report.h"
#include "output/report.h"
#include "engine/simulate.h"
#include "output/sim_history.h"
#include "engine/sweep.h"
#include "output/warn.h"
#include "base/suggest.h"
#include "base/text.h"
#include "engine/validity.h"
#include "system/units.h"

#include <errno.h>
#include <inttypes.h>
#include <fcntl.h>
#include <getopt.h>
#include <libgen.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <time.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

#ifndef CHUTEPERF_VERSION
#define CHUTEPERF_VERSION "0.0.0"
#endif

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

typedef struct options {
    report_format format;
    units_system units;
    const char *output;
    const char *altitudes;
    const char *speeds;
    const char *altitude; /* timeline, plot --timeline: one case */
    const char *speed;
    int timeline;         /* plot --timeline */
    int opening;          /* plot --opening */
    const char *x_key;    /* plot --x section.key: a varied key on the x axis */
    config_set *sets;     /* --set section.key=VALUE, in order */
    size_t n_sets;
    const char **vary;    /* sweep --vary, in order */
    size_t n_vary;
    /* montecarlo */
    const char *samples, *seed, *threads, *raw, *shard;
    int quiet;
    const char *history;   /* simulate --history FILE */
    double tolerance; /* the simulation's --tolerance REL (default 1e-10) */
    int ground_check;      /* run --ground-check */
    /* run --fail-on-negative-margin (bound 0), --require-margin M: the
     * bound some margin of a case falls below for exit 4 (NaN: no gate) */
    double margin_bound;
    const char *margin_option; /* which of the two set it, for messages */
    int fail_on_sample_error;  /* montecarlo, merge: a failed sample exits 1 */
    int simulate;          /* timeline and plot --timeline: --simulate */
    const char *script;    /* plot --script F.gp */
    const char *chain, *canopy; /* new --chain A,B,... --canopy TYPE */
    int force;             /* --force: replace a read-only output file */
    size_t max_steps;      /* --max-steps: the simulation's steps a case may take (0: 1e6) */
} options;

/* 1 if s is a plain decimal number: blanks, a sign, digits with at most one
 * '.', an exponent e[+-]digits, blanks; never strtod's hexadecimal, inf or
 * nan. */
static int plain_decimal(const char *s)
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
static const char stdin_name[] = "<stdin>";

/* A name that is a chart's or a script's, not a system file's: the slip of
 * `plot t10.ini t10.svg` without -o. */
static int chart_name(const char *name)
{
    static const char *const ext[] = {".svg", ".png", ".gp", ".pdf", ".eps", ".jpg", ".jpeg"};
    const char *dot = strrchr(name, '.');
    for (size_t i = 0; dot && i < sizeof ext / sizeof ext[0]; i++)
        if (strcasecmp(dot, ext[i]) == 0)
            return 1;
    return 0;
}

/* Read a system file ("-": standard input) with the --set values. */
static config_system *load_system(const options *o, const char *file, units *u, loader *ld,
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
static int refuse_case_options(const options *o, const char *cmd, int one_case)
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

static int usage_error(const char *fmt, const char *arg)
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

static loader *open_loader(void)
{
    char err[1024];
    char *dir = exe_dir();
    loader *ld = loader_new(dir, err, sizeof err);
    free(dir);
    if (!ld)
        fprintf(stderr, "chuteperf: %s\n", err);
    return ld;
}

/* A message on stderr, cleaned of control characters and bytes that are not
 * UTF-8 (file names from the command line may hold anything). */
static void print_error(const char *msg)
{
    text_fputs_clean(msg, stderr);
    fputc('\n', stderr);
}

/* The outputs of one command, opened once the inputs are known to be good
 * and all before anything is written.  What the command reads may not be
 * written over (its input files, and the program itself, libchuteperf and
 * every plugin it has loaded), nor may two of its outputs be the same. */
typedef struct outputs {
    output_set *set;
    char **inputs;
} outputs;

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
static int outputs_add(outputs *os, const char *option, const char *dest, output **out)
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
static int outputs_commit(outputs *os)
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
static void outputs_abort(outputs *os)
{
    output_set_abort(os->set);
    os->set = NULL;
    free(os->inputs);
    os->inputs = NULL;
}

/* The one output -o of a command. */
static int open_output(const options *o, char *const *inputs, size_t n_inputs, const loader *ld,
                       outputs *os, output **out)
{
    int rc = outputs_begin(o, inputs, n_inputs, ld, os);
    if (rc == CLI_OK && (rc = outputs_add(os, "-o", o->output, out)) != CLI_OK)
        outputs_abort(os);
    return rc;
}

/* Write a finished buffer (list, describe) to the output. */
static int emit(const options *o, const loader *ld, const char *data, size_t len)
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
static int override_conditions(const options *o, units *u, config_system *cs)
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
static void compute_case(const options *o, const config_system *cs, chain *ch,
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
static const report_extra closed_form_extras[] = {
    {CF("froude_number")},
    {CF("gravity_speed_change")},
    {CF("f_o_over_weight")},
    {CF("closed_form_valid"), .yes_no = 1},
    {CF("closed_form_reason"), .labels = validity_reason_ids}};
#undef CF
#define CLOSED_FORM_EXTRAS 5

/* The cases of one system outside the closed form's range: counted, the
 * first named, for one warning at the system's end. */
typedef struct outside_count {
    size_t n;
    char first[96], why[600];
} outside_count;

/* Case c's indicators into values[0..CLOSED_FORM_EXTRAS - 1], the table's
 * note under it into note (c->note where outside the range), counted. */
static void case_validity(const options *o, const config_system *cs, const chain *ch,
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
static void warn_outside(const config_system *cs, const outside_count *out, size_t n_cases)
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
static int ground_check_case(const options *o, const config_system *cs, chain *ch,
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
static void settle_speeds(config_system *cs, const chain *ch, int warn_option)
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

static int same_file(const char *a, const char *b)
{
    struct stat sa, sb;
    return strcmp(a, b) == 0 || (stat_input(a, &sa) == 0 && stat_input(b, &sb) == 0 &&
                                 S_ISREG(sa.st_mode) && sa.st_dev == sb.st_dev &&
                                 sa.st_ino == sb.st_ino);
}

/* The smallest margin of a computed case: of its members against F_s and
 * F_o, and of the loads the stages declare (NaN where it has none). */
static double case_min_margin(const margin_result *m)
{
    double v[3] = {m->min_f_s, m->min_f_o, m->min_declared}, lo = NAN;
    for (int k = 0; k < 3; k++)
        if (!isnan(v[k]) && (isnan(lo) || v[k] < lo))
            lo = v[k];
    return lo;
}

static int cmd_run(const options *o, int nfiles, char **files, int check_only)
{
    char err[2048];
    units *u = units_open(err, sizeof err);
    if (!u) {
        fprintf(stderr, "chuteperf: %s\n", err);
        return CLI_BAD_INPUT;
    }
    loader *ld = open_loader();
    if (!ld) {
        units_close(u);
        return CLI_BAD_INPUT;
    }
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
        systems[i] = load_system(o, files[i], u, ld, err, sizeof err);
        if (!systems[i]) {
            print_error(err);
            status = CLI_BAD_INPUT;
            goto done;
        }
        if (override_conditions(o, u, systems[i]) != 0) {
            status = CLI_BAD_INPUT;
            goto done;
        }
        chains[i] = chain_new(systems[i], err, sizeof err);
        if (!chains[i]) {
            print_error(err);
            status = CLI_BAD_INPUT;
            goto done;
        }
        chain_warn_unread(chains[i], stderr);
        settle_speeds(systems[i], chains[i], o->speeds != NULL);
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
    loader_free(ld); /* after every instance is destroyed */
    units_close(u);
    return status;
}

/* Standard input, read whole once: a sweep reads its system once per
 * variant.  Returns the text (NUL-ended, *len bytes), or NULL. */
static char *slurp_stdin(size_t *len)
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
static int parse_axes(const options *o, units *u, config_system *base, sweep_axis *ax,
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
static int sweep_variant(const options *o, const char *file, const char *text, size_t text_len,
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

/* sweep FILE --vary ...: every variant (the full factorial of the axes, the
 * first the slowest), each with every case of the file's grid, as run
 * prints them, with a column per varied key.  Every variant is read and its
 * chain made before anything is printed. */
static int cmd_sweep(const options *o, const char *file)
{
    char err[4400];
    if (o->n_vary == 0) {
        fputs("chuteperf: sweep: give at least one --vary 'section.key=FROM:TO:STEP' (or "
              "='V1, V2, ...')\nTry 'chuteperf --help'.\n", stderr);
        return CLI_BAD_INPUT;
    }
    units *u = units_open(err, sizeof err);
    if (!u) {
        fprintf(stderr, "chuteperf: %s\n", err);
        return CLI_BAD_INPUT;
    }
    loader *ld = open_loader();
    int status = CLI_OK;
    char *text = NULL;
    size_t text_len = 0;
    sweep_axis *ax = calloc(o->n_vary, sizeof *ax);
    config_set *sets = calloc(o->n_sets + o->n_vary, sizeof *sets);
    report_input *in = calloc(o->n_vary, sizeof *in);
    double *values = calloc(o->n_vary, sizeof *values);
    report_column *cols = NULL;
    size_t n_cols = 0, n_ax = 0, total = 1;
    config_system *base = NULL;
    output *out = NULL;
    outputs os = {0};
    if (!ld || !ax || !sets || !in || !values) {
        status = ld ? CLI_IO_ERROR : CLI_BAD_INPUT;
        goto done;
    }
    memcpy(sets, o->sets, o->n_sets * sizeof *sets);
    if (!strcmp(file, "-") && !(text = slurp_stdin(&text_len))) {
        status = CLI_BAD_INPUT;
        goto done;
    }
    if (text) {
        FILE *f = fmemopen(text, text_len ? text_len : 1, "r");
        base = f ? config_load_with(stdin_name, f, o->sets, o->n_sets, u, ld, err, sizeof err)
                 : NULL;
        if (f)
            fclose(f);
    } else {
        base = load_system(o, file, u, ld, err, sizeof err);
    }
    if (!base) {
        print_error(err);
        status = CLI_BAD_INPUT;
        goto done;
    }
    if ((status = parse_axes(o, u, base, ax, &n_ax, &total)) != CLI_OK)
        goto done;
    for (size_t k = 0; k < n_ax; k++) {
        snprintf(in[k].key, sizeof in[k].key, "%s.%s", ax[k].target.section, ax[k].target.key);
        snprintf(in[k].name, sizeof in[k].name, "%s_%s", ax[k].target.section,
                 ax[k].target.key);
        in[k].dim = ax[k].target.param->dim;
        in[k].temperature = config_param_is_temperature(ax[k].target.param);
        in[k].angle = config_param_is_angle(ax[k].target.param);
    }
    /* Every variant is valid before any is printed. */
    for (size_t v = 0; v < total; v++) {
        config_system *cs;
        chain *ch;
        int rc = sweep_variant(o, file, text, text_len, ax, n_ax, v, u, ld, sets, &cs, &ch,
                               values);
        if (rc == CLI_OK)
            n_cols = report_columns_add(&cols, n_cols, ch);
        chain_free(ch);
        config_free(cs);
        if (rc != CLI_OK) {
            status = rc;
            goto done;
        }
    }
    char *inputs[] = {(char *)file};
    status = open_output(o, inputs, 1, ld, &os, &out);
    if (status != CLI_OK)
        goto done;
    report *r = report_begin_inputs(output_stream(out), stderr, o->format, o->units, cols,
                                    n_cols, in, n_ax);
    if (!r || report_set_extras(r, closed_form_extras, CLOSED_FORM_EXTRAS) != 0) {
        report_end(r);
        status = CLI_IO_ERROR;
        goto done;
    }
    outside_count outside = {0};
    size_t n_swept = 0;
    for (size_t v = 0; v < total; v++) {
        config_system *cs;
        chain *ch;
        int rc = sweep_variant(o, file, text, text_len, ax, n_ax, v, u, ld, sets, &cs, &ch,
                               values);
        if (rc == CLI_OK) {
            report_variant(r, values);
            report_system_begin(r, cs, ch);
            size_t n = config_case_count(cs);
            for (size_t k = 0; k < n; k++) {
                report_case c;
                config_case_at(cs, k, &c.release_altitude_m, &c.landing_altitude_m, &c.v0_ms);
                compute_case(o, cs, ch, &c);
                if (c.status != CHUTE_OK)
                    status = CLI_CASE_FAILED;
                double indicators[CLOSED_FORM_EXTRAS];
                char note[700];
                case_validity(o, cs, ch, &c, indicators, note, sizeof note, &outside);
                c.extra = indicators;
                report_case_row(r, &c);
                n_swept++;
            }
            report_system_end(r);
        }
        chain_free(ch);
        config_free(cs);
        if (rc != CLI_OK) { /* the files changed under the sweep */
            status = rc;
            report_end(r);
            goto done;
        }
    }
    report_end(r);
    if (base)
        warn_outside(base, &outside, n_swept);
    {
        int rc = outputs_commit(&os);
        if (rc != CLI_OK)
            status = rc;
    }
done:
    outputs_abort(&os);
    for (size_t k = 0; k < n_ax; k++)
        sweep_axis_free(&ax[k]);
    config_free(base);
    free(cols);
    free(values);
    free(in);
    free(sets);
    free(ax);
    free(text);
    loader_free(ld);
    units_close(u);
    return status;
}

/* ---- montecarlo and merge ---------------------------------------------------- */

/* A whole number option from `lo` to `hi`.  Returns 0, or -1 said. */
static int whole_option(const char *name, const char *text, uint64_t lo, uint64_t hi,
                        uint64_t *v)
{
    char *end;
    errno = 0;
    unsigned long long x = strtoull(text, &end, 10);
    if (!(*text >= '0' && *text <= '9') || *end || errno || x < lo || x > hi) {
        fprintf(stderr, "chuteperf: %s: '", name);
        text_fputs_clean(text, stderr);
        fprintf(stderr, "' is not a whole number from %llu to %llu\n", (unsigned long long)lo,
                (unsigned long long)hi);
        return -1;
    }
    *v = x;
    return 0;
}

typedef struct mc_load_ctx {
    const options *o;
    const char *name;
    const char *text;
    size_t len;
    units *u;
    loader *ld;
} mc_load_ctx;

/* A thread's copy of the system, from the text read once. */
static config_system *mc_load(void *ctx, char *err, size_t errlen)
{
    mc_load_ctx *x = ctx;
    FILE *f = fmemopen((void *)x->text, x->len ? x->len : 1, "r");
    if (!f) {
        snprintf(err, errlen, "%s: out of memory", x->name);
        return NULL;
    }
    config_system *cs = config_load_with(x->name, f, x->o->sets, x->o->n_sets, x->u, x->ld, err,
                                         errlen);
    fclose(f);
    if (cs && override_conditions(x->o, x->u, cs) != 0) {
        snprintf(err, errlen, "%s: the conditions given", x->name);
        config_free(cs);
        return NULL;
    }
    return cs;
}

/* A file (or standard input) read whole, for the threads and the hash. */
static char *read_whole(const char *file, size_t *len)
{
    if (!strcmp(file, "-"))
        return slurp_stdin(len);
    struct stat st;
    if (stat(file, &st) != 0 || S_ISDIR(st.st_mode)) {
        fputs("chuteperf: ", stderr);
        text_fputs_clean(file, stderr);
        fprintf(stderr, ": %s\n", S_ISDIR(st.st_mode) ? "is a directory, not a system file"
                                                       : "cannot open");
        return NULL;
    }
    FILE *f = fopen(file, "rb");
    if (!f) {
        fputs("chuteperf: ", stderr);
        text_fputs_clean(file, stderr);
        fprintf(stderr, ": cannot open: %s\n", strerror(errno));
        return NULL;
    }
    size_t cap = (size_t)st.st_size + 1, n = 0;
    char *buf = cap > (size_t)CONFIG_MAX_TEXT * 4 ? NULL : malloc(cap);
    if (buf) {
        n = fread(buf, 1, cap - 1, f);
        buf[n] = '\0';
    } else {
        fputs("chuteperf: ", stderr);
        text_fputs_clean(file, stderr);
        fputs(": too large for a system file\n", stderr);
    }
    fclose(f);
    *len = n;
    return buf;
}


/* The run's hash: of every input that changes a result, so that merge
 * never adds shards of different runs: the file's text, each --set, the
 * conditions of the command line, the program's version, and the bytes of
 * libchuteperf and of every plugin loaded. */
static uint64_t hash_file(uint64_t h, const char *path)
{
    h = mc_hash(h, "\n", 1);
    FILE *f = fopen(path, "rb");
    if (!f)
        return mc_hash(h, "(unreadable)", 12);
    char buf[65536];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, f)) > 0)
        h = mc_hash(h, buf, n);
    fclose(f);
    return h;
}

static uint64_t run_hash(const options *o, const char *text, size_t len, const loader *ld)
{
    uint64_t h = mc_hash(MC_HASH_START, text, len);
    for (size_t i = 0; i < o->n_sets; i++)
        h = mc_hash(mc_hash(h, "\n", 1), o->sets[i].text, strlen(o->sets[i].text));
    static const char *const names[] = {"\n--altitudes=", "\n--speeds="};
    const char *given[] = {o->altitudes, o->speeds};
    for (int i = 0; i < 2; i++)
        if (given[i])
            h = mc_hash(mc_hash(h, names[i], strlen(names[i])), given[i], strlen(given[i]));
    h = mc_hash(h, "\nchuteperf " CHUTEPERF_VERSION, strlen("\nchuteperf " CHUTEPERF_VERSION));
    if (loader_library_file())
        h = hash_file(h, loader_library_file());
    for (size_t i = 0; ld && i < loader_file_count(ld); i++)
        h = hash_file(h, loader_file(ld, i));
    return h;
}

/* Failed samples are counted in the report (each case's count and first,
 * the exceedance probabilities bounded with them): a warning, and exit 1
 * only with --fail-on-sample-error. */
static void sample_failures_said(const char *name, const options *o)
{
    fputs("chuteperf: warning: ", stderr);
    text_fputs_clean(name, stderr);
    fprintf(stderr, ": some samples failed: the report counts them per case, names each "
                    "case's first and bounds each probability with them%s\n",
            o->fail_on_sample_error ? " (--fail-on-sample-error: exit 1)"
                                    : "; --fail-on-sample-error makes this exit 1");
}

static int cmd_montecarlo(const options *o, const char *file)
{
    uint64_t samples = 10000, seed = 1, threads = 0, k = 0, n = 0;
    if ((o->samples && whole_option("--samples", o->samples, 1, MC_MAX_SAMPLES, &samples)) ||
        (o->seed && whole_option("--seed", o->seed, 0, UINT64_MAX, &seed)) ||
        (o->threads && whole_option("--threads", o->threads, 1, 1024, &threads)))
        return CLI_BAD_INPUT;
    if (o->shard) {
        char kt[32], nt[32];
        const char *slash = strchr(o->shard, '/');
        if (!slash || (size_t)(slash - o->shard) >= sizeof kt || strlen(slash + 1) >= sizeof nt) {
            fputs("chuteperf: --shard: give K/N, as 3/100 (shard K of N)\n", stderr);
            return CLI_BAD_INPUT;
        }
        snprintf(kt, sizeof kt, "%.*s", (int)(slash - o->shard), o->shard);
        snprintf(nt, sizeof nt, "%s", slash + 1);
        if (whole_option("--shard N", nt, 1, 1000000, &n) ||
            whole_option("--shard K", kt, 1, n, &k))
            return CLI_BAD_INPUT;
        if (!o->output) {
            fputs("chuteperf: --shard writes its state to a file: give -o STATE\n", stderr);
            return CLI_BAD_INPUT;
        }
        if (o->raw) {
            fputs("chuteperf: --raw is for a whole run, not a shard\n", stderr);
            return CLI_BAD_INPUT;
        }
    }
    if (o->shard) {
        /* a shard holds whole blocks: more shards than blocks leaves some
         * empty (docs/cluster.md: how to size them) */
        uint64_t blocks = (samples + MC_BLOCK - 1) / MC_BLOCK;
        uint64_t b0 = (k - 1) * blocks / n, b1 = k * blocks / n;
        if (n > blocks)
            fprintf(stderr, "chuteperf: warning: --shard %" PRIu64 "/%" PRIu64 ": %" PRIu64
                            " shards for %" PRIu64 " block%s of %d samples: %" PRIu64
                            " %s no sample%s; give at most %" PRIu64
                            " shard%s, or more samples (docs/cluster.md)\n",
                    k, n, n, blocks, blocks == 1 ? "" : "s", MC_BLOCK, n - blocks, n - blocks == 1 ? "shard holds" : "shards hold",
                    b0 == b1 ? ", this one among them" : "", blocks, blocks == 1 ? "" : "s");
    }
    if (!threads) {
        long cpus = sysconf(_SC_NPROCESSORS_ONLN);
        threads = cpus > 0 ? (uint64_t)cpus : 1;
    }
    char err[4400];
    size_t len = 0;
    char *text = read_whole(file, &len);
    if (!text)
        return CLI_BAD_INPUT;
    units *u = units_open(err, sizeof err);
    loader *ld = u ? open_loader() : NULL;
    int status = CLI_OK;
    config_system *base = NULL;
    dispersion d = {0};
    output *out = NULL, *raw = NULL;
    outputs os = {0};
    const char *name = strcmp(file, "-") ? file : stdin_name;
    mc_load_ctx ctx = {o, name, text, len, u, ld};
    if (!u)
        fprintf(stderr, "chuteperf: %s\n", err);
    if (!u || !ld) {
        status = CLI_BAD_INPUT;
        goto done;
    }
    if (!(base = mc_load(&ctx, err, sizeof err))) {
        print_error(err);
        status = CLI_BAD_INPUT;
        goto done;
    }
    {
        chain *ch = chain_new(base, err, sizeof err);
        if (!ch) {
            print_error(err);
            status = CLI_BAD_INPUT;
            goto done;
        }
        chain_warn_unread(ch, stderr);
        settle_speeds(base, ch, o->speeds != NULL); /* the cases' grid is the base's */
        chain_free(ch);
    }
    if (dispersion_parse(base, u, &d, err, sizeof err) != 0) {
        print_error(err);
        status = CLI_BAD_INPUT;
        goto done;
    }
    /* a --set of a key the dispersion draws would be drawn over */
    for (size_t i = 0; i < o->n_sets; i++)
        for (size_t j = 0; j < d.n; j++) {
            const char *t = o->sets[i].text, *eq = strchr(t, '=');
            config_target a = {0}, b;
            char msg[512];
            if (!eq || config_find_target(base, t, (size_t)(eq - t), &a, msg, sizeof msg) != 0)
                continue;
            void *field;
            if (d.items[j].what == DISPERSE_FIELD &&
                dispersion_field(&d.items[j], base, &field, msg, sizeof msg) == 0 &&
                field == a.field) {
                (void)b;
                fputs("chuteperf: --set '", stderr);
                text_fputs_clean(t, stderr);
                fputs("': [dispersion] draws '", stderr);
                text_fputs_clean(d.items[j].name, stderr);
                fputs("' for every sample: give its distribution instead\n", stderr);
                status = CLI_BAD_INPUT;
                goto done;
            }
        }
    uint64_t hash = run_hash(o, text, len, ld);
    char *inputs[] = {(char *)file};
    /* both outputs opened (and told apart) before a sample is drawn */
    if ((status = open_output(o, inputs, 1, ld, &os, &out)) != CLI_OK ||
        (o->raw && (status = outputs_add(&os, "--raw", o->raw, &raw)) != CLI_OK))
        goto done;
    mc_run_options mo = {samples,  seed,     (int)threads, (int)k,
                         (int)n,   !o->quiet && isatty(2), raw ? output_stream(raw) : NULL,
                         o->units, hash,     "chuteperf " CHUTEPERF_VERSION};
    mc_output mout = mc_report_output(output_stream(out), o->format, o->units);
    mout.state = k != 0;
    int rc = mc_run(&mo, base, &d, mc_load, &ctx, &mout);
    if (rc == -1)
        fputs("chuteperf: montecarlo: out of memory\n", stderr);
    if (rc == 1)
        sample_failures_said(name, o);
    /* a bad draw, or an output not written: no output */
    status = rc == 2 ? CLI_BAD_INPUT : rc == 3 || rc == -1 ? CLI_IO_ERROR : CLI_OK;
    if (status == CLI_OK)
        status = outputs_commit(&os);
    if (status == CLI_OK && rc == 1 && o->fail_on_sample_error)
        status = CLI_CASE_FAILED;
done:
    outputs_abort(&os);
    dispersion_free(&d);
    config_free(base);
    loader_free(ld);
    units_close(u);
    free(text);
    return status;
}

static int cmd_merge(const options *o, int nfiles, char **files)
{
    FILE **f = calloc((size_t)nfiles, sizeof *f);
    int status = CLI_OK;
    output *out = NULL;
    outputs os = {0};
    if (!f)
        return CLI_IO_ERROR;
    for (int i = 0; i < nfiles; i++)
        if (!(f[i] = fopen(files[i], "r"))) {
            fputs("chuteperf: merge: ", stderr);
            text_fputs_clean(files[i], stderr);
            fprintf(stderr, ": cannot open: %s\n", strerror(errno));
            status = CLI_BAD_INPUT;
            goto done;
        }
    char err[2048];
    /* the output's units come from udunits2, as every command's */
    units *u = units_open(err, sizeof err);
    if (!u) {
        fprintf(stderr, "chuteperf: %s\n", err);
        status = CLI_BAD_INPUT;
        goto done;
    }
    if ((status = open_output(o, files, (size_t)nfiles, NULL, &os, &out)) != CLI_OK) {
        units_close(u);
        goto done;
    }
    mc_output mout = mc_report_output(output_stream(out), o->format, o->units);
    int rc = mc_merge(f, (const char *const *)files, (size_t)nfiles, &mout, err, sizeof err);
    units_close(u);
    if (rc == 2 || rc == -1 || rc == 3) {
        fputs("chuteperf: merge: ", stderr);
        print_error(rc == 3 ? "the report could not be written" : err);
        status = rc == 2 ? CLI_BAD_INPUT : CLI_IO_ERROR;
        goto done;
    }
    if (rc == 1)
        sample_failures_said("merge", o);
    status = outputs_commit(&os);
    if (status == CLI_OK && rc == 1 && o->fail_on_sample_error)
        status = CLI_CASE_FAILED;
done:
    outputs_abort(&os);
    for (int i = 0; i < nfiles; i++)
        if (f[i])
            fclose(f[i]);
    free(f);
    return status;
}

/* One system and its chain, for timeline and plot. */
typedef struct one_system {
    units *u;
    loader *ld;
    config_system *cs;
    chain *ch;
} one_system;

static void one_close(one_system *x)
{
    chain_free(x->ch);
    config_free(x->cs);
    loader_free(x->ld); /* after the chain's instances */
    units_close(x->u);
}

static int one_open(const options *o, const char *file, one_system *x)
{
    char err[2048];
    memset(x, 0, sizeof *x);
    x->u = units_open(err, sizeof err);
    if (!x->u) {
        fprintf(stderr, "chuteperf: %s\n", err);
        return CLI_BAD_INPUT;
    }
    x->ld = open_loader();
    if (!x->ld) {
        one_close(x);
        return CLI_BAD_INPUT;
    }
    x->cs = load_system(o, file, x->u, x->ld, err, sizeof err);
    if (!x->cs || override_conditions(o, x->u, x->cs) != 0 ||
        !(x->ch = chain_new(x->cs, err, sizeof err))) {
        if (!x->cs || !x->ch)
            print_error(err);
        one_close(x);
        return CLI_BAD_INPUT;
    }
    chain_warn_unread(x->ch, stderr);
    settle_speeds(x->cs, x->ch, o->speeds != NULL);
    if (o->speed && !(chain_inputs(x->ch) & CHUTE_INPUT_SPEED))
        fprintf(stderr, "chuteperf: warning: --speed is ignored: no stage of the chain reads the "
                        "launch speed\n");
    return CLI_OK;
}

static int one_case_conditions(const options *o, one_system *x, report_case *c);

/* The case of --altitude and --speed (default: the file's first case),
 * computed. */
static int one_case(const options *o, one_system *x, report_case *c)
{
    int rc = one_case_conditions(o, x, c);
    if (rc == CLI_OK)
        compute_case(o, x->cs, x->ch, c);
    return rc;
}

/* The conditions of that case. */
static int one_case_conditions(const options *o, one_system *x, report_case *c)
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

static int cmd_simulate(const options *o, const char *file)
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
static int one_simulated(const options *o, one_system *x, report_case *c, chute_event *events,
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

static int cmd_timeline(const options *o, const char *file)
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

/* 1 if `name` is an executable on the PATH. */
static int have_program(const char *name)
{
    const char *path = getenv("PATH");
    if (!path)
        return 0;
    char dir[4096];
    while (*path) {
        const char *colon = strchr(path, ':');
        size_t len = colon ? (size_t)(colon - path) : strlen(path);
        if (len > 0 && len < sizeof dir - 64) {
            memcpy(dir, path, len);
            snprintf(dir + len, sizeof dir - len, "/%s", name);
            if (access(dir, X_OK) == 0)
                return 1;
        }
        if (!colon)
            break;
        path = colon + 1;
    }
    return 0;
}

/* Run gnuplot on `script` and copy the chart it writes on its standard
 * output into `out`.  gnuplot is started directly (no shell), with its
 * default settings (-d: no initialisation file), and is given no file name:
 * the script holds no text that gnuplot could execute (report.h), and the
 * chart reaches its file through the same output rules as every result.
 * Returns 0, or -1 with the reason printed. */
static int gnuplot_to(const char *script, size_t len, FILE *out);

/* gnuplot's SVG escapes < and & in text, not '>': a name holding "]]>"
 * would end no CDATA section yet make the document ill-formed XML.  Every
 * "]]>" outside a CDATA section becomes "]]&gt;". */
static void write_svg(const char *svg, size_t len, FILE *out)
{
    int in_cdata = 0;
    for (size_t i = 0; i < len; i++) {
        if (!in_cdata && len - i >= 9 && memcmp(svg + i, "<![CDATA[", 9) == 0) {
            in_cdata = 1;
            fwrite(svg + i, 1, 9, out);
            i += 8;
        } else if (len - i >= 3 && memcmp(svg + i, "]]>", 3) == 0) {
            fputs(in_cdata ? "]]>" : "]]&gt;", out);
            in_cdata = 0;
            i += 2;
        } else {
            fputc(svg[i], out);
        }
    }
}

static int run_gnuplot(const char *script, size_t len, int png, FILE *chart)
{
    /* An SVG is kept whole (a chart is small) to be made well-formed. */
    char *svg = NULL;
    size_t svg_len = 0;
    FILE *out = png ? chart : open_memstream(&svg, &svg_len);
    if (!out)
        return perror("chuteperf: plot"), -1;
    int rc = gnuplot_to(script, len, out);
    if (!png) {
        fclose(out);
        if (rc == 0)
            write_svg(svg, svg_len, chart);
        free(svg);
    }
    return rc;
}

static int gnuplot_to(const char *script, size_t len, FILE *out)
{
    int in[2], from[2];
    if (pipe(in) != 0)
        return perror("chuteperf: plot: pipe"), -1;
    if (pipe(from) != 0) {
        perror("chuteperf: plot: pipe");
        close(in[0]);
        close(in[1]);
        return -1;
    }
    /* gnuplot gets its standard input and output (dup2 clears the flag on
     * the copies) and no other end of either pipe. */
    for (int i = 0; i < 2; i++) {
        fcntl(in[i], F_SETFD, FD_CLOEXEC);
        fcntl(from[i], F_SETFD, FD_CLOEXEC);
    }
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, in[0], 0);
    posix_spawn_file_actions_adddup2(&fa, from[1], 1);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t dfl;
    sigemptyset(&dfl);
    sigaddset(&dfl, SIGPIPE);
    posix_spawnattr_setsigdefault(&attr, &dfl);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF);
    char *argv[] = {"gnuplot", "-d", NULL};
    pid_t pid;
    int rc = posix_spawnp(&pid, "gnuplot", &fa, &attr, argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    posix_spawnattr_destroy(&attr);
    close(in[0]);
    close(from[1]);
    if (rc != 0) {
        fprintf(stderr, "chuteperf: plot: cannot start gnuplot: %s\n", strerror(rc));
        close(in[1]);
        close(from[0]);
        return -1;
    }
    /* Feed the script and read the chart at once, so that neither pipe can
     * fill while the other waits.  A gnuplot that dies early gives EPIPE,
     * not a SIGPIPE that would end this process. */
    struct sigaction ign, old;
    memset(&ign, 0, sizeof ign);
    ign.sa_handler = SIG_IGN;
    sigaction(SIGPIPE, &ign, &old);
    size_t sent = 0, got = 0;
    int writing = 1, ok = 1, timed_out = 0;
    if (len == 0) {
        close(in[1]);
        writing = 0;
    }
    /* a gnuplot that hangs is stopped: the chart is due within the timeout
     * (CHUTEPERF_GNUPLOT_TIMEOUT seconds, default 60) */
    double timeout = 60.0;
    const char *env = getenv("CHUTEPERF_GNUPLOT_TIMEOUT");
    if (env && atof(env) > 0.0)
        timeout = atof(env);
    struct timespec t0;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (;;) {
        struct timespec now;
        clock_gettime(CLOCK_MONOTONIC, &now);
        double left = timeout - ((double)(now.tv_sec - t0.tv_sec) +
                                 1e-9 * (double)(now.tv_nsec - t0.tv_nsec));
        if (left <= 0.0) {
            timed_out = 1;
            ok = 0;
            break;
        }
        struct pollfd pf[2] = {{from[0], POLLIN, 0}, {writing ? in[1] : -1, POLLOUT, 0}};
        int pr = poll(pf, 2, (int)(left * 1000.0) + 1);
        if (pr == 0)
            continue; /* the deadline, checked above */
        if (pr < 0) {
            if (errno == EINTR)
                continue;
            ok = 0;
            break;
        }
        if (writing && (pf[1].revents & (POLLOUT | POLLERR | POLLHUP))) {
            ssize_t n = write(in[1], script + sent, len - sent);
            if (n > 0)
                sent += (size_t)n;
            if (n < 0 && errno != EINTR && errno != EAGAIN) {
                ok = 0;
                sent = len;
            }
            if (sent == len) {
                close(in[1]);
                writing = 0;
            }
        }
        if (pf[0].revents & (POLLIN | POLLHUP | POLLERR)) {
            char buf[65536];
            ssize_t n = read(from[0], buf, sizeof buf);
            if (n > 0) {
                fwrite(buf, 1, (size_t)n, out);
                got += (size_t)n;
            } else if (n == 0 || errno != EINTR) {
                break; /* gnuplot closed its output */
            }
        }
    }
    if (writing)
        close(in[1]);
    close(from[0]);
    sigaction(SIGPIPE, &old, NULL);
    /* its exit, within what is left of the timeout (it may keep running
     * after closing its output) */
    int wst = 0;
    for (;;) {
        pid_t w = waitpid(pid, &wst, WNOHANG);
        if (w == pid)
            break;
        if (w < 0 && errno != EINTR)
            break;
        struct timespec now;
        clock_gettime(CLOCK_MONOTONIC, &now);
        double spent = (double)(now.tv_sec - t0.tv_sec) + 1e-9 * (double)(now.tv_nsec - t0.tv_nsec);
        if (timed_out || spent >= timeout) {
            timed_out = 1;
            kill(pid, SIGKILL);
            while (waitpid(pid, &wst, 0) < 0 && errno == EINTR)
                ;
            break;
        }
        struct timespec nap = {0, 10000000L};
        nanosleep(&nap, NULL);
    }
    if (timed_out) {
        fprintf(stderr, "chuteperf: plot: gnuplot gave no chart within %g s: stopped "
                        "(CHUTEPERF_GNUPLOT_TIMEOUT gives it longer)\n", timeout);
        return -1;
    }
    if (!ok || !WIFEXITED(wst) || WEXITSTATUS(wst) != 0) {
        fprintf(stderr, "chuteperf: plot: gnuplot failed (%s %d)\n",
                WIFEXITED(wst) ? "exit status" : "signal",
                WIFEXITED(wst) ? WEXITSTATUS(wst) : WTERMSIG(wst));
        return -1;
    }
    if (got == 0) {
        fputs("chuteperf: plot: gnuplot exited 0 but wrote no chart (is its terminal "
              "svg or pngcairo there? Debian's gnuplot-nox has both)\n", stderr);
        return -1;
    }
    return 0;
}

/* A case a chart leaves out, said on stderr. */
static void chart_case_failed(const options *o, const config_system *cs, const report_case *c)
{
    char name[96], msg[1300];
    report_case_name(name, sizeof name, o->units, c);
    snprintf(msg, sizeof msg, "chuteperf: %s: case %s: %s (left out of the chart)", cs->path,
             name, c->error);
    print_error(msg);
}

/* plot --opening: every case's C_k by method at its A (the declared
 * results of opening_force), over the curves of M1-M3 for the canopy's j and
 * C_x. */
static int plot_opening(const options *o, one_system *x, FILE *sf, int png, int *case_failed)
{
    const config_system *cs = x->cs;
    size_t n = config_case_count(cs), k_a = (size_t)-1, k_ck[CHUTE_OPENING_METHOD_COUNT_];
    for (int m = 0; m < CHUTE_OPENING_METHOD_COUNT_; m++)
        k_ck[m] = (size_t)-1;
    for (size_t i = 0; i < chain_declared_count(x->ch); i++) {
        const chain_declared *d = chain_declared_at(x->ch, i);
        if (!strcmp(d->name, "mass_ratio_a"))
            k_a = i;
        for (int m = 0; m < CHUTE_OPENING_METHOD_COUNT_; m++) {
            char name[64];
            snprintf(name, sizeof name, "ck_%s", chute_opening_method_ids[m]);
            if (!strcmp(d->name, name))
                k_ck[m] = i;
        }
    }
    if (k_a == (size_t)-1) {
        fputs("chuteperf: plot --opening: ", stderr);
        text_fputs_clean(cs->path, stderr);
        fputs(" computes no method beside haak under finite mass: give [inflation] (or "
              "[reefed]) opening_force = all\n", stderr);
        return CLI_BAD_INPUT;
    }
    report_opening_point *p = calloc(n ? n : 1, sizeof *p);
    if (!p)
        return CLI_IO_ERROR;
    for (size_t i = 0; i < n; i++) {
        report_case c = {0};
        config_case_at(cs, i, &c.release_altitude_m, &c.landing_altitude_m, &c.v0_ms);
        c.status = chain_run(x->ch, c.release_altitude_m, c.landing_altitude_m, c.v0_ms, &c.st,
                             c.error, sizeof c.error);
        uint64_t have = 0;
        const double *v = chain_declared_values(x->ch, &have);
        p[i].a = c.status == CHUTE_OK && ((have >> k_a) & 1) ? v[k_a] : NAN;
        for (int m = 0; m < CHUTE_OPENING_METHOD_COUNT_; m++)
            p[i].ck[m] = c.status == CHUTE_OK && k_ck[m] != (size_t)-1 && ((have >> k_ck[m]) & 1)
                             ? v[k_ck[m]]
                             : NAN;
        if (c.status != CHUTE_OK) {
            chart_case_failed(o, cs, &c);
            *case_failed = 1;
        }
    }
    report_gnuplot_opening(sf, png, cs, p, n, opening_ck_closed_forms);
    free(p);
    return CLI_OK;
}

/* The end of every plot: the gnuplot script sf (into *script, *len) is
 * closed and, where rc is still CLI_OK, run into the chart's file.  Frees
 * the script; returns the status. */
static int write_chart(const options *o, char *const *files, size_t n_files, FILE *sf,
                       char **script, size_t *len, int png, const loader *ld, int rc)
{
    if (sf && fclose(sf) != 0 && rc == CLI_OK)
        rc = CLI_IO_ERROR;
    output *out = NULL, *gp = NULL;
    outputs os = {0};
    if (rc == CLI_OK)
        rc = open_output(o, files, n_files, ld, &os, &out);
    /* --script F.gp: the script gnuplot ran, written with the chart */
    if (rc == CLI_OK && o->script)
        rc = outputs_add(&os, "--script", o->script, &gp);
    if (rc == CLI_OK) {
        if (run_gnuplot(*script, *len, png, output_stream(out)) != 0) {
            fputs("chuteperf: plot: '", stderr);
            text_fputs_clean(o->output, stderr);
            fputs("' not written\n", stderr);
            rc = CLI_IO_ERROR;
        } else {
            if (gp)
                fwrite(*script, 1, *len, output_stream(gp));
            rc = outputs_commit(&os);
        }
    }
    outputs_abort(&os);
    free(*script);
    *script = NULL;
    return rc;
}

/* plot --x section.key with --vary: F_o and F_s against the varied key,
 * one curve per case and combination of the other varied keys, into the
 * gnuplot script sf.  Every variant is read before anything is drawn. */
static int plot_sweep(const options *o, const char *file, FILE *sf, int png, int *case_failed,
                      loader **ld_out)
{
    char err[4400];
    units *u = units_open(err, sizeof err);
    if (!u) {
        fprintf(stderr, "chuteperf: %s\n", err);
        return CLI_BAD_INPUT;
    }
    loader *ld = open_loader();
    *ld_out = ld;
    int rc = CLI_OK;
    sweep_axis *ax = calloc(o->n_vary ? o->n_vary : 1, sizeof *ax);
    config_set *sets = calloc(o->n_sets + o->n_vary + 1, sizeof *sets);
    double *values = calloc(o->n_vary ? o->n_vary : 1, sizeof *values);
    double *xs = NULL, *fo = NULL, *fs = NULL;
    char **titles = NULL;
    size_t n_ax = 0, kx = 0, total = 1, n_x = 0, n_curves = 0, n_cases = 0;
    config_system *base = NULL;
    if (!ld || !ax || !sets || !values) {
        rc = ld ? CLI_IO_ERROR : CLI_BAD_INPUT;
        goto done;
    }
    memcpy(sets, o->sets, o->n_sets * sizeof *sets);
    if (!(base = load_system(o, file, u, ld, err, sizeof err))) {
        print_error(err);
        rc = CLI_BAD_INPUT;
        goto done;
    }
    if (override_conditions(o, u, base) != 0) {
        rc = CLI_BAD_INPUT;
        goto done;
    }
    int found = 0;
    config_target xt = {0};
    char msg[1024];
    if (config_find_target(base, o->x_key, strlen(o->x_key), &xt, msg, sizeof msg) != 0) {
        fputs("chuteperf: plot --x: ", stderr);
        print_error(msg);
        rc = CLI_BAD_INPUT;
        goto done;
    }
    if ((rc = parse_axes(o, u, base, ax, &n_ax, &total)) != CLI_OK)
        goto done;
    for (size_t k = 0; k < n_ax; k++)
        if (ax[k].target.field == xt.field) {
            found = 1;
            kx = k;
        }
    if (!found) {
        fputs("chuteperf: plot --x ", stderr);
        text_fputs_clean(o->x_key, stderr);
        fputs(": not a key of any --vary (give --vary '", stderr);
        text_fputs_clean(o->x_key, stderr);
        fputs("=FROM:TO:STEP')\n", stderr);
        rc = CLI_BAD_INPUT;
        goto done;
    }
    n_x = ax[kx].n;
    n_cases = config_case_count(base);
    n_curves = total / n_x * n_cases;
    if (n_curves > 64) {
        fprintf(stderr, "chuteperf: plot --x: %zu curves (cases x the other varied values), more "
                        "than a chart shows (64): give fewer --altitudes, --speeds or values\n",
                n_curves);
        rc = CLI_BAD_INPUT;
        goto done;
    }
    xs = calloc(n_x, sizeof *xs);
    fo = calloc(n_x * n_curves, sizeof *fo);
    fs = calloc(n_x * n_curves, sizeof *fs);
    titles = calloc(n_curves, sizeof *titles);
    if (!xs || !fo || !fs || !titles) {
        rc = CLI_IO_ERROR;
        goto done;
    }
    for (size_t v = 0; v < total; v++) {
        config_system *cs;
        chain *ch;
        int vr = sweep_variant(o, file, NULL, 0, ax, n_ax, v, u, ld, sets, &cs, &ch, values);
        if (vr != CLI_OK) {
            chain_free(ch);
            config_free(cs);
            rc = vr;
            goto done;
        }
        /* this variant's x index, and the index of its other values */
        size_t idx = v, ix = 0, other = 0, mult = 1;
        for (size_t k = n_ax; k-- > 0;) {
            size_t i = idx % ax[k].n;
            idx /= ax[k].n;
            if (k == kx) {
                ix = i;
            } else {
                other += i * mult;
                mult *= ax[k].n;
            }
        }
        xs[ix] = values[kx] * (config_param_is_temperature(ax[kx].target.param)
                                   ? units_out_temp_factor(o->units)
                                   : units_out_factor(o->units, ax[kx].target.param->dim));
        for (size_t k = 0; k < n_cases; k++) {
            report_case c = {0};
            config_case_at(cs, k, &c.release_altitude_m, &c.landing_altitude_m, &c.v0_ms);
            c.status = chain_run(ch, c.release_altitude_m, c.landing_altitude_m, c.v0_ms, &c.st,
                                 c.error, sizeof c.error);
            if (c.status != CHUTE_OK && !*case_failed)
                chart_case_failed(o, cs, &c);
            *case_failed |= c.status != CHUTE_OK;
            int ok = c.status == CHUTE_OK;
            size_t curve = other * n_cases + k;
            fo[curve * n_x + ix] = ok && (c.st.have & CHUTE_HAVE_F_O) ? c.st.f_o_n : NAN;
            fs[curve * n_x + ix] = ok && (c.st.have & CHUTE_HAVE_F_S) ? c.st.f_s_n : NAN;
            if (!titles[curve]) {
                char t[600], name[96];
                report_case_name(name, sizeof name, o->units, &c);
                size_t len = (size_t)snprintf(t, sizeof t, "%s", name);
                for (size_t a = 0; a < n_ax && len < sizeof t; a++)
                    if (a != kx)
                        len += (size_t)snprintf(t + len, sizeof t - len, ", %s.%s = %.6g",
                                                ax[a].target.section, ax[a].target.key,
                                                values[a] * units_out_factor(
                                                                o->units, ax[a].target.param->dim));
                titles[curve] = strdup(t);
            }
        }
        chain_free(ch);
        config_free(cs);
    }
    char label[256];
    const char *unit = config_param_is_temperature(ax[kx].target.param)
                           ? units_out_temp_symbol(o->units)
                           : units_out_symbol(o->units, ax[kx].target.param->dim);
    snprintf(label, sizeof label, "%s.%s%s%s%s", ax[kx].target.section, ax[kx].target.key,
             *unit ? " (" : "", unit, *unit ? ")" : "");
    report_gnuplot_sweep(sf, png, o->units, base, label, xs, n_x, fo, fs,
                         (const char *const *)titles, n_curves);
done:
    for (size_t k = 0; k < n_ax; k++)
        sweep_axis_free(&ax[k]);
    for (size_t c = 0; titles && c < n_curves; c++)
        free(titles[c]);
    free(titles);
    free(xs);
    free(fo);
    free(fs);
    free(values);
    free(sets);
    free(ax);
    config_free(base);
    units_close(u);
    return rc;
}

/* The forces chart of the n files: each system's curves over its speeds
 * (or its pairs alone, for a paired file) and its cases. */
static int plot_forces(const options *o, int n, char **files, FILE *sf, int png,
                       int *case_failed, one_system *xs);

static int cmd_plot(const options *o, int nfiles, char **files)
{
    for (int i = 0; i < nfiles; i++)
        if (chart_name(files[i])) {
            fputs("chuteperf: plot: '", stderr);
            text_fputs_clean(files[i], stderr);
            fputs("' is the name of a chart or a script, not of a system file: give the chart "
                  "with -o (plot FILE... -o chart.svg)\nTry 'chuteperf --help'.\n", stderr);
            return CLI_BAD_INPUT;
        }
    const char *file = files[0];
    if (nfiles > 1 && (o->timeline || o->opening || o->x_key)) {
        fprintf(stderr, "chuteperf: plot %s takes one system file; several share the forces "
                        "chart only\nTry 'chuteperf --help'.\n",
                o->timeline ? "--timeline" : o->opening ? "--opening" : "--x");
        return CLI_BAD_INPUT;
    }
    if (o->script) {
        const char *dot = strrchr(o->script, '.');
        if (!dot || strcmp(dot, ".gp") != 0) {
            fputs("chuteperf: plot: --script '", stderr);
            text_fputs_clean(o->script, stderr);
            fputs("': the script's file name ends in .gp (a gnuplot script; no other file is "
                  "overwritten with one)\n", stderr);
            return CLI_BAD_INPUT;
        }
    }
    if (o->script && o->output && strcmp(o->script, o->output) == 0) {
        fputs("chuteperf: plot: --script and -o name the same file: the script and the chart "
              "are two files\n", stderr);
        return CLI_BAD_INPUT;
    }
    if (!o->output) {
        fprintf(stderr, "chuteperf: plot: give the chart's file with -o (chart.svg or chart.png)\n");
        return CLI_BAD_INPUT;
    }
    const char *dot = strrchr(o->output, '.');
    int png = dot && !strcmp(dot, ".png");
    if (!dot || (!png && strcmp(dot, ".svg") != 0)) {
        fputs("chuteperf: plot: '", stderr);
        text_fputs_clean(o->output, stderr);
        fputs("': the chart's file name ends in .svg or .png\n", stderr);
        return CLI_BAD_INPUT;
    }
    if (!have_program("gnuplot")) {
        fprintf(stderr, "chuteperf: plot: gnuplot is not installed (Debian: apt-get install "
                        "gnuplot-nox)\n");
        return CLI_IO_ERROR;
    }
    if (o->simulate && !o->timeline) {
        fputs("chuteperf: plot: --simulate draws the simulated history of one case: give "
              "--timeline with it\nTry 'chuteperf --help'.\n", stderr);
        return CLI_BAD_INPUT;
    }
    if (o->n_vary && !o->x_key) {
        fputs("chuteperf: plot: --vary draws with --x section.key, the varied key on the x "
              "axis\n", stderr);
        return CLI_BAD_INPUT;
    }
    if (o->x_key) {
        if (o->timeline || o->opening) {
            fputs("chuteperf: plot: --x draws a sweep, not --timeline or --opening\n", stderr);
            return CLI_BAD_INPUT;
        }
        char *script = NULL;
        size_t len = 0;
        int failed = 0;
        loader *ld = NULL;
        FILE *sf = open_memstream(&script, &len);
        int rc = sf ? plot_sweep(o, file, sf, png, &failed, &ld) : CLI_IO_ERROR;
        char *inputs[] = {(char *)file};
        rc = write_chart(o, inputs, 1, sf, &script, &len, png, ld, rc);
        loader_free(ld);
        return rc == CLI_OK && failed ? CLI_CASE_FAILED : rc;
    }
    if (!o->timeline && !o->opening) {
        one_system *xs = calloc((size_t)nfiles, sizeof *xs);
        if (!xs)
            return CLI_IO_ERROR;
        int rc = CLI_OK, n_open = 0;
        for (int i = 0; i < nfiles && rc == CLI_OK; i++) {
            for (int k = 0; k < i && rc == CLI_OK; k++) {
                if (same_file(files[i], files[k])) {
                    fputs("chuteperf: plot: ", stderr);
                    text_fputs_clean(files[i], stderr);
                    fputs(" is given twice: give each system file once\n", stderr);
                    rc = CLI_BAD_INPUT;
                }
            }
            if (rc == CLI_OK && strcmp(files[i], "-") == 0 && nfiles > 1) {
                fputs("chuteperf: plot: '-' (standard input) with other files: give files\n",
                      stderr);
                rc = CLI_BAD_INPUT;
            }
            if (rc == CLI_OK && (rc = one_open(o, files[i], &xs[i])) == CLI_OK)
                n_open = i + 1;
        }
        char *script = NULL;
        size_t len = 0;
        int case_failed = 0;
        FILE *sf = rc == CLI_OK ? open_memstream(&script, &len) : NULL;
        if (rc == CLI_OK && !sf)
            rc = CLI_IO_ERROR;
        if (rc == CLI_OK)
            rc = plot_forces(o, nfiles, files, sf, png, &case_failed, xs);
        if (sf || rc == CLI_OK) {
            /* every file's loader holds its plugins: any of them may not be
             * the chart; the first's are checked, the files are all inputs */
            rc = write_chart(o, files, (size_t)nfiles, sf, &script, &len, png, xs[0].ld, rc);
        }
        free(script);
        for (int i = n_open; i-- > 0;)
            one_close(&xs[i]);
        free(xs);
        if (rc == CLI_OK && case_failed)
            rc = CLI_CASE_FAILED;
        return rc;
    }
    one_system x;
    int rc = one_open(o, file, &x);
    if (rc != CLI_OK)
        return rc;
    char *script = NULL;
    size_t len = 0;
    FILE *sf = open_memstream(&script, &len);
    int case_failed = 0;
    if (!sf) {
        rc = CLI_IO_ERROR;
    } else if (o->opening) {
        rc = plot_opening(o, &x, sf, png, &case_failed);
    } else if (o->timeline && o->simulate) {
        report_case c = {0};
        chute_event events[SIM_EVENTS];
        char *rows = NULL;
        rc = one_simulated(o, &x, &c, events, &rows);
        case_failed = c.status != CHUTE_OK;
        if (rc == CLI_OK)
            report_gnuplot_history(sf, png, o->units, x.cs, &c, rows ? rows : "");
        free(rows);
    } else if (o->timeline) {
        report_case c;
        rc = one_case(o, &x, &c);
        case_failed = c.status != CHUTE_OK;
        if (rc == CLI_OK)
            report_gnuplot_timeline(sf, png, o->units, x.cs, &c);
    }
    rc = write_chart(o, files, 1, sf, &script, &len, png, x.ld, rc);
    one_close(&x);
    if (rc == CLI_OK && case_failed)
        rc = CLI_CASE_FAILED;
    return rc;
}

/* The speeds of a system's curves: PLOT_SPEEDS across its speeds' range. */
enum { PLOT_SPEEDS = 31 };

static int plot_forces(const options *o, int n, char **files, FILE *sf, int png,
                       int *case_failed, one_system *xs)
{
    (void)files;
    report_series *series = calloc((size_t)n, sizeof *series);
    report_point **curves = calloc((size_t)n, sizeof *curves);
    report_point **cases = calloc((size_t)n, sizeof *cases);
    int rc = series && curves && cases ? CLI_OK : CLI_IO_ERROR;
    for (int i = 0; i < n && rc == CLI_OK; i++) {
        const config_system *cfg = xs[i].cs;
        chain *ch = xs[i].ch;
        double lo = cfg->speeds_ms[0], hi = lo;
        for (size_t k = 1; k < cfg->n_speeds; k++) {
            lo = cfg->speeds_ms[k] < lo ? cfg->speeds_ms[k] : lo;
            hi = cfg->speeds_ms[k] > hi ? cfg->speeds_ms[k] : hi;
        }
        size_t ns = hi > lo ? PLOT_SPEEDS : 1, na = cfg->n_altitudes, nc = config_case_count(cfg);
        /* a paired file: its pairs only (a curve across an altitude's speeds
         * would draw cases the file does not have) */
        int paired = cfg->paired;
        curves[i] = paired ? NULL : calloc(na * ns, sizeof **curves);
        cases[i] = calloc(nc ? nc : 1, sizeof **cases);
        if ((!paired && !curves[i]) || !cases[i]) {
            rc = CLI_IO_ERROR;
            break;
        }
        report_case c;
        for (size_t a = 0; !paired && a < na; a++)
            for (size_t k = 0; k < ns; k++) {
                memset(&c, 0, sizeof c);
                c.release_altitude_m = cfg->release_altitudes_m[a];
                c.landing_altitude_m = isnan(cfg->landing_elevation_m)
                                           ? c.release_altitude_m - cfg->height_above_ground_m
                                           : cfg->landing_elevation_m;
                c.v0_ms = ns > 1 ? lo + (hi - lo) * (double)k / (double)(ns - 1) : lo;
                c.status = chain_run(ch, c.release_altitude_m, c.landing_altitude_m, c.v0_ms,
                                     &c.st, c.error, sizeof c.error);
                int ok = c.status == CHUTE_OK;
                curves[i][a * ns + k] = (report_point){
                    c.release_altitude_m, report_case_v0(&c), /* the speed used */
                    ok && (c.st.have & CHUTE_HAVE_F_O) ? c.st.f_o_n : NAN,
                    ok && (c.st.have & CHUTE_HAVE_F_S) ? c.st.f_s_n : NAN};
            }
        for (size_t k = 0; k < nc; k++) {
            memset(&c, 0, sizeof c);
            config_case_at(cfg, k, &c.release_altitude_m, &c.landing_altitude_m, &c.v0_ms);
            c.status = chain_run(ch, c.release_altitude_m, c.landing_altitude_m, c.v0_ms, &c.st,
                                 c.error, sizeof c.error);
            if (c.status != CHUTE_OK)
                chart_case_failed(o, cfg, &c); /* each failed case of the file, named */
            *case_failed |= c.status != CHUTE_OK;
            int ok = c.status == CHUTE_OK;
            cases[i][k] = (report_point){c.release_altitude_m, report_case_v0(&c),
                                         ok && (c.st.have & CHUTE_HAVE_F_O) ? c.st.f_o_n : NAN,
                                         ok && (c.st.have & CHUTE_HAVE_F_S) ? c.st.f_s_n : NAN};
        }
        series[i] = (report_series){cfg, curves[i], na, ns, cases[i], nc};
    }
    if (rc == CLI_OK)
        report_gnuplot_forces(sf, png, o->units, series, (size_t)n);
    for (int i = 0; curves && cases && i < n; i++) {
        free(curves[i]);
        free(cases[i]);
    }
    free(curves);
    free(cases);
    free(series);
    return rc;
}

struct list_ctx {
    FILE *out;
    int broken;
};

/* What `list` gathers besides the table: which search directories were
 * skipped, to mark them in its "searched:" line. */
struct list_scan {
    struct list_ctx l;
    unsigned char *dir_skipped; /* one per search directory */
    size_t n_dirs;
    int width; /* of the id column: 16 for methods, 17 for canopy types */
};

/* One line per method id found, and per file that has an id but is not what
 * loader_find uses for it (refused, shadowed), so that `list` says why a
 * plugin one installed is not used.  Files and directories passed over as
 * untrusted or not regular are warnings only: they are not plugins. */
static void list_cb(void *ctx, const loader_entry *e)
{
    struct list_scan *s = ctx;
    FILE *out = s->l.out;
    switch (e->kind) {
    case LOADER_ENTRY_BUILTIN:
    case LOADER_ENTRY_PLUGIN:
        fprintf(out, "%-*s %-9s %s\n", s->width, e->id,
                e->kind == LOADER_ENTRY_PLUGIN ? (e->canopy ? "module" : "plugin") : "built-in",
                e->canopy ? e->canopy->summary : e->plugin->summary);
        break;
    case LOADER_ENTRY_REFUSED:
        fprintf(out, "%-*s %-9s %s\n", s->width, e->id, "refused", e->reason);
        fprintf(stderr, "chuteperf: warning: %s\n", e->reason);
        s->l.broken = 1;
        break;
    case LOADER_ENTRY_SHADOWED:
        fprintf(out, "%-*s %-9s '%s' is shadowed by '%s'\n", s->width, e->id, "shadowed",
                e->path, e->winner);
        break;
    case LOADER_ENTRY_SKIPPED:
        fprintf(stderr, "chuteperf: warning: %s; skipped\n", e->reason);
        break;
    case LOADER_ENTRY_DIR_SKIPPED:
        fprintf(stderr, "chuteperf: warning: %s; skipped\n", e->reason);
        if (e->dir < s->n_dirs)
            s->dir_skipped[e->dir] = 1;
        break;
    }
}

/* Exit status 0 whatever it finds: a broken plugin is a finding of `list`,
 * not a failure of it. */
static int cmd_list(const options *o)
{
    loader *ld = open_loader();
    if (!ld)
        return CLI_BAD_INPUT;
    char *buf = NULL;
    size_t len = 0;
    size_t n_dirs = loader_dir_count(ld);
    unsigned char *skipped = calloc(n_dirs ? n_dirs : 1, 1);
    FILE *out = skipped ? open_memstream(&buf, &len) : NULL;
    if (!out) {
        free(skipped);
        loader_free(ld);
        return CLI_IO_ERROR;
    }
    struct list_scan s = {{out, 0}, skipped, n_dirs, 16};
    loader_scan(ld, list_cb, &s);
    fprintf(out, "\ncanopy types ([canopy] type; describe canopy:<type>):\n");
    for (size_t i = 0; i < canopy_count(); i++)
        fprintf(out, "%-17s %-9s %s\n", canopy_at(i)->id, "built-in", canopy_at(i)->summary);
    s.width = 17;
    loader_scan_canopies(ld, list_cb, &s);
    fprintf(out, "\nsearched:");
    for (size_t i = 0; i < n_dirs; i++)
        fprintf(out, "%s %s%s", i ? "," : "", loader_dir(ld, i),
                skipped[i] ? " (skipped)" : "");
    fputc('\n', out);
    fclose(out);
    int rc = emit(o, ld, buf, len);
    free(buf);
    free(skipped);
    loader_free(ld);
    return rc;
}

/* describe canopy:<type>: the type's constants and their sources. */
static int describe_canopy(const options *o, const char *type)
{
    const canopy_module *m = canopy_find(type);
    loader *ld = NULL;
    if (!m) {
        char msg[3000];
        ld = open_loader();
        if (!ld)
            return CLI_BAD_INPUT;
        if (loader_find_canopy(ld, type, &m, msg, sizeof msg) != 0) {
            char shown[80];
            snprintf(shown, sizeof shown, "%.64s%s", type, strlen(type) > 64 ? "..." : "");
            text_sanitize(shown, 0);
            if (!loader_valid_id(type))
                fprintf(stderr, "chuteperf: describe: unknown canopy type '%s'", shown);
            else
                fprintf(stderr, "chuteperf: describe: %s", msg);
            fprintf(stderr, "; the built-in types: %s", canopy_type_ids[0]);
            for (size_t i = 1; canopy_type_ids[i]; i++)
                fprintf(stderr, ", %s", canopy_type_ids[i]);
            fputc('\n', stderr);
            loader_free(ld);
            return CLI_BAD_INPUT;
        }
    }
    char *buf = NULL;
    size_t len = 0;
    FILE *out = open_memstream(&buf, &len);
    int rc = CLI_IO_ERROR;
    if (out) {
        canopy_describe(out, m);
        fclose(out);
        rc = emit(o, ld, buf, len);
        free(buf);
    }
    loader_free(ld);
    return rc;
}

/* A plugin's notes on its parameters (ABI 1.5), where its struct has them. */
static const chute_param_note *plugin_notes(const chute_plugin *p)
{
    return p->hdr.minor >= 5 && p->hdr.size >= CHUTE_PLUGIN_SIZE_1_5 ? p->notes : NULL;
}

struct describe_list {
    FILE *out;
};

static void describe_list_cb(void *ctx, const loader_entry *e)
{
    struct describe_list *d = ctx;
    if ((e->kind == LOADER_ENTRY_BUILTIN || e->kind == LOADER_ENTRY_PLUGIN) && !e->canopy)
        fprintf(d->out, "  %-18s %s\n", e->id, e->plugin->summary);
}

/* describe with no argument: the sections a system file may have. */
static int describe_sections(const options *o)
{
    loader *ld = open_loader();
    if (!ld)
        return CLI_BAD_INPUT;
    char *buf = NULL;
    size_t len = 0;
    FILE *out = open_memstream(&buf, &len);
    if (!out) {
        loader_free(ld);
        return CLI_IO_ERROR;
    }
    fputs("The sections of a system file (chuteperf describe SECTION for one's keys):\n\n"
          "host sections:\n", out);
    const char *summary;
    for (size_t i = 0; i < config_host_section_count(); i++) {
        const char *name = config_host_section(i, &summary);
        fprintf(out, "  %-18s %s\n", name, summary);
    }
    fputs("\none section per stage of the chain, named by the method's id:\n", out);
    struct describe_list d = {out};
    loader_scan(ld, describe_list_cb, &d);
    fputs("\ncanopy:TYPE gives a canopy type's constants (chuteperf list names the types);\n"
          "chuteperf new --chain A,B,... writes a whole file to start from.\n", out);
    fclose(out);
    int rc = emit(o, ld, buf, len);
    free(buf);
    loader_free(ld);
    return rc;
}

static int cmd_describe(const options *o, const char *name)
{
    if (!name)
        return describe_sections(o);
    if (strncmp(name, "canopy:", 7) == 0)
        return describe_canopy(o, name + 7);
    char *buf = NULL;
    size_t len = 0;
    const chute_param *host = config_host_table(name);
    loader *ld = NULL;
    const chute_plugin *p = NULL;
    if (!host) {
        ld = open_loader();
        if (!ld)
            return CLI_BAD_INPUT;
        char err[2048];
        if (loader_find(ld, name, &p, err, sizeof err) != 0) {
            /* the likely slip: a host section's name, or a method's, misspelt */
            const char *meant = loader_valid_id(name) ? loader_suggest(ld, name) : NULL;
            for (size_t i = 0; i < config_host_section_count(); i++)
                meant = suggest_better(name, config_host_section(i, NULL), meant);
            fprintf(stderr, "chuteperf: describe: %s%s%s%s\n", err,
                    meant ? " (did you mean '" : "", meant ? meant : "", meant ? "'?)" : "");
            loader_free(ld);
            return CLI_BAD_INPUT;
        }
    }
    FILE *out = open_memstream(&buf, &len);
    if (!out) {
        loader_free(ld);
        return CLI_IO_ERROR;
    }
    if (host && !strcmp(name, "dispersion"))
        fputs("[dispersion]\n"
              "; montecarlo's distributions: each key is section.key (section.key[i] for\n"
              "; item i of a list) of a numeric parameter, conditions.release_altitude or\n"
              "; conditions.speed (each replaces the file's list), or\n"
              "; atmosphere.temperature_offset; each argument in the parameter's units:\n"
              ";   normal(mean, standard deviation)\n"
              ";   uniform(min, max)\n"
              ";   truncnormal(mean, standard deviation, min, max)\n"
              ";   lognormal(median, standard deviation of the natural log)\n"
              ";   triangular(min, mode, max)\n"
              "; a draw outside the parameter's range is an error (use truncnormal)\n"
              "; load.weight = normal(250 lb, 15 lb)\n"
              "; conditions.speed = uniform(110 kt, 130 kt)\n",
              out);
    else if (host)
        config_describe(out, name, NULL, host, config_host_notes(name), NULL);
    else
        config_describe(out, p->id, p->summary, p->params, plugin_notes(p), NULL);
    fclose(out);
    int rc = emit(o, ld, buf, len);
    free(buf);
    loader_free(ld);
    return rc;
}

/* new --chain A,B,... [--canopy TYPE]: the text of a complete system file
 * (every section the chain needs, every required key with a typical value
 * and its source, optional keys commented out) into out; include and omit
 * as config_describe's. */
/* A key new sets in a stage's section (its search of a choice the chain
 * needs: static_line's mode before line deployment). */
typedef struct new_override {
    const char *section, *key, *value;
} new_override;

static int new_text(FILE *out, const char *chain_ids, const char *canopy, loader *ld,
                    const char *const *include, const char *const *omit,
                    const new_override *ov, const char *const *typical, units *si, char *err,
                    size_t errlen)
{
    char shell[600];
    snprintf(shell, sizeof shell, "%s", chain_ids);
    for (char *c = shell, *w = shell; ; c++) /* "a, b" as the command line had it: "a,b" */
        if (*c != ' ' && !(*w++ = *c))
            break;
    fprintf(out, "; A system file to start from, written by chuteperf new --chain %s --canopy %s%s.\n"
                 "; Every required key has a typical value with its source (the canopy type's\n"
                 "; own where it gives one%s): replace them with\n"
                 "; your system's.  Optional keys are commented out: remove the ';' to give\n"
                 "; one.  `chuteperf describe SECTION` says more of each key; `chuteperf check\n"
                 "; FILE` checks the file.\n\n", shell, canopy, si ? " --units si" : "",
            si ? "; in SI units" : "");
    /* (a name without commas: a CSV's first field) */
    const char *sys_values[] = {"name", "new system: replace with its name", "chain", chain_ids,
                                NULL};
    config_template t = {sys_values, include, omit, NULL, si};
    config_describe(out, "system", NULL, config_host_table("system"), NULL, &t);
    static const char *const host[] = {"conditions", "load", "canopy", "lines", "strength"};
    const char *canopy_values[] = {"type", canopy, NULL};
    for (size_t i = 0; i < sizeof host / sizeof host[0]; i++) {
        int is_canopy = !strcmp(host[i], "canopy");
        config_template h = {is_canopy ? canopy_values : NULL, include, omit,
                             is_canopy ? typical : NULL, si};
        fputc('\n', out);
        config_describe(out, host[i], NULL, config_host_table(host[i]),
                        config_host_notes(host[i]), &h);
    }
    char ids[600];
    snprintf(ids, sizeof ids, "%s", chain_ids);
    for (char *save = NULL, *id = strtok_r(ids, ", ", &save); id;
         id = strtok_r(NULL, ", ", &save)) {
        const chute_plugin *p;
        if (loader_find(ld, id, &p, err, errlen) != 0)
            return -1;
        if (!p->params[0].key)
            continue; /* a stage without keys needs no section */
        const char *vals[3] = {NULL, NULL, NULL};
        if (ov && ov->section && !strcmp(ov->section, p->id)) {
            vals[0] = ov->key;
            vals[1] = ov->value;
        }
        config_template st = {vals, include, omit, NULL, si};
        fputc('\n', out);
        config_describe(out, p->id, p->summary, p->params, plugin_notes(p), &st);
    }
    return 0;
}

/* The file of new_text, read and its chain made as check would: 0, or -1
 * with why in err; the chain's host inputs in *inputs. */
static int new_check(const char *text, size_t len, units *u, loader *ld, unsigned *inputs,
                     char *err, size_t errlen)
{
    FILE *f = fmemopen((void *)text, len ? len : 1, "r");
    if (!f) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    config_system *cs = config_load_stream("the file new would write", f, u, ld, err, errlen);
    fclose(f);
    chain *ch = cs ? chain_new(cs, err, errlen) : NULL;
    if (ch)
        *inputs = chain_inputs(ch);
    int ok = ch != NULL;
    chain_free(ch);
    config_free(cs);
    return ok ? 0 : -1;
}

static int cmd_new(const options *o)
{
    if (!o->chain) {
        fputs("chuteperf: new: give the chain, --chain static_line,inflation,descent (chuteperf "
              "describe lists the methods)\nTry 'chuteperf --help'.\n", stderr);
        return CLI_BAD_INPUT;
    }
    const char *canopy = o->canopy ? o->canopy : "extended_skirt";
    char err[4400];
    units *u = units_open(err, sizeof err);
    if (!u) {
        fprintf(stderr, "chuteperf: %s\n", err);
        return CLI_BAD_INPUT;
    }
    loader *ld = open_loader();
    if (!ld) {
        units_close(u);
        return CLI_BAD_INPUT;
    }
    const canopy_module *new_canopy = canopy_find(canopy);
    {
        const canopy_module *m = new_canopy;
        if (!m && loader_find_canopy(ld, canopy, &m, err, sizeof err) != 0) {
            const char *meant = strstr(err, "did you mean") ? NULL
                                                            : config_canopy_suggest(ld, canopy);
            fprintf(stderr, "chuteperf: new: --canopy: %s%s%s%s\n", err,
                    meant ? " (did you mean '" : "", meant ? meant : "", meant ? "'?)" : "");
            loader_free(ld);
            units_close(u);
            return CLI_BAD_INPUT;
        }
        new_canopy = m;
    }
    /* "a,b, c" as the file writes it: "a, b, c" */
    char spec[600] = "";
    char ids[600];
    snprintf(ids, sizeof ids, "%s", o->chain);
    for (char *save = NULL, *id = strtok_r(ids, ", ", &save); id;
         id = strtok_r(NULL, ", ", &save)) {
        size_t w = strlen(spec);
        snprintf(spec + w, sizeof spec - w, "%s%s", w ? ", " : "", id);
    }
    /* First with every key a stage may read, then without the ones the
     * chain's stages say they do not (K, the launch speeds) */
    static const char *const all[] = {"k_factor", "speeds", NULL};
    /* with a canopy type that gives no fill constant or growth exponent */
    static const char *const more[] = {"k_factor", "speeds", "fill_constant", "growth_exponent",
                                       NULL};
    /* or the stage's own, where the type takes none of its own (Haak's
     * filling equation): staged reefing's per stage */
    static const char *const stage_own[] = {"k_factor", "speeds", "fill_constants",
                                            "growth_exponents", NULL};
    const char *const *inc = all;
    const char *omit[3] = {NULL, NULL, NULL};
    /* each typical value the canopy type gives, its own */
    const char *typical[22];
    char typical_buf[2000];
    canopy_new_typicals(new_canopy, typical, typical_buf, sizeof typical_buf);
    units *in_si = o->units == UNITS_SI ? u : NULL; /* new --units si */
    char *text = NULL;
    size_t len = 0;
    int rc = CLI_OK;
    new_override ov = {NULL, NULL, NULL};
    for (int pass = 0; pass < 2 && rc == CLI_OK; pass++) {
        unsigned inputs = 0;
        int grc = -1;
        /* the typical values, else one stage's choice changed (the first
         * that makes the chain join: a static line's mode, say) */
        for (size_t si = 0, pi = 0, ci = 0;;) {
            free(text);
            text = NULL;
            FILE *out = open_memstream(&text, &len);
            if (!out) {
                rc = CLI_IO_ERROR;
                break;
            }
            grc = new_text(out, spec, canopy, ld, inc, omit, &ov, typical, in_si, err,
                           sizeof err);
            fclose(out);
            char why[4400];
            if (grc == 0 && new_check(text, len, u, ld, &inputs, why, sizeof why) == 0)
                break;
            if (grc == 0 && !ov.section)
                snprintf(err, sizeof err, "%s", why); /* the typical values' failure */
            if (grc != 0 || pass)
                break;
            int law = strstr(why, "fill constant") || strstr(why, "growth exponent") ||
                      strstr(why, "fill_constant") || strstr(why, "growth_exponent");
            if (law && inc != stage_own) {
                /* the canopy's own n and j with their typical values, else the
                 * stage's */
                inc = inc == all ? more : stage_own;
                continue;
            }
            /* the next choice to try: stage si, its parameter pi, choice ci */
            const chute_plugin *p = NULL;
            int found = 0;
            char idb[600];
            while (!found) {
                snprintf(idb, sizeof idb, "%s", spec);
                char *save = NULL, *id = strtok_r(idb, ", ", &save);
                for (size_t k = 0; id && k < si; k++)
                    id = strtok_r(NULL, ", ", &save);
                if (!id || loader_find(ld, id, &p, why, sizeof why) != 0)
                    break;
                const chute_param *q = &p->params[pi];
                if (!q->key) {
                    si++, pi = 0, ci = 0;
                    continue;
                }
                if (q->kind != CHUTE_PARAM_ENUM || !q->choices[ci]) {
                    pi++, ci = 0;
                    continue;
                }
                ov = (new_override){p->id, q->key, q->choices[ci++]};
                found = 1;
            }
            if (!found) {
                grc = -1;
                break;
            }
        }
        if (rc != CLI_OK)
            break;
        if (grc != 0 || (pass && new_check(text, len, u, ld, &inputs, err, sizeof err) != 0)) {
            fprintf(stderr, "chuteperf: new: no file for --chain %s --canopy %s passes check "
                            "(with the typical values, and each choice tried): ",
                    o->chain, canopy);
            print_error(err);
            rc = CLI_BAD_INPUT;
            break;
        }
        size_t n = 0;
        if (!(inputs & CHUTE_INPUT_K_FACTOR))
            omit[n++] = "k_factor";
        if (!(inputs & CHUTE_INPUT_SPEED))
            omit[n++] = "speeds";
    }
    if (rc == CLI_OK)
        rc = emit(o, ld, text, len);
    free(text);
    loader_free(ld);
    units_close(u);
    return rc;
}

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
