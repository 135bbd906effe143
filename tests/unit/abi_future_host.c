/* A host of a later minor (tests/CMakeLists.txt builds this with today's
 * plugin.h plus one more callback appended to chute_plugin, the minor
 * raised): every plugin built against today's header, smaller than this
 * host's chute_plugin, and the one built against 1.0's, still load and run.
 *
 * usage: test_future_host PLUGIN_DIR ABI_PLUGIN_DIR */
#include "check.h"

#include "engine/chain.h"
#include "chuteperf/physics.h"
#include "system/config.h"
#include "plugins/loader.h"
#include "system/units.h"

#include <stdlib.h>

#if !defined(FUTURE_MINOR) || CHUTE_ABI_MINOR != FUTURE_MINOR
#error "test_future_host.c is built against the generated header, of today's minor + 1"
#endif

static const char system_text[] =
    "[system]\nname = future host\nchain = %s\n"
    "[conditions]\nrelease_altitudes = 6500 ft\nheight_above_ground = 1500 ft\nspeeds = 60 kt\n"
    "[load]\nweight = 250 lb\ndrag_area = 6 ft^2\n"
    "[canopy]\ntype = extended_skirt\nnominal_diameter = 35 ft\ndrag_coefficient = 0.7\n"
    "k_factor = 1.3\ncanopy_weight = 11.7 lb\nparachute_weight = 14.13 lb\n"
    "pack_drag_area = 1.925 ft^2\n"
    "[lines]\ncount = 30\nstrength = 375 lbf\nlength = 25.5 ft\nelongation = 32 %%\n"
    "[static_line]\nlength = 15 ft\nmode = bag_on_load\n%s";

static double run_chain(units *u, loader *ld, const char *chain_text, const char *extra)
{
    char ini[2048], err[2048];
    snprintf(ini, sizeof ini, system_text, chain_text, extra);
    FILE *f = fmemopen(ini, strlen(ini), "r");
    config_system *cs = config_load_stream("future.ini", f, u, ld, err, sizeof err);
    fclose(f);
    CHECK(cs != NULL, "%s: %s", chain_text, err);
    chain *c = cs ? chain_new(cs, err, sizeof err) : NULL;
    CHECK(c != NULL, "%s: %s", chain_text, err);
    double f_o = NAN;
    if (c) {
        chute_state st;
        int rc = chain_run(c, 1981.2, 1524.0, 30.8667, &st, err, sizeof err);
        CHECK(rc == CHUTE_OK, "%s: the case: %s", chain_text, err);
        f_o = rc == CHUTE_OK ? st.f_o_n : NAN;
    }
    chain_free(c);
    config_free(cs);
    return f_o;
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: test_future_host PLUGIN_DIR ABI_PLUGIN_DIR\n");
        return 2;
    }
    chute_numerics_init();
    char path[8400];
    snprintf(path, sizeof path, "%s:%s", argv[1], argv[2]);
    setenv("CHUTEPERF_PLUGIN_PATH", path, 1);
    char err[2048];
    units *u = units_open(err, sizeof err);
    loader *ld = u ? loader_new(NULL, err, sizeof err) : NULL;
    if (!ld) {
        fprintf(stderr, "test_future_host: %s\n", err);
        return 2;
    }
    printf("this host: ABI %d.%d, chute_plugin %zu bytes (1.1's: %zu)\n", CHUTE_ABI_MAJOR,
           CHUTE_ABI_MINOR, sizeof(chute_plugin), (size_t)CHUTE_PLUGIN_SIZE_1_1);
    CHECK(sizeof(chute_plugin) > CHUTE_PLUGIN_SIZE_1_1, "the future struct is larger");
    static const char *const ids[] = {"static_line", "pilot_chute", "free_fall", "extraction",
                                      "reefed", "abi_1_0", "load_cell"};
    for (size_t i = 0; i < sizeof ids / sizeof ids[0]; i++) {
        const chute_plugin *p = NULL;
        int rc = loader_find(ld, ids[i], &p, err, sizeof err);
        CHECK(rc == 0, "%s does not load in a host of minor 2: %s", ids[i], err);
        if (rc == 0)
            printf("%-12s ABI %u.%u, %u bytes: loaded\n", ids[i], p->hdr.major, p->hdr.minor,
                   p->hdr.size);
    }
    double built_in = run_chain(u, ld, "static_line, inflation, descent", "");
    double old = run_chain(u, ld, "static_line, abi_1_0, descent", "[abi_1_0]\nholds = 0 s\n");
    CHECK(built_in > 0 && old == built_in, "the 1.0 plugin's F_o %.17g is inflation's %.17g", old,
          built_in);
    double cell = run_chain(u, ld, "static_line, inflation, load_cell, descent", "");
    CHECK(cell == built_in, "a 1.1 plugin in the chain: F_o %.17g", cell);
    loader_free(ld);
    units_close(u);
    return check_summary("test_future_host");
}
