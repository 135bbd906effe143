/* montecarlo and merge: the dispersion's samples of every case, in
 * threads or shards, and the merge of the shards' states. */
#include "cli/cli_internal.h"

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

/* The counts of a run: --samples, --seed, --threads (0: one per processor)
 * and --shard K/N (k 0: the whole run). */
typedef struct mc_counts {
    uint64_t samples, seed, threads, k, n;
} mc_counts;

/* --shard K/N into c->k and c->n, and what a shard refuses.  Returns 0, or
 * -1 said. */
static int parse_shard(const options *o, mc_counts *c)
{
    char kt[32], nt[32];
    const char *slash = strchr(o->shard, '/');
    if (!slash || (size_t)(slash - o->shard) >= sizeof kt || strlen(slash + 1) >= sizeof nt) {
        fputs("chuteperf: --shard: give K/N, as 3/100 (shard K of N)\n", stderr);
        return -1;
    }
    snprintf(kt, sizeof kt, "%.*s", (int)(slash - o->shard), o->shard);
    snprintf(nt, sizeof nt, "%s", slash + 1);
    if (whole_option("--shard N", nt, 1, 1000000, &c->n) ||
        whole_option("--shard K", kt, 1, c->n, &c->k))
        return -1;
    if (!o->output) {
        fputs("chuteperf: --shard writes its state to a file: give -o STATE\n", stderr);
        return -1;
    }
    if (o->raw) {
        fputs("chuteperf: --raw is for a whole run, not a shard\n", stderr);
        return -1;
    }
    return 0;
}

/* A shard holds whole blocks: more shards than blocks leaves some empty
 * (docs/cluster.md: how to size them), warned. */
static void warn_empty_shards(const mc_counts *c)
{
    uint64_t k = c->k, n = c->n;
    uint64_t blocks = (c->samples + MC_BLOCK - 1) / MC_BLOCK;
    uint64_t b0 = (k - 1) * blocks / n, b1 = k * blocks / n;
    if (n > blocks)
        fprintf(stderr, "chuteperf: warning: --shard %" PRIu64 "/%" PRIu64 ": %" PRIu64
                        " shards for %" PRIu64 " block%s of %d samples: %" PRIu64
                        " %s no sample%s; give at most %" PRIu64
                        " shard%s, or more samples (docs/cluster.md)\n",
                k, n, n, blocks, blocks == 1 ? "" : "s", MC_BLOCK, n - blocks, n - blocks == 1 ? "shard holds" : "shards hold",
                b0 == b1 ? ", this one among them" : "", blocks, blocks == 1 ? "" : "s");
}

/* The counts of the command line into c.  Returns 0, or -1 said. */
static int parse_counts(const options *o, mc_counts *c)
{
    *c = (mc_counts){.samples = 10000, .seed = 1};
    if ((o->samples && whole_option("--samples", o->samples, 1, MC_MAX_SAMPLES, &c->samples)) ||
        (o->seed && whole_option("--seed", o->seed, 0, UINT64_MAX, &c->seed)) ||
        (o->threads && whole_option("--threads", o->threads, 1, 1024, &c->threads)))
        return -1;
    if (o->shard && parse_shard(o, c) != 0)
        return -1;
    if (o->shard)
        warn_empty_shards(c);
    if (!c->threads) {
        long cpus = sysconf(_SC_NPROCESSORS_ONLN);
        c->threads = cpus > 0 ? (uint64_t)cpus : 1;
    }
    return 0;
}

/* The base system and its dispersion: its chain made once (its unread keys
 * warned, the cases' grid settled), every --set checked against what the
 * dispersion draws.  CLI_OK, or CLI_BAD_INPUT (said). */
