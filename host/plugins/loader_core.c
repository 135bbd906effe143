/* The ground of the loader: the built-in stages, and the ids a plugin may
 * take (none of the host's own sections). */
#include "plugins/loader_core_internal.h"

#include "stages/builtin.h"

#include <string.h>

static const chute_plugin *const builtins[] = {&builtin_line_deployment, &builtin_inflation,
                                              &builtin_descent};
#define N_BUILTINS (sizeof builtins / sizeof builtins[0])

size_t loader_builtin_count(void)
{
    return N_BUILTINS;
}

const chute_plugin *loader_builtin(size_t i)
{
    return i < N_BUILTINS ? builtins[i] : NULL;
}

const chute_plugin *loader_find_builtin(const char *id)
{
    for (size_t i = 0; i < N_BUILTINS; i++)
        if (strcmp(builtins[i]->id, id) == 0)
            return builtins[i];
    return NULL;
}

int loader_valid_id(const char *id)
{
    size_t n = 0;
    for (const char *c = id; *c; c++, n++)
        if (!((*c >= 'a' && *c <= 'z') || (*c >= '0' && *c <= '9') || *c == '_'))
            return 0;
    return n >= 1 && n <= 64;
}

/* The host's own sections (system/config_tables.c's host tables): no plugin may
 * take one of their names. */
static const char *const reserved_ids[] = {"atmosphere", "canopy", "conditions", "dispersion",
                                           "lines",      "load",   "strength",   "system",
                                           "wind",       NULL};

int loader_reserved_id(const char *id)
{
    for (size_t i = 0; reserved_ids[i]; i++)
        if (strcmp(reserved_ids[i], id) == 0)
            return 1;
    return 0;
}
