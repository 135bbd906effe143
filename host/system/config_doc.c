/* The INI document: a system file read line by line with file:line
 * messages, its sections and keys indexed, and the --set values read as
 * lines of it would be. */
#include "system/config_internal.h"

#include "base/suggest.h"
#include "base/text.h"

#include <errno.h>
#include <ini.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- Reading the file --------------------------------------------------- */

static uint64_t hash_pair(const char *a, const char *b)
{
    uint64_t h = 1469598103934665603ull; /* FNV-1a */
    for (const unsigned char *p = (const unsigned char *)a; *p; p++)
        h = (h ^ *p) * 1099511628211ull;
    h = (h ^ 0xFF) * 1099511628211ull; /* a byte no text holds separates the two */
    for (const unsigned char *p = (const unsigned char *)b; b && *p; p++)
        h = (h ^ *p) * 1099511628211ull;
    return h;
}

char *config_strdup(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d)
        memcpy(d, s, n);
    return d;
}

void doc_fail(ini_doc *d, int line, const char *fmt, ...)
{
    if (d->failed)
        return;
    d->failed = 1;
    int n = line > 0   ? snprintf(d->err, d->errlen, "%s:%d: ", d->path, line)
            : line < 0 && (size_t)-line <= d->n_sets
                ? snprintf(d->err, d->errlen, "%s: %s '%.200s%s': ", d->path,
                           d->sets[-line - 1].option, d->sets[-line - 1].text,
                           strlen(d->sets[-line - 1].text) > 200 ? "..." : "")
                : snprintf(d->err, d->errlen, "%s: ", d->path);
    if (n < 0 || (size_t)n >= d->errlen)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(d->err + n, d->errlen - (size_t)n, fmt, ap);
    va_end(ap);
}

/* The slot of (a, b) in ix: where it is, or the empty slot where it would
 * go.  `at` gives the pair of the item in a slot. */
static size_t *doc_index_find(const doc_index *ix, const char *a, const char *b,
                          void (*at)(const ini_doc *, size_t, const char **, const char **),
                          const ini_doc *d)
{
    size_t mask = ix->cap - 1;
    for (size_t i = (size_t)hash_pair(a, b) & mask;; i = (i + 1) & mask) {
        size_t *slot = &ix->slot[i];
        if (!*slot)
            return slot;
        const char *x, *y;
        at(d, *slot - 1, &x, &y);
        if (strcmp(x, a) == 0 && (!b || strcmp(y, b) == 0))
            return slot;
    }
}

static void entry_pair(const ini_doc *d, size_t i, const char **a, const char **b)
{
    *a = d->entries[i].section;
    *b = d->entries[i].key;
}

static void section_pair(const ini_doc *d, size_t i, const char **a, const char **b)
{
    *a = d->sections[i].name;
    *b = NULL;
}

/* Room for one more item: grow (and rehash the n items) at half full. */
static int doc_index_reserve(doc_index *ix, size_t n, const ini_doc *d,
                         void (*at)(const ini_doc *, size_t, const char **, const char **))
{
    if (2 * (n + 1) <= ix->cap)
        return 0;
    doc_index grown = {NULL, ix->cap ? 2 * ix->cap : 64};
    grown.slot = calloc(grown.cap, sizeof *grown.slot);
    if (!grown.slot)
        return -1;
    for (size_t i = 0; i < n; i++) {
        const char *a, *b;
        at(d, i, &a, &b);
        *doc_index_find(&grown, a, b, at, d) = i + 1;
    }
    free(ix->slot);
    *ix = grown;
    return 0;
}

static const char *trim_left(const char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    return s;
}

/* What a line may hold: valid UTF-8 without control characters (a tab is
 * a blank; CR only as part of a CRLF line end).  Returns 0, or -1 with the
 * failure recorded. */
