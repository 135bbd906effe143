/* The ground of the loader (loader_core.c): the built-in stages and the
 * ids a plugin may take.  loader.h has them for its users. */
#ifndef CHUTEPERF_LOADER_CORE_H
#define CHUTEPERF_LOADER_CORE_H

#include "chuteperf/plugin.h"

#include <stddef.h>

typedef struct loader loader;

/* 1 if id is a valid method id ([a-z0-9_]{1,64}). */
int loader_valid_id(const char *id);

/* 1 if id is a name the host keeps for a section of its own ([load],
 * [canopy], ...): no plugin may take it.  The system model's host sections
 * are each one of these (tests/unit/loader.c checks it). */
int loader_reserved_id(const char *id);

/* Built-in stages. */
size_t loader_builtin_count(void);
const chute_plugin *loader_builtin(size_t i);

#endif
