/* Loader tests: every deliberately broken plugin of tests/plugins/ is
 * refused with a message that names its file and the reason, and without
 * anything in the message a terminal would act on; the built-in stages pass
 * the same checks; files that are not regular or not trusted are passed over
 * by loader_find and loader_scan; a stage that fails or writes a NaN is
 * named. */
#include "check.h"

#include "chuteperf/physics.h"

#include "engine/chain.h"
#include "system/config.h"
#include "plugins/loader.h"

#include <errno.h>
#include <fcntl.h>
#include <malloc.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

/* This host's ABI as its messages write it, and the minor after it (the
 * broken plugin newer_minor declares that one). */
#define STR_(x) #x
#define STR(x) STR_(x)
#define HOST_ABI STR(CHUTE_ABI_MAJOR) "." STR(CHUTE_ABI_MINOR)
#define NEXT_MINOR STR(HOST_NEXT_MINOR)

static const char *dir;

/* 1 when s holds no C0 control character, DEL, or C1 (as UTF-8): nothing
 * of a refused plugin's strings reaches the terminal raw. */
static int printable(const char *s)
{
    for (const unsigned char *c = (const unsigned char *)s; *c; c++)
        if (*c < 0x20 || *c == 0x7f || (c[0] == 0xc2 && c[1] >= 0x80 && c[1] <= 0x9f))
            return 0;
    return 1;
}

static void refused(loader *ld, const char *name, const char *reason)
{
    char path[4096], err[2048] = "";
    snprintf(path, sizeof path, "%s/%s.so", dir, name);
    const chute_plugin *p = NULL;
    int rc = loader_open_file(ld, path, &p, err, sizeof err);
    CHECK(rc != 0, "%s: was accepted", name);
    CHECK_CONTAINS(err, path, name);
    CHECK_CONTAINS(err, reason, name);
    CHECK(printable(err), "%s: the message carries a control character", name);
    printf("%-18s -> %s\n", name, err);
}

