set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
add_executable(test_equations unit/equations.c)
target_link_libraries(test_equations PRIVATE chuteperf PkgConfig::GSL m)
add_test(NAME equations COMMAND test_equations)
add_executable(test_opening unit/opening.c)
target_link_libraries(test_opening PRIVATE chuteperf m)
add_test(NAME opening COMMAND test_opening)

# Tests that need the plugins find them in the build tree.
set(CHUTE_TEST_ENV "CHUTEPERF_PLUGIN_PATH=${CHUTEPERF_PLUGIN_BUILD_DIR}")

add_executable(validate_tables unit/validate_tables.c)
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

# Deliberately broken plugins, one per defect, in build/tests/broken/:
# "name|definition|source" (source tests/plugins/broken.c when not given;
# DECLARED_ID=x becomes the string "x").  `good` is broken.c without a defect.
set(BROKEN_DIR "${CMAKE_CURRENT_BINARY_DIR}/broken")
math(EXPR HOST_NEXT_MINOR "${CHUTEPERF_ABI_MINOR} + 1") # a minor no host has yet
set(BROKEN_PLUGINS
  "good|"
  "no_entry|DEFECT_NO_ENTRY"
  "v2_symbol|DEFECT_V2_SYMBOL,PLUGIN_MAJOR=2,PLUGIN_MINOR=0"
  "wrong_major|PLUGIN_MAJOR=2,PLUGIN_MINOR=0"
  "major_zero|PLUGIN_MAJOR=0,PLUGIN_MINOR=0"
  "newer_minor|PLUGIN_MINOR=${HOST_NEXT_MINOR}"
  "size_too_small|PLUGIN_SIZE=8"
  "size_overstated|PLUGIN_SIZE=4096"
  "no_run|DEFECT_NO_RUN"
  "dup_key|DEFECT_DUP_KEY"
  "bad_default|DEFECT_BAD_DEFAULT"
  "bad_enum_default|DEFECT_BAD_ENUM_DEFAULT"
  "unused_default|DEFECT_UNUSED_DEFAULT"
  "choice_range|DEFECT_CHOICE_RANGE"
  "set_old_minor|PLUGIN_MINOR=1"
  "set_all|DEFECT_SET_ALL"
  "set_too_many|DEFECT_SET_TOO_MANY"
  "set_default_empty|DEFECT_SET_DEFAULT_EMPTY"
  "set_default_beyond|DEFECT_SET_DEFAULT_BEYOND"
  "set_range|DEFECT_SET_RANGE"
  "bad_offset|DEFECT_BAD_OFFSET"
  "wrong_id|DEFECT_WRONG_ID"
  "q|"
  "short_id|DECLARED_ID=short_i"
  "long_id|DECLARED_ID=long_idx"
  "inflation|"
  "canopy|"
  "strength|"
  "run_error|DEFECT_RUN_ERROR"
  "writes_nan|DEFECT_WRITES_NAN"
  "create_error|DEFECT_CREATE_ERROR"
  # Pointers the host must not follow.
  "id_outside|DEFECT_ID_OUTSIDE"
  "id_binary|DEFECT_ID_BINARY"
  "summary_libc|DEFECT_SUMMARY_LIBC"
  "params_outside|DEFECT_PARAMS_OUTSIDE"
  "params_libc|DEFECT_PARAMS_LIBC"
  "params_misaligned|DEFECT_PARAMS_MISALIGNED"
  "key_outside|DEFECT_KEY_OUTSIDE"
  "help_outside|DEFECT_HELP_OUTSIDE"
  "choices_outside|DEFECT_CHOICES_OUTSIDE"
  "choices_libc|DEFECT_CHOICES_LIBC"
  "choices_misaligned|DEFECT_CHOICES_MISALIGNED"
  "choice_outside|DEFECT_CHOICE_OUTSIDE"
  "create_libc|DEFECT_CREATE_LIBC"
  "create_small|DEFECT_CREATE_SMALL"
  "run_data|DEFECT_RUN_DATA"
  "destroy_free|DEFECT_DESTROY_FREE"
  # ABI 1.4's simulation struct.
  "sim_no_begin|DEFECT_SIM_NO_BEGIN"
  "sim_old_header|DEFECT_SIM_OLD_HEADER"
  "sim_outside|DEFECT_SIM_OUTSIDE"
  # ABI 1.5's notes on the parameters.
  "note_unknown_key|DEFECT_NOTE_UNKNOWN_KEY"
  "note_escape|DEFECT_NOTE_ESCAPE"
  "note_outside|DEFECT_NOTE_OUTSIDE"
  "config_huge|DEFECT_CONFIG_HUGE"
  # Text that must not reach a terminal or JSON.
  "summary_escape|DEFECT_SUMMARY_ESCAPE"
  "summary_tab|DEFECT_SUMMARY_TAB"
  "summary_del|DEFECT_SUMMARY_DEL"
  "summary_c1|DEFECT_SUMMARY_C1"
  "summary_bad_utf8|DEFECT_SUMMARY_BAD_UTF8"
  "summary_overlong|DEFECT_SUMMARY_OVERLONG"
  "summary_surrogate|DEFECT_SUMMARY_SURROGATE"
  "summary_bidi|DEFECT_SUMMARY_BIDI"
  "summary_isolate|DEFECT_SUMMARY_ISOLATE"
  "help_newline|DEFECT_HELP_NEWLINE"
  "help_escape|DEFECT_HELP_ESCAPE"
  "help_truncated_utf8|DEFECT_HELP_TRUNCATED_UTF8"
  "key_escape|DEFECT_KEY_ESCAPE"
  "choice_escape|DEFECT_CHOICE_ESCAPE"
  "utf8_ok|DEFECT_UTF8_OK"
  # The entry symbol itself (tests/plugins/entry_symbol.c).
  "garbage|ENTRY_GARBAGE|entry_symbol.c"
  "garbage_body|ENTRY_GARBAGE_BODY|entry_symbol.c"
  "tiny_entry|ENTRY_TINY|entry_symbol.c"
  "header_only|ENTRY_HEADER_ONLY|entry_symbol.c"
  "function_entry|ENTRY_FUNCTION|entry_symbol.c"
  "tls_entry|ENTRY_TLS|entry_symbol.c"
  "unterminated||unterminated.c"
  "entry_in_dep||entry_dep.c")
