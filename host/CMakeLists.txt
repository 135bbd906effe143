# The host as a static core library (the tests link it) plus a thin main.c.
add_library(chuteperf_core STATIC
  cli/cli.c cli/cmd_info.c cli/cmd_montecarlo.c cli/cmd_plot.c cli/cmd_run.c cli/cmd_simulate.c
  cli/cmd_sweep.c cli/common.c cli/landing.c
  output/charts.c output/mc_report.c output/numfmt.c output/output.c output/report.c
  output/report_json.c output/report_values.c output/sim_history.c output/warn.c
  engine/chain.c engine/chain_host.c engine/margin.c engine/mc_statefile.c engine/opening.c
  engine/mc_stats.c engine/montecarlo.c engine/simulate.c engine/sweep.c
  engine/sim_model.c engine/sim_peaks.c engine/validity.c engine/warn_tally.c engine/drift.c
  system/config.c system/config_conditions.c system/config_describe.c system/config_doc.c
  system/config_tables.c system/config_target.c system/config_values.c system/config_wind.c
  system/dispersion.c system/materials.c system/sounding.c system/units.c system/units_text.c
  plugins/abi.c plugins/canopy.c plugins/checks.c plugins/loader.c plugins/loader_core.c
  plugins/search.c
  stages/builtin_descent.c stages/builtin_inflation.c stages/builtin_line_deployment.c
  base/suggest.c base/text.c)
target_include_directories(chuteperf_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chuteperf_core PUBLIC chuteperf PkgConfig::INIH PkgConfig::UDUNITS
                      PkgConfig::JANSSON PkgConfig::GSL Threads::Threads
                      ${CMAKE_DL_LIBS} m)
# chuteperf's part of udunits2's unit database (scripts/units_db.py), next
# to the program in the build tree and installed beside its data.
configure_file(${PROJECT_SOURCE_DIR}/share/chuteperf-units.xml
               ${CMAKE_BINARY_DIR}/share/chuteperf/units.xml COPYONLY)
install(FILES ${PROJECT_SOURCE_DIR}/share/chuteperf-units.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/chuteperf RENAME units.xml)
target_compile_definitions(chuteperf_core PRIVATE
  CHUTEPERF_UNITS_DB="${CMAKE_INSTALL_FULL_DATADIR}/chuteperf/units.xml"
  CHUTEPERF_VERSION="${PROJECT_VERSION}"
  CHUTEPERF_PLUGIN_DIR="${CHUTEPERF_PLUGIN_DIR}"
  CHUTEPERF_RELATIVE_PLUGIN_DIR="${CHUTEPERF_PLUGIN_RELDIR}")

add_executable(chuteperf_exe cli/main.c)
set_target_properties(chuteperf_exe PROPERTIES OUTPUT_NAME chuteperf)
target_link_libraries(chuteperf_exe PRIVATE chuteperf_core)
install(TARGETS chuteperf_exe RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
