# formsim as a Debian package and an installed program (owner: package).
#
# `cmake --install` puts, besides the CMake package of cmake/formsim_install.cmake:
#   bin/formsim
#   share/formsim/scenarios/   the thesis scenarios (*.yaml), beyond/, programs/*.yaml
#                              (`formsim reproduce` finds them from the program's own path)
#   share/formsim/docs/        docs/*.md, and README.md, LICENSE, CITATION.cff in share/formsim/
#   share/man/man1/formsim.1.gz                 made with help2man at build time
#   share/bash-completion/completions/formsim   made from the program at build time
#   share/doc/formsim/copyright                 the LICENSE, where Debian looks for it
# Those are the install component `runtime`; `cpack -G DEB` packs only it (a program package:
# no headers, archives or CMake files), with Depends from dpkg-shlibdeps plus what the program
# opens at run time without linking it (DejaVu Sans). tests/package/deb_test.sh checks it.

set(formsim_datadir ${CMAKE_INSTALL_DATADIR}/formsim)

install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/README.md ${CMAKE_CURRENT_SOURCE_DIR}/LICENSE
              ${CMAKE_CURRENT_SOURCE_DIR}/CITATION.cff
        DESTINATION ${formsim_datadir} COMPONENT runtime)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/formsim
        RENAME copyright COMPONENT runtime)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/docs/ DESTINATION ${formsim_datadir}/docs
        COMPONENT runtime FILES_MATCHING PATTERN "*.md")
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/ DESTINATION ${formsim_datadir}/scenarios
        COMPONENT runtime FILES_MATCHING PATTERN "*.yaml")

# ---- man page: help2man on the built program ---------------------------------------------
option(FORMSIM_MAN_PAGE "Make and install the man page (needs help2man)" ON)
if(FORMSIM_MAN_PAGE AND TARGET formsim)
  find_program(FORMSIM_HELP2MAN help2man)
  if(NOT FORMSIM_HELP2MAN)
    message(FATAL_ERROR "formsim: the man page needs help2man (Debian package help2man, in "
                        "tools/debian-packages.txt); or configure with -DFORMSIM_MAN_PAGE=OFF")
  endif()
  set(formsim_man ${CMAKE_BINARY_DIR}/share/man/formsim.1)
  add_custom_command(OUTPUT ${formsim_man}.gz
    COMMAND ${CMAKE_COMMAND} -DFORMSIM=$<TARGET_FILE:formsim> -DHELP2MAN=${FORMSIM_HELP2MAN}
            -DOUT=${formsim_man} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/make_man_page.cmake
    DEPENDS formsim ${CMAKE_CURRENT_SOURCE_DIR}/cmake/make_man_page.cmake
    COMMENT "formsim: man page (help2man)")
  add_custom_target(formsim_man_page ALL DEPENDS ${formsim_man}.gz)
  install(FILES ${formsim_man}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime)
endif()

if(TARGET formsim_bash_completion)
  install(FILES ${FORMSIM_COMPLETION_FILE} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
          COMPONENT runtime)
endif()

# ---- cpack -G DEB -------------------------------------------------------------------------
set(CPACK_PACKAGE_NAME formsim)
set(CPACK_PACKAGE_VENDOR "the formsim authors")
set(CPACK_PACKAGE_CONTACT "the formsim authors")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "simulator of differential-drive robot swarms in formation")
set(CPACK_PACKAGE_DESCRIPTION "formsim simulates robot swarms in formation (potential fields and formation graphs\n"
    "with a virtual leader, obstacle avoidance by a rotated obstacle force) with Box2D physics,\n"
    "writes trajectories and metrics, renders frames and videos, and reproduces the thesis's figures.")
set(CPACK_RESOURCE_FILE_LICENSE ${CMAKE_CURRENT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime)
set(CPACK_COMPONENTS_GROUPING ALL_COMPONENTS_IN_ONE)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # the libraries the program links, with their versions
# Opened at run time, not linked: the font of the frames' text (render/text.cpp), and Mesa's
# OSMesa in case the renderer loads it on demand (then dpkg-shlibdeps does not see it).
set(formsim_runtime_depends "fonts-dejavu-core")
find_program(FORMSIM_DPKG_QUERY dpkg-query)
find_package(PkgConfig QUIET)
if(FORMSIM_DPKG_QUERY AND PkgConfig_FOUND)
  pkg_check_modules(FORMSIM_PKG_OSMESA QUIET osmesa)
  find_library(formsim_osmesa_lib NAMES ${FORMSIM_PKG_OSMESA_LIBRARIES} HINTS ${FORMSIM_PKG_OSMESA_LIBRARY_DIRS})
  if(formsim_osmesa_lib)
    get_filename_component(formsim_osmesa_real ${formsim_osmesa_lib} REALPATH)
    execute_process(COMMAND ${FORMSIM_DPKG_QUERY} -S ${formsim_osmesa_real}
                    OUTPUT_VARIABLE formsim_osmesa_pkg ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(formsim_osmesa_pkg MATCHES "^([a-z0-9.+-]+)(:[a-z0-9]+)?: ")
      string(APPEND formsim_runtime_depends ", ${CMAKE_MATCH_1}")
    endif()
  endif()
endif()
set(CPACK_DEBIAN_PACKAGE_DEPENDS "${formsim_runtime_depends}")
# Videos and plots run these programs when asked for.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg, gnuplot-nox")
include(CPack)

# ---- test: build the .deb, unpack it, run it with no source tree (label "package") ------
if(FORMSIM_BUILD_TESTS AND TARGET formsim)
  enable_testing()
  find_program(FORMSIM_BASH bash)
  add_test(NAME package.deb
    COMMAND ${FORMSIM_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/tests/package/deb_test.sh
            ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_VERSION})
  # Measured 58 s in Release on the team machine (most of it the reproduce run and its plots); the
  # bound is for a sanitizer build.
  set_tests_properties(package.deb PROPERTIES LABELS package TIMEOUT 1500 RESOURCE_LOCK formsim_install)
  add_test(NAME package.citation_version
    COMMAND ${CMAKE_COMMAND} -DCITATION=${CMAKE_CURRENT_SOURCE_DIR}/CITATION.cff -DVERSION=${PROJECT_VERSION}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/package/check_citation.cmake)
  set_tests_properties(package.citation_version PROPERTIES LABELS package)
endif()

# ---- test: every command of docs/tutorial.md ---------------------------------------------
if(FORMSIM_BUILD_TESTS AND TARGET formsim)
  # The tutorial's own control law is built against an installed formsim (find_package), so
  # the test installs this build into a scratch prefix and builds the law with the same
  # compiler and flags (a sanitizer build's libraries need -fsanitize at the law's link).
  add_test(NAME docs.tutorial
    COMMAND ${FORMSIM_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/tests/package/tutorial_test.sh
            $<TARGET_FILE:formsim> ${CMAKE_CURRENT_SOURCE_DIR}/docs/tutorial.md ${CMAKE_BINARY_DIR}
            ${CMAKE_CXX_COMPILER} "${CMAKE_CXX_FLAGS}" "${CMAKE_EXE_LINKER_FLAGS}")
  # Installs of one build tree rewrite its install_manifest.txt: one at a time.
  set_tests_properties(docs.tutorial PROPERTIES LABELS docs TIMEOUT 600 RESOURCE_LOCK formsim_install)
endif()
