/* The search path's files (search.c), for loader.c.  Internal to
 * plugins/. */
#ifndef CHUTEPERF_SEARCH_H
#define CHUTEPERF_SEARCH_H

#include "plugins/loader_core_internal.h"

#include <stddef.h>
#include <sys/stat.h>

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

/* Calls fn(ctx, dir, id, path, why) for each <id>.so of the search
 * directories (each <id>.canopy.so when canopies); see search.c. */
void loader_walk_dirs(loader *ld, int canopies,
                      void (*fn)(void *, size_t, const char *, const char *, const char *),
                      void *ctx);
/* The closest of the built-in names (name(i) for i < n) and the files of
 * the search directories (canopy modules when canopies) to id, or NULL. */
const char *loader_suggest_from(loader *ld, const char *id, const char *(*name)(size_t),
                                size_t n, int canopies);

#endif
