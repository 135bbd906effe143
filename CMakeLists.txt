cmake_minimum_required(VERSION 3.20)
# One version number: the plugin ABI's major and minor (sdk/include/
# chuteperf/plugin.h) are the program's, and its patch counts the releases
# of that minor; the project, libchuteperf (soname: the major) and the .pc
# take theirs from it.
set(CHUTEPERF_PATCH 0)
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/sdk/include/chuteperf/plugin.h" abi_lines
     REGEX "^#define CHUTE_ABI_(MAJOR|MINOR) [0-9]+$")
string(REGEX REPLACE ".*CHUTE_ABI_MAJOR ([0-9]+).*" "\\1" CHUTEPERF_ABI_MAJOR "${abi_lines}")
string(REGEX REPLACE ".*CHUTE_ABI_MINOR ([0-9]+).*" "\\1" CHUTEPERF_ABI_MINOR "${abi_lines}")
project(chuteperf VERSION ${CHUTEPERF_ABI_MAJOR}.${CHUTEPERF_ABI_MINOR}.${CHUTEPERF_PATCH}
        LANGUAGES C
        DESCRIPTION "Parachute performance by the method of Haak, AFFDL-TR-66-103")

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)

option(CHUTEPERF_WERROR "Treat warnings as errors" ON)
option(CHUTEPERF_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CHUTEPERF_FUZZ "Build the libFuzzer targets (clang; implies CHUTEPERF_SANITIZE)" OFF)
if(CHUTEPERF_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CHUTEPERF_FUZZ needs clang: -DCMAKE_C_COMPILER=clang")
  endif()
  set(CHUTEPERF_SANITIZE ON)
  # Coverage for libFuzzer everywhere; the fuzzer's main only in the targets.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
pkg_check_modules(INIH REQUIRED IMPORTED_TARGET inih)
pkg_check_modules(UDUNITS REQUIRED IMPORTED_TARGET udunits)
# The JSON output (host/output/report.c), streamed case by case.
pkg_check_modules(JANSSON REQUIRED IMPORTED_TARGET jansson)

# Monte Carlo: Random123's counter-based generators (header-only; Debian
# package librandom123-dev) and threads.
include(CheckIncludeFile)
check_include_file(Random123/philox.h HAVE_RANDOM123)
if(NOT HAVE_RANDOM123)
  message(FATAL_ERROR "Random123/philox.h not found: apt-get install librandom123-dev")
endif()
set(THREADS_PREFER_PTHREAD_FLAG ON)
find_package(Threads REQUIRED)

# Warnings for everything the project builds.
add_compile_options(-Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes
                    -Wformat=2 -Wno-format-nonliteral)
if(CHUTEPERF_WERROR)
  add_compile_options(-Werror)
endif()
add_compile_definitions(_POSIX_C_SOURCE=200809L _XOPEN_SOURCE=700)
if(CHUTEPERF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where plugins are installed, absolute and relative to the prefix (the
# program finds them relative to itself, so an installed tree can be moved).
set(CHUTEPERF_PLUGIN_RELDIR "${CMAKE_INSTALL_LIBDIR}/chuteperf/plugins")
set(CHUTEPERF_PLUGIN_DIR "${CMAKE_INSTALL_FULL_LIBDIR}/chuteperf/plugins")

# Build tree layout: build/chuteperf and build/plugins/<id>.so, so the program
# finds its plugins in the build tree with no environment variable.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CHUTEPERF_PLUGIN_BUILD_DIR "${CMAKE_BINARY_DIR}/plugins")

# Installed binaries find libchuteperf relative to themselves.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

add_subdirectory(sdk)
add_subdirectory(host)
add_subdirectory(plugins)

install(FILES README.md LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
# The reference the README links to, beside it.
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs
        FILES_MATCHING PATTERN "*.md" PATTERN "*.png" PATTERN "*.svg")
# The man page, also beside the program in the build tree (man ./build/chuteperf.1).
# Its version is the project's (@PROJECT_VERSION@ in docs/chuteperf.1.in).
configure_file(docs/chuteperf.1.in ${CMAKE_BINARY_DIR}/chuteperf.1 @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/chuteperf.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(DIRECTORY conf/ DESTINATION ${CMAKE_INSTALL_DATADIR}/chuteperf/conf)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
