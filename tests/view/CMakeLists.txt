# ---- `formsim view` tests (owner: view, issue 15) ---------------------------------------------
# test_view: the packing, the page's text and the command (C++). view.browser: the page in a
# real browser (headless Chromium through Selenium, tests/view/view_browser.py) on a run of the
# passage scenario written by `formsim run --view`, and on a copy with sensed.csv and rays.csv.
add_executable(test_view test_view.cpp)
target_link_libraries(test_view PRIVATE formsim_view nlohmann_json::nlohmann_json GTest::gtest_main formsim_warnings)
target_compile_definitions(test_view PRIVATE FORMSIM_BIN="$<TARGET_FILE:formsim>" FORMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_view formsim)
gtest_discover_tests(test_view)

set(formsim_view_run ${CMAKE_CURRENT_BINARY_DIR}/browser_run)
add_test(NAME view.browser_run
         COMMAND formsim run ${PROJECT_SOURCE_DIR}/scenarios/fig5_6_passage.yaml --quiet --force --view
                 --out ${formsim_view_run})
set_tests_properties(view.browser_run PROPERTIES FIXTURES_SETUP formsim_view_run LABELS browser)
# The browser is Debian's chromium (a separate, uninstrumented process: the ASan build runs
# the same test), driven by Debian's python3 (not the first python3 on PATH).
add_test(NAME view.browser
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/view_browser.py ${formsim_view_run}
                 --screenshot ${CMAKE_CURRENT_BINARY_DIR}/view_browser.png)
set_tests_properties(view.browser PROPERTIES FIXTURES_REQUIRED formsim_view_run LABELS browser TIMEOUT 90)
# The sensed-points and rays layers, on a copy of that run with sensed.csv and rays.csv added.
add_test(NAME view.browser_layers
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/view_browser.py ${formsim_view_run} --layers $<TARGET_FILE:formsim>)
set_tests_properties(view.browser_layers PROPERTIES FIXTURES_REQUIRED formsim_view_run LABELS browser TIMEOUT 90)
# A run whose places the escape layer gives anew (places.csv): the panel names the place each
# robot holds and its distance to that place, not to the place of its index.
set(formsim_view_places_run ${CMAKE_CURRENT_BINARY_DIR}/browser_places_run)
add_test(NAME view.browser_places_run
         COMMAND formsim run ${PROJECT_SOURCE_DIR}/scenarios/challenge/passage100.yaml --quiet --force --view
                 --out ${formsim_view_places_run})
set_tests_properties(view.browser_places_run PROPERTIES FIXTURES_SETUP formsim_view_places_run LABELS browser)
add_test(NAME view.browser_places
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/view_browser.py ${formsim_view_places_run})
set_tests_properties(view.browser_places PROPERTIES FIXTURES_REQUIRED formsim_view_places_run LABELS browser TIMEOUT 90)
