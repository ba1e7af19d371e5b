# ---- runs that go wrong (owner: hardening; GitHub issue 7) --------------------------------
find_package(Threads REQUIRED)
add_executable(test_hardening test_hardening.cpp)
target_link_libraries(test_hardening PRIVATE formsim_sim formsim_scenario GTest::gtest_main Threads::Threads
                                             formsim_warnings)
gtest_discover_tests(test_hardening)
# ---- end of runs that go wrong ------------------------------------------------------------
# ---- issue 26: the escape road map at scale (counts and answers, never times) --------------
add_executable(test_escape_scale test_escape_scale.cpp)
target_link_libraries(test_escape_scale PRIVATE formsim_core GTest::gtest_main formsim_warnings)
gtest_discover_tests(test_escape_scale PROPERTIES LABELS "hardening;escape")
# ---- issue 26: a run folder's values that parse but cannot be worked through; deep YAML ------
add_executable(test_bounded_folders test_bounded_folders.cpp)
target_link_libraries(test_bounded_folders PRIVATE formsim_os nlohmann_json::nlohmann_json GTest::gtest_main formsim_warnings)
target_compile_definitions(test_bounded_folders PRIVATE FORMSIM_BIN="$<TARGET_FILE:formsim>"
                                                        FORMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(test_bounded_folders PRIVATE ${PROJECT_SOURCE_DIR}/tools)
add_dependencies(test_bounded_folders formsim)
gtest_discover_tests(test_bounded_folders PROPERTIES LABELS hardening TIMEOUT 300)
