#include "loader.h"

#include "builtin.h"
#include "suggest.h"

#include <dirent.h>
#include <dlfcn.h>
#include <errno.h>
#include <math.h>
#include <stdalign.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifndef CHUTEPERF_PLUGIN_DIR
#define CHUTEPERF_PLUGIN_DIR "/usr/local/lib/chuteperf/plugins"
#endif
#ifndef CHUTEPERF_RELATIVE_PLUGIN_DIR
#define CHUTEPERF_RELATIVE_PLUGIN_DIR "lib/chuteperf/plugins"
#endif

#define MAX_PARAMS 256

typedef struct loaded {
    char id[72];
    char *path;
    void *handle;
    const chute_plugin *p;
} loaded;

struct loader {
    char **dirs;
    size_t n_dirs;
    loaded *items;
    size_t n_items, cap_items;
    size_t live; /* instances of its methods not yet destroyed */
    char suggestion[72];
};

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

static const chute_plugin *find_builtin(const char *id)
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
                        "not unloaded\n", ld->live);
        return -1;
    }
    for (size_t i = 0; i < ld->n_items; i++) {
        free(ld->items[i].path);
        if (ld->items[i].handle)
            dlclose(ld->items[i].handle);
    }
    free(ld->items);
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

static int check_header(const chute_abi_header *h, size_t min_size, const char *what,
                        const char *structure, char *err, size_t errlen)
{
    if (h->major != CHUTE_ABI_MAJOR || h->minor > CHUTE_ABI_MINOR) {
        snprintf(err, errlen, "%s needs plugin ABI %u.%u; this host provides %d.%d", what,
                 h->major, h->minor, CHUTE_ABI_MAJOR, CHUTE_ABI_MINOR);
        return -1;
    }
    if (h->size < min_size) {
        snprintf(err, errlen, "%s: its %s is %u bytes, smaller than the %zu of ABI %d.0", what,
                 structure, h->size, min_size, CHUTE_ABI_MAJOR);
        return -1;
    }
    return 0;
}

static size_t field_size(chute_param_kind kind)
{
    return kind == CHUTE_PARAM_REAL   ? sizeof(double)
           : kind == CHUTE_PARAM_LIST ? sizeof(chute_list)
                                      : sizeof(int);
}

static size_t field_align(chute_param_kind kind)
{
    return kind == CHUTE_PARAM_REAL   ? alignof(double)
           : kind == CHUTE_PARAM_LIST ? alignof(chute_list)
                                      : alignof(int);
}

static const char *field_type(chute_param_kind kind)
{
    return kind == CHUTE_PARAM_REAL ? "double" : kind == CHUTE_PARAM_LIST ? "chute_list" : "int";
}

static int check_param(const chute_plugin *p, const chute_param *q, const char *what,
                       char *err, size_t errlen)
{
#define BAD(...)                                                              \
    do {                                                                      \
        int n_ = snprintf(err, errlen, "%s: parameter '%s': ", what, q->key); \
        if (n_ > 0 && (size_t)n_ < errlen)                                     \
            snprintf(err + n_, errlen - (size_t)n_, __VA_ARGS__);             \
        return -1;                                                            \
    } while (0)
    if (!q->help || !*q->help)
        BAD("no help text");
    if ((unsigned)q->kind >= CHUTE_PARAM_KIND_COUNT_)
        BAD("unknown kind %d", (int)q->kind);
    if ((unsigned)q->dim >= CHUTE_DIM_COUNT_)
        BAD("unknown dimension %d", (int)q->dim);
    if ((unsigned)q->need > CHUTE_PARAM_OPTIONAL)
        BAD("unknown requirement %d", (int)q->need);
    if (q->need == CHUTE_PARAM_OPTIONAL && q->kind != CHUTE_PARAM_REAL &&
        q->kind != CHUTE_PARAM_LIST)
        BAD("only a real or list parameter may be optional without a default");
    if (q->kind == CHUTE_PARAM_LIST && q->need == CHUTE_PARAM_DEFAULT)
        BAD("a list parameter has no default: make it required or optional");
    if (q->kind != CHUTE_PARAM_REAL && q->kind != CHUTE_PARAM_LIST && q->dim != CHUTE_DIM_NONE)
        BAD("only a real or list parameter may have a dimension");
    if (q->kind == CHUTE_PARAM_REAL || q->kind == CHUTE_PARAM_INT || q->kind == CHUTE_PARAM_LIST) {
        if (!isfinite(q->min) || !isfinite(q->max) || q->min > q->max)
            BAD("range [%g, %g] is empty or not finite", q->min, q->max);
        if (q->need == CHUTE_PARAM_DEFAULT &&
            !(q->default_value >= q->min && q->default_value <= q->max))
            BAD("default %g is outside its range [%g, %g]", q->default_value, q->min, q->max);
        if (q->kind == CHUTE_PARAM_INT && (q->min < -1e9 || q->max > 1e9))
            BAD("range [%g, %g] does not fit an int", q->min, q->max);
    }
    if (q->kind == CHUTE_PARAM_ENUM) {
        if (!q->choices || !q->choices[0])
            BAD("an enumeration without choices");
        int n = 0;
        while (q->choices[n]) {
            if (!loader_valid_id(q->choices[n]))
                BAD("choice '%s' is not [a-z0-9_]+", q->choices[n]);
            n++;
        }
        if (q->need == CHUTE_PARAM_DEFAULT &&
            !(q->default_value >= 0 && q->default_value < n && q->default_value == floor(q->default_value)))
            BAD("default %g is not one of its %d choices", q->default_value, n);
    }
    if (q->kind == CHUTE_PARAM_BOOL && q->need == CHUTE_PARAM_DEFAULT &&
        q->default_value != 0 && q->default_value != 1)
        BAD("boolean default %g is neither 0 nor 1", q->default_value);
    if (q->offset % field_align(q->kind) != 0 || q->offset > p->config_size ||
        p->config_size - q->offset < field_size(q->kind))
        BAD("offset %zu does not fit a %s in the %zu-byte config", q->offset,
            field_type(q->kind), p->config_size);
    return 0;
#undef BAD
}

