#include "cli.h"

#include "chain.h"
#include "config.h"
#include "loader.h"
#include "report.h"
#include "units.h"

#include <errno.h>
#include <libgen.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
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
    "                     host section (system, conditions, load, canopy, lines)\n"
    "\n"
    "Options:\n"
    "  --format table|csv     output format of run (default: table)\n"
    "  --units imperial|si    output units (default: imperial: ft, ft/s, s, lbf;\n"
    "                         si: m, m/s, s, N)\n"
    "  -o, --output FILE      write the results to FILE instead of standard output;\n"
    "                         FILE is replaced only when the run succeeds\n"
    "  --altitudes LIST       release altitudes for run, overriding [conditions]\n"
    "                         (e.g. \"6500 ft, 11500 ft\")\n"
    "  --speeds LIST          launch speeds for run, overriding [conditions]\n"
    "                         (e.g. \"60 kt, 90 kt\")\n"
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
    snprintf(tmp, n + 16, "%s.tmpXXXXXX", o->output);
    int fd = mkstemp(tmp);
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
                if (c->status != CHUTE_OK) {
                    char name[96];
                    report_case_name(name, sizeof name, o->units, c);
                    fprintf(stderr, "chuteperf: %s: case %s: %s\n", cs->path, name, c->error);
                    status = CLI_CASE_FAILED;
                }
            }
            if (o->format == REPORT_CSV)
                report_csv_rows(out, o->units, cs, cases, n);
            else
                report_table(out, o->units, cs, cases, n);
            free(cases);
        }
    }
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
    options o = {REPORT_TABLE, UNITS_IMPERIAL, NULL, NULL, NULL};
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
                    !strcmp(name, "--altitudes") || !strcmp(name, "--speeds");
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
            else {
                rc = usage_error("--format: '%s' is not one of: table, csv", val);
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
