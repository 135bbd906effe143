/* A stage of ABI 1.5, built against the verbatim 1.5 headers of
 * tests/abi/1.5, using what 1.5 appended: a contract that says which host
 * inputs it does not read and which it replaces, the launch speed it used
 * (chute_state.v0_used_ms), and notes on its parameters.
 *
 * `own_speed` stands at release, as a free fall does: the chain deploys at
 * its `speed`, not at the case's launch speed, which it neither reads nor
 * needs ([conditions] speeds may be left out; given, it is warned about),
 * and the report's V_o shows its speed.  Its notes say when `speed_note`
 * is required and give typical values with their sources. */
#include <chuteperf/physics.h>
#include <chuteperf/plugin.h>
#include <chuteperf/stage.h>

#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#if CHUTE_ABI_MINOR != 5
#error "plugin_1_5.c must be built against tests/abi/1.5"
#endif

typedef struct own_config {
    double speed_ms;
    double spare;
} own_config;

static const chute_param params[] = {
    {"speed", "the speed the chain deploys at, in place of the case's launch speed",
     CHUTE_PARAM_REAL, CHUTE_DIM_SPEED, CHUTE_PARAM_REQUIRED, 1, 500, 0, NULL,
     offsetof(own_config, speed_ms)},
    {"spare", "a key the notes say becomes required with another", CHUTE_PARAM_REAL,
     CHUTE_DIM_LENGTH, CHUTE_PARAM_OPTIONAL, 0, 100, 0, NULL, offsetof(own_config, spare)},
    CHUTE_PARAM_END};

static const chute_param_note notes[] = {
    {"speed", NULL, "130 ft/s", "the ABI 1.5 test stage"},
    {"spare", "speed = 200 ft/s or more", "2 ft", "the ABI 1.5 test stage"},
    CHUTE_NOTE_END};

typedef struct own {
    const own_config *cfg;
} own;

static int o_create(const chute_host *host, const chute_system *sys, const void *config,
                    void **self, char *err, size_t errlen)
{
    (void)host;
    (void)sys;
    own *s = calloc(1, sizeof *s);
    if (!s)
        return chute_refuse(err, errlen, CHUTE_ERR_MEMORY, "out of memory");
    s->cfg = config;
    *self = s;
    return CHUTE_OK;
}

static int o_run(void *self, chute_state *st, char *err, size_t errlen)
{
    (void)err;
    (void)errlen;
    const own *s = self;
    double v = s->cfg->speed_ms;
    st->v_load_ms = st->v_pack_ms = st->v_deploy_ms = v;
    st->v0_used_ms = v;
    chute_record_event(st, "own speed", st->t_s, v, v, NAN);
    return CHUTE_OK;
}

static void o_destroy(void *self)
{
    free(self);
}

CHUTE_FIXED_CONTRACT_INPUTS(o_contract,
                            /* accepts */ CHUTE_PHASE_BIT(CHUTE_PHASE_RELEASED),
                            /* leaves */ CHUTE_PHASE_RELEASED,
                            /* needs */ 0,
                            /* provides */ 0,
                            /* ignores */ CHUTE_INPUT_SPEED | CHUTE_INPUT_K_FACTOR,
                            /* replaces */ CHUTE_INPUT_SPEED)

CHUTE_PLUGIN_DEFINE(.id = "own_speed",
                    .summary = "ABI 1.5 test stage: the chain deploys at a speed of its own",
                    .params = params, .config_size = sizeof(own_config), .create = o_create,
                    .run = o_run, .destroy = o_destroy, .contract = o_contract,
                    .notes = notes);
