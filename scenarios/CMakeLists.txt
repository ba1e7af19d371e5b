# scenarios: the thesis's runs as scenario files (*.yaml here) and scenarios written as C++
# programs against the library (programs/, docs/library.md). The programs are headless
# build-tree tools; they are not installed.

find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The scenario a program runs when given none: the thesis's Fig. 5.1 diamond (6 robots from
# random starts, the thesis's slow gains, a leader at rest).
set(FORMSIM_DEFAULT_SCENARIO "${CMAKE_CURRENT_SOURCE_DIR}/fig5_1_diamond.yaml")

add_executable(stop_when_formed programs/stop_when_formed.cpp)
target_link_libraries(stop_when_formed PRIVATE formsim_sim formsim_scenario CLI11::CLI11
                                               nlohmann_json::nlohmann_json formsim_warnings)
target_compile_definitions(stop_when_formed PRIVATE FORMSIM_DEFAULT_SCENARIO="${FORMSIM_DEFAULT_SCENARIO}")

# A control law of its own (linear damping relative to the leader), registered, then the whole
# formsim command line (runCli): run, validate, sweep, reproduce, ... with every output.
add_executable(linear_damping programs/linear_damping.cpp)
target_link_libraries(linear_damping PRIVATE formsim_cli formsim_warnings)

if(FORMSIM_BUILD_TESTS)
  # This directory is added before the top level's enable_testing(); without this call its
  # tests would not reach CTest.
  enable_testing()
  set(check ${CMAKE_CURRENT_SOURCE_DIR}/programs/check_program.cmake)
  set(minimal ${PROJECT_SOURCE_DIR}/tests/scenarios_good/minimal.yaml)
  set(step ${CMAKE_CURRENT_SOURCE_DIR}/programs/single_robot_step.yaml)
  set(stop $<TARGET_FILE:stop_when_formed>)
  set(damp $<TARGET_FILE:linear_damping>)

  # minimal.yaml (6 robots, diamond, leader at rest) with gains fast enough to form in
  # seconds: the program must stop early (before the 60 s), with the error below 0.1 m, once
  # it has held there for 5 s and no later than one step (1/60 s) after that.
  add_test(NAME scenarios.stop_when_formed.stops_early
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${stop} -DEXPECT_EXIT=0
      "-DARGS=${minimal};--set;controller.k_vl=1;--set;controller.k_iv=0.5;--set;controller.k_f=2;--set;sim.duration=60;--tolerance;0.1;--hold;5"
      "-DBOUNDS=stop_time;5;59.9;formation_error;0;0.1;held;4.999999;5.017"
      -P ${check})
  # The same robots with the thesis's slow gains for 5 s: not formed, exit 1, run to the end.
  add_test(NAME scenarios.stop_when_formed.not_formed_at_duration
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${stop} -DEXPECT_EXIT=1
      "-DARGS=${minimal};--set;sim.duration=5"
      "-DBOUNDS=stop_time;5;5;formation_error;0.1;1000"
      -P ${check})
  # No argument: the default scenario (${FORMSIM_DEFAULT_SCENARIO}) forms.
  add_test(NAME scenarios.stop_when_formed.default_scenario
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${stop} -DEXPECT_EXIT=0
      "-DBOUNDS=stop_time;0;299;formation_error;0;0.1" -P ${check})
  # A bad scenario value is bad input: exit 2, nothing simulated.
  add_test(NAME scenarios.stop_when_formed.bad_input
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${stop} -DEXPECT_EXIT=2 "-DARGS=${minimal};--set;controller.k_vl=-1" -P ${check})

  # One robot 2 m from its place, k_vl = 1, critical linear damping: e(5 s) = 2·6·e^-5 =
  # 0.08086 m analytically; the simulation's semi-implicit Euler at dt = 0.01 s gives 0.08164
  # (+1 %), so the band is ±2 %. A critically damped approach never rises: the largest error
  # is the initial one (at t = 0).
  set(damp_out ${CMAKE_CURRENT_BINARY_DIR}/linear_damping_runs)
  set(ld --set controller.type=linear_damping)
  add_test(NAME scenarios.linear_damping.critical_matches_analytic
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${damp} -DEXPECT_EXIT=0
      "-DARGS=run;${step};${ld};--force;--out;${damp_out}/critical" -DJSON_FILE=${damp_out}/critical/metrics.json
      "-DBOUNDS=formation_error.final;0.0792;0.0825;formation_error.max_time;0;0;collisions.robot_robot;0;0"
      -P ${check})
  # ζ = 0.3 overshoots (by e^(-πζ/√(1-ζ²)) ≈ 37 % of 2 m) and at 5 s is still outside 0.1 m
  # (0.109 m; critical damping gives 0.082 m, an overdamped approach more): only the
  # oscillating solution is in this band.
  add_test(NAME scenarios.linear_damping.underdamped_overshoots
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${damp} -DEXPECT_EXIT=0
      "-DARGS=run;${step};${ld};--set;controller.zeta=0.3;--force;--out;${damp_out}/under" -DJSON_FILE=${damp_out}/under/metrics.json
      "-DBOUNDS=formation_error.final;0.1;0.12"
      -P ${check})
  # A graph scenario's edges are not what the law uses: bad input (exit 2), nothing simulated.
  add_test(NAME scenarios.linear_damping.rejects_graph_scenario
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${damp} -DEXPECT_EXIT=2
      "-DARGS=validate;${PROJECT_SOURCE_DIR}/tests/scenarios_good/graph_v.yaml;${ld}" -DJSON_FILE=${damp_out}/none.json -P ${check})
  # The thesis's damping key is not a key of this law: bad input, with the reason.
  add_test(NAME scenarios.linear_damping.rejects_k_f
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=${damp} -DEXPECT_EXIT=2
      "-DARGS=validate;${step};${ld};--set;controller.k_f=1" -DJSON_FILE=${damp_out}/none.json -P ${check})
  # The whole CLI: the program lists its own law next to the built-ins.
  add_test(NAME scenarios.linear_damping.lists_its_law COMMAND ${damp} controllers)
  set_tests_properties(scenarios.linear_damping.lists_its_law PROPERTIES PASS_REGULAR_EXPRESSION "linear_damping: .*zeta")

  get_property(program_tests DIRECTORY PROPERTY TESTS)
  set_tests_properties(${program_tests} PROPERTIES LABELS scenarios TIMEOUT 60)
endif()