static void test_broken(void)
{
    char err[2048];
    loader *ld = loader_new(NULL, err, sizeof err);
    refused(ld, "no_entry", "no symbol 'chute_plugin_entry_v1'");
    refused(ld, "v2_symbol", "needs plugin ABI 2.0; this host provides " HOST_ABI);
    refused(ld, "wrong_major", "needs plugin ABI 2.0; this host provides " HOST_ABI);
    refused(ld, "newer_minor", "needs plugin ABI 1." NEXT_MINOR "; this host provides " HOST_ABI);
    refused(ld, "size_too_small", "is 8 bytes, smaller than the");
    refused(ld, "no_run", "missing mandatory callback 'run'");
    refused(ld, "dup_key", "duplicate parameter key 'a'");
    refused(ld, "bad_default", "parameter 'a': default 50 is outside its range [0, 10]");
    refused(ld, "bad_enum_default", "parameter 'mode': default 2 is not one of its 2 choices");
    refused(ld, "unused_default", "parameter 'b': a default of 5, but the parameter is required: give 0");
    refused(ld, "choice_range", "parameter 'mode': range [0, 2]: a choice's is [0, 1], its choices' indices");
    /* CHUTE_PARAM_CHOICES, a set (ABI 1.2) */
    refused(ld, "set_old_minor", "parameter 'set': unknown kind 5 (CHUTE_PARAM_CHOICES came with ABI 1.2)");
    refused(ld, "set_all", "parameter 'set': choice 'all' means every choice of a set: choose another name");
    refused(ld, "set_too_many", "parameter 'set': 33 choices: a set holds at most 32");
    refused(ld, "set_default_empty", "parameter 'set': default 0 is not a non-empty set of its 2 choices (bits 1 to 3)");
    refused(ld, "set_default_beyond", "parameter 'set': default 4 is not a non-empty set of its 2 choices (bits 1 to 3)");
    refused(ld, "set_range", "parameter 'set': range [0, 1]: a set's is [0, 0]");
    refused(ld, "bad_offset", "parameter 'a': offset 16 does not fit a double");
    refused(ld, "wrong_id", "declares the id 'another_id'; a plugin's id must match its file name");
    refused(ld, "inflation", "the id 'inflation' is a built-in stage's");
    refused(ld, "does_not_exist", "cannot load");
    /* ABI and id rules at their edges. */
    refused(ld, "major_zero", "needs plugin ABI 0.0; this host provides " HOST_ABI);
    refused(ld, "size_overstated", "its entry symbol 'chute_plugin_entry_v1' is");
    refused(ld, "size_overstated", "bytes, smaller than the 4096 its header declares");
    refused(ld, "short_id", "declares the id 'short_i'; a plugin's id must match its file name");
    refused(ld, "long_id", "declares the id 'long_idx'; a plugin's id must match its file name");
    refused(ld, "canopy", "the id 'canopy' is the name of a host section; choose another");
    refused(ld, "strength", "the id 'strength' is the name of a host section; choose another");

    /* The entry symbol: checked by its ELF size and type before it is read. */
    refused(ld, "garbage", "needs plugin ABI 44510.61374; this host provides " HOST_ABI);
    refused(ld, "garbage_body", "its id (0x4141414141414141) points outside the plugin's "
                                "mapped segments");
    refused(ld, "tiny_entry", "its entry symbol 'chute_plugin_entry_v1' is 4 bytes, smaller "
                              "than a plugin header");
    refused(ld, "header_only", "its entry symbol 'chute_plugin_entry_v1' is 8 bytes, smaller "
                               "than the");
    refused(ld, "function_entry", "its entry symbol 'chute_plugin_entry_v1' is a function, not "
                                  "a data object");
    /* A thread-local's address is this thread's copy: in no object, or not
     * the plugin's, depending on where the TLS block was allocated. */
    refused(ld, "tls_entry", "its entry symbol 'chute_plugin_entry_v1'");
    refused(ld, "entry_in_dep", "its entry symbol 'chute_plugin_entry_v1' is defined in '");
    refused(ld, "entry_in_dep", "libentry_dep.so', not in the plugin");

    /* Every pointer of the struct, into the plugin's own segments. */
    const char *outside = "points outside the plugin's mapped segments";
    refused(ld, "id_outside", "its id (0x1000) points outside the plugin's mapped segments");
    refused(ld, "summary_libc", "its summary (0x");
    refused(ld, "summary_libc", outside);
    refused(ld, "params_outside", "its parameter table (0x1000) points outside");
    refused(ld, "params_libc", "its parameter table (0x");
    refused(ld, "params_libc", outside);
    refused(ld, "params_misaligned", "its parameter table (0x");
    refused(ld, "params_misaligned", ") is misaligned");
    refused(ld, "key_outside", "parameter 1: its key (0x2000) points outside");
    refused(ld, "help_outside", "parameter 'a': its help text (0x");
    refused(ld, "help_outside", outside);
    refused(ld, "choices_outside", "parameter 'mode': its choices array (0x3000) points outside");
    refused(ld, "choices_libc", "parameter 'mode': its choices array (0x");
    refused(ld, "choices_libc", outside);
    refused(ld, "choices_misaligned", ") is misaligned");
    refused(ld, "choice_outside", "parameter 'mode': choice 2 (0x1000) points outside");
    refused(ld, "create_libc", "its callback 'create' (0x");
    refused(ld, "create_libc", outside);
    refused(ld, "create_small", "its callback 'create' (0x1000) points outside");
    refused(ld, "run_data", "its callback 'run' (0x");
    refused(ld, "run_data", ") points at data, not code");
    refused(ld, "sim_no_begin", "its simulation has no callback 'begin'");
    refused(ld, "sim_old_header", "its simulation has the header 1.3");
    refused(ld, "sim_outside", "its simulation points outside the plugin's mapped segments");
    refused(ld, "note_unknown_key", "note 1 is on 'no_such_key', which is not one of its parameters");
    refused(ld, "note_escape", "the note on 'a': its typical ");
    refused(ld, "note_outside", "its notes table points outside the plugin's mapped segments");
    refused(ld, "destroy_free", "its callback 'destroy' (0x");
    refused(ld, "destroy_free", outside);
    refused(ld, "config_huge", "its config_size 1099511627776 is more than the 1048576 bytes");

    /* What would reach the terminal or JSON: no control characters, UTF-8. */
    refused(ld, "summary_escape", "its summary has a control character (0x1b) at byte 33");
    refused(ld, "summary_tab", "its summary has a control character (0x09) at byte 9");
    refused(ld, "summary_del", "its summary has a control character (0x7f) at byte 19");
    refused(ld, "summary_c1", "its summary has a control character (U+009B) at byte 19");
    refused(ld, "summary_bad_utf8", "its summary is not valid UTF-8 at byte 25 (0xe9)");
    refused(ld, "summary_overlong", "its summary is not valid UTF-8 at byte 18 (0xc0)");
    refused(ld, "summary_surrogate", "its summary is not valid UTF-8 at byte 12 (0xed)");
    refused(ld, "summary_bidi", "its summary has a format character (U+202E) at byte 24");
    refused(ld, "summary_isolate", "its summary has a format character (U+2067) at byte 24");
    refused(ld, "help_newline", "parameter 'a': its help text has a control character (0x0a)");
    refused(ld, "help_escape", "parameter 'a': its help text has a control character (0x1b)");
    refused(ld, "help_truncated_utf8", "parameter 'a': its help text is not valid UTF-8 at "
                                       "byte 9 (0xe2)");
    /* Refused strings are quoted escaped, never raw. */
    refused(ld, "id_binary", "its id '\\x1b[2J\\xffx' is not [a-z0-9_]+");
    refused(ld, "key_escape", "parameter key 'a\\x1b[2J' is not [a-z0-9_]+");
    refused(ld, "choice_escape", "choice 't\\x1b]0;pwned\\x07' is not [a-z0-9_]+");

    /* The checks let real UTF-8 through. */
    {
        const chute_plugin *u = NULL;
        char upath[4096];
        snprintf(upath, sizeof upath, "%s/utf8_ok.so", dir);
        CHECK(loader_open_file(ld, upath, &u, err, sizeof err) == 0, "utf8_ok refused: %s", err);
        CHECK(u && strstr(u->summary, "Haak \xc2\xa7 4"), "utf8_ok has its summary");
    }
    /* An id that runs unterminated to the end of its segment, where the
     * toolchain lets the plugin arrange that (see unterminated.c). */
    {
        const chute_plugin *u = NULL;
        char upath[4096];
        snprintf(upath, sizeof upath, "%s/unterminated.so", dir);
        if (loader_open_file(ld, upath, &u, err, sizeof err) == 0 &&
            !strncmp(u->summary, "not arranged", 12)) {
            printf("SKIP unterminated: %s\n", u->summary);
        } else {
            refused(ld, "unterminated", "its id (0x");
            refused(ld, "unterminated", ") runs to the end of its segment without a "
                                        "terminating NUL");
        }
    }

    const chute_plugin *p = NULL;
    char path[4096];
    snprintf(path, sizeof path, "%s/good.so", dir);
    CHECK(loader_open_file(ld, path, &p, err, sizeof err) == 0, "good.so refused: %s", err);
    CHECK(p && !strcmp(p->id, "good"), "good.so has its id");
    /* The same id again from elsewhere is a duplicate. */
    CHECK(loader_find(ld, "good", &p, err, sizeof err) == 0, "cached lookup: %s", err);
    /* The shortest id, one character: q.so. */
    snprintf(path, sizeof path, "%s/q.so", dir);
    CHECK(loader_open_file(ld, path, &p, err, sizeof err) == 0 && p && !strcmp(p->id, "q"),
          "q.so, the one-character id: %s", err);
    loader_free(ld);

    for (size_t i = 0; i < loader_builtin_count(); i++) {
        const chute_plugin *b = loader_builtin(i);
        char what[64];
        snprintf(what, sizeof what, "built-in stage '%s'", b->id);
        CHECK(loader_check_plugin(b, what, err, sizeof err) == 0, "%s: %s", what, err);
    }
}

