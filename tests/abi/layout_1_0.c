/* The layout of ABI 1.0 as a 1.0 plugin saw it: built against the verbatim
 * 1.0 headers of tests/abi/1.0 (see layout.inc). */
#include <chuteperf/physics.h>
#include <chuteperf/plugin.h>

#include <stddef.h>

#if CHUTE_ABI_MINOR != 0
#error "layout_1_0.c must be built against tests/abi/1.0"
#endif

#define SIZE(type) sizeof(type)
#define SIZE_LIST sizeof(chute_list)
#define LIST_1_0 chute_list
#define L(x) (size_t)(x),

const size_t abi_layout_1_0[] = {
#include "layout.inc"
};
const size_t abi_layout_1_0_count = sizeof abi_layout_1_0 / sizeof abi_layout_1_0[0];
