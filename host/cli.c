#include "cli.h"

#include "chain.h"
#include "chuteperf/physics.h"
#include "config.h"
#include "loader.h"
#include "report.h"
#include "units.h"

#include <errno.h>
#include <libgen.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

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
    "  check FILE...      validate system files and the plugins they name; compute\n"
    "                     nothing\n"
    "  list               list the deployment methods found, with their summaries\n"
    "  describe SECTION   print an INI template for a method (static_line, ...) or a\n"
    "                     host section (system, conditions, load, canopy, lines,\n"
    "                     strength)\n"
    "  timeline FILE      the events of one case in order, with times, speeds and\n"
    "                     forces (--altitude, --speed; default the file's first case)\n"
    "  plot FILE -o F.svg|F.png\n"
    "                     chart of F_o and F_s against launch speed, one curve per\n"
    "                     release altitude, with the line strength; with --timeline,\n"
    "                     the speeds of load and canopy against time for one case\n"
    "                     (needs gnuplot: Debian package gnuplot-nox)\n"
    "\n"
    "Options:\n"
    "  --format table|csv|json  output format of run and timeline (default: table)\n"
    "  --units imperial|si    output units (default: imperial: ft, ft/s, s, lbf;\n"
    "                         si: m, m/s, s, N)\n"
    "  -o, --output FILE      write the results to FILE instead of standard output;\n"
    "                         FILE is replaced only when the run succeeds\n"
    "  --altitudes LIST       release altitudes for run, overriding [conditions]\n"
    "                         (e.g. \"6500 ft, 11500 ft\")\n"
    "  --speeds LIST          launch speeds for run, overriding [conditions]\n"
    "                         (e.g. \"60 kt, 90 kt\")\n"
    "  --altitude H           release altitude of the timeline's case (\"6500 ft\")\n"
    "  --speed V              launch speed of the timeline's case (\"90 kt\")\n"
    "  --timeline             plot the timeline of one case instead of the forces\n"
    "  -h, --help             show this help\n"
    "  -V, --version          show the version\n"
    "\n"
    "Plugins are looked up in CHUTEPERF_PLUGIN_PATH (absolute directories separated\n"
    "by ':'), then next to the executable, then in the installed plugin directory.\n"
    "\n"
    "Exit status: 0 all cases computed; 1 a case failed (the others are printed);\n"
    "2 bad usage, system file or plugin (nothing is printed); 3 output not written.\n";

typedef struct options {
    report_format format;
    units_system units;
    const char *output;
    const char *altitudes;
    const char *speeds;
    const char *altitude; /* timeline, plot --timeline: one case */
    const char *speed;
    int timeline;         /* plot --timeline */
} options;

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

/* A temporary file beside `path` ("path.tmpXXXXXX" in tmp), with the mode a
 * new file gets under the umask (mkstemp's is 0600).  Returns the fd or -1. */
static int temp_beside(const char *path, char *tmp, size_t len)
{
    snprintf(tmp, len, "%s.tmpXXXXXX", path);
    int fd = mkstemp(tmp);
    if (fd < 0)
        return -1;
    mode_t mask = umask(0);
    umask(mask);
    if (fchmod(fd, 0666 & ~mask) != 0) {
        close(fd);
        unlink(tmp);
        return -1;
    }
    return fd;
}

/* Write the buffer to the output: stdout, or FILE through a temporary file in
 * its directory renamed over it, so that FILE is never left partial. */
