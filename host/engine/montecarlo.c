#include "engine/montecarlo.h"
#include "engine/mc_state.h"

#include "engine/chain.h"
#include "engine/margin.h"
#include "base/text.h"
#include "engine/validity.h"
#include "engine/warn_tally.h"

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

/* The sample's draws into the thread's system.  Returns 0, or -1 for a
 * draw outside its range (recorded). */
static int draw_sample(worker *w, uint64_t i)
{
    shared *sh = w->sh;
    const dispersion *d = sh->d;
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
    return 0;
}

/* The thread's system and chain brought to the sample's draws: 1 where
 * they refuse them (why in msg, of len bytes), else 0. */
static int refresh_system(worker *w, char *msg, size_t len)
{
    int bad = 0;
    msg[0] = '\0';
    if (w->sh->d->n) {
        if (config_refresh(w->cs, msg, len) != 0)
            bad = 1;
        else if (w->updatable) {
            bad = chain_update(w->ch, msg, len) != CHUTE_OK;
        } else {
            chain_free(w->ch);
            w->ch = chain_new(w->cs, msg, len);
            bad = !w->ch;
            if (w->ch)
                chain_keep_events(w->ch, 0);
        }
    }
    return bad;
}

/* Case c's warnings of sample i, counted by kind. */
static void case_warnings(worker *w, uint64_t i, size_t c)
{
    shared *sh = w->sh;
    const mc_state *s = sh->s;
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

/* The quantities of the group's case g (ok: it did not fail) into the
 * thread's accumulators and histograms, and the raw row. */
static void add_quantities(worker *w, size_t g, int ok)
{
    shared *sh = w->sh;
    const mc_state *s = sh->s;
    units_system us = sh->o->us;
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
        if (mc_hist_add(&w->h[j], mc_bin_of(v), 1) != 0)
            sh->oom = 1;
    }
}