foreach(spec ${BROKEN_PLUGINS})
  string(REPLACE "|" ";" parts "${spec}")
  list(LENGTH parts n_parts)
  list(GET parts 0 name)
  list(GET parts 1 defect)
  set(source broken.c)
  if(n_parts GREATER 2)
    list(GET parts 2 source)
  endif()
  add_library(broken_${name} MODULE plugins/${source})
  target_link_libraries(broken_${name} PRIVATE chuteperf)
  set_target_properties(broken_${name} PROPERTIES PREFIX "" OUTPUT_NAME ${name}
    LIBRARY_OUTPUT_DIRECTORY "${BROKEN_DIR}" C_VISIBILITY_PRESET hidden)
  target_compile_definitions(broken_${name} PRIVATE PLUGIN_ID="${name}")
  # The ELF size of the entry symbol is what these test: AddressSanitizer
  # would pad the global, and the padding would count in its size.
  if(source STREQUAL "entry_symbol.c" AND CHUTEPERF_SANITIZE)
    target_compile_options(broken_${name} PRIVATE -fno-sanitize=address)
  endif()
  if(defect MATCHES "^DECLARED_ID=(.*)$")
    target_compile_definitions(broken_${name} PRIVATE DECLARED_ID="${CMAKE_MATCH_1}")
  elseif(defect)
    string(REPLACE "," ";" defects "${defect}") # several, comma-separated
    target_compile_definitions(broken_${name} PRIVATE ${defects})
  endif()
endforeach()
# COMMON symbols go after all of .bss: see unterminated.c.
target_compile_options(broken_unterminated PRIVATE -fcommon)
# The library that holds entry_in_dep's entry symbol, out of the way of the
# scans of build/tests/broken.
add_library(broken_entry_dep_lib SHARED plugins/entry_dep.c)
target_link_libraries(broken_entry_dep_lib PRIVATE chuteperf)
target_compile_definitions(broken_entry_dep_lib PRIVATE ENTRY_DEP_LIBRARY)
set_target_properties(broken_entry_dep_lib PROPERTIES OUTPUT_NAME entry_dep
  LIBRARY_OUTPUT_DIRECTORY "${BROKEN_DIR}/deps" C_VISIBILITY_PRESET hidden)
target_link_libraries(broken_entry_in_dep PRIVATE broken_entry_dep_lib)

add_executable(test_loader unit/loader.c)
target_link_libraries(test_loader PRIVATE chuteperf_core)
target_compile_definitions(test_loader PRIVATE HOST_NEXT_MINOR=${HOST_NEXT_MINOR})
add_test(NAME loader COMMAND test_loader ${BROKEN_DIR} ${PROJECT_SOURCE_DIR})
# A timeout: a FIFO named like a plugin would hang a careless loader.
set_tests_properties(loader PROPERTIES ENVIRONMENT "${CHUTE_TEST_ENV}" TIMEOUT 180)
# The same through the program: list and chains over hostile directories.
add_test(NAME plugin_trust COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/plugin_trust.sh
         $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR} ${BROKEN_DIR})
set_tests_properties(plugin_trust PROPERTIES TIMEOUT 300
                     ENVIRONMENT "CHUTEPERF_PLUGIN_RELDIR=${CHUTEPERF_PLUGIN_RELDIR}")

# Command-line catalogues (POSIX shell).
add_test(NAME bad_input COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/bad_input.sh
         $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR} ${BROKEN_DIR})
add_test(NAME cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/cli.sh
         $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR})
add_test(NAME usability COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/usability.sh
         $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR})
# new for every canopy type, both unit systems and every shipped chain shape:
# check and run accept the file; the type's own typical values; SI in SI.
add_test(NAME new_types COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/new_types.sh
         $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR})
# Install, build the SDK example out of tree, run it.  Skipped in sanitizer
# builds: the example is built without the sanitizer runtime.
if(NOT CHUTEPERF_SANITIZE)
  add_test(NAME install_sdk_example COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/install_sdk_example.sh
           ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
endif()

# What -o may replace (devices, FIFOs, links, modes, owners, inputs), and the
# temporary file removed on a signal.
add_test(NAME output COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/output.sh
         $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR})
add_executable(test_numfmt unit/numfmt.c)
target_link_libraries(test_numfmt PRIVATE chuteperf_core)
add_test(NAME numfmt COMMAND test_numfmt)
add_executable(test_output unit/output_signals.c)
target_link_libraries(test_output PRIVATE chuteperf_core)
add_test(NAME output_signals COMMAND test_output)

# Data never executes: hostile names through `chuteperf plot`, and the
# gnuplot string writer against gnuplot (line breaks included).
add_test(NAME plot_hostile_names COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/plot_hostile_names.sh
         $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR})
add_executable(test_plot unit/plot_strings.c)
target_link_libraries(test_plot PRIVATE chuteperf_core)
add_test(NAME plot_strings COMMAND test_plot)

# Results are physical: impossible openings are case errors, Eqn 1 always
# brackets its root, a reefing delay of 0 s fills no faster than no reefing.
add_test(NAME physical COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/physical.sh
         $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR})

# Stages that leave an unphysical state or an unterminated or unclean
# message (tests/plugins/unphysical.c), one defect each, in
# build/tests/unphysical/.
set(UNPHYSICAL_DIR "${CMAKE_CURRENT_BINARY_DIR}/unphysical")
foreach(defect NEGATIVE_TIME NEGATIVE_SPEED ZERO_V_S NEGATIVE_FORCE ZERO_RATE_OF_DESCENT
               NEGATIVE_MASS V0_USED NO_MASSES EVENT_BACKWARDS EVENT_NAN_TIME T_O_BEFORE_T_DT UNTERMINATED_ERROR
               CONTROL_ERROR UNTERMINATED_CREATE_ERROR EVENT_BAD_NAME EVENT_HEAP_NAME
               MANY_EVENTS TOO_MANY_EVENTS EVENT_INF_ON_ERROR CASE_CONDITIONS ARRAY_EVENTS
               CONTROL_LOG CASE_WARNINGS WARN_IN_CREATE CHANGING_NAME TABLE_REWRITE)
  string(TOLOWER ${defect} name)
  add_library(unphysical_${name} MODULE plugins/unphysical.c)
  target_link_libraries(unphysical_${name} PRIVATE chuteperf)
  set_target_properties(unphysical_${name} PROPERTIES PREFIX "" OUTPUT_NAME ${name}
    LIBRARY_OUTPUT_DIRECTORY "${UNPHYSICAL_DIR}" C_VISIBILITY_PRESET hidden)
  target_compile_definitions(unphysical_${name} PRIVATE PLUGIN_ID="${name}" WRITES_${defect})
