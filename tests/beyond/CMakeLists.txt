# ---- beyond the thesis (owner: beyond; GitHub issue 8) -------------------------------------
# Dynamic neighbourhood (collisions off > 0, on = 0, both controllers, several seeds), leader
# pacing on the passage, the planned leader path, and formsim sweep (runs, --emit-jobs,
# --collect, bad --vary).
add_executable(test_beyond test_beyond.cpp)
target_link_libraries(test_beyond PRIVATE formsim_sim formsim_scenario
                                          GTest::gtest_main formsim_warnings)
target_compile_definitions(test_beyond PRIVATE FORMSIM_BIN="$<TARGET_FILE:formsim>"
                                               FORMSIM_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios/beyond"
                                               FORMSIM_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/out")
add_dependencies(test_beyond formsim)
gtest_discover_tests(test_beyond)
# ---- end of beyond the thesis --------------------------------------------------------------
