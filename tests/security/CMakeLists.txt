# ---- a scenario or run folder from a stranger (owner: os boundary; issue 16, docs/security.md)
# The formsim binary is run as a user would run it, with hostile names, planted links, two runs
# at once, closed and broken standard streams and signals; gnuplot and ffmpeg are the real
# ones when installed (tools/debian-packages.txt: gnuplot-nox, ffmpeg), else those tests skip.
add_executable(test_security test_security.cpp test_quoting.cpp test_os.cpp test_signals_readers.cpp test_disk_full.cpp)
target_link_libraries(test_security PRIVATE formsim_plot formsim_os GTest::gtest_main formsim_warnings)
target_compile_definitions(test_security PRIVATE FORMSIM_BIN="$<TARGET_FILE:formsim>" FORMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_security formsim)
gtest_discover_tests(test_security DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)
