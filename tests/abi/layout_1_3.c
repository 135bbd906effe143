/* The layout of ABI 1.3 as a 1.3 plugin saw it: built against the verbatim
 * 1.3 headers of tests/abi/1.3 (see layout.inc to layout_1_3.inc). */
#include <chuteperf/physics.h>
#include <chuteperf/plugin.h>
#include <chuteperf/stage.h>

#include <stddef.h>

#if CHUTE_ABI_MINOR != 3
#error "layout_1_3.c must be built against tests/abi/1.3"
#endif

#define SIZE(type) sizeof(type)
#define SIZE_LIST sizeof(chute_list_1_0)
#define LIST_1_0 chute_list_1_0
#define L(x) (size_t)(x),

const size_t abi_layout_1_3[] = {
#include "layout.inc"
#include "layout_1_1.inc"
#include "layout_1_2.inc"
#include "layout_1_3.inc"
};
const size_t abi_layout_1_3_count = sizeof abi_layout_1_3 / sizeof abi_layout_1_3[0];
