# formsim physics: the Box2D 2.4 rigid-body backend (robots with wheel constraint, static
# obstacles, range rays, contact events). Box2D stays private: public headers do not include it.

# Debian's libbox2d-dev ships no CMake package config: find the header and library and wrap
# them in an imported target. GLOBAL so that the name resolves wherever formsim_physics is
# linked.
find_path(FORMSIM_BOX2D_INCLUDE_DIR box2d/box2d.h)
find_library(FORMSIM_BOX2D_LIBRARY box2d)
if(NOT FORMSIM_BOX2D_INCLUDE_DIR OR NOT FORMSIM_BOX2D_LIBRARY)
  message(FATAL_ERROR "physics: Box2D 2.4 not found (box2d/box2d.h and libbox2d; Debian: libbox2d-dev). "
                      "Set FORMSIM_BOX2D_INCLUDE_DIR and FORMSIM_BOX2D_LIBRARY.")
endif()
if(NOT TARGET formsim::box2d)
  add_library(formsim::box2d UNKNOWN IMPORTED GLOBAL)
  set_target_properties(formsim::box2d PROPERTIES
    IMPORTED_LOCATION "${FORMSIM_BOX2D_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${FORMSIM_BOX2D_INCLUDE_DIR}")
endif()

add_library(formsim_physics STATIC
  physics_world.cpp
  detail/contact_recorder.cpp
  detail/obstacle_bodies.cpp
  detail/obstacle_index.cpp
  detail/ray_fan.cpp
)
add_library(formsim::physics ALIAS formsim_physics)
target_include_directories(formsim_physics PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/formsim>)
# Box2D is a private dependency; a static library still passes it on to the final link. In
# the installed export it becomes a plain `box2d` (linked as -lbox2d from the system
# library path), so an installed formsim needs no find-module for Box2D. Warnings are a
# build-tree concern only (BUILD_INTERFACE keeps formsim_warnings out of the export set).
target_link_libraries(formsim_physics
  PUBLIC formsim_core
  PRIVATE $<BUILD_INTERFACE:formsim::box2d> $<INSTALL_INTERFACE:box2d> $<BUILD_INTERFACE:formsim_warnings>)
set_target_properties(formsim_physics PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME physics)  # formsim::physics

install(TARGETS formsim_physics EXPORT formsimTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION include/formsim)
# Only the public header; physics/detail/ includes Box2D and stays private.
install(FILES physics_world.hpp DESTINATION include/formsim/physics)
