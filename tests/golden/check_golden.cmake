# Golden motion check (issue 12): one scenario run, and the hashes of what it computed compared
# with the ones checked in (tests/golden/hashes.txt), taken once from main before the
# controller interface and the tools/ rooms, so that refactors cannot change a run's numbers.
#
#   cmake -DFORMSIM=<formsim> -DSCENARIO=<file> -DNAME=<name> -DOUT=<dir> -DHASHES=<hashes.txt>
#         [-DSERIES_COLUMNS=<series_columns.txt>] [-DREDEFINED=<redefined.txt>] [-DUPDATE=ON]
#         -P check_golden.cmake
#
# Hashed: trajectory.csv and leader.csv whole (SHA-256 of the bytes), series.csv restricted to
# the columns it had when the hashes were taken (below), and each
# top-level key of metrics.json on its own, except the wall-clock times (wall_seconds and any
# key ending in _wall_seconds), which differ between identical runs. A key that is new since
# the hashes were taken is not compared (outputs may grow); a key that is gone, or a value
# that differs, fails the test. With -DUPDATE=ON the script prints the lines for hashes.txt
# instead of comparing (tests/golden/update.sh collects them).
#
# series.csv grows columns (issue 14 appended procrustes_error, procrustes_error_mirrored,
# procrustes_scale) as metrics.json grows keys, and a new column is a new output, not a change
# of motion. So series.csv is compared on the columns it had then: SERIES_COLUMNS lists, per
# scenario, the header main wrote when hashes.txt was taken (tests/golden/series_columns.txt).
# The run's header must begin with exactly that header (a column renamed, moved or removed
# fails), and the hash is of every line cut to its first N comma-separated fields, N the
# header's column count: the bytes `cut -d, -f1-N series.csv` gives, which for a file of
# exactly those columns are the file itself, so the hashes in hashes.txt stay valid unchanged.
# The cells are numbers or empty (never quoted, never with a comma), so cutting at commas is
# exact. A scenario missing from SERIES_COLUMNS has its series.csv hashed whole.
#
# A metrics.json key whose definition was changed on purpose (not the motion: trajectory.csv
# and leader.csv are never listed) is compared with the hash in REDEFINED instead of the one
# in hashes.txt: lines `<name> metrics.<key> <sha256> <why>` (tests/golden/redefined.txt). The
# test prints every such substitution, so the change stays visible; the value is still checked.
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
foreach(csv trajectory leader)
  file(SHA256 "${OUT}/${csv}.csv" h)
  list(APPEND lines "${NAME} ${csv}.csv ${h}")
endforeach()

set(golden_header "")
if(DEFINED SERIES_COLUMNS)
  file(STRINGS "${SERIES_COLUMNS}" header_lines REGEX "^${NAME} ")
  if(header_lines)
    list(GET header_lines 0 header_line)
    string(REGEX REPLACE "^[^ ]+ " "" golden_header "${header_line}")
  endif()
endif()
if(golden_header STREQUAL "")
  file(SHA256 "${OUT}/series.csv" h)
else()
  file(READ "${OUT}/series.csv" series)
  string(LENGTH "${golden_header}" header_length)
  string(SUBSTRING "${series}" 0 ${header_length} run_header)
  if(NOT run_header STREQUAL golden_header)
    message(FATAL_ERROR "check_golden: ${NAME}: series.csv does not begin with the golden columns\n"
                        "  golden: ${golden_header}\n  run:    ${run_header}...")
  endif()
  # N fields: [^,\n]* for the first, then N − 1 times ,[^,\n]*; the rest of the line is dropped.
  string(REGEX MATCHALL "," commas "${golden_header}")
  list(LENGTH commas extra)
  set(fields "[^,\n]*")
  if(extra GREATER 0)
    foreach(k RANGE 1 ${extra})
      string(APPEND fields ",[^,\n]*")
    endforeach()
  endif()
  # Every line (header and rows) ends with \n, so the matches run line by line from the start.
  string(REGEX REPLACE "(${fields})[^\n]*\n" "\\1\n" kept "${series}")
  string(SHA256 h "${kept}")
endif()
list(APPEND lines "${NAME} series.csv ${h}")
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
set(redefined "")
if(DEFINED REDEFINED)
  file(STRINGS "${REDEFINED}" redefined REGEX "^${NAME} ")
endif()
set(failures "")
foreach(line IN LISTS expected)
  string(REPLACE " " ";" parts "${line}")
  list(GET parts 1 what)
  list(GET parts 2 want)
  foreach(r IN LISTS redefined)
    if(r MATCHES "^${NAME} ${what} ([0-9a-f]+) (.*)$")
      message(STATUS "check_golden: ${NAME}: ${what} redefined since the golden run (${CMAKE_MATCH_2})")
      set(want "${CMAKE_MATCH_1}")
    endif()
  endforeach()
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
