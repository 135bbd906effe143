/* The layout of ABI 1.2 as a 1.2 plugin saw it: built against the verbatim
 * 1.2 headers of tests/abi/1.2 (see layout.inc, layout_1_1.inc and
 * layout_1_2.inc). */
#include <chuteperf/physics.h>
#include <chuteperf/plugin.h>
#include <chuteperf/stage.h>

#include <stddef.h>

#if CHUTE_ABI_MINOR != 2
#error "layout_1_2.c must be built against tests/abi/1.2"
#endif

#define SIZE(type) sizeof(type)
#define SIZE_LIST sizeof(chute_list_1_0)
#define LIST_1_0 chute_list_1_0
#define L(x) (size_t)(x),

const size_t abi_layout_1_2[] = {
#include "layout.inc"
#include "layout_1_1.inc"
#include "layout_1_2.inc"
};
const size_t abi_layout_1_2_count = sizeof abi_layout_1_2 / sizeof abi_layout_1_2[0];
