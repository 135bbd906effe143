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
 *  - The cases are taken in groups (MC_GROUP_PAIRS): all the samples of one
 *    group, its report or its part of the state, then the next group; a
 *    sample's draws depend on the seed and its index alone, so every group
 *    sees the same samples.
 */
#ifndef CHUTEPERF_MONTECARLO_H
#define CHUTEPERF_MONTECARLO_H

#include "system/config.h"
#include "system/dispersion.h"
#include "system/units.h"

#include <stdint.h>
#include <stdio.h>

#define MC_BLOCK 4096
#define MC_MAX_SAMPLES 1000000000000ull /* 1e12 */
#define MC_STATE_VERSION 2
/* Cases are computed, reported and stored in groups of at most this many
 * (case, quantity or member load) pairs, one group after the other: the
 * memory of a run, a shard and a merge does not grow with the number of
 * cases. */
#define MC_GROUP_PAIRS 4096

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
    uint64_t system_hash; /* of every input that changes a result */
    const char *program;  /* "chuteperf 1.6.0": the state's program line */
} mc_run_options;

/* Where the results of a run (or a merge) go, a group of cases at a time:
 * for a shard, its state file (written here); else the report, through a
 * writer of output/ (output/mc_report.h's mc_report_output sets it up). */
typedef struct mc_output {
    FILE *f;
    int state; /* 1: a shard's state file; 0: the report */
    /* the report's writer: a group of finished cases (the first begins the
     * report), then the end; 0, or -1 (not written) */
    int (*on_group)(struct mc_output *o, const mc_state *s);
    int (*on_end)(struct mc_output *o, const mc_state *s);
    int fmt;         /* the writer's: output/report.h's report_format */
    units_system us; /* of the report */
    /* kept by the writers */
    int begun;
    size_t cases;  /* written so far */
    uint64_t sum;  /* the state's checksum so far */
    int error;     /* out of memory while writing */
} mc_output;

/* Run the samples of cs's dispersion d into out.  Returns 0; 1 (a sample
 * of a case failed: counted, reported, said on stderr); 2 (a draw outside
 * its parameter's range, or a system a thread could not make: said on
 * stderr, nothing written to out); 3 (--raw or out could not be written:
 * said); or -1 (out of memory). */
int mc_run(const mc_run_options *o, config_system *cs, const dispersion *d, mc_loader load,
           void *load_ctx, mc_output *out);

/* Merge the n shards' state files into out, as one run would have written
 * it.  Returns 0, 1 (some sample failed), 2 (states that are not the shards
 * of one run, damaged or cut short: err says which and where; nothing
 * written to out), 3 (out could not be written), -1 (out of memory).  Every
 * allocation a state asks for is bounded by the size of its file. */
int mc_merge(FILE *const *files, const char *const *names, size_t n, mc_output *out, char *err,
             size_t errlen);

/* FNV-1a 64 of n bytes, on from h (MC_HASH_START to begin): the states'
 * checksums (which detect damage, not tampering) and the run's hash. */
#define MC_HASH_START 1469598103934665603ull
uint64_t mc_hash(uint64_t h, const void *p, size_t n);

#endif
