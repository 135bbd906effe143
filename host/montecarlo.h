/* Monte Carlo dispersions: N samples of a system's [dispersion] for each
 * case of its grid, in threads, with statistics that stream in bounded
 * memory and do not depend on the number of threads or shards.
 *
 *  - Samples are taken in blocks of MC_BLOCK; one thread computes one block
 *    in sample order.  Per block and (case, quantity) the count, mean, sum
 *    of squared deviations, min and max are kept, and combined in block
 *    order (Chan et al.'s update): the same blocks in the same order give
 *    the same bytes whatever computed them.
 *  - Percentiles come from integer-count histograms on a fixed grid: a bin
 *    is a double's sign, exponent and 10 leading mantissa bits, 2^-10 wide
 *    relative to its value; a percentile p is reported as the middle of the
 *    bin of the order statistic x_(ceil(p N)), within 2^-11 (0.05 %) of it.
 *  - The probabilities that a load exceeds a member's strength and that its
 *    margin of safety is negative are integer counts, with Wilson's 95 %
 *    interval.
 *  - A shard (--shard K/N) computes whole blocks [K-1, K) N-ths of them and
 *    writes its block partials, histograms and counts to a state file;
 *    merging the N states combines the blocks in the same order as one run.
 */
#ifndef CHUTEPERF_MONTECARLO_H
#define CHUTEPERF_MONTECARLO_H

#include "config.h"
#include "dispersion.h"
#include "report.h"
#include "units.h"

#include <stdint.h>
#include <stdio.h>

#define MC_BLOCK 4096
#define MC_MAX_SAMPLES 1000000000000ull /* 1e12 */
#define MC_STATE_VERSION 1

typedef struct mc_state mc_state;

/* Makes one thread's copy of the system (the same file and --set values),
 * or NULL with err. */
typedef config_system *(*mc_loader)(void *ctx, char *err, size_t errlen);

typedef struct mc_run_options {
    uint64_t samples, seed;
    int threads;
    int shard_k, shard_n; /* 0, 0: the whole run */
    int progress;         /* draw a progress bar on stderr */
    FILE *raw;            /* every sample, as CSV, or NULL */
    units_system us;      /* of the raw file */
    uint64_t system_hash; /* of the file and the --set values */
} mc_run_options;

/* Run the samples of cs's dispersion d.  Returns the state (NULL out of
 * memory), with *status: 0, 1 (a sample of a case failed: counted and said
 * on stderr), or 2 (a draw outside its parameter's range: said on stderr,
 * nothing to report). */
mc_state *mc_run(const mc_run_options *o, config_system *cs, const dispersion *d,
                 mc_loader load, void *load_ctx, int *status);
void mc_free(mc_state *s);

/* The report of a whole run (or merged shards): table, CSV or JSON. */
void mc_report(FILE *out, const mc_state *s, report_format fmt, units_system us);

/* A shard's state file, and reading several back as one run.  mc_merge
 * returns NULL with err for states of another version, system, seed,
 * sample count or shard count, a shard given twice or one missing. */
int mc_state_write(FILE *f, const mc_state *s);
mc_state *mc_merge(FILE *const *files, const char *const *names, size_t n, char *err,
                   size_t errlen);

/* FNV-1a 64 of n bytes, on from h (MC_HASH_START to begin): the states'
 * checksums and the system's hash. */
#define MC_HASH_START 1469598103934665603ull
uint64_t mc_hash(uint64_t h, const void *p, size_t n);

/* 1 if some case of the state had a failed sample. */
int mc_failed(const mc_state *s);

#endif
