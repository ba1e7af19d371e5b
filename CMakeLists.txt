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

add_subdirectory(core)
add_subdirectory(physics)
add_subdirectory(render)
add_subdirectory(tools)
add_subdirectory(scenarios)

if(FORMSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
