/* ABI growth: the layout of every released struct, field and constant is
 * today's.  tests/abi/layout.inc (ABI 1.0) and layout_1_1.inc to
 * layout_1_6.inc (what each minor added) are built once against each
 * release's verbatim headers (tests/abi/<minor>/) and once against today's,
 * the host's table of frozen sizes (host/plugins/abi.c, the release's row)
 * standing for that release's sizeof; today's structs are the newest row's
 * size; and libchuteperf still exports every symbol each release's did
 * (tests/abi/<minor>/libchuteperf.symbols).
 *
 * usage: test_abi SYMBOLS_FILE... */
#include "check.h"

#include <chuteperf/physics.h>
#include <chuteperf/plugin.h>
#include <chuteperf/stage.h>

#include "plugins/abi.h"

#include <dlfcn.h>
#include <stddef.h>
#include <string.h>

#define SIZE_LIST sizeof(chute_list_1_0)
#define LIST_1_0 chute_list_1_0

/* The name of each entry of the lists, for messages. */
#define L(x) #x,
static const char *const names[] = {
#include "abi/layout.inc"
#include "abi/layout_1_1.inc"
#include "abi/layout_1_2.inc"
#include "abi/layout_1_3.inc"
#include "abi/layout_1_4.inc"
#include "abi/layout_1_5.inc"
#include "abi/layout_1_6.inc"
};
#undef L
#define L(x) (size_t)(x),

extern const size_t abi_layout_1_0[];
extern const size_t abi_layout_1_0_count;
extern const size_t abi_layout_1_1[];
extern const size_t abi_layout_1_1_count;
extern const size_t abi_layout_1_2[];
extern const size_t abi_layout_1_2_count;
extern const size_t abi_layout_1_3[];
extern const size_t abi_layout_1_3_count;
extern const size_t abi_layout_1_4[];
extern const size_t abi_layout_1_4_count;
extern const size_t abi_layout_1_5[];
extern const size_t abi_layout_1_5_count;
extern const size_t abi_layout_1_6[];
extern const size_t abi_layout_1_6_count;

static void compare(const char *release, const size_t *then, size_t n_then, const size_t *now,
                    size_t n_now)
{
    CHECK(n_then == n_now, "ABI %s: the two lists differ in length", release);
    for (size_t i = 0; i < n_now && i < n_then; i++) {
        /* An enumeration's count sentinel (CHUTE_PARAM_KIND_COUNT_, "not a
         * kind") grows when a minor appends a member; every member keeps its
         * value. */
        size_t len = strlen(names[i]);
        int sentinel = len > 7 && strcmp(names[i] + len - 7, "_COUNT_") == 0;
        CHECK(sentinel ? now[i] >= then[i] : now[i] == then[i], "%s: %zu in ABI %s, %zu today",
              names[i], then[i], release, now[i]);
    }
    printf("%zu sizes, offsets and constants of ABI %s compared\n", n_now, release);
}

/* Each release's frozen sizes as the host's table has them
 * (host/plugins/abi.c, the row of minor ROW): the lists compare them with
 * that release's sizeof. */
#define SIZE(type) SIZE_##type
#define SIZE_chute_system abi_size(ROW, ABI_SYSTEM)
#define SIZE_chute_host abi_size(ROW, ABI_HOST)
#define SIZE_chute_state abi_size(ROW, ABI_STATE)
#define SIZE_chute_plugin abi_size(ROW, ABI_PLUGIN)
#define SIZE_chute_result_decl abi_size(ROW, ABI_RESULT_DECL)
#define SIZE_chute_contract abi_size(ROW, ABI_CONTRACT)
#define SIZE_chute_canopy_constants abi_size(ROW, ABI_CANOPY_CONSTANTS)
#define SIZE_chute_canopy_module abi_size(ROW, ABI_CANOPY_MODULE)
#define SIZE_chute_simulation abi_size(ROW, ABI_SIMULATION)
#define SIZE_chute_sim_point abi_size(ROW, ABI_SIM_POINT)
#define SIZE_chute_sim_bodies abi_size(ROW, ABI_SIM_BODIES)

static void compare_1_0(void)
{
#define ROW 0
    const size_t v[] = {
#include "abi/layout.inc"
    };
#undef ROW
    compare("1.0", abi_layout_1_0, abi_layout_1_0_count, v, sizeof v / sizeof v[0]);
}