/* The loads of the group's case g against their members' strengths. */
static void count_events(worker *w, size_t g)
{
    const mc_state *s = w->sh->s;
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

/* Case c of sample i through the chain (bad: the system refused the draws,
 * why in msg; alt_d, v_d the drawn release altitude and speed, or NaN). */
static void sample_case(worker *w, uint64_t i, size_t c, int bad, const char *msg, double alt_d,
                        double v_d)
{
    shared *sh = w->sh;
    const dispersion *d = sh->d;
    const mc_state *s = sh->s;
    units_system us = sh->o->us;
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
    if (!bad && !isnan(landing))
        case_warnings(w, i, c);
    if (!ok)
        record_failure(w, g, i, why);
    if (w->raw) {
        fprintf(w->raw, "%" PRIu64 ",%zu", i, c + 1);
        for (size_t k = 0; k < d->n; k++)
            raw_number(w->raw, w->vals[k] * item_factor(us, &d->items[k]));
    }
    add_quantities(w, g, ok);
    if (w->raw) {
        fputc(',', w->raw);
        if (!ok)
            text_csv_field(w->raw, why);
        fputc('\n', w->raw);
    }
    if (ok)
        count_events(w, g);
}

/* One sample: its draws into the thread's system, each case of the group
 * through the chain.  Returns 0, or -1 for a draw outside its range
 * (recorded). */
static int one_sample(worker *w, uint64_t i)
{
    const dispersion *d = w->sh->d;
    const mc_state *s = w->sh->s;
    char msg[1200];
    if (draw_sample(w, i) != 0)
        return -1;
    int bad = refresh_system(w, msg, sizeof msg);
    double alt_d = NAN, v_d = NAN;
    for (size_t k = 0; k < d->n; k++) {
        if (d->items[k].what == DISPERSE_RELEASE_ALTITUDE)
            alt_d = w->vals[k];
        if (d->items[k].what == DISPERSE_SPEED)
            v_d = w->vals[k];
    }
    for (size_t c = s->c0; c < s->c1; c++)
        sample_case(w, i, c, bad, msg, alt_d, v_d);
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
            mc_acc_merge(&s->total[j], &b->a[j]);
        for (size_t c = 0; c < gc; c++)
            mc_fail_merge(&s->fail[c], &b->fail[c]);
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
    if (first && (describe_quantities(s, sh->cs, x->ch) != 0 || mc_state_alloc(s) != 0))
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
        mc_hist_free(&w->h[j]);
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

/* The raw file's header. */
static void raw_header(FILE *raw, const mc_state *s, const dispersion *d, units_system us)
{
    fputs("sample,case", raw);
    for (size_t k = 0; k < d->n; k++) {
        const dispersion_item *it = &d->items[k];
        const char *suffix = it->temperature ? units_out_temp_suffix(us)
                                             : units_column_suffix(us, it->dim);
        fputc(',', raw);
        text_csv_field(raw, it->name);
        fprintf(raw, "%s%s", *suffix ? "_" : "", suffix);
    }
    for (size_t k = 0; k < s->nq; k++) {
        const char *suffix = units_column_suffix(us, s->q[k].dim);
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

/* The run's state: its system, seed and shard, its cases, its dispersion's
 * lines.  NULL where out of memory. */
static mc_state *new_state(const mc_run_options *o, config_system *cs, const dispersion *d)
{
    mc_state *s = calloc(1, sizeof *s);
    if (!s)
        return NULL;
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
        mc_state_free(s);
        return NULL;
    }
    fill_cases(s, cs, d);
    for (size_t k = 0; k < d->n; k++) {
        char line[400];
        snprintf(line, sizeof line, "%s = %s", d->items[k].name, d->items[k].text);
        if (!(s->disp[k] = strdup(line))) {
            mc_state_free(s);
            return NULL;
        }
        s->nd++;
    }
    return s;
}

/* Each thread's system and chain, made by the thread, one after the
 * other (their messages in order); the threads wait for a group.  1 where
 * one failed; *started the threads running. */
static int start_workers(shared *sh, worker *w, int threads, int *started)
{
    int failed_setup = 0;
    for (int t = 0; t < threads && !failed_setup; t++) {
        w[t].sh = sh;
        if (pthread_create(&w[t].thread, NULL, work, &w[t]) != 0) {
            failed_setup = 1;
            break;
        }
        (*started)++;
        pthread_mutex_lock(&sh->mu);
        while (w[t].ready == 0)
            pthread_cond_wait(&sh->cv, &sh->mu);
        if (w[t].ready < 0)
            failed_setup = 1;
        pthread_mutex_unlock(&sh->mu);
    }
    return failed_setup;
}

/* The window of blocks' partials (none where the setup failed): 1 where
 * the setup failed or they are out of memory. */
static int make_slots(shared *sh, int threads, int failed_setup)
{
    const mc_state *s = sh->s;
    sh->window = 4 * (uint64_t)threads + 4;
    sh->slots = failed_setup ? NULL : calloc(sh->window, sizeof *sh->slots);
    for (uint64_t k = 0; sh->slots && k < sh->window; k++) {
        sh->slots[k].a = calloc(s->gcap * s->nq > 0 ? s->gcap * s->nq : 1,
                                sizeof *sh->slots[k].a);
        sh->slots[k].fail = calloc(s->gcap, sizeof *sh->slots[k].fail);
        if (!sh->slots[k].a || !sh->slots[k].fail)
            failed_setup = 1;
    }
    if (!failed_setup && !sh->slots)
        failed_setup = 1;
    return failed_setup;
}

/* The workers' counts of the group, into the run's. */
static void merge_workers(shared *sh, worker *w, int started)
{
    mc_state *s = sh->s;
    for (int t = 0; t < started; t++) {
        for (size_t j = 0; j < (s->c1 - s->c0) * s->nq; j++)
            if (mc_hist_merge(&s->h[j], &w[t].h[j]) != 0)
                sh->oom = 1;
        for (size_t j = 0; j < (s->c1 - s->c0) * s->ne; j++) {
            s->cnt[j].trials += w[t].cnt[j].trials;
            s->cnt[j].exceed += w[t].cnt[j].exceed;
            s->cnt[j].negative += w[t].cnt[j].negative;
        }
    }
}

/* Each group of cases computed by the workers and handed to out (*status
 * 3 where that fails, *oom where the shard's blocks cannot be kept). */
static void run_groups(shared *sh, worker *w, int started, mc_output *out, int *status,
                       int *oom)
{
    const mc_run_options *o = sh->o;
    mc_state *s = sh->s;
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
                mc_hist_free(&w[t].h[j]);
            memset(w[t].cnt, 0, s->gcap * s->ne * sizeof *w[t].cnt);
        }
        mc_group_begin(s, c0);
        if (s->blocks && (fflush(s->blocks) != 0 || ftruncate(fileno(s->blocks), 0) != 0)) {
            *oom = 1;
            break;
        }
        if (s->blocks)
            rewind(s->blocks);
        pthread_mutex_lock(&sh->mu);
        sh->next_block = sh->merged = s->b0;
        sh->end_block = s->b1;
        sh->idle = 0;
        sh->phase++;
        pthread_cond_broadcast(&sh->cv);
        pthread_mutex_unlock(&sh->mu);
        wait_group(sh, started, total, t0, &shown);
        merge_workers(sh, w, started);
        if (sh->bad_sample != UINT64_MAX || sh->oom || sh->io_error)
            break;
        for (size_t c = 0; c < s->c1 - s->c0; c++)
            s->any_failed |= s->fail[c].n > 0;
        if (mc_out_group(out, s) != 0) {
            *status = 3;
            break;
        }
    }
    if (shown)
        progress(sh, total, t0, 1);
}

/* The samples' warnings, as counts: one line a kind */
static void say_warnings(const shared *sh, const config_system *cs)
{
    for (size_t k = 0; k < sh->warnings.n_kinds && sh->bad_sample == UINT64_MAX; k++) {
        fputs("chuteperf: warning: ", stderr);
        text_fputs_clean(cs->path, stderr);
        fprintf(stderr, ": %" PRIu64 " warnings over the samples like the first, ",
                sh->warnings.kinds[k].n);
        text_fputs_clean(sh->warnings.kinds[k].text, stderr);
        fputc('\n', stderr);
    }
    if (sh->warnings.others && sh->bad_sample == UINT64_MAX)
        fprintf(stderr, "chuteperf: warning: %" PRIu64 " more warnings over the samples, of "
                        "other kinds\n", sh->warnings.others);
}

/* The first draw outside its parameter's range, said. */
static void say_bad_draw(const shared *sh, const config_system *cs)
{
    const mc_run_options *o = sh->o;
    const dispersion_item *it = &sh->d->items[sh->bad_item];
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
                where, it->name, it->text, sh->bad_sample, o->seed,
                sh->bad_value / it->unit_si, it->unit, sh->bad_value, unit,
                it->lo / it->unit_si, it->hi / it->unit_si, it->unit);
    else
        fprintf(stderr, "%s: [dispersion] '%s' = %s: sample %" PRIu64 " (seed %" PRIu64
                        ") drew %.10g%s, outside the parameter's range %g to %g%s (give a "
                        "truncnormal, or a narrower distribution)\n",
                where, it->name, it->text, sh->bad_sample, o->seed, sh->bad_value, unit, it->lo,
                it->hi, unit);
}

