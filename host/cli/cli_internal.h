/* What the commands of the command line share (cli/README.md): the parsed
 * options, the outputs of a command committed together, loading a system
 * and its chain, the conditions the command line overrides, the cases'
 * checks and warnings.  Internal to cli/. */
#ifndef CHUTEPERF_CLI_INTERNAL_H
#define CHUTEPERF_CLI_INTERNAL_H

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
#include "output/charts.h"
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

/* The outputs of one command, opened once the inputs are known to be good
 * and all before anything is written.  What the command reads may not be
 * written over (its input files, and the program itself, libchuteperf and
 * every plugin it has loaded), nor may two of its outputs be the same. */
typedef struct outputs {
    output_set *set;
    char **inputs;
} outputs;

#define CLOSED_FORM_EXTRAS 5

/* The cases of one system outside the closed form's range: counted, the
 * first named, for one warning at the system's end. */
typedef struct outside_count {
    size_t n;
    char first[96], why[600];
} outside_count;

/* What a command opens first and closes last: the unit system and the
 * plugin loader (session_open says on stderr what failed). */
typedef struct session {
    units *u;
    loader *ld;
} session;

/* One system and its chain, for timeline and plot. */
typedef struct one_system {
    units *u;
    loader *ld;
    config_system *cs;
    chain *ch;
} one_system;

/* 1 if s is a plain decimal number: blanks, a sign, digits with at most one
 * '.', an exponent e[+-]digits, blanks; never strtod's hexadecimal, inf or
 * nan. */
int plain_decimal(const char *s);

/* The name standard input has in messages ("run -"). */
extern const char stdin_name[];

/* A name that is a chart's or a script's, not a system file's: the slip of
 * `plot t10.ini t10.svg` without -o. */
int chart_name(const char *name);

/* Read a system file ("-": standard input) with the --set values. */
config_system *load_system(const options *o, const char *file, units *u, loader *ld,
                           char *err, size_t errlen);

/* An option the command would not use is refused, with the one it takes. */
int refuse_case_options(const options *o, const char *cmd, int one_case);

int usage_error(const char *fmt, const char *arg);

loader *open_loader(void);

/* Open the session: CLI_OK, or CLI_BAD_INPUT (said on stderr). */
int session_open(session *s);
void session_close(session *s);

/* A system file of the session with the --set values and the command
 * line's conditions, and its chain (its unread keys warned, its speeds
 * settled): CLI_OK, or CLI_BAD_INPUT (said; *cs and *ch as far as they got,
 * for the caller to free). */
int session_system(const options *o, const session *s, const char *file, config_system **cs,
                   chain **ch);

/* A message on stderr, cleaned of control characters and bytes that are not
 * UTF-8 (file names from the command line may hold anything). */
void print_error(const char *msg);

/* One more output: dest of the option `option` (NULL or "-": standard
 * output, as '-' is standard input for a system file). */
int outputs_add(outputs *os, const char *option, const char *dest, output **out);

/* Every output complete: all installed together.  Ends the set. */
int outputs_commit(outputs *os);

/* Give up: every destination left as it was.  Ends the set (if begun). */
void outputs_abort(outputs *os);

/* The one output -o of a command. */
int open_output(const options *o, char *const *inputs, size_t n_inputs, const loader *ld,
                outputs *os, output **out);

/* Write a finished buffer (list, describe) to the output. */
int write_buffer(const options *o, const loader *ld, const char *data, size_t len);

/* Apply --altitudes / --speeds. */
int override_conditions(const options *o, units *u, config_system *cs);

/* One case through the chain, its margins, and its failure on stderr. */
void compute_case(const options *o, const config_system *cs, chain *ch,
                  report_case *c);

extern const report_extra closed_form_extras[CLOSED_FORM_EXTRAS];

/* run's landing columns where a system has a wind (cli/landing.c): the
 * drift, the landing point along and across the track, the landing speed
 * and energy.  case_landing: case c's into values[0..LANDING_EXTRAS - 1]
 * (NaN where the system has no wind or the case no descent); -1 with why
 * where the wind does not reach the case's altitudes. */
#define LANDING_EXTRAS 10
extern const report_extra landing_extras[LANDING_EXTRAS];
int case_landing(const config_system *cs, chain *ch, const report_case *c, double *values,
                 char *why, size_t why_len);
/* A case that fails after its chain computed it (--ground-check's
 * simulation, the drift): no number of it is printed, its row says why
 * (values: its n extra quantities, all NaN). */