static void compare_1_1(void)
{
#define ROW 1
    const size_t v[] = {
#include "abi/layout.inc"
#include "abi/layout_1_1.inc"
    };
#undef ROW
    compare("1.1", abi_layout_1_1, abi_layout_1_1_count, v, sizeof v / sizeof v[0]);
}

static void compare_1_2(void)
{
#define ROW 2
    const size_t v[] = {
#include "abi/layout.inc"
#include "abi/layout_1_1.inc"
#include "abi/layout_1_2.inc"
    };
#undef ROW
    compare("1.2", abi_layout_1_2, abi_layout_1_2_count, v, sizeof v / sizeof v[0]);
}

static void compare_1_3(void)
{
#define ROW 3
    const size_t v[] = {
#include "abi/layout.inc"
#include "abi/layout_1_1.inc"
#include "abi/layout_1_2.inc"
#include "abi/layout_1_3.inc"
    };
#undef ROW
    compare("1.3", abi_layout_1_3, abi_layout_1_3_count, v, sizeof v / sizeof v[0]);
}

static void compare_1_4(void)
{
#define ROW 4
    const size_t v[] = {
#include "abi/layout.inc"
#include "abi/layout_1_1.inc"
#include "abi/layout_1_2.inc"
#include "abi/layout_1_3.inc"
#include "abi/layout_1_4.inc"
    };
#undef ROW
    compare("1.4", abi_layout_1_4, abi_layout_1_4_count, v, sizeof v / sizeof v[0]);
}

static void compare_1_5(void)
{
#define ROW 5
    const size_t v[] = {
#include "abi/layout.inc"
#include "abi/layout_1_1.inc"
#include "abi/layout_1_2.inc"
#include "abi/layout_1_3.inc"
#include "abi/layout_1_4.inc"
#include "abi/layout_1_5.inc"
    };
#undef ROW
    compare("1.5", abi_layout_1_5, abi_layout_1_5_count, v, sizeof v / sizeof v[0]);
}

static void compare_1_6(void)
{
#define ROW 6
    const size_t v[] = {
#include "abi/layout.inc"
#include "abi/layout_1_1.inc"
#include "abi/layout_1_2.inc"
#include "abi/layout_1_3.inc"
#include "abi/layout_1_4.inc"
#include "abi/layout_1_5.inc"
#include "abi/layout_1_6.inc"
    };
#undef ROW
    compare("1.6", abi_layout_1_6, abi_layout_1_6_count, v, sizeof v / sizeof v[0]);
}


