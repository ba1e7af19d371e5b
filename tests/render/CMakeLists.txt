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
)
target_link_libraries(formsim_render_tests PRIVATE formsim::render PNG::PNG GTest::gtest_main formsim_warnings)
gtest_discover_tests(formsim_render_tests DISCOVERY_TIMEOUT 30)
