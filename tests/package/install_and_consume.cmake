# cmake -P script behind the CTest test package.install_and_consume (tests/package/CMakeLists.txt).
#
#   -DFORMSIM_BUILD_DIR=   the configured and built formsim tree to install
#   -DFORMSIM_SOURCE_DIR=  its source tree (the installed files must not refer to it)
#   -DWORK_DIR=            scratch directory, emptied first: prefix/, build/, run/ go there
#   -DCONSUMER_SOURCE_DIR= tests/package/consumer
#   -DCXX_COMPILER=        the compiler formsim was built with (the consumer must use the same)
#   -DCXX_FLAGS=, -DEXE_LINKER_FLAGS=  formsim's CMAKE_CXX_FLAGS and CMAKE_EXE_LINKER_FLAGS
#                          (optional; e.g. -fsanitize=... in a sanitizer build)
#   -DGENERATOR=           CMake generator for the consumer
#   -DBUILD_TYPE=          configuration (empty: Release)
#
# Every step must succeed; the first failure stops the script with FATAL_ERROR, which is
# what makes the test fail.

cmake_minimum_required(VERSION 3.20)  # policies of this CMake (CMP0054: quoted strings are not variables)

foreach(var FORMSIM_BUILD_DIR FORMSIM_SOURCE_DIR WORK_DIR CONSUMER_SOURCE_DIR CXX_COMPILER GENERATOR)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "install_and_consume: -D${var}=... is required")
  endif()
endforeach()
if(NOT BUILD_TYPE)
  set(BUILD_TYPE Release)
endif()

set(prefix ${WORK_DIR}/prefix)
set(consumer_build ${WORK_DIR}/build)
set(run_dir ${WORK_DIR}/run)

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install_and_consume: ${what} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${what}: ok")
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

# 1. Install into the scratch prefix.
run_step("cmake --install" ${CMAKE_COMMAND} --install ${FORMSIM_BUILD_DIR} --prefix ${prefix} --config ${BUILD_TYPE})

# 2. The installed tree: package files, the headers a program includes, the command.
file(GLOB_RECURSE config_files ${prefix}/*/formsimConfig.cmake)
list(LENGTH config_files n_configs)
if(NOT n_configs EQUAL 1)
  message(FATAL_ERROR "install_and_consume: expected one formsimConfig.cmake under ${prefix}, found ${n_configs}: ${config_files}")
endif()
get_filename_component(config_dir ${config_files} DIRECTORY)
foreach(f formsimConfigVersion.cmake formsimTargets.cmake)
  if(NOT EXISTS ${config_dir}/${f})
    message(FATAL_ERROR "install_and_consume: ${config_dir}/${f} was not installed")
  endif()
endforeach()
foreach(h core/types.hpp core/metrics.hpp physics/physics_world.hpp render/scene.hpp
          scenario/loader.hpp sim/simulation.hpp sim/run_metrics.hpp sim/run.hpp cli/app.hpp plot/plots.hpp)
  if(NOT EXISTS ${prefix}/include/formsim/${h})
    message(FATAL_ERROR "install_and_consume: header include/formsim/${h} was not installed")
  endif()
endforeach()
if(EXISTS ${prefix}/include/formsim/physics/detail OR EXISTS ${prefix}/include/formsim/scenario/yaml.hpp OR EXISTS ${prefix}/include/formsim/cli/subcommands.hpp)
  message(FATAL_ERROR "install_and_consume: private headers (physics/detail, scenario/yaml.hpp, cli/subcommands.hpp) were installed")
endif()
# A relocatable package names neither the source nor the build tree.
file(GLOB package_files ${config_dir}/*.cmake)
foreach(f IN LISTS package_files)
  file(READ ${f} text)
  foreach(tree ${FORMSIM_SOURCE_DIR} ${FORMSIM_BUILD_DIR})
    string(FIND "${text}" "${tree}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "install_and_consume: ${f} refers to ${tree}")
    endif()
  endforeach()
endforeach()
run_step("installed formsim --version" ${prefix}/bin/formsim --version)

# 3. Configure the consumer against the prefix only (no package registry, same compiler).
run_step("configure consumer" ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR} -B ${consumer_build} -G ${GENERATOR}
  -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_PREFIX_PATH=${prefix}
  "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${EXE_LINKER_FLAGS}"
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
file(STRINGS ${consumer_build}/CMakeCache.txt found_dir REGEX "^formsim_DIR:")
string(REGEX REPLACE "^formsim_DIR:[A-Z]+=" "" found_dir "${found_dir}")
if(NOT found_dir STREQUAL config_dir)
  message(FATAL_ERROR "install_and_consume: the consumer found formsim in '${found_dir}', not in ${config_dir}")
endif()

# 4. Build and run it: it simulates a 2 s scenario and checks the result (exit 0 = all held).
run_step("build consumer" ${CMAKE_COMMAND} --build ${consumer_build} --config ${BUILD_TYPE} --parallel 2)
set(exe ${consumer_build}/formsim_consumer)
if(NOT EXISTS ${exe})
  set(exe ${consumer_build}/${BUILD_TYPE}/formsim_consumer)  # multi-config generators
endif()
file(MAKE_DIRECTORY ${run_dir})
execute_process(COMMAND ${exe} ${run_dir} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "install_and_consume: the consumer's checks failed (exit ${rc})")
endif()

# 5. The program with its own law: `my_sim run` with the law selected by the scenario file
#    writes the standard outputs and evaluates `expect:` (exit 0: the PD law forms); a key the
#    law does not declare is bad input (exit 2) with a suggestion; `my_sim controllers` lists it.
set(my_sim ${consumer_build}/my_sim)
if(NOT EXISTS ${my_sim})
  set(my_sim ${consumer_build}/${BUILD_TYPE}/my_sim)
endif()
file(WRITE ${WORK_DIR}/pd.yaml "name: pd
sim: {dt: 0.01, duration: 8}
robots:
  count: 3
  start: [[-1.2, 2, 0], [-1.2, -2, 0], [-3.2, 0, 0]]
formation: {shape: triangle, spacing: 4}
controller: {type: pd_place, k: 4}
leader: {path: [[0, 0], [20, 0]], speed: 0.5}
expect:
  formation_error.final: {max: 0.01}
")
execute_process(COMMAND ${my_sim} run ${WORK_DIR}/pd.yaml --out ${run_dir}/pd --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "install_and_consume: my_sim run: exit ${rc} (0 expected: the PD law forms)")
endif()
foreach(f metrics.json trajectory.csv leader.csv series.csv)
  if(NOT EXISTS ${run_dir}/pd/${f})
    message(FATAL_ERROR "install_and_consume: my_sim run wrote no ${f}")
  endif()
endforeach()
file(READ ${run_dir}/pd/metrics.json metrics)
string(JSON law GET "${metrics}" controller)
if(NOT law STREQUAL "pd_place")
  message(FATAL_ERROR "install_and_consume: metrics.json names controller '${law}', not pd_place")
endif()
execute_process(COMMAND ${my_sim} validate ${WORK_DIR}/pd.yaml --set controller.kk=1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "did you mean 'k'")
  message(FATAL_ERROR "install_and_consume: my_sim validate with controller.kk: exit ${rc}, ${err}")
endif()
execute_process(COMMAND ${my_sim} controllers RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "pd_place: critically damped" OR NOT out MATCHES "potential: ")
  message(FATAL_ERROR "install_and_consume: my_sim controllers: exit ${rc}\n${out}")
endif()
message(STATUS "my_sim: its own law ran with the standard outputs, expectations and errors")