int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: test_abi SYMBOLS_FILE...\n");
        return 2;
    }
    compare_1_0();
    compare_1_1();
    compare_1_2();
    compare_1_3();
    compare_1_4();
    compare_1_5();
    compare_1_6();
    CHECK(sizeof(chute_system) >= CHUTE_SYSTEM_SIZE_1_6 &&
              CHUTE_SYSTEM_SIZE_1_6 > CHUTE_SYSTEM_SIZE_1_2 &&
              sizeof(chute_sim_point) >= CHUTE_SIM_POINT_SIZE_1_6 &&
              CHUTE_SIM_POINT_SIZE_1_6 > CHUTE_SIM_POINT_SIZE_1_4 &&
              sizeof(chute_sim_bodies) >= CHUTE_SIM_BODIES_SIZE_1_6 &&
              CHUTE_SIM_BODIES_SIZE_1_6 > CHUTE_SIM_BODIES_SIZE_1_4,
          "chute_system, chute_sim_point and chute_sim_bodies grew by appending (1.6)");
    CHECK(sizeof(chute_plugin) >= CHUTE_PLUGIN_SIZE_1_5 &&
              CHUTE_PLUGIN_SIZE_1_5 > CHUTE_PLUGIN_SIZE_1_4 &&
              sizeof(chute_state) >= CHUTE_STATE_SIZE_1_5 &&
              CHUTE_STATE_SIZE_1_5 > CHUTE_STATE_SIZE_1_1 &&
              sizeof(chute_contract) >= CHUTE_CONTRACT_SIZE_1_5 &&
              CHUTE_CONTRACT_SIZE_1_5 > CHUTE_CONTRACT_SIZE_1_1,
          "chute_plugin, chute_state and chute_contract grew by appending (1.5)");
    CHECK(sizeof(chute_plugin) >= CHUTE_PLUGIN_SIZE_1_4 &&
              CHUTE_PLUGIN_SIZE_1_4 > CHUTE_PLUGIN_SIZE_1_3,
          "chute_plugin grew by appending (1.4)");
    CHECK(sizeof(chute_plugin) >= CHUTE_PLUGIN_SIZE_1_3 &&
              CHUTE_PLUGIN_SIZE_1_3 > CHUTE_PLUGIN_SIZE_1_1,
          "chute_plugin grew by appending (1.3)");
    /* A struct of today begins with each release's: appended fields only. */
    CHECK(sizeof(chute_state) >= CHUTE_STATE_SIZE_1_1 &&
              CHUTE_STATE_SIZE_1_1 > CHUTE_STATE_SIZE_1_0,
          "chute_state grew by appending");
    CHECK(sizeof(chute_plugin) >= CHUTE_PLUGIN_SIZE_1_1 &&
              CHUTE_PLUGIN_SIZE_1_1 > CHUTE_PLUGIN_SIZE_1_0,
          "chute_plugin grew by appending");
    CHECK(sizeof(chute_host) >= CHUTE_HOST_SIZE_1_2 && CHUTE_HOST_SIZE_1_2 > CHUTE_HOST_SIZE_1_1 &&
              CHUTE_HOST_SIZE_1_1 > CHUTE_HOST_SIZE_1_0,
          "chute_host grew by appending");
    CHECK(sizeof(chute_system) >= CHUTE_SYSTEM_SIZE_1_2 &&
              CHUTE_SYSTEM_SIZE_1_2 > CHUTE_SYSTEM_SIZE_1_0,
          "chute_system grew by appending");
    /* A struct of today is its newest frozen size: a field appended to one
     * needs a new minor, its row in host/plugins/abi.c and its list here.
     * (The structs without a header are whole in the lists: their sizeof
     * is each release's.) */
    static const size_t today[ABI_STRUCT_COUNT] = {
        [ABI_SYSTEM] = sizeof(chute_system),
        [ABI_HOST] = sizeof(chute_host),
        [ABI_STATE] = sizeof(chute_state),
        [ABI_PLUGIN] = sizeof(chute_plugin),
        [ABI_RESULT_DECL] = sizeof(chute_result_decl),
        [ABI_CONTRACT] = sizeof(chute_contract),
        [ABI_CANOPY_CONSTANTS] = sizeof(chute_canopy_constants),
        [ABI_CANOPY_MODULE] = sizeof(chute_canopy_module),
        [ABI_SIMULATION] = sizeof(chute_simulation),
        [ABI_SIM_POINT] = sizeof(chute_sim_point),
        [ABI_SIM_BODIES] = sizeof(chute_sim_bodies)};
    for (int w = 0; w < ABI_STRUCT_COUNT; w++)
        CHECK(abi_today_frozen((abi_struct)w, today[w]),
              "%s is %zu bytes today, ABI %d.%d froze %zu: a field appended needs a new minor "
              "(its row in host/plugins/abi.c, its layout list)",
              abi_struct_name((abi_struct)w), today[w], CHUTE_ABI_MAJOR, CHUTE_ABI_MINOR,
              abi_size(CHUTE_ABI_MINOR, (abi_struct)w));
    /* libchuteperf keeps every symbol of every release. */
    for (int a = 1; a < argc; a++) {
        FILE *f = fopen(argv[a], "r");
        CHECK(f != NULL, "%s: cannot open", argv[a]);
        char sym[128];
        int symbols = 0;
        while (f && fscanf(f, "%127s", sym) == 1) {
            symbols++;
            CHECK(dlsym(RTLD_DEFAULT, sym) != NULL, "libchuteperf no longer exports '%s' (%s)",
                  sym, argv[a]);
        }
        if (f)
            fclose(f);
        CHECK(symbols >= 30, "%s: only %d symbols listed", argv[a], symbols);
        printf("%d symbols of %s found\n", symbols, argv[a]);
    }
    /* Keep the library linked: the symbols are looked up in it. */
    CHECK(chute_density_ussa1976(0) > 1.2, "libchuteperf is linked");
    return check_summary("test_abi");
}
