# `formsim render` (replay/): frames of a recorded run folder against the live frames, the
# interpolation, the notes and the exit codes. Added from tests/tools/CMakeLists.txt (replay
# is a room of tools/, not a module).
add_executable(test_render_run test_render_run.cpp)
target_link_libraries(test_render_run PRIVATE formsim_replay formsim_sim formsim_scenario nlohmann_json::nlohmann_json GTest::gtest_main formsim_warnings)
target_compile_definitions(test_render_run PRIVATE FORMSIM_BIN="$<TARGET_FILE:formsim>")
# The frames come through the GL module of the build tree (render/gl_module.hpp); the
# command-line cases run the program.
add_dependencies(test_render_run formsim_gl_osmesa formsim)
gtest_discover_tests(test_render_run DISCOVERY_TIMEOUT 30
  PROPERTIES ENVIRONMENT "FORMSIM_GL_MODULE_DIR=${CMAKE_BINARY_DIR}/lib/formsim" LABELS render)