static int emit(const options *o, const char *data, size_t len)
{
    if (!o->output) {
        if (fwrite(data, 1, len, stdout) != len || fflush(stdout) != 0) {
            fprintf(stderr, "chuteperf: cannot write the results: %s\n", strerror(errno));
            return CLI_IO_ERROR;
        }
        return CLI_OK;
    }
    size_t n = strlen(o->output);
    char *tmp = malloc(n + 16);
    if (!tmp)
        return CLI_IO_ERROR;
    int fd = temp_beside(o->output, tmp, n + 16);
    if (fd < 0) {
        fprintf(stderr, "chuteperf: '%s': cannot create a temporary file beside it: %s\n",
                o->output, strerror(errno));
        free(tmp);
        return CLI_IO_ERROR;
    }
    FILE *f = fdopen(fd, "wb");
    int ok = f && fwrite(data, 1, len, f) == len && fflush(f) == 0 && fsync(fd) == 0;
    int saved = errno;
    if (f)
        ok = (fclose(f) == 0) && ok;
    else
        close(fd);
    if (ok && rename(tmp, o->output) != 0) {
        saved = errno;
        ok = 0;
    }
    if (!ok) {
        fprintf(stderr, "chuteperf: '%s': cannot write the results: %s\n", o->output,
                strerror(saved));
        unlink(tmp);
        free(tmp);
        return CLI_IO_ERROR;
    }
    free(tmp);
    return CLI_OK;
}

/* Apply --altitudes / --speeds. */
static int override_conditions(const options *o, units *u, config_system *cs)
{
    char msg[512];
    const chute_param *t = config_host_table("conditions");
    if (o->altitudes) {
        int n = config_parse_list(u, o->altitudes, CHUTE_DIM_LENGTH, t[0].min, t[0].max,
                                  cs->release_altitudes_m, CONFIG_MAX_LIST, msg, sizeof msg);
        if (n < 0) {
            fprintf(stderr, "chuteperf: --altitudes: %s\n", msg);
            return -1;
        }
        cs->n_altitudes = (size_t)n;
        for (size_t i = 0; i < cs->n_altitudes; i++)
            if (cs->release_altitudes_m[i] - cs->height_above_ground_m < CHUTE_ATMOSPHERE_MIN_M) {
                fprintf(stderr, "chuteperf: --altitudes: %g m puts the landing zone below %g m, "
                                "the bottom of the atmosphere model\n",
                        cs->release_altitudes_m[i], CHUTE_ATMOSPHERE_MIN_M);
                return -1;
            }
    }
    if (o->speeds) {
        int n = config_parse_list(u, o->speeds, CHUTE_DIM_SPEED, t[2].min, t[2].max,
                                  cs->speeds_ms, CONFIG_MAX_LIST, msg, sizeof msg);
        if (n < 0) {
            fprintf(stderr, "chuteperf: --speeds: %s\n", msg);
            return -1;
        }
        cs->n_speeds = (size_t)n;
    }
    if (cs->paired && cs->n_altitudes != cs->n_speeds) {
        fprintf(stderr, "chuteperf: %s pairs altitudes with speeds ([conditions] combine = "
                        "paired): give as many speeds as altitudes (%zu and %zu)\n",
                cs->path, cs->n_speeds, cs->n_altitudes);
        return -1;
    }
    return 0;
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
    char *buf = NULL;
    size_t buflen = 0;
    FILE *out = NULL;
    if (!systems || !chains) {
        status = CLI_IO_ERROR;
        goto done;
    }
    /* Every file is parsed and every stage created before anything is
     * computed: bad input never leaves partial output. */
    for (int i = 0; i < nfiles; i++) {
        systems[i] = config_load(files[i], u, ld, err, sizeof err);
        if (!systems[i]) {
            fprintf(stderr, "%s\n", err);
            status = CLI_BAD_INPUT;
            goto done;
        }
        if (override_conditions(o, u, systems[i]) != 0) {
            status = CLI_BAD_INPUT;
            goto done;
        }
        chains[i] = chain_new(systems[i], err, sizeof err);
        if (!chains[i]) {
            fprintf(stderr, "%s\n", err);
            status = CLI_BAD_INPUT;
            goto done;
        }
    }
    out = open_memstream(&buf, &buflen);
    if (!out) {
        status = CLI_IO_ERROR;
        goto done;
    }
    if (check_only) {
        for (int i = 0; i < nfiles; i++)
            fprintf(out, "%s: ok: %s; chain %zu stages; %zu cases\n", files[i],
                    systems[i]->name, systems[i]->n_stages,
                    config_case_count(systems[i]));
    } else {
        if (o->format == REPORT_CSV)
            report_csv_header(out, o->units);
        else if (o->format == REPORT_JSON)
            report_json_begin(out, o->units);
        for (int i = 0; i < nfiles; i++) {
            config_system *cs = systems[i];
            size_t n = config_case_count(cs);
            report_case *cases = calloc(n, sizeof *cases);
            if (!cases) {
                status = CLI_IO_ERROR;
                goto done;
            }
            for (size_t k = 0; k < n; k++) {
                report_case *c = &cases[k];
                config_case_at(cs, k, &c->release_altitude_m, &c->landing_altitude_m, &c->v0_ms);
                c->status = chain_run(chains[i], c->release_altitude_m, c->landing_altitude_m,
                                      c->v0_ms, &c->st, c->error, sizeof c->error);
                margin_compute(cs, &c->st, &c->margin);
                if (c->status != CHUTE_OK) {
                    char name[96];
                    report_case_name(name, sizeof name, o->units, c);
                    fprintf(stderr, "chuteperf: %s: case %s: %s\n", cs->path, name, c->error);
                    status = CLI_CASE_FAILED;
                }
            }
            if (o->format == REPORT_CSV)
                report_csv_rows(out, o->units, cs, cases, n);
            else if (o->format == REPORT_JSON)
                report_json_system(out, o->units, cs, cases, n, i == 0);
            else
                report_table(out, o->units, cs, cases, n);
            /* The table carries its warnings; for CSV and JSON they go to
             * stderr (the document holds the margins). */
            if (o->format != REPORT_TABLE)
                report_margin_warnings(stderr, "chuteperf: ", o->units, cs, cases, n);
            free(cases);
        }
    }
    if (!check_only && o->format == REPORT_JSON)
        report_json_end(out);
    if (fclose(out) != 0) {
        out = NULL;
        status = CLI_IO_ERROR;
        goto done;
    }
    out = NULL;
    {
        int rc = emit(o, buf, buflen);
        if (rc != CLI_OK)
            status = rc;
    }
done:
    if (out)
        fclose(out);
    free(buf);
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
    x->cs = config_load(file, x->u, x->ld, err, sizeof err);
    if (!x->cs || override_conditions(o, x->u, x->cs) != 0 ||
        !(x->ch = chain_new(x->cs, err, sizeof err))) {
        if (!x->cs || !x->ch)
            fprintf(stderr, "%s\n", err);
        one_close(x);
        return CLI_BAD_INPUT;
    }
    return CLI_OK;
}