endforeach()
# Simulated stages with one defect each (tests/plugins/sim_defects.c), in
# build/tests/sim_defects/: simulate.sh runs them.
set(SIM_DEFECTS_DIR "${CMAKE_CURRENT_BINARY_DIR}/sim_defects")
foreach(defect BAD_EVENT_NAME HEAP_EVENT_NAME NEVER_CLEARS STALLS MANY_EVENTS)
  string(TOLOWER ${defect} name)
  add_library(sim_defect_${name} MODULE plugins/sim_defects.c)
  target_link_libraries(sim_defect_${name} PRIVATE chuteperf)
  set_target_properties(sim_defect_${name} PROPERTIES PREFIX "" OUTPUT_NAME sim_${name}
    LIBRARY_OUTPUT_DIRECTORY "${SIM_DEFECTS_DIR}" C_VISIBILITY_PRESET hidden)
  target_compile_definitions(sim_defect_${name} PRIVATE PLUGIN_ID="sim_${name}" SIM_${defect})
endforeach()
add_executable(test_unphysical unit/unphysical_stages.c)
target_link_libraries(test_unphysical PRIVATE chuteperf_core)
add_test(NAME unphysical_stages COMMAND test_unphysical ${UNPHYSICAL_DIR})

add_executable(test_extraction unit/extraction_hand_calculation.c)
target_link_libraries(test_extraction PRIVATE chuteperf_core)
add_test(NAME extraction_hand_calculation COMMAND test_extraction ${PROJECT_SOURCE_DIR})
set_tests_properties(extraction_hand_calculation PROPERTIES ENVIRONMENT "${CHUTE_TEST_ENV}")

# The G-12D with the A-22 (Table VIII withheld): the chain against a hand
# calculation of the reading in conf/systems/g12d-a22.ini.
add_executable(test_a22 unit/a22_hand_calculation.c)
target_link_libraries(test_a22 PRIVATE chuteperf_core)
add_test(NAME a22_hand_calculation COMMAND test_a22 ${PROJECT_SOURCE_DIR})
set_tests_properties(a22_hand_calculation PROPERTIES ENVIRONMENT "${CHUTE_TEST_ENV}")

# Every parameter of every table at its declared bounds and just beyond.
add_executable(test_boundaries unit/boundaries.c)
target_link_libraries(test_boundaries PRIVATE chuteperf_core)
add_test(NAME boundaries COMMAND test_boundaries)
set_tests_properties(boundaries PROPERTIES ENVIRONMENT "${CHUTE_TEST_ENV}")

add_executable(test_properties unit/properties.c)
target_link_libraries(test_properties PRIVATE chuteperf_core)
add_test(NAME properties COMMAND test_properties)
set_tests_properties(properties PROPERTIES ENVIRONMENT "${CHUTE_TEST_ENV}")

# The grammar of a value: every accepted spelling to its SI value, every
# refused class with its message.
add_executable(test_units unit/units.c)
target_link_libraries(test_units PRIVATE chuteperf_core)
add_test(NAME units COMMAND test_units)
# Soundings and wind profiles: both formats read, interpolated and refused
# as docs/wind.md says; the shipped examples against the standard atmosphere.
add_executable(test_sounding unit/sounding.c)
target_link_libraries(test_sounding PRIVATE chuteperf_core)
add_test(NAME sounding COMMAND test_sounding ${PROJECT_SOURCE_DIR})
# The closed form's drift against hand calculations (constant and layered
# winds, the track's axes, the landing energy).
add_executable(test_drift unit/drift.c)
target_link_libraries(test_drift PRIVATE chuteperf_core)
add_test(NAME drift COMMAND test_drift)
# Warnings counted by kind (host/engine/warn_tally.c).
add_executable(test_warn_tally unit/warn_tally.c)
target_link_libraries(test_warn_tally PRIVATE chuteperf_core)
add_test(NAME warn_tally COMMAND test_warn_tally)

# libFuzzer targets (CHUTEPERF_FUZZ=ON, clang).  Each CTest runs a target for
# a bounded number of inputs from the seeds in conf/, from an empty corpus
# of its own (build/tests/fuzz-ctest-corpus/<target>); scripts/fuzz.sh runs
# long campaigns, whose corpus (build/tests/fuzz-corpus/) it leaves alone.
if(CHUTEPERF_FUZZ)
  set(FUZZ_RUNS 20000 CACHE STRING "inputs per fuzz target in the CTest runs")
  # fuzz_case's later inputs (lim 11 bytes and more: whole random systems,
  # simulated) take tens of ms each under ASan+UBSan: 20,000 of them ran
  # 550-660 s, past the 300 s a test has, 8,000 about 20 s (two cores).
  set(FUZZ_CASE_RUNS 8000 CACHE STRING "inputs of fuzz_case in the CTest runs")
  # A fixed seed: the CTest run explores the same inputs every time (no
  # flake); scripts/fuzz.sh's long campaigns take random ones.
  set(FUZZ_SEED 1 CACHE STRING "libFuzzer -seed of the CTest runs")
  foreach(target config value case merge sounding)
    add_executable(fuzz_${target} fuzz/fuzz_${target}.c)
    target_link_libraries(fuzz_${target} PRIVATE chuteperf_core)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    # (its own corpus: scripts/fuzz.sh's campaigns keep theirs in fuzz-corpus/)
    set(corpus "${CMAKE_CURRENT_BINARY_DIR}/fuzz-ctest-corpus/${target}")
    set(seeds "")
    if(target STREQUAL "config")
      set(seeds "${PROJECT_SOURCE_DIR}/conf/systems" "${CMAKE_CURRENT_SOURCE_DIR}/conf")
    elseif(target STREQUAL "merge")
      set(seeds "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/merge-seeds")
    elseif(target STREQUAL "sounding")
      set(seeds "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/sounding-seeds")
    endif()
    set(runs ${FUZZ_RUNS})
    if(target STREQUAL "case")
      set(runs ${FUZZ_CASE_RUNS})
    endif()
    # The corpus starts empty each run (with the seeds): with the fixed seed
    # the run explores the same inputs every time, and its length does not
    # grow with the runs before it (a corpus kept from run to run had grown
    # to 413 inputs and the run past its 300 s).
    add_test(NAME fuzz_${target}
             COMMAND sh -c "rm -rf \"$1\" && mkdir -p \"$1\" && shift && exec \"$@\""
                     sh "${corpus}"
                     $<TARGET_FILE:fuzz_${target}> -runs=${runs} -seed=${FUZZ_SEED} -max_len=8192
                     -print_final_stats=1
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
  add_test(NAME memcheck COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/memcheck.sh
           $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR})
  set_tests_properties(memcheck PROPERTIES TIMEOUT 900)
