# Thread-count determinism of the run (owner: performance, issue 6). Timing is `formsim
# bench`'s job and is never asserted here.
add_executable(test_thread_determinism test_thread_determinism.cpp)
target_link_libraries(test_thread_determinism PRIVATE formsim_cli GTest::gtest_main formsim_warnings)
target_compile_definitions(test_thread_determinism PRIVATE FORMSIM_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests")
gtest_discover_tests(test_thread_determinism)

add_executable(test_perf_fast_paths test_fast_paths.cpp)
target_link_libraries(test_perf_fast_paths PRIVATE formsim_cli GTest::gtest_main formsim_warnings)
gtest_discover_tests(test_perf_fast_paths)
