/* What ABI 1.3 added, as a 1.3 plugin was compiled with: included by
 * layout_1_3.c (built against tests/abi/1.3's headers) and by test_abi.c
 * (against today's), after the earlier lists.  SIZE is sizeof in 1.3 and the
 * frozen size (CHUTE_*_SIZE_1_3) today. */
L(offsetof(chute_plugin, update)) L(SIZE(chute_plugin)) L(CHUTE_PLUGIN_SIZE_1_3)
