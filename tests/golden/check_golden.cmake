# Golden motion check (issue 12): one scenario run, and the hashes of what it computed compared
# with the ones checked in (tests/golden/hashes.txt), taken once from main before the
# controller interface and the tools/ rooms, so that refactors cannot change a run's numbers.
#
#   cmake -DFORMSIM=<formsim> -DSCENARIO=<file> -DNAME=<name> -DOUT=<dir> -DHASHES=<hashes.txt>
#         [-DUPDATE=ON] -P check_golden.cmake
#
# Hashed: trajectory.csv, leader.csv and series.csv whole (SHA-256 of the bytes), and each
# top-level key of metrics.json on its own, except the wall-clock times (wall_seconds and any
# key ending in _wall_seconds), which differ between identical runs. A key that is new since
# the hashes were taken is not compared (outputs may grow); a key that is gone, or a value
# that differs, fails the test. With -DUPDATE=ON the script prints the lines for hashes.txt
# instead of comparing (tests/golden/update.sh collects them).
cmake_minimum_required(VERSION 3.20)
foreach(var FORMSIM SCENARIO NAME OUT HASHES)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_golden: -D${var}=... is required")
  endif()
endforeach()

file(REMOVE_RECURSE "${OUT}")
execute_process(
  COMMAND "${FORMSIM}" run "${SCENARIO}" --quiet --out "${OUT}"
          --set output.frames=false --set output.video=false --set output.plots=false
  RESULT_VARIABLE rc ERROR_VARIABLE err)
# 3 is a failed `expect:` check: still a finished run whose numbers are compared.
if(NOT rc EQUAL 0 AND NOT rc EQUAL 3)
  message(FATAL_ERROR "check_golden: ${NAME}: formsim run exited ${rc}:\n${err}")
endif()

set(lines "")
foreach(csv trajectory leader series)
  file(SHA256 "${OUT}/${csv}.csv" h)
  list(APPEND lines "${NAME} ${csv}.csv ${h}")
endforeach()
file(READ "${OUT}/metrics.json" metrics)
string(JSON n LENGTH "${metrics}")
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  string(JSON key MEMBER "${metrics}" ${i})
  if(key STREQUAL "wall_seconds" OR key MATCHES "_wall_seconds$")
    continue()
  endif()
  string(JSON value GET "${metrics}" "${key}")
  string(SHA256 h "${value}")
  list(APPEND lines "${NAME} metrics.${key} ${h}")
endforeach()

if(UPDATE)
  foreach(line IN LISTS lines)
    message("${line}")
  endforeach()
  return()
endif()

file(STRINGS "${HASHES}" expected REGEX "^${NAME} ")
if(NOT expected)
  message(FATAL_ERROR "check_golden: ${NAME}: no golden hashes in ${HASHES}")
endif()
set(failures "")
foreach(line IN LISTS expected)
  string(REPLACE " " ";" parts "${line}")
  list(GET parts 1 what)
  list(GET parts 2 want)
  set(got "")
  foreach(l IN LISTS lines)
    if(l MATCHES "^${NAME} ${what} (.*)$")
      set(got "${CMAKE_MATCH_1}")
    endif()
  endforeach()
  if(got STREQUAL "")
    string(APPEND failures "  ${what}: missing from this run's outputs\n")
  elseif(NOT got STREQUAL want)
    string(APPEND failures "  ${what}: differs from main's run (hash ${got}, golden ${want})\n")
  endif()
endforeach()
if(failures)
  message(FATAL_ERROR "check_golden: ${NAME} (${SCENARIO}) moved differently from the golden run:\n${failures}"
                      "outputs kept in ${OUT}")
endif()
list(LENGTH expected count)
message(STATUS "check_golden: ${NAME}: ${count} hashes equal")
