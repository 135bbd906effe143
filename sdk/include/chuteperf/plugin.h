/* chuteperf plugin ABI, version 1.6.
 *
 * The one header a plugin includes.  A deployment-method plugin is a shared
 * object that exports one data symbol, `chute_plugin_entry_v1`, declared
 * with CHUTE_PLUGIN_DEFINE.  The smallest working one holds the case at
 * line stretch for a while before the canopy fills (the speeds kept: the
 * load's drag over a short hold neglected; the example `sail` counts it):
 *   cc -shared -fPIC hold.c -o hold.so $(pkg-config --cflags --libs chuteperf-sdk)
 *
 * BEGIN EXAMPLE hold.c
#include <chuteperf/plugin.h>

typedef struct hold_config { double duration_s; } hold_config;
static const chute_param params[] = {
    {"duration", "time from line stretch until the canopy starts to fill", CHUTE_PARAM_REAL,
     CHUTE_DIM_TIME, CHUTE_PARAM_DEFAULT, 0, 10, 0.2, NULL, offsetof(hold_config, duration_s)},
    CHUTE_PARAM_END};

typedef struct hold { chute_stage stage; double duration_s; } hold;
static int hold_setup(hold *s, const chute_host *host, char *err, size_t errlen)
{
    (void)host, (void)err, (void)errlen;
    s->duration_s = ((const hold_config *)s->stage.config)->duration_s;
    return CHUTE_OK;
}
CHUTE_STAGE_LIFECYCLE(hold, hold, hold_setup)

static int hold_run(void *self, chute_state *st, char *err, size_t errlen)
{
    (void)err, (void)errlen;
    st->t_s += ((const hold *)self)->duration_s;
    return CHUTE_OK;
}
CHUTE_CONTRACT(hold_contract, .accepts = CHUTE_PHASE_BIT(CHUTE_PHASE_LINE_STRETCH),
               .leaves = CHUTE_PHASE_LINE_STRETCH)

CHUTE_PLUGIN_DEFINE(.id = "hold", .summary = "a hold at line stretch", .params = params,
                    .config_size = sizeof(hold_config), CHUTE_STAGE_CALLBACKS(hold),
                    .run = hold_run, .contract = hold_contract);
 * END EXAMPLE
 *
 * What each part is, one header per concern (all included here):
 *   chuteperf/abi.h        the version header of every boundary struct, the
 *                          status codes, CHUTE_TARGET_MINOR (a plugin for an
 *                          older host), deprecation
 *   chuteperf/params.h     the parameter table, notes on the parameters
 *   chuteperf/system.h     the system, as the host parsed it
 *   chuteperf/results.h    built-in and declared results, phases, contracts
 *   chuteperf/events.h     the events of a deployment
 *   chuteperf/state.h      the state of one case
 *   chuteperf/host.h       the host's services
 *   chuteperf/sim.h        a stage's part in `simulate` (ABI 1.4)
 *   chuteperf/canopy.h     canopy types' constants, canopy modules (ABI 1.2)
 *   chuteperf/lifecycle.h  when each callback is called and what it may do;
 *                          create, update and destroy written for you
 * and libchuteperf: the equations (chuteperf/physics.h) and the stage kit
 * (chuteperf/stage.h).  What each minor added: the project's docs/abi.md. */
#ifndef CHUTEPERF_PLUGIN_H
#define CHUTEPERF_PLUGIN_H

#define CHUTE_ABI_MAJOR 1
#define CHUTE_ABI_MINOR 6

#include "chuteperf/abi.h"
#include "chuteperf/params.h"
#include "chuteperf/canopy.h"
#include "chuteperf/system.h"
#include "chuteperf/results.h"
#include "chuteperf/events.h"
#include "chuteperf/state.h"
#include "chuteperf/host.h"
#include "chuteperf/sim.h"

/* Every callback returns a chute_status; on failure it writes a message into
 * err (at most errlen bytes, no trailing full stop, no stage name: the host
 * adds that, and ends and cleans the message itself). */