static void test_ids(void)
{
    CHECK(loader_valid_id("static_line"), "static_line is an id");
    CHECK(!loader_valid_id("../static_line"), "a path is not an id");
    CHECK(!loader_valid_id("/usr/lib/x"), "an absolute path is not an id");
    CHECK(!loader_valid_id("Static"), "upper case is not an id");
    CHECK(!loader_valid_id(""), "empty is not an id");
    /* every host section's name is one the loader keeps from plugins */
    for (size_t i = 0; i < config_host_section_count(); i++) {
        const char *name = config_host_section(i, NULL);
        CHECK(loader_reserved_id(name), "host section [%s] is a name the loader keeps", name);
    }
    CHECK(!loader_reserved_id("inflation"), "a stage's id is not kept");
    char err[2048];
    loader *ld = loader_new(NULL, err, sizeof err);
    const chute_plugin *p;
    CHECK(loader_find(ld, "../etc/x", &p, err, sizeof err) != 0, "path id refused");
    CHECK_CONTAINS(err, "never a path", "path id message");
    CHECK(loader_find(ld, "infaltion", &p, err, sizeof err) != 0, "unknown id refused");
    CHECK_CONTAINS(err, "did you mean 'inflation'?", "unknown id suggestion");
    loader_free(ld);
}