endif()

# The JSON output against the CSV of the same runs (jansson parses it).
add_executable(test_json unit/json_matches_csv.c)
target_link_libraries(test_json PRIVATE PkgConfig::JANSSON m)
file(GLOB SHIPPED_SYSTEMS "${PROJECT_SOURCE_DIR}/conf/systems/*.ini")
add_test(NAME json_matches_csv COMMAND test_json $<TARGET_FILE:chuteperf_exe> ${SHIPPED_SYSTEMS})
# Every number of the imperial outputs converted into the SI ones (CSV, JSON,
# and the table against the CSV).
add_executable(test_conversion unit/units_of_every_output.c)
target_link_libraries(test_conversion PRIVATE PkgConfig::JANSSON m)
add_test(NAME units_of_every_output COMMAND test_conversion $<TARGET_FILE:chuteperf_exe>
         ${SHIPPED_SYSTEMS} ${PROJECT_SOURCE_DIR}/tests/conf/base.ini)

# The SDK's example plugins, built in the tree for their system files'
# golden outputs (the install test builds them out of tree as a user does).
foreach(ex sail mortar)
  add_library(example_${ex} MODULE ${PROJECT_SOURCE_DIR}/sdk/examples/${ex}/${ex}.c)
  target_link_libraries(example_${ex} PRIVATE chuteperf m)
  set_target_properties(example_${ex} PROPERTIES PREFIX "" OUTPUT_NAME ${ex}
                        LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/examples"
                        C_VISIBILITY_PRESET hidden)
endforeach()
# Canopy modules for the loader's checks (tests/e2e/canopy_types.sh): name|defines.
set(CANOPY_MODULE_DIR "${CMAKE_CURRENT_BINARY_DIR}/canopies")
foreach(spec "good_module|" "haak_module|HAAK_EQN18" "copy_model|COPY_MODEL"
             "haak_null|HAAK_NULL" "law_unknown|LAW_UNKNOWN" "bad_cx|BAD_CX"
             "low_growth|LOW_GROWTH" "low_cd0|LOW_CD0"
             "old_constants|OLD_CONSTANTS" "no_source|NO_SOURCE"
             "other_constants|OTHER_CONSTANTS_ID" "method_symbol|METHOD_SYMBOL"
             "renamed|" "flat_circular|")
  string(REPLACE "|" ";" parts "${spec}")
  list(GET parts 0 name)
  list(LENGTH parts n_parts)
  add_library(canopy_${name} MODULE plugins/canopy_module.c)
  target_link_libraries(canopy_${name} PRIVATE chuteperf m)
  if(NOT name STREQUAL "renamed")
    target_compile_definitions(canopy_${name} PRIVATE "MODULE_ID=\"${name}\"")
  endif()
  if(n_parts GREATER 1)
    list(GET parts 1 defs)
    if(defs)
      target_compile_definitions(canopy_${name} PRIVATE ${defs})
    endif()
  endif()
  set_target_properties(canopy_${name} PROPERTIES PREFIX "" OUTPUT_NAME ${name}
    SUFFIX ".canopy.so" LIBRARY_OUTPUT_DIRECTORY "${CANOPY_MODULE_DIR}" C_VISIBILITY_PRESET hidden)
endforeach()

# The example canopy module: <type>.canopy.so.
add_library(example_triconical MODULE ${PROJECT_SOURCE_DIR}/sdk/examples/triconical/triconical.c)
target_link_libraries(example_triconical PRIVATE chuteperf m)
set_target_properties(example_triconical PROPERTIES PREFIX "" OUTPUT_NAME triconical
                      SUFFIX ".canopy.so"
                      LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/examples"
                      C_VISIBILITY_PRESET hidden)

# Golden outputs of every shipped and test system (tests/e2e/golden.sh says how
# to regenerate them).
add_test(NAME golden COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/golden.sh $<TARGET_FILE:chuteperf_exe>
         ${PROJECT_SOURCE_DIR} ${BROKEN_DIR})

add_test(NAME man_page COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/man_page.sh
         $<TARGET_FILE:chuteperf_exe> ${CMAKE_BINARY_DIR}/chuteperf.1)
