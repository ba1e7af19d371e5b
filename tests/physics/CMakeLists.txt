add_executable(formsim_physics_tests
  test_contacts.cpp
  test_determinism.cpp
  test_limits_and_params.cpp
  test_obstacle_index.cpp
  test_proximity.cpp
  test_reference_dynamics.cpp
  test_sensing.cpp
  test_wheel_constraint.cpp
)
find_package(Threads REQUIRED)  # the concurrent-sensing test
target_link_libraries(formsim_physics_tests PRIVATE formsim::physics formsim::box2d GTest::gtest_main Threads::Threads formsim_warnings)
gtest_discover_tests(formsim_physics_tests)
