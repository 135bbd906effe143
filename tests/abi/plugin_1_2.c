/* A plugin and a canopy module of ABI 1.2, built against the verbatim 1.2
 * headers of tests/abi/1.2, using what 1.2 appended.
 *
 * `canopy_report` (-DSTAGE) stands after the canopy opens: a set of choices
 * (CHUTE_PARAM_CHOICES) says which of the canopy type's constants it
 * reports (chute_system.canopy, read once its size says it is there), and it
 * warns about the case (chute_host.case_warning) when F_o is above `limit`.
 * `abi_canopy_1_2` (-DMODULE) is a canopy module selecting Haak's Eqn 18. */
#include <chuteperf/plugin.h>
#include <chuteperf/stage.h>

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

#if CHUTE_ABI_MINOR != 2
#error "plugin_1_2.c must be built against tests/abi/1.2"
#endif

#ifdef MODULE
static const chute_canopy_constants constants = {
    .hdr = CHUTE_ABI_HEADER(chute_canopy_constants),
    .id = "abi_canopy_1_2",
    .fill_law = CHUTE_FILL_HAAK,
    .filling = &chute_filling_eqn18,
    .growth_exponent = {2.0, "test value"},
    .cx = {1.6, "test value"},
    .fill_constant = {NAN, "not given"},
    .cd0 = {0.75, "test value"},
    .reference_area = "S_o",
    .added_mass_coefficient = {NAN, "not given"},
    .projected_diameter_ratio = {NAN, "not given"},
};
CHUTE_CANOPY_DEFINE(.id = "abi_canopy_1_2", .summary = "test: a canopy module of ABI 1.2",
                    .constants = &constants);
#else
enum { REPORT_J, REPORT_CX };
static const char *const report_choices[] = {"growth_exponent", "cx", NULL};

typedef struct report_config {
    unsigned report;
    double limit_n;
} report_config;

static const chute_param params[] = {
    {"report", "the canopy type's constants to report", CHUTE_PARAM_CHOICES, CHUTE_DIM_NONE,
     CHUTE_PARAM_DEFAULT, 0, 0, 3, report_choices, offsetof(report_config, report)},
    {"limit", "an F_o above which the case is warned about", CHUTE_PARAM_REAL, CHUTE_DIM_FORCE,
     CHUTE_PARAM_DEFAULT, 0, 1e9, 1e9, NULL, offsetof(report_config, limit_n)},
    CHUTE_PARAM_END};

typedef struct report {
    const chute_host *host;
    double limit_n, j, cx;
    int h_j, h_cx;
} report;

static int r_create(const chute_host *host, const chute_system *sys, const void *config,
                    void **self, char *err, size_t errlen)
{
    const report_config *c = config;
    if (sys->hdr.size < CHUTE_SYSTEM_SIZE_1_2 || !sys->canopy)
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT, "the host gives no canopy constants");
    report *s = calloc(1, sizeof *s);
    if (!s)
        return chute_refuse(err, errlen, CHUTE_ERR_MEMORY, "out of memory");
    s->host = host;
    s->limit_n = c->limit_n;
    s->j = sys->canopy->growth_exponent.value;
    s->cx = sys->canopy->cx.value;
    s->h_j = s->h_cx = -1;
    chute_result_decl j = {.hdr = CHUTE_ABI_HEADER(chute_result_decl), .name = "canopy_j",
                           .dim = CHUTE_DIM_NONE, .help = "the canopy type's j"};
    chute_result_decl cx = {.hdr = CHUTE_ABI_HEADER(chute_result_decl), .name = "canopy_cx",
                            .dim = CHUTE_DIM_NONE, .help = "the canopy type's C_x"};
    if (((c->report & (1u << REPORT_J)) &&
         (s->h_j = host->declare_result(host->ctx, &j, err, errlen)) < 0) ||
        ((c->report & (1u << REPORT_CX)) &&
         (s->h_cx = host->declare_result(host->ctx, &cx, err, errlen)) < 0)) {
        free(s);
        return CHUTE_ERR_INPUT;
    }
    *self = s;
    return CHUTE_OK;
}

static int r_run(void *self, chute_state *st, char *err, size_t errlen)
{
    (void)err;
    (void)errlen;
    const report *s = self;
    if (s->h_j >= 0 && !isnan(s->j))
        s->host->set_result(s->host->ctx, s->h_j, s->j);
    if (s->h_cx >= 0 && !isnan(s->cx))
        s->host->set_result(s->host->ctx, s->h_cx, s->cx);
    if (st->f_o_n > s->limit_n)
        s->host->case_warning(s->host->ctx, "F_o is above the limit");
    return CHUTE_OK;
}

static void r_destroy(void *self)
{
    free(self);
}

CHUTE_FIXED_CONTRACT(r_contract, CHUTE_PHASE_BIT(CHUTE_PHASE_OPEN), CHUTE_PHASE_OPEN,
                     CHUTE_HAVE_F_O, 0)

CHUTE_PLUGIN_DEFINE(.id = "canopy_report", .summary = "test: a canopy type's constants (ABI 1.2)",
                    .params = params, .config_size = sizeof(report_config), .create = r_create,
                    .run = r_run, .destroy = r_destroy, .contract = r_contract);
#endif