/* The workers and the window freed, the lock and its condition gone. */
static void free_run(shared *sh, worker *w, int threads)
{
    for (int t = 0; t < threads; t++)
        free_worker(&w[t]);
    for (uint64_t k = 0; sh->slots && k < sh->window; k++) {
        free(sh->slots[k].a);
        free(sh->slots[k].fail);
        free(sh->slots[k].raw);
    }
    free(sh->slots);
    free(w);
    pthread_mutex_destroy(&sh->mu);
    pthread_cond_destroy(&sh->cv);
}

int mc_run(const mc_run_options *o, config_system *cs, const dispersion *d, mc_loader load,
           void *load_ctx, mc_output *out)
{
    int status = 0;
    mc_state *s = new_state(o, cs, d);
    if (!s)
        return -1;
    int threads = o->threads < 1 ? 1 : o->threads;
    worker *w = calloc((size_t)threads, sizeof *w);
    shared sh = {.o = o, .d = d, .s = s, .bad_sample = UINT64_MAX};
    if (!w) {
        mc_state_free(s);
        return -1;
    }
    pthread_mutex_init(&sh.mu, NULL);
    pthread_cond_init(&sh.cv, NULL);
    int oom = 0;
    sh.load = load;
    sh.load_ctx = load_ctx;
    sh.cs = cs;
    sh.first = w;
    int started = 0;
    int failed_setup = start_workers(&sh, w, threads, &started);
    if (sh.setup_status)
        status = sh.setup_status;
    if (!failed_setup && o->shard_n && !(s->blocks = tmpfile()))
        failed_setup = 1;
    failed_setup = make_slots(&sh, threads, failed_setup);
    if (failed_setup && !status)
        oom = 1;
    if (!failed_setup && o->raw)
        raw_header(o->raw, s, d, o->us);
    if (!failed_setup)
        run_groups(&sh, w, started, out, &status, &oom);
    /* the threads waiting for a group are let go */
    pthread_mutex_lock(&sh.mu);
    sh.finished = 1;
    if (failed_setup)
        atomic_store(&sh.stop, 1);
    pthread_cond_broadcast(&sh.cv);
    pthread_mutex_unlock(&sh.mu);
    for (int t = 0; t < started; t++)
        pthread_join(w[t].thread, NULL);
    say_warnings(&sh, cs);
    if (sh.bad_sample != UINT64_MAX) {
        say_bad_draw(&sh, cs);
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
    if (!status && !oom && mc_out_end(out, s) != 0)
        status = 3;
    if (status == 3 && !sh.io_error)
        fprintf(stderr, "chuteperf: montecarlo: the %s could not be written (%s)\n",
                out->state ? "state" : "report", errno ? strerror(errno) : "write error");
    free_run(&sh, w, threads);
    if (!status && oom)
        status = -1;
    if (!status && s->any_failed)
        status = 1;
    mc_state_free(s);
    return status;
}
