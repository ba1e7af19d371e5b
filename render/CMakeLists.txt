# render: off-screen frames (OSMesa), text (FreeType), PNG (libpng) and MP4 (ffmpeg pipe).
# Stands alone: no Box2D, no core/ (GitHub issue 4).

find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)  # PNG frames (fast_png.cpp)

set(FORMSIM_RENDER_HEADERS
  scene.hpp
  palette.hpp
  image.hpp
  triangulate.hpp
  triangle_batch.hpp
  robot_sprites.hpp
  background.hpp
  resolve.hpp
  text.hpp
  renderer.hpp
  png_writer.hpp
  frame_sink.hpp
)

add_library(formsim_render STATIC
  robot_sprites.cpp
  background.cpp
  resolve.cpp
  scene.cpp
  palette.cpp
  triangulate.cpp
  triangle_batch.cpp
  text.cpp
  renderer.cpp
  png_writer.cpp
  fast_png.cpp  # internal (not installed): opaque frames compressed with libdeflate
  frame_sink.cpp
)
add_library(formsim::render ALIAS formsim_render)
target_compile_features(formsim_render PUBLIC cxx_std_20)
target_include_directories(formsim_render PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/formsim>)
# Only the implementation needs GL, FreeType and libpng: the headers are plain C++.
target_link_libraries(formsim_render
  PRIVATE PkgConfig::OSMESA PkgConfig::LIBDEFLATE PNG::PNG Freetype::Freetype $<BUILD_INTERFACE:formsim_warnings>
  PUBLIC Threads::Threads)
# Imported as formsim::render from the installed package (cmake/formsim_install.cmake).
set_target_properties(formsim_render PROPERTIES EXPORT_NAME render POSITION_INDEPENDENT_CODE ON)

install(TARGETS formsim_render EXPORT formsimTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${FORMSIM_RENDER_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/formsim/render)
