/* What the loader's files share (plugins/README.md): a mapped object's
 * segments, the loader itself, and the built-in stage of an id.  Internal
 * to plugins/. */
#ifndef CHUTEPERF_LOADER_CORE_INTERNAL_H
#define CHUTEPERF_LOADER_CORE_INTERNAL_H

#include "plugins/loader_core.h"

#include "plugins/abi.h"
#include "plugins/canopy.h"

#include <link.h>
#include <stddef.h>
#include <stdint.h>
#include <sys/stat.h>

/* Loadable segments of one object; a real one has four or five. */
#define MAX_SEGMENTS 32

#define CANOPY_SYMBOL "chute_canopy_entry_v1"
#define CANOPY_SUFFIX ".canopy.so"

typedef struct segment {
    uintptr_t start, end;
    int readable, executable;
} segment;

/* The loadable segments of one dlopen()ed object, as mapped. */
typedef struct objmap {
    segment seg[MAX_SEGMENTS];
    size_t n;
} objmap;

typedef struct loaded {
    char id[72];
    char *path;
    void *handle;
    const chute_plugin *p; /* the host's copy of the entry (plugin_copy) */
    objmap map; /* its segments, for the text it hands the host later */
} loaded;

/* A canopy module loaded from a file, as the host's other canopy types are
 * described (canopy.h). */
typedef struct loaded_canopy {
    char *path;
    void *handle;
    canopy_module module;
} loaded_canopy;

struct loader {
    char **dirs;
    size_t n_dirs;
    loaded *items;
    size_t n_items, cap_items;
    loaded_canopy *canopies;
    size_t n_canopies, cap_canopies;
    _Atomic size_t live; /* instances of its methods not yet destroyed (a Monte Carlo
                            thread may create and destroy them) */
    char suggestion[72];
    objmap library; /* libchuteperf's segments: its helpers record events too */
    int library_mapped;
};

/* The built-in stage with this id, or NULL. */
const chute_plugin *loader_find_builtin(const char *id);

#endif
