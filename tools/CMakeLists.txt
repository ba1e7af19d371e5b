find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

# Scenario files: YAML -> validated, immutable ScenarioSpec.
file(GLOB FORMSIM_SCENARIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenario_*.cpp)
add_library(formsim_scenario STATIC ${FORMSIM_SCENARIO_SOURCES})
add_library(formsim::scenario ALIAS formsim_scenario)
target_include_directories(formsim_scenario PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/formsim>)
target_link_libraries(formsim_scenario PUBLIC formsim_core formsim_physics PRIVATE yaml-cpp formsim_warnings)

# The run: simulation step, metrics, outputs, frames.
add_library(formsim_runner STATIC
  simulation.cpp run_metrics.cpp csv_writer.cpp atomic_file.cpp frame_recorder.cpp run_spec_json.cpp run_command.cpp reproduce_command.cpp)
add_library(formsim::runner ALIAS formsim_runner)
target_include_directories(formsim_runner PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/formsim>)
target_link_libraries(formsim_runner PUBLIC formsim_core formsim_physics formsim_render nlohmann_json::nlohmann_json
  PRIVATE Threads::Threads formsim_warnings)

add_executable(formsim main.cpp)
target_link_libraries(formsim PRIVATE formsim_runner formsim_scenario CLI11::CLI11 formsim_warnings)
# `formsim reproduce` finds the thesis scenarios of this source tree unless --scenarios says otherwise.
target_compile_definitions(formsim PRIVATE FORMSIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")

# `formsim plot`: gnuplot plots of a finished run folder (tools/plot_command.hpp).
add_library(formsim_plot STATIC
  plot_csv_reader.cpp plot_run_reader.cpp plot_options.cpp plot_scripts.cpp plot_gnuplot.cpp plot_command.cpp)
add_library(formsim::plot ALIAS formsim_plot)
target_include_directories(formsim_plot PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/formsim>)
target_link_libraries(formsim_plot PUBLIC formsim_core nlohmann_json::nlohmann_json PRIVATE $<BUILD_INTERFACE:formsim_warnings>)
if(FORMSIM_BUILD_TESTS)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/plot ${CMAKE_BINARY_DIR}/tests/plot)
endif()
