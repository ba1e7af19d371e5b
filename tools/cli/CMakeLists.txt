# cli/: the formsim command. app.cpp builds the application from one file per subcommand
# (run, validate, plot, reproduce, sweep, bench); main.cpp only calls runCli.
add_library(formsim_cli STATIC
  app.cpp scenario_args.cpp run.cpp validate.cpp plot.cpp reproduce.cpp sweep.cpp sweep_plan.cpp
  bench.cpp bench_workload.cpp controllers.cpp)
add_library(formsim::cli ALIAS formsim_cli)
target_include_directories(formsim_cli PUBLIC ${FORMSIM_TOOLS_INCLUDES})
target_link_libraries(formsim_cli PUBLIC formsim_sim formsim_scenario formsim_plot CLI11::CLI11
  PRIVATE Threads::Threads $<BUILD_INTERFACE:formsim_warnings>)
# `formsim reproduce` finds the thesis scenarios of this source tree unless --scenarios says otherwise.
set_source_files_properties(reproduce.cpp PROPERTIES COMPILE_DEFINITIONS FORMSIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")

add_executable(formsim main.cpp)
target_link_libraries(formsim PRIVATE formsim_cli formsim_warnings)
# The program stays at build/tools/formsim, where the README and tools/quickstart.sh look.
set_target_properties(formsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
