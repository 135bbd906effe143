/* chuteperf plugin ABI: a stage's life, callback by callback, and the
 * helper that writes its create, update and destroy.  Included by
 * <chuteperf/plugin.h>.
 *
 * Lifetime and threads, callback by callback:
 *   - the host dlopen()s the plugin and checks, before it touches anything
 *     else, the entry symbol's size and its header, then every pointer the
 *     struct holds (inside the plugin's own segments), the strings and the
 *     parameter table;
 *   - for every system file that names the method in its chain, the host
 *     parses and converts the method's INI section into a config struct of
 *     `config_size` bytes (laid out as the parameter table's offsets say),
 *     then calls `create` once, then `contract` once (where given).  Both
 *     may read the system and the config, which live until `destroy`;
 *     `create` may allocate, log, and declare results: it is the place for
 *     all work that depends only on the system;
 *   - `update` (ABI 1.3, where given) is called between two cases whose
 *     values of the system and the config a Monte Carlo sample changed in
 *     place: it recomputes what create derived from them, allocating
 *     nothing and calling no host service;
 *   - `run` is called once per case with the state the host built; it may
 *     read the system, its own instance, the case conditions, and read and
 *     advance the rest of the state; it must not allocate, print, log, or
 *     keep a pointer into the state past its return.  It is called from one
 *     thread at a time for a given instance;
 *   - `destroy` is called once per successful `create`.  The host never
 *     unloads a plugin while an instance of it lives.
 *
 * Units: everything crossing the boundary is SI (m, kg, s, N, Pa, kg/m^3).
 *
 * The helper.  Most stages derive their instance from the system and the
 * config alone, in create and again in update, so the two share one setup
 * function, and destroy frees what create allocated.  The helper writes
 * those three callbacks around the setup:
 *
 *     typedef struct sail {
 *         chute_stage stage;  (first: the host, the system, the config)
 *         double duration_s;
 *     } sail;
 *     static int sail_setup(sail *s, const chute_host *host, char *err, size_t errlen);
 *     CHUTE_STAGE_LIFECYCLE(sail, sail, sail_setup)
 *     CHUTE_PLUGIN_DEFINE(..., CHUTE_STAGE_CALLBACKS(sail), .run = sail_run, ...);
 *
 * sail_create allocates the instance zeroed, fills its chute_stage, calls
 * the setup with the host and frees the instance when the setup fails;
 * sail_update calls the setup with host NULL (no service may be called
 * then: CHUTE_REFUSE_KEY(host, key) skips it); sail_destroy frees it.  It is
 * all in this header, static to the plugin: libchuteperf has no symbol for
 * it, so a plugin that uses it loads in any host of its minor. */
#include "chuteperf/plugin.h"

#ifndef CHUTEPERF_SDK_LIFECYCLE_H
#define CHUTEPERF_SDK_LIFECYCLE_H

#include "chuteperf/physics.h" /* chute_workspace */

#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

/* What the helper keeps of create's arguments, at the head of the instance
 * (its first member, named `stage`). */
typedef struct chute_stage {
    const chute_host *host;     /* create's: valid until destroy */
    const chute_system *sys;    /* the system, valid until destroy */
    const void *config;         /* the config the parameter table filled */
    chute_workspace *ws;        /* with CHUTE_STAGE_WORKSPACE: libchuteperf's
                                   numerics (chute_workspace_new); else NULL */
} chute_stage;

/* Flags of CHUTE_STAGE_LIFECYCLE_EX. */
#define CHUTE_STAGE_WORKSPACE 1u /* allocate the instance's chute_workspace */

/* The helper's parts, for its macros: an instance of `size` bytes that
 * begins with a chute_stage, and its release (free_ first calls `release`,
 * where not NULL, for what the stage allocated itself). */