void cli_case_fails(report_case *c, int rc, const char *why, double *values, size_t n);
/* Case c's landing into values[at..] (of n extras); a wind that does not
 * reach its altitudes fails it, said. */
void cli_case_landing(const options *o, const config_system *cs, chain *ch, report_case *c,
                      double *values, size_t at, size_t n);

/* Case c's indicators into values[0..CLOSED_FORM_EXTRAS - 1], the table's
 * note under it into note (c->note where outside the range), counted. */
void case_validity(const options *o, const config_system *cs, const chain *ch,
                   report_case *c, double *values, char *note, size_t note_len,
                   outside_count *out);

/* The warning, once per system, that some of its cases lie outside the
 * closed form's range. */
void warn_outside(const config_system *cs, const outside_count *out, size_t n_cases);

/* --ground-check: the altitude lost to full open and whether the canopy
 * opens above the ground, from a simulation of the case c, into values[0]
 * and values[1]; CHUTE_OK, or the failing status with why in err.  Nothing
 * is printed: the case's own closed form, run after it, says first. */
int ground_check_case(const options *o, const config_system *cs, chain *ch,
                      sim_workspace *ws, const report_case *c, double values[2],
                      char *err, size_t errlen);

/* Where no stage of the chain reads the launch speed (a free fall's own
 * terminal velocity), each altitude is one case, whatever speeds the file
 * or --speeds gives (warned about): not one row per ignored speed. */
void settle_speeds(config_system *cs, const chain *ch, int warn_option);

int same_file(const char *a, const char *b);

/* The smallest margin of a computed case: of its members against F_s and
 * F_o, and of the loads the stages declare (NaN where it has none). */
double case_min_margin(const margin_result *m);

/* Exit status 0 whatever it finds: a broken plugin is a finding of `list`,
 * not a failure of it. */
int cmd_list(const options *o);

int cmd_describe(const options *o, const char *name);

int cmd_new(const options *o);

int cmd_montecarlo(const options *o, const char *file);

int cmd_merge(const options *o, int nfiles, char **files);

void one_close(one_system *x);

int one_open(const options *o, const char *file, one_system *x);

/* The case of --altitude and --speed (default: the file's first case),
 * computed. */
int cli_one_case(const options *o, one_system *x, report_case *c);

/* The conditions of that case. */
int cli_one_case_conditions(const options *o, one_system *x, report_case *c);

int cmd_plot(const options *o, int nfiles, char **files);

int cmd_run(const options *o, int nfiles, char **files, int check_only);

int cmd_simulate(const options *o, const char *file);

/* --simulate: the case of --altitude and --speed simulated into c, its
 * events (kept in *events, SIM_EVENTS of them) c's; with rows, the history
 * in the output's units (malloc'd).  CLI_OK, or an exit status (said). */
int one_simulated(const options *o, one_system *x, report_case *c, chute_event *events,
                  char **rows);

int cmd_timeline(const options *o, const char *file);

/* Standard input, read whole once: a sweep reads its system once per
 * variant.  Returns the text (NUL-ended, *len bytes), or NULL. */
char *slurp_stdin(size_t *len);

/* Every --vary against the base system, into ax[0..*n-1] (freed by the
 * caller, *n of them parsed), and the variants they make (*total, at most
 * SWEEP_MAX_VARIANTS).  Returns CLI_OK, or CLI_BAD_INPUT said on stderr. */
int parse_axes(const options *o, units *u, config_system *base, sweep_axis *ax,
               size_t *n, size_t *total);

/* One variant of a sweep: the system with the --set values and the
 * variant's, its chain, and the varied keys' values (SI). */
int sweep_variant(const options *o, const char *file, const char *text, size_t text_len,
                  const sweep_axis *ax, size_t n_ax, size_t v, units *u, loader *ld,
                  config_set *sets, config_system **cs, chain **ch, double *values);

/* sweep FILE --vary ...: every variant (the full factorial of the axes, the
 * first the slowest), each with every case of the file's grid, as run
 * prints them, with a column per varied key.  Every variant is read and its
 * chain made before anything is printed. */
int cmd_sweep(const options *o, const char *file);

/* The commands, each in its own file: cmd_run.c (run, check), cmd_sweep.c,
 * cmd_montecarlo.c (montecarlo, merge), cmd_simulate.c (simulate,
 * timeline), cmd_plot.c, cmd_info.c (list, describe, new). */

#endif
