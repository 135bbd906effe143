/* The in-process figures of scripts/bench.sh (run by hand, never a timed
 * test): microseconds per case of each system's chain at one case, and per
 * row of `run --format csv` into /dev/null.
 *
 * usage: chuteperf_bench FILE...   (prints one line per file) */
#include "engine/chain.h"
#include "chuteperf/physics.h"
#include "cli/cli.h"
#include "system/config.h"
#include "plugins/loader.h"
#include "system/units.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv)
{
    char err[4096];
    chute_numerics_init();
    units *u = units_open(err, sizeof err);
    loader *ld = u ? loader_new(NULL, err, sizeof err) : NULL;
    if (!ld) {
        fprintf(stderr, "bench: %s\n", err);
        return 2;
    }
    int rc = 0;
    for (int i = 1; i < argc; i++) {
        config_system *cs = config_load(argv[i], u, ld, err, sizeof err);
        chain *ch = cs ? chain_new(cs, err, sizeof err) : NULL;
        if (!ch) {
            fprintf(stderr, "bench: %s\n", err);
            config_free(cs);
            rc = 2;
            continue;
        }
        double alt, land, v0;
        config_case_at(cs, 0, &alt, &land, &v0);
        chute_state st;
        /* the file's cases in turn, so that no case is cached by accident */
        size_t n_cases = config_case_count(cs), n = 0;
        double t0 = now(), t = t0;
        while (t - t0 < 1.0) {
            for (int k = 0; k < 20000; k++, n++) {
                config_case_at(cs, n % n_cases, &alt, &land, &v0);
                chain_run(ch, alt, land, v0, &st, err, sizeof err);
            }
            t = now();
        }
        printf("%-40s %8.3f us per case in-process (%zu cases, %.0f cases/s)\n", argv[i],
               1e6 * (t - t0) / (double)n, n, (double)n / (t - t0));
        chain_free(ch);
        config_free(cs);
    }
    loader_free(ld);
    units_close(u);
    return rc;
}
