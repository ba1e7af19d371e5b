# replay/: a recorded run folder as a source of frames (`formsim render`): the FrameRecorder of
# sim/ fed from trajectory.csv, leader.csv, sensed.csv, rays.csv, scenario.json and
# metrics.json instead of a live Simulation. Reads the folder with plot/'s CSV and JSON readers.
add_library(formsim_replay STATIC recorded_run.cpp render_run.cpp)
add_library(formsim::replay ALIAS formsim_replay)
target_include_directories(formsim_replay PUBLIC ${FORMSIM_TOOLS_INCLUDES})
target_link_libraries(formsim_replay PUBLIC formsim_sim formsim_plot formsim_core formsim_os
  PRIVATE nlohmann_json::nlohmann_json $<BUILD_INTERFACE:formsim_warnings>)
