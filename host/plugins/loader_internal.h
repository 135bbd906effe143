/* What the loader's files share (plugins/README.md): a mapped object's
 * segments, the loader itself, and the checks and the trust rules that
 * loader.c calls.  Internal to plugins/. */
#ifndef CHUTEPERF_LOADER_INTERNAL_H
#define CHUTEPERF_LOADER_INTERNAL_H

#include "plugins/loader.h"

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

/* ---- The checks of what a plugin hands the host (checks.c) -------------- */

/* s quoted into a message: at most 40 bytes, anything but printable ASCII
 * as \xNN. */
const char *loader_show(char *buf, size_t len, const char *s);
/* Replaces, in place, what is not fit to print by '?'. */
void clean_text(char *s);
/* The segments of the object `lm`. */
int object_map(const struct link_map *lm, objmap *m);
/* Why the string s cannot be read in m (NULL when it can). */
const char *string_problem(const objmap *m, const char *s);
/* The major this host's, the minor not newer, the size at least the
 * frozen size of the minor the struct declares. */
int check_header_sized(const chute_abi_header *h, const char *what,
                       const char *structure, abi_struct which, char *err, size_t errlen);
/* A plugin struct's fields, every pointer checked against m (NULL: the
 * host's own). */
int loader_check_one(const chute_plugin *p, const objmap *m, const char *what, char *err,
                 size_t errlen);
/* The entry symbol at addr: the object's own, a data object of at least
 * min_size bytes, aligned, inside a readable segment of m. */
int check_entry_symbol(const void *addr, const char *name, const struct link_map *lm,
                       const objmap *m, size_t min_size, size_t align, size_t *size,
                       const char *what, char *err, size_t errlen);
/* A canopy module's entry struct, its strings and constants. */
int check_canopy_entry(const void *entry, const objmap *m, const char *what, char *err,
                       size_t errlen);

/* ---- The search path's files (search.c) --------------------------------- */

const char *base_name(const char *path);
/* A plugin file before it is opened: 0 trusted (its stat in *st), 1 absent,
 * -1 otherwise; why says which. */
int check_file(const char *path, struct stat *st, char *why, size_t len);
/* A search directory: 0 to search it, 1 to pass it over silently, -1 with
 * the reason. */
int check_dir(const char *dir, char *why, size_t len);
/* The file <dir>/<id><suffix> of the first search directory that has it:
 * 1 with its path, -1 with the reason it is refused, 0 when none has it. */
int search_dirs(loader *ld, const char *id, const char *suffix, char *path, size_t len,
                char *err, size_t errlen);

#endif