# One version: plugin.h's ABI, the program's, the CMake package's, the .pc's,
# the examples', the README's and docs' (tests/e2e/versions.sh).
add_test(NAME versions COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/versions.sh
         $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
# host/ by layer: every include runs down (tests/e2e/layers.sh, host/README.md).
add_test(NAME layers COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/layers.sh ${PROJECT_SOURCE_DIR})
# No function over 100 lines, no source file over 1,000 (tests/e2e/sizes.sh).
add_test(NAME sizes COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/sizes.sh ${PROJECT_SOURCE_DIR})
# Each source cited with one year (tests/e2e/citations.sh).
add_test(NAME citations COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/citations.sh ${PROJECT_SOURCE_DIR})
# docs/cli.md against --help and the man page, both ways; docs/ini-format.md
# against describe (tests/e2e/cli_reference.sh).
add_test(NAME cli_reference COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/cli_reference.sh
         $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/chuteperf.1)

# ---- ABI growth ------------------------------------------------------------
# Plugins built against each released header (tests/abi/<minor>/, verbatim)
# and against today's, in build/tests/abi-plugins/: every one must load and
# run in this host (tests/e2e/abi_plugins.sh, tests/unit/abi_future_host.c).
set(ABI_PLUGIN_DIR "${CMAKE_CURRENT_BINARY_DIR}/abi-plugins")
# They link against libchuteperf as the releases before its symbol versions
# built it (the same sources and soname, no version script), so that their
# references carry no version, as a plugin built then does; at run time the
# host's libchuteperf, of that soname and versioned, serves them.
get_target_property(LIB_SOURCES chuteperf SOURCES)
list(TRANSFORM LIB_SOURCES PREPEND "${PROJECT_SOURCE_DIR}/sdk/")
add_library(chuteperf_unversioned SHARED ${LIB_SOURCES})
target_include_directories(chuteperf_unversioned PUBLIC "${PROJECT_SOURCE_DIR}/sdk/include")
target_link_libraries(chuteperf_unversioned PRIVATE PkgConfig::GSL m)
set_target_properties(chuteperf_unversioned PROPERTIES OUTPUT_NAME chuteperf
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                      LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/unversioned")
add_library(abi_1_0 MODULE abi/plugin_1_0.c)
target_include_directories(abi_1_0 BEFORE PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/abi/1.0)
foreach(name load_cell load_cell_twin)
  add_library(abi_${name} MODULE abi/plugin_1_1.c)
  set_target_properties(abi_${name} PROPERTIES OUTPUT_NAME ${name})
endforeach()
target_compile_definitions(abi_load_cell_twin PRIVATE TWIN)
# ABI 1.1 is released: load_cell is built against its verbatim headers.
foreach(t abi_load_cell abi_load_cell_twin)
  target_include_directories(${t} BEFORE PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/abi/1.1)
endforeach()
# ABI 1.2 is released: a stage and a canopy module built against its headers.
add_library(abi_canopy_report MODULE abi/plugin_1_2.c)
target_compile_definitions(abi_canopy_report PRIVATE STAGE)
set_target_properties(abi_canopy_report PROPERTIES OUTPUT_NAME canopy_report)
add_library(abi_canopy_module_1_2 MODULE abi/plugin_1_2.c)
target_compile_definitions(abi_canopy_module_1_2 PRIVATE MODULE)
set_target_properties(abi_canopy_module_1_2 PROPERTIES OUTPUT_NAME abi_canopy_1_2
                      SUFFIX ".canopy.so")
foreach(t abi_canopy_report abi_canopy_module_1_2)
  target_include_directories(${t} BEFORE PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/abi/1.2)
endforeach()
add_library(abi_load_share MODULE abi/plugin_1_3.c)
set_target_properties(abi_load_share PROPERTIES OUTPUT_NAME load_share)
foreach(t abi_load_share)
  target_include_directories(${t} BEFORE PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/abi/1.3)
endforeach()
add_library(abi_sim_probe MODULE abi/plugin_1_4.c)
set_target_properties(abi_sim_probe PROPERTIES OUTPUT_NAME sim_probe)
target_include_directories(abi_sim_probe BEFORE PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/abi/1.4)
add_library(abi_own_speed MODULE abi/plugin_1_5.c)
set_target_properties(abi_own_speed PROPERTIES OUTPUT_NAME own_speed)
target_include_directories(abi_own_speed BEFORE PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/abi/1.5)
add_library(abi_reef_probe MODULE abi/plugin_1_6.c)
set_target_properties(abi_reef_probe PROPERTIES OUTPUT_NAME reef_probe)
target_include_directories(abi_reef_probe BEFORE PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/abi/1.6)
foreach(t abi_1_0 abi_load_cell abi_load_cell_twin abi_canopy_report abi_canopy_module_1_2
          abi_load_share abi_sim_probe abi_own_speed abi_reef_probe)
  target_link_libraries(${t} PRIVATE chuteperf_unversioned)
  set_target_properties(${t} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY "${ABI_PLUGIN_DIR}"
                        C_VISIBILITY_PRESET hidden)
endforeach()
set_target_properties(abi_1_0 PROPERTIES OUTPUT_NAME abi_1_0)

# The layout of each released ABI, field by field, against today's; the
# symbols libchuteperf exported in each release.
foreach(minor 0 1 2 3 4 5 6)
  add_library(abi_layout_1_${minor} OBJECT abi/layout_1_${minor}.c)
  target_include_directories(abi_layout_1_${minor} BEFORE PRIVATE
                             ${CMAKE_CURRENT_SOURCE_DIR}/abi/1.${minor} ${CMAKE_CURRENT_SOURCE_DIR}/abi)
endforeach()
add_executable(test_abi unit/abi_layout.c ${PROJECT_SOURCE_DIR}/host/plugins/abi.c
               $<TARGET_OBJECTS:abi_layout_1_0> $<TARGET_OBJECTS:abi_layout_1_1>
               $<TARGET_OBJECTS:abi_layout_1_2> $<TARGET_OBJECTS:abi_layout_1_3>
               $<TARGET_OBJECTS:abi_layout_1_4> $<TARGET_OBJECTS:abi_layout_1_5>
               $<TARGET_OBJECTS:abi_layout_1_6>)
target_include_directories(test_abi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/host)
target_link_libraries(test_abi PRIVATE chuteperf ${CMAKE_DL_LIBS})
add_test(NAME abi_layout COMMAND test_abi ${CMAKE_CURRENT_SOURCE_DIR}/abi/1.0/libchuteperf.symbols
         ${CMAKE_CURRENT_SOURCE_DIR}/abi/1.1/libchuteperf.symbols
         ${CMAKE_CURRENT_SOURCE_DIR}/abi/1.2/libchuteperf.symbols
         ${CMAKE_CURRENT_SOURCE_DIR}/abi/1.3/libchuteperf.symbols
         ${CMAKE_CURRENT_SOURCE_DIR}/abi/1.4/libchuteperf.symbols
         ${CMAKE_CURRENT_SOURCE_DIR}/abi/1.5/libchuteperf.symbols
         ${CMAKE_CURRENT_SOURCE_DIR}/abi/1.6/libchuteperf.symbols)

# Today's SDK building for an older host (CHUTE_TARGET_MINOR): each older
# minor's layout and declarations as released, and plugins built for 1.4 and
# 1.1 loaded and run (tests/e2e/abi_target_minor.sh).  Not in sanitizer builds: the
# plugins are built without the sanitizer runtime.
if(NOT CHUTEPERF_SANITIZE)
  add_test(NAME abi_target_minor COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/abi_target_minor.sh
           ${CMAKE_C_COMPILER} $<TARGET_FILE:chuteperf_exe> $<TARGET_FILE:chuteperf>
           ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/examples)
endif()
# ABI 1.0's leftovers warn with -DCHUTE_WARN_DEPRECATED only, and no shipped
# plugin or example uses one (tests/e2e/abi_deprecated.sh).
add_test(NAME abi_deprecated COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/abi_deprecated.sh
         ${CMAKE_C_COMPILER} ${PROJECT_SOURCE_DIR})
# plugin.h under 150 lines, free_fall and each SDK example under 80 lines of
# code (tests/e2e/sdk_author_path.sh, scripts/code_lines.awk).
add_test(NAME sdk_author_path COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/sdk_author_path.sh
         ${PROJECT_SOURCE_DIR})

# A host of a later minor: today's header with one more callback appended to
# chute_plugin and the minor raised, the host's sources built against it.
# It must load today's plugins (smaller than its chute_plugin) and 1.0's.
# Made anew whenever plugin.h changes.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             "${PROJECT_SOURCE_DIR}/sdk/include/chuteperf/plugin.h")
file(READ "${PROJECT_SOURCE_DIR}/sdk/include/chuteperf/plugin.h" ABI_HEADER)
string(REGEX MATCH "#define CHUTE_ABI_MINOR ([0-9]+)" ABI_MINOR_LINE "${ABI_HEADER}")
math(EXPR ABI_NEXT_MINOR "${CMAKE_MATCH_1} + 1")
string(REPLACE "${ABI_MINOR_LINE}" "#define CHUTE_ABI_MINOR ${ABI_NEXT_MINOR}" ABI_HEADER
       "${ABI_HEADER}")
string(REPLACE "    const chute_param_note *notes;\n} chute_plugin;"
       "    const chute_param_note *notes;\n    int (*future_callback)(void *self);\n} chute_plugin;"
       ABI_FUTURE "${ABI_HEADER}")
if(ABI_FUTURE STREQUAL ABI_HEADER)
  message(FATAL_ERROR "tests/CMakeLists.txt: the future header could not be made from plugin.h")
endif()
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/future/chuteperf/plugin.h" "${ABI_FUTURE}")
# Its minor's row of frozen sizes (host/plugins/abi.c: 1.6's, with the
# future chute_plugin's size).
file(READ "${PROJECT_SOURCE_DIR}/host/plugins/abi.c" ABI_TABLE)
string(REPLACE "    /* (the next minor's row here) */"
       "    {{CHUTE_SYSTEM_SIZE_1_6, CHUTE_HOST_SIZE_1_2, CHUTE_STATE_SIZE_1_5, sizeof(chute_plugin),
      CHUTE_RESULT_DECL_SIZE_1_1, CHUTE_CONTRACT_SIZE_1_5, CHUTE_CANOPY_CONSTANTS_SIZE_1_2,
      CHUTE_CANOPY_MODULE_SIZE_1_2, CHUTE_SIMULATION_SIZE_1_4, CHUTE_SIM_POINT_SIZE_1_6,
      CHUTE_SIM_BODIES_SIZE_1_6},
     CHUTE_PARAM_CHOICES + 1, LIST_1_1, 1},"
       ABI_TABLE_FUTURE "${ABI_TABLE}")
