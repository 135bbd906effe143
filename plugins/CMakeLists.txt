# One MODULE per deployment method: plugins/<id>/<id>.c -> build/plugins/<id>.so
foreach(id static_line pilot_chute free_fall extraction reefed staged_reefing)
  chute_add_plugin(${id} ${id}/${id}.c)
endforeach()
# staged_reefing integrates the flight with GSL's ODE drivers; its simulate
# callbacks are a file of their own.
target_sources(staged_reefing PRIVATE staged_reefing/sr_simulate.c)
target_link_libraries(staged_reefing PRIVATE PkgConfig::GSL)
