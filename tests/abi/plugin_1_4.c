/* A stage of ABI 1.4, built against the verbatim 1.4 headers of
 * tests/abi/1.4, using what 1.4 appended: the simulation callbacks, the
 * stage kit's chute_sim_distance, and a result of dimension angle.
 *
 * `sim_probe` stands at release.  In `run` it hands the two bodies over to
 * line deployment as a pilot chute would (the pack off the load), and
 * declares the path angle at release, an angle.  In `simulate`, with
 * mode = free, the two bodies fly apart for `duration`, without drag and
 * the pack thrown up at `throw_speed`: the verification of the equations of
 * motion by the energy they keep (tests/unit/simulate_verification.c); with mode =
 * deploy, it ends at once, and line deployment follows. */
#include <chuteperf/physics.h>
#include <chuteperf/plugin.h>
#include <chuteperf/stage.h>

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

#if CHUTE_ABI_MINOR != 4
#error "plugin_1_4.c must be built against tests/abi/1.4"
#endif

enum { MODE_FREE = 0, MODE_DEPLOY = 1 };

typedef struct probe_config {
    int mode;
    double duration_s;
    double throw_ms;
} probe_config;

static const char *const modes[] = {"free", "deploy", NULL};

static const chute_param params[] = {
    {"mode", "free: the two bodies fly apart without drag for `duration`; deploy: the pack "
             "leaves the load at once, for line deployment",
     CHUTE_PARAM_ENUM, CHUTE_DIM_NONE, CHUTE_PARAM_DEFAULT, 0, 1, MODE_DEPLOY, modes,
     offsetof(probe_config, mode)},
    {"duration", "free: how long the bodies fly", CHUTE_PARAM_REAL, CHUTE_DIM_TIME,
     CHUTE_PARAM_DEFAULT, 0.01, 1000, 10, NULL, offsetof(probe_config, duration_s)},
    {"throw_speed", "free: the pack's speed upward at release", CHUTE_PARAM_REAL,
     CHUTE_DIM_SPEED, CHUTE_PARAM_DEFAULT, 0, 100, 10, NULL, offsetof(probe_config, throw_ms)},
    CHUTE_PARAM_END};

typedef struct probe {
    const chute_host *host;
    const chute_system *sys;
    const probe_config *cfg;
    int h_angle;
} probe;

static int p_create(const chute_host *host, const chute_system *sys, const void *config,
                    void **self, char *err, size_t errlen)
{
    if (!(sys->load_mass_kg > 0.0))
        return chute_refuse(err, errlen, CHUTE_ERR_INPUT, "needs a [load]");
    probe *s = calloc(1, sizeof *s);
    if (!s)
        return chute_refuse(err, errlen, CHUTE_ERR_MEMORY, "out of memory");
    s->host = host;
    s->sys = sys;
    s->cfg = config;
    chute_result_decl d = {.hdr = CHUTE_ABI_HEADER(chute_result_decl),
                           .name = "release_path_angle",
                           .symbol = "gamma",
                           .dim = CHUTE_DIM_ANGLE,
                           .help = "the path's angle below the horizontal at release"};
    s->h_angle = host->declare_result(host->ctx, &d, err, errlen);
    if (s->h_angle < 0) {
        free(s);
        return CHUTE_ERR_INPUT;
    }
    *self = s;
    return CHUTE_OK;
}

static int p_run(void *self, chute_state *st, char *err, size_t errlen)
{
    (void)err;
    (void)errlen;
    const probe *s = self;
    const chute_system *sys = s->sys;
    st->pack_drag_area_m2 = sys->pack_drag_area_m2;
    st->pack_mass_kg = sys->parachute_mass_kg;
    st->primary_drag_area_m2 = sys->load_drag_area_m2;
    st->primary_mass_kg = sys->load_mass_kg;
    st->phase = CHUTE_PHASE_DEPLOYING;
    s->host->set_result(s->host->ctx, s->h_angle, sys->path_angle_rad); /* 0 allowed */
    return CHUTE_OK;
}

static void p_destroy(void *self)
{
    free(self);
}

static int p_contract(void *self, chute_contract *out)
{
    (void)self;
    out->accepts = CHUTE_PHASE_BIT(CHUTE_PHASE_RELEASED);
    out->leaves = CHUTE_PHASE_DEPLOYING;
    out->needs = 0;
    out->provides = 0;
    return CHUTE_OK;
}

static int p_sim_begin(void *self, const chute_state *st, chute_sim_point *p, char *err,
                       size_t errlen)
{
    (void)st;
    (void)err;
    (void)errlen;
    const probe *s = self;
    if (s->cfg->mode == MODE_FREE)
        p->pack.vz_ms += s->cfg->throw_ms;
    return CHUTE_OK;
}

static int p_sim_bodies(void *self, const chute_sim_point *p, chute_sim_bodies *b, char *err,
                        size_t errlen)
{
    (void)err;
    (void)errlen;
    const probe *s = self;
    b->link = s->cfg->mode == MODE_FREE ? CHUTE_SIM_APART : CHUTE_SIM_TOGETHER;
    b->load_mass_kg = s->sys->load_mass_kg;
    b->pack_mass_kg = s->sys->parachute_mass_kg;
    if (s->cfg->mode == MODE_FREE) {
        b->event = p->t_stage_s - s->cfg->duration_s;
        b->event_name = chute_sim_distance(p) >= 0.0 ? "free flight over" : "?";
    } else {
        b->load_drag_area_m2 = s->sys->load_drag_area_m2;
        b->event = p->t_stage_s; /* at once */
        b->event_name = "the pack off the load";
    }
    return CHUTE_OK;
}

static const chute_simulation p_simulation = {.hdr = CHUTE_ABI_HEADER(chute_simulation),
                                              .begin = p_sim_begin,
                                              .bodies = p_sim_bodies};

CHUTE_PLUGIN_DEFINE(.id = "sim_probe",
                    .summary = "ABI 1.4 test stage: the simulation's callbacks and an angle",
                    .params = params, .config_size = sizeof(probe_config), .create = p_create,
                    .run = p_run, .destroy = p_destroy, .contract = p_contract,
                    .simulation = &p_simulation);