int loader_check_plugin(const chute_plugin *p, const char *what, char *err, size_t errlen)
{
    if (check_header(&p->hdr, sizeof(chute_plugin), what, "plugin struct", err, errlen) != 0)
        return -1;
    if (!p->id || !loader_valid_id(p->id)) {
        snprintf(err, errlen, "%s: its id '%s' is not [a-z0-9_]+", what, p->id ? p->id : "(null)");
        return -1;
    }
    if (!p->summary || !*p->summary) {
        snprintf(err, errlen, "%s: no summary", what);
        return -1;
    }
    const char *missing = !p->create ? "create" : !p->run ? "run" : !p->destroy ? "destroy" : NULL;
    if (missing) {
        snprintf(err, errlen, "%s: missing mandatory callback '%s'", what, missing);
        return -1;
    }
    if (!p->params) {
        snprintf(err, errlen, "%s: no parameter table (an empty one is just CHUTE_PARAM_END)",
                 what);
        return -1;
    }
    size_t n = 0;
    for (const chute_param *q = p->params; q->key; q++, n++) {
        if (n == MAX_PARAMS) {
            snprintf(err, errlen, "%s: more than %d parameters (is the table's end missing?)",
                     what, MAX_PARAMS);
            return -1;
        }
        if (!loader_valid_id(q->key)) {
            snprintf(err, errlen, "%s: parameter key '%s' is not [a-z0-9_]+", what, q->key);
            return -1;
        }
        for (const chute_param *r = p->params; r != q; r++)
            if (strcmp(r->key, q->key) == 0) {
                snprintf(err, errlen, "%s: duplicate parameter key '%s'", what, q->key);
                return -1;
            }
        if (check_param(p, q, what, err, errlen) != 0)
            return -1;
    }
    return 0;
}

static const char *base_name(const char *path)
{
    const char *slash = strrchr(path, '/');
    return slash ? slash + 1 : path;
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
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        const char *e = dlerror();
        snprintf(err, errlen, "cannot load %s: %s", what, e ? e : "unknown error");
        return -1;
    }
    dlerror();
    const chute_plugin *p = dlsym(h, "chute_plugin_entry_v1");
    const char *e = dlerror();
    if (e || !p) {
        /* A plugin of another major exports another name: say which. */
        char sym[64];
        for (int major = 2; major < 10; major++) {
            snprintf(sym, sizeof sym, "chute_plugin_entry_v%d", major);
            dlerror();
            const chute_abi_header *other = dlsym(h, sym);
            if (other && !dlerror()) {
                snprintf(err, errlen, "%s needs plugin ABI %d.%u; this host provides %d.%d", what,
                         major, other->minor, CHUTE_ABI_MAJOR, CHUTE_ABI_MINOR);
                dlclose(h);
                return -1;
            }
        }
        snprintf(err, errlen, "%s is not a chuteperf plugin: no symbol 'chute_plugin_entry_v1'",
                 what);
        dlclose(h);
        return -1;
    }
    if (loader_check_plugin(p, what, err, errlen) != 0) {
        dlclose(h);
        return -1;
    }
    if (strncmp(file, p->id, len - 3) != 0 || strlen(p->id) != len - 3) {
        snprintf(err, errlen, "%s declares the id '%s'; a plugin's id must match its file name",
                 what, p->id);
        dlclose(h);
        return -1;
    }
    if (find_builtin(p->id)) {
        snprintf(err, errlen, "%s: the id '%s' is a built-in stage's; choose another", what,
                 p->id);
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
    it->p = p;
    ld->n_items++;
    *out = p;
    return 0;
}

