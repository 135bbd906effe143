/* The layout of ABI 1.1 as a 1.1 plugin saw it: built against the verbatim
 * 1.1 headers of tests/abi/1.1 (see layout.inc and layout_1_1.inc). */
#include <chuteperf/physics.h>
#include <chuteperf/plugin.h>
#include <chuteperf/stage.h>

#include <stddef.h>

#if CHUTE_ABI_MINOR != 1
#error "layout_1_1.c must be built against tests/abi/1.1"
#endif

#define SIZE(type) sizeof(type)
#define SIZE_LIST sizeof(chute_list_1_0)
#define LIST_1_0 chute_list_1_0
#define L(x) (size_t)(x),

const size_t abi_layout_1_1[] = {
#include "layout.inc"
#include "layout_1_1.inc"
};
const size_t abi_layout_1_1_count = sizeof abi_layout_1_1 / sizeof abi_layout_1_1[0];
