add_executable(formsim_core_tests
  test_closed_loop.cpp
  test_controllers.cpp
  test_formation_graph.cpp
  test_geometry.cpp
  test_graph_controller.cpp
  test_leader_pacing.cpp
  test_leader_path.cpp
  test_metrics.cpp
  test_path_planner.cpp
  test_potential_controller.cpp
  test_rng.cpp
  test_robot_model.cpp
  test_saturation.cpp
  test_shapes.cpp
)
target_link_libraries(formsim_core_tests PRIVATE formsim::core GTest::gtest_main formsim_warnings)
gtest_discover_tests(formsim_core_tests)