static int check_text(ini_doc *d, const char *str, int len)
{
    const unsigned char *p = (const unsigned char *)str;
    int end = len;
    while (end > 0 && (p[end - 1] == '\n' || p[end - 1] == '\r'))
        end--;
    for (int i = 0; i < end;) {
        size_t n = text_utf8_length(p + i, (size_t)(end - i));
        if (n == 0) {
            doc_fail(d, d->line, "byte 0x%02X at column %d is not UTF-8: a system file is "
                                 "UTF-8 text", p[i], i + 1);
            return -1;
        }
        unsigned long code = text_utf8_code(p + i, n);
        if (code == '\r') {
            doc_fail(d, d->line, "a carriage return at column %d, not at a line's end: lines "
                                 "that end in CR alone (old Mac OS) make the file one line; "
                                 "a system file's lines end in LF or CR LF (convert it: tr "
                                 "'\\r' '\\n')", i + 1);
            return -1;
        }
        /* A tab is a blank; a byte-order mark may open the file. */
        if (text_is_control(code) && code != '\t' && !(code == 0xFEFF && d->line == 1 && i == 0)) {
            doc_fail(d, d->line, "%s character U+%04lX at column %d: a system file is text",
                     code < 0xA0 ? "control" : "invisible formatting", code, i + 1);
            return -1;
        }
        i += (int)n;
    }
    return 0;
}

/* Record section `name` (a new one) at `line`.  Returns 0, or -1 with the
 * failure recorded. */
static int doc_add_section(ini_doc *d, const char *name, int line)
{
    if (doc_index_reserve(&d->by_section, d->n_sections, d, section_pair) != 0) {
        doc_fail(d, line, "out of memory");
        return -1;
    }
    size_t *slot = doc_index_find(&d->by_section, name, NULL, section_pair, d);
    if (*slot) {
        doc_fail(d, line, "duplicate section [%s] (first at line %d)", name,
                 d->sections[*slot - 1].line);
        return -1;
    }
    /* Besides the host's, a section configures a stage of the chain:
     * a file has no more of them than a chain has stages. */
    if (!config_host_table(name) && ++d->stage_sections > CONFIG_MAX_CHAIN) {
        doc_fail(d, line, "section [%s]: more than %d sections besides the host's "
                          "(one per stage of a chain at most)", name, CONFIG_MAX_CHAIN);
        return -1;
    }
    if (d->n_sections == d->cap_sections) {
        size_t cap = d->cap_sections ? 2 * d->cap_sections : 16;
        section_rec *ns = realloc(d->sections, cap * sizeof *ns);
        if (!ns) {
            doc_fail(d, line, "out of memory");
            return -1;
        }
        d->sections = ns;
        d->cap_sections = cap;
    }
    d->sections[d->n_sections].name = config_strdup(name);
    d->sections[d->n_sections].line = line;
    if (!d->sections[d->n_sections].name) {
        doc_fail(d, line, "out of memory");
        return -1;
    }
    *slot = ++d->n_sections;
    return 0;
}

/* A section's line, "[name]": nothing after the ']' but a comment, no '['
 * in the name, the name at most 48 characters and new.  Returns 0, or -1
 * with the failure recorded. */
static int read_section_line(ini_doc *d, const char *s)
{
    const char *end = strchr(s, ']');
    if (end) {
        /* nothing after the ']' but blanks or a comment */
        const char *after = trim_left(end + 1);
        if (*after && *after != ';' && *after != '#' && *after != '\n' && *after != '\r') {
            doc_fail(d, d->line, "text after the section's name: '%.*s' (a section line is "
                                 "[name] alone, or with a comment)",
                     (int)strcspn(s, "\r\n") > 60 ? 60 : (int)strcspn(s, "\r\n"), s);
            return -1;
        }
        if (memchr(s + 1, '[', (size_t)(end - s - 1))) {
            doc_fail(d, d->line, "a section's name holds '[': '%.*s'",
                     (int)strcspn(s, "\r\n") > 60 ? 60 : (int)strcspn(s, "\r\n"), s);
            return -1;
        }
        size_t len = (size_t)(end - s - 1);
        if (len > 48) {
            doc_fail(d, d->line, "section name is longer than 48 characters");
            return -1;
        }
        char name[64];
        memcpy(name, s + 1, len);
        name[len] = '\0';
        if (doc_add_section(d, name, d->line) != 0)
            return -1;
    }
    return 0;
}

