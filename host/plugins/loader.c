/* _GNU_SOURCE: dladdr1 (RTLD_DL_SYMENT, RTLD_DL_LINKMAP), dlinfo and
 * dl_iterate_phdr, with which a plugin's entry symbol and the pointers it
 * holds are checked against the object that holds them before any is
 * followed. */
#define _GNU_SOURCE

#include "plugins/loader.h"
#include "plugins/checks.h"
#include "plugins/search.h"

#include "plugins/abi.h"

#include "base/text.h"

#include "chuteperf/physics.h"

#include "plugins/canopy.h"
#include "base/suggest.h"

#include <dirent.h>
#include <dlfcn.h>
#include <elf.h>
#include <errno.h>
#include <fcntl.h>
#include <link.h>
#include <math.h>
#include <stdalign.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#ifndef CHUTEPERF_PLUGIN_DIR
#define CHUTEPERF_PLUGIN_DIR "/usr/local/lib/chuteperf/plugins"
#endif
#ifndef CHUTEPERF_RELATIVE_PLUGIN_DIR
#define CHUTEPERF_RELATIVE_PLUGIN_DIR "lib/chuteperf/plugins"
#endif

#define ENTRY_SYMBOL "chute_plugin_entry_v1"

static void plugin_copy_free(const chute_plugin *c);

static int add_dir(loader *ld, const char *dir)
{
    for (size_t i = 0; i < ld->n_dirs; i++)
        if (strcmp(ld->dirs[i], dir) == 0)
            return 0;
    char **nd = realloc(ld->dirs, (ld->n_dirs + 1) * sizeof *nd);
    if (!nd)
        return -1;
    ld->dirs = nd;
    size_t len = strlen(dir);
    while (len > 1 && dir[len - 1] == '/')
        len--;
    char *copy = malloc(len + 1);
    if (!copy)
        return -1;
    memcpy(copy, dir, len);
    copy[len] = '\0';
    ld->dirs[ld->n_dirs++] = copy;
    return 0;
}

loader *loader_new(const char *exe_dir, char *err, size_t errlen)
{
    loader *ld = calloc(1, sizeof *ld);
    if (!ld) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    const char *env = getenv("CHUTEPERF_PLUGIN_PATH");
    if (env) {
        const char *s = env;
        while (*s) {
            const char *colon = strchr(s, ':');
            size_t len = colon ? (size_t)(colon - s) : strlen(s);
            if (len > 0) {
                char dir[4096];
                if (len >= sizeof dir) {
                    snprintf(err, errlen, "CHUTEPERF_PLUGIN_PATH: an entry is too long");
                    loader_free(ld);
                    return NULL;
                }
                memcpy(dir, s, len);
                dir[len] = '\0';
                if (dir[0] != '/') {
                    snprintf(err, errlen,
                             "CHUTEPERF_PLUGIN_PATH: '%s' is a relative directory; give an "
                             "absolute one", dir);
                    loader_free(ld);
                    return NULL;
                }
                if (add_dir(ld, dir) != 0)
                    goto oom;
            }
            if (!colon)
                break;
            s = colon + 1;
        }
    }
    if (exe_dir) {
        char dir[4096];
        snprintf(dir, sizeof dir, "%s/plugins", exe_dir);
        if (access(dir, F_OK) == 0 && add_dir(ld, dir) != 0)
            goto oom;
        snprintf(dir, sizeof dir, "%s/../%s", exe_dir, CHUTEPERF_RELATIVE_PLUGIN_DIR);
        char real[4096];
        if (realpath(dir, real) && add_dir(ld, real) != 0)
            goto oom;
    }
    if (add_dir(ld, CHUTEPERF_PLUGIN_DIR) != 0)
        goto oom;
    return ld;
oom:
    snprintf(err, errlen, "out of memory");
    loader_free(ld);
    return NULL;
}

void loader_instance_created(loader *ld)
{
    ld->live++;
}

void loader_instance_destroyed(loader *ld)
{
    ld->live--;
}