typedef struct chute_plugin {
    chute_abi_header hdr;
    const char *id;      /* [a-z0-9_]+; equals the file name without ".so" */
    const char *summary; /* one line, shown by `chuteperf list` */
    const chute_param *params; /* ended by CHUTE_PARAM_END; may be just the end */
    size_t config_size;  /* bytes of the config struct the params fill */
    /* Mandatory.  `config` holds the converted parameters; it and `system`
     * stay valid until destroy().  `*self` receives the instance. */
    int (*create)(const chute_host *host, const chute_system *system,
                  const void *config, void **self, char *err, size_t errlen);
    /* Mandatory.  Advance the state through this stage for one case. */
    int (*run)(void *self, chute_state *state, char *err, size_t errlen);
    /* Mandatory.  Free the instance. */
    void (*destroy)(void *self);
    /* ABI 1.1, optional.  Once, after create: the stage's contract (the host
     * fills the header); it may read its instance, and call no host service.
     * A status other than CHUTE_OK refuses the system.  Without it (a 1.0
     * plugin) the stage is taken as accepting the phase it finds, and checks
     * it itself; the stages after it are checked against the phase it
     * leaves as each case runs. */
    int (*contract)(void *self, chute_contract *out);
#if CHUTE_TARGET_MINOR >= 3
    /* ABI 1.3, optional.  Between two cases the host changed values of the
     * system and of this stage's config in place (a Monte Carlo sample's
     * draws), each within its parameter's range; the pointers create was
     * given are the same.  Recompute what create derived from them,
     * allocating nothing and calling no host service.  A status other than
     * CHUTE_OK fails the sample, with the reason in err.  Without it the
     * host creates the stage anew for each sample (slower, as correct). */
    int (*update)(void *self, char *err, size_t errlen);
#endif
#if CHUTE_TARGET_MINOR >= 4
    /* ABI 1.4, optional.  The stage's part in `simulate` (a struct of the
     * plugin's, with its own header).  Without it simulate refuses the
     * chain, saying which stage. */
    const chute_simulation *simulation;
#endif
    /* (A later minor appends its field after notes, in the first branch.) */
#if CHUTE_TARGET_MINOR >= 5
    /* ABI 1.5, optional.  Notes on the parameters, ended by CHUTE_NOTE_END. */
    const chute_param_note *notes;
} chute_plugin;
#else
} chute_plugin;
#endif

#define CHUTE_PLUGIN_SIZE_1_0 CHUTE_SIZE_THROUGH(chute_plugin, destroy)
#define CHUTE_PLUGIN_SIZE_1_1 CHUTE_SIZE_THROUGH(chute_plugin, contract)
#if CHUTE_TARGET_MINOR >= 3
#define CHUTE_PLUGIN_SIZE_1_3 CHUTE_SIZE_THROUGH(chute_plugin, update)
#endif
#if CHUTE_TARGET_MINOR >= 4
#define CHUTE_PLUGIN_SIZE_1_4 CHUTE_SIZE_THROUGH(chute_plugin, simulation)
#endif
#if CHUTE_TARGET_MINOR >= 5
#define CHUTE_PLUGIN_SIZE_1_5 CHUTE_SIZE_THROUGH(chute_plugin, notes)
#endif

/* The one symbol a plugin exports. */
#define CHUTE_PLUGIN_ENTRY chute_plugin_entry_v1

/* Declares the plugin: the only way to, so that fields appended in a later
 * minor start out NULL and the header is this one's (see the example). */
#define CHUTE_PLUGIN_DEFINE(...)                                                      \
    CHUTE_EXPORT const chute_plugin CHUTE_PLUGIN_ENTRY = {                            \
        .hdr = CHUTE_ABI_HEADER(chute_plugin), __VA_ARGS__}

/* The lifecycle helper, and through it libchuteperf's headers. */
#include "chuteperf/lifecycle.h"

#endif /* CHUTEPERF_PLUGIN_H */
