/* _GNU_SOURCE: dladdr1 (RTLD_DL_SYMENT, RTLD_DL_LINKMAP), dlinfo and
 * dl_iterate_phdr, with which a plugin's entry symbol and the pointers it
 * holds are checked against the object that holds them before any is
 * followed. */
#define _GNU_SOURCE

#include "plugins/loader.h"

#include "plugins/abi.h"

#include "base/text.h"

#include "chuteperf/physics.h"

#include "stages/builtin.h"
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

#define MAX_PARAMS 256
#define MAX_CHOICES 256
/* Far above what any parameter table fills (256 lists of 264 bytes): a
 * config_size beyond it is garbage, not a struct. */
#define MAX_CONFIG_SIZE (1u << 20)
/* Loadable segments of one object; a real one has four or five. */
#define MAX_SEGMENTS 32

#define ENTRY_SYMBOL "chute_plugin_entry_v1"
#define CANOPY_SYMBOL "chute_canopy_entry_v1"
#define CANOPY_SUFFIX ".canopy.so"

/* Reading a hostile plugin's bytes under AddressSanitizer: the bytes are
 * mapped (checked against the segments first) but may be a global's redzone,
 * which is not an error of the host. */
#if defined(__has_attribute)
#if __has_attribute(no_sanitize_address)
#define NO_ASAN __attribute__((no_sanitize_address))
#endif
#endif
#ifndef NO_ASAN
#define NO_ASAN
#endif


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

static void plugin_copy_free(const chute_plugin *c);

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

/* The host's own sections (system/config.c's host tables): no plugin may
 * take one of their names. */
static const char *const reserved_ids[] = {"atmosphere", "canopy", "conditions", "dispersion",
                                           "lines",      "load",   "strength",   "system",
                                           NULL};

