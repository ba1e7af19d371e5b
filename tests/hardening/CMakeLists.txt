# ---- runs that go wrong (owner: hardening; GitHub issue 7) --------------------------------
find_package(Threads REQUIRED)
add_executable(test_hardening test_hardening.cpp)
target_link_libraries(test_hardening PRIVATE formsim_sim formsim_scenario GTest::gtest_main Threads::Threads
                                             formsim_warnings)
gtest_discover_tests(test_hardening)
# ---- end of runs that go wrong ------------------------------------------------------------