/* The case of --altitude and --speed (default: the file's first case). */
static int one_case(const options *o, one_system *x, report_case *c)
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
        c->landing_altitude_m = c->release_altitude_m - cs->height_above_ground_m;
        if (c->landing_altitude_m < CHUTE_ATMOSPHERE_MIN_M) {
            fprintf(stderr, "chuteperf: --altitude: '%s' puts the landing zone below %g m, the "
                            "bottom of the atmosphere model\n", o->altitude, CHUTE_ATMOSPHERE_MIN_M);
            return CLI_BAD_INPUT;
        }
    }
    if (o->speed && config_parse_list(x->u, o->speed, CHUTE_DIM_SPEED, t[2].min, t[2].max,
                                      &c->v0_ms, 1, msg, sizeof msg) < 0) {
        fprintf(stderr, "chuteperf: --speed: %s\n", msg);
        return CLI_BAD_INPUT;
    }
    c->status = chain_run(x->ch, c->release_altitude_m, c->landing_altitude_m, c->v0_ms, &c->st,
                          c->error, sizeof c->error);
    margin_compute(cs, &c->st, &c->margin);
    if (c->status != CHUTE_OK) {
        char name[96];
        report_case_name(name, sizeof name, o->units, c);
        fprintf(stderr, "chuteperf: %s: case %s: %s\n", cs->path, name, c->error);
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
    rc = one_case(o, &x, &c);
    if (rc == CLI_OK) {
        char *buf = NULL;
        size_t len = 0;
        FILE *out = open_memstream(&buf, &len);
        if (!out) {
            rc = CLI_IO_ERROR;
        } else {
            report_timeline(out, o->format, o->units, x.cs, &c);
            fclose(out);
            rc = emit(o, buf, len);
            if (rc == CLI_OK && c.status != CHUTE_OK)
                rc = CLI_CASE_FAILED;
        }
        free(buf);
    }
    one_close(&x);
    return rc;
}