if(ABI_TABLE_FUTURE STREQUAL ABI_TABLE)
  message(FATAL_ERROR "tests/CMakeLists.txt: the future row could not be added to abi.c")
endif()
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/future/abi.c" "${ABI_TABLE_FUTURE}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             "${PROJECT_SOURCE_DIR}/host/plugins/abi.c")
get_target_property(CORE_SOURCES chuteperf_core SOURCES)
list(TRANSFORM CORE_SOURCES PREPEND "${PROJECT_SOURCE_DIR}/host/")
list(TRANSFORM CORE_SOURCES REPLACE "^${PROJECT_SOURCE_DIR}/host/plugins/abi.c$"
     "${CMAKE_CURRENT_BINARY_DIR}/future/abi.c")
add_library(chuteperf_core_future STATIC ${CORE_SOURCES})
target_include_directories(chuteperf_core_future BEFORE PUBLIC
                           "${CMAKE_CURRENT_BINARY_DIR}/future" "${PROJECT_SOURCE_DIR}/host")
target_link_libraries(chuteperf_core_future PUBLIC chuteperf PkgConfig::INIH PkgConfig::UDUNITS
                      PkgConfig::JANSSON PkgConfig::GSL Threads::Threads
                      ${CMAKE_DL_LIBS} m)
get_target_property(CORE_DEFS chuteperf_core COMPILE_DEFINITIONS)
target_compile_definitions(chuteperf_core_future PRIVATE ${CORE_DEFS})
add_executable(test_future_host unit/abi_future_host.c)
target_compile_definitions(test_future_host PRIVATE FUTURE_MINOR=${ABI_NEXT_MINOR})
target_link_libraries(test_future_host PRIVATE chuteperf_core_future)
add_test(NAME abi_future_host COMMAND test_future_host ${CHUTEPERF_PLUGIN_BUILD_DIR}
         ${ABI_PLUGIN_DIR})

# A host of the minor before today's, as a host released before today's
# plugins: plugin.h with CHUTE_ABI_MINOR lowered by one, and a libchuteperf
# copy whose version script has no node of today's minor (its functions are
# under a version of the test's own, which only this host's code binds to:
# today's host sources call some of them, and no plugin records that
# version).  It refuses today's plugins by name, before the dynamic linker
# would (tests/unit/abi_past_host.c).  Made anew when plugin.h or the script
# changes.
file(READ "${PROJECT_SOURCE_DIR}/sdk/include/chuteperf/plugin.h" ABI_PAST)
math(EXPR ABI_PAST_MINOR "${CHUTEPERF_ABI_MINOR} - 1")
string(REPLACE "#define CHUTE_ABI_MINOR ${CHUTEPERF_ABI_MINOR}\n"
       "#define CHUTE_ABI_MINOR ${ABI_PAST_MINOR}\n" ABI_PAST_HEADER "${ABI_PAST}")
