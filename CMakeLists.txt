cmake_minimum_required(VERSION 3.20)
project(formsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FORMSIM_WERROR "Treat warnings in formsim's own code as errors" ON)
option(FORMSIM_BUILD_TESTS "Build the GoogleTest suite" ON)

# Warnings apply to the project's own targets only (linked privately).
add_library(formsim_warnings INTERFACE)
target_compile_options(formsim_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${FORMSIM_WERROR}>:-Werror>)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

include(GNUInstallDirs)

# Modules in dependency order: core <- physics <- tools; render stands alone; tools
# wires them; scenarios holds scenario files and C++ scenario programs. A subset can be
# configured (e.g. -DFORMSIM_MODULES=core) to work on one module alone.
set(FORMSIM_MODULES "core;physics;render;tools;scenarios" CACHE STRING "Modules to build")
foreach(module IN LISTS FORMSIM_MODULES)
  add_subdirectory(${module})
endforeach()
include(cmake/formsim_install.cmake)
if(TARGET formsim)
  include(cmake/formsim_package.cmake)  # share/formsim, man page, completion, cpack -G DEB
endif()

if(FORMSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  foreach(module IN LISTS FORMSIM_MODULES)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${module}/CMakeLists.txt)
      add_subdirectory(tests/${module})
    endif()
  endforeach()
endif()