int loader_free(loader *ld)
{
    if (!ld)
        return 0;
    if (ld->live > 0) {
        fprintf(stderr, "chuteperf: internal error: %zu plugin instances still live; plugins "
                        "not unloaded\n", (size_t)ld->live);
        return -1;
    }
    for (size_t i = 0; i < ld->n_items; i++) {
        free(ld->items[i].path);
        plugin_copy_free(ld->items[i].p);
        if (ld->items[i].handle)
            dlclose(ld->items[i].handle);
    }
    free(ld->items);
    for (size_t i = 0; i < ld->n_canopies; i++) {
        free(ld->canopies[i].path);
        dlclose(ld->canopies[i].handle);
    }
    free(ld->canopies);
    for (size_t i = 0; i < ld->n_dirs; i++)
        free(ld->dirs[i]);
    free(ld->dirs);
    free(ld);
    return 0;
}

size_t loader_dir_count(const loader *ld)
{
    return ld->n_dirs;
}

const char *loader_dir(const loader *ld, size_t i)
{
    return i < ld->n_dirs ? ld->dirs[i] : NULL;
}

static int check_header(const chute_abi_header *h, const char *what, const char *structure,
                        char *err, size_t errlen)
{
    return check_header_sized(h, what, structure, ABI_PLUGIN, err, errlen);
}

int loader_check_plugin(const chute_plugin *p, const char *what, char *err, size_t errlen)
{
    if (check_header(&p->hdr, what, "plugin struct", err, errlen) != 0)
        return -1;
    return loader_check_one(p, NULL, what, err, errlen);
}

/* ---- Loading --------------------------------------------------------------- */

/* The other majors' entry symbols, for a precise refusal. */
/* What a kind of shared object is to the loader: its entry symbol, and how
 * the struct behind it is checked. */
typedef struct entry_kind {
    const char *symbol;    /* "chute_plugin_entry_v1" */
    const char *prefix;    /* the symbol without its major: "chute_plugin_entry_v" */
    const char *noun;      /* "chuteperf plugin" */
    const char *structure; /* "plugin struct" */
    size_t align;
    abi_struct which;      /* its frozen sizes (abi.h) */
    int (*check)(const void *entry, const objmap *m, const char *what, char *err,
                 size_t errlen);
} entry_kind;

static int check_plugin_entry(const void *entry, const objmap *m, const char *what, char *err,
                              size_t errlen)
{
    return loader_check_one(entry, m, what, err, errlen);
}

static const entry_kind method_kind = {ENTRY_SYMBOL, "chute_plugin_entry_v", "chuteperf plugin",
                                       "plugin struct", alignof(chute_plugin),
                                       ABI_PLUGIN, check_plugin_entry};

static void other_major(void *h, const struct link_map *lm, const objmap *m,
                        const entry_kind *k, const char *what, char *err, size_t errlen)
{
    char sym[64], ignored[256];
    for (int major = 2; major < 10; major++) {
        snprintf(sym, sizeof sym, "%s%d", k->prefix, major);
        dlerror();
        const chute_abi_header *other = dlsym(h, sym);
        if (!other || dlerror())
            continue;
        size_t size;
        /* Its minor is read only from a header that can be read. */
        if (check_entry_symbol(other, sym, lm, m, sizeof *other, alignof(chute_abi_header), &size,
                               what, ignored, sizeof ignored) == 0)
            snprintf(err, errlen, "%s needs plugin ABI %d.%u; this host provides %d.%d", what,
                     major, other->minor, CHUTE_ABI_MAJOR, CHUTE_ABI_MINOR);
        else
            snprintf(err, errlen, "%s needs plugin ABI %d (it exports '%s'); this host "
                                  "provides %d.%d", what, major, sym, CHUTE_ABI_MAJOR,
                     CHUTE_ABI_MINOR);
        return;
    }
    snprintf(err, errlen, "%s is not a %s: no symbol '%s'", what, k->noun, k->symbol);
}

/* dlopen()s path (checked by the caller) and checks its entry: 0 with the
 * handle and entry, or -1 with err (nothing left loaded). */
