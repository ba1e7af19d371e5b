# ---- `formsim plot` tests (owner: plots) --------------------------------------------------
# Added from tools/CMakeLists.txt (tests/plot is not a module). The tests run the real
# gnuplot found on PATH, as `formsim plot` does, and read the PNGs back with the renderer's
# PNG reader.
# This folder is added from tools/, before the top level finds GTest and includes GoogleTest
# (which it does after the modules): do both here (repeating them later is harmless).
enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(test_plot
  test_plot_decimator.cpp
  test_plot_reader.cpp
  test_plot_scripts.cpp
  test_plot_command.cpp)
target_link_libraries(test_plot PRIVATE formsim_plot formsim_render GTest::gtest_main formsim_warnings)
gtest_discover_tests(test_plot DISCOVERY_TIMEOUT 30)