/* gnuplot on the PATH, or NULL. */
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

static int cmd_plot(const options *o, const char *file)
{
    if (!o->output) {
        fprintf(stderr, "chuteperf: plot: give the chart's file with -o (chart.svg or chart.png)\n");
        return CLI_BAD_INPUT;
    }
    const char *dot = strrchr(o->output, '.');
    int png = dot && !strcmp(dot, ".png");
    if (!dot || (!png && strcmp(dot, ".svg") != 0)) {
        fprintf(stderr, "chuteperf: plot: '%s': the chart's file name ends in .svg or .png\n",
                o->output);
        return CLI_BAD_INPUT;
    }
    if (strpbrk(o->output, "'\n\r")) {
        fprintf(stderr, "chuteperf: plot: '%s': a chart's file name may not hold a quote or a "
                        "line break\n", o->output);
        return CLI_BAD_INPUT;
    }
    if (!have_program("gnuplot")) {
        fprintf(stderr, "chuteperf: plot: gnuplot is not installed (Debian: apt-get install "
                        "gnuplot-nox)\n");
        return CLI_IO_ERROR;
    }
    one_system x;
    int rc = one_open(o, file, &x);
    if (rc != CLI_OK)
        return rc;
    size_t n = strlen(o->output);
    char *tmp = malloc(n + 24);
    if (!tmp) {
        one_close(&x);
        return CLI_IO_ERROR;
    }
    /* gnuplot writes a temporary file beside the chart; it is renamed over
     * the chart only when gnuplot succeeded. */
    int fd = temp_beside(o->output, tmp, n + 24);
    if (fd < 0) {
        fprintf(stderr, "chuteperf: '%s': cannot create a temporary file beside it: %s\n",
                o->output, strerror(errno));
        free(tmp);
        one_close(&x);
        return CLI_IO_ERROR;
    }
    close(fd);
    char *script = NULL;
    size_t len = 0;
    FILE *sf = open_memstream(&script, &len);
    int case_failed = 0;
    if (!sf) {
        rc = CLI_IO_ERROR;
    } else if (o->timeline) {
        report_case c;
        rc = one_case(o, &x, &c);
        case_failed = c.status != CHUTE_OK;
        if (rc == CLI_OK)
            report_gnuplot_timeline(sf, png, tmp, o->units, x.cs, &c);
        fclose(sf);
    } else {
        /* The forces are drawn over the file's speed range, more finely than
         * its list: PLOT_SPEEDS speeds per release altitude. */
        enum { PLOT_SPEEDS = 31 };
        const config_system *cfg = x.cs;
        double lo = cfg->speeds_ms[0], hi = lo;
        for (size_t i = 1; i < cfg->n_speeds; i++) {
            lo = cfg->speeds_ms[i] < lo ? cfg->speeds_ms[i] : lo;
            hi = cfg->speeds_ms[i] > hi ? cfg->speeds_ms[i] : hi;
        }
        size_t ns = hi > lo ? PLOT_SPEEDS : 1, na = cfg->n_altitudes;
        report_case *cases = calloc(na * ns, sizeof *cases);
        if (!cases) {
            rc = CLI_IO_ERROR;
        } else {
            for (size_t a = 0; a < na; a++)
                for (size_t k = 0; k < ns; k++) {
                    report_case *c = &cases[a * ns + k];
                    c->release_altitude_m = cfg->release_altitudes_m[a];
                    c->landing_altitude_m = c->release_altitude_m - cfg->height_above_ground_m;
                    c->v0_ms = ns > 1 ? lo + (hi - lo) * (double)k / (double)(ns - 1) : lo;
                    c->status = chain_run(x.ch, c->release_altitude_m, c->landing_altitude_m,
                                          c->v0_ms, &c->st, c->error, sizeof c->error);
                    if (c->status != CHUTE_OK && !case_failed) {
                        char name[96];
                        report_case_name(name, sizeof name, o->units, c);
                        fprintf(stderr, "chuteperf: %s: case %s: %s (left out of the chart)\n",
                                cfg->path, name, c->error);
                    }
                    case_failed |= c->status != CHUTE_OK;
                }
            report_gnuplot_forces(sf, png, tmp, o->units, cfg, cases, na, ns);
        }
        free(cases);
        fclose(sf);
    }
    if (rc == CLI_OK) {
        FILE *gp = popen("gnuplot", "w");
        int ok = gp && fwrite(script, 1, len, gp) == len;
        int st = gp ? pclose(gp) : -1;
        struct stat sb;
        if (!ok || st != 0 || stat(tmp, &sb) != 0 || sb.st_size == 0) {
            fprintf(stderr, "chuteperf: plot: gnuplot failed (status %d); '%s' not written\n", st,
                    o->output);
            rc = CLI_IO_ERROR;
        } else if (rename(tmp, o->output) != 0) {
            fprintf(stderr, "chuteperf: '%s': cannot write the chart: %s\n", o->output,
                    strerror(errno));
            rc = CLI_IO_ERROR;
        }
    }
    if (rc != CLI_OK || access(tmp, F_OK) == 0)
        unlink(tmp);
    free(script);
    free(tmp);
    one_close(&x);
    if (rc == CLI_OK && case_failed)
        rc = CLI_CASE_FAILED;
    return rc;
}

