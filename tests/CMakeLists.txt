set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
add_executable(test_equations test_equations.c)
target_link_libraries(test_equations PRIVATE chuteperf m)
add_test(NAME equations COMMAND test_equations)

# Tests that need the plugins find them in the build tree.
set(CHUTE_TEST_ENV "CHUTEPERF_PLUGIN_PATH=${CHUTEPERF_PLUGIN_BUILD_DIR}")

add_executable(validate_tables validate_tables.c)
target_link_libraries(validate_tables PRIVATE chuteperf_core)
foreach(table I II III V VII IX X XI XIII)
  add_test(NAME validate_table_${table}
           COMMAND validate_tables ${table} ${PROJECT_SOURCE_DIR})
  set_tests_properties(validate_table_${table} PROPERTIES ENVIRONMENT "${CHUTE_TEST_ENV}")
endforeach()
# docs/validation.md must be what the program generates now.
add_test(NAME validation_doc COMMAND sh -c
  "\"$1\" --markdown \"$2\" validation.md >/dev/null && diff -u \"$2/docs/validation.md\" validation.md && echo 'validation_doc: 1 passed, 0 failed'"
  sh $<TARGET_FILE:validate_tables> ${PROJECT_SOURCE_DIR})
set_tests_properties(validation_doc PROPERTIES ENVIRONMENT "${CHUTE_TEST_ENV}")

# Deliberately broken plugins (tests/plugins/broken.c), one per defect, in
# build/tests/broken/.  `good` is the same source without a defect.
set(BROKEN_DIR "${CMAKE_CURRENT_BINARY_DIR}/broken")
set(BROKEN_PLUGINS
  "good|"
  "no_entry|DEFECT_NO_ENTRY"
  "v2_symbol|DEFECT_V2_SYMBOL"
  "wrong_major|PLUGIN_MAJOR=2"
  "newer_minor|PLUGIN_MINOR=1"
  "size_too_small|PLUGIN_SIZE=8"
  "no_run|DEFECT_NO_RUN"
  "dup_key|DEFECT_DUP_KEY"
  "bad_default|DEFECT_BAD_DEFAULT"
  "bad_enum_default|DEFECT_BAD_ENUM_DEFAULT"
  "bad_offset|DEFECT_BAD_OFFSET"
  "wrong_id|DEFECT_WRONG_ID"
  "inflation|"
  "run_error|DEFECT_RUN_ERROR"
  "writes_nan|DEFECT_WRITES_NAN"
  "create_error|DEFECT_CREATE_ERROR")
foreach(spec ${BROKEN_PLUGINS})
  string(REPLACE "|" ";" parts "${spec}")
  list(GET parts 0 name)
  list(GET parts 1 defect)
  add_library(broken_${name} MODULE plugins/broken.c)
  target_link_libraries(broken_${name} PRIVATE chuteperf)
  set_target_properties(broken_${name} PROPERTIES PREFIX "" OUTPUT_NAME ${name}
    LIBRARY_OUTPUT_DIRECTORY "${BROKEN_DIR}" C_VISIBILITY_PRESET hidden)
  target_compile_definitions(broken_${name} PRIVATE PLUGIN_ID="${name}")
  if(defect)
    target_compile_definitions(broken_${name} PRIVATE ${defect})
  endif()
endforeach()

add_executable(test_loader test_loader.c)
target_link_libraries(test_loader PRIVATE chuteperf_core)
add_test(NAME loader COMMAND test_loader ${BROKEN_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(loader PROPERTIES ENVIRONMENT "${CHUTE_TEST_ENV}")

# Command-line catalogues (POSIX shell).
add_test(NAME bad_input COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.sh
         $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR} ${BROKEN_DIR})
add_test(NAME cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli.sh
         $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR})
# Install, build the SDK example out of tree, run it.  Skipped in sanitizer
# builds: the example is built without the sanitizer runtime.
if(NOT CHUTEPERF_SANITIZE)
  add_test(NAME install_sdk_example COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install.sh
           ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
endif()

add_executable(test_extraction test_extraction.c)
target_link_libraries(test_extraction PRIVATE chuteperf_core)
add_test(NAME extraction_hand_calculation COMMAND test_extraction ${PROJECT_SOURCE_DIR})
set_tests_properties(extraction_hand_calculation PROPERTIES ENVIRONMENT "${CHUTE_TEST_ENV}")

add_executable(test_properties test_properties.c)
target_link_libraries(test_properties PRIVATE chuteperf_core)
add_test(NAME properties COMMAND test_properties)
set_tests_properties(properties PROPERTIES ENVIRONMENT "${CHUTE_TEST_ENV}")

# libFuzzer targets (CHUTEPERF_FUZZ=ON, clang).  Each CTest runs a target for
# a bounded number of inputs from the seeds in conf/ (new inputs go to
# build/tests/fuzz-corpus/<target>); scripts/fuzz.sh runs long campaigns.
if(CHUTEPERF_FUZZ)
  set(FUZZ_RUNS 20000 CACHE STRING "inputs per fuzz target in the CTest runs")
  foreach(target config value case)
    add_executable(fuzz_${target} fuzz/fuzz_${target}.c)
    target_link_libraries(fuzz_${target} PRIVATE chuteperf_core)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    set(corpus "${CMAKE_CURRENT_BINARY_DIR}/fuzz-corpus/${target}")
    file(MAKE_DIRECTORY "${corpus}")
    set(seeds "")
    if(target STREQUAL "config")
      set(seeds "${PROJECT_SOURCE_DIR}/conf/systems" "${CMAKE_CURRENT_SOURCE_DIR}/conf")
    endif()
    add_test(NAME fuzz_${target}
             COMMAND fuzz_${target} -runs=${FUZZ_RUNS} -max_len=8192 -print_final_stats=1
                     -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/fuzz-crash-${target}-
                     "${corpus}" ${seeds})
    set_tests_properties(fuzz_${target} PROPERTIES TIMEOUT 300 ENVIRONMENT
      "${CHUTE_TEST_ENV};LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/lsan.supp")
  endforeach()
endif()

# valgrind memcheck over the end-to-end runs (not in sanitizer builds: the
# two do not mix).
find_program(VALGRIND valgrind)
if(VALGRIND AND NOT CHUTEPERF_SANITIZE)
  add_test(NAME memcheck COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/memcheck.sh
           $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR})
  set_tests_properties(memcheck PROPERTIES TIMEOUT 900)
endif()

# The JSON output against the CSV of the same runs (jansson parses it).
pkg_check_modules(JANSSON REQUIRED IMPORTED_TARGET jansson)
add_executable(test_json test_json.c)
target_link_libraries(test_json PRIVATE PkgConfig::JANSSON m)
file(GLOB SHIPPED_SYSTEMS "${PROJECT_SOURCE_DIR}/conf/systems/*.ini")
add_test(NAME json_matches_csv COMMAND test_json $<TARGET_FILE:chuteperf_exe> ${SHIPPED_SYSTEMS})

add_test(NAME man_page COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/man.sh
         $<TARGET_FILE:chuteperf_exe> ${CMAKE_BINARY_DIR}/chuteperf.1)
