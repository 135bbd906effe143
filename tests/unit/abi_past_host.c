/* A host of the minor before today's (tests/CMakeLists.txt builds this with
 * plugin.h's CHUTE_ABI_MINOR lowered by one, against a libchuteperf whose
 * version script has no node of today's minor): what a host released
 * before today's makes of today's plugins.  Each is refused by name, "'<its
 * file>' needs plugin ABI 1.N", not by the dynamic linker ("version
 * `CHUTEPERF_1.N' not found", "undefined symbol"): those that use a function
 * of today's minor (staged_reefing, reefed), those that do not, the plugin
 * of the newest released header built before the versions (reef_probe:
 * by its header; its unversioned references would bind here to the
 * functions this host's own code keeps under the test's private version),
 * and one that declares this host's minor but calls a newer function
 * (target_minor: by the version it needs).  The plugins of the released
 * headers up to this host's minor still load.
 *
 * usage: test_past_host PLUGIN_DIR ABI_PLUGIN_DIR TARGET_MINOR_PLUGIN */
#include "check.h"

#include "chuteperf/physics.h"
#include "plugins/loader.h"

#include <dlfcn.h>
#include <stdlib.h>
#include <string.h>

#if !defined(PAST_MINOR) || CHUTE_ABI_MINOR != PAST_MINOR
#error "test_past_host.c is built against the generated header, of today's minor - 1"
#endif

#define TODAY (PAST_MINOR + 1)

/* The plugin id in dir is refused, naming its file, with "needs plugin ABI
 * 1.<TODAY>" and not the dynamic linker's words. */
static void refused(loader *ld, const char *dir, const char *id)
{
    const chute_plugin *p = NULL;
    char err[2048], want[64], file[4200];
    snprintf(want, sizeof want, "needs plugin ABI %d.%d", CHUTE_ABI_MAJOR, TODAY);
    snprintf(file, sizeof file, "'%s/%s.so'", dir, id);
    int rc = loader_find(ld, id, &p, err, sizeof err);
    CHECK(rc != 0, "%s loads in a host of 1.%d", id, PAST_MINOR);
    if (rc == 0)
        return;
    CHECK(strstr(err, want) != NULL, "%s: '%s' does not say '%s'", id, err, want);
    CHECK(strstr(err, file) != NULL, "%s: '%s' does not name its file %s", id, err, file);
    CHECK(!strstr(err, "undefined symbol") && !strstr(err, "not found"),
          "%s: the dynamic linker's words: %s", id, err);
    printf("%-14s refused: %s\n", id, err);
}

/* What the dynamic linker itself says of the file: that it cannot load it
 * in this process (so the refusal above is the host's, before it). */
static void linker_refuses(const char *path, const char *words)
{
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    const char *e = h ? NULL : dlerror();
    CHECK(h == NULL && e && strstr(e, words), "dlopen(%s) %s, not '%s'", path,
          h ? "succeeds" : e ? e : "fails", words);
    if (h)
        dlclose(h);
    else if (e)
        printf("(the dynamic linker: %s)\n", e);
}

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: test_past_host PLUGIN_DIR ABI_PLUGIN_DIR TARGET_MINOR_PLUGIN\n");
        return 2;
    }
    chute_numerics_init();
    const char *dir = argv[1], *abi_dir = argv[2], *target = argv[3];
    char path[8400], target_dir[4200];
    snprintf(target_dir, sizeof target_dir, "%s", target);
    char *slash = strrchr(target_dir, '/');
    CHECK(slash != NULL, "%s: a path", target);
    if (slash)
        *slash = '\0';
    snprintf(path, sizeof path, "%s:%s:%s", dir, abi_dir, target_dir);
    setenv("CHUTEPERF_PLUGIN_PATH", path, 1);
    char err[2048];
    loader *ld = loader_new(NULL, err, sizeof err);
    if (!ld) {
        fprintf(stderr, "test_past_host: %s\n", err);
        return 2;
    }
    printf("this host: ABI %d.%d; the plugins: %d.%d\n", CHUTE_ABI_MAJOR, CHUTE_ABI_MINOR,
           CHUTE_ABI_MAJOR, TODAY);
    /* This host's libchuteperf has no node of today's minor: the plugins
     * that record it are the dynamic linker's to refuse, but for the host. */
    char version[32], file[4300];
    snprintf(version, sizeof version, "CHUTEPERF_%d.%d", CHUTE_ABI_MAJOR, TODAY);
    snprintf(file, sizeof file, "%s/staged_reefing.so", dir);
    linker_refuses(file, version);
    linker_refuses(target, version);

    static const char *const today[] = {"staged_reefing", "reefed", "static_line",
                                        "pilot_chute", "free_fall", "extraction"};
    for (size_t i = 0; i < sizeof today / sizeof today[0]; i++)
        refused(ld, dir, today[i]);
    refused(ld, abi_dir, "reef_probe");
    refused(ld, target_dir, "target_minor");

    static const char *const older[] = {"abi_1_0", "load_cell", "canopy_report", "load_share",
                                        "sim_probe", "own_speed"};
    for (size_t i = 0; i < sizeof older / sizeof older[0]; i++) {
        const chute_plugin *p = NULL;
        int rc = loader_find(ld, older[i], &p, err, sizeof err);
        CHECK(rc == 0, "%s does not load in a host of 1.%d: %s", older[i], PAST_MINOR, err);
        if (rc == 0)
            printf("%-14s ABI %u.%u: loaded\n", older[i], p->hdr.major, p->hdr.minor);
    }
    loader_free(ld);
    return check_summary("test_past_host");
}
