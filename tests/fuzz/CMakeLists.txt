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

# The run-folder target (fuzz_run_folder.cpp, issue 26: the readers of plot, render, view, rerun
# and sweep --collect) the same way: its findings and seeds are in tests/fuzz/regressions_folder/
# ('\0'-separated files of a run folder, in the order fuzz_run_folder.cpp lists).
add_executable(fuzz_run_folder_regressions fuzz_run_folder.cpp fuzz_regression_main.cpp)
target_link_libraries(fuzz_run_folder_regressions PRIVATE formsim_cli formsim_warnings)
add_test(NAME fuzz.run_folder_regressions
         COMMAND fuzz_run_folder_regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions_folder)

# fuzz_scenario, fuzz_cli, fuzz_run_folder: the libFuzzer binaries, only with -DFORMSIM_FUZZ=ON and clang (the instrumented
# tree of tools/ci/instrumented_build.sh, build-san: -fsanitize=fuzzer-no-link,address,undefined
# on all code, shared with tools/sanitize.sh).
option(FORMSIM_FUZZ "Build the libFuzzer targets fuzz_scenario, fuzz_cli and fuzz_run_folder (needs clang)" OFF)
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
  add_executable(fuzz_run_folder fuzz_run_folder.cpp)
  target_link_libraries(fuzz_run_folder PRIVATE formsim_cli formsim_warnings)
  target_link_options(fuzz_run_folder PRIVATE -fsanitize=fuzzer)
endif()
# ---- end of fuzzing -----------------------------------------------------------------------
