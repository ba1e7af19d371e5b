# view/: `formsim view DIR`, one self-contained HTML page that replays a finished run folder
# (view/view.hpp). The page's sources are real files in page/ (HTML template, CSS, JS),
# embedded into the library at build time by embed_files.cmake.
set(formsim_view_page
  ${CMAKE_CURRENT_SOURCE_DIR}/page/view.html.in
  ${CMAKE_CURRENT_SOURCE_DIR}/page/view.css
  ${CMAKE_CURRENT_SOURCE_DIR}/page/view.js)
set(formsim_view_assets ${CMAKE_CURRENT_BINARY_DIR}/page_assets.cpp)
add_custom_command(OUTPUT ${formsim_view_assets}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${formsim_view_assets} -DNAMESPACE=formsim::view::assets
          "-DFILES=htmlTemplate=${CMAKE_CURRENT_SOURCE_DIR}/page/view.html.in|css=${CMAKE_CURRENT_SOURCE_DIR}/page/view.css|js=${CMAKE_CURRENT_SOURCE_DIR}/page/view.js"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_files.cmake
  DEPENDS ${formsim_view_page} ${CMAKE_CURRENT_SOURCE_DIR}/embed_files.cmake
  COMMENT "formsim: embedding the view page"
  VERBATIM)

add_library(formsim_view STATIC view_data.cpp page_writer.cpp view.cpp ${formsim_view_assets})
add_library(formsim::view ALIAS formsim_view)
target_include_directories(formsim_view PUBLIC ${FORMSIM_TOOLS_INCLUDES})
target_link_libraries(formsim_view PUBLIC formsim_plot formsim_core formsim_os PRIVATE nlohmann_json::nlohmann_json $<BUILD_INTERFACE:formsim_warnings>)
