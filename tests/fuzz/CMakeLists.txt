# ---- fuzzing the scenario loader (owner: hardening; GitHub issue 7) -----------------------
# fuzz_regressions: the fuzz target in the normal build, fed every saved finding
# (tests/fuzz/regressions/) and the seed corpus (every scenario file of the repo) as a test.
add_executable(fuzz_regressions fuzz_scenario.cpp fuzz_regression_main.cpp)
target_link_libraries(fuzz_regressions PRIVATE formsim_scenario formsim_warnings)
add_test(NAME fuzz.regressions
         COMMAND fuzz_regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions ${PROJECT_SOURCE_DIR}/scenarios
                 ${PROJECT_SOURCE_DIR}/tests/scenarios_good ${PROJECT_SOURCE_DIR}/tests/scenarios_bad)

# The command-line target (fuzz_cli.cpp, issue 16) the same way: its findings and seeds are in
# tests/fuzz/regressions_cli/ (NUL-separated: scenario text, then arguments of validate).
add_executable(fuzz_cli_regressions fuzz_cli.cpp fuzz_regression_main.cpp)
target_link_libraries(fuzz_cli_regressions PRIVATE formsim_cli formsim_warnings)
add_test(NAME fuzz.cli_regressions COMMAND fuzz_cli_regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions_cli)

# fuzz_scenario: the libFuzzer binary, only with -DFORMSIM_FUZZ=ON and clang (the instrumented
# tree of tools/ci/instrumented_build.sh, build-san: -fsanitize=fuzzer-no-link,address,undefined
# on all code, shared with tools/sanitize.sh).
option(FORMSIM_FUZZ "Build the libFuzzer targets fuzz_scenario and fuzz_cli (needs clang)" OFF)
if(FORMSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FORMSIM_FUZZ needs clang (libFuzzer); found ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_executable(fuzz_scenario fuzz_scenario.cpp)
  target_link_libraries(fuzz_scenario PRIVATE formsim_scenario formsim_warnings)
  target_link_options(fuzz_scenario PRIVATE -fsanitize=fuzzer)
  add_executable(fuzz_cli fuzz_cli.cpp)
  target_link_libraries(fuzz_cli PRIVATE formsim_cli formsim_warnings)
  target_link_options(fuzz_cli PRIVATE -fsanitize=fuzzer)
endif()
# ---- end of fuzzing -----------------------------------------------------------------------