/* Search directories are named without trailing slashes, the root as "/". */
static void test_dir_names(void)
{
    char err[2048] = "";
    const char *saved = getenv("CHUTEPERF_PLUGIN_PATH");
    char *copy = saved ? strdup(saved) : NULL;
    setenv("CHUTEPERF_PLUGIN_PATH", "/:/tmp///", 1);
    loader *ld = loader_new(NULL, err, sizeof err);
    CHECK(ld != NULL, "loader_new: %s", err);
    if (ld) {
        CHECK(loader_dir_count(ld) >= 2 && strcmp(loader_dir(ld, 0), "/") == 0 &&
                  strcmp(loader_dir(ld, 1), "/tmp") == 0,
              "directories '/' and '/tmp///' are '%s' and '%s'", loader_dir(ld, 0),
              loader_dir_count(ld) > 1 ? loader_dir(ld, 1) : "");
        loader_free(ld);
    }
    if (copy) {
        setenv("CHUTEPERF_PLUGIN_PATH", copy, 1);
        free(copy);
    } else {
        unsetenv("CHUTEPERF_PLUGIN_PATH");
    }
}

static void test_relative_path_env(void)
{
    char err[2048] = "";
    const char *saved = getenv("CHUTEPERF_PLUGIN_PATH");
    char *copy = saved ? strdup(saved) : NULL;
    setenv("CHUTEPERF_PLUGIN_PATH", "/tmp:relative/plugins", 1);
    loader *ld = loader_new(NULL, err, sizeof err);
    CHECK(ld == NULL, "a relative CHUTEPERF_PLUGIN_PATH entry is refused");
    CHECK_CONTAINS(err, "'relative/plugins' is a relative directory", "relative path message");
    loader_free(ld);
    if (copy) {
        setenv("CHUTEPERF_PLUGIN_PATH", copy, 1);
        free(copy);
    } else {
        unsetenv("CHUTEPERF_PLUGIN_PATH");
    }
}

/* ---- Files that are not regular, or not trusted ------------------------- */

static char work[4096]; /* a fresh directory for the trees below */

/* work/name, created with exactly `mode` (chmod: the umask does not apply). */
static const char *make_dir(const char *name, mode_t mode)
{
    static char paths[16][4200];
    static int next;
    char *out = paths[next++ % 16];
    snprintf(out, sizeof paths[0], "%s/%s", work, name);
    CHECK(mkdir(out, 0700) == 0 && chmod(out, mode) == 0, "mkdir %s: %s", out, strerror(errno));
    return out;
}

/* tests/broken/<name>.so copied to to_dir/<as>.so with exactly `mode`. */
static void copy_plugin(const char *name, const char *to_dir, const char *as, mode_t mode)
{
    char from[4200], to[4200];
    snprintf(from, sizeof from, "%s/%s.so", dir, name);
    snprintf(to, sizeof to, "%s/%s.so", to_dir, as);
    FILE *in = fopen(from, "rb");
    int fd = open(to, O_WRONLY | O_CREAT | O_TRUNC, 0600);
    FILE *out = fd >= 0 ? fdopen(fd, "wb") : NULL;
    int ok = in && out;
    char buf[8192];
    size_t n;
    while (ok && (n = fread(buf, 1, sizeof buf, in)) > 0)
        ok = fwrite(buf, 1, n, out) == n;
    if (in)
        fclose(in);
    if (out)
        ok = fclose(out) == 0 && ok;
    else if (fd >= 0)
        close(fd);
    CHECK(ok && chmod(to, mode) == 0, "copy %s to %s: %s", from, to, strerror(errno));
}

