/* Finding and loading deployment-method plugins (and the built-in stages,
 * which implement the same vtable). */
#ifndef CHUTEPERF_LOADER_H
#define CHUTEPERF_LOADER_H

#include "chuteperf/plugin.h"

#include <stddef.h>

typedef struct loader loader;

/* exe_dir: the directory of the running executable (for <exe>/plugins and
 * <exe>/../lib/chuteperf/plugins); may be NULL.  Reads CHUTEPERF_PLUGIN_PATH
 * and refuses a relative entry in it.  Returns NULL with err filled. */
loader *loader_new(const char *exe_dir, char *err, size_t errlen);

/* Unloads every plugin and frees the loader.  Refused (returns -1, nothing
 * freed) while an instance of one of its methods lives: a plugin is never
 * unloaded under an instance.  0 once freed. */
int loader_free(loader *ld);

/* Instances: chain_new counts each stage it creates, chain_free each it
 * destroys. */
void loader_instance_created(loader *ld);
void loader_instance_destroyed(loader *ld);

/* The method with this id: a built-in stage, or <dir>/<id>.so from the first
 * search directory that has it.  Loaded once, then cached.  Returns 0, or -1
 * with the reason in err. */
int loader_find(loader *ld, const char *id, const chute_plugin **out, char *err,
                size_t errlen);

/* Load one plugin file by path (the tests use it); `expect_id` NULL to take
 * the id from the file name. */
int loader_open_file(loader *ld, const char *path, const chute_plugin **out,
                     char *err, size_t errlen);

/* 1 if id is a valid method id ([a-z0-9_]{1,64}). */
int loader_valid_id(const char *id);

/* Check a plugin's header, callbacks and parameter table.  `what` names it in
 * messages (a file name, or "built-in stage 'x'"). */
int loader_check_plugin(const chute_plugin *p, const char *what, char *err, size_t errlen);

/* Search directories in order, for messages and `list`. */
size_t loader_dir_count(const loader *ld);
const char *loader_dir(const loader *ld, size_t i);

/* Built-in stages. */
size_t loader_builtin_count(void);
const chute_plugin *loader_builtin(size_t i);

/* Calls fn for every method found: built-ins first, then each <id>.so of the
 * search directories (the first of an id wins).  A file that fails to load
 * is reported through fn with p NULL and the reason. */
void loader_each(loader *ld, void (*fn)(void *ctx, const char *id, const chute_plugin *p,
                                        const char *path, const char *error),
                 void *ctx);

/* The closest known id to `id` (built-ins and plugin files), or NULL. */
const char *loader_suggest(loader *ld, const char *id);

#endif
