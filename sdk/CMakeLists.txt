# libchuteperf: the report's equations, the atmosphere and the numerics,
# shared by the host and every plugin.
add_library(chuteperf SHARED src/atmosphere.c src/equations.c src/numerics.c src/opening.c
                             src/stage.c)
target_include_directories(chuteperf PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(chuteperf PRIVATE PkgConfig::GSL m)
set_target_properties(chuteperf PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR} C_VISIBILITY_PRESET default)
if(NOT CHUTEPERF_SANITIZE)
  target_link_options(chuteperf PRIVATE -Wl,-z,defs)
endif()
# Symbol versions by the minor that brought each symbol (libchuteperf.map).
target_link_options(chuteperf PRIVATE
  "-Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/libchuteperf.map")
set_property(TARGET chuteperf APPEND PROPERTY LINK_DEPENDS
             "${CMAKE_CURRENT_SOURCE_DIR}/libchuteperf.map")

# chute_add_plugin(<id> sources...): one MODULE per deployment method, named
# <id>.so in build/plugins, exporting only chute_plugin_entry_v1.
function(chute_add_plugin id)
  add_library(${id} MODULE ${ARGN})
  target_link_libraries(${id} PRIVATE chuteperf m)
  set_target_properties(${id} PROPERTIES
    PREFIX "" OUTPUT_NAME ${id}
    LIBRARY_OUTPUT_DIRECTORY "${CHUTEPERF_PLUGIN_BUILD_DIR}"
    C_VISIBILITY_PRESET hidden
    INSTALL_RPATH "$ORIGIN/../..")
  target_link_options(${id} PRIVATE
    "-Wl,--version-script=${PROJECT_SOURCE_DIR}/sdk/plugin.map")
  if(NOT CHUTEPERF_SANITIZE)
    target_link_options(${id} PRIVATE -Wl,-z,defs)
  endif()
  install(TARGETS ${id} LIBRARY DESTINATION ${CHUTEPERF_PLUGIN_RELDIR})
endfunction()

# The .pc file locates the prefix relative to itself, so an SDK installed
# with `cmake --install --prefix DIR` works from DIR.
file(RELATIVE_PATH CHUTEPERF_PC_TO_PREFIX "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
string(REGEX REPLACE "/$" "" CHUTEPERF_PC_TO_PREFIX "${CHUTEPERF_PC_TO_PREFIX}")
configure_file(chuteperf-sdk.pc.in chuteperf-sdk.pc @ONLY)

install(TARGETS chuteperf EXPORT chuteperfTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# The CMake package: find_package(chuteperf) gives chuteperf::chuteperf and
# chute_add_plugin(<id> sources...), as the pkg-config file gives the flags.
include(CMakePackageConfigHelpers)
set(CHUTEPERF_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/chuteperf")
install(EXPORT chuteperfTargets NAMESPACE chuteperf:: DESTINATION ${CHUTEPERF_CMAKE_DIR})
configure_package_config_file(chuteperfConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/chuteperfConfig.cmake"
  INSTALL_DESTINATION ${CHUTEPERF_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_DATADIR CHUTEPERF_PLUGIN_RELDIR)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/chuteperfConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/chuteperfConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/chuteperfConfigVersion.cmake"
        DESTINATION ${CHUTEPERF_CMAKE_DIR})
install(DIRECTORY include/chuteperf DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/chuteperf-sdk.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
install(FILES plugin.map DESTINATION ${CMAKE_INSTALL_DATADIR}/chuteperf)
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)
