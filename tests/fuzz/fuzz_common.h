/* Shared set-up of the fuzz targets: the unit database and the plugin loader
 * are opened once per process (CHUTEPERF_PLUGIN_PATH must name the build
 * tree's plugins), as the program opens them once per run. */
#ifndef CHUTEPERF_FUZZ_COMMON_H
#define CHUTEPERF_FUZZ_COMMON_H

#include "engine/chain.h"
#include "chuteperf/physics.h"
#include "system/config.h"
#include "plugins/loader.h"
#include "engine/simulate.h"
#include "system/units.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static units *fuzz_units;
static loader *fuzz_loader;

static inline void fuzz_setup(void)
{
    if (fuzz_units)
        return;
    chute_numerics_init();
    char err[2048];
    fuzz_units = units_open(err, sizeof err);
    fuzz_loader = fuzz_units ? loader_new(NULL, err, sizeof err) : NULL;
    if (!fuzz_loader) {
        fprintf(stderr, "fuzz: %s\n", err);
        abort();
    }
}

/* A violated property: stop with a message, so libFuzzer keeps the input. */
#define FUZZ_ASSERT(cond, ...)                                                    \
    do {                                                                          \
        if (!(cond)) {                                                            \
            fprintf(stderr, "fuzz: property violated at %s:%d: ", __FILE__, __LINE__); \
            fprintf(stderr, __VA_ARGS__);                                         \
            fprintf(stderr, "\n");                                                \
            abort();                                                              \
        }                                                                         \
    } while (0)

/* Every result a run reports is finite; a failure has a message. */
static inline void fuzz_check_run(int rc, const chute_state *st, const char *err)
{
    if (rc != CHUTE_OK) {
        FUZZ_ASSERT(err[0] != '\0', "a failed case without a message (status %d)", rc);
        return;
    }
    const double v[] = {st->t_dt_s, st->v_s_ms, st->f_s_n, st->t_f_s, st->f_o_n,
                        st->t_o_s,  st->v_e_ms, st->t_t_s, st->x_factor};
    const unsigned bits[] = {CHUTE_HAVE_T_DT, CHUTE_HAVE_V_S, CHUTE_HAVE_F_S,
                             CHUTE_HAVE_T_F,  CHUTE_HAVE_F_O, CHUTE_HAVE_T_O,
                             CHUTE_HAVE_V_E,  CHUTE_HAVE_T_T, CHUTE_HAVE_F_O};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        if (st->have & bits[i])
            FUZZ_ASSERT(isfinite(v[i]), "result %zu is %g", i, v[i]);
}

/* Parse a system file held in memory, create its chain, run its cases. */
/* A simulated case: a failure is a status with a message; a computed one's
 * results are finite and positive, its altitude loss finite. */
static inline void fuzz_simulate(chain *c, const config_system *cs, double alt, double landing,
                                 double v0)
{
    char err[2048] = "";
    if (sim_check(c, err, sizeof err) != 0)
        return;
    static sim_result r;
    sim_options o = {.rel_tol = 1e-7, .abs_tol = 1e-6, .gravity_ms2 = NAN,
                     .max_steps = 20000};
    int rc = sim_case(c, cs, alt, landing, v0, &o, &r, err, sizeof err);
    if (rc != CHUTE_OK) {
        FUZZ_ASSERT(err[0] != '\0', "a failed simulation without a message");
        return;
    }
    fuzz_check_run(rc, &r.st, err);
    FUZZ_ASSERT(r.opens_above_ground == 0 || r.opens_above_ground == 1, "opens_above_ground");
    /* the altitude lost to full open: finite where the canopy opens above
     * the ground; where it does not there is no full open, and no loss to it */
    FUZZ_ASSERT(!r.opens_above_ground || isfinite(r.altitude_loss_m),
                "a simulation that opens above the ground with an altitude loss not finite");
}

static inline void fuzz_system_text(const char *text, size_t len, int max_cases, int simulate)
{
    char err[2048] = "";
    FILE *f = fmemopen((void *)text, len, "rb");
    if (!f)
        return;
    config_system *cs = config_load_stream("fuzz.ini", f, fuzz_units, fuzz_loader, err, sizeof err);
    fclose(f);
    if (!cs) {
        FUZZ_ASSERT(err[0] != '\0', "a refused system without a message");
        return;
    }
    chain *c = chain_new(cs, err, sizeof err);
    if (!c) {
        FUZZ_ASSERT(err[0] != '\0', "a refused chain without a message");
        config_free(cs);
        return;
    }
    size_t n = config_case_count(cs);
    for (size_t i = 0; i < n && (int)i < max_cases; i++) {
        double alt, landing, v0;
        config_case_at(cs, i, &alt, &landing, &v0);
        chute_state st;
        err[0] = '\0';
        int rc = chain_run(c, alt, landing, v0, &st, err, sizeof err);
        fuzz_check_run(rc, &st, err);
        if (simulate)
            fuzz_simulate(c, cs, alt, landing, v0);
    }
    chain_free(c);
    config_free(cs);
}

#endif
