# cmake -P script behind the scenarios.* program tests (scenarios/CMakeLists.txt): runs a
# scenario program with --json, checks its exit status and bounds on what it reports.
#
#   -DPROGRAM=  the program
#   -DARGS=     its arguments (a CMake list; --json is appended)
#   -DEXPECT_EXIT=  the exit status it must return
#   -DJSON_FILE=  (optional) read the JSON from this file (e.g. a run's metrics.json, removed
#               first) instead of stdout; --json is then not appended
#   -DBOUNDS=   (optional) a list of triples KEY;MIN;MAX: the JSON value at KEY (dots for
#               nesting, e.g. collisions.robot_robot) must lie in [MIN, MAX]. if() compares
#               decimal numbers as doubles; CMake has no floating-point arithmetic, so bounds
#               are written out by the caller.

cmake_minimum_required(VERSION 3.20)  # policies of this CMake (CMP0054: quoted strings are not variables)

if(NOT PROGRAM OR NOT DEFINED EXPECT_EXIT)
  message(FATAL_ERROR "check_program: -DPROGRAM and -DEXPECT_EXIT are required")
endif()
if(JSON_FILE)
  file(REMOVE "${JSON_FILE}")
  execute_process(COMMAND ${PROGRAM} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
else()
  execute_process(COMMAND ${PROGRAM} ${ARGS} --json RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
endif()
message("exit ${rc}\n${out}${err}")
if(NOT rc STREQUAL EXPECT_EXIT)
  message(FATAL_ERROR "expected exit ${EXPECT_EXIT}, got ${rc}")
endif()
if(JSON_FILE AND BOUNDS)
  file(READ "${JSON_FILE}" out)
endif()

list(LENGTH BOUNDS n)
math(EXPR rest "${n} % 3")
if(NOT rest EQUAL 0)
  message(FATAL_ERROR "check_program: BOUNDS must be triples KEY;MIN;MAX, got '${BOUNDS}'")
endif()
while(BOUNDS)
  list(POP_FRONT BOUNDS key min max)
  string(REPLACE "." ";" path "${key}")
  string(JSON value ERROR_VARIABLE json_error GET "${out}" ${path})
  if(json_error)
    message(FATAL_ERROR "${key}: not in the output (${json_error})")
  endif()
  if(value LESS min OR value GREATER max OR NOT (value GREATER_EQUAL min))  # the last: not a number
    message(FATAL_ERROR "${key} = ${value}: expected in [${min}, ${max}]")
  endif()
  message(STATUS "${key} = ${value} in [${min}, ${max}]")
endwhile()
