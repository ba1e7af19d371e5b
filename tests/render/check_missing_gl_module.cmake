# Without its GL module, formsim still simulates (no frames), and a run that asks for
# frames stops before simulating: exit 2, a message naming the module and where it was
# looked for, no trajectory.csv.
# Usage: cmake -DFORMSIM=<program> -DSCENARIO=<yaml> -DWORK=<dir> -P check_missing_gl_module.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/empty")
set(ENV{FORMSIM_GL_MODULE_DIR} "${WORK}/empty")

execute_process(COMMAND "${FORMSIM}" run "${SCENARIO}" --set sim.duration=2 --out "${WORK}/plain" --quiet
                RESULT_VARIABLE rc ERROR_VARIABLE err)
# Exit 3: a 2 s passage misses the scenario's expectations, which is beside the point here.
if(NOT (rc EQUAL 0 OR rc EQUAL 3) OR NOT EXISTS "${WORK}/plain/metrics.json")
  message(FATAL_ERROR "a run without frames needs no GL module, but exited ${rc}: ${err}")
endif()

foreach(backend IN ITEMS osmesa egl)
  foreach(kind IN ITEMS --frames --video)
    set(out "${WORK}/${backend}${kind}")
    execute_process(COMMAND "${FORMSIM}" run "${SCENARIO}" ${kind} --gl ${backend} --set sim.duration=2
                            --out "${out}" --quiet
                    RESULT_VARIABLE rc ERROR_VARIABLE err)
    if(NOT rc EQUAL 2)
      message(FATAL_ERROR "${kind} --gl ${backend} without the module: expected exit 2, got ${rc}: ${err}")
    endif()
    # The 2 s run ends long before the leader's path does: the loader's warning comes first.
    string(REGEX REPLACE "formsim: warning: [^\n]*\n" "" err "${err}")
    if(NOT err MATCHES "^formsim: cannot load the ${backend} renderer module"
       OR NOT err MATCHES "libformsim-gl-${backend}\\.so"
       OR NOT err MATCHES "${WORK}/empty/libformsim-gl-${backend}\\.so: not there")
      message(FATAL_ERROR "${kind} --gl ${backend}: unclear message:\n${err}")
    endif()
    if(EXISTS "${out}/trajectory.csv")
      message(FATAL_ERROR "${kind} --gl ${backend}: simulated although the module is missing")
    endif()
  endforeach()
endforeach()

# A file that is not a module of this build is refused with the reason.
file(WRITE "${WORK}/empty/libformsim-gl-osmesa.so" "not a shared library\n")
execute_process(COMMAND "${FORMSIM}" run "${SCENARIO}" --frames --set sim.duration=2 --out "${WORK}/broken" --quiet
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "libformsim-gl-osmesa\\.so: .*(invalid ELF header|file too short)")
  message(FATAL_ERROR "a broken module: expected exit 2 and dlopen's reason, got ${rc}:\n${err}")
endif()
message(STATUS "without its module: plain run ok; frames and video exit 2 before simulating")