/* The line-counting reader that gives inih's handler its line numbers (the
 * packaged inih passes none).  It also catches what inih would let through
 * silently: NUL bytes, text that is not UTF-8 or holds control characters,
 * overlong lines (inih would split them), overlong or duplicate section
 * names (inih truncates them), and more lines than a system file has (inih
 * counts lines in an int). */
static char *doc_reader(char *str, int num, void *stream)
{
    ini_doc *d = stream;
    if (d->failed)
        return NULL;
    int i = 0, c = 0;
    while (i < num - 1 && (c = getc(d->f)) != EOF) {
        if (c == '\0') {
            doc_fail(d, d->line + 1, "NUL byte in the file: a system file is text");
            return NULL;
        }
        str[i++] = (char)c;
        if (c == '\n')
            break;
    }
    if (i == 0 && c == EOF) {
        if (ferror(d->f))
            doc_fail(d, 0, "read error: %s", strerror(errno));
        return NULL;
    }
    str[i] = '\0';
    if (d->line == CONFIG_MAX_LINES) {
        doc_fail(d, 0, "more than %d lines: not a system file", CONFIG_MAX_LINES);
        return NULL;
    }
    d->line++;
    if (str[i - 1] != '\n' && i == num - 1) {
        int next = getc(d->f);
        if (next != EOF && next != '\n') {
            doc_fail(d, d->line, "line is longer than %d characters", CONFIG_MAX_LINE);
            return NULL;
        }
    }
    if (check_text(d, str, i) != 0)
        return NULL;
    /* the limit exact, in characters (the line valid UTF-8 by now), its
     * line end aside */
    {
        int end = i, chars = 0;
        if (end > 0 && str[end - 1] == '\n')
            end--;
        if (end > 0 && str[end - 1] == '\r')
            end--;
        for (int k = 0; k < end; k++)
            chars += ((unsigned char)str[k] & 0xC0) != 0x80;
        if (chars > CONFIG_MAX_LINE) {
            doc_fail(d, d->line, "line is longer than %d characters", CONFIG_MAX_LINE);
            return NULL;
        }
    }
    const char *s = trim_left(str);
    if (*s && *s != '[' && *s != ';' && *s != '#' && *s != '\n' && *s != '\r') {
        /* a key's line: key = value (inih also takes ':', which a system
         * file does not) */
        size_t eq = strcspn(s, "="), colon = strcspn(s, ":");
        if (colon < eq) {
            doc_fail(d, d->line, "'%.*s': a key and its value are joined by '=' (key = value), "
                                 "not ':'", (int)strcspn(s, "\r\n") > 60 ? 60 : (int)strcspn(s, "\r\n"), s);
            return NULL;
        }
    }
    if (*s == '[' && read_section_line(d, s) != 0)
        return NULL;
    return str;
}

static void fail_unknown_key(ini_doc *d, int line, const char *section, const char *key,
                             const chute_param *table)
{
    const char *best = NULL;
    for (const chute_param *p = table; p->key; p++)
        best = suggest_better(key, p->key, best);
    if (best)
        doc_fail(d, line, "[%s] unknown key '%s' (did you mean '%s'?)", section, key, best);
    else
        doc_fail(d, line, "[%s] unknown key '%s' (see 'chuteperf describe %s')", section, key,
                 section);
}

/* Store section.key = value, read at `line` (a --set's: negative).  Returns
 * 0, or -1 with the failure recorded. */
