/* What ABI 1.5 added, as a 1.5 plugin was compiled with: included by
 * layout_1_5.c (built against tests/abi/1.5's headers) and by test_abi.c
 * (against today's), after the earlier lists.  SIZE is sizeof in 1.5 and the
 * frozen size (CHUTE_*_SIZE_1_5) today. */
L(CHUTE_INPUT_SPEED) L(CHUTE_INPUT_K_FACTOR) L(CHUTE_INPUTS_ALL)
L(offsetof(chute_contract, ignores)) L(offsetof(chute_contract, replaces))
L(SIZE(chute_contract)) L(CHUTE_CONTRACT_SIZE_1_5)
L(offsetof(chute_state, v0_used_ms)) L(SIZE(chute_state)) L(CHUTE_STATE_SIZE_1_5)
L(sizeof(chute_param_note)) L(offsetof(chute_param_note, key))
L(offsetof(chute_param_note, required_when)) L(offsetof(chute_param_note, typical))
L(offsetof(chute_param_note, source))
L(offsetof(chute_plugin, notes)) L(SIZE(chute_plugin)) L(CHUTE_PLUGIN_SIZE_1_5)
