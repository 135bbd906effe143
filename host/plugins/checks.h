/* The checks of what a plugin hands the host (checks.c), for loader.c and
 * search.c.  Internal to plugins/. */
#ifndef CHUTEPERF_CHECKS_H
#define CHUTEPERF_CHECKS_H

#include "plugins/loader_core_internal.h"

#include "plugins/abi.h"

#include <link.h>
#include <stddef.h>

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

#endif