static int doc_add_entry(ini_doc *d, const char *section, const char *key, const char *value,
                         int line)
{
    /* What a file may hold is bounded as it is read, not after: a key that
     * a host section does not have is refused at once, and the keys and
     * values stored (those of the stages' sections, whose tables are known
     * only once the chain is) are at most CONFIG_MAX_TEXT bytes. */
    const chute_param *host = config_host_table(section);
    if (host && !known_key(host, key) && strcmp(section, "dispersion") != 0 &&
        !(strcmp(section, "strength") == 0 && is_member_key(key))) {
        fail_unknown_key(d, line, section, key, host);
        return -1;
    }
    d->text_bytes += strlen(section) + strlen(key) + strlen(value) + 3;
    if (d->text_bytes > CONFIG_MAX_TEXT) {
        doc_fail(d, line, "the keys and values up to here exceed %d MiB: not a system file",
                 CONFIG_MAX_TEXT >> 20);
        return -1;
    }
    if (doc_index_reserve(&d->by_key, d->n_entries, d, entry_pair) != 0) {
        doc_fail(d, line, "out of memory");
        return -1;
    }
    size_t *slot = doc_index_find(&d->by_key, section, key, entry_pair, d);
    if (*slot && line < 0 && d->entries[*slot - 1].line > 0) {
        /* --set: the file's value is replaced, and the option answers for it */
        entry *e = &d->entries[*slot - 1];
        char *v = config_strdup(value);
        if (!v) {
            doc_fail(d, line, "out of memory");
            return -1;
        }
        free(e->value);
        e->value = v;
        e->line = line;
        return 0;
    }
    if (*slot) {
        int first = d->entries[*slot - 1].line;
        if (first < 0)
            doc_fail(d, line, "[%s] '%s' is set twice (first by %s '%s')", section, key,
                     d->sets[-first - 1].option, d->sets[-first - 1].text);
        else
            doc_fail(d, line, "[%s] duplicate key '%s' (first given at line %d)", section, key,
                     first);
        return -1;
    }
    if (d->n_entries == d->cap_entries) {
        size_t cap = d->cap_entries ? 2 * d->cap_entries : 32;
        entry *ne = realloc(d->entries, cap * sizeof *ne);
        if (!ne) {
            doc_fail(d, line, "out of memory");
            return -1;
        }
        d->entries = ne;
        d->cap_entries = cap;
    }
    entry *e = &d->entries[d->n_entries];
    e->section = config_strdup(section);
    e->key = config_strdup(key);
    e->value = config_strdup(value);
    e->line = line;
    e->consumed = 0;
    d->n_entries++;
    if (!e->section || !e->key || !e->value) {
        doc_fail(d, line, "out of memory");
        return -1;
    }
    *slot = d->n_entries;
    return 0;
}

static int doc_handler(void *user, const char *section, const char *key, const char *value)
{
    ini_doc *d = user;
    if (d->failed)
        return 0;
    if (!*key) {
        doc_fail(d, d->line, "a key is missing before '='");
        return 0;
    }
    if (!*section) {
        doc_fail(d, d->line, "'%s' is outside any section: start the file with [system]", key);
        return 0;
    }
    if (strlen(key) > 64) {
        doc_fail(d, d->line, "[%s] key '%.20s...' is longer than 64 characters", section, key);
        return 0;
    }
    return doc_add_entry(d, section, key, value, d->line) == 0;
}

void doc_free(ini_doc *d)
{
    for (size_t i = 0; i < d->n_entries; i++) {
        free(d->entries[i].section);
        free(d->entries[i].key);
        free(d->entries[i].value);
    }
    free(d->entries);
    for (size_t i = 0; i < d->n_sections; i++)
        free(d->sections[i].name);
    free(d->sections);
    free(d->by_key.slot);
    free(d->by_section.slot);
}