/* loader_find(id) with CHUTEPERF_PLUGIN_PATH=path: its status, err. */
static int find_in(const char *path, const char *id, char *err, size_t errlen)
{
    setenv("CHUTEPERF_PLUGIN_PATH", path, 1);
    loader *ld = loader_new(NULL, err, errlen);
    if (!ld)
        return -2;
    const chute_plugin *p = NULL;
    int rc = loader_find(ld, id, &p, err, errlen);
    if (rc == 0 && (!p || strcmp(p->id, id) != 0))
        rc = -3;
    loader_free(ld);
    return rc;
}

/* find_in is refused with a message containing want (and printable). */
static void find_refused(const char *what, const char *path, const char *id, const char *want)
{
    char err[2048] = "";
    int rc = find_in(path, id, err, sizeof err);
    CHECK(rc == -1, "%s: loader_find gives %d (%s)", what, rc, err);
    CHECK_CONTAINS(err, want, what);
    CHECK(printable(err), "%s: the message carries a control character", what);
    printf("%-18s -> %s\n", what, err);
}

static void find_accepted(const char *what, const char *path, const char *id)
{
    char err[2048] = "";
    int rc = find_in(path, id, err, sizeof err);
    CHECK(rc == 0, "%s: loader_find gives %d (%s)", what, rc, err);
}

/* What loader_scan reported, as "<kind> <id> <path> [<winner>|<reason>]"
 * lines. */
struct scan_log {
    char text[16384];
    size_t len;
};

static void log_entry(void *ctx, const loader_entry *e)
{
    static const char *const kinds[] = {"builtin", "plugin", "refused", "shadowed", "skipped",
                                        "dir_skipped"};
    struct scan_log *l = ctx;
    if (l->len >= sizeof l->text)
        return;
    l->len += (size_t)snprintf(l->text + l->len, sizeof l->text - l->len, "%s %s %s %s\n",
                               kinds[e->kind], e->id ? e->id : "-", e->path ? e->path : "-",
                               e->winner ? e->winner : e->reason ? e->reason : "-");
}

static void scan_in(const char *path, struct scan_log *l)
{
    char err[2048];
    l->len = 0;
    l->text[0] = '\0';
    setenv("CHUTEPERF_PLUGIN_PATH", path, 1);
    loader *ld = loader_new(NULL, err, sizeof err);
    CHECK(ld != NULL, "loader_new: %s", err);
    if (ld)
        loader_scan(ld, log_entry, l);
    loader_free(ld);
}

/* A new directory `name` (0755) whose good.so links to target/good.so. */
static const char *linked_dir(const char *name, const char *target)
{
    const char *d = make_dir(name, 0755);
    char from[4200], to[4200];
    snprintf(to, sizeof to, "%s/good.so", target);
    snprintf(from, sizeof from, "%s/good.so", d);
    CHECK(symlink(to, from) == 0, "symlink %s: %s", from, strerror(errno));
    return d;
}

