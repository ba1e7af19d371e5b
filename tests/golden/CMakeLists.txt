# Golden motion (issue 12): every scenario under scenarios/ must move as on main before the
# controller interface, bit for bit (check_golden.cmake; hashes.txt made by update.sh).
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
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_golden.cmake)
  set_tests_properties(golden.${name} PROPERTIES LABELS golden)
endforeach()