static inline int chute_stage_new_(size_t size, unsigned flags, const chute_host *host,
                                   const chute_system *sys, const void *config,
                                   chute_stage **out, char *err, size_t errlen)
{
    chute_stage *st = calloc(1, size);
    if (!st || ((flags & CHUTE_STAGE_WORKSPACE) && !(st->ws = chute_workspace_new()))) {
        free(st);
        snprintf(err, errlen, "out of memory");
        return CHUTE_ERR_MEMORY;
    }
    st->host = host;
    st->sys = sys;
    st->config = config;
    *out = st;
    return CHUTE_OK;
}

static inline void chute_stage_free_(chute_stage *st, void (*release)(void *self))
{
    if (!st)
        return;
    if (release)
        release(st);
    chute_workspace_free(st->ws);
    free(st);
}

#if defined(__GNUC__)
#define CHUTE_MAYBE_UNUSED_ __attribute__((unused))
#else
#define CHUTE_MAYBE_UNUSED_
#endif

/* CHUTE_STAGE_LIFECYCLE_EX(prefix, type, setup, flags, release) defines
 * prefix_create, prefix_destroy and (from ABI 1.3) prefix_update for an
 * instance of `type`, whose first member is `chute_stage stage`:
 *   - setup: int setup(type *s, const chute_host *host, char *err, size_t
 *     errlen), the checks and what is derived from s->stage.sys and
 *     s->stage.config; host NULL when called from update;
 *   - flags: 0 or CHUTE_STAGE_WORKSPACE;
 *   - release: void release(void *self), what destroy (and a create whose
 *     setup failed) frees besides the workspace and the instance, or NULL. */
#define CHUTE_STAGE_CREATE_DESTROY_(prefix, type, setup, flags, release)               \
    static int prefix##_create(const chute_host *host, const chute_system *sys,          \
                               const void *config, void **self, char *err,               \
                               size_t errlen)                                            \
    {                                                                                    \
        _Static_assert(offsetof(type, stage) == 0, #type " begins with its chute_stage"); \
        chute_stage *st_;                                                                \
        int rc_ = chute_stage_new_(sizeof(type), (flags), host, sys, config, &st_, err,  \
                                   errlen);                                              \
        if (rc_ != CHUTE_OK)                                                             \
            return rc_;                                                                  \
        if ((rc_ = (setup)((type *)st_, host, err, errlen)) != CHUTE_OK) {               \
            chute_stage_free_(st_, (release));                                           \
            return rc_;                                                                  \
        }                                                                                \
        *self = st_;                                                                     \
        return CHUTE_OK;                                                                 \
    }                                                                                    \
    static void prefix##_destroy(void *self)                                             \
    {                                                                                    \
        chute_stage_free_((chute_stage *)self, (release));                               \
    }

#if CHUTE_TARGET_MINOR >= 3
#define CHUTE_STAGE_LIFECYCLE_EX(prefix, type, setup, flags, release)                  \
    CHUTE_STAGE_CREATE_DESTROY_(prefix, type, setup, flags, release)                   \
    CHUTE_MAYBE_UNUSED_ static int prefix##_update(void *self, char *err, size_t errlen) \
    {                                                                                    \
        return (setup)((type *)self, NULL, err, errlen);                                 \
    }
/* The designated initializers of CHUTE_PLUGIN_DEFINE for the three. */
#define CHUTE_STAGE_CALLBACKS(prefix)                                                   \
    .create = prefix##_create, .update = prefix##_update, .destroy = prefix##_destroy
#else
#define CHUTE_STAGE_LIFECYCLE_EX(prefix, type, setup, flags, release)                  \
    CHUTE_STAGE_CREATE_DESTROY_(prefix, type, setup, flags, release)
#define CHUTE_STAGE_CALLBACKS(prefix) .create = prefix##_create, .destroy = prefix##_destroy
#endif

/* The common case: no workspace, nothing of the stage's own to free. */
#define CHUTE_STAGE_LIFECYCLE(prefix, type, setup)                                     \
    CHUTE_STAGE_LIFECYCLE_EX(prefix, type, setup, 0, NULL)

#endif /* CHUTEPERF_SDK_LIFECYCLE_H */
