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
