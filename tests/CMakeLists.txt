set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
add_executable(test_equations test_equations.c)
target_link_libraries(test_equations PRIVATE chuteperf m)
add_test(NAME equations COMMAND test_equations)

# Tests that need the plugins find them in the build tree.
set(CHUTE_TEST_ENV "CHUTEPERF_PLUGIN_PATH=${CHUTEPERF_PLUGIN_BUILD_DIR}")

add_executable(validate_tables validate_tables.c)
target_link_libraries(validate_tables PRIVATE chuteperf_core)
foreach(table I)
  add_test(NAME validate_table_${table}
           COMMAND validate_tables ${table} ${PROJECT_SOURCE_DIR})
  set_tests_properties(validate_table_${table} PROPERTIES ENVIRONMENT "${CHUTE_TEST_ENV}")
endforeach()