static int load_checked(const char *path, const char *what, const entry_kind *k,
                        void **handle, const void **out, objmap *map, char *err, size_t errlen)
{
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        const char *e = dlerror();
        char msg[1024];
        snprintf(msg, sizeof msg, "%s", e ? e : "unknown error");
        clean_text(msg);
        snprintf(err, errlen, "cannot load %s: %s", what, msg);
        return -1;
    }
    struct link_map *lm = NULL;
    objmap m;
    if (dlinfo(h, RTLD_DI_LINKMAP, &lm) != 0 || !lm || object_map(lm, &m) != 0) {
        snprintf(err, errlen, "%s: cannot find the segments it is loaded in", what);
        goto fail;
    }
    dlerror();
    const chute_abi_header *p = dlsym(h, k->symbol);
    const char *e = dlerror();
    if (e || !p) {
        other_major(h, lm, &m, k, what, err, errlen);
        goto fail;
    }
    size_t size;
    if (check_entry_symbol(p, k->symbol, lm, &m, sizeof(chute_abi_header), k->align, &size,
                           what, err, errlen) != 0)
        goto fail;
    if (check_header_sized(p, what, k->structure, k->which, err, errlen) != 0)
        goto fail;
    /* Only now is the rest of the struct read: as far as its header says,
     * and no further than its symbol reaches. */
    if (size < p->size) {
        snprintf(err, errlen,
                 "%s: its entry symbol '%s' is %zu bytes, smaller than the %u its header "
                 "declares", what, k->symbol, size, p->size);
        goto fail;
    }
    if (k->check(p, &m, what, err, errlen) != 0)
        goto fail;
    *handle = h;
    *out = p;
    *map = m;
    return 0;
fail:
    dlclose(h);
    return -1;
}

/* Checks the file at path (trusted, regular), loads it and checks its entry
 * of kind k: 0 with the handle, entry and segments, or -1 with err. */
static int open_checked(const char *path, const char *what, const entry_kind *k, void **h,
                        const void **entry, objmap *map, char *err, size_t errlen)
{
    struct stat st, fst;
    if (check_file(path, &st, err, errlen) != 0)
        return -1;
    /* Non-blocking, in case it became a FIFO since the stat; then it must
     * still be the file that was checked. */
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
        snprintf(err, errlen, "cannot load %s: %s", what, strerror(errno));
        return -1;
    }
    int same = fstat(fd, &fst) == 0 && S_ISREG(fst.st_mode) && fst.st_dev == st.st_dev &&
               fst.st_ino == st.st_ino;
    if (!same) {
        close(fd);
        snprintf(err, errlen, "%s changed while it was checked; not loading it", what);
        return -1;
    }
    /* A plugin of a newer minor is refused by what its file says, before
     * dlopen runs any of its code or the dynamic linker refuses it in its
     * own words ("version `CHUTEPERF_1.7' not found", "undefined symbol"). */
    char why[256];
    if (abi_newer_than_host(fd, k->symbol, why, sizeof why)) {
        close(fd);
        snprintf(err, errlen, "%s %s", what, why);
        return -1;
    }
    int rc = load_checked(path, what, k, h, entry, map, err, errlen);
    close(fd);
    return rc;
}

/* The host's copy of a checked entry, its parameter table and each
 * parameter's choices: what was checked is what the host reads, whatever
 * the plugin writes into its own memory later (a table rewritten after the
 * check could send a value past the end of its config).  The entry is
 * copied as far as its size reaches, the rest zero; the strings stay the
 * plugin's (checked: readable, within its object). */
static void plugin_copy_free(const chute_plugin *c)
{
    if (!c)
        return;
    if (c->params) {
        for (const chute_param *q = c->params; q->key; q++)
            free((void *)q->choices);
        free((void *)c->params);
    }
    free((void *)c);
}

