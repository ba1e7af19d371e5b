# scenario/: scenario files (YAML) to a validated, immutable ScenarioSpec (docs/scenario-format.md).
file(GLOB FORMSIM_SCENARIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(formsim_scenario STATIC ${FORMSIM_SCENARIO_SOURCES})
add_library(formsim::scenario ALIAS formsim_scenario)
target_include_directories(formsim_scenario PUBLIC ${FORMSIM_TOOLS_INCLUDES})
target_link_libraries(formsim_scenario PUBLIC formsim_core formsim_physics PRIVATE yaml-cpp $<BUILD_INTERFACE:formsim_warnings>)