static void test_trust(void)
{
    snprintf(work, sizeof work, "%s/chuteperf-trust-XXXXXX",
             getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
    CHECK(mkdtemp(work) != NULL, "mkdtemp: %s", strerror(errno));
    chmod(work, 0755);
    const char *trusted = make_dir("trusted", 0755);
    const char *open_dir = make_dir("open", 0777);
    const char *group_dir = make_dir("group", 0775);
    const char *sticky = make_dir("sticky", 01777);
    const char *gw = make_dir("gw", 0755);
    const char *special = make_dir("special", 0755);
    const char *second = make_dir("second", 0755);
    const char *linked = make_dir("linked", 0755);
    copy_plugin("good", trusted, "good", 0644);
    copy_plugin("good", open_dir, "good", 0644);
    copy_plugin("good", group_dir, "good", 0644);
    copy_plugin("good", sticky, "good", 0644);
    copy_plugin("good", gw, "good", 0664);
    copy_plugin("good", second, "good", 0644);
    copy_plugin("garbage", second, "garbage", 0644);
    copy_plugin("good", open_dir, "x", 0644); /* not used: the directory is skipped */
    char p[4200], q[4200];
    snprintf(p, sizeof p, "%s/x.so", special);
    CHECK(mkfifo(p, 0644) == 0 && chmod(p, 0644) == 0, "mkfifo %s: %s", p, strerror(errno));
    snprintf(p, sizeof p, "%s/y.so", special);
    CHECK(mkdir(p, 0755) == 0 && chmod(p, 0755) == 0, "mkdir %s: %s", p, strerror(errno));
    /* linked/good.so -> open/good.so: trusted as named, not where it is. */
    snprintf(p, sizeof p, "%s/good.so", open_dir);
    snprintf(q, sizeof q, "%s/good.so", linked);
    CHECK(symlink(p, q) == 0, "symlink %s: %s", q, strerror(errno));

    char want[8400];
    find_accepted("trusted dir", trusted, "good");
    find_accepted("sticky dir", sticky, "good");
    snprintf(want, sizeof want,
             "'%s/good.so' is not trusted: its directory '%s' is writable by group and others "
             "without the sticky bit (mode 0777)", open_dir, open_dir);
    find_refused("world-writable dir", open_dir, "good", want);
    snprintf(want, sizeof want,
             "'%s/good.so' is not trusted: its directory '%s' is writable by group without the "
             "sticky bit (mode 0775)", group_dir, group_dir);
    find_refused("group-writable dir", group_dir, "good", want);
    snprintf(want, sizeof want, "'%s/good.so' is not trusted: it is writable by group (mode 0664)",
             gw);
    find_refused("group-writable .so", gw, "good", want);
    snprintf(want, sizeof want, "'%s/good.so' is not trusted: its directory '%s' is writable",
             linked, open_dir);
    find_refused("symlink out", linked, "good", want);
    /* The same from a directory whose name sorts next to the target's. */
    const char *nlink = linked_dir("nlink", open_dir);
    snprintf(want, sizeof want, "'%s/good.so' is not trusted: its directory '%s' is writable",
             nlink, open_dir);
    find_refused("symlink out of nlink", nlink, "good", want);
    /* A <id>.so that cannot be looked at (a symbolic-link loop) is not a
     * missing one: its reason is the error. */
    snprintf(p, sizeof p, "%s/loop.so", special);
    CHECK(symlink("loop.so", p) == 0, "symlink %s: %s", p, strerror(errno));
    snprintf(want, sizeof want, "cannot load '%s/loop.so': Too many levels of symbolic links",
             special);
    find_refused("symlink loop", special, "loop", want);
    /* A link to a plugin in another trusted directory is trusted. */
    find_accepted("symlink to a trusted directory", linked_dir("via", trusted), "good");
    /* An untrusted copy first in the path refuses the id. */
    snprintf(p, sizeof p, "%s:%s:%s", open_dir, gw, trusted);
    /* the user's search path names the untrusted copy first: refused, not
     * taken from the later directory */
    find_refused("untrusted, then trusted", p, "good", "is not trusted");
    find_refused("untrusted, then trusted", p, "good", "comes first in the search path for 'good'");
    snprintf(want, sizeof want, "'%s/x.so' is not a regular file but a FIFO", special);
    find_refused("FIFO by id", special, "x", want);
    snprintf(want, sizeof want, "'%s/y.so' is not a regular file but a directory", special);
    find_refused("directory by id", special, "y", want);
    if (geteuid() == 0) {
        copy_plugin("good", make_dir("foreign", 0755), "good", 0644);
        snprintf(p, sizeof p, "%s/foreign/good.so", work);
        CHECK(chown(p, 12345, 0) == 0, "chown %s: %s", p, strerror(errno));
        snprintf(q, sizeof q, "%s/foreign", work);
        find_refused("foreign owner", q, "good",
                     "is not trusted: it is owned by uid 12345, neither root nor the effective "
                     "user (uid 0)");
        /* uid 1 is no more root than any other */
        copy_plugin("good", make_dir("daemon", 0755), "good", 0644);
        snprintf(p, sizeof p, "%s/daemon/good.so", work);
        CHECK(chown(p, 1, 0) == 0, "chown %s: %s", p, strerror(errno));
        snprintf(q, sizeof q, "%s/daemon", work);
        find_refused("owned by uid 1", q, "good",
                     "is not trusted: it is owned by uid 1, neither root nor the effective "
                     "user (uid 0)");
    } else {
        printf("SKIP foreign owner: not root, cannot give a file away\n");
    }

    /* Host sections are refused as ids, with or without a file. */
    static const char *const sections[] = {"system", "conditions", "load", "canopy", "lines",
                                           "strength"};
    for (size_t i = 0; i < sizeof sections / sizeof sections[0]; i++) {
        CHECK(config_host_table(sections[i]) != NULL, "'%s' is a host section", sections[i]);
        snprintf(want, sizeof want, "'%s' is a host section, not a method", sections[i]);
        find_refused(sections[i], trusted, sections[i], want);
    }
    snprintf(want, sizeof want, "'%s/canopy.so': the id 'canopy' is the name of a host section",
             dir);
    find_refused("canopy.so by id", dir, "canopy", want);

    /* The scan: which file wins, which are shadowed, refused, skipped. */
    struct scan_log l;
    snprintf(p, sizeof p, "%s:%s:%s:%s:%s", open_dir, special, gw, trusted, second);
    scan_in(p, &l);
    printf("%s", l.text);
    snprintf(want, sizeof want, "dir_skipped - %s plugin directory '%s' is not trusted: writable "
                                "by group and others without the sticky bit (mode 0777)\n",
             open_dir, open_dir);
    CHECK_CONTAINS(l.text, want, "scan: world-writable directory skipped");
    snprintf(want, sizeof want, "skipped x %s/x.so '%s/x.so' is not a regular file but a FIFO\n",
             special, special);
    CHECK_CONTAINS(l.text, want, "scan: FIFO skipped");
    snprintf(want, sizeof want, "skipped y %s/y.so '%s/y.so' is not a regular file but a "
                                "directory\n", special, special);
    CHECK_CONTAINS(l.text, want, "scan: directory skipped");
    snprintf(want, sizeof want, "skipped good %s/good.so '%s/good.so' is not trusted: it is "
                                "writable by group (mode 0664)\n", gw, gw);
    CHECK_CONTAINS(l.text, want, "scan: group-writable .so skipped");
    snprintf(want, sizeof want, "plugin good %s/good.so -\n", trusted);
    CHECK_CONTAINS(l.text, want, "scan: the trusted good.so wins");
    snprintf(want, sizeof want, "shadowed good %s/good.so %s/good.so\n", second, trusted);
    CHECK_CONTAINS(l.text, want, "scan: the later good.so is shadowed");
    snprintf(want, sizeof want, "refused garbage %s/garbage.so '%s/garbage.so' needs plugin ABI",
             second, second);
    CHECK_CONTAINS(l.text, want, "scan: garbage refused");
    CHECK_CONTAINS(l.text, "builtin inflation - -\n", "scan: built-ins");
    CHECK(!strstr(l.text, " x %s/x.so") && !strstr(l.text, "plugin x "),
          "scan: nothing of the skipped directory");

    snprintf(p, sizeof p, "rm -rf '%s'", work);
    CHECK(system(p) == 0, "rm -rf %s", work);
}

/* A stage that fails, or writes a NaN, is named in the case's error. */
static void run_with(const char *root, const char *stage, const char *want)
{
    char err[2048];
    setenv("CHUTEPERF_PLUGIN_PATH", dir, 1);
    units *u = units_open(err, sizeof err);
    loader *ld = loader_new(NULL, err, sizeof err);
    CHECK(u && ld, "units and loader: %s", err);
    if (!u || !ld)
        return;
    char sys[4096];
    snprintf(sys, sizeof sys, "%s/tests/conf/stage-%s.ini", root, stage);
    config_system *cs = config_load(sys, u, ld, err, sizeof err);
    CHECK(cs != NULL, "%s: %s", sys, err);
    if (cs) {
        chain *c = chain_new(cs, err, sizeof err);
        if (!strcmp(stage, "create_error")) {
            CHECK(c == NULL, "create error refused the system");
            CHECK_CONTAINS(err, want, stage);
        } else {
            CHECK(c != NULL, "%s: %s", stage, err);
            chute_state st;
            int rc = c ? chain_run(c, 2000.0, 1500.0, 50.0, &st, err, sizeof err) : -1;
            CHECK(rc != CHUTE_OK, "%s: the case failed", stage);
            CHECK_CONTAINS(err, want, stage);
            printf("%-18s -> %s\n", stage, err);
            /* No plugin is unloaded while an instance of it lives. */
            CHECK(loader_free(ld) == -1, "%s: the loader was freed under a live instance", stage);
            rc = c ? chain_run(c, 2000.0, 1500.0, 50.0, &st, err, sizeof err) : -1;
            CHECK(rc != CHUTE_OK && strstr(err, stage), "%s: the plugin still runs", stage);
        }
        chain_free(c);
        config_free(cs);
    }
    CHECK(loader_free(ld) == 0, "%s: the loader is freed once no instance lives", stage);
    units_close(u);
}

/* Loading, running and freeing a system leaks nothing, in a plain build too
 * (the sanitizer build's LeakSanitizer and valgrind see only some runs): the
 * bytes malloc holds are the same after 20 more rounds as after the first. */
static size_t one_round(const char *root, units *u, loader *ld)
{
    static const char *const files[] = {"conf/systems/t10.ini", "conf/systems/g12d-a22.ini",
                                        "conf/systems/extraction-15ft-reefed.ini",
                                        "tests/conf/base.ini", "tests/conf/no-such-file.ini"};
    char err[2048], path[4096];
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        snprintf(path, sizeof path, "%s/%s", root, files[i]);
        config_system *cs = config_load(path, u, ld, err, sizeof err);
        if (!cs)
            continue;
        chain *c = chain_new(cs, err, sizeof err);
        chute_state st;
        if (c)
            chain_run(c, 2000.0, 1500.0, 50.0, &st, err, sizeof err);
        chain_free(c);
        config_free(cs);
    }
    return mallinfo2().uordblks;
}

