# ---- `formsim plot` tests (owner: plots) --------------------------------------------------
# Added from tools/CMakeLists.txt (tests/plot is not a module). The tests run the real
# gnuplot found on PATH, as `formsim plot` does, and read the PNGs back with the renderer's
# PNG reader.
# This folder is added while tools/ is configured, before the top level finds GTest, includes
# GoogleTest and calls enable_testing() (it does so after the modules): find and include
# them here (repeating that later is harmless).
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(test_plot
  test_plot_decimator.cpp
  test_plot_reader.cpp
  test_plot_scripts.cpp
  test_plot_command.cpp)
target_link_libraries(test_plot PRIVATE formsim_plot formsim_render GTest::gtest_main formsim_warnings)
gtest_discover_tests(test_plot DISCOVERY_TIMEOUT 30)

# ctest reaches a folder's tests only through CTestTestfile.cmake files of every folder above
# it, and tools/ has none (testing is enabled at the top level only after tools/ was added).
# So the discovered tests are moved to the top-level folder's list (absolute paths: they run
# the same from there), and taken off this folder's, so that they are never listed twice.
get_property(formsim_plot_test_files DIRECTORY PROPERTY TEST_INCLUDE_FILES)
set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY TEST_INCLUDE_FILES ${formsim_plot_test_files})
set_property(DIRECTORY PROPERTY TEST_INCLUDE_FILES "")
