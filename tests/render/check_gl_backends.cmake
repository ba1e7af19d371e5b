# The OSMesa and EGL back ends give the same passage frames within the tolerance of
# docs/performance.md: formsim run ... --frames --fps 1 with each, then compare_frames.
# EGL must work here: a missing EGL device or library fails this test (it never skips).
# Usage: cmake -DFORMSIM=<program> -DCOMPARE=<compare_frames> -DSCENARIO=<yaml> -DWORK=<dir>
#        -DMAX_CHANNEL=<n> -DMAX_FRACTION=<f> -P check_gl_backends.cmake
file(REMOVE_RECURSE "${WORK}")
foreach(gl IN ITEMS osmesa egl)
  execute_process(COMMAND "${FORMSIM}" run "${SCENARIO}" --frames --fps 1 --gl ${gl} --out "${WORK}/${gl}" --quiet
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "formsim run --frames --gl ${gl} exited ${rc}: ${err}")
  endif()
endforeach()
execute_process(COMMAND "${COMPARE}" "${WORK}/osmesa/frames" "${WORK}/egl/frames" ${MAX_CHANNEL} ${MAX_FRACTION}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "osmesa vs egl: ${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the back ends' frames differ beyond the tolerance (exit ${rc})")
endif()