static void test_no_leak(const char *root)
{
    char err[2048];
    unsetenv("CHUTEPERF_PLUGIN_PATH");
    units *u = units_open(err, sizeof err);
    loader *ld = loader_new(NULL, err, sizeof err);
    CHECK(u && ld, "units and loader: %s", err);
    if (!u || !ld)
        return;
    /* A leak grows with every round; the dynamic linker may, once, keep a
     * few hundred bytes more when the address layout (ASLR) makes it
     * resize a table of its own.  So the memory held is read after 1, 21
     * and 41 rounds: a leak grows across both windows, a one-off step
     * across one. */
    size_t first = one_round(root, u, ld), mid = first, last = first;
    for (int i = 0; i < 20; i++)
        mid = one_round(root, u, ld);
    for (int i = 0; i < 20; i++)
        last = one_round(root, u, ld);
    CHECK(!(mid > first && last > mid),
          "loading and freeing systems leaks: %zu bytes held after one round, %zu after 21, "
          "%zu after 41", first, mid, last);
    CHECK(loader_free(ld) == 0, "the loader is freed");
    units_close(u);
}

int main(int argc, char **argv)
{
    chute_numerics_init(); /* the application sets GSL's handler, once */
    if (argc != 3) {
        fprintf(stderr, "usage: test_loader BROKEN_DIR REPO_ROOT\n");
        return 2;
    }
    static char abs_dir[4096];
    if (!realpath(argv[1], abs_dir)) {
        perror(argv[1]);
        return 2;
    }
    dir = abs_dir;
    /* A FIFO opened for reading blocks: a hang is a failure, not a wait. */
    alarm(120);
    test_broken();
    test_ids();
    test_relative_path_env();
    test_dir_names();
    const char *saved = getenv("CHUTEPERF_PLUGIN_PATH");
    char *copy = saved ? strdup(saved) : NULL;
    test_trust();
    if (copy)
        setenv("CHUTEPERF_PLUGIN_PATH", copy, 1);
    else
        unsetenv("CHUTEPERF_PLUGIN_PATH");
    free(copy);
    run_with(argv[2], "run_error", "run_error: deliberate failure for the test");
    run_with(argv[2], "writes_nan", "writes_nan: the stage left a non-finite v_load_ms");
    run_with(argv[2], "create_error", "stage 'create_error' refused the system: this plugin refuses");
    test_no_leak(argv[2]);
    return check_summary("test_loader");
}
