/* ABI growth: the layout of every 1.0 struct, field and constant is today's
 * (tests/abi/layout.inc, built once against the verbatim 1.0 headers and
 * once against today's, the frozen sizes standing for 1.0's sizeof); and
 * libchuteperf still exports every symbol 1.0's did
 * (tests/abi/1.0/libchuteperf.symbols).
 *
 * usage: test_abi SYMBOLS_FILE */
#include "check.h"

#include <chuteperf/physics.h>
#include <chuteperf/plugin.h>

#include <dlfcn.h>
#include <stddef.h>

#define SIZE(type) SIZE_##type
#define SIZE_chute_system CHUTE_SYSTEM_SIZE_1_0
#define SIZE_chute_host CHUTE_HOST_SIZE_1_0
#define SIZE_chute_state CHUTE_STATE_SIZE_1_0
#define SIZE_chute_plugin CHUTE_PLUGIN_SIZE_1_0
#define SIZE_LIST sizeof(chute_list_1_0)
#define LIST_1_0 chute_list_1_0
#define L(x) (size_t)(x),

static const size_t today[] = {
#include "abi/layout.inc"
};
static const char *const names[] = {
#undef L
#define L(x) #x,
#include "abi/layout.inc"
};

extern const size_t abi_layout_1_0[];
extern const size_t abi_layout_1_0_count;

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: test_abi SYMBOLS_FILE\n");
        return 2;
    }
    size_t n = sizeof today / sizeof today[0];
    CHECK(n == abi_layout_1_0_count, "the two lists differ in length");
    for (size_t i = 0; i < n && i < abi_layout_1_0_count; i++)
        CHECK(today[i] == abi_layout_1_0[i], "%s: %zu in ABI 1.0, %zu today", names[i],
              abi_layout_1_0[i], today[i]);
    printf("%zu sizes, offsets and constants of ABI 1.0 compared\n", n);
    /* A struct of today begins with 1.0's: appended fields only. */
    CHECK(sizeof(chute_state) >= CHUTE_STATE_SIZE_1_1 &&
              CHUTE_STATE_SIZE_1_1 > CHUTE_STATE_SIZE_1_0,
          "chute_state grew by appending");
    CHECK(sizeof(chute_plugin) >= CHUTE_PLUGIN_SIZE_1_1 &&
              CHUTE_PLUGIN_SIZE_1_1 > CHUTE_PLUGIN_SIZE_1_0,
          "chute_plugin grew by appending");
    CHECK(sizeof(chute_host) >= CHUTE_HOST_SIZE_1_1 && CHUTE_HOST_SIZE_1_1 > CHUTE_HOST_SIZE_1_0,
          "chute_host grew by appending");
    /* libchuteperf keeps every 1.0 symbol. */
    FILE *f = fopen(argv[1], "r");
    CHECK(f != NULL, "%s: cannot open", argv[1]);
    char sym[128];
    int symbols = 0;
    while (f && fscanf(f, "%127s", sym) == 1) {
        symbols++;
        CHECK(dlsym(RTLD_DEFAULT, sym) != NULL, "libchuteperf no longer exports '%s'", sym);
    }
    if (f)
        fclose(f);
    CHECK(symbols >= 30, "only %d symbols listed", symbols);
    printf("%d symbols of libchuteperf 1.0 found\n", symbols);
    /* Keep the library linked: the symbols are looked up in it. */
    CHECK(chute_density_ussa1976(0) > 1.2, "libchuteperf is linked");
    return check_summary("test_abi");
}
