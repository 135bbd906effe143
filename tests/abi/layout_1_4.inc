/* What ABI 1.4 added, as a 1.4 plugin was compiled with: included by
 * layout_1_4.c (built against tests/abi/1.4's headers) and by test_abi.c
 * (against today's), after the earlier lists.  SIZE is sizeof in 1.4 and the
 * frozen size (CHUTE_*_SIZE_1_4) today. */
L(offsetof(chute_plugin, simulation)) L(SIZE(chute_plugin)) L(CHUTE_PLUGIN_SIZE_1_4)
L(CHUTE_DIM_ANGLE) L(CHUTE_DIM_COUNT_)
L(CHUTE_SIM_TOGETHER) L(CHUTE_SIM_HELD) L(CHUTE_SIM_APART) L(CHUTE_SIM_LINE) L(CHUTE_SIM_AUX)
L(sizeof(chute_sim_body)) L(offsetof(chute_sim_body, x_m)) L(offsetof(chute_sim_body, z_m))
L(offsetof(chute_sim_body, vx_ms)) L(offsetof(chute_sim_body, vz_ms))
L(offsetof(chute_sim_point, t_s)) L(offsetof(chute_sim_point, t_stage_s))
L(offsetof(chute_sim_point, load)) L(offsetof(chute_sim_point, pack))
L(offsetof(chute_sim_point, rho_load_kgm3)) L(offsetof(chute_sim_point, rho_pack_kgm3))
L(offsetof(chute_sim_point, aux)) L(SIZE(chute_sim_point)) L(CHUTE_SIM_POINT_SIZE_1_4)
L(offsetof(chute_sim_bodies, link)) L(offsetof(chute_sim_bodies, load_mass_kg))
L(offsetof(chute_sim_bodies, load_drag_area_m2)) L(offsetof(chute_sim_bodies, pack_mass_kg))
L(offsetof(chute_sim_bodies, pack_drag_area_m2)) L(offsetof(chute_sim_bodies, air_mass_kg))
L(offsetof(chute_sim_bodies, air_mass_rate_kgs)) L(offsetof(chute_sim_bodies, line_length_m))
L(offsetof(chute_sim_bodies, line_stiffness_npm)) L(offsetof(chute_sim_bodies, line_damping_nspm))
L(offsetof(chute_sim_bodies, aux_rate)) L(offsetof(chute_sim_bodies, event))
L(offsetof(chute_sim_bodies, event_name)) L(SIZE(chute_sim_bodies)) L(CHUTE_SIM_BODIES_SIZE_1_4)
L(offsetof(chute_simulation, begin)) L(offsetof(chute_simulation, bodies))
L(offsetof(chute_simulation, event)) L(SIZE(chute_simulation)) L(CHUTE_SIMULATION_SIZE_1_4)
