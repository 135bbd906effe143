/* A plugin file with no entry symbol of its own that links a library which
 * has one: dlsym on the plugin's handle finds the library's.  The host must
 * refuse it, since what it would check and call is not the file it was asked
 * to load.  Compiled twice: -DENTRY_DEP_LIBRARY for the library, without it
 * for the plugin. */
#include <chuteperf/plugin.h>

#include <stddef.h>

CHUTE_EXPORT int entry_dep_marker(void);

#ifdef ENTRY_DEP_LIBRARY

static int d_create(const chute_host *host, const chute_system *sys, const void *config,
                    void **self, char *err, size_t errlen)
{
    (void)host, (void)sys, (void)config, (void)err, (void)errlen;
    *self = NULL;
    return CHUTE_OK;
}

static int d_run(void *self, chute_state *st, char *err, size_t errlen)
{
    (void)self, (void)st, (void)err, (void)errlen;
    return CHUTE_OK;
}

static void d_destroy(void *self)
{
    (void)self;
}

static const chute_param d_params[] = {CHUTE_PARAM_END};

/* Valid in every field, and named like the plugin file: only where it is
 * defined is wrong. */
CHUTE_EXPORT const chute_plugin chute_plugin_entry_v1 = {
    .hdr = CHUTE_ABI_HEADER(chute_plugin), .id = "entry_in_dep",
    .summary = "an entry defined by a dependency", .params = d_params, .config_size = 0,
    .create = d_create, .run = d_run, .destroy = d_destroy};

int entry_dep_marker(void)
{
    return 1;
}

#else

/* A use of the library, so that the plugin needs it whatever --as-needed. */
CHUTE_EXPORT int entry_in_dep_uses(void);
int entry_in_dep_uses(void)
{
    return entry_dep_marker();
}

#endif