static const chute_plugin *plugin_copy(const chute_plugin *p)
{
    chute_plugin *c = calloc(1, sizeof *c);
    if (!c)
        return NULL;
    size_t size = p->hdr.size < sizeof *c ? p->hdr.size : sizeof *c;
    memcpy(c, p, size);
    c->params = NULL;
    if (p->params) {
        size_t n = 0;
        while (p->params[n].key)
            n++;
        chute_param *t = calloc(n + 1, sizeof *t);
        if (!t) {
            free(c);
            return NULL;
        }
        memcpy(t, p->params, (n + 1) * sizeof *t);
        for (size_t i = 0; i < n; i++)
            t[i].choices = NULL;
        c->params = t;
        for (size_t i = 0; i < n; i++) {
            if (!p->params[i].choices)
                continue;
            size_t k = 0;
            while (p->params[i].choices[k])
                k++;
            const char **ch = calloc(k + 1, sizeof *ch);
            if (!ch) {
                plugin_copy_free(c);
                return NULL;
            }
            memcpy(ch, p->params[i].choices, (k + 1) * sizeof *ch);
            t[i].choices = ch;
        }
    }
    return c;
}

int loader_open_file(loader *ld, const char *path, const chute_plugin **out, char *err,
                     size_t errlen)
{
    for (size_t i = 0; i < ld->n_items; i++)
        if (strcmp(ld->items[i].path, path) == 0) {
            *out = ld->items[i].p;
            return 0;
        }
    const char *file = base_name(path);
    char what[4200];
    snprintf(what, sizeof what, "'%s'", path);
    size_t len = strlen(file);
    if (len < 4 || strcmp(file + len - 3, ".so") != 0) {
        snprintf(err, errlen, "%s: a plugin file ends in .so", what);
        return -1;
    }
    /* Ids no plugin may have are refused by the file's name, before any of
     * its code (constructors) runs. */
    char name_id[72] = "";
    if (len - 3 < sizeof name_id)
        snprintf(name_id, sizeof name_id, "%.*s", (int)(len - 3), file);
    if (loader_valid_id(name_id) && loader_find_builtin(name_id)) {
        snprintf(err, errlen, "%s: the id '%s' is a built-in stage's; choose another", what,
                 name_id);
        return -1;
    }
    if (loader_valid_id(name_id) && loader_reserved_id(name_id)) {
        snprintf(err, errlen, "%s: the id '%s' is the name of a host section; choose another",
                 what, name_id);
        return -1;
    }
    void *h = NULL;
    const chute_plugin *p = NULL;
    objmap map;
    if (open_checked(path, what, &method_kind, &h, (const void **)&p, &map, err, errlen) != 0)
        return -1;
    if (strncmp(file, p->id, len - 3) != 0 || strlen(p->id) != len - 3) {
        snprintf(err, errlen, "%s declares the id '%s'; a plugin's id must match its file name",
                 what, p->id);
        dlclose(h);
        return -1;
    }
    for (size_t i = 0; i < ld->n_items; i++)
        if (strcmp(ld->items[i].id, p->id) == 0) {
            snprintf(err, errlen, "%s: a plugin with the id '%s' is already loaded from '%s'",
                     what, p->id, ld->items[i].path);
            dlclose(h);
            return -1;
        }
    if (ld->n_items == ld->cap_items) {
        size_t cap = ld->cap_items ? 2 * ld->cap_items : 8;
        loaded *ni = realloc(ld->items, cap * sizeof *ni);
        if (!ni) {
            dlclose(h);
            snprintf(err, errlen, "out of memory");
            return -1;
        }
        ld->items = ni;
        ld->cap_items = cap;
    }
    loaded *it = &ld->items[ld->n_items];
    snprintf(it->id, sizeof it->id, "%s", p->id);
    it->path = strdup(path);
    if (!it->path) {
        dlclose(h);
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    it->handle = h;
    it->p = plugin_copy(p);
    if (!it->p) {
        free(it->path);
        dlclose(h);
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    it->map = map;
    ld->n_items++;
    *out = it->p;
    return 0;
}


/* ---- Canopy modules ------------------------------------------------------ */

static const entry_kind canopy_kind = {CANOPY_SYMBOL, "chute_canopy_entry_v",
                                       "chuteperf canopy module", "canopy module struct",
                                       alignof(chute_canopy_module), ABI_CANOPY_MODULE,
                                       check_canopy_entry};

/* The id a canopy module's file name gives (<id>.canopy.so), or "" */
static void canopy_name_id(const char *file, char *id, size_t len)
{
    size_t n = strlen(file), sl = strlen(CANOPY_SUFFIX);
    id[0] = '\0';
    if (n > sl && strcmp(file + n - sl, CANOPY_SUFFIX) == 0 && n - sl < len)
        snprintf(id, len, "%.*s", (int)(n - sl), file);
}

int loader_open_canopy_file(loader *ld, const char *path, const canopy_module **out, char *err,
                            size_t errlen)
{
    for (size_t i = 0; i < ld->n_canopies; i++)
        if (strcmp(ld->canopies[i].path, path) == 0) {
            *out = &ld->canopies[i].module;
            return 0;
        }
    char what[4200], name_id[72];
    snprintf(what, sizeof what, "'%s'", path);
    canopy_name_id(base_name(path), name_id, sizeof name_id);
    if (!loader_valid_id(name_id)) {
        snprintf(err, errlen, "%s: a canopy module's file is <type>" CANOPY_SUFFIX
                              " with a type of [a-z0-9_]+", what);
        return -1;
    }
    /* Before any of its code (constructors) runs: the built-in types keep
     * their meaning. */
    if (canopy_find(name_id)) {
        snprintf(err, errlen, "%s: the canopy type '%s' is built in; choose another id", what,
                 name_id);
        return -1;
    }
    void *h = NULL;
    const chute_canopy_module *cm = NULL;
    objmap map;
    if (open_checked(path, what, &canopy_kind, &h, (const void **)&cm, &map, err, errlen) != 0)
        return -1;
    if (strcmp(cm->id, name_id) != 0) {
        snprintf(err, errlen, "%s declares the id '%s'; a canopy module's id must match its "
                              "file name", what, cm->id);
        dlclose(h);
        return -1;
    }
    for (size_t i = 0; i < ld->n_canopies; i++)
        if (strcmp(ld->canopies[i].module.id, cm->id) == 0) {
            snprintf(err, errlen, "%s: a canopy module '%s' is already loaded from '%s'", what,
                     cm->id, ld->canopies[i].path);
            dlclose(h);
            return -1;
        }
    if (ld->n_canopies == ld->cap_canopies) {
        size_t cap = ld->cap_canopies ? 2 * ld->cap_canopies : 4;
        loaded_canopy *nc = realloc(ld->canopies, cap * sizeof *nc);
        if (!nc) {
            dlclose(h);
            snprintf(err, errlen, "out of memory");
            return -1;
        }
        ld->canopies = nc;
        ld->cap_canopies = cap;
    }
    loaded_canopy *it = &ld->canopies[ld->n_canopies];
    if (!(it->path = strdup(path))) {
        dlclose(h);
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    it->handle = h;
    it->module = (canopy_module){cm->id, cm->summary, canopy_legacy_type(cm->constants),
                                 cm->constants, 0};
    ld->n_canopies++;
    *out = &it->module;
    return 0;
}

/* libchuteperf's segments, found through one of its functions. */
static int map_library(loader *ld)
{
    if (ld->library_mapped)
        return ld->library_mapped > 0 ? 0 : -1;
    Dl_info info;
    struct link_map *lm = NULL;
    ld->library_mapped = -1;
    if (dladdr1((const void *)(uintptr_t)chute_record_event, &info, (void **)&lm,
                RTLD_DL_LINKMAP) != 0 &&
        lm && object_map(lm, &ld->library) == 0)
        ld->library_mapped = 1;
    return ld->library_mapped > 0 ? 0 : -1;
}

size_t loader_file_count(const loader *ld)
{
    return ld->n_items + ld->n_canopies;
}

const char *loader_file(const loader *ld, size_t i)
{
    if (i < ld->n_items)
        return ld->items[i].path;
    i -= ld->n_items;
    return i < ld->n_canopies ? ld->canopies[i].path : NULL;
}

const char *loader_plugin_path(const loader *ld, const chute_plugin *p)
{
    for (size_t i = 0; ld && i < ld->n_items; i++)
        if (ld->items[i].p == p)
            return ld->items[i].path;
    return NULL;
}

const char *loader_library_file(void)
{
    Dl_info info;
    if (dladdr((const void *)(uintptr_t)chute_record_event, &info) == 0)
        return NULL;
    return info.dli_fname;
}

const char *loader_text_problem(loader *ld, const chute_plugin *p, const char *s)
{
    if (!s)
        return "is NULL";
    if (loader_find_builtin(p->id) == p)
        return NULL; /* the host's own */
    const objmap *own = NULL;
    for (size_t i = 0; i < ld->n_items && !own; i++)
        if (ld->items[i].p == p)
            own = &ld->items[i].map;
    if (!own)
        return "comes from a stage the loader does not know";
    if (!string_problem(own, s))
        return NULL;
    if (map_library(ld) == 0 && !string_problem(&ld->library, s))
        return NULL; /* a literal of libchuteperf's helpers (chute_canopy_opened) */
    return string_problem(own, s);
}

int loader_find(loader *ld, const char *id, const chute_plugin **out, char *err, size_t errlen)
{
    if (!loader_valid_id(id)) {
        snprintf(err, errlen, "'%s' is not a method id: an id is [a-z0-9_]+, never a path", id);
        return -1;
    }
    const chute_plugin *b = loader_find_builtin(id);
    if (b) {
        *out = b;
        return 0;
    }
    for (size_t i = 0; i < ld->n_items; i++)
        if (strcmp(ld->items[i].id, id) == 0) {
            *out = ld->items[i].p;
            return 0;
        }
    char path[4200];
    int found = search_dirs(ld, id, ".so", path, sizeof path, err, errlen);
    if (found > 0)
        return loader_open_file(ld, path, out, err, errlen);
    if (found < 0)
        return -1;
    if (loader_reserved_id(id)) {
        snprintf(err, errlen, "'%s' is a host section, not a method", id);
        return -1;
    }
    size_t n = (size_t)snprintf(err, errlen, "unknown method '%s': not built in, and no %s.so in",
                                id, id);
    for (size_t i = 0; i < ld->n_dirs && n < errlen; i++)
        n += (size_t)snprintf(err + n, errlen - n, "%s %s", i ? "," : "", ld->dirs[i]);
    const char *best = loader_suggest(ld, id);
    if (best && n < errlen)
        snprintf(err + n, errlen - n, " (did you mean '%s'?)", best);
    return -1;
}

int loader_find_canopy(loader *ld, const char *id, const canopy_module **out, char *err,
                       size_t errlen)
{
    if (!loader_valid_id(id)) {
        snprintf(err, errlen, "'%s' is not a canopy type: a type is 1 to 64 characters of "
                              "[a-z0-9_], never a path", id);
        return -1;
    }
    const canopy_module *b = canopy_find(id);
    if (b) {
        *out = b;
        return 0;
    }
    for (size_t i = 0; i < ld->n_canopies; i++)
        if (strcmp(ld->canopies[i].module.id, id) == 0) {
            *out = &ld->canopies[i].module;
            return 0;
        }
    char path[4200];
    int found = search_dirs(ld, id, CANOPY_SUFFIX, path, sizeof path, err, errlen);
    if (found > 0)
        return loader_open_canopy_file(ld, path, out, err, errlen);
    if (found < 0)
        return -1;
    const char *best = loader_suggest_canopy(ld, id);
    size_t n = (size_t)snprintf(err, errlen, "unknown canopy type '%s'%s%s%s: not built in, and "
                                             "no %s" CANOPY_SUFFIX " in", id,
                                best ? " (did you mean '" : "", best ? best : "",
                                best ? "'?)" : "", id);
    for (size_t i = 0; i < ld->n_dirs && n < errlen; i++)
        n += (size_t)snprintf(err + n, errlen - n, "%s %s", i ? "," : "", ld->dirs[i]);
    return -1;
}

/* ---- The search path's files -------------------------------------------- */

int loader_trusted_file(const char *path, char *why, size_t len)
{
    struct stat st;
    return check_file(path, &st, why, len) == 0 ? 0 : -1;
}

/* ---- Scanning the search directories ------------------------------------- */

struct winner {
    char id[72];
    char *path;
};

struct scan_ctx {
    loader *ld;
    void (*fn)(void *, const loader_entry *);
    void *ctx;
    struct winner *won;
    size_t n_won, cap_won;
    int canopies;
};

static void scan_cb(void *c, size_t dir, const char *id, const char *path, const char *why)
{
    struct scan_ctx *s = c;
    loader_entry e = {LOADER_ENTRY_SKIPPED, id, NULL, path, NULL, why, dir, NULL};
    if (!id) {
        e.kind = LOADER_ENTRY_DIR_SKIPPED;
        s->fn(s->ctx, &e);
        return;
    }
    if (why) {
        s->fn(s->ctx, &e);
        return;
    }
    for (size_t k = 0; k < s->n_won; k++)
        if (strcmp(s->won[k].id, id) == 0) {
            e.kind = LOADER_ENTRY_SHADOWED;
            e.winner = s->won[k].path;
            s->fn(s->ctx, &e);
            return;
        }
    if (s->n_won == s->cap_won) {
        size_t cap = s->cap_won ? 2 * s->cap_won : 16;
        struct winner *nw = realloc(s->won, cap * sizeof *nw);
        if (nw) {
            s->won = nw;
            s->cap_won = cap;
        }
    }
    char *copy = s->n_won < s->cap_won ? strdup(path) : NULL;
    if (copy) {
        snprintf(s->won[s->n_won].id, sizeof s->won[s->n_won].id, "%s", id);
        s->won[s->n_won++].path = copy;
    }
    char err[2048];
    const chute_plugin *p = NULL;
    const canopy_module *cm = NULL;
    if (s->canopies ? loader_open_canopy_file(s->ld, path, &cm, err, sizeof err) != 0
                    : loader_open_file(s->ld, path, &p, err, sizeof err) != 0) {
        e.kind = LOADER_ENTRY_REFUSED;
        e.reason = err;
    } else {
        e.kind = LOADER_ENTRY_PLUGIN;
        e.plugin = p;
        e.canopy = cm;
        e.reason = NULL;
    }
    s->fn(s->ctx, &e);
}

/* The files of the search directories, methods or canopy modules. */
static void scan_files(loader *ld, int canopies, void (*fn)(void *ctx, const loader_entry *e),
                       void *ctx)
{
    struct scan_ctx s = {ld, fn, ctx, NULL, 0, 0, canopies};
    loader_walk_dirs(ld, canopies, scan_cb, &s);
    for (size_t k = 0; k < s.n_won; k++)
        free(s.won[k].path);
    free(s.won);
}

void loader_scan(loader *ld, void (*fn)(void *ctx, const loader_entry *e), void *ctx)
{
    for (size_t i = 0; i < loader_builtin_count(); i++) {
        loader_entry e = {LOADER_ENTRY_BUILTIN, loader_builtin(i)->id, loader_builtin(i), NULL,
                          NULL, NULL, 0, NULL};
        fn(ctx, &e);
    }
    scan_files(ld, 0, fn, ctx);
}

void loader_scan_canopies(loader *ld, void (*fn)(void *ctx, const loader_entry *e), void *ctx)
{
    scan_files(ld, 1, fn, ctx);
}

static const char *builtin_name(size_t i)
{
    return loader_builtin(i)->id;
}

static const char *canopy_name(size_t i)
{
    return canopy_at(i)->id;
}

const char *loader_suggest(loader *ld, const char *id)
{
    return loader_suggest_from(ld, id, builtin_name, loader_builtin_count(), 0);
}

const char *loader_suggest_canopy(loader *ld, const char *id)
{
    return loader_suggest_from(ld, id, canopy_name, canopy_count(), 1);
}
