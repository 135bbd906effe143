/* plot: charts through gnuplot (started without a shell), or its script. */
#include "cli/cli_internal.h"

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

/* A gnuplot process started: its pid, the write end of its standard input
 * and the read end of its standard output, and the clock of its timeout. */
typedef struct gnuplot_proc {
    pid_t pid;
    int to, from;
    struct timespec t0;
    double timeout;
    int ok, timed_out;
    size_t got; /* bytes of the chart read */
} gnuplot_proc;

/* gnuplot started with its standard input and output on two new pipes:
 * 0, or -1 with the reason printed. */
static int gnuplot_start(gnuplot_proc *g)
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
    int rc = posix_spawnp(&g->pid, "gnuplot", &fa, &attr, argv, environ);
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
    g->to = in[1];
    g->from = from[0];
    return 0;
}

/* The seconds since t0. */
static double seconds_since(const struct timespec *t0)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return (double)(now.tv_sec - t0->tv_sec) + 1e-9 * (double)(now.tv_nsec - t0->tv_nsec);
}

/* Feed the script and read the chart into out at once, so that neither
 * pipe can fill while the other waits, until gnuplot closes its output or
 * the timeout (g->timed_out) or a failure (g->ok 0).  Both pipes closed. */
static void gnuplot_exchange(gnuplot_proc *g, const char *script, size_t len, FILE *out)
{
    size_t sent = 0;
    int writing = 1;
    if (len == 0) {
        close(g->to);
        writing = 0;
    }
    for (;;) {
        double left = g->timeout - seconds_since(&g->t0);
        if (left <= 0.0) {
            g->timed_out = 1;
            g->ok = 0;
            break;
        }
        struct pollfd pf[2] = {{g->from, POLLIN, 0}, {writing ? g->to : -1, POLLOUT, 0}};
        int pr = poll(pf, 2, (int)(left * 1000.0) + 1);
        if (pr == 0)
            continue; /* the deadline, checked above */
        if (pr < 0) {
            if (errno == EINTR)
                continue;
            g->ok = 0;
            break;
        }
        if (writing && (pf[1].revents & (POLLOUT | POLLERR | POLLHUP))) {
            ssize_t n = write(g->to, script + sent, len - sent);
            if (n > 0)
                sent += (size_t)n;
            if (n < 0 && errno != EINTR && errno != EAGAIN) {
                g->ok = 0;
                sent = len;
            }
            if (sent == len) {
                close(g->to);
                writing = 0;
            }
        }
        if (pf[0].revents & (POLLIN | POLLHUP | POLLERR)) {
            char buf[65536];
            ssize_t n = read(g->from, buf, sizeof buf);
            if (n > 0) {
                fwrite(buf, 1, (size_t)n, out);
                g->got += (size_t)n;
            } else if (n == 0 || errno != EINTR) {
                break; /* gnuplot closed its output */
            }
        }
    }
    if (writing)
        close(g->to);
    close(g->from);
}

/* gnuplot's exit, within what is left of the timeout (it may keep running
 * after closing its output; stopped past it): its wait status. */
static int gnuplot_wait(gnuplot_proc *g)
{
    int wst = 0;
    for (;;) {
        pid_t w = waitpid(g->pid, &wst, WNOHANG);
        if (w == g->pid)
            break;
        if (w < 0 && errno != EINTR)
            break;
        double spent = seconds_since(&g->t0);
        if (g->timed_out || spent >= g->timeout) {
            g->timed_out = 1;
            kill(g->pid, SIGKILL);
            while (waitpid(g->pid, &wst, 0) < 0 && errno == EINTR)
                ;
            break;
        }
        struct timespec nap = {0, 10000000L};
        nanosleep(&nap, NULL);
    }
    return wst;
}