struct list_ctx {
    FILE *out;
    int broken;
};

static void list_cb(void *ctx, const char *id, const chute_plugin *p, const char *path,
                    const char *error)
{
    struct list_ctx *l = ctx;
    if (!p) {
        fprintf(stderr, "chuteperf: warning: %s\n", error);
        l->broken = 1;
        return;
    }
    fprintf(l->out, "%-16s %-9s %s\n", id, path ? "plugin" : "built-in", p->summary);
}

static int cmd_list(const options *o)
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
    struct list_ctx l = {out, 0};
    loader_each(ld, list_cb, &l);
    fprintf(out, "\nsearched:");
    for (size_t i = 0; i < loader_dir_count(ld); i++)
        fprintf(out, "%s %s", i ? "," : "", loader_dir(ld, i));
    fputc('\n', out);
    fclose(out);
    int rc = emit(o, buf, len);
    free(buf);
    loader_free(ld);
    return rc;
}

static int cmd_describe(const options *o, const char *name)
{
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
            fprintf(stderr, "chuteperf: describe: %s\n", err);
            loader_free(ld);
            return CLI_BAD_INPUT;
        }
    }
    FILE *out = open_memstream(&buf, &len);
    if (!out) {
        loader_free(ld);
        return CLI_IO_ERROR;
    }
    if (host)
        config_describe(out, name, NULL, host);
    else
        config_describe(out, p->id, p->summary, p->params);
    fclose(out);
    int rc = emit(o, buf, len);
    free(buf);
    loader_free(ld);
    return rc;
}

