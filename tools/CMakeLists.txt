find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

# Scenario files: YAML -> validated, immutable ScenarioSpec.
file(GLOB FORMSIM_SCENARIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenario_*.cpp)
add_library(formsim_scenario STATIC ${FORMSIM_SCENARIO_SOURCES})
add_library(formsim::scenario ALIAS formsim_scenario)
target_include_directories(formsim_scenario PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/formsim>)
target_link_libraries(formsim_scenario PUBLIC formsim_core formsim_physics PRIVATE yaml-cpp $<BUILD_INTERFACE:formsim_warnings>)

# The run: simulation step, metrics, outputs, frames.
add_library(formsim_runner STATIC
  simulation.cpp worker_pool.cpp cell_grid.cpp run_metrics.cpp csv_writer.cpp trajectory_csv.cpp atomic_file.cpp frame_recorder.cpp run_spec_json.cpp run_command.cpp reproduce_command.cpp sweep_plan.cpp sweep_command.cpp bench_workload.cpp bench_command.cpp)
add_library(formsim::runner ALIAS formsim_runner)
target_include_directories(formsim_runner PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/formsim>)
target_link_libraries(formsim_runner PUBLIC formsim_core formsim_physics formsim_render nlohmann_json::nlohmann_json
  PRIVATE Threads::Threads $<BUILD_INTERFACE:formsim_warnings>)

add_executable(formsim main.cpp)
target_link_libraries(formsim PRIVATE formsim_runner formsim_scenario formsim_plot CLI11::CLI11 formsim_warnings)
# `formsim reproduce` finds the thesis scenarios of this source tree unless --scenarios says otherwise.
target_compile_definitions(formsim PRIVATE FORMSIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")

# ---- install (owner: package, cmake/formsim_install.cmake) --------------------------------
# Imported as formsim::scenario and formsim::runner. (formsim_warnings above is wrapped in
# BUILD_INTERFACE, as in core/physics/render: a static library's private link libraries are
# exported as link-only dependencies, and the warnings target is not part of the package.)
set_target_properties(formsim_scenario PROPERTIES EXPORT_NAME scenario)
set_target_properties(formsim_runner PROPERTIES EXPORT_NAME runner)
install(TARGETS formsim_scenario formsim_runner EXPORT formsimTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION include/formsim)
install(TARGETS formsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The public headers of the two libraries. scenario_yaml.hpp, scenario_sections.hpp and
# scenario_overrides.hpp are the loader's internals (they include yaml-cpp) and stay private.
# Every header of tools/ but the loader's YAML internals and the plot library's (not installed).
file(GLOB formsim_tools_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
list(FILTER formsim_tools_headers EXCLUDE REGEX "/(scenario_yaml|scenario_sections|scenario_overrides|plot_[a-z_]+)\\.hpp$")
install(FILES ${formsim_tools_headers} DESTINATION include/formsim/tools)
# ---- end of install ----------------------------------------------------------------------

# `formsim plot`: gnuplot plots of a finished run folder (tools/plot_command.hpp).
add_library(formsim_plot STATIC
  plot_csv_reader.cpp plot_run_reader.cpp plot_options.cpp plot_scripts.cpp plot_gnuplot.cpp plot_command.cpp)
add_library(formsim::plot ALIAS formsim_plot)
target_include_directories(formsim_plot PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/formsim>)
target_link_libraries(formsim_plot PUBLIC formsim_core nlohmann_json::nlohmann_json PRIVATE $<BUILD_INTERFACE:formsim_warnings>)
if(FORMSIM_BUILD_TESTS)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/plot ${CMAKE_BINARY_DIR}/tests/plot)
endif()