static int gnuplot_to(const char *script, size_t len, FILE *out)
{
    gnuplot_proc g = {.ok = 1};
    if (gnuplot_start(&g) != 0)
        return -1;
    /* A gnuplot that dies early gives EPIPE, not a SIGPIPE that would end
     * this process. */
    struct sigaction ign, old;
    memset(&ign, 0, sizeof ign);
    ign.sa_handler = SIG_IGN;
    sigaction(SIGPIPE, &ign, &old);
    /* a gnuplot that hangs is stopped: the chart is due within the timeout
     * (CHUTEPERF_GNUPLOT_TIMEOUT seconds, default 60) */
    g.timeout = 60.0;
    const char *env = getenv("CHUTEPERF_GNUPLOT_TIMEOUT");
    if (env && atof(env) > 0.0)
        g.timeout = atof(env);
    clock_gettime(CLOCK_MONOTONIC, &g.t0);
    gnuplot_exchange(&g, script, len, out);
    sigaction(SIGPIPE, &old, NULL);
    int wst = gnuplot_wait(&g);
    if (g.timed_out) {
        fprintf(stderr, "chuteperf: plot: gnuplot gave no chart within %g s: stopped "
                        "(CHUTEPERF_GNUPLOT_TIMEOUT gives it longer)\n", g.timeout);
        return -1;
    }
    if (!g.ok || !WIFEXITED(wst) || WEXITSTATUS(wst) != 0) {
        fprintf(stderr, "chuteperf: plot: gnuplot failed (%s %d)\n",
                WIFEXITED(wst) ? "exit status" : "signal",
                WIFEXITED(wst) ? WEXITSTATUS(wst) : WTERMSIG(wst));
        return -1;
    }
    if (g.got == 0) {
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

/* A sweep's chart: its axes (kx the x axis's), and per curve (a case and
 * a combination of the other varied keys) its forces at each x value. */
typedef struct plot_sweep_data {
    sweep_axis *ax;
    size_t n_ax, kx, total; /* the axes parsed, the x axis, the variants */
    config_set *sets;
    double *values;         /* the variant's varied values (SI) */
    size_t n_x, n_curves, n_cases;
    double *xs, *fo, *fs;   /* xs[n_x]; fo, fs[curve * n_x + ix] */
    char **titles;
} plot_sweep_data;

/* The axes of the sweep and the x axis among them (--x), counted into
 * curves: CLI_OK, or CLI_BAD_INPUT (said). */
static int plot_sweep_axes(const options *o, units *u, config_system *base,
                           plot_sweep_data *d)
{
    int found = 0;
    config_target xt = {0};
    char msg[1024];
    if (config_find_target(base, o->x_key, strlen(o->x_key), &xt, msg, sizeof msg) != 0) {
        fputs("chuteperf: plot --x: ", stderr);
        print_error(msg);
        return CLI_BAD_INPUT;
    }
    int rc = parse_axes(o, u, base, d->ax, &d->n_ax, &d->total);
    if (rc != CLI_OK)
        return rc;
    for (size_t k = 0; k < d->n_ax; k++)
        if (d->ax[k].target.field == xt.field) {
            found = 1;
            d->kx = k;
        }
    if (!found) {
        fputs("chuteperf: plot --x ", stderr);
        text_fputs_clean(o->x_key, stderr);
        fputs(": not a key of any --vary (give --vary '", stderr);
        text_fputs_clean(o->x_key, stderr);
        fputs("=FROM:TO:STEP')\n", stderr);
        return CLI_BAD_INPUT;
    }
    d->n_x = d->ax[d->kx].n;
    d->n_cases = config_case_count(base);
    d->n_curves = d->total / d->n_x * d->n_cases;
    if (d->n_curves > 64) {
        fprintf(stderr, "chuteperf: plot --x: %zu curves (cases x the other varied values), more "
                        "than a chart shows (64): give fewer --altitudes, --speeds or values\n",
                d->n_curves);
        return CLI_BAD_INPUT;
    }
    return CLI_OK;
}

/* A curve's title: its case, and the values of the varied keys other than
 * the x axis's (malloc'd). */
static char *curve_title(const options *o, const plot_sweep_data *d, const report_case *c)
{
    char t[600], name[96];
    const sweep_axis *ax = d->ax;
    report_case_name(name, sizeof name, o->units, c);
    size_t len = (size_t)snprintf(t, sizeof t, "%s", name);
    for (size_t a = 0; a < d->n_ax && len < sizeof t; a++)
        if (a != d->kx)
            len += (size_t)snprintf(t + len, sizeof t - len, ", %s.%s = %.6g",
                                    ax[a].target.section, ax[a].target.key,
                                    d->values[a] * units_out_factor(
                                                       o->units, ax[a].target.param->dim));
    return strdup(t);
}

/* Variant v's cases into the curves, at its x value. */
static void plot_sweep_variant(const options *o, plot_sweep_data *d, size_t v,
                               const config_system *cs, chain *ch, int *case_failed)
{
    const sweep_axis *ax = d->ax;
    size_t kx = d->kx, n_x = d->n_x;
    /* this variant's x index, and the index of its other values */
    size_t idx = v, ix = 0, other = 0, mult = 1;
    for (size_t k = d->n_ax; k-- > 0;) {
        size_t i = idx % ax[k].n;
        idx /= ax[k].n;
        if (k == kx) {
            ix = i;
        } else {
            other += i * mult;
            mult *= ax[k].n;
        }
    }
    d->xs[ix] = d->values[kx] * (config_param_is_temperature(ax[kx].target.param)
                                     ? units_out_temp_factor(o->units)
                                     : units_out_factor(o->units, ax[kx].target.param->dim));
    for (size_t k = 0; k < d->n_cases; k++) {
        report_case c = {0};
        config_case_at(cs, k, &c.release_altitude_m, &c.landing_altitude_m, &c.v0_ms);
        c.status = chain_run(ch, c.release_altitude_m, c.landing_altitude_m, c.v0_ms, &c.st,
                             c.error, sizeof c.error);
        if (c.status != CHUTE_OK && !*case_failed)
            chart_case_failed(o, cs, &c);
        *case_failed |= c.status != CHUTE_OK;
        int ok = c.status == CHUTE_OK;
        size_t curve = other * d->n_cases + k;
        d->fo[curve * n_x + ix] = ok && (c.st.have & CHUTE_HAVE_F_O) ? c.st.f_o_n : NAN;
        d->fs[curve * n_x + ix] = ok && (c.st.have & CHUTE_HAVE_F_S) ? c.st.f_s_n : NAN;
        if (!d->titles[curve])
            d->titles[curve] = curve_title(o, d, &c);
    }
}

/* The chart of the curves into sf, the x axis labelled with its key and
 * unit. */
static void plot_sweep_draw(const options *o, const plot_sweep_data *d,
                            const config_system *base, FILE *sf, int png)
{
    const sweep_axis *x = &d->ax[d->kx];
    char label[256];
    const char *unit = config_param_is_temperature(x->target.param)
                           ? units_out_temp_symbol(o->units)
                           : units_out_symbol(o->units, x->target.param->dim);
    snprintf(label, sizeof label, "%s.%s%s%s%s", x->target.section, x->target.key,
             *unit ? " (" : "", unit, *unit ? ")" : "");
    report_gnuplot_sweep(sf, png, o->units, base, label, d->xs, d->n_x, d->fo, d->fs,
                         (const char *const *)d->titles, d->n_curves);
}

/* plot --x section.key with --vary: F_o and F_s against the varied key,
 * one curve per case and combination of the other varied keys, into the
 * gnuplot script sf.  Every variant is read before anything is drawn. */
static int plot_sweep(const options *o, const session *ses, const char *file, FILE *sf,
                      int png, int *case_failed)
{
    char err[4400];
    units *u = ses->u;
    loader *ld = ses->ld;
    int rc = CLI_OK;
    plot_sweep_data d = {.ax = calloc(o->n_vary ? o->n_vary : 1, sizeof *d.ax),
                         .sets = calloc(o->n_sets + o->n_vary + 1, sizeof *d.sets),
                         .values = calloc(o->n_vary ? o->n_vary : 1, sizeof *d.values),
                         .total = 1};
    config_system *base = NULL;
    if (!ld || !d.ax || !d.sets || !d.values) {
        rc = ld ? CLI_IO_ERROR : CLI_BAD_INPUT;
        goto done;
    }
    memcpy(d.sets, o->sets, o->n_sets * sizeof *d.sets);
    if (!(base = load_system(o, file, u, ld, err, sizeof err))) {
        print_error(err);
        rc = CLI_BAD_INPUT;
        goto done;
    }
    if (override_conditions(o, u, base) != 0) {
        rc = CLI_BAD_INPUT;
        goto done;
    }
    if ((rc = plot_sweep_axes(o, u, base, &d)) != CLI_OK)
        goto done;
    d.xs = calloc(d.n_x, sizeof *d.xs);
    d.fo = calloc(d.n_x * d.n_curves, sizeof *d.fo);
    d.fs = calloc(d.n_x * d.n_curves, sizeof *d.fs);
    d.titles = calloc(d.n_curves, sizeof *d.titles);
    if (!d.xs || !d.fo || !d.fs || !d.titles) {
        rc = CLI_IO_ERROR;
        goto done;
    }
    for (size_t v = 0; v < d.total; v++) {
        config_system *cs;
        chain *ch;
        int vr = sweep_variant(o, file, NULL, 0, d.ax, d.n_ax, v, u, ld, d.sets, &cs, &ch,
                               d.values);
        if (vr == CLI_OK)
            plot_sweep_variant(o, &d, v, cs, ch, case_failed);
        chain_free(ch);
        config_free(cs);
        if (vr != CLI_OK) {
            rc = vr;
            goto done;
        }
    }
    plot_sweep_draw(o, &d, base, sf, png);
done:
    for (size_t k = 0; k < d.n_ax; k++)
        sweep_axis_free(&d.ax[k]);
    for (size_t c = 0; d.titles && c < d.n_curves; c++)
        free(d.titles[c]);
    free(d.titles);
    free(d.xs);
    free(d.fo);
    free(d.fs);
    free(d.values);
    free(d.sets);
    free(d.ax);
    config_free(base);
    return rc;
}

/* The forces chart of the n files: each system's curves over its speeds
 * (or its pairs alone, for a paired file) and its cases. */
static int plot_forces(const options *o, int n, char **files, FILE *sf, int png,
                       int *case_failed, one_system *xs);

/* plot's system files: none a chart's name, one for --timeline, --opening
 * and --x.  CLI_OK, or CLI_BAD_INPUT (said). */
static int plot_files_check(const options *o, int nfiles, char **files)
{
    for (int i = 0; i < nfiles; i++)
        if (chart_name(files[i])) {
            fputs("chuteperf: plot: '", stderr);
            text_fputs_clean(files[i], stderr);
            fputs("' is the name of a chart or a script, not of a system file: give the chart "
                  "with -o (plot FILE... -o chart.svg)\nTry 'chuteperf --help'.\n", stderr);
            return CLI_BAD_INPUT;
        }
    if (nfiles > 1 && (o->timeline || o->opening || o->x_key)) {
        fprintf(stderr, "chuteperf: plot %s takes one system file; several share the forces "
                        "chart only\nTry 'chuteperf --help'.\n",
                o->timeline ? "--timeline" : o->opening ? "--opening" : "--x");
        return CLI_BAD_INPUT;
    }
    return CLI_OK;
}

/* The names of --script F.gp and of the chart -o (*png: a PNG, else an
 * SVG).  CLI_OK, or CLI_BAD_INPUT (said). */
static int plot_names_check(const options *o, int *png)
{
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
    *png = dot && !strcmp(dot, ".png");
    if (!dot || (!*png && strcmp(dot, ".svg") != 0)) {
        fputs("chuteperf: plot: '", stderr);
        text_fputs_clean(o->output, stderr);
        fputs("': the chart's file name ends in .svg or .png\n", stderr);
        return CLI_BAD_INPUT;
    }
    return CLI_OK;
}

/* Everything plot refuses before it reads a file, in this order: CLI_OK
 * and *png, or the exit status (said). */
static int plot_check(const options *o, int nfiles, char **files, int *png)
{
    int rc = plot_files_check(o, nfiles, files);
    if (rc != CLI_OK || (rc = plot_names_check(o, png)) != CLI_OK)
        return rc;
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
    if (o->x_key && (o->timeline || o->opening)) {
        fputs("chuteperf: plot: --x draws a sweep, not --timeline or --opening\n", stderr);
        return CLI_BAD_INPUT;
    }
    return CLI_OK;
}

/* plot --x: the chart of a sweep of one file. */
static int plot_x(const options *o, const char *file, int png)
{
    session ses;
    if (session_open(&ses) != CLI_OK)
        return CLI_BAD_INPUT;
    char *script = NULL;
    size_t len = 0;
    int failed = 0;
    FILE *sf = open_memstream(&script, &len);
    int rc = sf ? plot_sweep(o, &ses, file, sf, png, &failed) : CLI_IO_ERROR;
    char *inputs[] = {(char *)file};
    rc = write_chart(o, inputs, 1, sf, &script, &len, png, ses.ld, rc);
    session_close(&ses);
    return rc == CLI_OK && failed ? CLI_CASE_FAILED : rc;
}

/* Every file of the forces chart opened into xs (*n_open of them, for the
 * caller to close), each given once: CLI_OK, or the exit status (said). */
static int plot_files_open(const options *o, int nfiles, char **files, one_system *xs,
                           int *n_open)
{
    int rc = CLI_OK;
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
            *n_open = i + 1;
    }
    return rc;
}

/* plot (no --timeline, --opening or --x): the forces chart of the files. */
static int plot_files(const options *o, int nfiles, char **files, int png)
{
    one_system *xs = calloc((size_t)nfiles, sizeof *xs);
    if (!xs)
        return CLI_IO_ERROR;
    int n_open = 0;
    int rc = plot_files_open(o, nfiles, files, xs, &n_open);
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

/* plot --timeline: the case of --altitude and --speed, by its closed form
 * or (--simulate) its simulated history, into the script sf. */
static int plot_timeline(const options *o, one_system *x, FILE *sf, int png, int *case_failed)
{
    int rc;
    if (o->simulate) {
        report_case c = {0};
        chute_event events[SIM_EVENTS];
        char *rows = NULL;
        rc = one_simulated(o, x, &c, events, &rows);
        *case_failed = c.status != CHUTE_OK;
        if (rc == CLI_OK)
            report_gnuplot_history(sf, png, o->units, x->cs, &c, rows ? rows : "");
        free(rows);
    } else {
        report_case c;
        rc = cli_one_case(o, x, &c);
        *case_failed = c.status != CHUTE_OK;
        if (rc == CLI_OK)
            report_gnuplot_timeline(sf, png, o->units, x->cs, &c);
    }
    return rc;
}

/* plot --opening or --timeline: the chart of one file. */
static int plot_one(const options *o, char **files, int png)
{
    one_system x;
    int rc = one_open(o, files[0], &x);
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
    } else if (o->timeline) {
        rc = plot_timeline(o, &x, sf, png, &case_failed);
    }
    rc = write_chart(o, files, 1, sf, &script, &len, png, x.ld, rc);
    one_close(&x);
    if (rc == CLI_OK && case_failed)
        rc = CLI_CASE_FAILED;
    return rc;
}

int cmd_plot(const options *o, int nfiles, char **files)
{
    int png = 0;
    int rc = plot_check(o, nfiles, files, &png);
    if (rc != CLI_OK)
        return rc;
    if (o->x_key)
        return plot_x(o, files[0], png);
    if (!o->timeline && !o->opening)
        return plot_files(o, nfiles, files, png);
    return plot_one(o, files, png);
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