if(ABI_PAST_HEADER STREQUAL ABI_PAST)
  message(FATAL_ERROR "tests/CMakeLists.txt: the past header could not be made from plugin.h")
endif()
# Today's host sources use today's declarations: in this host's copies of
# the headers what CHUTE_TARGET_MINOR would hide as newer than its minor
# stays declared.
string(REPLACE "CHUTE_TARGET_MINOR >= ${CHUTEPERF_ABI_MINOR}" "1"
       ABI_PAST_HEADER "${ABI_PAST_HEADER}")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/past/chuteperf/plugin.h" "${ABI_PAST_HEADER}")
file(GLOB SDK_HEADERS "${PROJECT_SOURCE_DIR}/sdk/include/chuteperf/*.h")
foreach(h ${SDK_HEADERS})
  get_filename_component(hn "${h}" NAME)
  if(NOT hn STREQUAL "plugin.h")
    file(READ "${h}" HTEXT)
    string(REPLACE "CHUTE_TARGET_MINOR >= ${CHUTEPERF_ABI_MINOR}" "1" HTEXT "${HTEXT}")
    file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/past/chuteperf/${hn}" "${HTEXT}")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${h}")
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             "${PROJECT_SOURCE_DIR}/sdk/libchuteperf.map")
file(READ "${PROJECT_SOURCE_DIR}/sdk/libchuteperf.map" ABI_MAP)
string(REPLACE "CHUTEPERF_1.${CHUTEPERF_ABI_MINOR} {" "CHUTEPERF_PAST_HOST_ONLY {"
       ABI_PAST_MAP "${ABI_MAP}")
if(ABI_PAST_MAP STREQUAL ABI_MAP)
  message(FATAL_ERROR "tests/CMakeLists.txt: no node CHUTEPERF_1.${CHUTEPERF_ABI_MINOR} in "
                      "sdk/libchuteperf.map")
endif()
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/past/libchuteperf.map" "${ABI_PAST_MAP}")
add_library(chuteperf_past SHARED ${LIB_SOURCES})
target_include_directories(chuteperf_past BEFORE PUBLIC "${CMAKE_CURRENT_BINARY_DIR}/past")
target_include_directories(chuteperf_past PUBLIC "${PROJECT_SOURCE_DIR}/sdk/include")
target_link_libraries(chuteperf_past PRIVATE PkgConfig::GSL m)
target_link_options(chuteperf_past PRIVATE
  "-Wl,--version-script=${CMAKE_CURRENT_BINARY_DIR}/past/libchuteperf.map")
set_target_properties(chuteperf_past PROPERTIES OUTPUT_NAME chuteperf
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                      LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/past/lib"
                      LINK_DEPENDS "${CMAKE_CURRENT_BINARY_DIR}/past/libchuteperf.map")
get_target_property(PAST_SOURCES chuteperf_core SOURCES)
list(TRANSFORM PAST_SOURCES PREPEND "${PROJECT_SOURCE_DIR}/host/")
add_library(chuteperf_core_past STATIC ${PAST_SOURCES})
target_include_directories(chuteperf_core_past BEFORE PUBLIC
                           "${CMAKE_CURRENT_BINARY_DIR}/past" "${PROJECT_SOURCE_DIR}/host")
target_link_libraries(chuteperf_core_past PUBLIC chuteperf_past PkgConfig::INIH
                      PkgConfig::UDUNITS PkgConfig::JANSSON PkgConfig::GSL Threads::Threads
                      ${CMAKE_DL_LIBS} m)
target_compile_definitions(chuteperf_core_past PRIVATE ${CORE_DEFS})
# A plugin of today's SDK that declares the minor before and calls a
# function of today's (tests/plugins/target_minor.c).
add_library(target_minor MODULE plugins/target_minor.c)
target_link_libraries(target_minor PRIVATE chuteperf)
set_target_properties(target_minor PROPERTIES PREFIX "" C_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/target-minor")
# The reading of a plugin's file before it is loaded, from intact, truncated
# and corrupt files (tests/unit/abi_elf.c).
add_executable(test_abi_elf unit/abi_elf.c ${PROJECT_SOURCE_DIR}/host/plugins/abi.c)
target_include_directories(test_abi_elf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/host)
target_link_libraries(test_abi_elf PRIVATE chuteperf)
add_dependencies(test_abi_elf staged_reefing abi_1_0)
add_test(NAME abi_elf COMMAND test_abi_elf ${CHUTEPERF_PLUGIN_BUILD_DIR}/staged_reefing.so
         ${ABI_PLUGIN_DIR}/abi_1_0.so)
# ... which today's host loads.
add_test(NAME abi_minor_behind_loads COMMAND sh -c
  "CHUTEPERF_PLUGIN_PATH=\"$2\" \"$1\" describe target_minor >/dev/null && echo 'abi_minor_behind_loads: 1 passed, 0 failed'"
  sh $<TARGET_FILE:chuteperf_exe> ${CMAKE_CURRENT_BINARY_DIR}/target-minor)
add_executable(test_past_host unit/abi_past_host.c)
target_compile_definitions(test_past_host PRIVATE PAST_MINOR=${ABI_PAST_MINOR})
target_link_libraries(test_past_host PRIVATE chuteperf_core_past)
add_dependencies(test_past_host target_minor static_line pilot_chute free_fall extraction reefed
                 staged_reefing abi_reef_probe abi_1_0
                 abi_load_cell abi_canopy_report abi_load_share abi_sim_probe abi_own_speed)
add_test(NAME abi_past_host COMMAND test_past_host ${CHUTEPERF_PLUGIN_BUILD_DIR}
         ${ABI_PLUGIN_DIR} $<TARGET_FILE:target_minor>)

# A stage that lies in its contract or misuses the host's services, one way
# per mode: each must fail the system or the case, saying what it did.
set(LIAR_DIR "${CMAKE_CURRENT_BINARY_DIR}/liars")
foreach(name liar liar_twin liar_nc)
  add_library(liar_${name} MODULE plugins/liar.c)
  target_link_libraries(liar_${name} PRIVATE chuteperf)
  set_target_properties(liar_${name} PROPERTIES PREFIX "" OUTPUT_NAME ${name}
                        LIBRARY_OUTPUT_DIRECTORY "${LIAR_DIR}" C_VISIBILITY_PRESET hidden)
endforeach()
target_compile_definitions(liar_liar_twin PRIVATE TWIN)
target_compile_definitions(liar_liar_nc PRIVATE NO_CONTRACT)
# docs/simulation.md is generated (scripts/simulation_doc.sh): stale, it fails.
add_test(NAME simulation_doc COMMAND sh -c
  "sh \"$2/scripts/simulation_doc.sh\" \"$1\" \"$2\" simulation.md && diff -u \"$2/docs/simulation.md\" simulation.md && echo 'simulation_doc: 1 passed, 0 failed'"
  sh $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR})

