/* Finding and loading deployment-method plugins (and the built-in stages,
 * which implement the same vtable). */
#ifndef CHUTEPERF_LOADER_H
#define CHUTEPERF_LOADER_H

#include "plugins/loader_core.h"

#include "chuteperf/plugin.h"

#include <stddef.h>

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
 * search directory that has it as a trusted regular file (see below).  A
 * <id>.so that is not a regular file, or that is not trusted, is passed over
 * for a later directory; when no directory has a usable one, the first
 * such file's reason is the error.  An id equal to a host section's name
 * (config_host_table) is refused.  Loaded once, then cached.  Returns 0, or
 * -1 with the reason in err.
 *
 * Trusted: the file, and the directory holding it (both as named and after
 * symbolic links are resolved), are owned by root or the effective user and
 * are not writable by group or others; a directory with the sticky bit may
 * be.  Anyone who can replace a plugin can run code in this process. */
int loader_find(loader *ld, const char *id, const chute_plugin **out, char *err,
                size_t errlen);

/* Load one plugin file by path (the tests use it); its id is its file name
 * without ".so".  The same checks as loader_find, before anything is
 * loaded: a regular file, trusted, not named like a built-in stage or a host
 * section.  Then its entry symbol must be a data object of this file at
 * least as large as its header says, and every pointer in it (strings,
 * parameter table, choices) must point into the file's own readable
 * segments, strings terminated there, callbacks into its executable ones. */
int loader_open_file(loader *ld, const char *path, const chute_plugin **out,
                     char *err, size_t errlen);

/* Check a plugin's header, callbacks and parameter table, and that its id,
 * summary and parameter strings are valid UTF-8 without control characters.
 * `what` names it in messages (a file name, or "built-in stage 'x'").  No
 * check of where its pointers point: for a struct the host itself holds
 * (built-in stages); loader_open_file checks that for plugin files. */
int loader_check_plugin(const chute_plugin *p, const char *what, char *err, size_t errlen);

/* Why the text s that the stage p handed the host (an event's name) cannot
 * be read, or NULL when it can: it must be a NUL-terminated string in the
 * plugin's own mapped segments or libchuteperf's (whose helpers record
 * events with their literals).  A built-in's text is the host's own. */
const char *loader_text_problem(loader *ld, const chute_plugin *p, const char *s);

/* The plugin files loaded so far (a command never writes its output over
 * one), and the file of libchuteperf itself (NULL if unknown). */
size_t loader_file_count(const loader *ld);
const char *loader_file(const loader *ld, size_t i);
const char *loader_library_file(void);

/* Search directories in order, for messages and `list`. */
size_t loader_dir_count(const loader *ld);
const char *loader_dir(const loader *ld, size_t i);

/* What loader_scan found.  Every <id>.so of a search directory is reported
 * once, in search order, the files of one directory sorted by name. */
typedef enum loader_entry_kind {
    LOADER_ENTRY_BUILTIN,     /* a built-in stage: `plugin` */
    LOADER_ENTRY_PLUGIN,      /* `path` loaded and checked: loader_find gives it for `id` */
    LOADER_ENTRY_REFUSED,     /* `path` has `id` but fails to load or check: `reason` */
    LOADER_ENTRY_SHADOWED,    /* `path` is not looked at: `winner`, earlier, has the id */
    LOADER_ENTRY_SKIPPED,     /* `path` is passed over: not a regular file, or not
                                 trusted (`reason`); a later file may have the id */
    LOADER_ENTRY_DIR_SKIPPED  /* the search directory `path` is not searched: not
                                 trusted, or unreadable (`reason`); `id` NULL */
} loader_entry_kind;

typedef struct loader_entry {
    loader_entry_kind kind;
    const char *id;             /* the method id; NULL for DIR_SKIPPED */
    const chute_plugin *plugin; /* BUILTIN and PLUGIN, else NULL */
    const char *path;           /* the file (directory for DIR_SKIPPED); NULL for BUILTIN */
    const char *winner;         /* SHADOWED: the file that has the id */
    const char *reason;         /* REFUSED, SKIPPED, DIR_SKIPPED: why, a whole message */
    size_t dir;                 /* index of the search directory (loader_dir); 0 for BUILTIN */
    const struct canopy_module *canopy; /* loader_scan_canopies' PLUGIN: the module */
} loader_entry;

/* Calls fn for every built-in stage, then for every search directory that is
 * skipped and every <id>.so found, loading the one of each id that
 * loader_find would load.  The entry and its strings are valid during the
 * call only. */
void loader_scan(loader *ld, void (*fn)(void *ctx, const loader_entry *e), void *ctx);

/* The closest known id to `id` (built-ins and plugin files), or NULL. */
const char *loader_suggest(loader *ld, const char *id);

/* ---- Canopy modules (ABI 1.2) ----
 * A canopy type: a built-in one (canopy.h), or <dir>/<type>.canopy.so from
 * the first search directory that has it as a trusted regular file, found
 * and checked as loader_find finds a method (its entry symbol
 * chute_canopy_entry_v1, pointers, strings, and its constants: see
 * chute_canopy_module in <chuteperf/plugin.h>).  A module may not take a
 * built-in type's id.  Loaded once, then cached; valid until loader_free. */
int loader_find_canopy(loader *ld, const char *id, const struct canopy_module **out,
                       char *err, size_t errlen);
/* One module file by path; its type is its file name without ".canopy.so". */
int loader_open_canopy_file(loader *ld, const char *path, const struct canopy_module **out,
                            char *err, size_t errlen);
/* As loader_scan, for the canopy module files (no built-ins: canopy.h has
 * those); a loaded one is LOADER_ENTRY_PLUGIN with `canopy` set. */
void loader_scan_canopies(loader *ld, void (*fn)(void *ctx, const loader_entry *e), void *ctx);
/* The closest canopy type to `id` (built in or a module file), or NULL. */
const char *loader_suggest_canopy(loader *ld, const char *id);

/* The file a loaded plugin came from, or NULL for a built-in stage. */
const char *loader_plugin_path(const loader *ld, const chute_plugin *p);

/* 0 when path is a regular file no one but root or the effective user can
 * replace (the file, its directory, and through a link the directory that
 * holds it: the rules plugins are loaded by); -1 with the reason in why
 * ("'<path>' is not trusted: ...", or that it cannot be read). */
int loader_trusted_file(const char *path, char *why, size_t len);

#endif