/* Parse d->f (already open) into entries and sections. */
int doc_read(ini_doc *d)
{
    /* inih's options are process-wide variables in Debian's build. */
    ini_allow_multiline = false;     /* an indented line is not a continuation */
    ini_stop_on_first_error = true;
    /* room for a line of CONFIG_MAX_LINE characters of 4 bytes and "\r\n\0":
     * the limit is counted in characters (doc_reader) */
    ini_max_line = 4 * CONFIG_MAX_LINE + 3;
    ini_inline_comment_prefixes = (char *)";#";
    int rc = ini_parse_stream(doc_reader, d, doc_handler, d);
    if (d->failed)
        return -1;
    if (rc > 0) {
        /* inih stops at the first error, the line the reader gave it last;
         * its own count is an int, so ours names the line. */
        doc_fail(d, d->line, "syntax error: expected '[section]', 'key = value' or a comment");
        return -1;
    }
    if (rc < 0) {
        doc_fail(d, 0, "cannot parse (inih error %d)", rc);
        return -1;
    }
    if (d->n_sections == 0) {
        doc_fail(d, 0, "no sections: not a system file (see 'chuteperf describe')");
        return -1;
    }
    return 0;
}

const section_rec *doc_section(const ini_doc *d, const char *name)
{
    if (!d->by_section.cap)
        return NULL;
    size_t *slot = doc_index_find(&d->by_section, name, NULL, section_pair, d);
    return *slot ? &d->sections[*slot - 1] : NULL;
}

entry *doc_get(ini_doc *d, const char *section, const char *key)
{
    if (!d->by_key.cap)
        return NULL;
    size_t *slot = doc_index_find(&d->by_key, section, key, entry_pair, d);
    return *slot ? &d->entries[*slot - 1] : NULL;
}

/* A --set without the dot between section and key, as in
 * "canopy_nominal_diameter=30 ft": where what comes before '=' starts with a
 * section's name (the host's, or one the file has) and a '_', '-', ':' or a
 * blank, the spelling that was meant, into out; else 0. */
static int set_slip(const ini_doc *d, const char *text, const char *eq, char *out, size_t outlen)
{
    const char *s0 = trim_left(text);
    size_t n = (size_t)(eq - s0), best = 0;
    const char *sec = NULL;
    size_t n_host = host_section_count();
    for (size_t i = 0; i < n_host + d->n_sections; i++) {
        const char *name = i < n_host ? host_section_name(i) : d->sections[i - n_host].name;
        size_t len = strlen(name);
        if (len > best && len + 1 < n && strncmp(s0, name, len) == 0 &&
            strchr("_-: \t", s0[len])) {
            best = len;
            sec = name;
        }
    }
    if (!sec)
        return 0;
    const char *k = s0 + best + 1;
    while (*k == ' ' || *k == '\t')
        k++;
    size_t klen = (size_t)(eq - k);
    while (klen && (k[klen - 1] == ' ' || k[klen - 1] == '\t'))
        klen--;
    snprintf(out, outlen, "%s.%.*s=%.60s", sec, (int)(klen < 64 ? klen : 64), k, trim_left(eq + 1));
    return klen > 0;
}

/* --set section.key=VALUE, each in place of the file's value (or beside
 * the file's keys), read as a line of the file would be; its messages name
 * the option (line -(k + 1)). */
