/* A stage of ABI 1.3, built against the verbatim 1.3 headers of
 * tests/abi/1.3, using what 1.3 appended: the update callback.
 *
 * `load_share` stands after the canopy opens and reports F_o as a share of
 * the load's weight, a value it works out in create from the system (the
 * load's mass) and again in each update, and how many updates this
 * instance has had (plus one): a Monte Carlo run that updates the stage,
 * rather than making it anew, counts up.  It uses chute_solve_newton and
 * chute_atmosphere_ussa1976 (1.3's functions) once in create, as a check. */
#include <chuteperf/physics.h>
#include <chuteperf/plugin.h>
#include <chuteperf/stage.h>

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

#if CHUTE_ABI_MINOR != 3
#error "plugin_1_3.c must be built against tests/abi/1.3"
#endif

static const chute_param params[] = {CHUTE_PARAM_END};

typedef struct share {
    const chute_host *host;
    const chute_system *sys;
    double weight_n;
    double updates;
    int h_share, h_updates;
} share;

static double square_less_two(double x, void *p, double *df)
{
    (void)p;
    *df = 2.0 * x;
    return x * x - 2.0;
}

static int setup(share *s, char *err, size_t errlen)
{
    if (!(s->sys->load_mass_kg > 0.0))
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT, "needs a [load]");
    s->weight_n = s->sys->load_mass_kg * CHUTE_G0;
    return CHUTE_OK;
}

static int s_create(const chute_host *host, const chute_system *sys, const void *config,
                    void **self, char *err, size_t errlen)
{
    (void)config;
    double root, t, p;
    if (chute_solve_newton(square_less_two, NULL, 0.0, 2.0, 1.0, 1e-14, 1e-14, 50, &root, err,
                           errlen) != CHUTE_OK ||
        fabs(root - sqrt(2.0)) > 1e-12 || !(chute_atmosphere_ussa1976(0.0, &t, &p) > 1.2) ||
        fabs(t - 288.15) > 1e-9)
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT, "libchuteperf's 1.3 functions fail");
    share *s = calloc(1, sizeof *s);
    if (!s)
        return chute_refuse(err, errlen, CHUTE_ERR_MEMORY, "out of memory");
    s->host = host;
    s->sys = sys;
    int rc = setup(s, err, errlen);
    chute_result_decl d = {.hdr = CHUTE_ABI_HEADER(chute_result_decl), .name = "load_share",
                           .dim = CHUTE_DIM_NONE, .help = "F_o / (W_b)"};
    chute_result_decl u = {.hdr = CHUTE_ABI_HEADER(chute_result_decl), .name = "updates",
                           .dim = CHUTE_DIM_NONE, .help = "updates of this instance, plus one"};
    if (rc == CHUTE_OK && ((s->h_share = host->declare_result(host->ctx, &d, err, errlen)) < 0 ||
                           (s->h_updates = host->declare_result(host->ctx, &u, err, errlen)) < 0))
        rc = CHUTE_ERR_INPUT;
    if (rc != CHUTE_OK) {
        free(s);
        return rc;
    }
    *self = s;
    return CHUTE_OK;
}

static int s_update(void *self, char *err, size_t errlen)
{
    share *s = self;
    s->updates += 1.0;
    return setup(s, err, errlen);
}

static int s_run(void *self, chute_state *st, char *err, size_t errlen)
{
    (void)err;
    (void)errlen;
    const share *s = self;
    s->host->set_result(s->host->ctx, s->h_share, st->f_o_n / s->weight_n);
    s->host->set_result(s->host->ctx, s->h_updates, s->updates + 1.0);
    return CHUTE_OK;
}

static void s_destroy(void *self)
{
    free(self);
}

CHUTE_FIXED_CONTRACT(s_contract, CHUTE_PHASE_BIT(CHUTE_PHASE_OPEN), CHUTE_PHASE_OPEN,
                     CHUTE_HAVE_F_O, 0)

CHUTE_PLUGIN_DEFINE(.id = "load_share", .summary = "test: F_o over the load's weight (ABI 1.3)",
                    .params = params, .config_size = 0, .create = s_create, .run = s_run,
                    .destroy = s_destroy, .contract = s_contract, .update = s_update);