static int mc_base(const options *o, mc_load_ctx *ctx, config_system **base, dispersion *d)
{
    char err[4400];
    if (!(*base = mc_load(ctx, err, sizeof err))) {
        print_error(err);
        return CLI_BAD_INPUT;
    }
    chain *ch = chain_new(*base, err, sizeof err);
    if (!ch) {
        print_error(err);
        return CLI_BAD_INPUT;
    }
    chain_warn_unread(ch, stderr);
    settle_speeds(*base, ch, o->speeds != NULL); /* the cases' grid is the base's */
    chain_free(ch);
    if (dispersion_parse(*base, ctx->u, d, err, sizeof err) != 0) {
        print_error(err);
        return CLI_BAD_INPUT;
    }
    /* a --set of a key the dispersion draws would be drawn over */
    for (size_t i = 0; i < o->n_sets; i++)
        for (size_t j = 0; j < d->n; j++) {
            const char *t = o->sets[i].text, *eq = strchr(t, '=');
            config_target a = {0};
            char msg[512];
            if (!eq || config_find_target(*base, t, (size_t)(eq - t), &a, msg, sizeof msg) != 0)
                continue;
            void *field;
            if (d->items[j].what == DISPERSE_FIELD &&
                dispersion_field(&d->items[j], *base, &field, msg, sizeof msg) == 0 &&
                field == a.field) {
                fputs("chuteperf: --set '", stderr);
                text_fputs_clean(t, stderr);
                fputs("': [dispersion] draws '", stderr);
                text_fputs_clean(d->items[j].name, stderr);
                fputs("' for every sample: give its distribution instead\n", stderr);
                return CLI_BAD_INPUT;
            }
        }
    return CLI_OK;
}

/* The samples drawn into the report (and --raw's), the outputs committed:
 * the exit status. */
static int mc_report_run(const options *o, const mc_counts *c, mc_load_ctx *ctx,
                         config_system *base, dispersion *d, uint64_t hash, outputs *os,
                         output *out, output *raw)
{
    mc_run_options mo = {c->samples, c->seed, (int)c->threads, (int)c->k,
                         (int)c->n,  !o->quiet && isatty(2), raw ? output_stream(raw) : NULL,
                         o->units,   hash,     "chuteperf " CHUTEPERF_VERSION};
    mc_output mout = mc_report_output(output_stream(out), o->format, o->units);
    mout.state = c->k != 0;
    int rc = mc_run(&mo, base, d, mc_load, ctx, &mout);
    if (rc == -1)
        fputs("chuteperf: montecarlo: out of memory\n", stderr);
    if (rc == 1)
        sample_failures_said(ctx->name, o);
    /* a bad draw, or an output not written: no output */
    int status = rc == 2 ? CLI_BAD_INPUT : rc == 3 || rc == -1 ? CLI_IO_ERROR : CLI_OK;
    if (status == CLI_OK)
        status = outputs_commit(os);
    if (status == CLI_OK && rc == 1 && o->fail_on_sample_error)
        status = CLI_CASE_FAILED;
    return status;
}

int cmd_montecarlo(const options *o, const char *file)
{
    mc_counts counts;
    if (parse_counts(o, &counts) != 0)
        return CLI_BAD_INPUT;
    size_t len = 0;
    char *text = read_whole(file, &len);
    if (!text)
        return CLI_BAD_INPUT;
    session ses;
    int opened = session_open(&ses);
    int status = CLI_OK;
    config_system *base = NULL;
    dispersion d = {0};
    output *out = NULL, *raw = NULL;
    outputs os = {0};
    const char *name = strcmp(file, "-") ? file : stdin_name;
    mc_load_ctx ctx = {o, name, text, len, ses.u, ses.ld};
    if (opened != CLI_OK) {
        status = CLI_BAD_INPUT;
        goto done;
    }
    if ((status = mc_base(o, &ctx, &base, &d)) != CLI_OK)
        goto done;
    uint64_t hash = run_hash(o, text, len, ses.ld);
    char *inputs[] = {(char *)file};
    /* both outputs opened (and told apart) before a sample is drawn */
    if ((status = open_output(o, inputs, 1, ses.ld, &os, &out)) != CLI_OK ||
        (o->raw && (status = outputs_add(&os, "--raw", o->raw, &raw)) != CLI_OK))
        goto done;
    status = mc_report_run(o, &counts, &ctx, base, &d, hash, &os, out, raw);
done:
    outputs_abort(&os);
    dispersion_free(&d);
    config_free(base);
    session_close(&ses);
    free(text);
    return status;
}

int cmd_merge(const options *o, int nfiles, char **files)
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
