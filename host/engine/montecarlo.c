#include "engine/montecarlo.h"

#include "engine/chain.h"
#include "engine/margin.h"
#include "base/text.h"
#include "engine/validity.h"
#include "output/warn.h"

#include <errno.h>
#include <inttypes.h>
#include <jansson.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

/* ---- What is counted ------------------------------------------------------ */

/* A result quantity: a built-in result, x, or a declared result. */
typedef struct quantity {
    char name[72];
    char symbol[24];
    chute_dimension dim;
    int builtin;  /* CHUTE_RESULT_* or -1 */
    int declared; /* index among the chain's declared results, or -1 */
} quantity;

enum { EV_LINES = 0, EV_RISERS = 1, EV_EXTRACTION = 2, EV_DECLARED = 3 };

/* A load on a member: the load exceeds the member's strength, and its
 * margin of safety is negative (load x design factor above it). */
typedef struct event {
    int q;           /* the load's quantity */
    int kind;        /* EV_* */
    int declared;    /* EV_DECLARED: the declared result's index */
    char member[72]; /* "suspension lines", "risers", ..., a declared member's name */
    double strength_n; /* the nominal one (a dispersed strength varies per sample) */
} event;

typedef struct acc {
    uint64_t n;
    double mean, m2, min, max;
} acc;

typedef struct counts {
    uint64_t trials, exceed, negative;
} counts;

typedef struct failinfo {
    uint64_t n;
    uint64_t first; /* sample index of the first failure */
    char msg[600];
} failinfo;

/* ---- Histograms ----------------------------------------------------------- */

/* A value's bin: its sign, exponent and 10 leading mantissa bits, as an
 * ordinal that sorts like the values (22 bits). */
#define H_HALF (1u << 21)
#define H_TOP 256
#define H_MID 64
#define H_PAGE 256

typedef struct hist {
    /* mid[t][m] is a page of H_PAGE counts, or NULL; mid itself (H_TOP
     * of them) is NULL until the first count */
    uint64_t ***mid;
} hist;

static uint32_t bin_of(double v)
{
    uint64_t b;
    memcpy(&b, &v, sizeof b);
    uint32_t key = (uint32_t)((b & 0x7FFFFFFFFFFFFFFFull) >> 42);
    return (b >> 63) ? H_HALF - 1 - key : H_HALF + key;
}

/* The middle of a bin. */
static double bin_value(uint32_t ord)
{
    int neg = ord < H_HALF;
    uint64_t key = neg ? H_HALF - 1 - ord : ord - H_HALF;
    uint64_t lo_b = key << 42, hi_b = (key + 1) << 42;
    double lo, hi;
    memcpy(&lo, &lo_b, sizeof lo);
    memcpy(&hi, &hi_b, sizeof hi);
    double mid = lo + (hi - lo) / 2.0;
    return neg ? -mid : mid;
}

static int hist_add(hist *h, uint32_t ord, uint64_t count)
{
    uint32_t t = ord >> 14, m = (ord >> 8) & 63, p = ord & 255;
    if (!h->mid && !(h->mid = calloc(H_TOP, sizeof *h->mid)))
        return -1;
    if (!h->mid[t] && !(h->mid[t] = calloc(H_MID, sizeof *h->mid[t])))
        return -1;
    if (!h->mid[t][m] && !(h->mid[t][m] = calloc(H_PAGE, sizeof *h->mid[t][m])))
        return -1;
    h->mid[t][m][p] += count;
    return 0;
}

static void hist_free(hist *h)
{
    for (int t = 0; h->mid && t < H_TOP; t++) {
        if (!h->mid[t])
            continue;
        for (int m = 0; m < H_MID; m++)
            free(h->mid[t][m]);
        free(h->mid[t]);
        h->mid[t] = NULL;
    }
    free(h->mid);
    h->mid = NULL;
}

/* Add b into a. */
static int hist_merge(hist *a, const hist *b)
{
    for (uint32_t t = 0; b->mid && t < H_TOP; t++)
        for (uint32_t m = 0; b->mid[t] && m < H_MID; m++)
            for (uint32_t p = 0; b->mid[t][m] && p < H_PAGE; p++)
                if (b->mid[t][m][p] && hist_add(a, t << 14 | m << 8 | p, b->mid[t][m][p]))
                    return -1;
    return 0;
}

/* The middle of the bin that holds the r-th smallest value (1-based). */
static double hist_rank(const hist *h, uint64_t r)
{
    uint64_t seen = 0;
    for (uint32_t t = 0; h->mid && t < H_TOP; t++)
        for (uint32_t m = 0; h->mid[t] && m < H_MID; m++)
            for (uint32_t p = 0; h->mid[t][m] && p < H_PAGE; p++) {
                seen += h->mid[t][m][p];
                if (seen >= r)
                    return bin_value(t << 14 | m << 8 | p);
            }
    return NAN;
}

/* ---- The state ------------------------------------------------------------ */

typedef struct mc_case {
    double release_m, landing_m, v0_ms; /* NaN: dispersed */
} mc_case;

/* The run's description, and the group of cases at hand: [c0, c1), at
 * most gcap of them, whose accumulators are indexed from c0. */
struct mc_state {
    char *system_name, *path, *program;
    uint64_t hash, seed, samples;
    int shard_k, shard_n;
    uint64_t b0, b1; /* the blocks computed: [b0, b1) */
    size_t nq, ne, nc, nd;
    quantity *q;
    event *e;
    mc_case *cases;
    char **disp; /* "load.weight = normal(250 lb, 15 lb)" */
    double design_factor;
    size_t gcap, c0, c1;
    acc *total;     /* gcap x nq: the blocks combined in order */
    hist *h;        /* gcap x nq */
    counts *cnt;    /* gcap x ne */
    failinfo *fail; /* gcap */
    FILE *blocks;   /* a shard's block partials of the group, in order */
    int any_failed; /* some sample of some group failed */
};

static void acc_merge(acc *a, const acc *b)
{
    if (b->n == 0)
        return;
    if (a->n == 0) {
        *a = *b;
        return;
    }
    double na = (double)a->n, nb = (double)b->n, n = na + nb;
    double delta = b->mean - a->mean;
    a->mean += delta * (nb / n);
    a->m2 += b->m2 + delta * delta * (na * nb / n);
    a->min = b->min < a->min ? b->min : a->min;
    a->max = b->max > a->max ? b->max : a->max;
    a->n += b->n;
}

static void fail_merge(failinfo *a, const failinfo *b)
{
    if (b->n && (a->n == 0 || b->first < a->first)) {
        a->first = b->first;
        memcpy(a->msg, b->msg, sizeof a->msg);
    }
    a->n += b->n;
}

static void mc_free(mc_state *s)
{
    if (!s)
        return;
    for (size_t i = 0; s->h && i < s->gcap * s->nq; i++)
        hist_free(&s->h[i]);
    for (size_t i = 0; s->disp && i < s->nd; i++)
        free(s->disp[i]);
    if (s->blocks)
        fclose(s->blocks);
    free(s->disp);
    free(s->h);
    free(s->total);
    free(s->cnt);
    free(s->fail);
    free(s->q);
    free(s->e);
    free(s->cases);
    free(s->system_name);
    free(s->path);
    free(s->program);
    free(s);
}

/* Cases per group: MC_GROUP_PAIRS pairs of (case, quantity or member
 * load), at least one case. */
static size_t group_capacity(size_t nq, size_t ne)
{
    size_t per = nq + ne;
    size_t g = per ? MC_GROUP_PAIRS / per : MC_GROUP_PAIRS;
    return g ? g : 1;
}

/* Room for one group's accumulators once nq and ne are known. */
static int state_alloc(mc_state *s)
{
    s->gcap = group_capacity(s->nq, s->ne);
    size_t gq = s->gcap * s->nq > 0 ? s->gcap * s->nq : 1;
    size_t ge = s->gcap * s->ne > 0 ? s->gcap * s->ne : 1;
    s->total = calloc(gq, sizeof *s->total);
    s->h = calloc(gq, sizeof *s->h);
    s->cnt = calloc(ge, sizeof *s->cnt);
    s->fail = calloc(s->gcap, sizeof *s->fail);
    return s->total && s->h && s->cnt && s->fail ? 0 : -1;
}

/* The group that begins at case c0, its accumulators empty. */
static void group_begin(mc_state *s, size_t c0)
{
    for (size_t i = 0; i < s->gcap * s->nq; i++)
        hist_free(&s->h[i]);
    memset(s->total, 0, s->gcap * s->nq * sizeof *s->total);
    memset(s->cnt, 0, s->gcap * s->ne * sizeof *s->cnt);
    memset(s->fail, 0, s->gcap * sizeof *s->fail);
    s->c0 = c0;
    s->c1 = c0 + s->gcap < s->nc ? c0 + s->gcap : s->nc;
}

/* ---- The quantities of a chain -------------------------------------------- */

