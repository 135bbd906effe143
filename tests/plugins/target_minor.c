/* A plugin built with today's SDK for a host of the minor before (its
 * header declares 1.(N-1), as the CHUTE_TARGET_MINOR of issue 25 would
 * make it) that calls a function of the newest minor all the same: its
 * file records libchuteperf's newest version, which a host of the older
 * minor does not have.  tests/unit/abi_past_host.c: such a host refuses it by
 * name ("needs plugin ABI 1.N"), where the dynamic linker would say
 * "version `CHUTEPERF_1.N' not found"; today's host loads it. */
#include <chuteperf/plugin.h>
#include <chuteperf/stage.h>

#include <stdlib.h>

#if CHUTE_ABI_MINOR != 6
#error "target_minor.c calls a function of 1.6 and declares 1.5: move both to the new minor"
#endif

typedef struct tm_self {
    double restitution;
} tm_self;

static const chute_param tm_params[] = {CHUTE_PARAM_END};

static int tm_create(const chute_host *host, const chute_system *sys, const void *config,
                     void **self, char *err, size_t errlen)
{
    (void)host, (void)sys, (void)config;
    tm_self *s = malloc(sizeof *s);
    if (!s)
        return chute_refuse(err, errlen, CHUTE_ERR_MEMORY, "out of memory");
    s->restitution = chute_line_restitution(0.1); /* ABI 1.6 */
    *self = s;
    return CHUTE_OK;
}

static int tm_run(void *self, chute_state *st, char *err, size_t errlen)
{
    (void)self, (void)st, (void)err, (void)errlen;
    return CHUTE_OK;
}

static void tm_destroy(void *self)
{
    free(self);
}

/* Written out rather than by CHUTE_PLUGIN_DEFINE, whose header is today's. */
CHUTE_EXPORT const chute_plugin CHUTE_PLUGIN_ENTRY = {
    .hdr = {CHUTE_ABI_MAJOR, CHUTE_ABI_MINOR - 1, (uint32_t)sizeof(chute_plugin)},
    .id = "target_minor",
    .summary = "declares the minor before today's and calls a function of today's",
    .params = tm_params,
    .config_size = 0,
    .create = tm_create,
    .run = tm_run,
    .destroy = tm_destroy};
