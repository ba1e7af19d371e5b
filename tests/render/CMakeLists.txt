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
# formsim_render_gl: the font tests use FontFace directly; the Renderer tests load the
# modules from the build tree.
target_link_libraries(formsim_render_tests PRIVATE formsim::render formsim_render_gl PNG::PNG GTest::gtest_main formsim_warnings)
add_dependencies(formsim_render_tests formsim_gl_osmesa formsim_gl_egl)
gtest_discover_tests(formsim_render_tests DISCOVERY_TIMEOUT 30
  PROPERTIES ENVIRONMENT "FORMSIM_GL_MODULE_DIR=${FORMSIM_GL_MODULE_BUILD_DIR}")

# ---- the GL modules (GitHub issue 17) ----------------------------------------------------
set(passage ${PROJECT_SOURCE_DIR}/scenarios/fig5_6_passage.yaml)
add_test(NAME render.program_links_no_gl
  COMMAND ${CMAKE_COMMAND} -DFORMSIM=$<TARGET_FILE:formsim> -DMODULE=$<TARGET_FILE:formsim_gl_osmesa>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_gl_linked.cmake)
add_test(NAME render.missing_gl_module_is_exit_2
  COMMAND ${CMAKE_COMMAND} -DFORMSIM=$<TARGET_FILE:formsim> -DSCENARIO=${passage}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/missing_gl_module -P ${CMAKE_CURRENT_SOURCE_DIR}/check_missing_gl_module.cmake)
add_test(NAME render.passage_frames_match_f4caa60
  COMMAND ${CMAKE_COMMAND} -DFORMSIM=$<TARGET_FILE:formsim> -DSCENARIO=${passage}
          -DHASHES=${CMAKE_CURRENT_SOURCE_DIR}/passage_frames_f4caa60.sha256
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/passage_frames -P ${CMAKE_CURRENT_SOURCE_DIR}/check_frame_hashes.cmake)
add_executable(compare_frames compare_frames.cpp)
target_link_libraries(compare_frames PRIVATE formsim::render formsim_warnings)
# Tolerance of the two back ends: see docs/performance.md ("OSMesa and EGL").
add_test(NAME render.gl_backends_agree
  COMMAND ${CMAKE_COMMAND} -DFORMSIM=$<TARGET_FILE:formsim> -DCOMPARE=$<TARGET_FILE:compare_frames>
          -DSCENARIO=${passage} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/gl_backends -DMAX_CHANNEL=2 -DMAX_FRACTION=0.001
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_gl_backends.cmake)
