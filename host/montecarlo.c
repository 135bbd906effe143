#include "montecarlo.h"

#include "chain.h"
#include "margin.h"
#include "text.h"

#include <errno.h>
#include <inttypes.h>
#include <jansson.h>
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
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
    uint64_t **mid[H_TOP]; /* mid[t][m] is a page of H_PAGE counts, or NULL */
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
    if (!h->mid[t] && !(h->mid[t] = calloc(H_MID, sizeof *h->mid[t])))
        return -1;
    if (!h->mid[t][m] && !(h->mid[t][m] = calloc(H_PAGE, sizeof *h->mid[t][m])))
        return -1;
    h->mid[t][m][p] += count;
    return 0;
}

static void hist_free(hist *h)
{
    for (int t = 0; t < H_TOP; t++) {
        if (!h->mid[t])
            continue;
        for (int m = 0; m < H_MID; m++)
            free(h->mid[t][m]);
        free(h->mid[t]);
        h->mid[t] = NULL;
    }
}

/* Add b into a. */
static int hist_merge(hist *a, const hist *b)
{
    for (uint32_t t = 0; t < H_TOP; t++)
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
    for (uint32_t t = 0; t < H_TOP; t++)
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

struct mc_state {
    char *system_name, *path;
    uint64_t hash, seed, samples;
    int shard_k, shard_n;
    uint64_t b0, b1; /* the blocks computed: [b0, b1) */
    size_t nq, ne, nc, nd;
    quantity *q;
    event *e;
    mc_case *cases;
    char **disp; /* "load.weight = normal(250 lb, 15 lb)" */
    double design_factor;
    acc *total;     /* nc x nq: the blocks combined in order */
    hist *h;        /* nc x nq */
    counts *cnt;    /* nc x ne */
    failinfo *fail; /* nc */
    FILE *blocks;   /* a shard's block partials, in order (a temporary file) */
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


void mc_free(mc_state *s)
{
    if (!s)
        return;
    for (size_t i = 0; s->h && i < s->nc * s->nq; i++)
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
    free(s);
}

/* Room for the accumulators once nq, ne and nc are known. */
static int state_alloc(mc_state *s)
{
    size_t ncq = s->nc * s->nq > 0 ? s->nc * s->nq : 1;
    size_t nce = s->nc * s->ne > 0 ? s->nc * s->ne : 1;
    s->total = calloc(ncq, sizeof *s->total);
    s->h = calloc(ncq, sizeof *s->h);
    s->cnt = calloc(nce, sizeof *s->cnt);
    s->fail = calloc(s->nc ? s->nc : 1, sizeof *s->fail);
    return s->total && s->h && s->cnt && s->fail ? 0 : -1;
}

int mc_failed(const mc_state *s)
{
    for (size_t c = 0; c < s->nc; c++)
        if (s->fail[c].n)
            return 1;
    return 0;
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

/* One block's partial: per (case, quantity) shifted sums, then its acc. */
typedef struct block_part {
    int ready;
    uint64_t index;
    acc *a;         /* nc x nq */
    failinfo *fail; /* nc */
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
    /* Each thread makes its own system and chain (setup_worker), in turn,
     * then waits for go: its allocations come from its own arena, so no
     * cache line holds what two threads write for every sample. */
    mc_loader load;
    void *load_ctx;
    const config_system *cs; /* the run's system, for the quantities */
    int setup_status;        /* an exit status a setup chose (2), or 0 */
    int go;
    const struct worker *first; /* the worker that describes the quantities */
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
    double *shift, *s1, *s2; /* nc x nq */
    acc *a;
    failinfo *fail;
    hist *h;    /* nc x nq: this thread's counts, added up at the end */
    counts *cnt; /* nc x ne */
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

/* One sample: its draws into the thread's system, each case through the
 * chain.  Returns 0, or -1 for a draw outside its range (recorded). */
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
    for (size_t c = 0; c < s->nc; c++) {
        double alt = isnan(s->cases[c].release_m) ? alt_d : s->cases[c].release_m;
        double v0 = isnan(s->cases[c].v0_ms) ? v_d : s->cases[c].v0_ms;
        double hag = w->cs->height_above_ground_m;
        int ok = !bad;
        char why[1200];
        if (bad)
            snprintf(why, sizeof why, "%s", msg);
        else if (config_check_landing(alt, hag, why, sizeof why) != 0)
            ok = 0;
        else if (chain_run(w->ch, alt, alt - hag, v0, &w->st, why, sizeof why) != CHUTE_OK)
            ok = 0;
        if (!ok)
            record_failure(w, c, i, why);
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
            size_t j = c * s->nq + k;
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
            counts *n = &w->cnt[c * s->ne + k];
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
    size_t ncq = s->nc * s->nq;
    for (;;) {
        block_part *b = &sh->slots[sh->merged % sh->window];
        if (!b->ready || b->index != sh->merged)
            break;
        if (s->blocks) {
            fprintf(s->blocks, "B %" PRIu64 "\n", b->index);
            for (size_t j = 0; j < ncq; j++)
                fprintf(s->blocks, "%" PRIu64 " %a %a %a %a\n", b->a[j].n, b->a[j].mean,
                        b->a[j].m2, b->a[j].min, b->a[j].max);
        }
        for (size_t j = 0; j < ncq; j++)
            acc_merge(&s->total[j], &b->a[j]);
        for (size_t c = 0; c < s->nc; c++)
            fail_merge(&s->fail[c], &b->fail[c]);
        if (sh->o->raw && b->raw_len && fwrite(b->raw, 1, b->raw_len, sh->o->raw) != b->raw_len)
            sh->io_error = 1;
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
    size_t ncq = s->nc * s->nq > 0 ? s->nc * s->nq : 1;
    x->updatable = chain_updatable(x->ch);
    chain_keep_events(x->ch, 0);
    x->fields = calloc(d->n ? d->n : 1, sizeof *x->fields);
    x->vals = calloc(d->n ? d->n : 1, sizeof *x->vals);
    x->shift = calloc(ncq, sizeof *x->shift);
    x->s1 = calloc(ncq, sizeof *x->s1);
    x->s2 = calloc(ncq, sizeof *x->s2);
    x->a = calloc(ncq, sizeof *x->a);
    x->fail = calloc(s->nc ? s->nc : 1, sizeof *x->fail);
    x->h = calloc(ncq, sizeof *x->h);
    x->cnt = calloc(s->nc * s->ne > 0 ? s->nc * s->ne : 1, sizeof *x->cnt);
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

static void *work(void *arg)
{
    worker *w = arg;
    shared *sh = w->sh;
    int ok = setup_worker(w, w == sh->first) == 0;
    pthread_mutex_lock(&sh->mu);
    w->ready = ok ? 1 : -1;
    pthread_cond_broadcast(&sh->cv);
    while (ok && !sh->go && !atomic_load(&sh->stop))
        pthread_cond_wait(&sh->cv, &sh->mu);
    pthread_mutex_unlock(&sh->mu);
    if (!ok || atomic_load(&sh->stop))
        return NULL;
    mc_state *s = sh->s;
    size_t ncq = s->nc * s->nq;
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
        memset(w->a, 0, ncq * sizeof *w->a);
        memset(w->fail, 0, s->nc * sizeof *w->fail);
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
        for (size_t j = 0; j < ncq; j++) {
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
            memcpy(p->a, w->a, ncq * sizeof *p->a);
            memcpy(p->fail, w->fail, s->nc * sizeof *p->fail);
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

static void fill_cases(mc_state *s, const config_system *cs, const dispersion *d)
{
    size_t na = d->release_altitude ? 1 : cs->n_altitudes, nv = d->speed ? 1 : cs->n_speeds;
    int paired = cs->paired && !d->release_altitude && !d->speed;
    s->nc = paired ? na : na * nv;
    for (size_t c = 0; s->cases && c < s->nc; c++) {
        size_t a = paired ? c : c / nv, v = paired ? c : c % nv;
        mc_case *k = &s->cases[c];
        k->release_m = d->release_altitude ? NAN : cs->release_altitudes_m[a];
        k->landing_m = d->release_altitude ? NAN : k->release_m - cs->height_above_ground_m;
        k->v0_ms = d->speed ? NAN : cs->speeds_ms[v];
    }
}

static void free_worker(worker *w)
{
    mc_state *s = w->sh ? w->sh->s : NULL;
    for (size_t j = 0; s && w->h && j < s->nc * s->nq; j++)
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

mc_state *mc_run(const mc_run_options *o, config_system *cs, const dispersion *d,
                 mc_loader load, void *load_ctx, int *status)
{
    *status = 0;
    mc_state *s = calloc(1, sizeof *s);
    if (!s)
        return NULL;
    s->system_name = strdup(cs->name);
    s->path = strdup(cs->path);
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
    if (!s->system_name || !s->path || !s->cases || !s->disp)
        goto oom;
    fill_cases(s, cs, d);
    for (size_t k = 0; k < d->n; k++) {
        char line[400];
        snprintf(line, sizeof line, "%s = %s", d->items[k].name, d->items[k].text);
        if (!(s->disp[k] = strdup(line)))
            goto oom;
        s->nd++;
    }
    int threads = o->threads < 1 ? 1 : o->threads;
    worker *w = calloc((size_t)threads, sizeof *w);
    shared sh = {.o = o, .d = d, .s = s, .bad_sample = UINT64_MAX};
    if (!w)
        goto oom;
    pthread_mutex_init(&sh.mu, NULL);
    pthread_cond_init(&sh.cv, NULL);
    int failed_setup = 0;
    sh.load = load;
    sh.load_ctx = load_ctx;
    sh.cs = cs;
    sh.first = w;
    /* Each thread's system and chain, made by the thread, one after the
     * other (their messages in order); the threads wait for go. */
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
        *status = sh.setup_status;
    if (!failed_setup && o->shard_n && !(s->blocks = tmpfile()))
        failed_setup = 1;
    sh.window = 4 * (uint64_t)threads + 4;
    sh.slots = failed_setup ? NULL : calloc(sh.window, sizeof *sh.slots);
    for (uint64_t k = 0; sh.slots && k < sh.window; k++) {
        sh.slots[k].a = calloc(s->nc * s->nq > 0 ? s->nc * s->nq : 1, sizeof *sh.slots[k].a);
        sh.slots[k].fail = calloc(s->nc ? s->nc : 1, sizeof *sh.slots[k].fail);
        if (!sh.slots[k].a || !sh.slots[k].fail)
            failed_setup = 1;
    }
    if (!failed_setup && !sh.slots)
        failed_setup = 1;
    if (!failed_setup && o->raw) {
        fputs("sample,case", o->raw);
        for (size_t k = 0; k < d->n; k++) {
            const dispersion_item *it = &d->items[k];
            const char *suffix = it->temperature ? units_out_temp_suffix(o->us)
                                                 : report_suffix(o->us, it->dim);
            fputc(',', o->raw);
            report_csv_string(o->raw, it->name);
            fprintf(o->raw, "%s%s", *suffix ? "_" : "", suffix);
        }
        for (size_t k = 0; k < s->nq; k++) {
            const char *suffix = report_suffix(o->us, s->q[k].dim);
            fprintf(o->raw, ",%s%s%s", s->q[k].name, *suffix ? "_" : "", suffix);
        }
        fputs(",error\n", o->raw);
    }
    if (!failed_setup) {
        sh.next_block = sh.merged = s->b0;
        sh.end_block = s->b1;
        struct timespec ts;
        clock_gettime(CLOCK_MONOTONIC, &ts);
        double t0 = (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
        pthread_mutex_lock(&sh.mu);
        sh.go = 1;
        pthread_cond_broadcast(&sh.cv);
        pthread_mutex_unlock(&sh.mu);
        uint64_t total = (s->b1 - s->b0) * MC_BLOCK;
        if (total > o->samples - s->b0 * MC_BLOCK)
            total = o->samples - s->b0 * MC_BLOCK;
        int shown = 0;
        /* The progress bar, from a second on, every fifth of a second. */
        for (int tick = 0; o->progress; tick++) {
            pthread_mutex_lock(&sh.mu);
            int finished = sh.merged >= sh.end_block || sh.stop;
            pthread_mutex_unlock(&sh.mu);
            if (finished)
                break;
            struct timespec nap = {0, 200000000L};
            nanosleep(&nap, NULL);
            if (tick >= 4) {
                progress(&sh, total, t0, 0);
                shown = 1;
            }
        }
        for (int t = 0; t < started; t++)
            pthread_join(w[t].thread, NULL);
        if (shown)
            progress(&sh, total, t0, 1);
        for (int t = 0; t < started; t++) {
            for (size_t j = 0; j < s->nc * s->nq; j++)
                if (hist_merge(&s->h[j], &w[t].h[j]) != 0)
                    sh.oom = 1;
            for (size_t j = 0; j < s->nc * s->ne; j++) {
                s->cnt[j].trials += w[t].cnt[j].trials;
                s->cnt[j].exceed += w[t].cnt[j].exceed;
                s->cnt[j].negative += w[t].cnt[j].negative;
            }
        }
    } else {
        /* the threads made wait for go are stopped */
        pthread_mutex_lock(&sh.mu);
        atomic_store(&sh.stop, 1);
        pthread_cond_broadcast(&sh.cv);
        pthread_mutex_unlock(&sh.mu);
        for (int t = 0; t < started; t++)
            pthread_join(w[t].thread, NULL);
    }
    if (sh.bad_sample != UINT64_MAX) {
        const dispersion_item *it = &d->items[sh.bad_item];
        const char *sym = it->temperature            ? "K"
                          : it->dim == CHUTE_DIM_NONE ? ""
                                                      : units_si_symbol(it->dim);
        char unit[24];
        snprintf(unit, sizeof unit, "%s%s", *sym ? " " : "", sym);
        char where[4400];
        config_where(cs, it->line, where, sizeof where);
        fprintf(stderr, "%s: [dispersion] '%s' = %s: sample %" PRIu64 " (seed %" PRIu64
                        ") drew %.10g%s, outside the parameter's range %g to %g%s (give a "
                        "truncnormal, or a narrower distribution)\n",
                where, it->name, it->text, sh.bad_sample, o->seed, sh.bad_value, unit, it->lo,
                it->hi, unit);
        *status = 2;
    }
    if (sh.oom)
        failed_setup = 1;
    if (sh.io_error || (o->raw && (fflush(o->raw) != 0 || ferror(o->raw)))) {
        fprintf(stderr, "chuteperf: montecarlo: the --raw file could not be written (%s); "
                        "nothing is written\n", errno ? strerror(errno) : "write error");
        *status = *status ? *status : 3;
    }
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
    if (failed_setup && *status == 0)
        goto oom;
    if (*status == 0 && mc_failed(s))
        *status = 1;
    return s;
oom:
    mc_free(s);
    return NULL;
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
}

typedef struct stats {
    uint64_t n;
    double mean, sd, min, max, pct[N_PERCENTILES];
} stats;

static void stats_of(const mc_state *s, size_t c, size_t k, stats *out)
{
    const acc *a = &s->total[c * s->nq + k];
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
        double v = hist_rank(&s->h[c * s->nq + k], r);
        out->pct[p] = v < a->min ? a->min : v > a->max ? a->max : v;
    }
}

static const char *accuracy_text =
    "percentile p: the middle of the histogram bin of the order statistic x_(ceil(p N)), "
    "within 0.05 % (2^-11) of it; probabilities with Wilson's 95 % interval";

static void case_name(char *buf, size_t len, const mc_state *s, size_t c, units_system us)
{
    const mc_case *k = &s->cases[c];
    double fl = units_out_factor(us, CHUTE_DIM_LENGTH);
    const char *ul = units_out_symbol(us, CHUTE_DIM_LENGTH);
    char alt[96], v0[96];
    if (isnan(k->release_m))
        snprintf(alt, sizeof alt, "release altitude dispersed");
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

static void report_table(FILE *out, const mc_state *s, units_system us)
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
    for (size_t c = 0; c < s->nc; c++) {
        char name[256];
        case_name(name, sizeof name, s, c, us);
        fprintf(out, "\nCase %zu: %s (%" PRIu64 " failed)\n", c + 1, name, s->fail[c].n);
        if (s->fail[c].n) {
            fprintf(out, "  first failure, sample %" PRIu64 ": ", s->fail[c].first);
            text_fputs_clean(s->fail[c].msg, out);
            fputc('\n', out);
        }
        fprintf(out, "%-20s %10s %10s %10s", "quantity", "mean", "sd", "min");
        for (int p = 0; p < N_PERCENTILES; p++)
            fprintf(out, " %10s", percentile_names[p]);
        fprintf(out, " %10s\n", "max");
        for (size_t k = 0; k < s->nq; k++) {
            const quantity *q = &s->q[k];
            stats st;
            stats_of(s, c, k, &st);
            double f = units_out_factor(us, q->dim);
            char label[64];
            const char *u = units_out_symbol(us, q->dim);
            snprintf(label, sizeof label, "%s%s%s", q->symbol, *u ? " " : "", u);
            fprintf(out, "%-20s", label);
            table_number(out, st.mean * f);
            table_number(out, st.sd * f);
            table_number(out, st.min * f);
            for (int p = 0; p < N_PERCENTILES; p++)
                table_number(out, st.pct[p] * f);
            table_number(out, st.max * f);
            fputc('\n', out);
        }
        for (size_t k = 0; k < s->ne; k++) {
            const event *e = &s->e[k];
            const counts *n = &s->cnt[c * s->ne + k];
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
            fputc('\n', out);
        }
    }
}

static void csv_num(FILE *out, double v)
{
    fputc(',', out);
    if (isfinite(v))
        fprintf(out, "%.10g", v);
}

static void report_csv(FILE *out, const mc_state *s, units_system us)
{
    const char *l = report_suffix(us, CHUTE_DIM_LENGTH), *v = report_suffix(us, CHUTE_DIM_SPEED);
    fprintf(out, "system,case,release_altitude_%s,landing_altitude_%s,v0_%s,quantity,unit,"
                 "samples,failed,mean,sd,min",
            l, l, v);
    for (int p = 0; p < N_PERCENTILES; p++)
        fprintf(out, ",%s", percentile_names[p]);
    fprintf(out, ",max,member,strength_%s,p_exceed,p_exceed_lo95,p_exceed_hi95,"
                 "p_negative_margin,p_negative_margin_lo95,p_negative_margin_hi95\n",
            report_suffix(us, CHUTE_DIM_FORCE));
    double fl = units_out_factor(us, CHUTE_DIM_LENGTH), fv = units_out_factor(us, CHUTE_DIM_SPEED);
    for (size_t c = 0; c < s->nc; c++) {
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
                fprintf(out, ",%" PRIu64 ",%" PRIu64, st.n, s->fail[c].n);
                csv_num(out, st.mean * f);
                csv_num(out, st.sd * f);
                csv_num(out, st.min * f);
                for (int p = 0; p < N_PERCENTILES; p++)
                    csv_num(out, st.pct[p] * f);
                csv_num(out, st.max * f);
                fputs(",,,,,,,,\n", out);
            } else {
                const event *e = &s->e[j - s->nq];
                const counts *n = &s->cnt[c * s->ne + (j - s->nq)];
                fprintf(out, ",%" PRIu64 ",%" PRIu64 ",,,,,,,,,,,", n->trials, s->fail[c].n);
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

static void report_json(FILE *out, const mc_state *s, units_system us)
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
    json_t *cases = json_array();
    double fl = units_out_factor(us, CHUTE_DIM_LENGTH), fv = units_out_factor(us, CHUTE_DIM_SPEED);
    const char *ul = units_out_symbol(us, CHUTE_DIM_LENGTH), *uv = units_out_symbol(us, CHUTE_DIM_SPEED);
    for (size_t c = 0; c < s->nc; c++) {
        const mc_case *k = &s->cases[c];
        json_t *jc = json_object();
        json_object_set_new(jc, "release_altitude",
                            json_pack("{s:o, s:s}", "value", jnum(k->release_m * fl), "unit", ul));
        json_object_set_new(jc, "landing_altitude",
                            json_pack("{s:o, s:s}", "value", jnum(k->landing_m * fl), "unit", ul));
        json_object_set_new(jc, "v0", json_pack("{s:o, s:s}", "value", jnum(k->v0_ms * fv), "unit", uv));
        json_object_set_new(jc, "failed", json_integer((json_int_t)s->fail[c].n));
        json_object_set_new(jc, "first_failure",
                            s->fail[c].n ? json_pack("{s:I, s:o}", "sample",
                                                     (json_int_t)s->fail[c].first, "error",
                                                     jtext(s->fail[c].msg))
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
                json_pack("{s:s, s:I, s:o, s:o, s:o, s:o, s:o}", "unit",
                          units_out_symbol(us, q->dim), "samples", (json_int_t)st.n, "mean",
                          jnum(st.mean * f), "sd", jnum(st.sd * f), "min", jnum(st.min * f),
                          "max", jnum(st.max * f), "percentiles", pct));
        }
        json_object_set_new(jc, "quantities", qs);
        json_t *ms = json_array();
        for (size_t j = 0; j < s->ne; j++) {
            const event *e = &s->e[j];
            const counts *n = &s->cnt[c * s->ne + j];
            json_array_append_new(
                ms, json_pack("{s:s, s:o, s:o, s:I, s:o, s:o}", "load", s->q[e->q].name,
                              "member", jtext(e->member), "strength",
                              json_pack("{s:o, s:s}", "value",
                                        jnum(e->strength_n * units_out_factor(us, CHUTE_DIM_FORCE)),
                                        "unit", units_out_symbol(us, CHUTE_DIM_FORCE)),
                              "samples", (json_int_t)n->trials, "p_exceed",
                              jprob(n->exceed, n->trials), "p_negative_margin",
                              isnan(s->design_factor) ? json_null()
                                                      : jprob(n->negative, n->trials)));
        }
        json_object_set_new(jc, "members", ms);
        json_array_append_new(cases, jc);
    }
    json_object_set_new(doc, "cases", cases);
    json_dumpf(doc, out, JSON_FLAGS);
    fputc('\n', out);
    json_decref(doc);
}

void mc_report(FILE *out, const mc_state *s, report_format fmt, units_system us)
{
    if (fmt == REPORT_CSV)
        report_csv(out, s, us);
    else if (fmt == REPORT_JSON)
        report_json(out, s, us);
    else
        report_table(out, s, us);
}

/* ---- State files ------------------------------------------------------------ */

/* A text field on one line: its bytes, with '\\' and the line break escaped. */
static void put_text(FILE *f, const char *key, const char *s)
{
    fprintf(f, "%s ", key);
    for (; *s; s++) {
        if (*s == '\\')
            fputs("\\\\", f);
        else if (*s == '\n')
            fputs("\\n", f);
        else
            fputc(*s, f);
    }
    fputc('\n', f);
}

uint64_t mc_hash(uint64_t h, const void *p, size_t n)
{
    for (const unsigned char *c = p; n--; c++)
        h = (h ^ *c) * 1099511628211ull;
    return h;
}

static int state_body(FILE *f, const mc_state *s);

/* The state, then "end <FNV-1a 64 of every byte before it>": merge refuses
 * a state whose bytes changed. */
int mc_state_write(FILE *out, const mc_state *s)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (!f)
        return -1;
    int rc = state_body(f, s);
    if (fclose(f) != 0)
        rc = -1;
    if (rc == 0) {
        if (fwrite(buf, 1, len, out) != len)
            rc = -1;
        fprintf(out, "end %016" PRIx64 "\n", mc_hash(MC_HASH_START, buf, len));
    }
    free(buf);
    return rc == 0 && !ferror(out) ? 0 : -1;
}

static int state_body(FILE *f, const mc_state *s)
{
    fprintf(f, "chuteperf-montecarlo-state %d\n", MC_STATE_VERSION);
    fprintf(f, "system %016" PRIx64 "\nseed %" PRIu64 "\nsamples %" PRIu64 "\nblock %d\n",
            s->hash, s->seed, s->samples, MC_BLOCK);
    fprintf(f, "shard %d %d\nblocks %" PRIu64 " %" PRIu64 "\n", s->shard_k, s->shard_n, s->b0,
            s->b1);
    put_text(f, "name", s->system_name);
    put_text(f, "path", s->path);
    fprintf(f, "design_factor %a\n", s->design_factor);
    fprintf(f, "counts %zu %zu %zu %zu\n", s->nc, s->nq, s->ne, s->nd);
    for (size_t k = 0; k < s->nd; k++)
        put_text(f, "dispersion", s->disp[k]);
    for (size_t c = 0; c < s->nc; c++)
        fprintf(f, "case %a %a %a\n", s->cases[c].release_m, s->cases[c].landing_m,
                s->cases[c].v0_ms);
    for (size_t k = 0; k < s->nq; k++)
        fprintf(f, "quantity %s %s %d\n", s->q[k].name, s->q[k].symbol, (int)s->q[k].dim);
    for (size_t k = 0; k < s->ne; k++) {
        fprintf(f, "event %d %d %a ", s->e[k].q, s->e[k].kind, s->e[k].strength_n);
        put_text(f, "member", s->e[k].member);
    }
    for (size_t c = 0; c < s->nc; c++) {
        fprintf(f, "fail %" PRIu64 " %" PRIu64 " ", s->fail[c].n, s->fail[c].first);
        put_text(f, "msg", s->fail[c].msg);
    }
    for (size_t j = 0; j < s->nc * s->ne; j++)
        fprintf(f, "count %" PRIu64 " %" PRIu64 " %" PRIu64 "\n", s->cnt[j].trials,
                s->cnt[j].exceed, s->cnt[j].negative);
    for (size_t j = 0; j < s->nc * s->nq; j++) {
        const hist *h = &s->h[j];
        for (uint32_t t = 0; t < H_TOP; t++)
            for (uint32_t m = 0; h->mid[t] && m < H_MID; m++)
                for (uint32_t p = 0; h->mid[t][m] && p < H_PAGE; p++)
                    if (h->mid[t][m][p])
                        fprintf(f, "H %zu %" PRIu32 " %" PRIu64 "\n", j, t << 14 | m << 8 | p,
                                h->mid[t][m][p]);
    }
    if (s->blocks) {
        rewind(s->blocks);
        char buf[65536];
        size_t n;
        while ((n = fread(buf, 1, sizeof buf, s->blocks)) > 0)
            if (fwrite(buf, 1, n, f) != n)
                return -1;
        fseek(s->blocks, 0, SEEK_END);
    }
    return ferror(f) ? -1 : 0;
}

/* The whole file: its last line "end <checksum>" of the bytes before it,
 * and nothing after.  Returns 0, or -1 with err. */
static int check_sum(FILE *f, const char *name, char *err, size_t errlen)
{
    rewind(f);
    uint64_t h = MC_HASH_START, want = 0;
    char line[65536];
    int ended = 0, first = 1;
    while (fgets(line, sizeof line, f)) {
        if (first && strncmp(line, "chuteperf-montecarlo-state ", 27) != 0) {
            snprintf(err, errlen, "%s: not a chuteperf Monte Carlo state file", name);
            return -1;
        }
        first = 0;
        size_t n = strlen(line);
        if (ended) {
            snprintf(err, errlen, "%s: a damaged state file (text after its end)", name);
            return -1;
        }
        if (!strncmp(line, "end ", 4) && n == 21 && line[20] == '\n') {
            char *e;
            want = strtoull(line + 4, &e, 16);
            if (e != line + 20) {
                snprintf(err, errlen, "%s: a damaged state file (its end)", name);
                return -1;
            }
            ended = 1;
            continue;
        }
        h = mc_hash(h, line, n);
    }
    if (first) {
        snprintf(err, errlen, "%s: not a chuteperf Monte Carlo state file (empty)", name);
        return -1;
    }
    if (!ended) {
        snprintf(err, errlen, "%s: a damaged state file (cut short: no end line)", name);
        return -1;
    }
    if (h != want) {
        snprintf(err, errlen, "%s: a damaged state file (its checksum does not match: changed "
                              "since it was written)", name);
        return -1;
    }
    rewind(f);
    return 0;
}

/* n numbers of a line (hex floats as %a writes them), from *s on: strtod,
 * not scanf's %a (a GNU scanf reads it as an allocation).  Returns 0 when
 * all n are there. */
static int read_doubles(const char **s, double *v, int n)
{
    for (int i = 0; i < n; i++) {
        char *end;
        v[i] = strtod(*s, &end);
        if (end == *s)
            return -1;
        *s = end;
    }
    return 0;
}

/* A line of a state file, without its line break; NULL at the end. */
static char *next_line(FILE *f, char **buf, size_t *cap)
{
    ssize_t n = getline(buf, cap, f);
    if (n <= 0)
        return NULL;
    if ((*buf)[n - 1] == '\n')
        (*buf)[n - 1] = '\0';
    return *buf;
}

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

typedef struct shard_file {
    FILE *f;
    const char *name;
    mc_state *s; /* its header and totals (no blocks merged) */
    int k;       /* its shard number */
} shard_file;

/* Read a state's header, counts and histograms; stops at its first block. */
static mc_state *read_head(FILE *f, const char *name, char *err, size_t errlen)
{
    char *line = NULL;
    size_t cap = 0;
    mc_state *s = calloc(1, sizeof *s);
    int version = 0, block = 0;
    size_t ic = 0, iq = 0, ie = 0, idp = 0, ifl = 0, icnt = 0;
    if (!s)
        goto oom;
    if (!next_line(f, &line, &cap) || sscanf(line, "chuteperf-montecarlo-state %d", &version) != 1) {
        snprintf(err, errlen, "%s: not a chuteperf Monte Carlo state file", name);
        goto fail;
    }
    if (version != MC_STATE_VERSION) {
        snprintf(err, errlen, "%s: state format version %d; this chuteperf reads version %d",
                 name, version, MC_STATE_VERSION);
        goto fail;
    }
    while (next_line(f, &line, &cap)) {
        if (!strncmp(line, "B ", 2) || !strncmp(line, "end ", 4))
            break;
        int ok = 1;
        if (!strncmp(line, "system ", 7))
            ok = sscanf(line + 7, "%" SCNx64, &s->hash) == 1;
        else if (!strncmp(line, "seed ", 5))
            ok = sscanf(line + 5, "%" SCNu64, &s->seed) == 1;
        else if (!strncmp(line, "samples ", 8))
            ok = sscanf(line + 8, "%" SCNu64, &s->samples) == 1;
        else if (!strncmp(line, "block ", 6))
            ok = sscanf(line + 6, "%d", &block) == 1 && block == MC_BLOCK;
        else if (!strncmp(line, "shard ", 6))
            ok = sscanf(line + 6, "%d %d", &s->shard_k, &s->shard_n) == 2;
        else if (!strncmp(line, "blocks ", 7))
            ok = sscanf(line + 7, "%" SCNu64 " %" SCNu64, &s->b0, &s->b1) == 2;
        else if (!strncmp(line, "name ", 5))
            ok = (s->system_name = get_text(line + 5)) != NULL;
        else if (!strncmp(line, "path ", 5))
            ok = (s->path = get_text(line + 5)) != NULL;
        else if (!strncmp(line, "design_factor ", 14)) {
            const char *p = line + 14;
            ok = read_doubles(&p, &s->design_factor, 1) == 0;
        }
        else if (!strncmp(line, "counts ", 7)) {
            ok = sscanf(line + 7, "%zu %zu %zu %zu", &s->nc, &s->nq, &s->ne, &s->nd) == 4 &&
                 s->nc < 1000000 && s->nq < 1000 && s->ne < 1000 && s->nd < 100000 &&
                 s->nc * (s->nq + s->ne) < 10000000;
            if (ok) {
                s->cases = calloc(s->nc ? s->nc : 1, sizeof *s->cases);
                s->q = calloc(s->nq ? s->nq : 1, sizeof *s->q);
                s->e = calloc(s->ne ? s->ne : 1, sizeof *s->e);
                s->disp = calloc(s->nd ? s->nd : 1, sizeof *s->disp);
                if (!s->cases || !s->q || !s->e || !s->disp || state_alloc(s) != 0)
                    goto oom;
            }
        } else if (!s->cases) {
            ok = 0;
        } else if (!strncmp(line, "dispersion ", 11)) {
            ok = idp < s->nd && (s->disp[idp++] = get_text(line + 11)) != NULL;
        } else if (!strncmp(line, "case ", 5)) {
            double v[3];
            const char *p = line + 5;
            ok = ic < s->nc && read_doubles(&p, v, 3) == 0;
            if (ok)
                s->cases[ic] = (mc_case){v[0], v[1], v[2]};
            ic++;
        } else if (!strncmp(line, "quantity ", 9)) {
            int dim = 0;
            ok = iq < s->nq && sscanf(line + 9, "%71s %23s %d", s->q[iq].name, s->q[iq].symbol,
                                      &dim) == 3 && dim >= 0 && dim < CHUTE_DIM_COUNT_;
            if (ok)
                s->q[iq++].dim = (chute_dimension)dim;
        } else if (!strncmp(line, "event ", 6)) {
            int n = 0;
            const char *p = line + 6;
            char *end;
            long q = strtol(p, &end, 10), kind = strtol(end, &end, 10);
            p = end;
            ok = ie < s->ne && read_doubles(&p, &s->e[ie].strength_n, 1) == 0 &&
                 sscanf(p, " member %n", &n) == 0 && n > 0 && q >= 0 && (size_t)q < s->nq &&
                 kind >= 0 && kind <= EV_DECLARED;
            if (ok) {
                s->e[ie].q = (int)q;
                s->e[ie].kind = (int)kind;
                char *m = get_text(p + n);
                ok = m != NULL;
                if (m)
                    snprintf(s->e[ie].member, sizeof s->e[ie].member, "%s", m);
                free(m);
                ie++;
            }
        } else if (!strncmp(line, "fail ", 5)) {
            int n = 0;
            ok = ifl < s->nc && sscanf(line + 5, "%" SCNu64 " %" SCNu64 " msg %n",
                                       &s->fail[ifl].n, &s->fail[ifl].first, &n) == 2 && n > 0;
            if (ok) {
                char *m = get_text(line + 5 + n);
                ok = m != NULL;
                if (m)
                    snprintf(s->fail[ifl].msg, sizeof s->fail[ifl].msg, "%s", m);
                free(m);
                ifl++;
            }
        } else if (!strncmp(line, "count ", 6)) {
            ok = icnt < s->nc * s->ne &&
                 sscanf(line + 6, "%" SCNu64 " %" SCNu64 " %" SCNu64, &s->cnt[icnt].trials,
                        &s->cnt[icnt].exceed, &s->cnt[icnt].negative) == 3;
            icnt++;
        } else if (!strncmp(line, "H ", 2)) {
            size_t j;
            uint32_t ord;
            uint64_t n;
            ok = sscanf(line + 2, "%zu %" SCNu32 " %" SCNu64, &j, &ord, &n) == 3 &&
                 j < s->nc * s->nq && ord < 2 * H_HALF;
            if (ok && hist_add(&s->h[j], ord, n) != 0)
                goto oom;
        } else {
            ok = 0;
        }
        if (!ok) {
            snprintf(err, errlen, "%s: a damaged state file (at '%.40s')", name, line);
            goto fail;
        }
    }
    if (!s->cases || !s->system_name || !s->path || ic != s->nc || iq != s->nq ||
        ie != s->ne || idp != s->nd || ifl != s->nc || icnt != s->nc * s->ne) {
        snprintf(err, errlen, "%s: a damaged state file (incomplete)", name);
        goto fail;
    }
    free(line);
    return s;
oom:
    snprintf(err, errlen, "%s: out of memory", name);
fail:
    free(line);
    mc_free(s);
    return NULL;
}

mc_state *mc_merge(FILE *const *files, const char *const *names, size_t n, char *err,
                   size_t errlen)
{
    shard_file *sf = calloc(n ? n : 1, sizeof *sf);
    mc_state *out = NULL;
    char *line = NULL;
    size_t cap = 0;
    if (!sf) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    for (size_t i = 0; i < n; i++) {
        sf[i].f = files[i];
        sf[i].name = names[i];
        if (check_sum(files[i], names[i], err, errlen) != 0 ||
            !(sf[i].s = read_head(files[i], names[i], err, errlen)))
            goto done;
        sf[i].k = sf[i].s->shard_k;
        mc_state *a = sf[0].s, *b = sf[i].s;
        if (b->shard_n < 1 || b->shard_k < 1 || b->shard_k > b->shard_n) {
            snprintf(err, errlen, "%s: not the state of a shard (--shard K/N)", names[i]);
            goto done;
        }
        /* the system by the hash of its file's text and the --set values,
         * not by the path it was named by */
        const char *what = b->seed != a->seed                             ? "seed"
                           : b->samples != a->samples                     ? "sample count"
                           : b->shard_n != a->shard_n                     ? "number of shards"
                           : b->hash != a->hash || b->nc != a->nc || b->nq != a->nq ||
                                   b->ne != a->ne                         ? "system"
                                                                          : NULL;
        if (what) {
            snprintf(err, errlen, "%s is a shard of another %s than %s", names[i], what,
                     names[0]);
            goto done;
        }
        for (size_t k = 0; k < i; k++)
            if (sf[k].s->shard_k == b->shard_k) {
                snprintf(err, errlen, "%s and %s are both shard %d of %d", names[k], names[i],
                         b->shard_k, b->shard_n);
                goto done;
            }
    }
    int shards = n ? sf[0].s->shard_n : 0;
    for (int k = 1; k <= shards; k++) {
        int found = 0;
        for (size_t i = 0; i < n; i++)
            found |= sf[i].s->shard_k == k;
        if (!found) {
            snprintf(err, errlen, "shard %d of %d is missing", k, shards);
            goto done;
        }
    }
    if (n == 0) {
        snprintf(err, errlen, "no state files given");
        goto done;
    }
    /* The first shard's header, everything added, the blocks in order. */
    size_t first = 0;
    for (size_t i = 0; i < n; i++)
        if (sf[i].s->shard_k == 1)
            first = i;
    out = sf[first].s;
    sf[first].s = NULL;
    out->shard_k = out->shard_n = 0;
    memset(out->total, 0, out->nc * out->nq * sizeof *out->total);
    for (size_t i = 0; i < n; i++)
        if (sf[i].s) {
            mc_state *b = sf[i].s;
            for (size_t j = 0; j < out->nc * out->nq; j++)
                if (hist_merge(&out->h[j], &b->h[j]) != 0)
                    goto oom;
            for (size_t j = 0; j < out->nc * out->ne; j++) {
                out->cnt[j].trials += b->cnt[j].trials;
                out->cnt[j].exceed += b->cnt[j].exceed;
                out->cnt[j].negative += b->cnt[j].negative;
            }
            for (size_t c = 0; c < out->nc; c++)
                fail_merge(&out->fail[c], &b->fail[c]);
        }
    /* blocks: shard 1's, shard 2's, ... (each starts at the line read_head
     * stopped at: its "B" line was consumed, so rewind to find it) */
    uint64_t expect = 0;
    size_t ncq = out->nc * out->nq;
    for (int k = 1; k <= shards; k++) {
        size_t i = 0;
        while (sf[i].k != k)
            i++;
        FILE *f = sf[i].f;
        rewind(f);
        int in_blocks = 0;
        acc a;
        while (next_line(f, &line, &cap)) {
            if (!strncmp(line, "end ", 4))
                break;
            if (strncmp(line, "B ", 2) != 0) {
                if (in_blocks) {
                    snprintf(err, errlen, "%s: a damaged state file (in its blocks)", sf[i].name);
                    goto fail;
                }
                continue;
            }
            in_blocks = 1;
            uint64_t idx;
            if (sscanf(line + 2, "%" SCNu64, &idx) != 1 || idx != expect) {
                snprintf(err, errlen, "%s: a damaged state file (block %" PRIu64 " out of "
                                      "order)", sf[i].name, expect);
                goto fail;
            }
            for (size_t j = 0; j < ncq; j++) {
                double v[4];
                char *end;
                const char *p = next_line(f, &line, &cap);
                if (p) {
                    errno = 0;
                    a.n = strtoull(p, &end, 10);
                    p = end == p || errno ? NULL : end;
                }
                if (!p || read_doubles(&p, v, 4) != 0) {
                    snprintf(err, errlen, "%s: a damaged state file (block %" PRIu64 ")",
                             sf[i].name, idx);
                    goto fail;
                }
                a.mean = v[0];
                a.m2 = v[1];
                a.min = v[2];
                a.max = v[3];
                /* what a block of samples can hold */
                if (a.n > MC_BLOCK ||
                    (a.n > 0 && !(isfinite(a.mean) && isfinite(a.m2) && a.m2 >= 0.0 &&
                                  a.min <= a.max &&
                                  a.mean >= a.min - 1e-9 * fabs(a.min) &&
                                  a.mean <= a.max + 1e-9 * fabs(a.max)))) {
                    snprintf(err, errlen, "%s: a damaged state file (block %" PRIu64 ")",
                             sf[i].name, idx);
                    goto fail;
                }
                acc_merge(&out->total[j], &a);
            }
            expect++;
        }
    }
    if (expect != (out->samples + MC_BLOCK - 1) / MC_BLOCK) {
        snprintf(err, errlen, "the shards hold %" PRIu64 " of the run's %" PRIu64 " blocks",
                 expect, (out->samples + MC_BLOCK - 1) / MC_BLOCK);
        goto fail;
    }
    /* the counts agree: each histogram holds its quantity's samples, no
     * count is above the samples */
    for (size_t j = 0; j < out->nc * out->nq; j++) {
        uint64_t held = 0;
        const hist *h = &out->h[j];
        for (uint32_t t = 0; t < H_TOP; t++)
            for (uint32_t m = 0; h->mid[t] && m < H_MID; m++)
                for (uint32_t p = 0; h->mid[t][m] && p < H_PAGE; p++)
                    held += h->mid[t][m][p];
        if (held != out->total[j].n || held > out->samples) {
            snprintf(err, errlen, "the shards' histograms and sums disagree (%" PRIu64 " and %"
                                  PRIu64 " samples): damaged states", held, out->total[j].n);
            goto fail;
        }
    }
    for (size_t j = 0; j < out->nc * out->ne; j++)
        if (out->cnt[j].trials > out->samples || out->cnt[j].exceed > out->cnt[j].trials ||
            out->cnt[j].negative > out->cnt[j].trials) {
            snprintf(err, errlen, "the shards' counts are more than their samples: damaged "
                                  "states");
            goto fail;
        }
    for (size_t c = 0; c < out->nc; c++)
        if (out->fail[c].n > out->samples) {
            snprintf(err, errlen, "the shards count more failed samples than samples: damaged "
                                  "states");
            goto fail;
        }
    goto done;
oom:
    snprintf(err, errlen, "out of memory");
fail:
    mc_free(out);
    out = NULL;
done:
    for (size_t i = 0; i < n; i++)
        mc_free(sf[i].s);
    free(sf);
    free(line);
    return out;
}
