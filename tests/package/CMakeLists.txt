# The package test (label "package"): install this build into a scratch prefix, configure
# the consumer project in tests/package/consumer against it with find_package(formsim),
# build it with the same compiler, and run it. Added by cmake/formsim_install.cmake (not by
# FORMSIM_MODULES) because it needs every library module.
#
# It installs whatever is built: run it after a full build (ctest does not build).
add_test(NAME package.install_and_consume
  COMMAND ${CMAKE_COMMAND}
    -DFORMSIM_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DFORMSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    # The same flags too: a sanitizer build's archives need -fsanitize at the consumer's link.
    "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
    "-DEXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
    -DGENERATOR=${CMAKE_GENERATOR}
    -DBUILD_TYPE=$<CONFIG>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
set_tests_properties(package.install_and_consume PROPERTIES
  LABELS package
  RESOURCE_LOCK formsim_install  # installs of one build tree rewrite its install_manifest.txt
  # Measured 6-10 s on the team machine (2 shared cores, Release); the bound is for a busy
  # machine or a sanitizer build.
  TIMEOUT 180)