int loader_reserved_id(const char *id)
{
    for (size_t i = 0; reserved_ids[i]; i++)
        if (strcmp(reserved_ids[i], id) == 0)
            return 1;
    return 0;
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

/* ---- Text that reaches the terminal or JSON ------------------------------ */

/* Why text is not fit to print: a control character (C0, DEL, C1), a
 * bidirectional or line-separator format character (they reorder or break
 * what the terminal shows), or invalid UTF-8 (overlong, surrogate, beyond
 * U+10FFFF, truncated).  NULL when it is fit; else the reason, in buf. */
static const char *text_problem(const char *text, char *buf, size_t len)
{
    const unsigned char *s = (const unsigned char *)text;
    size_t avail = strlen(text);
    for (size_t i = 0; i < avail;) {
        unsigned c = s[i];
        /* the one definition of printable text (base/text.h), as system
         * files' */
        size_t n = text_utf8_length(s + i, avail - i);
        if (n == 0) {
            snprintf(buf, len, "is not valid UTF-8 at byte %zu (0x%02x)", i, c);
            return buf;
        }
        unsigned long cp = text_utf8_code(s + i, n);
        if (cp < 0x20 || cp == 0x7f) {
            snprintf(buf, len, "has a control character (0x%02x) at byte %zu", c, i);
            return buf;
        }
        if (cp >= 0x80 && cp <= 0x9f) {
            snprintf(buf, len, "has a control character (U+%04lX) at byte %zu", cp, i);
            return buf;
        }
        if (text_is_control(cp)) {
            snprintf(buf, len, "has a format character (U+%04lX) at byte %zu", cp, i);
            return buf;
        }
        i += n;
    }
    return NULL;
}

/* s quoted into a message: at most 40 bytes, anything but printable ASCII
 * as \xNN, so that a refused string cannot reach the terminal raw. */
static const char *show(char *buf, size_t len, const char *s)
{
    size_t o = 0, i = 0;
    for (; s[i] && i < 40 && o + 5 < len; i++) {
        unsigned char c = (unsigned char)s[i];
        if (c >= 0x20 && c < 0x7f) {
            buf[o++] = (char)c;
        } else {
            snprintf(buf + o, len - o, "\\x%02x", c);
            o += 4;
        }
    }
    if (s[i] && o + 4 < len) {
        memcpy(buf + o, "...", 3);
        o += 3;
    }
    buf[o] = '\0';
    return buf;
}

/* Replaces, in place, what text_problem would refuse by '?': for messages
 * that quote what a plugin file made dlopen say (a symbol name, a
 * dependency's path). */
static void clean_text(char *s)
{
    char why[8];
    for (size_t i = 0; s[i]; i++) {
        unsigned char c = (unsigned char)s[i];
        if (c >= 0x20 && c < 0x7f)
            continue;
        /* Test the one character at i: copy it, at most 4 bytes. */
        char one[5] = {0};
        size_t n = c >= 0xf0 ? 4 : c >= 0xe0 ? 3 : c >= 0xc0 ? 2 : 1;
        size_t k = 0;
        while (k < n && s[i + k]) {
            one[k] = s[i + k];
            k++;
        }
        if (k == n && !text_problem(one, why, sizeof why))
            i += n - 1;
        else
            s[i] = '?';
    }
}

/* ---- Where a plugin's pointers may point -------------------------------- */


struct phdr_search {
    uintptr_t base;
    const char *name;
    objmap *map;
    int found, too_many;
};

static int phdr_cb(struct dl_phdr_info *info, size_t size, void *data)
{
    (void)size;
    struct phdr_search *s = data;
    if ((uintptr_t)info->dlpi_addr != s->base || !info->dlpi_name ||
        strcmp(info->dlpi_name, s->name) != 0)
        return 0;
    s->found = 1;
    for (size_t i = 0; i < info->dlpi_phnum; i++) {
        const ElfW(Phdr) *ph = &info->dlpi_phdr[i];
        if (ph->p_type != PT_LOAD || ph->p_memsz == 0)
            continue;
        if (s->map->n == MAX_SEGMENTS) {
            s->too_many = 1;
            break;
        }
        uintptr_t start = s->base + (uintptr_t)ph->p_vaddr;
        uintptr_t end = start + (uintptr_t)ph->p_memsz;
        if (end < start)
            continue;
        segment *g = &s->map->seg[s->map->n++];
        g->start = start;
        g->end = end;
        g->readable = (ph->p_flags & PF_R) != 0;
        g->executable = (ph->p_flags & PF_X) != 0;
    }
    return 1; /* mutate: '1' -> '0' is the same program: 0 only lets dl_iterate_phdr visit the other objects, which do not match */
}


/* The segments of the object `lm` (matched by its load address and name). */
static int object_map(const struct link_map *lm, objmap *m)
{
    struct phdr_search s = {(uintptr_t)lm->l_addr, lm->l_name ? lm->l_name : "", m, 0, 0};
    m->n = 0;
    dl_iterate_phdr(phdr_cb, &s);
    return s.found && !s.too_many && m->n > 0 ? 0 : -1;
}

/* The segment of m that holds all of [addr, addr + len), readable (or
 * executable when exec), or NULL. */
static const segment *segment_of(const objmap *m, uintptr_t addr, size_t len, int exec)
{
    for (size_t i = 0; i < m->n; i++) {
        const segment *g = &m->seg[i];
        if ((exec ? g->executable : g->readable) && addr >= g->start && addr < g->end && /* mutate: '<' -> '<=' is the same program: every len is at least 1, so addr == end fails the next test anyway */
            len <= g->end - addr)
            return g;
    }
    return NULL;
}

/* Why [ptr, ptr + len) may not be read as an object of that alignment: it
 * must lie in a readable segment of m, aligned.  NULL when it may; always
 * for m NULL, memory the host holds itself. */
static const char *region_problem(const objmap *m, const void *ptr, size_t len, size_t align)
{
    if (!m)
        return NULL;
    uintptr_t a = (uintptr_t)ptr;
    if (!segment_of(m, a, len, 0))
        return "points outside the plugin's mapped segments";
    if (a % align != 0)
        return "is misaligned";
    return NULL;
}

/* Volatile, and not instrumented: the bytes may be another global's redzone
 * under AddressSanitizer, and the loop must not become a memchr that reads
 * the whole segment. */
NO_ASAN static int has_nul(const char *s, size_t n)
{
    const volatile unsigned char *c = (const volatile unsigned char *)s;
    for (size_t i = 0; i < n; i++)
        if (c[i] == 0)
            return 1;
    return 0;
}

/* Why the string s cannot be read (NULL when it can): it must start in a
 * readable segment of m and end with a NUL in that segment. */
static const char *string_problem(const objmap *m, const char *s)
{
    if (!s)
        return "is NULL";
    if (!m)
        return NULL;
    const segment *g = segment_of(m, (uintptr_t)s, 1, 0);
    if (!g)
        return "points outside the plugin's mapped segments";
    if (!has_nul(s, g->end - (uintptr_t)s))
        return "runs to the end of its segment without a terminating NUL";
    return NULL;
}

/* Why a callback cannot be called (NULL when it can): it must point into an
 * executable segment of m. */
static const char *code_problem(const objmap *m, uintptr_t fn)
{
    if (!m)
        return NULL;
    if (segment_of(m, fn, 1, 1))
        return NULL;
    if (segment_of(m, fn, 1, 0))
        return "points at data, not code";
    return "points outside the plugin's mapped segments";
}

/* ---- The checks ---------------------------------------------------------- */

/* Why the plugin's simulation (ABI 1.4) cannot be used (NULL when it can,
 * or has none): its struct must lie in the plugin's segments, with this
 * major's header, a minor not newer, the frozen size of 1.4 at least, and
 * its callbacks in its code (begin and bodies mandatory, event optional). */
static const char *simulation_problem(const objmap *m, const chute_plugin *p, char *why,
                                      size_t len)
{
    const chute_simulation *sim = abi_plugin_simulation(p);
    if (!sim)
        return NULL;
    const char *bad = region_problem(m, sim, sizeof(chute_abi_header), alignof(chute_simulation));
    if (bad)
        return bad;
    size_t frozen =
        sim->hdr.major == CHUTE_ABI_MAJOR ? abi_size(sim->hdr.minor, ABI_SIMULATION) : 0;
    if (frozen == 0 || sim->hdr.size < frozen) {
        snprintf(why, len, "has the header %u.%u, %u bytes: it needs %d.4 to %d.%d and at "
                           "least %zu bytes", sim->hdr.major, sim->hdr.minor, sim->hdr.size,
                 CHUTE_ABI_MAJOR, CHUTE_ABI_MAJOR, CHUTE_ABI_MINOR,
                 (size_t)CHUTE_SIMULATION_SIZE_1_4);
        return why;
    }
    if ((bad = region_problem(m, sim, CHUTE_SIMULATION_SIZE_1_4, alignof(chute_simulation))))
        return bad;
    const struct {
        const char *name;
        uintptr_t addr;
        int optional;
    } cb[] = {{"begin", (uintptr_t)sim->begin, 0},
              {"bodies", (uintptr_t)sim->bodies, 0},
              {"event", (uintptr_t)sim->event, 1}};
    for (size_t i = 0; i < sizeof cb / sizeof cb[0]; i++) {
        if (!cb[i].addr && cb[i].optional)
            continue;
        if (!cb[i].addr) {
            snprintf(why, len, "has no callback '%s' (begin and bodies are mandatory)",
                     cb[i].name);
            return why;
        }
        if ((bad = code_problem(m, cb[i].addr))) {
            snprintf(why, len, "has its callback '%s' (%#jx), which %s", cb[i].name,
                     (uintmax_t)cb[i].addr, bad);
            return why;
        }
    }
    return NULL;
}

/* The notes on the parameters (ABI 1.5), where the struct reaches them:
 * the table inside the plugin, ended within MAX_PARAMS entries, each key
 * one of its parameters (once), each text given a clean line. */
static int check_notes(const chute_plugin *p, const objmap *m, const char *what, char *err,
                       size_t errlen)
{
    const chute_param_note *notes = abi_plugin_notes(p);
    if (!notes)
        return 0;
    char why[96], shown[200];
    const char *bad;
    for (size_t n = 0;; n++) {
        const chute_param_note *q =
            (const chute_param_note *)((uintptr_t)notes + (uintptr_t)n * sizeof *q);
        if ((bad = region_problem(m, q, sizeof *q, alignof(chute_param_note)))) {
            snprintf(err, errlen, "%s: its notes table %s%s", what,
                     n ? "runs outside the plugin's mapped segments (is its end missing?): " : "",
                     bad);
            return -1;
        }
        if (!q->key)
            return 0;
        if (n == MAX_PARAMS) {
            snprintf(err, errlen, "%s: more than %d notes (is the table's end missing?)", what,
                     MAX_PARAMS);
            return -1;
        }
        if ((bad = string_problem(m, q->key))) {
            snprintf(err, errlen, "%s: note %zu: its key %s", what, n + 1, bad);
            return -1;
        }
        int known = 0;
        for (const chute_param *r = p->params; r->key && !known; r++)
            known = strcmp(r->key, q->key) == 0;
        if (!known) {
            snprintf(err, errlen, "%s: note %zu is on '%s', which is not one of its parameters",
                     what, n + 1, show(shown, sizeof shown, q->key));
            return -1;
        }
        for (const chute_param_note *r = notes; r != q; r++)
            if (strcmp(r->key, q->key) == 0) {
                snprintf(err, errlen, "%s: two notes on '%s'", what, q->key);
                return -1;
            }
        const char *texts[3] = {q->required_when, q->typical, q->source};
        static const char *const names[3] = {"required_when", "typical", "source"};
        for (int k = 0; k < 3; k++) {
            if (!texts[k])
                continue;
            if ((bad = string_problem(m, texts[k])) || (bad = text_problem(texts[k], why, sizeof why))) {
                snprintf(err, errlen, "%s: the note on '%s': its %s %s", what, q->key, names[k],
                         bad);
                return -1;
            }
        }
    }
}

/* The major must be this host's and the minor not newer; the size at least
 * the frozen size of the minor the struct declares (what it was built
 * against), never the host's own: a 1.0 plugin is 1.0's size. */
static int check_header_sized(const chute_abi_header *h, const char *what,
                              const char *structure, abi_struct which, char *err, size_t errlen)
{
    if (h->major != CHUTE_ABI_MAJOR || h->minor > CHUTE_ABI_MINOR) {
        snprintf(err, errlen, "%s needs plugin ABI %u.%u; this host provides %d.%d", what,
                 h->major, h->minor, CHUTE_ABI_MAJOR, CHUTE_ABI_MINOR);
        return -1;
    }
    size_t min_size = abi_size(h->minor, which);
    if (min_size == 0) {
        snprintf(err, errlen, "%s: its %s declares ABI %d.%u, which has none (they came with "
                              "1.2)", what, structure, CHUTE_ABI_MAJOR, h->minor);
        return -1;
    }
    if (h->size < min_size) {
        snprintf(err, errlen, "%s: its %s is %u bytes, smaller than the %zu of ABI %d.%u",
                 what, structure, h->size, min_size, CHUTE_ABI_MAJOR, h->minor);
        return -1;
    }
    return 0;
}

static int check_header(const chute_abi_header *h, const char *what, const char *structure,
                        char *err, size_t errlen)
{
    return check_header_sized(h, what, structure, ABI_PLUGIN, err, errlen);
}

/* A field of kind in a config of a plugin of that minor (the LIST field's
 * is the minor's: abi.h). */
static size_t field_size(chute_param_kind kind, unsigned minor)
{
    return kind == CHUTE_PARAM_REAL   ? sizeof(double)
           : kind == CHUTE_PARAM_LIST ? abi_list_size(minor)
                                      : sizeof(int);
}

static size_t field_align(chute_param_kind kind, unsigned minor)
{
    return kind == CHUTE_PARAM_REAL   ? alignof(double)
           : kind == CHUTE_PARAM_LIST ? abi_list_align(minor)
                                      : alignof(int);
}

static const char *field_type(chute_param_kind kind)
{
    return kind == CHUTE_PARAM_REAL      ? "double"
           : kind == CHUTE_PARAM_LIST    ? "chute_list"
           : kind == CHUTE_PARAM_CHOICES ? "unsigned"
                                         : "int";
}

/* q->key has been checked; everything else of q is checked here. */
static int check_param(const chute_plugin *p, const chute_param *q, const objmap *m,
                       const char *what, char *err, size_t errlen)
{
#define BAD(...)                                                              \
    do {                                                                      \
        int n_ = snprintf(err, errlen, "%s: parameter '%s': ", what, q->key); \
        if (n_ > 0 && (size_t)n_ < errlen)                                     \
            snprintf(err + n_, errlen - (size_t)n_, __VA_ARGS__);             \
        return -1;                                                            \
    } while (0)
    char why[96], shown[200];
    const char *bad;
    if (!q->help)
        BAD("no help text");
    if ((bad = string_problem(m, q->help)))
        BAD("its help text (%p) %s", (const void *)q->help, bad);
    if (!*q->help)
        BAD("no help text");
    if ((bad = text_problem(q->help, why, sizeof why)))
        BAD("its help text %s", bad);
    if (!abi_param_kind_known(p->hdr.minor, (int)q->kind))
        BAD("unknown kind %d%s", (int)q->kind,
            q->kind == CHUTE_PARAM_CHOICES ? " (CHUTE_PARAM_CHOICES came with ABI 1.2)" : "");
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
    /* Choices are read only for an enumeration, but a pointer the table
     * holds is checked whatever its kind. */
    if ((q->kind == CHUTE_PARAM_ENUM || q->kind == CHUTE_PARAM_CHOICES) && !q->choices)
        BAD("an enumeration without choices");
    if (q->choices) {
        int n = 0;
        for (;; n++) {
            const char *const *slot = (const char *const *)((uintptr_t)q->choices +
                                                           (uintptr_t)n * sizeof *slot);
            if ((bad = region_problem(m, slot, sizeof *slot, alignof(const char *)))) {
                if (n == 0)
                    BAD("its choices array (%p) %s", (const void *)q->choices, bad);
                BAD("its choices array runs outside the plugin's mapped segments after %d "
                    "choices (is its NULL missing?)", n);
            }
            const char *c = *slot;
            if (!c)
                break;
            if (n == MAX_CHOICES)
                BAD("more than %d choices (is the list's NULL missing?)", MAX_CHOICES);
            if ((bad = string_problem(m, c)))
                BAD("choice %d (%p) %s", n + 1, (const void *)c, bad);
            if (!loader_valid_id(c))
                BAD("choice '%s' is not [a-z0-9_]+", show(shown, sizeof shown, c));
        }
        if ((q->kind == CHUTE_PARAM_ENUM || q->kind == CHUTE_PARAM_CHOICES) && n == 0)
            BAD("an enumeration without choices");
        if (q->kind == CHUTE_PARAM_CHOICES) {
            if (n > 32)
                BAD("%d choices: a set holds at most 32", n);
            for (int i = 0; i < n; i++)
                if (strcmp(q->choices[i], "all") == 0)
                    BAD("choice 'all' means every choice of a set: choose another name");
            double bits = n == 32 ? 4294967295.0 : (double)((1u << n) - 1u);
            if (q->min != 0 || q->max != 0)
                BAD("range [%g, %g]: a set's is [0, 0]", q->min, q->max);
            if (q->need == CHUTE_PARAM_DEFAULT &&
                !(q->default_value >= 1 && q->default_value <= bits &&
                  q->default_value == floor(q->default_value)))
                BAD("default %g is not a non-empty set of its %d choices (bits 1 to %.0f)",
                    q->default_value, n, bits);
        }
        if (q->kind == CHUTE_PARAM_ENUM && q->need == CHUTE_PARAM_DEFAULT &&
            !(q->default_value >= 0 && q->default_value < n &&
              q->default_value == floor(q->default_value)))
            BAD("default %g is not one of its %d choices", q->default_value, n);
    }
    if (q->kind == CHUTE_PARAM_BOOL && q->need == CHUTE_PARAM_DEFAULT &&
        q->default_value != 0 && q->default_value != 1)
        BAD("boolean default %g is neither 0 nor 1", q->default_value);
    /* From ABI 1.1 the table says what it means: no default that is never
     * used, and the range of a choice is its indices.  (1.0 tables are
     * taken as they are: the fields were unused.) */
    if (abi_params_mean_it(p->hdr.minor)) {
        if (q->need != CHUTE_PARAM_DEFAULT && q->default_value != 0)
            BAD("a default of %g, but the parameter is %s: give 0", q->default_value,
                q->need == CHUTE_PARAM_REQUIRED ? "required" : "optional");
        int last = 1;
        if (q->kind == CHUTE_PARAM_ENUM)
            for (last = 0; q->choices[last + 1]; last++)
                ;
        if ((q->kind == CHUTE_PARAM_ENUM || q->kind == CHUTE_PARAM_BOOL) &&
            (q->min != 0 || q->max != last))
            BAD("range [%g, %g]: a %s's is [0, %d], its choices' indices", q->min, q->max,
                q->kind == CHUTE_PARAM_BOOL ? "boolean" : "choice", last);
    }
    if (q->offset % field_align(q->kind, p->hdr.minor) != 0 || q->offset > p->config_size ||
        p->config_size - q->offset < field_size(q->kind, p->hdr.minor))
        BAD("offset %zu does not fit a %s in the %zu-byte config", q->offset,
            field_type(q->kind), p->config_size);
    return 0;
#undef BAD
}

/* The struct's fields (header checked, hdr.size bytes readable).  m: the
 * plugin's segments, every pointer checked against them before it is
 * followed; NULL for a struct of the host's own. */
static int check_plugin(const chute_plugin *p, const objmap *m, const char *what, char *err,
                        size_t errlen)
{
    char why[96], shown[200];
    const char *bad;
    if (!p->id) {
        snprintf(err, errlen, "%s: no id", what);
        return -1;
    }
    if ((bad = string_problem(m, p->id))) {
        snprintf(err, errlen, "%s: its id (%p) %s", what, (const void *)p->id, bad);
        return -1;
    }
    if (!loader_valid_id(p->id)) {
        snprintf(err, errlen, "%s: its id '%s' is not [a-z0-9_]+", what,
                 show(shown, sizeof shown, p->id));
        return -1;
    }
    if (loader_reserved_id(p->id)) {
        snprintf(err, errlen, "%s: the id '%s' is the name of a host section; choose another",
                 what, p->id);
        return -1;
    }
    if (!p->summary) {
        snprintf(err, errlen, "%s: no summary", what);
        return -1;
    }
    if ((bad = string_problem(m, p->summary))) {
        snprintf(err, errlen, "%s: its summary (%p) %s", what, (const void *)p->summary, bad);
        return -1;
    }
    if (!*p->summary) {
        snprintf(err, errlen, "%s: no summary", what);
        return -1;
    }
    if ((bad = text_problem(p->summary, why, sizeof why))) {
        snprintf(err, errlen, "%s: its summary %s", what, bad);
        return -1;
    }
    const char *missing = !p->create ? "create" : !p->run ? "run" : !p->destroy ? "destroy" : NULL;
    if (missing) {
        snprintf(err, errlen, "%s: missing mandatory callback '%s'", what, missing);
        return -1;
    }
    const struct {
        const char *name;
        uintptr_t addr;
    } callbacks[] = {{"create", (uintptr_t)p->create},
                     {"run", (uintptr_t)p->run},
                     {"destroy", (uintptr_t)p->destroy}};
    for (size_t i = 0; i < sizeof callbacks / sizeof callbacks[0]; i++)
        if ((bad = code_problem(m, callbacks[i].addr))) {
            snprintf(err, errlen, "%s: its callback '%s' (%#jx) %s", what, callbacks[i].name,
                     (uintmax_t)callbacks[i].addr, bad);
            return -1;
        }
    /* The callbacks of later minors, where the struct reaches them (a 1.0
     * plugin's struct ends before: nothing of it is read there). */
    if (abi_plugin_contract(p) && (bad = code_problem(m, (uintptr_t)p->contract))) {
        snprintf(err, errlen, "%s: its callback 'contract' (%#jx) %s", what,
                 (uintmax_t)(uintptr_t)p->contract, bad);
        return -1;
    }
    if (abi_plugin_update(p) && (bad = code_problem(m, (uintptr_t)p->update))) {
        snprintf(err, errlen, "%s: its callback 'update' (%#jx) %s", what,
                 (uintmax_t)(uintptr_t)p->update, bad);
        return -1;
    }
    char simwhy[256];
    if ((bad = simulation_problem(m, p, simwhy, sizeof simwhy))) {
        snprintf(err, errlen, "%s: its simulation %s", what, bad);
        return -1;
    }
    if (p->config_size > MAX_CONFIG_SIZE) {
        snprintf(err, errlen, "%s: its config_size %zu is more than the %u bytes a config may have",
                 what, p->config_size, MAX_CONFIG_SIZE);
        return -1;
    }
    if (!p->params) {
        snprintf(err, errlen, "%s: no parameter table (an empty one is just CHUTE_PARAM_END)",
                 what);
        return -1;
    }
    for (size_t n = 0;; n++) {
        /* Integer arithmetic: the table's address is not trusted yet. */
        const chute_param *q =
            (const chute_param *)((uintptr_t)p->params + (uintptr_t)n * sizeof *q);
        if ((bad = region_problem(m, q, sizeof *q, alignof(chute_param)))) {
            if (n == 0)
                snprintf(err, errlen, "%s: its parameter table (%p) %s", what,
                         (const void *)p->params, bad);
            else
                snprintf(err, errlen,
                         "%s: its parameter table runs outside the plugin's mapped segments "
                         "after %zu entries (is the table's end missing?)", what, n);
            return -1;
        }
        if (!q->key)
            break;
        if (n == MAX_PARAMS) {
            snprintf(err, errlen, "%s: more than %d parameters (is the table's end missing?)",
                     what, MAX_PARAMS);
            return -1;
        }
        if ((bad = string_problem(m, q->key))) {
            snprintf(err, errlen, "%s: parameter %zu: its key (%p) %s", what, n + 1,
                     (const void *)q->key, bad);
            return -1;
        }
        if (!loader_valid_id(q->key)) {
            snprintf(err, errlen, "%s: parameter key '%s' is not [a-z0-9_]+", what,
                     show(shown, sizeof shown, q->key));
            return -1;
        }
        for (const chute_param *r = p->params; r != q; r++)
            if (strcmp(r->key, q->key) == 0) {
                snprintf(err, errlen, "%s: duplicate parameter key '%s'", what, q->key);
                return -1;
            }
        if (check_param(p, q, m, what, err, errlen) != 0)
            return -1;
    }
    return check_notes(p, m, what, err, errlen);
}

int loader_check_plugin(const chute_plugin *p, const char *what, char *err, size_t errlen)
{
    if (check_header(&p->hdr, what, "plugin struct", err, errlen) != 0)
        return -1;
    return check_plugin(p, NULL, what, err, errlen);
}

/* The entry symbol at addr (from dlsym on the object lm): defined by that
 * object itself, a data object at least min_size bytes (its ELF size in
 * *size), aligned, and inside a readable segment of m.  Nothing at addr is
 * read here. */
static int check_entry_symbol(const void *addr, const char *name, const struct link_map *lm,
                              const objmap *m, size_t min_size, size_t align, size_t *size,
                              const char *what, char *err, size_t errlen)
{
    Dl_info info;
    struct link_map *owner = NULL;
    if (!dladdr1(addr, &info, (void **)&owner, RTLD_DL_LINKMAP) || !owner) {
        snprintf(err, errlen, "%s: its entry symbol '%s' (%p) is not inside any loaded object",
                 what, name, addr);
        return -1;
    }
    if (owner != lm) {
        /* The main program's link map has an empty name. */
        char other[1024] = "the program";
        if (owner->l_name && *owner->l_name) {
            snprintf(other, sizeof other, "'%s'", owner->l_name);
            clean_text(other);
        }
        snprintf(err, errlen, "%s: its entry symbol '%s' is defined in %s, not in the plugin",
                 what, name, other);
        return -1;
    }
    const ElfW(Sym) *sym = NULL;
    if (!dladdr1(addr, &info, (void **)&sym, RTLD_DL_SYMENT) || !sym) {
        snprintf(err, errlen, "%s: its entry symbol '%s' has no entry in its symbol table", what,
                 name);
        return -1;
    }
    if (info.dli_saddr != addr) {
        snprintf(err, errlen, "%s: its entry symbol '%s' lies inside another symbol", what, name);
        return -1;
    }
    /* ELF32_ST_TYPE and ELF64_ST_TYPE are the same: the low four bits. */
    unsigned type = ELF64_ST_TYPE(sym->st_info);
    if (type != STT_OBJECT) {
        if (type == STT_FUNC)
            snprintf(err, errlen, "%s: its entry symbol '%s' is a function, not a data object",
                     what, name);
        else
            snprintf(err, errlen,
                     "%s: its entry symbol '%s' is not a data object (ELF symbol type %u)", what,
                     name, type);
        return -1;
    }
    *size = (size_t)sym->st_size;
    if (*size < min_size) {
        snprintf(err, errlen, "%s: its entry symbol '%s' is %zu bytes, smaller than a plugin header",
                 what, name, *size);
        return -1;
    }
    if ((uintptr_t)addr % align != 0) {
        snprintf(err, errlen, "%s: its entry symbol '%s' (%p) is misaligned", what, name, addr);
        return -1;
    }
    if (region_problem(m, addr, *size, 1)) {
        snprintf(err, errlen,
                 "%s: its entry symbol '%s' lies outside the plugin's readable segments", what,
                 name);
        return -1;
    }
    return 0;
}

/* ---- Files and directories ----------------------------------------------- */

static const char *base_name(const char *path)
{
    const char *slash = strrchr(path, '/');
    return slash ? slash + 1 : path;
}

static const char *file_type(mode_t mode)
{
    return S_ISDIR(mode)    ? "a directory"
           : S_ISFIFO(mode) ? "a FIFO"
           : S_ISCHR(mode)  ? "a character device"
           : S_ISBLK(mode)  ? "a block device"
           : S_ISSOCK(mode) ? "a socket"
                            : "not a file";
}

/* Why st lets a user other than root or us replace what it is or holds (as
 * ssh distrusts such key files), into why; 0 when it does not.  A directory
 * with the sticky bit may be writable by others: they cannot replace files
 * they do not own. */
static int distrust(const struct stat *st, int dir, char *why, size_t len)
{
    uid_t me = geteuid();
    if (st->st_uid != 0 && st->st_uid != me) {
        snprintf(why, len, "owned by uid %ju, neither root nor the effective user (uid %ju)",
                 (uintmax_t)st->st_uid, (uintmax_t)me);
        return 1;
    }
    mode_t w = st->st_mode & (S_IWGRP | S_IWOTH);
    if (w && !(dir && (st->st_mode & S_ISVTX))) {
        snprintf(why, len, "writable by %s%s (mode %04o)",
                 w == (S_IWGRP | S_IWOTH) ? "group and others" : w == S_IWGRP ? "group" : "others",
                 dir ? " without the sticky bit" : "", (unsigned)(st->st_mode & 07777));
        return 1;
    }
    return 0;
}

/* A search directory: 0 to search it, 1 to pass it over silently (it does
 * not exist), -1 to pass it over with the reason in why. */
static int check_dir(const char *dir, char *why, size_t len)
{
    struct stat st;
    char how[160];
    if (stat(dir, &st) != 0) {
        if (errno == ENOENT || errno == ENOTDIR)
            return 1;
        snprintf(why, len, "plugin directory '%s': %s", dir, strerror(errno));
        return -1;
    }
    if (!S_ISDIR(st.st_mode)) {
        snprintf(why, len, "plugin directory '%s' is not a directory", dir);
        return -1;
    }
    if (distrust(&st, 1, how, sizeof how)) {
        snprintf(why, len, "plugin directory '%s' is not trusted: %s", dir, how);
        return -1;
    }
    return 0;
}

/* The directory part of path ("." for none), into buf. */
static void dir_name(const char *path, char *buf, size_t len)
{
    const char *slash = strrchr(path, '/');
    if (!slash)
        snprintf(buf, len, ".");
    else if (slash == path)
        snprintf(buf, len, "/");
    else
        snprintf(buf, len, "%.*s", (int)(slash - path), path);
}

/* A directory that holds a plugin: 0 trusted, else -1 with why. */
static int check_parent(const char *path, const char *dir, char *why, size_t len)
{
    struct stat st;
    char how[160];
    if (stat(dir, &st) != 0) {
        snprintf(why, len, "cannot load '%s': its directory '%s': %s", path, dir,
                 strerror(errno));
        return -1;
    }
    if (distrust(&st, 1, how, sizeof how)) {
        snprintf(why, len, "'%s' is not trusted: its directory '%s' is %s", path, dir, how);
        return -1;
    }
    return 0;
}

/* A plugin file before it is opened: 0 when it is a regular file that no one
 * but root or us can replace (see loader.h), with its stat in *st; 1 when it
 * does not exist; -1 otherwise.  why says which in a message either way. */
static int check_file(const char *path, struct stat *st, char *why, size_t len)
{
    char how[160], dir[4200];
    if (stat(path, st) != 0) {
        int e = errno;
        snprintf(why, len, "cannot load '%s': %s", path, strerror(e));
        return e == ENOENT || e == ENOTDIR ? 1 : -1;
    }
    /* Opening a FIFO blocks, a device may act on open: stat first. */
    if (!S_ISREG(st->st_mode)) {
        snprintf(why, len, "'%s' is not a regular file but %s", path, file_type(st->st_mode));
        return -1;
    }
    if (distrust(st, 0, how, sizeof how)) {
        snprintf(why, len, "'%s' is not trusted: it is %s", path, how);
        return -1;
    }
    dir_name(path, dir, sizeof dir);
    if (check_parent(path, dir, why, len) != 0)
        return -1;
    /* Through a symbolic link, the directory that really holds it. */
    char real[4096], real_dir[4200];
    if (!realpath(path, real)) {
        snprintf(why, len, "cannot load '%s': %s", path, strerror(errno));
        return -1;
    }
    dir_name(real, real_dir, sizeof real_dir);
    if (strcmp(real_dir, dir) != 0 && check_parent(path, real_dir, why, len) != 0)
        return -1;
    return 0;
}

int loader_trusted_file(const char *path, char *why, size_t len)
{
    struct stat st;
    return check_file(path, &st, why, len) == 0 ? 0 : -1;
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
    return check_plugin(entry, m, what, err, errlen);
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
    if (loader_valid_id(name_id) && find_builtin(name_id)) {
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

/* A string of the module's: present, readable in its segments, one clean
 * line, not empty.  NULL when it is, else why (in buf). */
static const char *module_string_problem(const objmap *m, const char *s, char *buf, size_t len)
{
    const char *bad = string_problem(m, s);
    if (bad)
        return bad;
    if (!*s)
        return "is empty";
    char why[96];
    if ((bad = text_problem(s, why, sizeof why))) {
        snprintf(buf, len, "%s", bad);
        return buf;
    }
    return NULL;
}

/* A module's constant is checked against the range of the [canopy] key
 * that would override it (key): the range a system file's own value gets. */
static int check_constant(const chute_constant *k, const char *name, const char *key,
                          double lo, double hi, const objmap *m, const char *what, char *err,
                          size_t errlen)
{
    char buf[160];
    const char *bad = module_string_problem(m, k->source, buf, sizeof buf);
    if (bad) {
        snprintf(err, errlen, "%s: the source of its constant '%s' %s", what, name, bad);
        return -1;
    }
    if (isnan(k->value))
        return 0; /* not given, and the source says so */
    if (!(k->value >= lo) || !(k->value <= hi)) {
        snprintf(err, errlen, "%s: its constant '%s' is %g, outside [%g, %g] (the range of "
                              "[canopy] %s)", what, name, k->value, lo, hi, key);
        return -1;
    }
    return 0;
}

static int check_canopy_entry(const void *entry, const objmap *m, const char *what, char *err,
                              size_t errlen)
{
    const chute_canopy_module *cm = entry;
    char buf[160], shown[200];
    const char *bad;
    if ((bad = string_problem(m, cm->id))) {
        snprintf(err, errlen, "%s: its id %s", what, bad);
        return -1;
    }
    if (!loader_valid_id(cm->id)) {
        snprintf(err, errlen, "%s: its id '%s' is not [a-z0-9_]+", what,
                 show(shown, sizeof shown, cm->id));
        return -1;
    }
    if ((bad = module_string_problem(m, cm->summary, buf, sizeof buf))) {
        snprintf(err, errlen, "%s: its summary %s", what, bad);
        return -1;
    }
    const chute_canopy_constants *c = cm->constants;
    if (!c) {
        snprintf(err, errlen, "%s: no constants", what);
        return -1;
    }
    if ((bad = region_problem(m, c, sizeof(chute_abi_header), alignof(chute_canopy_constants)))) {
        snprintf(err, errlen, "%s: its constants (%p) %s", what, (const void *)c, bad);
        return -1;
    }
    size_t frozen =
        c->hdr.major == CHUTE_ABI_MAJOR ? abi_size(c->hdr.minor, ABI_CANOPY_CONSTANTS) : 0;
    if (frozen == 0 || c->hdr.size < frozen) {
        snprintf(err, errlen, "%s: its constants' header says ABI %u.%u, %u bytes; this host "
                              "reads %d.2 to %d.%d, at least %zu bytes", what, c->hdr.major,
                 c->hdr.minor, c->hdr.size, CHUTE_ABI_MAJOR, CHUTE_ABI_MAJOR, CHUTE_ABI_MINOR,
                 (size_t)CHUTE_CANOPY_CONSTANTS_SIZE_1_2);
        return -1;
    }
    if ((bad = region_problem(m, c, c->hdr.size, 1))) {
        snprintf(err, errlen, "%s: its constants (%u bytes) %s", what, c->hdr.size, bad);
        return -1;
    }
    if ((bad = string_problem(m, c->id))) {
        snprintf(err, errlen, "%s: its constants' id %s", what, bad);
        return -1;
    }
    if (strcmp(c->id, cm->id) != 0) {
        snprintf(err, errlen, "%s: its constants are for '%s', not '%s'", what,
                 show(shown, sizeof shown, c->id), cm->id);
        return -1;
    }
    if (c->fill_law < 0 || c->fill_law >= CHUTE_FILL_LAW_COUNT_) {
        snprintf(err, errlen, "%s: its filling law %d is not one of chute_fill_law", what,
                 c->fill_law);
        return -1;
    }
    if (c->fill_law == CHUTE_FILL_HAAK && c->filling != &chute_filling_eqn3 &&
        c->filling != &chute_filling_eqn18) {
        snprintf(err, errlen, "%s: CHUTE_FILL_HAAK takes one of libchuteperf's models "
                              "(&chute_filling_eqn3, &chute_filling_eqn18), %s", what,
                 c->filling ? "not a copy" : "and its filling is NULL");
        return -1;
    }
    if (c->fill_law != CHUTE_FILL_HAAK && c->filling) {
        snprintf(err, errlen, "%s: only CHUTE_FILL_HAAK takes a filling model", what);
        return -1;
    }
    if (check_constant(&c->growth_exponent, "growth_exponent", "growth_exponent",
                       CANOPY_RANGE_GROWTH_EXPONENT, m, what, err, errlen) != 0 ||
        check_constant(&c->cx, "cx", "cx", CANOPY_RANGE_CX, m, what, err, errlen) != 0 ||
        check_constant(&c->fill_constant, "fill_constant", "fill_constant",
                       CANOPY_RANGE_FILL_CONSTANT, m, what, err, errlen) != 0 ||
        check_constant(&c->cd0, "cd0", "drag_coefficient", CANOPY_RANGE_CD0, m, what, err,
                       errlen) != 0 ||
        check_constant(&c->added_mass_coefficient, "added_mass_coefficient",
                       "added_mass_coefficient", CANOPY_RANGE_ADDED_MASS, m, what, err,
                       errlen) != 0 ||
        check_constant(&c->projected_diameter_ratio, "projected_diameter_ratio",
                       "projected_diameter_ratio", CANOPY_RANGE_PROJECTED_DIAMETER_RATIO, m,
                       what, err, errlen) != 0)
        return -1;
    if ((bad = module_string_problem(m, c->reference_area, buf, sizeof buf))) {
        snprintf(err, errlen, "%s: its reference area %s", what, bad);
        return -1;
    }
    return 0;
}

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
    if (find_builtin(p->id) == p)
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

/* The file <dir>/<id><suffix> of the first search directory that has it:
 * 1 with its path when it is a trusted regular file; -1 with the reason
 * when it is not (not a regular file, or one that another user could have
 * replaced: the id is refused, never taken from a later directory, which
 * would run another plugin than the one the user's search path names); 0
 * when no directory has the file. */
static int search_dirs(loader *ld, const char *id, const char *suffix, char *path, size_t len,
                       char *err, size_t errlen)
{
    for (size_t i = 0; i < ld->n_dirs; i++) {
        char why[2048];
        struct stat st;
        snprintf(path, len, "%s/%s%s", ld->dirs[i], id, suffix);
        int rc = check_file(path, &st, why, sizeof why);
        if (rc == 0)
            return 1;
        if (rc < 0) {
            snprintf(err, errlen, "%s (it comes first in the search path for '%s': fix its "
                                  "permissions, or take its directory out of "
                                  "CHUTEPERF_PLUGIN_PATH)", why, id);
            return -1;
        }
    }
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

/* ---- Scanning the search directories ------------------------------------- */

static int by_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Calls fn(ctx, dir, id, path, why) for each <id>.so of the search
 * directories (each <id>.canopy.so when canopies), in order, sorted by name
 * within a directory: why NULL for a trusted regular file, else the reason
 * it is passed over.  A directory that is passed over is reported with id
 * NULL. */
static void walk_dirs(loader *ld, int canopies,
                      void (*fn)(void *, size_t, const char *, const char *, const char *),
                      void *ctx)
{
    const size_t sl = canopies ? strlen(CANOPY_SUFFIX) : 3;
    for (size_t i = 0; i < ld->n_dirs; i++) {
        char why[2048];
        int rc = check_dir(ld->dirs[i], why, sizeof why);
        if (rc > 0)
            continue;
        if (rc < 0) {
            fn(ctx, i, NULL, ld->dirs[i], why);
            continue;
        }
        DIR *dir = opendir(ld->dirs[i]);
        if (!dir) {
            snprintf(why, sizeof why, "plugin directory '%s': %s", ld->dirs[i], strerror(errno));
            fn(ctx, i, NULL, ld->dirs[i], why);
            continue;
        }
        char **names = NULL;
        size_t n = 0, cap = 0;
        struct dirent *de;
        while ((de = readdir(dir)) != NULL) {
            size_t len = strlen(de->d_name);
            if (len <= sl || len - sl >= 72 ||
                strcmp(de->d_name + len - sl, canopies ? CANOPY_SUFFIX : ".so") != 0)
                continue;
            if (!canopies && len > strlen(CANOPY_SUFFIX) &&
                strcmp(de->d_name + len - strlen(CANOPY_SUFFIX), CANOPY_SUFFIX) == 0)
                continue; /* a canopy module, not a method */
            char id[72];
            memcpy(id, de->d_name, len - sl);
            id[len - sl] = '\0';
            if (!loader_valid_id(id)) {
                /* Never a plugin (no chain can name it): said, not loaded. */
                char shown[160];
                snprintf(why, sizeof why, canopies
                                              ? "'%s/%s': its name is not <type>" CANOPY_SUFFIX
                                                " with a type of [a-z0-9_]+, so no [canopy] "
                                                "type can name it"
                                              : "'%s/%s': its name is not <id>.so with an id of "
                                                "[a-z0-9_]+, so no chain can name it",
                         ld->dirs[i], show(shown, sizeof shown, de->d_name));
                fn(ctx, i, "", ld->dirs[i], why);
                continue;
            }
            if (n == cap) {
                size_t nc = cap ? 2 * cap : 16;
                char **nn = realloc(names, nc * sizeof *nn);
                if (!nn)
                    break;
                names = nn;
                cap = nc;
            }
            if (!(names[n] = strdup(de->d_name)))
                break;
            n++;
        }
        closedir(dir);
        if (n)
            qsort(names, n, sizeof *names, by_name);
        for (size_t k = 0; k < n; k++) {
            char path[4200], id[72];
            struct stat st;
            snprintf(path, sizeof path, "%s/%s", ld->dirs[i], names[k]);
            snprintf(id, sizeof id, "%.*s", (int)(strlen(names[k]) - sl), names[k]);
            int frc = check_file(path, &st, why, sizeof why);
            if (frc <= 0) /* > 0: gone since readdir */
                fn(ctx, i, id, path, frc == 0 ? NULL : why);
            free(names[k]);
        }
        free(names);
    }
}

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
    walk_dirs(ld, canopies, scan_cb, &s);
    for (size_t k = 0; k < s.n_won; k++)
        free(s.won[k].path);
    free(s.won);
}

void loader_scan(loader *ld, void (*fn)(void *ctx, const loader_entry *e), void *ctx)
{
    for (size_t i = 0; i < N_BUILTINS; i++) {
        loader_entry e = {LOADER_ENTRY_BUILTIN, builtins[i]->id, builtins[i], NULL, NULL, NULL,
                          0, NULL};
        fn(ctx, &e);
    }
    scan_files(ld, 0, fn, ctx);
}

void loader_scan_canopies(loader *ld, void (*fn)(void *ctx, const loader_entry *e), void *ctx)
{
    scan_files(ld, 1, fn, ctx);
}

struct suggest_ctx {
    const char *word;
    const char *best;
    char buf[72];
};

static void suggest_cb(void *c, size_t dir, const char *id, const char *path, const char *why)
{
    (void)dir;
    (void)path;
    struct suggest_ctx *s = c;
    if (!id || why)
        return;
    if (suggest_better(s->word, id, s->best) == id || strcmp(s->word, id) == 0) {
        snprintf(s->buf, sizeof s->buf, "%s", id);
        s->best = s->buf;
    }
}

/* The closest of the built-in names (name(i) for i < n) and the files of
 * the search directories (canopy modules when canopies) to id. */
static const char *suggest_from(loader *ld, const char *id, const char *(*name)(size_t),
                                size_t n, int canopies)
{
    struct suggest_ctx s = {id, NULL, ""};
    for (size_t i = 0; i < n; i++) {
        if (strcmp(name(i), id) == 0)
            return name(i);
        s.best = suggest_better(id, name(i), s.best);
    }
    if (s.best) {
        snprintf(s.buf, sizeof s.buf, "%s", s.best);
        s.best = s.buf;
    }
    walk_dirs(ld, canopies, suggest_cb, &s);
    if (!s.best)
        return NULL;
    snprintf(ld->suggestion, sizeof ld->suggestion, "%s", s.best);
    return ld->suggestion;
}

static const char *builtin_name(size_t i)
{
    return builtins[i]->id;
}

static const char *canopy_name(size_t i)
{
    return canopy_at(i)->id;
}

const char *loader_suggest(loader *ld, const char *id)
{
    return suggest_from(ld, id, builtin_name, N_BUILTINS, 0);
}

const char *loader_suggest_canopy(loader *ld, const char *id)
{
    return suggest_from(ld, id, canopy_name, canopy_count(), 1);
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
