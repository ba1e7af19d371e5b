# tools/: the rooms that wire core, physics and render into the formsim program. Each room is
# one library target named after its folder, with its headers included as "<room>/<file>.hpp"
# (the include root is tools/; installed under include/formsim/<room>/). Dependencies go one
# way, as the README's layout table shows:
#
#   os/        spawning programs, files in an output folder, signals   POSIX and std only
#   scenario/  YAML scenario files -> validated, immutable ScenarioSpec    core, physics
#   sim/       Simulation (the step loop), metrics, outputs, frames        core, physics, render, os, scenario/spec.hpp
#   plot/      gnuplot plots of a finished run folder                      core, os
#   replay/    frames of a recorded run folder (`formsim render`)          core, physics, render, os, scenario/spec.hpp, sim, plot
#   view/      the replay page (view.html) of a finished run folder        core, os, plot
#   cli/       the formsim command: main and one file per subcommand       all of the above
#   python/    the `formsim` Python module (pybind11; FORMSIM_PYTHON)       scenario, sim, plot, os; nobody includes it
#
# tests/tools/test_layering checks the include directions.
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

# Include roots of every room: the project root (core/, physics/, render/) and tools/.
set(FORMSIM_TOOLS_INCLUDES $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:include/formsim>)

add_subdirectory(os)
add_subdirectory(scenario)
add_subdirectory(sim)
add_subdirectory(plot)
add_subdirectory(replay)
add_subdirectory(view)
add_subdirectory(cli)
# The Python module (docs/python.md): needs pybind11-dev, python3-dev and python3-numpy.
option(FORMSIM_PYTHON "Build the formsim Python module (tools/python)" ON)
if(FORMSIM_PYTHON)
  add_subdirectory(python)
endif()

# ---- install (owner: package, cmake/formsim_install.cmake) --------------------------------
# Imported as formsim::os, formsim::scenario, formsim::sim, formsim::plot and formsim::cli. (formsim_warnings is wrapped
# in BUILD_INTERFACE, as in core/physics/render: a static library's private link libraries are
# exported as link-only dependencies, and the warnings target is not part of the package.)
set_target_properties(formsim_os PROPERTIES EXPORT_NAME os)
set_target_properties(formsim_scenario PROPERTIES EXPORT_NAME scenario)
set_target_properties(formsim_sim PROPERTIES EXPORT_NAME sim)
set_target_properties(formsim_plot PROPERTIES EXPORT_NAME plot)
set_target_properties(formsim_replay PROPERTIES EXPORT_NAME replay)
set_target_properties(formsim_view PROPERTIES EXPORT_NAME view)
set_target_properties(formsim_cli PROPERTIES EXPORT_NAME cli)
install(TARGETS formsim_os formsim_scenario formsim_sim formsim_plot formsim_replay formsim_view formsim_cli EXPORT formsimTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION include/formsim)
install(TARGETS formsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
# The public headers. yaml.hpp, sections.hpp and overrides.hpp are the loader's internals
# (they include yaml-cpp) and stay private; of cli/ only app.hpp (runCli) is public.
file(GLOB formsim_os_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/os/*.hpp)
install(FILES ${formsim_os_headers} DESTINATION include/formsim/os)
file(GLOB formsim_scenario_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenario/*.hpp)
list(FILTER formsim_scenario_headers EXCLUDE REGEX "/(yaml|sections|overrides)\\.hpp$")
install(FILES ${formsim_scenario_headers} DESTINATION include/formsim/scenario)
file(GLOB formsim_sim_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.hpp)
install(FILES ${formsim_sim_headers} DESTINATION include/formsim/sim)
file(GLOB formsim_plot_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plot/*.hpp)
install(FILES ${formsim_plot_headers} DESTINATION include/formsim/plot)
file(GLOB formsim_replay_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/replay/*.hpp)
install(FILES ${formsim_replay_headers} DESTINATION include/formsim/replay)
file(GLOB formsim_view_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/view/*.hpp)
install(FILES ${formsim_view_headers} DESTINATION include/formsim/view)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/cli/app.hpp DESTINATION include/formsim/cli)
# ---- end of install ----------------------------------------------------------------------

if(FORMSIM_BUILD_TESTS)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/plot ${CMAKE_BINARY_DIR}/tests/plot)
endif()
