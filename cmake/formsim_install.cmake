# formsim as an installable CMake package.
#
# Included from the top-level CMakeLists.txt after the modules are added. The modules
# install their own targets into the export set `formsimTargets` (and their headers under
# include/formsim/<module>); this file installs that export set, a package config that finds
# what the exported targets link, and a version file. A user then writes
#
#   find_package(formsim 0.1 REQUIRED)
#   target_link_libraries(app PRIVATE formsim::sim formsim::scenario)
#
# (docs/library.md). The test that installs formsim and builds a consumer against the
# installed tree out of the source tree is registered at the end of this file.

include(CMakePackageConfigHelpers)

set(FORMSIM_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/formsim" CACHE STRING
    "Where formsimConfig.cmake is installed, relative to the install prefix")

# The imported names are formsim::<EXPORT_NAME>: core, physics, render, scenario, sim,
# whatever the targets are called in the build tree. Each module sets its own EXPORT_NAME;
# this checks that they agree with the package's names (and sets a missing one), so that a
# rename in a module cannot silently change what users link.
set(formsim_exported_targets)
foreach(pair IN ITEMS "formsim_core:core" "formsim_physics:physics" "formsim_render:render"
                      "formsim_os:os" "formsim_scenario:scenario" "formsim_sim:sim"
                      "formsim_plot:plot" "formsim_replay:replay" "formsim_view:view" "formsim_cli:cli")
  string(REPLACE ":" ";" pair "${pair}")
  list(GET pair 0 target)
  list(GET pair 1 export_name)
  if(NOT TARGET ${target})
    continue()  # module not in FORMSIM_MODULES (see below: no package then)
  endif()
  get_target_property(current ${target} EXPORT_NAME)
  if(NOT current)
    set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  elseif(NOT current STREQUAL export_name)
    message(FATAL_ERROR "formsim_install: ${target} has EXPORT_NAME '${current}', expected '${export_name}' "
                        "(the package's targets are formsim::core, ::physics, ::render, ::os, ::scenario, ::sim, ::plot, ::view, ::cli)")
  endif()
  list(APPEND formsim_exported_targets ${export_name})
endforeach()

# Only a full build (all library modules) makes a usable package: sim links render and
# physics, scenario links physics. A partial configure (e.g. FORMSIM_MODULES=core) installs
# nothing of the package so that `cmake --install` of a partial build does not produce a
# config whose targets refer to targets that were never exported.
set(formsim_package_complete TRUE)
foreach(name IN ITEMS core physics render os scenario sim plot view cli)
  if(NOT name IN_LIST formsim_exported_targets)
    set(formsim_package_complete FALSE)
  endif()
endforeach()

if(formsim_package_complete)
  install(EXPORT formsimTargets
    NAMESPACE formsim::
    FILE formsimTargets.cmake
    DESTINATION ${FORMSIM_INSTALL_CMAKEDIR})

  configure_package_config_file(
    ${CMAKE_CURRENT_LIST_DIR}/formsimConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/formsimConfig.cmake
    INSTALL_DESTINATION ${FORMSIM_INSTALL_CMAKEDIR})
  # 0.x: a minor release may change the API, so 0.1 accepts only 0.1.z.
  write_basic_package_version_file(
    ${CMAKE_CURRENT_BINARY_DIR}/formsimConfigVersion.cmake
    VERSION ${PROJECT_VERSION}
    COMPATIBILITY SameMinorVersion)
  install(FILES
    ${CMAKE_CURRENT_BINARY_DIR}/formsimConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/formsimConfigVersion.cmake
    DESTINATION ${FORMSIM_INSTALL_CMAKEDIR})
else()
  message(STATUS "formsim: FORMSIM_MODULES does not hold every library module; the CMake package is not installed")
endif()

# ---- test: install, then build and run a consumer out of tree (label "package") ----------
# tests/<module> is only added for modules in FORMSIM_MODULES, so the package test is added
# from here. enable_testing() must be in effect before add_subdirectory for the directory's
# tests to reach CTest (the top level calls it only after this file), hence the call here.
if(FORMSIM_BUILD_TESTS AND formsim_package_complete)
  enable_testing()
  add_subdirectory(tests/package)
endif()