int doc_apply_sets(ini_doc *d)
{
    for (size_t k = 0; k < d->n_sets; k++) {
        int line = -(int)(k + 1);
        const char *text = d->sets[k].text;
        size_t len = strlen(text);
        if (len > CONFIG_MAX_LINE) {
            doc_fail(d, line, "longer than %d characters, as no line of a system file may be",
                     CONFIG_MAX_LINE);
            return -1;
        }
        int saved = d->line;
        d->line = line;
        int bad = check_text(d, text, (int)len);
        d->line = saved;
        if (bad)
            return -1;
        const char *eq = strchr(text, '=');
        const char *dot = eq ? memchr(text, '.', (size_t)(eq - text)) : NULL;
        char section[64], key[72];
        const char *s0 = trim_left(text), *k0 = dot ? trim_left(dot + 1) : NULL;
        size_t slen = dot ? (size_t)(dot - s0) : 0, klen = dot ? (size_t)(eq - k0) : 0;
        while (slen && (s0[slen - 1] == ' ' || s0[slen - 1] == '\t'))
            slen--;
        while (klen && (k0[klen - 1] == ' ' || k0[klen - 1] == '\t'))
            klen--;
        if (!eq || !dot || dot < s0 || slen == 0 || klen == 0) {
            char meant[200];
            if (eq && !dot && set_slip(d, text, eq, meant, sizeof meant))
                doc_fail(d, line, "expected section.key=VALUE: did you mean '%s'?", meant);
            else
                doc_fail(d, line, "expected section.key=VALUE, as in load.weight=250 lb");
            return -1;
        }
        if (s0 + slen != dot || k0 != dot + 1) {
            /* 'load .weight=...': the key is one word, section.key */
            doc_fail(d, line, "a blank around the '.' of section.key: write '%.*s.%.*s' with "
                              "none", (int)(slen < 48 ? slen : 48), s0, (int)(klen < 64 ? klen : 64),
                     k0);
            return -1;
        }
        if (slen > 48) {
            doc_fail(d, line, "section name is longer than 48 characters");
            return -1;
        }
        if (klen > 64) {
            doc_fail(d, line, "key '%.20s...' is longer than 64 characters", k0);
            return -1;
        }
        memcpy(section, s0, slen);
        section[slen] = '\0';
        memcpy(key, k0, klen);
        key[klen] = '\0';
        /* [dispersion]'s keys are section.key (or section.key[i]) themselves:
         * --set dispersion.load.weight='normal(250 lb, 15 lb)' */
        int dispersion = !strcmp(section, "dispersion");
        if ((!dispersion && memchr(key, '.', klen)) || strchr(section, '[') ||
            strchr(section, ']')) {
            doc_fail(d, line, "expected section.key=VALUE, as in load.weight=250 lb");
            return -1;
        }
        char value[CONFIG_MAX_LINE + 1];
        const char *v0 = trim_left(eq + 1);
        size_t vlen = strlen(v0);
        /* an inline comment, as in the file: ';' or '#' after a blank */
        for (size_t i = 1; i < vlen; i++)
            if ((v0[i] == ';' || v0[i] == '#') && (v0[i - 1] == ' ' || v0[i - 1] == '\t')) {
                vlen = i;
                break;
            }
        while (vlen && (v0[vlen - 1] == ' ' || v0[vlen - 1] == '\t'))
            vlen--;
        memcpy(value, v0, vlen);
        value[vlen] = '\0';
        if (!doc_section(d, section) && doc_add_section(d, section, line) != 0)
            return -1;
        if (doc_add_entry(d, section, key, value, line) != 0)
            return -1;
    }
    return 0;
}

/* Any key of [section] that the table does not declare is an error. */
int reject_unknown_keys(ini_doc *d, const char *section, const chute_param *table)
{
    for (size_t i = 0; i < d->n_entries; i++) {
        entry *e = &d->entries[i];
        if (strcmp(e->section, section) == 0 && !e->consumed && !known_key(table, e->key)) {
            fail_unknown_key(d, e->line, section, e->key, table);
            return -1;
        }
    }
    return 0;
}

entry *config_require(ini_doc *d, const char *section, const char *key)
{
    entry *e = doc_get(d, section, key);
    if (!e) {
        const section_rec *sec = doc_section(d, section);
        const chute_param *t = config_host_table(section);
        const char *help = "";
        for (; t && t->key; t++)
            if (strcmp(t->key, key) == 0)
                help = t->help;
        if (sec)
            doc_fail(d, sec->line, "[%s] missing required key '%s' (%s)", section, key, help);
        else
            doc_fail(d, 0, "missing section [%s] with '%s' (%s)", section, key, help);
    }
    return e;
}
