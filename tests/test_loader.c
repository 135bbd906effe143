/* Loader tests: every deliberately broken plugin of tests/plugins/broken.c is
 * refused with a message that names its file and the reason; the built-in
 * stages pass the same checks; a stage that fails or writes a NaN is named. */
#include "check.h"

#include "chain.h"
#include "config.h"
#include "loader.h"

#include <stdlib.h>

static const char *dir;

static void refused(loader *ld, const char *name, const char *reason)
{
    char path[4096], err[2048] = "";
    snprintf(path, sizeof path, "%s/%s.so", dir, name);
    const chute_plugin *p = NULL;
    int rc = loader_open_file(ld, path, &p, err, sizeof err);
    CHECK(rc != 0, "%s: was accepted", name);
    CHECK_CONTAINS(err, path, name);
    CHECK_CONTAINS(err, reason, name);
    printf("%-18s -> %s\n", name, err);
}

static void test_broken(void)
{
    char err[2048];
    loader *ld = loader_new(NULL, err, sizeof err);
    refused(ld, "no_entry", "no symbol 'chute_plugin_entry_v1'");
    refused(ld, "v2_symbol", "needs plugin ABI 2.0; this host provides 1.0");
    refused(ld, "wrong_major", "needs plugin ABI 2.0; this host provides 1.0");
    refused(ld, "newer_minor", "needs plugin ABI 1.1; this host provides 1.0");
    refused(ld, "size_too_small", "is 8 bytes, smaller than the");
    refused(ld, "no_run", "missing mandatory callback 'run'");
    refused(ld, "dup_key", "duplicate parameter key 'a'");
    refused(ld, "bad_default", "parameter 'a': default 50 is outside its range [0, 10]");
    refused(ld, "bad_enum_default", "parameter 'mode': default 2 is not one of its 2 choices");
    refused(ld, "bad_offset", "parameter 'a': offset 16 does not fit a double");
    refused(ld, "wrong_id", "declares the id 'another_id'; a plugin's id must match its file name");
    refused(ld, "inflation", "the id 'inflation' is a built-in stage's");
    refused(ld, "does_not_exist", "cannot load");

    const chute_plugin *p = NULL;
    char path[4096];
    snprintf(path, sizeof path, "%s/good.so", dir);
    CHECK(loader_open_file(ld, path, &p, err, sizeof err) == 0, "good.so refused: %s", err);
    CHECK(p && !strcmp(p->id, "good"), "good.so has its id");
    /* The same id again from elsewhere is a duplicate. */
    CHECK(loader_find(ld, "good", &p, err, sizeof err) == 0, "cached lookup: %s", err);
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
    char err[2048];
    loader *ld = loader_new(NULL, err, sizeof err);
    const chute_plugin *p;
    CHECK(loader_find(ld, "../etc/x", &p, err, sizeof err) != 0, "path id refused");
    CHECK_CONTAINS(err, "never a path", "path id message");
    CHECK(loader_find(ld, "infaltion", &p, err, sizeof err) != 0, "unknown id refused");
    CHECK_CONTAINS(err, "did you mean 'inflation'?", "unknown id suggestion");
    loader_free(ld);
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

int main(int argc, char **argv)
{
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
    test_broken();
    test_ids();
    test_relative_path_env();
    run_with(argv[2], "run_error", "run_error: deliberate failure for the test");
    run_with(argv[2], "writes_nan", "writes_nan: the stage left a non-finite v_load_ms");
    run_with(argv[2], "create_error", "stage 'create_error' refused the system: this plugin refuses");
    return check_summary("test_loader");
}