int loader_find(loader *ld, const char *id, const chute_plugin **out, char *err, size_t errlen)
{
    if (!loader_valid_id(id)) {
        snprintf(err, errlen, "'%s' is not a method id: an id is [a-z0-9_]+, never a path", id);
        return -1;
    }
    const chute_plugin *b = find_builtin(id);
    if (b) {
        *out = b;
        return 0;
    }
    for (size_t i = 0; i < ld->n_items; i++)
        if (strcmp(ld->items[i].id, id) == 0) {
            *out = ld->items[i].p;
            return 0;
        }
    for (size_t i = 0; i < ld->n_dirs; i++) {
        char path[4200];
        snprintf(path, sizeof path, "%s/%s.so", ld->dirs[i], id);
        if (access(path, F_OK) == 0)
            return loader_open_file(ld, path, out, err, errlen);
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

/* Calls fn(ctx, id, path) for each <id>.so in the search directories, the
 * first directory of an id only. */
static void scan_dirs(loader *ld, void (*fn)(void *, const char *, const char *), void *ctx)
{
    char seen[256][72];
    size_t n_seen = 0;
    for (size_t i = 0; i < ld->n_dirs; i++) {
        DIR *dir = opendir(ld->dirs[i]);
        if (!dir)
            continue;
        struct dirent *de;
        while ((de = readdir(dir)) != NULL) {
            size_t len = strlen(de->d_name);
            if (len < 4 || len - 3 >= 72 || strcmp(de->d_name + len - 3, ".so") != 0)
                continue;
            char id[72];
            memcpy(id, de->d_name, len - 3);
            id[len - 3] = '\0';
            if (!loader_valid_id(id))
                continue;
            int dup = 0;
            for (size_t k = 0; k < n_seen; k++)
                dup |= strcmp(seen[k], id) == 0;
            if (dup || n_seen == 256)
                continue;
            memcpy(seen[n_seen++], id, sizeof id);
            char path[4200];
            snprintf(path, sizeof path, "%s/%s", ld->dirs[i], de->d_name);
            fn(ctx, id, path);
        }
        closedir(dir);
    }
}

struct suggest_ctx {
    const char *word;
    const char *best;
    char buf[72];
};

static void suggest_cb(void *c, const char *id, const char *path)
{
    (void)path;
    struct suggest_ctx *s = c;
    if (suggest_better(s->word, id, s->best) == id || strcmp(s->word, id) == 0) {
        snprintf(s->buf, sizeof s->buf, "%s", id);
        s->best = s->buf;
    }
}

const char *loader_suggest(loader *ld, const char *id)
{
    struct suggest_ctx s = {id, NULL, ""};
    for (size_t i = 0; i < N_BUILTINS; i++) {
        if (strcmp(builtins[i]->id, id) == 0)
            return builtins[i]->id;
        s.best = suggest_better(id, builtins[i]->id, s.best);
    }
    if (s.best) {
        snprintf(s.buf, sizeof s.buf, "%s", s.best);
        s.best = s.buf;
    }
    scan_dirs(ld, suggest_cb, &s);
    if (!s.best)
        return NULL;
    snprintf(ld->suggestion, sizeof ld->suggestion, "%s", s.best);
    return ld->suggestion;
}

struct each_ctx {
    loader *ld;
    void (*fn)(void *, const char *, const chute_plugin *, const char *, const char *);
    void *ctx;
};

static void each_cb(void *c, const char *id, const char *path)
{
    struct each_ctx *e = c;
    const chute_plugin *p = NULL;
    char err[1024];
    if (loader_open_file(e->ld, path, &p, err, sizeof err) != 0)
        e->fn(e->ctx, id, NULL, path, err);
    else
        e->fn(e->ctx, id, p, path, NULL);
}

void loader_each(loader *ld,
                 void (*fn)(void *ctx, const char *id, const chute_plugin *p, const char *path,
                            const char *error),
                 void *ctx)
{
    for (size_t i = 0; i < N_BUILTINS; i++)
        fn(ctx, builtins[i]->id, builtins[i], NULL, NULL);
    struct each_ctx e = {ld, fn, ctx};
    scan_dirs(ld, each_cb, &e);
}
