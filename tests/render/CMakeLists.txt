find_package(PNG REQUIRED)  # the PNG test inspects file headers with libpng directly

add_executable(formsim_render_tests
  test_palette.cpp
  test_camera.cpp
  test_triangulate.cpp
  test_triangle_batch.cpp
  test_text.cpp
  test_background_resolve.cpp
  test_renderer.cpp
  test_png.cpp
  test_frame_sink.cpp
  test_video_encoder.cpp
)
# formsim_render_gl: the font tests use FontFace directly; the Renderer tests load the
# modules from the build tree.
target_link_libraries(formsim_render_tests PRIVATE formsim::render formsim_render_gl PNG::PNG GTest::gtest_main formsim_warnings)
add_dependencies(formsim_render_tests formsim_gl_osmesa formsim_gl_egl)
gtest_discover_tests(formsim_render_tests DISCOVERY_TIMEOUT 30
  PROPERTIES ENVIRONMENT "FORMSIM_GL_MODULE_DIR=${FORMSIM_GL_MODULE_BUILD_DIR}")
