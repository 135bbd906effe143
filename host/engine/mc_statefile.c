/* Monte Carlo state files: a shard's blocks, histograms and counts written
 * group by group with a checksum, and read back value by value to merge
 * the shards of one run as one run would have written them
 * (engine/montecarlo.h). */
#include "engine/mc_state.h"

#include <errno.h>
#include <inttypes.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* ---- State files: writing ---------------------------------------------------- */

uint64_t mc_hash(uint64_t h, const void *p, size_t n)
{
    for (const unsigned char *c = p; n--; c++)
        h = (h ^ *c) * 1099511628211ull;
    return h;
}

/* Bytes of the state, into its file and its checksum. */
static void sw_bytes(mc_output *o, const char *p, size_t n)
{
    fwrite(p, 1, n, o->f);
    o->sum = mc_hash(o->sum, p, n);
}

static void sw(mc_output *o, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

static void sw(mc_output *o, const char *fmt, ...)
{
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    if (n < 0)
        return;
    if ((size_t)n < sizeof buf) {
        sw_bytes(o, buf, (size_t)n);
        return;
    }
    char *big = malloc((size_t)n + 1);
    if (!big) {
        o->error = 1;
        return;
    }
    va_start(ap, fmt);
    vsnprintf(big, (size_t)n + 1, fmt, ap);
    va_end(ap);
    sw_bytes(o, big, (size_t)n);
    free(big);
}

/* A text field on one line: its bytes, with '\\' and the line break
 * escaped. */
static void sw_text(mc_output *o, const char *key, const char *s)
{
    sw(o, "%s ", key);
    for (; *s; s++) {
        if (*s == '\\')
            sw_bytes(o, "\\\\", 2);
        else if (*s == '\n')
            sw_bytes(o, "\\n", 2);
        else
            sw_bytes(o, s, 1);
    }
    sw_bytes(o, "\n", 1);
}

/* The state's header: what every shard of one run has the same, and the
 * shard's own lines (shard, blocks, path). */
static void state_header(mc_output *o, const mc_state *s)
{
    o->sum = MC_HASH_START;
    sw(o, "chuteperf-montecarlo-state %d\n", MC_STATE_VERSION);
    sw_text(o, "program", s->program);
    sw(o, "system %016" PRIx64 "\nseed %" PRIu64 "\nsamples %" PRIu64 "\nblock %d\n", s->hash,
       s->seed, s->samples, MC_BLOCK);
    sw(o, "group_pairs %d\n", MC_GROUP_PAIRS);
    sw(o, "shard %d %d\nblocks %" PRIu64 " %" PRIu64 "\n", s->shard_k, s->shard_n, s->b0, s->b1);
    sw_text(o, "name", s->system_name);
    sw_text(o, "path", s->path);
    sw(o, "design_factor %a\n", s->design_factor);
    sw(o, "counts %zu %zu %zu %zu\n", s->nc, s->nq, s->ne, s->nd);
    for (size_t k = 0; k < s->nd; k++)
        sw_text(o, "dispersion", s->disp[k]);
    for (size_t c = 0; c < s->nc; c++)
        sw(o, "case %a %a %a\n", s->cases[c].release_m, s->cases[c].landing_m,
           s->cases[c].v0_ms);
    for (size_t k = 0; k < s->nq; k++)
        sw(o, "quantity %s %s %d\n", s->q[k].name, s->q[k].symbol, (int)s->q[k].dim);
    for (size_t k = 0; k < s->ne; k++) {
        sw(o, "event %d %d %a ", s->e[k].q, s->e[k].kind, s->e[k].strength_n);
        sw_text(o, "member", s->e[k].member);
    }
}

/* One group: its failures, counts and histograms, then its blocks. */
static int state_group(mc_output *o, mc_state *s)
{
    size_t gc = s->c1 - s->c0;
    sw(o, "group %zu %zu\n", s->c0, s->c1);
    for (size_t c = 0; c < gc; c++) {
        sw(o, "fail %" PRIu64 " %" PRIu64 " ", s->fail[c].n, s->fail[c].first);
        sw_text(o, "msg", s->fail[c].msg);
    }
    for (size_t j = 0; j < gc * s->ne; j++)
        sw(o, "count %" PRIu64 " %" PRIu64 " %" PRIu64 "\n", s->cnt[j].trials,
           s->cnt[j].exceed, s->cnt[j].negative);
    for (size_t j = 0; j < gc * s->nq; j++) {
        const hist *h = &s->h[j];
        for (uint32_t t = 0; h->mid && t < H_TOP; t++)
            for (uint32_t m = 0; h->mid[t] && m < H_MID; m++)
                for (uint32_t p = 0; h->mid[t][m] && p < H_PAGE; p++)
                    if (h->mid[t][m][p])
                        sw(o, "H %zu %" PRIu32 " %" PRIu64 "\n", j, t << 14 | m << 8 | p,
                           h->mid[t][m][p]);
    }
    if (s->blocks) {
        if (fflush(s->blocks) != 0)
            return -1;
        rewind(s->blocks);
        char buf[65536];
        size_t n;
        while ((n = fread(buf, 1, sizeof buf, s->blocks)) > 0)
            sw_bytes(o, buf, n);
        if (ferror(s->blocks))
            return -1;
    }
    return ferror(o->f) || o->error ? -1 : 0;
}

/* A group of finished cases into the output: the report's or the
 * state's begins with the first. */

int mc_out_group(mc_output *out, mc_state *s)
{
    int rc;
    if (out->state) {
        if (!out->begun) {
            out->begun = 1;
            state_header(out, s);
        }
        rc = state_group(out, s);
    } else {
        rc = out->on_group(out, s);
    }
    out->cases += s->c1 - s->c0;
    return rc == 0 && !ferror(out->f) ? 0 : -1;
}

/* The end of the output: the state's checksum line, the report's close. */
int mc_out_end(mc_output *out, mc_state *s)
{
    if (!out->begun) { /* no case at all */
        s->c0 = s->c1 = 0;
        if (mc_out_group(out, s) != 0)
            return -1;
    }
    if (out->state)
        fprintf(out->f, "end %016" PRIx64 "\n", out->sum);
    else if (out->on_end(out, s) != 0)
        return -1;
    return fflush(out->f) == 0 && !ferror(out->f) ? 0 : -1;
}

/* ---- State files: reading and merging ----------------------------------------
 * A state is read twice: once through (its checksum, which detects damage,
 * not tampering), then line by line, every value checked as it is read
 * (finite, in its range, of the dimension declared) and every count it
 * declares bounded by the lines a file of its size can hold, before any
 * memory is asked for it. */

#define STATE_MAX_LINE 65536

typedef struct shard_file {
    FILE *f;
    const char *name;
    uint64_t size;  /* of the file, bytes */
    mc_state *s;    /* its header */
    char **head;    /* its lines that every shard of one run has the same */
    size_t n_head, cap_head;
    char *line;     /* the line at hand, without its break */
    size_t cap;
    int pending;    /* line holds a line read ahead */
    uint64_t lineno;
} shard_file;

static int bad_state(char *err, size_t errlen, const shard_file *sf, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

static int bad_state(char *err, size_t errlen, const shard_file *sf, const char *fmt, ...)
{
    char what[600];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    snprintf(err, errlen, "%s:%" PRIu64 ": a damaged state file (%s)", sf->name, sf->lineno,
             what);
    return 2;
}

/* The next line (NULL at the end of the file, or a line too long). */
static char *state_line(shard_file *sf)
{
    if (sf->pending) {
        sf->pending = 0;
        return sf->line;
    }
    ssize_t n = getline(&sf->line, &sf->cap, sf->f);
    if (n <= 0 || n > STATE_MAX_LINE)
        return NULL;
    sf->lineno++;
    if (sf->line[n - 1] == '\n')
        sf->line[n - 1] = '\0';
    return sf->line;
}

/* The whole file: its last line "end <checksum>" of the bytes before it,
 * and nothing after.  Returns 0, or 2 with err. */
static int check_sum(shard_file *sf, char *err, size_t errlen)
{
    rewind(sf->f);
    uint64_t h = MC_HASH_START, want = 0;
    char *line = NULL;
    size_t cap = 0;
    int ended = 0, first = 1, rc = 0;
    ssize_t n;
    while ((n = getline(&line, &cap, sf->f)) > 0) {
        if (first && strncmp(line, "chuteperf-montecarlo-state ", 27) != 0) {
            snprintf(err, errlen, "%s: not a chuteperf Monte Carlo state file", sf->name);
            rc = 2;
            break;
        }
        first = 0;
        if (ended || n > STATE_MAX_LINE) {
            snprintf(err, errlen, "%s: a damaged state file (%s)", sf->name,
                     ended ? "text after its end" : "a line too long");
            rc = 2;
            break;
        }
        if (!strncmp(line, "end ", 4) && n == 21 && line[20] == '\n') {
            char *e;
            want = strtoull(line + 4, &e, 16);
            if (e != line + 20) {
                snprintf(err, errlen, "%s: a damaged state file (its end)", sf->name);
                rc = 2;
                break;
            }
            ended = 1;
            continue;
        }
        h = mc_hash(h, line, (size_t)n);
    }
    free(line);
    if (rc)
        return rc;
    if (ferror(sf->f)) {
        snprintf(err, errlen, "%s: cannot read it: %s", sf->name, strerror(errno));
        return 2;
    }
    if (first) {
        snprintf(err, errlen, "%s: not a chuteperf Monte Carlo state file (empty)", sf->name);
        return 2;
    }
    if (!ended) {
        snprintf(err, errlen, "%s: a damaged state file (cut short: no end line)", sf->name);
        return 2;
    }
    if (h != want) {
        snprintf(err, errlen, "%s: a damaged state file (its checksum does not match: changed "
                              "since it was written)", sf->name);
        return 2;
    }
    rewind(sf->f);
    sf->lineno = 0;
    sf->pending = 0;
    return 0;
}

/* ---- the fields of a line: each after one space; the line ends after the
 * last.  Each returns 0, or -1 (no such field, or not a number of its
 * kind). */

static int field_u64(const char **p, uint64_t *v)
{
    const char *s = *p;
    if (*s == ' ')
        s++;
    if (!(*s >= '0' && *s <= '9'))
        return -1; /* an empty or signed number */
    char *end;
    errno = 0;
    unsigned long long x = strtoull(s, &end, 10);
    if (errno || (*end && *end != ' '))
        return -1;
    *v = x;
    *p = end;
    return 0;
}

static int field_size(const char **p, size_t *v)
{
    uint64_t x;
    if (field_u64(p, &x) != 0 || x > SIZE_MAX / 2)
        return -1;
    *v = (size_t)x;
    return 0;
}

static int field_int(const char **p, int lo, int hi, int *v)
{
    uint64_t x;
    if (field_u64(p, &x) != 0 || x < (uint64_t)lo || x > (uint64_t)hi)
        return -1;
    *v = (int)x;
    return 0;
}

/* A number as %a writes it (or nan); strtod, not scanf's %a (a GNU scanf
 * reads it as an allocation). */
static int field_double(const char **p, double *v)
{
    const char *s = *p;
    if (*s == ' ')
        s++;
    if (!*s || *s == ' ')
        return -1;
    char *end;
    *v = strtod(s, &end);
    if (end == s || (*end && *end != ' '))
        return -1;
    *p = end;
    return 0;
}

static int field_end(const char *p)
{
    return *p ? -1 : 0;
}

/* A text field "key text": the unescaped text (malloc'd), or NULL. */
static char *get_text(const char *s)
{
    char *out = malloc(strlen(s) + 1), *o = out;
    if (!out)
        return NULL;
    for (; *s; s++) {
        if (*s == '\\' && s[1]) {
            s++;
            *o++ = *s == 'n' ? '\n' : *s;
        } else {
            *o++ = *s;
        }
    }
    *o = '\0';
    return out;
}

static int keep_head_line(shard_file *sf, const char *line)
{
    if (sf->n_head == sf->cap_head) {
        size_t cap = sf->cap_head ? 2 * sf->cap_head : 64;
        char **h = realloc(sf->head, cap * sizeof *h);
        if (!h)
            return -1;
        sf->head = h;
        sf->cap_head = cap;
    }
    if (!(sf->head[sf->n_head] = strdup(line)))
        return -1;
    sf->n_head++;
    return 0;
}

/* A release altitude or landing zone, a launch speed: NaN (dispersed) or
 * what the program would accept. */
static int case_value_ok(double v, double lo, double hi)
{
    return isnan(v) || (v >= lo && v <= hi);
}

/* What read_head has seen of a header: the lines given once, and how many
 * of the cases, quantities, events and dispersions. */
typedef struct head_seen {
    int block, pairs, have_counts, have_hash, have_seed, have_samples;
    size_t ic, iq, ie, idp;
} head_seen;

/* A line of the header that says which run it is: 1 where well formed, 0
 * where not, -1 where it is no such line (*shared_line 0: a line each
 * shard has its own of). */
static int run_line(mc_state *s, head_seen *h, const char *line, int *shared_line)
{
    int ok = 1;
    const char *p;
    if (!strncmp(line, "program ", 8)) {
        ok = !s->program && (s->program = get_text(line + 8)) != NULL;
    } else if (!strncmp(line, "system ", 7)) {
        char *end;
        s->hash = strtoull(line + 7, &end, 16);
        ok = !h->have_hash && strlen(line + 7) == 16 && !*end && line[7] != '-' &&
             line[7] != '+';
        h->have_hash = 1;
    } else if (!strncmp(line, "seed", 4)) {
        p = line + 4;
        ok = !h->have_seed && field_u64(&p, &s->seed) == 0 && field_end(p) == 0;
        h->have_seed = 1;
    } else if (!strncmp(line, "samples", 7)) {
        p = line + 7;
        ok = !h->have_samples && field_u64(&p, &s->samples) == 0 && field_end(p) == 0 &&
             s->samples >= 1 && s->samples <= MC_MAX_SAMPLES;
        h->have_samples = 1;
    } else if (!strncmp(line, "block", 5) && line[5] == ' ') {
        p = line + 5;
        ok = field_int(&p, MC_BLOCK, MC_BLOCK, &h->block) == 0 && field_end(p) == 0;
    } else if (!strncmp(line, "group_pairs", 11)) {
        p = line + 11;
        ok = field_int(&p, MC_GROUP_PAIRS, MC_GROUP_PAIRS, &h->pairs) == 0 && field_end(p) == 0;
    } else if (!strncmp(line, "shard ", 6)) {
        p = line + 5;
        *shared_line = 0;
        ok = field_int(&p, 1, 1000000, &s->shard_k) == 0 &&
             field_int(&p, 1, 1000000, &s->shard_n) == 0 && field_end(p) == 0 &&
             s->shard_k <= s->shard_n;
    } else if (!strncmp(line, "blocks", 6)) {
        p = line + 6;
        *shared_line = 0;
        ok = field_u64(&p, &s->b0) == 0 && field_u64(&p, &s->b1) == 0 && field_end(p) == 0;
    } else if (!strncmp(line, "name ", 5)) {
        ok = !s->system_name && (s->system_name = get_text(line + 5)) != NULL;
    } else if (!strncmp(line, "path ", 5)) {
        *shared_line = 0; /* the name a shard's node gave the file */
        ok = !s->path && (s->path = get_text(line + 5)) != NULL;
    } else if (!strncmp(line, "design_factor", 13)) {
        p = line + 13;
        ok = field_double(&p, &s->design_factor) == 0 && field_end(p) == 0 &&
             (isnan(s->design_factor) ||
              (s->design_factor >= 1.0 && s->design_factor <= 20.0)); /* [strength]'s range */
    } else {
        ok = -1;
    }
    return ok;
}

/* The counts line: *ok; returns 0, 2 (err) or -1 (out of memory). */
static int counts_line(shard_file *sf, head_seen *h, const char *line, int *ok, char *err,
                       size_t errlen)
{
    mc_state *s = sf->s;
    const char *p = line + 6;
    *ok = !h->have_counts && field_size(&p, &s->nc) == 0 && field_size(&p, &s->nq) == 0 &&
          field_size(&p, &s->ne) == 0 && field_size(&p, &s->nd) == 0 && field_end(p) == 0;
    /* each case, quantity, member load and dispersion has a line of
     * at least 11, 12, 20 and 12 bytes: no more of them than the
     * file can hold */
    if (*ok && (s->nc > sf->size / 11 || s->nq > sf->size / 12 || s->ne > sf->size / 20 ||
                s->nd > sf->size / 12 || s->nq > 1000 || s->ne > 1000 ||
                (s->nc && (s->nq == 0))))
        return bad_state(err, errlen, sf, "it declares %zu cases, %zu quantities, %zu "
                                          "loads and %zu dispersions, more than a file "
                                          "of %" PRIu64 " bytes holds",
                         s->nc, s->nq, s->ne, s->nd, sf->size);
    if (*ok) {
        h->have_counts = 1;
        s->cases = calloc(s->nc ? s->nc : 1, sizeof *s->cases);
        s->q = calloc(s->nq ? s->nq : 1, sizeof *s->q);
        s->e = calloc(s->ne ? s->ne : 1, sizeof *s->e);
        s->disp = calloc(s->nd ? s->nd : 1, sizeof *s->disp);
        if (!s->cases || !s->q || !s->e || !s->disp)
            return -1;
    }
    return 0;
}

/* A line of the header after the counts (a dispersion, a case, a quantity,
 * a member load): *ok; returns 0, or -1 (out of memory). */
static int item_line(mc_state *s, head_seen *h, const char *line, int *ok)
{
    const char *p;
    *ok = 1;
    if (!strncmp(line, "dispersion ", 11)) {
        *ok = h->idp < s->nd && (s->disp[h->idp] = get_text(line + 11)) != NULL;
        h->idp++;
    } else if (!strncmp(line, "case", 4)) {
        double v[3];
        p = line + 4;
        *ok = h->ic < s->nc && field_double(&p, &v[0]) == 0 && field_double(&p, &v[1]) == 0 &&
              field_double(&p, &v[2]) == 0 && field_end(p) == 0 &&
              case_value_ok(v[0], CONFIG_LOWEST_LAND_M, 50000.0) &&
              case_value_ok(v[1], CONFIG_LOWEST_LAND_M, 50000.0) &&
              case_value_ok(v[2], 0.0, 2000.0) && (isnan(v[0]) ? isnan(v[1]) : 1) &&
              (isnan(v[1]) || v[1] < v[0]);
        if (*ok)
            s->cases[h->ic] = (mc_case){v[0], v[1], v[2]};
        h->ic++;
    } else if (!strncmp(line, "quantity ", 9)) {
        int dim = -1, n = 0;
        size_t iq = h->iq;
        *ok = iq < s->nq && sscanf(line + 9, "%71s %23s %n", s->q[iq].name, s->q[iq].symbol,
                                   &n) == 2 && n > 0;
        if (*ok) {
            p = line + 9 + n - 1;
            *ok = field_int(&p, 0, CHUTE_DIM_COUNT_ - 1, &dim) == 0 && field_end(p) == 0;
            s->q[iq].dim = (chute_dimension)dim;
        }
        h->iq++;
    } else if (!strncmp(line, "event", 5)) {
        int q = -1, kind = -1, n = 0;
        size_t ie = h->ie;
        p = line + 5;
        *ok = ie < s->ne && field_int(&p, 0, (int)(s->nq ? s->nq - 1 : 0), &q) == 0 &&
              s->nq > 0 && field_int(&p, 0, EV_DECLARED, &kind) == 0 &&
              field_double(&p, &s->e[ie].strength_n) == 0 &&
              isfinite(s->e[ie].strength_n) && s->e[ie].strength_n > 0.0 &&
              strncmp(p, " member ", 8) == 0 && (n = 8) > 0 &&
              s->q[q].dim == CHUTE_DIM_FORCE;
        if (*ok) {
            s->e[ie].q = q;
            s->e[ie].kind = kind;
            char *m = get_text(p + n);
            if (!m)
                return -1;
            *ok = *m != '\0';
            snprintf(s->e[ie].member, sizeof s->e[ie].member, "%s", m);
            free(m);
        }
        h->ie++;
    } else {
        *ok = 0;
    }
    return 0;
}

/* The header read to its first group (line NULL: cut short): every line
 * it must have, the shard's blocks its own.  Returns 0 or 2 (err). */
static int head_complete(shard_file *sf, const head_seen *h, const char *line, char *err,
                         size_t errlen)
{
    const mc_state *s = sf->s;
    if (!line)
        return bad_state(err, errlen, sf, "cut short in its header");
    if (!s->program || !h->have_hash || !h->have_seed || !h->have_samples || !h->block ||
        !h->pairs || !s->shard_n || !s->system_name || !s->path || !h->have_counts ||
        h->ic != s->nc || h->iq != s->nq || h->ie != s->ne || h->idp != s->nd)
        return bad_state(err, errlen, sf, "its header is incomplete");
    uint64_t n_blocks = (s->samples + MC_BLOCK - 1) / MC_BLOCK;
    if (s->b0 != n_blocks * (uint64_t)(s->shard_k - 1) / (uint64_t)s->shard_n ||
        s->b1 != n_blocks * (uint64_t)s->shard_k / (uint64_t)s->shard_n)
        return bad_state(err, errlen, sf, "blocks %" PRIu64 " to %" PRIu64 " are not shard %d "
                                          "of %d's", s->b0, s->b1, s->shard_k, s->shard_n);
    return 0;
}

/* The state's header, to its first group (kept pending).  Returns 0, 2
 * (err), or -1 (out of memory). */
static int read_head(shard_file *sf, char *err, size_t errlen)
{
    mc_state *s = sf->s = calloc(1, sizeof *s);
    if (!s)
        return -1;
    char *line = state_line(sf);
    int version = 0;
    if (!line || sscanf(line, "chuteperf-montecarlo-state %d", &version) != 1) {
        snprintf(err, errlen, "%s: not a chuteperf Monte Carlo state file", sf->name);
        return 2;
    }
    if (version != MC_STATE_VERSION) {
        snprintf(err, errlen, "%s: state format version %d; this chuteperf reads version %d "
                              "(merge the shards with the chuteperf that wrote them)",
                 sf->name, version, MC_STATE_VERSION);
        return 2;
    }
    head_seen h = {0};
    while ((line = state_line(sf)) != NULL) {
        if (!strncmp(line, "group ", 6) || !strncmp(line, "end ", 4)) {
            sf->pending = 1;
            break;
        }
        int shared_line = 1, rc = 0;
        int ok = run_line(s, &h, line, &shared_line);
        if (ok < 0 && !strncmp(line, "counts", 6))
            rc = counts_line(sf, &h, line, &ok, err, errlen);
        else if (ok < 0 && !h.have_counts)
            ok = 0;
        else if (ok < 0)
            rc = item_line(s, &h, line, &ok);
        if (rc)
            return rc;
        if (!ok)
            return bad_state(err, errlen, sf, "at '%.60s'", line);
        if (shared_line && keep_head_line(sf, line) != 0)
            return -1;
    }
    return head_complete(sf, &h, line, err, errlen);
}

/* Shard sf's part of the group at hand, added into the run's state r (its
 * blocks after the shards before it: *block is the next expected).
 * Returns 0, 2 (err) or -1 (out of memory). */
static int read_group(shard_file *sf, mc_state *r, uint64_t *block, char *err, size_t errlen)
{
    const mc_state *s = sf->s;
    size_t gc = r->c1 - r->c0, gq = gc * r->nq, ge = gc * r->ne;
    char *line = state_line(sf);
    const char *p;
    size_t c0, c1;
    p = line ? line + 5 : NULL;
    if (!line || strncmp(line, "group ", 6) != 0 || field_size(&p, &c0) != 0 ||
        field_size(&p, &c1) != 0 || field_end(p) != 0 || c0 != r->c0 || c1 != r->c1)
        return bad_state(err, errlen, sf, "cases %zu to %zu expected: at '%.40s'", r->c0 + 1,
                         r->c1, line ? line : "the end");
    for (size_t c = 0; c < gc; c++) {
        failinfo f = {0};
        int n = 0;
        line = state_line(sf);
        p = line ? line + 4 : NULL;
        if (!line || strncmp(line, "fail ", 5) != 0 || field_u64(&p, &f.n) != 0 ||
            field_u64(&p, &f.first) != 0 || strncmp(p, " msg ", 5) != 0 || (n = 5) == 0 ||
            f.n > s->samples || (f.n && f.first >= s->samples))
            return bad_state(err, errlen, sf, "case %zu's failures", r->c0 + c + 1);
        char *m = get_text(p + n);
        if (!m)
            return -1;
        snprintf(f.msg, sizeof f.msg, "%s", m);
        free(m);
        mc_fail_merge(&r->fail[c], &f);
    }
    for (size_t j = 0; j < ge; j++) {
        counts k;
        line = state_line(sf);
        p = line ? line + 5 : NULL;
        if (!line || strncmp(line, "count ", 6) != 0 || field_u64(&p, &k.trials) != 0 ||
            field_u64(&p, &k.exceed) != 0 || field_u64(&p, &k.negative) != 0 ||
            field_end(p) != 0 || k.trials > s->samples || k.exceed > k.trials ||
            k.negative > k.trials)
            return bad_state(err, errlen, sf, "a member load's counts");
        r->cnt[j].trials += k.trials;
        r->cnt[j].exceed += k.exceed;
        r->cnt[j].negative += k.negative;
    }
    while ((line = state_line(sf)) != NULL && !strncmp(line, "H ", 2)) {
        size_t j;
        uint64_t ord, n;
        p = line + 1;
        if (field_size(&p, &j) != 0 || field_u64(&p, &ord) != 0 || field_u64(&p, &n) != 0 ||
            field_end(p) != 0 || j >= gq || ord >= 2 * H_HALF || n == 0 || n > s->samples)
            return bad_state(err, errlen, sf, "a histogram's count");
        if (mc_hist_add(&r->h[j], (uint32_t)ord, n) != 0)
            return -1;
    }
    if (line)
        sf->pending = 1;
    for (uint64_t b = s->b0; b < s->b1; b++) {
        uint64_t idx;
        line = state_line(sf);
        p = line ? line + 1 : NULL;
        if (!line || strncmp(line, "B ", 2) != 0 || field_u64(&p, &idx) != 0 ||
            field_end(p) != 0 || idx != *block)
            return bad_state(err, errlen, sf, "block %" PRIu64 " expected", *block);
        uint64_t in_block = s->samples - b * MC_BLOCK < MC_BLOCK ? s->samples - b * MC_BLOCK
                                                                  : MC_BLOCK;
        for (size_t j = 0; j < gq; j++) {
            acc a;
            line = state_line(sf);
            p = line;
            if (p && *p != ' ' && field_u64(&p, &a.n) == 0 && field_double(&p, &a.mean) == 0 &&
                field_double(&p, &a.m2) == 0 && field_double(&p, &a.min) == 0 &&
                field_double(&p, &a.max) == 0 && field_end(p) == 0 && a.n <= in_block &&
                (a.n == 0 ||
                 (isfinite(a.mean) && isfinite(a.m2) && isfinite(a.min) && isfinite(a.max) &&
                  a.m2 >= 0.0 && a.min <= a.max && a.mean >= a.min - 1e-9 * fabs(a.min) &&
                  a.mean <= a.max + 1e-9 * fabs(a.max)))) {
                mc_acc_merge(&r->total[j], &a);
                continue;
            }
            return bad_state(err, errlen, sf, "block %" PRIu64 "'s sums", idx);
        }
        (*block)++;
    }
    return 0;
}

/* The group of r at hand, read from every shard in order and checked as
 * a whole: its histograms hold its sums' samples, no count is above them. */
static int merge_group(shard_file *const *order, int shards, mc_state *r, char *err,
                       size_t errlen)
{
    uint64_t block = 0;
    for (int k = 0; k < shards; k++) {
        int rc = read_group(order[k], r, &block, err, errlen);
        if (rc)
            return rc;
    }
    size_t gc = r->c1 - r->c0;
    for (size_t j = 0; j < gc * r->nq; j++) {
        uint64_t held = 0;
        const hist *h = &r->h[j];
        for (uint32_t t = 0; h->mid && t < H_TOP; t++)
            for (uint32_t m = 0; h->mid[t] && m < H_MID; m++)
                for (uint32_t p = 0; h->mid[t][m] && p < H_PAGE; p++)
                    held += h->mid[t][m][p];
        if (held != r->total[j].n || held > r->samples) {
            snprintf(err, errlen, "case %zu: the shards' histograms and sums disagree (%" PRIu64
                                  " and %" PRIu64 " samples): damaged states",
                     r->c0 + j / r->nq + 1, held, r->total[j].n);
            return 2;
        }
    }
    for (size_t j = 0; j < gc * r->ne; j++)
        if (r->cnt[j].trials > r->samples) {
            snprintf(err, errlen, "case %zu: the shards' counts are more than their samples: "
                                  "damaged states", r->c0 + j / (r->ne ? r->ne : 1) + 1);
            return 2;
        }
    for (size_t c = 0; c < gc; c++)
        if (r->fail[c].n > r->samples) {
            snprintf(err, errlen, "case %zu: the shards count more failed samples than samples: "
                                  "damaged states", r->c0 + c + 1);
            return 2;
        }
    return 0;
}

static void shard_free(shard_file *sf)
{
    mc_state_free(sf->s);
    sf->s = NULL;
    for (size_t i = 0; i < sf->n_head; i++)
        free(sf->head[i]);
    free(sf->head);
    sf->head = NULL;
    sf->n_head = sf->cap_head = 0;
    free(sf->line);
    sf->line = NULL;
    sf->cap = 0;
}

/* Every shard's file, from its start: checked, its header read. */
static int open_shard(shard_file *sf, char *err, size_t errlen)
{
    shard_free(sf);
    int rc = check_sum(sf, err, errlen);
    if (rc == 0)
        rc = read_head(sf, err, errlen);
    return rc;
}

/* The headers of two shards: the first line that differs. */
static int same_run(const shard_file *a, const shard_file *b, char *err, size_t errlen)
{
    size_t n = a->n_head < b->n_head ? a->n_head : b->n_head;
    for (size_t i = 0; i <= n; i++) {
        const char *x = i < a->n_head ? a->head[i] : "(no more)";
        const char *y = i < b->n_head ? b->head[i] : "(no more)";
        if (i == n && a->n_head == b->n_head)
            break;
        if (strcmp(x, y) != 0) {
            snprintf(err, errlen, "%s is not a shard of the same run as %s: it has '%.100s' "
                                  "where %s has '%.100s'", b->name, a->name, y, a->name, x);
            return 2;
        }
    }
    if (a->s->shard_n != b->s->shard_n) {
        snprintf(err, errlen, "%s is a shard of %d where %s is of %d: not one run", b->name,
                 b->s->shard_n, a->name, a->s->shard_n);
        return 2;
    }
    return 0;
}

/* One pass over the shards' groups, each merged into r and, where out,
 * written.  Returns 0, 2 (err), 3 (out not written) or -1. */
static int merge_pass(shard_file *sf, shard_file **order, size_t n, mc_state *r,
                      mc_output *out, char *err, size_t errlen)
{
    int shards = (int)n;
    for (size_t i = 0; i < n; i++) {
        int rc = open_shard(&sf[i], err, errlen);
        if (rc)
            return rc;
    }
    r->any_failed = 0;
    for (size_t c0 = 0; c0 < r->nc; c0 += r->gcap) {
        mc_group_begin(r, c0);
        int rc = merge_group(order, shards, r, err, errlen);
        if (rc)
            return rc;
        for (size_t c = 0; c < r->c1 - r->c0; c++)
            r->any_failed |= r->fail[c].n > 0;
        if (out && mc_out_group(out, r) != 0)
            return 3;
    }
    for (size_t i = 0; i < n; i++) {
        char *line = state_line(&sf[i]);
        if (!line || strncmp(line, "end ", 4) != 0)
            return bad_state(err, errlen, &sf[i], "text after its last group");
    }
    if (out && mc_out_end(out, r) != 0)
        return 3;
    return 0;
}

/* The shards' files opened, their headers read, each of the same run and
 * a shard of its own.  Returns 0, 2 (err) or -1. */
static int open_shards(shard_file *sf, FILE *const *files, const char *const *names, size_t n,
                       char *err, size_t errlen)
{
    int rc = 0;
    for (size_t i = 0; i < n && rc == 0; i++) {
        sf[i].f = files[i];
        sf[i].name = names[i];
        struct stat st;
        sf[i].size = fstat(fileno(files[i]), &st) == 0 && st.st_size > 0 ? (uint64_t)st.st_size
                                                                         : 0;
        rc = open_shard(&sf[i], err, errlen);
        if (rc == 0 && i > 0)
            rc = same_run(&sf[0], &sf[i], err, errlen);
        for (size_t k = 0; rc == 0 && k < i; k++)
            if (sf[k].s->shard_k == sf[i].s->shard_k) {
                snprintf(err, errlen, "%s and %s are both shard %d of %d", names[k], names[i],
                         sf[i].s->shard_k, sf[i].s->shard_n);
                rc = 2;
            }
    }
    return rc;
}

/* Every shard of the run given: 0, or 2 (err) for the first missing. */
static int no_shard_missing(const shard_file *sf, size_t n, char *err, size_t errlen)
{
    int shards = sf[0].s->shard_n;
    if ((size_t)shards != n) {
        for (int k = 1; k <= shards; k++) {
            int found = 0;
            for (size_t i = 0; i < n; i++)
                found |= sf[i].s->shard_k == k;
            if (!found) {
                snprintf(err, errlen, "shard %d of %d is missing", k, shards);
                return 2;
            }
        }
    }
    return 0;
}

/* The merged run's state r from shard 1's header h: 0, or -1. */
static int merged_state(mc_state *r, const mc_state *h)
{
    *r = (mc_state){0};
    r->hash = h->hash;
    r->seed = h->seed;
    r->samples = h->samples;
    r->nq = h->nq;
    r->ne = h->ne;
    r->nc = h->nc;
    r->nd = h->nd;
    r->design_factor = h->design_factor;
    r->system_name = strdup(h->system_name);
    r->path = strdup(h->path);
    r->program = strdup(h->program);
    r->q = calloc(r->nq ? r->nq : 1, sizeof *r->q);
    r->e = calloc(r->ne ? r->ne : 1, sizeof *r->e);
    r->cases = calloc(r->nc ? r->nc : 1, sizeof *r->cases);
    r->disp = calloc(r->nd ? r->nd : 1, sizeof *r->disp);
    if (!r->system_name || !r->path || !r->program || !r->q || !r->e || !r->cases ||
        !r->disp || mc_state_alloc(r) != 0)
        return -1;
    memcpy(r->q, h->q, r->nq * sizeof *r->q);
    memcpy(r->e, h->e, r->ne * sizeof *r->e);
    memcpy(r->cases, h->cases, r->nc * sizeof *r->cases);
    for (size_t k = 0; k < r->nd; k++)
        if (!(r->disp[k] = strdup(h->disp[k]))) {
            r->nd = k;
            return -1;
        }
    return 0;
}

int mc_merge(FILE *const *files, const char *const *names, size_t n, mc_output *out, char *err,
             size_t errlen)
{
    if (n == 0) {
        snprintf(err, errlen, "no state files given");
        return 2;
    }
    shard_file *sf = calloc(n, sizeof *sf);
    shard_file **order = calloc(n, sizeof *order);
    mc_state *r = NULL;
    int rc = 0;
    if (!sf || !order) {
        rc = -1;
        goto done;
    }
    rc = open_shards(sf, files, names, n, err, errlen);
    if (rc || (rc = no_shard_missing(sf, n, err, errlen)) != 0)
        goto done;
    for (size_t i = 0; i < n; i++)
        order[sf[i].s->shard_k - 1] = &sf[i];
    /* The run: shard 1's header, its groups the shards' added, blocks in
     * order; read through once to check it all, then again to write it,
     * so that no output is begun for states that fail part way. */
    r = calloc(1, sizeof *r);
    if (!r || merged_state(r, order[0]->s) != 0) {
        rc = -1;
        goto done;
    }
    rc = merge_pass(sf, order, n, r, NULL, err, errlen);
    if (rc == 0)
        rc = merge_pass(sf, order, n, r, out, err, errlen);
    if (rc == 0 && r->any_failed)
        rc = 1;
done:
    if (rc == -1)
        snprintf(err, errlen, "out of memory");
    for (size_t i = 0; sf && i < n; i++)
        shard_free(&sf[i]);
    free(sf);
    free(order);
    mc_state_free(r);
    return rc;
}
