# The version `formsim --version` prints, as a generated header (cli/version_info.hpp in the
# build tree): project(VERSION), plus `git describe` when built from a git checkout, and the
# versions of Box2D and Mesa that pkg-config reported at configure time (Eigen's comes from its
# headers). Printing them loads no GL.
#
# git describe changes with every commit, so it is run at build time, not configure time:
# a custom target runs cmake/write_version_header.cmake before the target that includes the
# header is built, and the script rewrites the header only when its text changes (no rebuild
# of anything else).
#
#   formsim_version_header(<target>)   the target gets the header on its private include path

find_package(Git QUIET)
find_package(PkgConfig QUIET)
# Mesa's release is the version of its pkg-config module `dri` (osmesa.pc carries the OSMesa
# API version, 8.0.0, not Mesa's); Box2D's that of `box2d` (its b2_version says 2.4.0 in 2.4.1).
set(FORMSIM_MESA_VERSION "unknown")
set(FORMSIM_BOX2D_VERSION "unknown")
if(PkgConfig_FOUND)
  pkg_check_modules(FORMSIM_VERSION_DRI QUIET dri)
  pkg_check_modules(FORMSIM_VERSION_OSMESA QUIET osmesa)
  pkg_check_modules(FORMSIM_VERSION_BOX2D QUIET box2d)
  if(FORMSIM_VERSION_DRI_VERSION)
    set(FORMSIM_MESA_VERSION "${FORMSIM_VERSION_DRI_VERSION}")
  endif()
  if(FORMSIM_VERSION_OSMESA_VERSION)
    string(APPEND FORMSIM_MESA_VERSION " (OSMesa API ${FORMSIM_VERSION_OSMESA_VERSION})")
  endif()
  if(FORMSIM_VERSION_BOX2D_VERSION)
    set(FORMSIM_BOX2D_VERSION "${FORMSIM_VERSION_BOX2D_VERSION}")
  endif()
endif()

function(formsim_version_header target)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
  set(header ${dir}/cli/version_info.hpp)
  add_custom_target(${target}_version_header
    COMMAND ${CMAKE_COMMAND}
      -DOUT=${header}
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      "-DGIT=${GIT_EXECUTABLE}"
      -DVERSION=${PROJECT_VERSION}
      "-DMESA=${FORMSIM_MESA_VERSION}"
      -DBOX2D=${FORMSIM_BOX2D_VERSION}
      -P ${PROJECT_SOURCE_DIR}/cmake/write_version_header.cmake
    BYPRODUCTS ${header}
    COMMENT "formsim: version header"
    VERBATIM)
  add_dependencies(${target} ${target}_version_header)
  target_include_directories(${target} PRIVATE ${dir})
endfunction()
