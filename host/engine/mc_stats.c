/* The statistics of a Monte Carlo run: histograms on a fixed grid, the
 * accumulators of a group of cases and how blocks combine, percentiles and
 * Wilson's intervals (engine/mc_state.h). */
#include "engine/mc_state.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- Histograms ----------------------------------------------------------- */





uint32_t mc_bin_of(double v)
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

int mc_hist_add(hist *h, uint32_t ord, uint64_t count)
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

void mc_hist_free(hist *h)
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
int mc_hist_merge(hist *a, const hist *b)
{
    for (uint32_t t = 0; b->mid && t < H_TOP; t++)
        for (uint32_t m = 0; b->mid[t] && m < H_MID; m++)
            for (uint32_t p = 0; b->mid[t][m] && p < H_PAGE; p++)
                if (b->mid[t][m][p] && mc_hist_add(a, t << 14 | m << 8 | p, b->mid[t][m][p]))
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

void mc_acc_merge(acc *a, const acc *b)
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

void mc_fail_merge(failinfo *a, const failinfo *b)
{
    if (b->n && (a->n == 0 || b->first < a->first)) {
        a->first = b->first;
        memcpy(a->msg, b->msg, sizeof a->msg);
    }
    a->n += b->n;
}

void mc_state_free(mc_state *s)
{
    if (!s)
        return;
    for (size_t i = 0; s->h && i < s->gcap * s->nq; i++)
        mc_hist_free(&s->h[i]);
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
int mc_state_alloc(mc_state *s)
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
void mc_group_begin(mc_state *s, size_t c0)
{
    for (size_t i = 0; i < s->gcap * s->nq; i++)
        mc_hist_free(&s->h[i]);
    memset(s->total, 0, s->gcap * s->nq * sizeof *s->total);
    memset(s->cnt, 0, s->gcap * s->ne * sizeof *s->cnt);
    memset(s->fail, 0, s->gcap * sizeof *s->fail);
    s->c0 = c0;
    s->c1 = c0 + s->gcap < s->nc ? c0 + s->gcap : s->nc;
}

/* ---- Statistics ------------------------------------------------------------ */

const double mc_percentiles[N_PERCENTILES] = {0.001, 0.01, 0.05, 0.5, 0.95, 0.99, 0.999};
const char *const mc_percentile_names[N_PERCENTILES] = {"p0.1", "p1",  "p5",   "p50",
                                                        "p95",  "p99", "p99.9"};
#define Z95 1.959963984540054

void mc_wilson(uint64_t k, uint64_t n, double *p, double *lo, double *hi)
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

mc_bound mc_bound_with_failures(uint64_t k, uint64_t trials, uint64_t failed)
{
    mc_bound b;
    double p;
    mc_wilson(k, trials + failed, &b.low, &b.lo95, &p);
    mc_wilson(k + failed, trials + failed, &b.high, &p, &b.hi95);
    return b;
}

void mc_stats_of(const mc_state *s, size_t c, size_t k, mc_stats *out)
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
        uint64_t r = (uint64_t)ceil(mc_percentiles[p] * (double)a->n - 1e-9);
        r = r < 1 ? 1 : r > a->n ? a->n : r;
        double v = hist_rank(&s->h[(c - s->c0) * s->nq + k], r);
        out->pct[p] = v < a->min ? a->min : v > a->max ? a->max : v;
    }
}

/* The fraction of the case's samples that failed. */
double mc_failed_fraction(const mc_state *s, size_t c)
{
    return s->samples ? (double)s->fail[c - s->c0].n / (double)s->samples : NAN;
}
