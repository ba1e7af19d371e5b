# ---- the escape layer and the challenge suite (issue 14 items 2 and 4) ----------------------
add_executable(test_escape test_escape.cpp)
target_link_libraries(test_escape PRIVATE formsim_sim formsim_scenario GTest::gtest_main formsim_warnings)
target_include_directories(test_escape PRIVATE ${PROJECT_SOURCE_DIR})  # tests/escape/closed_loop.hpp
gtest_discover_tests(test_escape PROPERTIES LABELS escape)
add_executable(test_escape_open test_escape_open.cpp)
target_link_libraries(test_escape_open PRIVATE formsim_sim formsim_scenario GTest::gtest_main formsim_warnings)
target_include_directories(test_escape_open PRIVATE ${PROJECT_SOURCE_DIR})
gtest_discover_tests(test_escape_open PROPERTIES LABELS escape)
add_executable(test_escape_yield test_escape_yield.cpp)
target_link_libraries(test_escape_yield PRIVATE formsim_sim formsim_scenario GTest::gtest_main formsim_warnings)
target_include_directories(test_escape_yield PRIVATE ${PROJECT_SOURCE_DIR})
gtest_discover_tests(test_escape_yield PROPERTIES LABELS escape)
# What a detached robot's law is told (core/escape_goal.hpp), for each built-in law.
add_executable(test_escape_goal test_escape_goal.cpp)
target_link_libraries(test_escape_goal PRIVATE formsim_core GTest::gtest_main formsim_warnings)
gtest_discover_tests(test_escape_goal PROPERTIES LABELS escape)
# The layers behind a C++ law registered by name (the Python doors: tests/python/test_layers.py).
find_package(nlohmann_json 3 REQUIRED)
add_executable(test_every_law test_every_law.cpp)
target_link_libraries(test_every_law PRIVATE formsim_sim formsim_scenario nlohmann_json::nlohmann_json GTest::gtest_main
  formsim_warnings)
gtest_discover_tests(test_every_law PROPERTIES LABELS escape)
add_executable(test_place_assignment test_place_assignment.cpp)
target_link_libraries(test_place_assignment PRIVATE formsim_sim formsim_scenario GTest::gtest_main formsim_warnings)
target_include_directories(test_place_assignment PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_place_assignment PRIVATE FORMSIM_BIN="$<TARGET_FILE:formsim>")
add_dependencies(test_place_assignment formsim)
gtest_discover_tests(test_place_assignment PROPERTIES LABELS escape)
# Every challenge and crossing file loads (formsim validate: exit 0); the 10-seed table is
# `formsim challenge`, the crossing table scenarios/crossing/measure.py.
foreach(group challenge crossing)
  file(GLOB files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/${group}/*.yaml)
  foreach(file IN LISTS files)
    get_filename_component(name ${file} NAME_WE)
    add_test(NAME ${group}.validate.${name} COMMAND formsim validate ${file})
    set_tests_properties(${group}.validate.${name} PROPERTIES LABELS ${group})
  endforeach()
endforeach()
# The crossing files (issue 25, docs/safety.md §6): the committed files are
# scenarios/crossing/generate.py's output, and the two 16-robot crossings arrive with the file's
# own law (potential) and zero contacts: their expect: claims, checked by formsim run (exit 3
# when one fails). The larger ones and the other laws: scenarios/crossing/measure.py.
find_program(DEBIAN_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(DEBIAN_PYTHON3)
  add_test(NAME crossing.generated
           COMMAND ${CMAKE_COMMAND} -DPYTHON=${DEBIAN_PYTHON3} -DSCRIPT=${PROJECT_SOURCE_DIR}/scenarios/crossing/generate.py
                   -DCOMMITTED=${PROJECT_SOURCE_DIR}/scenarios/crossing -DWORK=${CMAKE_CURRENT_BINARY_DIR}/crossing_generated
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_crossing_generated.cmake)
  set_tests_properties(crossing.generated PROPERTIES LABELS crossing)
endif()
foreach(name swap16 grid_turn16)
  add_test(NAME crossing.arrives.${name}
           COMMAND formsim run ${PROJECT_SOURCE_DIR}/scenarios/crossing/${name}.yaml --quiet --force
                   --out ${CMAKE_CURRENT_BINARY_DIR}/crossing_${name})
  set_tests_properties(crossing.arrives.${name} PROPERTIES LABELS crossing)
endforeach()
# ---- end of the escape layer --------------------------------------------------------------
# One run per folder for `formsim challenge`: refused without --force, replaced with it.
add_test(NAME challenge.one_run_per_folder
         COMMAND ${CMAKE_COMMAND} -DFORMSIM=$<TARGET_FILE:formsim> -DSCENARIO=${PROJECT_SOURCE_DIR}/tests/scenarios_good/minimal.yaml
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/challenge_folder -P ${CMAKE_CURRENT_SOURCE_DIR}/check_challenge_folder.cmake)
