# package.citation_version: CITATION.cff's version is project(VERSION).
#   cmake -DCITATION=<CITATION.cff> -DVERSION=<project version> -P check_citation.cmake
file(STRINGS "${CITATION}" lines REGEX "^version:")
if(NOT lines STREQUAL "version: ${VERSION}")
  message(FATAL_ERROR "CITATION.cff says '${lines}', CMakeLists.txt's project(VERSION) is ${VERSION}: update CITATION.cff")
endif()
