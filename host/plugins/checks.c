/* _GNU_SOURCE: dladdr1 (RTLD_DL_SYMENT, RTLD_DL_LINKMAP), dlinfo and
 * dl_iterate_phdr, with which a plugin's entry symbol and the pointers it
 * holds are checked against the object that holds them before any is
 * followed. */
#define _GNU_SOURCE

/* The checks of what a plugin hands the host: text fit to print, every
 * pointer and string against the object's own segments, the plugin's
 * struct and parameter table, its entry symbol, a canopy module's entry. */
#include "plugins/checks.h"

#include "base/text.h"

#include "chuteperf/physics.h"

#include <dlfcn.h>
#include <elf.h>
#include <errno.h>
#include <link.h>
#include <math.h>
#include <stdalign.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_PARAMS 256
#define MAX_CHOICES 256
/* Far above what any parameter table fills (256 lists of 264 bytes): a
 * config_size beyond it is garbage, not a struct. */
#define MAX_CONFIG_SIZE (1u << 20)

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
const char *loader_show(char *buf, size_t len, const char *s)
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
void clean_text(char *s)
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
int object_map(const struct link_map *lm, objmap *m)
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
const char *string_problem(const objmap *m, const char *s)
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
                     what, n + 1, loader_show(shown, sizeof shown, q->key));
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
int check_header_sized(const chute_abi_header *h, const char *what,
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

/* The message of a refused parameter q (of the plugin `what`): returns -1
 * from the check that refuses it. */
#define BAD(...)                                                              \
    do {                                                                      \
        int n_ = snprintf(err, errlen, "%s: parameter '%s': ", what, q->key); \
        if (n_ > 0 && (size_t)n_ < errlen)                                     \
            snprintf(err + n_, errlen - (size_t)n_, __VA_ARGS__);             \
        return -1;                                                            \
    } while (0)

/* q's help, kind, dimension, need and range. */
static int check_param_kind(const chute_plugin *p, const chute_param *q, const objmap *m,
                            const char *what, char *err, size_t errlen)
{
    char why[96];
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
    return 0;
}

/* q's choices: each a readable [a-z0-9_]+ string, NULL-ended; a set's at
 * most 32 and without 'all'; the default one of them. */
static int check_param_choices(const chute_param *q, const objmap *m, const char *what,
                               char *err, size_t errlen)
{
    char shown[200];
    const char *bad;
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
                BAD("choice '%s' is not [a-z0-9_]+", loader_show(shown, sizeof shown, c));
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
    return 0;
}

/* q->key has been checked; everything else of q is checked here. */
static int check_param(const chute_plugin *p, const chute_param *q, const objmap *m,
                       const char *what, char *err, size_t errlen)
{
    if (check_param_kind(p, q, m, what, err, errlen) != 0 ||
        check_param_choices(q, m, what, err, errlen) != 0)
        return -1;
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
}
#undef BAD

/* The plugin's id (valid, not a host section's) and its summary. */
static int check_plugin_strings(const chute_plugin *p, const objmap *m, const char *what,
                                char *err, size_t errlen)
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
                 loader_show(shown, sizeof shown, p->id));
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
    return 0;
}

/* Its callbacks: the mandatory ones, each in an executable segment, and the
 * simulation's. */
static int check_plugin_callbacks(const chute_plugin *p, const objmap *m, const char *what,
                                  char *err, size_t errlen)
{
    const char *bad;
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
    return 0;
}

/* Its parameter table, up to its end: each entry readable, its key valid
 * and not given twice, the rest of it (check_param). */
static int check_param_table(const chute_plugin *p, const objmap *m, const char *what,
                             char *err, size_t errlen)
{
    char shown[200];
    const char *bad;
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
                     loader_show(shown, sizeof shown, q->key));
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
    return 0;
}

/* The struct's fields (header checked, hdr.size bytes readable).  m: the
 * plugin's segments, every pointer checked against them before it is
 * followed; NULL for a struct of the host's own. */
int loader_check_one(const chute_plugin *p, const objmap *m, const char *what, char *err,
                 size_t errlen)
{
    if (check_plugin_strings(p, m, what, err, errlen) != 0 ||
        check_plugin_callbacks(p, m, what, err, errlen) != 0)
        return -1;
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
    if (check_param_table(p, m, what, err, errlen) != 0)
        return -1;
    return check_notes(p, m, what, err, errlen);
}

/* The entry symbol at addr (from dlsym on the object lm): defined by that
 * object itself, a data object at least min_size bytes (its ELF size in
 * *size), aligned, and inside a readable segment of m.  Nothing at addr is
 * read here. */
int check_entry_symbol(const void *addr, const char *name, const struct link_map *lm,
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

/* ---- A canopy module's entry -------------------------------------------- */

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

int check_canopy_entry(const void *entry, const objmap *m, const char *what, char *err,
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
                 loader_show(shown, sizeof shown, cm->id));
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
                 loader_show(shown, sizeof shown, c->id), cm->id);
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