static const struct {
    const char *name, *symbol;
    chute_dimension dim;
    size_t offset;
    unsigned bit;
} builtins[CHUTE_RESULT_COUNT] = {
#define X(id, name, symbol, dim, field, column, help) \
    {#name, symbol, dim, offsetof(chute_state, field), CHUTE_HAVE_##id},
    CHUTE_RESULTS(X)
#undef X
};

static int describe_quantities(mc_state *s, const config_system *cs, const chain *ch)
{
    unsigned provides = chain_provides(ch);
    size_t nd = chain_declared_count(ch);
    s->q = calloc(CHUTE_RESULT_COUNT + 1 + nd, sizeof *s->q);
    s->e = calloc(2 * MARGIN_MEMBERS + nd, sizeof *s->e);
    if (!s->q || !s->e)
        return -1;
    int q_fs = -1, q_fo = -1;
    for (int k = 0; k < CHUTE_RESULT_COUNT; k++) {
        if (!(provides & builtins[k].bit))
            continue;
        quantity *q = &s->q[s->nq];
        snprintf(q->name, sizeof q->name, "%s", builtins[k].name);
        snprintf(q->symbol, sizeof q->symbol, "%s", builtins[k].symbol);
        q->dim = builtins[k].dim;
        q->builtin = k;
        q->declared = -1;
        if (builtins[k].bit == CHUTE_HAVE_F_S)
            q_fs = (int)s->nq;
        if (builtins[k].bit == CHUTE_HAVE_F_O)
            q_fo = (int)s->nq;
        s->nq++;
    }
    if (q_fo >= 0) { /* x of Eqn 4, with F_o */
        quantity *q = &s->q[s->nq++];
        snprintf(q->name, sizeof q->name, "x");
        snprintf(q->symbol, sizeof q->symbol, "x");
        q->dim = CHUTE_DIM_NONE;
        q->builtin = -1;
        q->declared = -2;
    }
    size_t first_declared = s->nq;
    for (size_t k = 0; k < nd; k++) {
        const chain_declared *d = chain_declared_at(ch, k);
        quantity *q = &s->q[s->nq++];
        snprintf(q->name, sizeof q->name, "%s", d->name);
        snprintf(q->symbol, sizeof q->symbol, "%s", d->symbol);
        q->dim = d->dim;
        q->builtin = -1;
        q->declared = (int)k;
    }
    /* The loads on members: F_s and F_o on each member given, and each
     * declared load whose member has a strength. */
    double strength[MARGIN_MEMBERS] = {cs->system.line_count * cs->system.line_strength_n,
                                       cs->riser_strength_n, cs->extraction_line_strength_n};
    for (int load = 0; load < 2; load++) {
        int q = load ? q_fo : q_fs;
        for (int m = 0; q >= 0 && m < MARGIN_MEMBERS; m++) {
            if (isnan(strength[m]))
                continue;
            event *e = &s->e[s->ne++];
            e->q = q;
            e->kind = m;
            e->declared = -1;
            snprintf(e->member, sizeof e->member, "%s", margin_member_name(m));
            e->strength_n = strength[m];
        }
    }
    for (size_t k = 0; k < nd; k++) {
        const chain_declared *d = chain_declared_at(ch, k);
        double st = margin_declared_strength(cs, d);
        if (d->member == CHUTE_MEMBER_NONE || isnan(st))
            continue;
        event *e = &s->e[s->ne++];
        e->q = (int)(first_declared + k);
        e->kind = EV_DECLARED;
        e->declared = (int)k;
        snprintf(e->member, sizeof e->member, "%s",
                 d->member == CHUTE_MEMBER_OTHER ? d->member_name
                                                 : d->member == CHUTE_MEMBER_LINES
                                                       ? "suspension lines"
                                                       : "risers");
        e->strength_n = st;
    }
    return 0;
}

/* ---- The run -------------------------------------------------------------- */

/* One block's partial: per (case, quantity) of the group, its acc. */
typedef struct block_part {
    int ready;
    uint64_t index;
    acc *a;         /* gcap x nq */
    failinfo *fail; /* gcap */
    char *raw;      /* the block's --raw rows */
    size_t raw_len;
} block_part;

typedef struct shared {
    const mc_run_options *o;
    const dispersion *d;
    mc_state *s;
    pthread_mutex_t mu;
    pthread_cond_t cv;
    uint64_t next_block, merged, end_block, window;
    block_part *slots;
    _Atomic uint64_t done_samples;
    _Atomic int stop;
    /* the first draw outside its range (the lowest sample) */
    uint64_t bad_sample;
    size_t bad_item;
    double bad_value;
    _Atomic int io_error, oom; /* set by any thread */
    int io_errno;              /* the errno of the first write that failed */
    /* Each thread makes its own system and chain (setup_worker), in turn,
     * then waits for the first group: its allocations come from its own
     * arena, so no cache line holds what two threads write for every
     * sample. */
    mc_loader load;
    void *load_ctx;
    const config_system *cs; /* the run's system, for the quantities */
    int setup_status;        /* an exit status a setup chose (2), or 0 */
    uint64_t phase;          /* the group being computed (1, 2, ...); 0: none yet */
    int idle;                /* the workers done with the phase's blocks */
    int finished;            /* no more groups */
    const struct worker *first; /* the worker that describes the quantities */
    /* the samples' warnings, by kind, counted (under mu): said as counts
     * when the run ends, the first of each by sample */
    warn_tally warnings;
} shared;

typedef struct worker {
    /* Apart from the next worker's by more than a cache line, either side:
     * the threads write their own workers for every sample. */
    char pad_before[128];
    shared *sh;
    config_system *cs;
    chain *ch;
    int updatable;
    void **fields; /* per dispersion item: where its value goes */
    double *vals;
    chute_state st;
    /* the block being computed */
    double *shift, *s1, *s2; /* gcap x nq */
    acc *a;
    failinfo *fail;
    hist *h;     /* gcap x nq: this thread's counts of the group */
    counts *cnt; /* gcap x ne */
    FILE *raw;
    char *raw_buf;
    size_t raw_len;
    pthread_t thread;
    int ready; /* setup_worker: 1 done, -1 failed, 0 not yet */
    char pad_after[128];
} worker;

static double quantity_value(const worker *w, const quantity *q)
{
    const chute_state *st = &w->st;
    if (q->builtin >= 0)
        return st->have & builtins[q->builtin].bit
                   ? *(const double *)((const char *)st + builtins[q->builtin].offset)
                   : NAN;
    if (q->declared == -2)
        return st->have & CHUTE_HAVE_F_O ? st->x_factor : NAN;
    uint64_t have = 0;
    const double *v = chain_declared_values(w->ch, &have);
    return (have >> q->declared) & 1 ? v[q->declared] : NAN;
}

static double event_strength(const worker *w, const event *e)
{
    const config_system *cs = w->cs;
    switch (e->kind) {
    case EV_LINES:
        return cs->system.line_count * cs->system.line_strength_n;
    case EV_RISERS:
        return cs->riser_strength_n;
    case EV_EXTRACTION:
        return cs->extraction_line_strength_n;
    default:
        return margin_declared_strength(cs, chain_declared_at(w->ch, (size_t)e->declared));
    }
}

static void record_failure(worker *w, size_t c, uint64_t i, const char *msg)
{
    failinfo *f = &w->fail[c];
    if (f->n++ == 0) {
        f->first = i;
        size_t n = strnlen(msg, sizeof f->msg - 1);
        memcpy(f->msg, msg, n);
        f->msg[n] = '\0';
    }
}

static void raw_number(FILE *f, double v)
{
    fputc(',', f);
    if (isfinite(v))
        fprintf(f, "%.10g", v);
}

static double item_factor(units_system us, const dispersion_item *it)
{
    return it->temperature ? units_out_temp_factor(us) : units_out_factor(us, it->dim);
}

/* One sample: its draws into the thread's system, each case of the group
 * through the chain.  Returns 0, or -1 for a draw outside its range
 * (recorded). */
static int one_sample(worker *w, uint64_t i)
{
    shared *sh = w->sh;
    const dispersion *d = sh->d;
    const mc_state *s = sh->s;
    char msg[1200];
    for (size_t k = 0; k < d->n; k++) {
        const dispersion_item *it = &d->items[k];
        double v = dispersion_draw(it, sh->o->seed, i);
        if (!(v >= it->lo && v <= it->hi)) {
            pthread_mutex_lock(&sh->mu);
            if (i < sh->bad_sample) {
                sh->bad_sample = i;
                sh->bad_item = k;
                sh->bad_value = v;
            }
            pthread_mutex_unlock(&sh->mu);
            return -1;
        }
        w->vals[k] = v;
        if (w->fields[k]) {
            if (it->is_int)
                *(int *)w->fields[k] = (int)v;
            else
                *(double *)w->fields[k] = v;
        }
    }
    int bad = 0;
    msg[0] = '\0';
    if (d->n) {
        if (config_refresh(w->cs, msg, sizeof msg) != 0)
            bad = 1;
        else if (w->updatable) {
            bad = chain_update(w->ch, msg, sizeof msg) != CHUTE_OK;
        } else {
            chain_free(w->ch);
            w->ch = chain_new(w->cs, msg, sizeof msg);
            bad = !w->ch;
            if (w->ch)
                chain_keep_events(w->ch, 0);
        }
    }
    double alt_d = NAN, v_d = NAN;
    for (size_t k = 0; k < d->n; k++) {
        if (d->items[k].what == DISPERSE_RELEASE_ALTITUDE)
            alt_d = w->vals[k];
        if (d->items[k].what == DISPERSE_SPEED)
            v_d = w->vals[k];
    }
    units_system us = sh->o->us;
    for (size_t c = s->c0; c < s->c1; c++) {
        size_t g = c - s->c0;
        double alt = isnan(s->cases[c].release_m) ? alt_d : s->cases[c].release_m;
        double v0 = isnan(s->cases[c].v0_ms) ? v_d : s->cases[c].v0_ms;
        double landing = NAN;
        int ok = !bad;
        char why[1200];
        if (bad)
            snprintf(why, sizeof why, "%s", msg);
        else if (config_landing(w->cs, alt, &landing, why, sizeof why) != 0)
            ok = 0;
        else if (chain_run(w->ch, alt, landing, v0, &w->st, why, sizeof why) != CHUTE_OK)
            ok = 0;
        else if (validity_check_ground(w->cs, w->ch, &w->st, why, sizeof why) != 0)
            ok = 0; /* the canopy opens after the load reached the ground */
        if (!bad && !isnan(landing)) {
            size_t n_warn = 0, dropped = 0;
            const char *wt;
            for (size_t k = 0; (wt = chain_warning(w->ch, k, &n_warn, &dropped)) != NULL; k++) {
                char text[700];
                snprintf(text, sizeof text, "case %zu, sample %" PRIu64 ": %s", c + 1, i, wt);
                warn_units_first(text, sizeof text, sh->o->us);
                pthread_mutex_lock(&sh->mu);
                (void)warn_tally_add(&sh->warnings, text, i * (uint64_t)s->nc + c);
                pthread_mutex_unlock(&sh->mu);
            }
        }
        if (!ok)
            record_failure(w, g, i, why);
        if (w->raw) {
            fprintf(w->raw, "%" PRIu64 ",%zu", i, c + 1);
            for (size_t k = 0; k < d->n; k++)
                raw_number(w->raw, w->vals[k] * item_factor(us, &d->items[k]));
        }
        for (size_t k = 0; k < s->nq; k++) {
            const quantity *q = &s->q[k];
            double v = ok ? quantity_value(w, q) : NAN;
            if (w->raw)
                raw_number(w->raw, v * units_out_factor(us, q->dim));
            if (!isfinite(v))
                continue;
            size_t j = g * s->nq + k;
            acc *a = &w->a[j];
            if (a->n == 0) {
                w->shift[j] = v;
                w->s1[j] = w->s2[j] = 0.0;
                a->min = a->max = v;
            }
            double dv = v - w->shift[j];
            w->s1[j] += dv;
            w->s2[j] += dv * dv;
            a->min = v < a->min ? v : a->min;
            a->max = v > a->max ? v : a->max;
            a->n++;
            if (hist_add(&w->h[j], bin_of(v), 1) != 0)
                sh->oom = 1;
        }
        if (w->raw) {
            fputc(',', w->raw);
            if (!ok)
                report_csv_string(w->raw, why);
            fputc('\n', w->raw);
        }
        if (!ok)
            continue;
        double df = w->cs->design_factor;
        for (size_t k = 0; k < s->ne; k++) {
            const event *e = &s->e[k];
            double load = quantity_value(w, &s->q[e->q]);
            double strength = event_strength(w, e);
            if (!isfinite(load) || isnan(strength))
                continue;
            counts *n = &w->cnt[g * s->ne + k];
            n->trials++;
            n->exceed += load > strength;
            n->negative += !isnan(df) && load * df > strength;
        }
    }
    return 0;
}

/* Merge the blocks that are ready, in order (the caller holds the lock). */
static void merge_ready(shared *sh)
{
    mc_state *s = sh->s;
    size_t gq = (s->c1 - s->c0) * s->nq, gc = s->c1 - s->c0;
    for (;;) {
        block_part *b = &sh->slots[sh->merged % sh->window];
        if (!b->ready || b->index != sh->merged)
            break;
        if (s->blocks) {
            fprintf(s->blocks, "B %" PRIu64 "\n", b->index);
            for (size_t j = 0; j < gq; j++)
                fprintf(s->blocks, "%" PRIu64 " %a %a %a %a\n", b->a[j].n, b->a[j].mean,
                        b->a[j].m2, b->a[j].min, b->a[j].max);
        }
        for (size_t j = 0; j < gq; j++)
            acc_merge(&s->total[j], &b->a[j]);
        for (size_t c = 0; c < gc; c++)
            fail_merge(&s->fail[c], &b->fail[c]);
        if (sh->o->raw && b->raw_len &&
            (fwrite(b->raw, 1, b->raw_len, sh->o->raw) != b->raw_len || ferror(sh->o->raw)) &&
            !sh->io_error) {
            sh->io_errno = errno; /* (the lock is held) */
            sh->io_error = 1;
        }
        free(b->raw);
        b->raw = NULL;
        b->raw_len = 0;
        b->ready = 0;
        sh->merged++;
    }
    pthread_cond_broadcast(&sh->cv);
}

/* The thread's own system, chain and accumulators (made in the thread, so
 * in its own arena).  0, or -1 with the message written (and
 * sh->setup_status 2 for a refused system). */
static int setup_worker(worker *x, int first)
{
    shared *sh = x->sh;
    mc_state *s = sh->s;
    const dispersion *d = sh->d;
    char err[4400];
    if (!(x->cs = sh->load(sh->load_ctx, err, sizeof err)) ||
        !(x->ch = chain_new(x->cs, err, sizeof err))) {
        text_fputs_clean(err, stderr);
        fputc('\n', stderr);
        sh->setup_status = 2;
        return -1;
    }
    if (first && (describe_quantities(s, sh->cs, x->ch) != 0 || state_alloc(s) != 0))
        return -1;
    size_t gq = s->gcap * s->nq > 0 ? s->gcap * s->nq : 1;
    x->updatable = chain_updatable(x->ch);
    chain_keep_events(x->ch, 0);
    x->fields = calloc(d->n ? d->n : 1, sizeof *x->fields);
    x->vals = calloc(d->n ? d->n : 1, sizeof *x->vals);
    x->shift = calloc(gq, sizeof *x->shift);
    x->s1 = calloc(gq, sizeof *x->s1);
    x->s2 = calloc(gq, sizeof *x->s2);
    x->a = calloc(gq, sizeof *x->a);
    x->fail = calloc(s->gcap, sizeof *x->fail);
    x->h = calloc(gq, sizeof *x->h);
    x->cnt = calloc(s->gcap * s->ne > 0 ? s->gcap * s->ne : 1, sizeof *x->cnt);
    if (!x->fields || !x->vals || !x->shift || !x->s1 || !x->s2 || !x->a || !x->fail ||
        !x->h || !x->cnt)
        return -1;
    for (size_t k = 0; k < d->n; k++) {
        char msg[512];
        if (dispersion_field(&d->items[k], x->cs, &x->fields[k], msg, sizeof msg) != 0) {
            fprintf(stderr, "chuteperf: %s\n", msg);
            sh->setup_status = 2;
            return -1;
        }
    }
    return 0;
}

/* The blocks of the group at hand, one after the other, until none is
 * left. */
static void work_group(worker *w)
{
    shared *sh = w->sh;
    mc_state *s = sh->s;
    size_t gq = (s->c1 - s->c0) * s->nq, gc = s->c1 - s->c0;
    for (;;) {
        pthread_mutex_lock(&sh->mu);
        while (!sh->stop && sh->next_block < sh->end_block &&
               sh->next_block >= sh->merged + sh->window)
            pthread_cond_wait(&sh->cv, &sh->mu);
        if (sh->stop || sh->next_block >= sh->end_block) {
            pthread_mutex_unlock(&sh->mu);
            break;
        }
        uint64_t b = sh->next_block++;
        pthread_mutex_unlock(&sh->mu);
        uint64_t i0 = b * MC_BLOCK, i1 = i0 + MC_BLOCK;
        if (i1 > sh->o->samples)
            i1 = sh->o->samples;
        memset(w->a, 0, gq * sizeof *w->a);
        memset(w->fail, 0, gc * sizeof *w->fail);
        if (sh->o->raw) {
            w->raw_buf = NULL;
            w->raw_len = 0;
            w->raw = open_memstream(&w->raw_buf, &w->raw_len);
            if (!w->raw)
                sh->oom = 1;
        }
        int bad = 0;
        uint64_t i = i0;
        for (; i < i1 && !bad; i++)
            bad = one_sample(w, i) != 0;
        /* once a block, not a sample: the threads would fight over the line */
        atomic_fetch_add(&sh->done_samples, i - i0);
        for (size_t j = 0; j < gq; j++) {
            acc *a = &w->a[j];
            if (a->n == 0)
                continue;
            double n = (double)a->n;
            a->mean = w->shift[j] + w->s1[j] / n;
            a->m2 = w->s2[j] - w->s1[j] * w->s1[j] / n;
            if (a->m2 < 0.0)
                a->m2 = 0.0;
        }
        if (w->raw)
            fclose(w->raw);
        w->raw = NULL;
        pthread_mutex_lock(&sh->mu);
        if (bad) {
            /* the blocks after this one are not begun; the earlier ones are
             * finished, so the lowest bad sample is found whatever the threads */
            if (sh->end_block > b + 1)
                sh->end_block = b + 1;
            free(w->raw_buf);
        } else {
            block_part *p = &sh->slots[b % sh->window];
            memcpy(p->a, w->a, gq * sizeof *p->a);
            memcpy(p->fail, w->fail, gc * sizeof *p->fail);
            p->raw = w->raw_buf;
            p->raw_len = w->raw_len;
            p->index = b;
            p->ready = 1;
            merge_ready(sh);
        }
        w->raw_buf = NULL;
        pthread_cond_broadcast(&sh->cv);
        pthread_mutex_unlock(&sh->mu);
    }
}

static void *work(void *arg)
{
    worker *w = arg;
    shared *sh = w->sh;
    int ok = setup_worker(w, w == sh->first) == 0;
    pthread_mutex_lock(&sh->mu);
    w->ready = ok ? 1 : -1;
    pthread_cond_broadcast(&sh->cv);
    pthread_mutex_unlock(&sh->mu);
    uint64_t seen = 0;
    while (ok) {
        pthread_mutex_lock(&sh->mu);
        while (!sh->stop && !sh->finished && sh->phase == seen)
            pthread_cond_wait(&sh->cv, &sh->mu);
        int go = !sh->stop && !sh->finished;
        seen = sh->phase;
        pthread_mutex_unlock(&sh->mu);
        if (!go)
            break;
        work_group(w);
        pthread_mutex_lock(&sh->mu);
        sh->idle++;
        pthread_cond_broadcast(&sh->cv);
        pthread_mutex_unlock(&sh->mu);
    }
    return NULL;
}

static void progress(const shared *sh, uint64_t total, double t0, int last)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    double t = (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec - t0;
    uint64_t done = atomic_load(&sh->done_samples);
    double f = total ? (double)done / (double)total : 1.0;
    double rate = t > 0 ? (double)done / t : 0.0;
    double left = rate > 0 ? (double)(total - done) / rate : 0.0;
    char bar[41];
    int fill = (int)(f * 40.0);
    for (int k = 0; k < 40; k++)
        bar[k] = k < fill ? '#' : '.';
    bar[40] = '\0';
    fprintf(stderr, "\r[%s] %3.0f%% %.3g samples/s, %.0f s left ", bar, 100.0 * f, rate, left);
    if (last)
        fputc('\n', stderr);
    fflush(stderr);
}

/* The cases of the grid: NaN where a [dispersion] draws the value, the
 * landing zone too when it draws the height above it. */
static void fill_cases(mc_state *s, config_system *cs, const dispersion *d)
{
    size_t na = d->release_altitude ? 1 : cs->n_altitudes, nv = d->speed ? 1 : cs->n_speeds;
    int paired = cs->paired && !d->release_altitude && !d->speed;
    int landing_drawn = 0;
    for (size_t k = 0; k < d->n; k++) {
        void *field = NULL;
        char msg[512];
        if (dispersion_field(&d->items[k], cs, &field, msg, sizeof msg) == 0 &&
            (field == (void *)&cs->height_above_ground_m ||
             field == (void *)&cs->landing_elevation_m))
            landing_drawn = 1;
    }
    s->nc = paired ? na : na * nv;
    for (size_t c = 0; s->cases && c < s->nc; c++) {
        size_t a = paired ? c : c / nv, v = paired ? c : c % nv;
        mc_case *k = &s->cases[c];
        k->release_m = d->release_altitude ? NAN : cs->release_altitudes_m[a];
        k->landing_m = landing_drawn                           ? NAN
                       : !isnan(cs->landing_elevation_m)      ? cs->landing_elevation_m
                       : d->release_altitude                  ? NAN
                                                              : k->release_m - cs->height_above_ground_m;
        k->v0_ms = d->speed ? NAN : cs->speeds_ms[v];
    }
}

static void free_worker(worker *w)
{
    mc_state *s = w->sh ? w->sh->s : NULL;
    for (size_t j = 0; s && w->h && j < s->gcap * s->nq; j++)
        hist_free(&w->h[j]);
    chain_free(w->ch);
    config_free(w->cs);
    free(w->fields);
    free(w->vals);
    free(w->shift);
    free(w->s1);
    free(w->s2);
    free(w->a);
    free(w->fail);
    free(w->h);
    free(w->cnt);
}

static int out_group(mc_output *out, mc_state *s);
static int out_end(mc_output *out, mc_state *s);

/* The raw file's header. */
static void raw_header(FILE *raw, const mc_state *s, const dispersion *d, units_system us)
{
    fputs("sample,case", raw);
    for (size_t k = 0; k < d->n; k++) {
        const dispersion_item *it = &d->items[k];
        const char *suffix = it->temperature ? units_out_temp_suffix(us)
                                             : report_suffix(us, it->dim);
        fputc(',', raw);
        report_csv_string(raw, it->name);
        fprintf(raw, "%s%s", *suffix ? "_" : "", suffix);
    }
    for (size_t k = 0; k < s->nq; k++) {
        const char *suffix = report_suffix(us, s->q[k].dim);
        fprintf(raw, ",%s%s%s", s->q[k].name, *suffix ? "_" : "", suffix);
    }
    fputs(",error\n", raw);
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Wait for every started worker to be done with the phase's blocks,
 * drawing the progress bar meanwhile (from a second into the run on, every
 * fifth of a second). */
static void wait_group(shared *sh, int started, uint64_t total, double t0, int *shown)
{
    static double drawn;
    pthread_mutex_lock(&sh->mu);
    while (sh->idle < started) {
        if (!sh->o->progress) {
            pthread_cond_wait(&sh->cv, &sh->mu);
            continue;
        }
        struct timespec until;
        clock_gettime(CLOCK_REALTIME, &until);
        until.tv_nsec += 200000000L;
        if (until.tv_nsec >= 1000000000L) {
            until.tv_sec++;
            until.tv_nsec -= 1000000000L;
        }
        pthread_cond_timedwait(&sh->cv, &sh->mu, &until);
        double t = now_s();
        if (t - t0 >= 1.0 && t - drawn >= 0.2) {
            drawn = t;
            pthread_mutex_unlock(&sh->mu);
            progress(sh, total, t0, 0);
            *shown = 1;
            pthread_mutex_lock(&sh->mu);
        }
    }
    pthread_mutex_unlock(&sh->mu);
}

int mc_run(const mc_run_options *o, config_system *cs, const dispersion *d, mc_loader load,
           void *load_ctx, mc_output *out)
{
    int status = 0;
    mc_state *s = calloc(1, sizeof *s);
    if (!s)
        return -1;
    s->system_name = strdup(cs->name);
    s->path = strdup(cs->path);
    s->program = strdup(o->program ? o->program : "chuteperf");
    s->hash = o->system_hash;
    s->seed = o->seed;
    s->samples = o->samples;
    s->shard_k = o->shard_k;
    s->shard_n = o->shard_n;
    s->design_factor = cs->design_factor;
    uint64_t n_blocks = (o->samples + MC_BLOCK - 1) / MC_BLOCK;
    s->b0 = o->shard_n ? n_blocks * (uint64_t)(o->shard_k - 1) / (uint64_t)o->shard_n : 0;
    s->b1 = o->shard_n ? n_blocks * (uint64_t)o->shard_k / (uint64_t)o->shard_n : n_blocks;
    fill_cases(s, cs, d);
    s->cases = calloc(s->nc ? s->nc : 1, sizeof *s->cases);
    s->disp = calloc(d->n ? d->n : 1, sizeof *s->disp);
    if (!s->system_name || !s->path || !s->program || !s->cases || !s->disp) {
        mc_free(s);
        return -1;
    }
    fill_cases(s, cs, d);
    for (size_t k = 0; k < d->n; k++) {
        char line[400];
        snprintf(line, sizeof line, "%s = %s", d->items[k].name, d->items[k].text);
        if (!(s->disp[k] = strdup(line))) {
            mc_free(s);
            return -1;
        }
        s->nd++;
    }
    int threads = o->threads < 1 ? 1 : o->threads;
    worker *w = calloc((size_t)threads, sizeof *w);
    shared sh = {.o = o, .d = d, .s = s, .bad_sample = UINT64_MAX};
    if (!w) {
        mc_free(s);
        return -1;
    }
    pthread_mutex_init(&sh.mu, NULL);
    pthread_cond_init(&sh.cv, NULL);
    int failed_setup = 0, oom = 0;
    sh.load = load;
    sh.load_ctx = load_ctx;
    sh.cs = cs;
    sh.first = w;
    /* Each thread's system and chain, made by the thread, one after the
     * other (their messages in order); the threads wait for a group. */
    int started = 0;
    for (int t = 0; t < threads && !failed_setup; t++) {
        w[t].sh = &sh;
        if (pthread_create(&w[t].thread, NULL, work, &w[t]) != 0) {
            failed_setup = 1;
            break;
        }
        started++;
        pthread_mutex_lock(&sh.mu);
        while (w[t].ready == 0)
            pthread_cond_wait(&sh.cv, &sh.mu);
        if (w[t].ready < 0)
            failed_setup = 1;
        pthread_mutex_unlock(&sh.mu);
    }
    if (sh.setup_status)
        status = sh.setup_status;
    if (!failed_setup && o->shard_n && !(s->blocks = tmpfile()))
        failed_setup = 1;
    sh.window = 4 * (uint64_t)threads + 4;
    sh.slots = failed_setup ? NULL : calloc(sh.window, sizeof *sh.slots);
    for (uint64_t k = 0; sh.slots && k < sh.window; k++) {
        sh.slots[k].a = calloc(s->gcap * s->nq > 0 ? s->gcap * s->nq : 1, sizeof *sh.slots[k].a);
        sh.slots[k].fail = calloc(s->gcap, sizeof *sh.slots[k].fail);
        if (!sh.slots[k].a || !sh.slots[k].fail)
            failed_setup = 1;
    }
    if (!failed_setup && !sh.slots)
        failed_setup = 1;
    if (failed_setup && !status)
        oom = 1;
    if (!failed_setup && o->raw)
        raw_header(o->raw, s, d, o->us);
    if (!failed_setup) {
        double t0 = now_s();
        uint64_t per_group = (s->b1 - s->b0) * MC_BLOCK;
        if (per_group > o->samples - s->b0 * MC_BLOCK)
            per_group = o->samples - s->b0 * MC_BLOCK;
        uint64_t n_groups = s->nc ? (s->nc + s->gcap - 1) / s->gcap : 0;
        uint64_t total = per_group * n_groups;
        int shown = 0;
        for (size_t c0 = 0; c0 < s->nc; c0 += s->gcap) {
            /* the workers are idle: their counts of the last group go */
            for (int t = 0; t < started; t++) {
                for (size_t j = 0; j < s->gcap * s->nq; j++)
                    hist_free(&w[t].h[j]);
                memset(w[t].cnt, 0, s->gcap * s->ne * sizeof *w[t].cnt);
            }
            group_begin(s, c0);
            if (s->blocks && (fflush(s->blocks) != 0 || ftruncate(fileno(s->blocks), 0) != 0)) {
                oom = 1;
                break;
            }
            if (s->blocks)
                rewind(s->blocks);
            pthread_mutex_lock(&sh.mu);
            sh.next_block = sh.merged = s->b0;
            sh.end_block = s->b1;
            sh.idle = 0;
            sh.phase++;
            pthread_cond_broadcast(&sh.cv);
            pthread_mutex_unlock(&sh.mu);
            wait_group(&sh, started, total, t0, &shown);
            for (int t = 0; t < started; t++) {
                for (size_t j = 0; j < (s->c1 - s->c0) * s->nq; j++)
                    if (hist_merge(&s->h[j], &w[t].h[j]) != 0)
                        sh.oom = 1;
                for (size_t j = 0; j < (s->c1 - s->c0) * s->ne; j++) {
                    s->cnt[j].trials += w[t].cnt[j].trials;
                    s->cnt[j].exceed += w[t].cnt[j].exceed;
                    s->cnt[j].negative += w[t].cnt[j].negative;
                }
            }
            if (sh.bad_sample != UINT64_MAX || sh.oom || sh.io_error)
                break;
            for (size_t c = 0; c < s->c1 - s->c0; c++)
                s->any_failed |= s->fail[c].n > 0;
            if (out_group(out, s) != 0) {
                status = 3;
                break;
            }
        }
        if (shown)
            progress(&sh, total, t0, 1);
    }
    /* the threads waiting for a group are let go */
    pthread_mutex_lock(&sh.mu);
    sh.finished = 1;
    if (failed_setup)
        atomic_store(&sh.stop, 1);
    pthread_cond_broadcast(&sh.cv);
    pthread_mutex_unlock(&sh.mu);
    for (int t = 0; t < started; t++)
        pthread_join(w[t].thread, NULL);
    /* the samples' warnings, as counts: one line a kind */
    for (size_t k = 0; k < sh.warnings.n_kinds && sh.bad_sample == UINT64_MAX; k++) {
        fputs("chuteperf: warning: ", stderr);
        text_fputs_clean(cs->path, stderr);
        fprintf(stderr, ": %" PRIu64 " warnings over the samples like the first, ",
                sh.warnings.kinds[k].n);
        text_fputs_clean(sh.warnings.kinds[k].text, stderr);
        fputc('\n', stderr);
    }
    if (sh.warnings.others && sh.bad_sample == UINT64_MAX)
        fprintf(stderr, "chuteperf: warning: %" PRIu64 " more warnings over the samples, of "
                        "other kinds\n", sh.warnings.others);
    if (sh.bad_sample != UINT64_MAX) {
        const dispersion_item *it = &d->items[sh.bad_item];
        const char *sym = it->temperature            ? "K"
                          : it->dim == CHUTE_DIM_NONE ? ""
                                                      : units_si_symbol(it->dim);
        char unit[24];
        snprintf(unit, sizeof unit, "%s%s", *sym ? " " : "", sym);
        char where[4400];
        config_where(cs, it->line, where, sizeof where);
        if (it->unit_si > 0.0) /* in the unit the file gave it, then SI */
            fprintf(stderr, "%s: [dispersion] '%s' = %s: sample %" PRIu64 " (seed %" PRIu64
                            ") drew %.10g %s (%.10g%s), outside the parameter's range %.6g to "
                            "%.6g %s (give a truncnormal, or a narrower distribution)\n",
                    where, it->name, it->text, sh.bad_sample, o->seed,
                    sh.bad_value / it->unit_si, it->unit, sh.bad_value, unit,
                    it->lo / it->unit_si, it->hi / it->unit_si, it->unit);
        else
            fprintf(stderr, "%s: [dispersion] '%s' = %s: sample %" PRIu64 " (seed %" PRIu64
                            ") drew %.10g%s, outside the parameter's range %g to %g%s (give a "
                            "truncnormal, or a narrower distribution)\n",
                    where, it->name, it->text, sh.bad_sample, o->seed, sh.bad_value, unit, it->lo,
                    it->hi, unit);
        status = 2;
    }
    if (sh.oom)
        oom = 1;
    if (sh.io_error || (o->raw && (fflush(o->raw) != 0 || ferror(o->raw)))) {
        int e = sh.io_error ? sh.io_errno : errno;
        fprintf(stderr, "chuteperf: montecarlo: the --raw file could not be written (%s); "
                        "nothing is written\n", e ? strerror(e) : "write error");
        status = status ? status : 3;
    }
    if (!status && !oom && out_end(out, s) != 0)
        status = 3;
    if (status == 3 && !sh.io_error)
        fprintf(stderr, "chuteperf: montecarlo: the %s could not be written (%s)\n",
                out->state ? "state" : "report", errno ? strerror(errno) : "write error");
    for (int t = 0; t < threads; t++)
        free_worker(&w[t]);
    for (uint64_t k = 0; sh.slots && k < sh.window; k++) {
        free(sh.slots[k].a);
        free(sh.slots[k].fail);
        free(sh.slots[k].raw);
    }
    free(sh.slots);
    free(w);
    pthread_mutex_destroy(&sh.mu);
    pthread_cond_destroy(&sh.cv);
    if (!status && oom)
        status = -1;
    if (!status && s->any_failed)
        status = 1;
    mc_free(s);
    return status;
}

/* ---- The report ------------------------------------------------------------ */

static const double percentiles[] = {0.001, 0.01, 0.05, 0.5, 0.95, 0.99, 0.999};
static const char *const percentile_names[] = {"p0.1", "p1", "p5", "p50", "p95", "p99", "p99.9"};
#define N_PERCENTILES 7
#define Z95 1.959963984540054

/* Wilson's 95 % interval of k successes in n trials. */
static void wilson(uint64_t k, uint64_t n, double *p, double *lo, double *hi)
{
    if (n == 0) {
        *p = *lo = *hi = NAN;
        return;
    }
    double nn = (double)n, ph = (double)k / nn, z2 = Z95 * Z95;
    double centre = (ph + z2 / (2.0 * nn)) / (1.0 + z2 / nn);
    double half = Z95 * sqrt(ph * (1.0 - ph) / nn + z2 / (4.0 * nn * nn)) / (1.0 + z2 / nn);
    *p = ph;
    *lo = centre - half < 0.0 ? 0.0 : centre - half;
    *hi = centre + half > 1.0 ? 1.0 : centre + half;
    /* the bound is exactly 0 (1) where no (every) trial succeeded: the
     * formula's rounding would leave 1e-19 in one run and 0 in another */
    if (k == 0)
        *lo = 0.0;
    if (k == n)
        *hi = 1.0;
}

/* A probability over every sample of a case, the failed ones included: a
 * failed sample has no load, so it is counted once as not exceeding (the low
 * end) and once as exceeding (the high end); lo95 is the low end's Wilson
 * lower bound, hi95 the high end's upper bound.  k of the trials that
 * computed it. */
typedef struct bound {
    double low, high, lo95, hi95;
} bound;

static bound bound_with_failures(uint64_t k, uint64_t trials, uint64_t failed)
{
    bound b;
    double p;
    wilson(k, trials + failed, &b.low, &b.lo95, &p);
    wilson(k + failed, trials + failed, &b.high, &p, &b.hi95);
    return b;
}

/* Fewer samples than this behind a percentile: the report says so. */
#define FEW_SAMPLES 100

typedef struct stats {
    uint64_t n;
    double mean, sd, min, max, pct[N_PERCENTILES];
} stats;

static void stats_of(const mc_state *s, size_t c, size_t k, stats *out)
{
    const acc *a = &s->total[(c - s->c0) * s->nq + k];
    out->n = a->n;
    out->mean = a->n ? a->mean : NAN;
    out->sd = a->n > 1 ? sqrt(a->m2 / (double)(a->n - 1)) : NAN;
    out->min = a->n ? a->min : NAN;
    out->max = a->n ? a->max : NAN;
    for (int p = 0; p < N_PERCENTILES; p++) {
        if (!a->n) {
            out->pct[p] = NAN;
            continue;
        }
        uint64_t r = (uint64_t)ceil(percentiles[p] * (double)a->n - 1e-9);
        r = r < 1 ? 1 : r > a->n ? a->n : r;
        double v = hist_rank(&s->h[(c - s->c0) * s->nq + k], r);
        out->pct[p] = v < a->min ? a->min : v > a->max ? a->max : v;
    }
}

static const char *accuracy_text =
    "percentile p: the middle of the histogram bin of the order statistic x_(ceil(p N)), "
    "within 0.05 % (2^-11) of it, N the samples that computed the quantity (a failed sample "
    "has none); probabilities with Wilson's 95 % interval, over the samples that computed "
    "the load, then over every sample with the failed ones counted as not exceeding and as "
    "exceeding (a bound)";

static void case_name(char *buf, size_t len, const mc_state *s, size_t c, units_system us)
{
    const mc_case *k = &s->cases[c];
    double fl = units_out_factor(us, CHUTE_DIM_LENGTH);
    const char *ul = units_out_symbol(us, CHUTE_DIM_LENGTH);
    char alt[96], v0[96];
    if (isnan(k->release_m))
        snprintf(alt, sizeof alt, "release altitude dispersed");
    else if (isnan(k->landing_m))
        snprintf(alt, sizeof alt, "release %.0f %s, landing zone dispersed (each sample's "
                                  "own, drawn)", k->release_m * fl, ul);
    else
        snprintf(alt, sizeof alt, "release %.0f %s, landing zone %.0f %s", k->release_m * fl, ul,
                 k->landing_m * fl, ul);
    int speed_dispersed = 0; /* NaN: dispersed, or the chain's own (a computed free fall) */
    for (size_t i = 0; i < s->nd && !speed_dispersed; i++)
        speed_dispersed = strncmp(s->disp[i], "conditions.speed ", 17) == 0 ||
                          strncmp(s->disp[i], "conditions.speed=", 17) == 0;
    if (isnan(k->v0_ms))
        snprintf(v0, sizeof v0, speed_dispersed ? "V_o dispersed"
                                                : "V_o the chain's own (no stage reads the file's)");
    else if (us == UNITS_SI)
        snprintf(v0, sizeof v0, "V_o %.4g m/s", k->v0_ms);
    else
        snprintf(v0, sizeof v0, "V_o %.4g kt", k->v0_ms * units_knots_per_ms());
    snprintf(buf, len, "%s, %s", alt, v0);
}

static void table_number(FILE *out, double v)
{
    if (isnan(v))
        fprintf(out, " %10s", "-");
    else
        fprintf(out, " %10.5g", v);
}

static void table_begin(FILE *out, const mc_state *s)
{
    text_fputs_clean(s->system_name, out);
    fputs(" (", out);
    text_fputs_clean(s->path, out);
    fprintf(out, ")\nMonte Carlo: %" PRIu64 " samples per case, seed %" PRIu64 "\n", s->samples,
            s->seed);
    for (size_t k = 0; k < s->nd; k++) {
        fputs("  ", out);
        text_fputs_clean(s->disp[k], out);
        fputc('\n', out);
    }
    if (s->nd == 0)
        fputs("  no [dispersion]: every sample is the nominal case\n", out);
    fprintf(out, "%s\n", accuracy_text);
}

static void table_group(FILE *out, const mc_state *s, units_system us)
{
    for (size_t c = s->c0; c < s->c1; c++) {
        char name[256];
        case_name(name, sizeof name, s, c, us);
        uint64_t failed = s->fail[c - s->c0].n;
        fprintf(out, "\nCase %zu: %s (%" PRIu64 " of %" PRIu64 " samples failed, %.4g %%)\n", c + 1,
                name, failed, s->samples, s->samples ? 100.0 * (double)failed / (double)s->samples : 0.0);
        if (s->fail[c - s->c0].n) {
            fprintf(out, "  first failure, sample %" PRIu64 ": ", s->fail[c - s->c0].first);
            text_fputs_clean(s->fail[c - s->c0].msg, out);
            fputc('\n', out);
        }
        fprintf(out, "%-20s %10s %10s %10s", "quantity", "mean", "sd", "min");
        for (int p = 0; p < N_PERCENTILES; p++)
            fprintf(out, " %10s", percentile_names[p]);
        fprintf(out, " %10s\n", "max");
        int few = 0;
        size_t short_q[4], n_short = 0;
        for (size_t k = 0; k < s->nq; k++) {
            const quantity *q = &s->q[k];
            stats st;
            stats_of(s, c, k, &st);
            double f = units_out_factor(us, q->dim);
            char label[64];
            const char *u = units_out_symbol(us, q->dim);
            snprintf(label, sizeof label, "%s%s%s%s", q->symbol, *u ? " " : "", u,
                     st.n < FEW_SAMPLES ? " *" : "");
            few |= st.n < FEW_SAMPLES;
            /* a quantity some computed samples have no value of (a method
             * outside its range): said, as the failures are */
            if (st.n + failed < s->samples && n_short < 4)
                short_q[n_short++] = k;
            fprintf(out, "%-20s", label);
            table_number(out, st.mean * f);
            table_number(out, st.sd * f);
            table_number(out, st.min * f);
            for (int p = 0; p < N_PERCENTILES; p++)
                table_number(out, st.pct[p] * f);
            table_number(out, st.max * f);
            fputc('\n', out);
        }
        if (few)
            fprintf(out, "*: over fewer than %d samples: its percentiles are little more than "
                         "single samples\n", FEW_SAMPLES);
        for (size_t j = 0; j < n_short; j++) {
            stats st;
            stats_of(s, c, short_q[j], &st);
            fprintf(out, "%s: over %" PRIu64 " of the %" PRIu64 " samples that computed: %" PRIu64
                         " have no value of it (a method outside its range: see the warnings)\n",
                    s->q[short_q[j]].symbol, st.n, s->samples - failed,
                    s->samples - failed - st.n);
        }
        for (size_t k = 0; k < s->ne; k++) {
            const event *e = &s->e[k];
            const counts *n = &s->cnt[(c - s->c0) * s->ne + k];
            double p, lo, hi;
            wilson(n->exceed, n->trials, &p, &lo, &hi);
            if (n->trials == 0) {
                fprintf(out, "P(%s > strength of the %s): no sample computed it\n",
                        s->q[e->q].symbol, e->member);
                continue;
            }
            fprintf(out, "P(%s > strength of the %s, nominal %.6g %s) = %.6g [%.6g, %.6g]",
                    s->q[e->q].symbol, e->member,
                    e->strength_n * units_out_factor(us, CHUTE_DIM_FORCE),
                    units_out_symbol(us, CHUTE_DIM_FORCE), p, lo, hi);
            if (!isnan(s->design_factor)) {
                wilson(n->negative, n->trials, &p, &lo, &hi);
                fprintf(out, "; P(MS < 0) = %.6g [%.6g, %.6g]", p, lo, hi);
            }
            fprintf(out, " over the %" PRIu64 " samples that computed it\n", n->trials);
            if (failed) {
                bound b = bound_with_failures(n->exceed, n->trials, failed);
                fprintf(out, "  with the %" PRIu64 " failed samples as not exceeding / as "
                             "exceeding: P(%s > strength) = %.6g to %.6g [%.6g, %.6g]",
                        failed, s->q[e->q].symbol, b.low, b.high, b.lo95, b.hi95);
                if (!isnan(s->design_factor)) {
                    b = bound_with_failures(n->negative, n->trials, failed);
                    fprintf(out, "; P(MS < 0) = %.6g to %.6g [%.6g, %.6g]", b.low, b.high,
                            b.lo95, b.hi95);
                }
                fputc('\n', out);
            }
        }
    }
}

/* The fraction of the case's samples that failed. */
static double failed_fraction(const mc_state *s, size_t c)
{
    return s->samples ? (double)s->fail[c - s->c0].n / (double)s->samples : NAN;
}

static void csv_num(FILE *out, double v)
{
    fputc(',', out);
    if (isfinite(v))
        fprintf(out, "%.10g", v);
}

static void csv_begin(FILE *out, units_system us)
{
    const char *l = report_suffix(us, CHUTE_DIM_LENGTH), *v = report_suffix(us, CHUTE_DIM_SPEED);
    fprintf(out, "system,case,release_altitude_%s,landing_altitude_%s,v0_%s,quantity,unit,"
                 "samples,failed,failed_fraction,under_100_samples,mean,sd,min",
            l, l, v);
    for (int p = 0; p < N_PERCENTILES; p++)
        fprintf(out, ",%s", percentile_names[p]);
    fprintf(out, ",max,member,strength_%s,p_exceed,p_exceed_lo95,p_exceed_hi95,"
                 "p_negative_margin,p_negative_margin_lo95,p_negative_margin_hi95,"
                 "p_exceed_failed_as_not,p_exceed_failed_as_exceeding,p_exceed_all_lo95,"
                 "p_exceed_all_hi95,p_negative_margin_failed_as_not,"
                 "p_negative_margin_failed_as_negative,p_negative_margin_all_lo95,"
                 "p_negative_margin_all_hi95\n",
            report_suffix(us, CHUTE_DIM_FORCE));
}

static void csv_group(FILE *out, const mc_state *s, units_system us)
{
    double fl = units_out_factor(us, CHUTE_DIM_LENGTH), fv = units_out_factor(us, CHUTE_DIM_SPEED);
    for (size_t c = s->c0; c < s->c1; c++) {
        const mc_case *k = &s->cases[c];
        for (size_t j = 0; j < s->nq + s->ne; j++) {
            report_csv_string(out, s->system_name);
            fprintf(out, ",%zu", c + 1);
            csv_num(out, k->release_m * fl);
            csv_num(out, k->landing_m * fl);
            csv_num(out, k->v0_ms * fv);
            const quantity *q = &s->q[j < s->nq ? j : (size_t)s->e[j - s->nq].q];
            fprintf(out, ",%s,%s", q->name, units_out_symbol(us, q->dim));
            if (j < s->nq) {
                stats st;
                stats_of(s, c, j, &st);
                double f = units_out_factor(us, q->dim);
                fprintf(out, ",%" PRIu64 ",%" PRIu64, st.n, s->fail[c - s->c0].n);
                csv_num(out, failed_fraction(s, c));
                fputs(st.n < FEW_SAMPLES ? ",yes" : ",no", out);
                csv_num(out, st.mean * f);
                csv_num(out, st.sd * f);
                csv_num(out, st.min * f);
                for (int p = 0; p < N_PERCENTILES; p++)
                    csv_num(out, st.pct[p] * f);
                csv_num(out, st.max * f);
                fputs(",,,,,,,,,,,,,,,,\n", out);
            } else {
                const event *e = &s->e[j - s->nq];
                const counts *n = &s->cnt[(c - s->c0) * s->ne + (j - s->nq)];
                fprintf(out, ",%" PRIu64 ",%" PRIu64, n->trials, s->fail[c - s->c0].n);
                csv_num(out, failed_fraction(s, c));
                fputs(",,,,,,,,,,,,", out); /* under_100_samples, mean ... max: none */
                fputc(',', out);
                report_csv_string(out, e->member);
                csv_num(out, e->strength_n * units_out_factor(us, CHUTE_DIM_FORCE));
                double p, lo, hi;
                wilson(n->exceed, n->trials, &p, &lo, &hi);
                csv_num(out, p);
                csv_num(out, lo);
                csv_num(out, hi);
                if (isnan(s->design_factor))
                    fputs(",,,", out);
                else {
                    wilson(n->negative, n->trials, &p, &lo, &hi);
                    csv_num(out, p);
                    csv_num(out, lo);
                    csv_num(out, hi);
                }
                bound b = bound_with_failures(n->exceed, n->trials, s->fail[c - s->c0].n);
                csv_num(out, b.low);
                csv_num(out, b.high);
                csv_num(out, b.lo95);
                csv_num(out, b.hi95);
                if (isnan(s->design_factor))
                    fputs(",,,,", out);
                else {
                    b = bound_with_failures(n->negative, n->trials, s->fail[c - s->c0].n);
                    csv_num(out, b.low);
                    csv_num(out, b.high);
                    csv_num(out, b.lo95);
                    csv_num(out, b.hi95);
                }
                fputc('\n', out);
            }
        }
    }
}

#define JSON_FLAGS (JSON_ENCODE_ANY | JSON_REAL_PRECISION(10) | JSON_INDENT(2))

static json_t *jnum(double v)
{
    return isfinite(v) ? json_real(v) : json_null();
}

static json_t *jtext(const char *s)
{
    json_t *j = json_string(s);
    if (!j) {
        char *copy = strdup(s);
        if (copy)
            text_sanitize(copy, 0);
        j = json_string(copy ? copy : "?");
        free(copy);
    }
    return j;
}

static json_t *jprob(uint64_t k, uint64_t n)
{
    double p, lo, hi;
    wilson(k, n, &p, &lo, &hi);
    return json_pack("{s:o, s:o, s:o}", "p", jnum(p), "lo95", jnum(lo), "hi95", jnum(hi));
}

/* Over every sample, the failed ones counted as not and as exceeding. */
static json_t *jbound(uint64_t k, uint64_t trials, uint64_t failed)
{
    bound b = bound_with_failures(k, trials, failed);
    return json_pack("{s:o, s:o, s:o, s:o}", "failed_as_not", jnum(b.low), "failed_as_exceeding",
                     jnum(b.high), "lo95", jnum(b.lo95), "hi95", jnum(b.hi95));
}

static int json_begin(FILE *out, const mc_state *s, units_system us)
{
    json_t *doc = json_object();
    json_object_set_new(doc, "format", json_string("chuteperf-montecarlo"));
    json_object_set_new(doc, "units", json_string(us == UNITS_SI ? "si" : "imperial"));
    json_object_set_new(doc, "system", jtext(s->system_name));
    json_object_set_new(doc, "file", jtext(s->path));
    json_object_set_new(doc, "seed", json_integer((json_int_t)s->seed));
    json_object_set_new(doc, "samples", json_integer((json_int_t)s->samples));
    json_object_set_new(doc, "accuracy", json_string(accuracy_text));
    json_t *disp = json_array();
    for (size_t k = 0; k < s->nd; k++)
        json_array_append_new(disp, jtext(s->disp[k]));
    json_object_set_new(doc, "dispersion", disp);
    /* the document up to its cases, which follow one group at a time, as
     * json_dumpf would have written them inside it */
    char *text = json_dumps(doc, JSON_FLAGS);
    json_decref(doc);
    if (!text)
        return -1;
    size_t n = strlen(text);
    if (n < 2 || strcmp(text + n - 2, "\n}") != 0) {
        free(text);
        return -1;
    }
    fwrite(text, 1, n - 2, out);
    fputs(",\n  \"cases\": [", out);
    free(text);
    return 0;
}

static int json_group(FILE *out, const mc_state *s, units_system us, int *first)
{
    double fl = units_out_factor(us, CHUTE_DIM_LENGTH), fv = units_out_factor(us, CHUTE_DIM_SPEED);
    const char *ul = units_out_symbol(us, CHUTE_DIM_LENGTH), *uv = units_out_symbol(us, CHUTE_DIM_SPEED);
    for (size_t c = s->c0; c < s->c1; c++) {
        const mc_case *k = &s->cases[c];
        json_t *jc = json_object();
        json_object_set_new(jc, "release_altitude",
                            json_pack("{s:o, s:s}", "value", jnum(k->release_m * fl), "unit", ul));
        json_object_set_new(jc, "landing_altitude",
                            json_pack("{s:o, s:s}", "value", jnum(k->landing_m * fl), "unit", ul));
        json_object_set_new(jc, "v0", json_pack("{s:o, s:s}", "value", jnum(k->v0_ms * fv), "unit", uv));
        json_object_set_new(jc, "failed", json_integer((json_int_t)s->fail[c - s->c0].n));
        json_object_set_new(jc, "failed_fraction", jnum(failed_fraction(s, c)));
        json_object_set_new(jc, "first_failure",
                            s->fail[c - s->c0].n ? json_pack("{s:I, s:o}", "sample",
                                                     (json_int_t)s->fail[c - s->c0].first, "error",
                                                     jtext(s->fail[c - s->c0].msg))
                                         : json_null());
        json_t *qs = json_object();
        for (size_t j = 0; j < s->nq; j++) {
            const quantity *q = &s->q[j];
            stats st;
            stats_of(s, c, j, &st);
            double f = units_out_factor(us, q->dim);
            json_t *pct = json_object();
            for (int p = 0; p < N_PERCENTILES; p++)
                json_object_set_new(pct, percentile_names[p] + 1, jnum(st.pct[p] * f));
            json_object_set_new(
                qs, q->name,
                json_pack("{s:s, s:I, s:b, s:o, s:o, s:o, s:o, s:o}", "unit",
                          units_out_symbol(us, q->dim), "samples", (json_int_t)st.n,
                          "under_100_samples", st.n < FEW_SAMPLES, "mean",
                          jnum(st.mean * f), "sd", jnum(st.sd * f), "min", jnum(st.min * f),
                          "max", jnum(st.max * f), "percentiles", pct));
        }
        json_object_set_new(jc, "quantities", qs);
        json_t *ms = json_array();
        for (size_t j = 0; j < s->ne; j++) {
            const event *e = &s->e[j];
            const counts *n = &s->cnt[(c - s->c0) * s->ne + j];
            uint64_t failed = s->fail[c - s->c0].n;
            json_array_append_new(
                ms, json_pack("{s:s, s:o, s:o, s:I, s:o, s:o, s:o, s:o}", "load", s->q[e->q].name,
                              "member", jtext(e->member), "strength",
                              json_pack("{s:o, s:s}", "value",
                                        jnum(e->strength_n * units_out_factor(us, CHUTE_DIM_FORCE)),
                                        "unit", units_out_symbol(us, CHUTE_DIM_FORCE)),
                              "samples", (json_int_t)n->trials, "p_exceed",
                              jprob(n->exceed, n->trials), "p_negative_margin",
                              isnan(s->design_factor) ? json_null()
                                                      : jprob(n->negative, n->trials),
                              "p_exceed_all_samples", jbound(n->exceed, n->trials, failed),
                              "p_negative_margin_all_samples",
                              isnan(s->design_factor) ? json_null()
                                                      : jbound(n->negative, n->trials, failed)));
        }
        json_object_set_new(jc, "members", ms);
        /* the case as an element of "cases", two levels in */
        char *text = json_dumps(jc, JSON_FLAGS);
        json_decref(jc);
        if (!text)
            return -1;
        fputs(*first ? "\n    " : ",\n    ", out);
        *first = 0;
        for (const char *p = text; *p; p++) {
            fputc(*p, out);
            if (*p == '\n')
                fputs("    ", out);
        }
        free(text);
    }
    return 0;
}

static void json_end(FILE *out, int first)
{
    fputs(first ? "]\n}\n" : "\n  ]\n}\n", out);
}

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
static int out_group(mc_output *out, mc_state *s)
{
    if (!out->begun) {
        out->begun = 1;
        if (out->state)
            state_header(out, s);
        else if (out->fmt == REPORT_CSV)
            csv_begin(out->f, out->us);
        else if (out->fmt == REPORT_JSON) {
            if (json_begin(out->f, s, out->us) != 0)
                return -1;
        } else
            table_begin(out->f, s);
    }
    int rc = 0;
    if (out->state) {
        rc = state_group(out, s);
    } else if (out->fmt == REPORT_CSV) {
        csv_group(out->f, s, out->us);
    } else if (out->fmt == REPORT_JSON) {
        int first = out->cases == 0;
        rc = json_group(out->f, s, out->us, &first);
    } else {
        table_group(out->f, s, out->us);
    }
    out->cases += s->c1 - s->c0;
    return rc == 0 && !ferror(out->f) ? 0 : -1;
}

/* The end of the output: the state's checksum line, the JSON's close. */
static int out_end(mc_output *out, mc_state *s)
{
    if (!out->begun) { /* no case at all */
        s->c0 = s->c1 = 0;
        if (out_group(out, s) != 0)
            return -1;
    }
    if (out->state)
        fprintf(out->f, "end %016" PRIx64 "\n", out->sum);
    else if (out->fmt == REPORT_JSON)
        json_end(out->f, out->cases == 0);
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
    int block = 0, pairs = 0, have_counts = 0, have_hash = 0, have_seed = 0, have_samples = 0;
    size_t ic = 0, iq = 0, ie = 0, idp = 0;
    while ((line = state_line(sf)) != NULL) {
        if (!strncmp(line, "group ", 6) || !strncmp(line, "end ", 4)) {
            sf->pending = 1;
            break;
        }
        int ok = 1, shared_line = 1;
        const char *p;
        if (!strncmp(line, "program ", 8)) {
            ok = !s->program && (s->program = get_text(line + 8)) != NULL;
        } else if (!strncmp(line, "system ", 7)) {
            char *end;
            s->hash = strtoull(line + 7, &end, 16);
            ok = !have_hash && strlen(line + 7) == 16 && !*end && line[7] != '-' && line[7] != '+';
            have_hash = 1;
        } else if (!strncmp(line, "seed", 4)) {
            p = line + 4;
            ok = !have_seed && field_u64(&p, &s->seed) == 0 && field_end(p) == 0;
            have_seed = 1;
        } else if (!strncmp(line, "samples", 7)) {
            p = line + 7;
            ok = !have_samples && field_u64(&p, &s->samples) == 0 && field_end(p) == 0 &&
                 s->samples >= 1 && s->samples <= MC_MAX_SAMPLES;
            have_samples = 1;
        } else if (!strncmp(line, "block", 5) && line[5] == ' ') {
            p = line + 5;
            ok = field_int(&p, MC_BLOCK, MC_BLOCK, &block) == 0 && field_end(p) == 0;
        } else if (!strncmp(line, "group_pairs", 11)) {
            p = line + 11;
            ok = field_int(&p, MC_GROUP_PAIRS, MC_GROUP_PAIRS, &pairs) == 0 && field_end(p) == 0;
        } else if (!strncmp(line, "shard ", 6)) {
            p = line + 5;
            shared_line = 0;
            ok = field_int(&p, 1, 1000000, &s->shard_k) == 0 &&
                 field_int(&p, 1, 1000000, &s->shard_n) == 0 && field_end(p) == 0 &&
                 s->shard_k <= s->shard_n;
        } else if (!strncmp(line, "blocks", 6)) {
            p = line + 6;
            shared_line = 0;
            ok = field_u64(&p, &s->b0) == 0 && field_u64(&p, &s->b1) == 0 && field_end(p) == 0;
        } else if (!strncmp(line, "name ", 5)) {
            ok = !s->system_name && (s->system_name = get_text(line + 5)) != NULL;
        } else if (!strncmp(line, "path ", 5)) {
            shared_line = 0; /* the name a shard's node gave the file */
            ok = !s->path && (s->path = get_text(line + 5)) != NULL;
        } else if (!strncmp(line, "design_factor", 13)) {
            p = line + 13;
            ok = field_double(&p, &s->design_factor) == 0 && field_end(p) == 0 &&
                 (isnan(s->design_factor) ||
                  (s->design_factor >= 1.0 && s->design_factor <= 20.0)); /* [strength]'s range */
        } else if (!strncmp(line, "counts", 6)) {
            p = line + 6;
            ok = !have_counts && field_size(&p, &s->nc) == 0 && field_size(&p, &s->nq) == 0 &&
                 field_size(&p, &s->ne) == 0 && field_size(&p, &s->nd) == 0 &&
                 field_end(p) == 0;
            /* each case, quantity, member load and dispersion has a line of
             * at least 11, 12, 20 and 12 bytes: no more of them than the
             * file can hold */
            if (ok && (s->nc > sf->size / 11 || s->nq > sf->size / 12 || s->ne > sf->size / 20 ||
                       s->nd > sf->size / 12 || s->nq > 1000 || s->ne > 1000 ||
                       (s->nc && (s->nq == 0))))
                return bad_state(err, errlen, sf, "it declares %zu cases, %zu quantities, %zu "
                                                  "loads and %zu dispersions, more than a file "
                                                  "of %" PRIu64 " bytes holds",
                                 s->nc, s->nq, s->ne, s->nd, sf->size);
            if (ok) {
                have_counts = 1;
                s->cases = calloc(s->nc ? s->nc : 1, sizeof *s->cases);
                s->q = calloc(s->nq ? s->nq : 1, sizeof *s->q);
                s->e = calloc(s->ne ? s->ne : 1, sizeof *s->e);
                s->disp = calloc(s->nd ? s->nd : 1, sizeof *s->disp);
                if (!s->cases || !s->q || !s->e || !s->disp)
                    return -1;
            }
        } else if (!have_counts) {
            ok = 0;
        } else if (!strncmp(line, "dispersion ", 11)) {
            ok = idp < s->nd && (s->disp[idp] = get_text(line + 11)) != NULL;
            idp++;
        } else if (!strncmp(line, "case", 4)) {
            double v[3];
            p = line + 4;
            ok = ic < s->nc && field_double(&p, &v[0]) == 0 && field_double(&p, &v[1]) == 0 &&
                 field_double(&p, &v[2]) == 0 && field_end(p) == 0 &&
                 case_value_ok(v[0], CONFIG_LOWEST_LAND_M, 50000.0) &&
                 case_value_ok(v[1], CONFIG_LOWEST_LAND_M, 50000.0) &&
                 case_value_ok(v[2], 0.0, 2000.0) && (isnan(v[0]) ? isnan(v[1]) : 1) &&
                 (isnan(v[1]) || v[1] < v[0]);
            if (ok)
                s->cases[ic] = (mc_case){v[0], v[1], v[2]};
            ic++;
        } else if (!strncmp(line, "quantity ", 9)) {
            int dim = -1, n = 0;
            ok = iq < s->nq && sscanf(line + 9, "%71s %23s %n", s->q[iq].name, s->q[iq].symbol,
                                      &n) == 2 && n > 0;
            if (ok) {
                p = line + 9 + n - 1;
                ok = field_int(&p, 0, CHUTE_DIM_COUNT_ - 1, &dim) == 0 && field_end(p) == 0;
                s->q[iq].dim = (chute_dimension)dim;
            }
            iq++;
        } else if (!strncmp(line, "event", 5)) {
            int q = -1, kind = -1, n = 0;
            p = line + 5;
            ok = ie < s->ne && field_int(&p, 0, (int)(s->nq ? s->nq - 1 : 0), &q) == 0 &&
                 s->nq > 0 && field_int(&p, 0, EV_DECLARED, &kind) == 0 &&
                 field_double(&p, &s->e[ie].strength_n) == 0 &&
                 isfinite(s->e[ie].strength_n) && s->e[ie].strength_n > 0.0 &&
                 sscanf(p, " member %n", &n) == 0 && n > 0 &&
                 s->q[q].dim == CHUTE_DIM_FORCE;
            if (ok) {
                s->e[ie].q = q;
                s->e[ie].kind = kind;
                char *m = get_text(p + n);
                if (!m)
                    return -1;
                ok = *m != '\0';
                snprintf(s->e[ie].member, sizeof s->e[ie].member, "%s", m);
                free(m);
            }
            ie++;
        } else {
            ok = 0;
        }
        if (!ok)
            return bad_state(err, errlen, sf, "at '%.60s'", line);
        if (shared_line && keep_head_line(sf, line) != 0)
            return -1;
    }
    if (!line)
        return bad_state(err, errlen, sf, "cut short in its header");
    if (!s->program || !have_hash || !have_seed || !have_samples || !block || !pairs ||
        !s->shard_n || !s->system_name || !s->path || !have_counts || ic != s->nc ||
        iq != s->nq || ie != s->ne || idp != s->nd)
        return bad_state(err, errlen, sf, "its header is incomplete");
    uint64_t n_blocks = (s->samples + MC_BLOCK - 1) / MC_BLOCK;
    if (s->b0 != n_blocks * (uint64_t)(s->shard_k - 1) / (uint64_t)s->shard_n ||
        s->b1 != n_blocks * (uint64_t)s->shard_k / (uint64_t)s->shard_n)
        return bad_state(err, errlen, sf, "blocks %" PRIu64 " to %" PRIu64 " are not shard %d "
                                          "of %d's", s->b0, s->b1, s->shard_k, s->shard_n);
    return 0;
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
            field_u64(&p, &f.first) != 0 || sscanf(p, " msg %n", &n) != 0 || n == 0 ||
            f.n > s->samples || (f.n && f.first >= s->samples))
            return bad_state(err, errlen, sf, "case %zu's failures", r->c0 + c + 1);
        char *m = get_text(p + n);
        if (!m)
            return -1;
        snprintf(f.msg, sizeof f.msg, "%s", m);
        free(m);
        fail_merge(&r->fail[c], &f);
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
        if (hist_add(&r->h[j], (uint32_t)ord, n) != 0)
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
                acc_merge(&r->total[j], &a);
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
    mc_free(sf->s);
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
        group_begin(r, c0);
        int rc = merge_group(order, shards, r, err, errlen);
        if (rc)
            return rc;
        for (size_t c = 0; c < r->c1 - r->c0; c++)
            r->any_failed |= r->fail[c].n > 0;
        if (out && out_group(out, r) != 0)
            return 3;
    }
    for (size_t i = 0; i < n; i++) {
        char *line = state_line(&sf[i]);
        if (!line || strncmp(line, "end ", 4) != 0)
            return bad_state(err, errlen, &sf[i], "text after its last group");
    }
    if (out && out_end(out, r) != 0)
        return 3;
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
    if (rc)
        goto done;
    int shards = sf[0].s->shard_n;
    if ((size_t)shards != n) {
        for (int k = 1; k <= shards; k++) {
            int found = 0;
            for (size_t i = 0; i < n; i++)
                found |= sf[i].s->shard_k == k;
            if (!found) {
                snprintf(err, errlen, "shard %d of %d is missing", k, shards);
                rc = 2;
                goto done;
            }
        }
    }
    for (size_t i = 0; i < n; i++)
        order[sf[i].s->shard_k - 1] = &sf[i];
    /* The run: shard 1's header, its groups the shards' added, blocks in
     * order; read through once to check it all, then again to write it,
     * so that no output is begun for states that fail part way. */
    r = calloc(1, sizeof *r);
    if (!r) {
        rc = -1;
        goto done;
    }
    {
        const mc_state *h = order[0]->s;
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
            !r->disp || state_alloc(r) != 0) {
            rc = -1;
            goto done;
        }
        memcpy(r->q, h->q, r->nq * sizeof *r->q);
        memcpy(r->e, h->e, r->ne * sizeof *r->e);
        memcpy(r->cases, h->cases, r->nc * sizeof *r->cases);
        for (size_t k = 0; k < r->nd; k++)
            if (!(r->disp[k] = strdup(h->disp[k]))) {
                r->nd = k;
                rc = -1;
                goto done;
            }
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
    mc_free(r);
    return rc;
}