# docs/opening-loads.md is generated (scripts/opening_loads.sh): stale, it fails.
add_test(NAME opening_loads_doc COMMAND sh -c
  "sh \"$2/scripts/opening_loads.sh\" \"$1\" \"$2\" opening-loads.md && diff -u \"$2/docs/opening-loads.md\" opening-loads.md && echo 'opening_loads_doc: 1 passed, 0 failed'"
  sh $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR})
add_test(NAME staged_reefing COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/staged_reefing.sh
         $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR})
add_test(NAME overrides COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/overrides.sh
         $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR})
# Winds and soundings end to end: the landing columns by hand, every
# malformed [wind], sounding and heading refused (tests/e2e/wind.sh).
add_test(NAME wind COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/wind.sh
         $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR})
set_tests_properties(wind PROPERTIES ENVIRONMENT "${CHUTE_TEST_ENV}")
# A new user's frictions of issue 24: each a message, a warning or an option
# that says what a user would otherwise guess.
add_test(NAME frictions COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/frictions.sh
         $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR})
# The quirks of issue 23 (item 14): each a refusal or a clear message.
add_test(NAME quirks COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/quirks.sh
         $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR})
add_executable(restate e2e/restate.c)
add_test(NAME montecarlo COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/montecarlo.sh
         $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR} $<TARGET_FILE:restate>)
add_test(NAME simulate COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/simulate.sh
         $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR} ${ABI_PLUGIN_DIR} ${SIM_DEFECTS_DIR})
# The simulation's forces converged and insensitive to the lines' damping,
# the closed form's range, the models' keys (tests/e2e/simulate_fidelity.sh).
add_test(NAME simulate_fidelity COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/simulate_fidelity.sh
         $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR})
add_test(NAME cluster_doc COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/cluster_doc.sh
         $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR})
add_test(NAME opening_methods COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/opening_methods.sh
         $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR})
add_test(NAME canopy_types COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/canopy_types.sh
         $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR} ${CANOPY_MODULE_DIR}
         ${CMAKE_CURRENT_BINARY_DIR}/examples)

add_test(NAME contracts COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/contracts.sh
         $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR} ${LIAR_DIR}:${BROKEN_DIR})

add_test(NAME abi_plugins COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e/abi_plugins.sh
         $<TARGET_FILE:chuteperf_exe> ${PROJECT_SOURCE_DIR} ${ABI_PLUGIN_DIR})
# libchuteperf's symbol versions, and the plugins of the released headers
# without them (tests/abi/symbols.sh).
add_test(NAME abi_symbol_versions COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/abi/symbols.sh
         $<TARGET_FILE:chuteperf> $<TARGET_FILE:chuteperf_unversioned> ${PROJECT_SOURCE_DIR}
         ${ABI_PLUGIN_DIR} ${CHUTEPERF_PLUGIN_BUILD_DIR})
# The released header copies frozen: tests/abi/SHA256SUMS (tests/abi/frozen.sh).
add_test(NAME abi_frozen COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/abi/frozen.sh ${PROJECT_SOURCE_DIR})
add_test(NAME abi_conditions_read_only COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/abi/conditions.sh
         ${CMAKE_C_COMPILER} ${PROJECT_SOURCE_DIR}/sdk/include
         ${CMAKE_CURRENT_SOURCE_DIR}/abi/conditions.c)

# The benchmark's in-process part (scripts/bench.sh runs it; no test does).
add_executable(chuteperf_bench ${PROJECT_SOURCE_DIR}/bench/bench.c)
target_link_libraries(chuteperf_bench PRIVATE chuteperf_core)

# The simulation against the closed forms where they are exact, the energy
# of free flight and Eqn 6's rate of descent (tests/unit/simulate_verification.c), with
# the shipped plugins and the ABI 1.4 test stage sim_probe.
add_executable(test_simulate unit/simulate_verification.c)
target_link_libraries(test_simulate PRIVATE chuteperf_core)
add_dependencies(test_simulate abi_sim_probe)
# The simulation's F_o against rigid lines' (one body from line stretch, the
# same laws), every case of five shipped files within 15 %, the T-10's
# rising with the weight (tests/unit/simulate_rigid_lines.c).
# Random legal systems all end within the simulation's budget (the figures
# printed: steps, the slowest case).
add_executable(test_sim_budget unit/simulate_budget.c)
target_link_libraries(test_sim_budget PRIVATE chuteperf_core)
add_test(NAME simulate_budget COMMAND test_sim_budget "${PROJECT_BINARY_DIR}/plugins"
         ${PROJECT_SOURCE_DIR} 400)
set_tests_properties(simulate_budget PROPERTIES TIMEOUT 900)
add_executable(test_rigid_lines unit/simulate_rigid_lines.c)
target_link_libraries(test_rigid_lines PRIVATE chuteperf_core)
add_test(NAME simulate_rigid_lines COMMAND test_rigid_lines "${PROJECT_BINARY_DIR}/plugins"
         ${PROJECT_SOURCE_DIR})
add_test(NAME simulate_verification COMMAND test_simulate
         "${PROJECT_BINARY_DIR}/plugins:${ABI_PLUGIN_DIR}")
