/* A plugin of ABI 1.1 that uses what 1.1 appended: the contract callback,
 * declared results (a force on a member, with its margin, and a
 * dimensionless ratio), the key a refusal is about, a list of any length.
 * Built twice: `load_cell`, and `load_cell_twin` (-DTWIN), which declares
 * the same result name, for the test that two stages may not.
 *
 * `load_cell` stands after the canopy opens: the drogue bridle carries
 * `share` of F_o (its declared load, on the member `drogue_bridle`, whose
 * strength is [strength] drogue_bridle_strength), and it reports the
 * ratio t_f / t_o. */
#include <chuteperf/plugin.h>
#include <chuteperf/stage.h>

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

#ifdef TWIN
#define ID "load_cell_twin"
#else
#define ID "load_cell"
#endif

typedef struct cell_config {
    double share;
    chute_list weights; /* 1.1: any number of values, in the host's storage */
} cell_config;

static const chute_param params[] = {
    {"share", "the share of F_o the drogue bridle carries", CHUTE_PARAM_REAL, CHUTE_DIM_NONE,
     CHUTE_PARAM_DEFAULT, 0, 1, 0.5, NULL, offsetof(cell_config, share)},
    {"weights", "weights whose count is reported (a list of any length)", CHUTE_PARAM_LIST,
     CHUTE_DIM_NONE, CHUTE_PARAM_OPTIONAL, 0, 1e6, 0, NULL, offsetof(cell_config, weights)},
    CHUTE_PARAM_END};

typedef struct cell {
    const chute_host *host;
    double share;
    int force, ratio, count; /* the handles of the declared results */
    double n_weights;
} cell;

static int c_create(const chute_host *host, const chute_system *sys, const void *config,
                    void **self, char *err, size_t errlen)
{
    (void)sys;
    const cell_config *c = config;
    if (c->share > 0.9) {
        host->refuse_key(host->ctx, "share");
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT,
                            "a share of %g is more than a bridle carries", c->share);
    }
    cell *s = calloc(1, sizeof *s);
    if (!s)
        return chute_refuse(err, errlen, CHUTE_ERR_MEMORY, "out of memory");
    s->host = host;
    s->share = c->share;
    s->n_weights = c->weights.n;
    chute_result_decl force = {.hdr = CHUTE_ABI_HEADER(chute_result_decl),
                               .name = "f_drogue",
                               .symbol = "F_drogue",
                               .dim = CHUTE_DIM_FORCE,
                               .help = "load on the drogue bridle: share x F_o",
                               .member = CHUTE_MEMBER_OTHER,
                               .member_name = "drogue_bridle"};
    chute_result_decl ratio = {.hdr = CHUTE_ABI_HEADER(chute_result_decl),
                               .name = "fill_share",
                               .dim = CHUTE_DIM_NONE,
                               .help = "t_f / t_o"};
    chute_result_decl count = {.hdr = CHUTE_ABI_HEADER(chute_result_decl),
                               .name = "weight_count",
                               .dim = CHUTE_DIM_NONE,
                               .help = "how many weights the list gives"};
    if ((s->force = host->declare_result(host->ctx, &force, err, errlen)) < 0 ||
        (s->ratio = host->declare_result(host->ctx, &ratio, err, errlen)) < 0 ||
        (s->count = host->declare_result(host->ctx, &count, err, errlen)) < 0) {
        free(s);
        return CHUTE_ERR_INPUT;
    }
    *self = s;
    return CHUTE_OK;
}

static int c_run(void *self, chute_state *st, char *err, size_t errlen)
{
    (void)err;
    (void)errlen;
    const cell *s = self;
    s->host->set_result(s->host->ctx, s->force, s->share * st->f_o_n);
    s->host->set_result(s->host->ctx, s->ratio, st->t_f_s / st->t_o_s);
    if (s->n_weights > 0)
        s->host->set_result(s->host->ctx, s->count, s->n_weights);
    chute_record_event(st, "drogue bridle loaded", st->t_s, NAN, NAN, s->share * st->f_o_n);
    return CHUTE_OK;
}

static int c_contract(void *self, chute_contract *out)
{
    (void)self;
    out->accepts = CHUTE_PHASE_BIT(CHUTE_PHASE_OPEN);
    out->leaves = CHUTE_PHASE_OPEN;
    out->needs = CHUTE_HAVE_F_O | CHUTE_HAVE_T_F | CHUTE_HAVE_T_O;
    out->provides = 0;
    return CHUTE_OK;
}

static void c_destroy(void *self)
{
    free(self);
}

CHUTE_PLUGIN_DEFINE(.id = ID, .summary = "test: a declared load on the drogue bridle (ABI 1.1)",
                    .params = params, .config_size = sizeof(cell_config), .create = c_create,
                    .run = c_run, .destroy = c_destroy, .contract = c_contract);
