/* What ABI 1.1 added, as a 1.1 plugin was compiled with: included by
 * layout_1_1.c (built against tests/abi/1.1's headers) and by test_abi.c
 * (against today's), after layout.inc, whose SIZE is then the 1.1 size.
 * SIZE is sizeof in 1.1 and the frozen size (CHUTE_*_SIZE_1_1) today. */
L(sizeof(chute_list)) L(offsetof(chute_list, n)) L(offsetof(chute_list, v))
L(CHUTE_LIST_MAX_1_0) L(sizeof(chute_list_1_0))
L(SIZE(chute_result_decl)) L(offsetof(chute_result_decl, name))
L(offsetof(chute_result_decl, symbol)) L(offsetof(chute_result_decl, dim))
L(offsetof(chute_result_decl, help)) L(offsetof(chute_result_decl, member))
L(offsetof(chute_result_decl, member_name))
L(SIZE(chute_contract)) L(offsetof(chute_contract, accepts)) L(offsetof(chute_contract, leaves))
L(offsetof(chute_contract, needs)) L(offsetof(chute_contract, provides))
L(offsetof(chute_host, declare_result)) L(offsetof(chute_host, set_result))
L(offsetof(chute_host, refuse_key))
L(offsetof(chute_state, event_sink)) L(offsetof(chute_state, event_ctx))
L(offsetof(chute_plugin, contract))
L(CHUTE_SYSTEM_SIZE_1_0) L(CHUTE_HOST_SIZE_1_0) L(CHUTE_STATE_SIZE_1_0) L(CHUTE_PLUGIN_SIZE_1_0)
L(CHUTE_HOST_SIZE_1_1) L(CHUTE_STATE_SIZE_1_1) L(CHUTE_PLUGIN_SIZE_1_1)
L(CHUTE_RESULT_DECL_SIZE_1_1) L(CHUTE_CONTRACT_SIZE_1_1)
L(CHUTE_MEMBER_NONE) L(CHUTE_MEMBER_LINES) L(CHUTE_MEMBER_RISERS) L(CHUTE_MEMBER_OTHER)
L(CHUTE_RESULT_T_DT) L(CHUTE_RESULT_V_S) L(CHUTE_RESULT_F_S) L(CHUTE_RESULT_T_F)
L(CHUTE_RESULT_F_O) L(CHUTE_RESULT_T_O) L(CHUTE_RESULT_V_E) L(CHUTE_RESULT_T_T)
L(CHUTE_RESULT_COUNT) L(CHUTE_DIM_COUNT_) L(CHUTE_PARAM_KIND_COUNT_)
L(CHUTE_PHASE_BIT(CHUTE_PHASE_OPEN))