int cli_main(int argc, char **argv)
{
    options o = {REPORT_TABLE, UNITS_IMPERIAL, NULL, NULL, NULL, NULL, NULL, 0};
    char **args = calloc((size_t)argc + 1, sizeof *args);
    int nargs = 0;
    if (!args)
        return CLI_IO_ERROR;
    int rc = CLI_BAD_INPUT;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *val = NULL;
        /* --opt=value or --opt value */
        const char *eq = strncmp(a, "--", 2) == 0 ? strchr(a, '=') : NULL;
        char name[32] = "";
        if (eq && (size_t)(eq - a) < sizeof name) {
            memcpy(name, a, (size_t)(eq - a));
            name[eq - a] = '\0';
            val = eq + 1;
        } else {
            snprintf(name, sizeof name, "%s", a);
        }
        int takes = !strcmp(name, "--format") || !strcmp(name, "--units") ||
                    !strcmp(name, "-o") || !strcmp(name, "--output") ||
                    !strcmp(name, "--altitudes") || !strcmp(name, "--speeds") ||
                    !strcmp(name, "--altitude") || !strcmp(name, "--speed");
        if (takes && !val) {
            if (i + 1 >= argc) {
                rc = usage_error("option '%s' needs a value", name);
                goto out;
            }
            val = argv[++i];
        }
        if (!strcmp(name, "-h") || !strcmp(name, "--help")) {
            fputs(usage_text, stdout);
            rc = CLI_OK;
            goto out;
        } else if (!strcmp(name, "-V") || !strcmp(name, "--version")) {
            printf("chuteperf %s (plugin ABI %d.%d)\n", CHUTEPERF_VERSION, CHUTE_ABI_MAJOR,
                   CHUTE_ABI_MINOR);
            rc = CLI_OK;
            goto out;
        } else if (!strcmp(name, "--format")) {
            if (!strcmp(val, "table"))
                o.format = REPORT_TABLE;
            else if (!strcmp(val, "csv"))
                o.format = REPORT_CSV;
            else if (!strcmp(val, "json"))
                o.format = REPORT_JSON;
            else {
                rc = usage_error("--format: '%s' is not one of: table, csv, json", val);
                goto out;
            }
        } else if (!strcmp(name, "--units")) {
            if (!strcmp(val, "imperial"))
                o.units = UNITS_IMPERIAL;
            else if (!strcmp(val, "si"))
                o.units = UNITS_SI;
            else {
                rc = usage_error("--units: '%s' is not one of: imperial, si", val);
                goto out;
            }
        } else if (!strcmp(name, "-o") || !strcmp(name, "--output")) {
            if (!*val) {
                rc = usage_error("%s needs a file name", name);
                goto out;
            }
            o.output = val;
        } else if (!strcmp(name, "--altitudes")) {
            o.altitudes = val;
        } else if (!strcmp(name, "--speeds")) {
            o.speeds = val;
        } else if (!strcmp(name, "--altitude")) {
            o.altitude = val;
        } else if (!strcmp(name, "--speed")) {
            o.speed = val;
        } else if (!strcmp(name, "--timeline")) {
            o.timeline = 1;
        } else if (a[0] == '-' && a[1] != '\0') {
            rc = usage_error("unknown option '%s'", a);
            goto out;
        } else {
            args[nargs++] = argv[i];
        }
    }
    if (nargs == 0) {
        rc = usage_error("%s", "no command given");
        goto out;
    }
    const char *cmd = args[0];
    if (!strcmp(cmd, "run") || !strcmp(cmd, "check")) {
        if (nargs < 2) {
            rc = usage_error("%s: no system file given", cmd);
            goto out;
        }
        rc = cmd_run(&o, nargs - 1, args + 1, !strcmp(cmd, "check"));
    } else if (!strcmp(cmd, "list")) {
        if (nargs != 1) {
            rc = usage_error("list takes no arguments, got '%s'", args[1]);
            goto out;
        }
        rc = cmd_list(&o);
    } else if (!strcmp(cmd, "timeline")) {
        if (nargs != 2) {
            rc = usage_error("%s", "timeline takes one system file");
            goto out;
        }
        rc = cmd_timeline(&o, args[1]);
    } else if (!strcmp(cmd, "plot")) {
        if (nargs != 2) {
            rc = usage_error("%s", "plot takes one system file");
            goto out;
        }
        rc = cmd_plot(&o, args[1]);
    } else if (!strcmp(cmd, "describe")) {
        if (nargs != 2) {
            rc = usage_error("%s", "describe takes one method or section name");
            goto out;
        }
        rc = cmd_describe(&o, args[1]);
    } else {
        rc = usage_error("unknown command '%s'", cmd);
    }
out:
    free(args);
    return rc;
}
