# Golden motion (issue 12): every scenario under scenarios/ must move as on main before the
# controller interface, bit for bit (check_golden.cmake; hashes.txt made by update.sh;
# series_columns.txt: the series.csv columns those hashes cover; redefined.txt: the metrics
# whose definition changed on purpose since, each with its reason).
file(GLOB FORMSIM_GOLDEN_SCENARIOS CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/scenarios/*.yaml ${PROJECT_SOURCE_DIR}/scenarios/beyond/*.yaml
     ${PROJECT_SOURCE_DIR}/scenarios/programs/*.yaml)
foreach(scenario IN LISTS FORMSIM_GOLDEN_SCENARIOS)
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/scenarios ${scenario})
  string(REPLACE "/" "." name "${rel}")
  string(REGEX REPLACE "\\.yaml$" "" name "${name}")
  add_test(NAME golden.${name}
           COMMAND ${CMAKE_COMMAND} -DFORMSIM=$<TARGET_FILE:formsim> -DSCENARIO=${scenario} -DNAME=${name}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${name} -DHASHES=${CMAKE_CURRENT_SOURCE_DIR}/hashes.txt
                   -DSERIES_COLUMNS=${CMAKE_CURRENT_SOURCE_DIR}/series_columns.txt
                   -DREDEFINED=${CMAKE_CURRENT_SOURCE_DIR}/redefined.txt
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_golden.cmake)
  set_tests_properties(golden.${name} PROPERTIES LABELS golden)
endforeach()
