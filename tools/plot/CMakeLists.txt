# plot/: `formsim plot`, gnuplot plots of a finished run folder (plot/plots.hpp).
add_library(formsim_plot STATIC csv_reader.cpp json_file.cpp run_reader.cpp place_changes.cpp options.cpp scripts.cpp gnuplot.cpp plots.cpp)
add_library(formsim::plot ALIAS formsim_plot)
target_include_directories(formsim_plot PUBLIC ${FORMSIM_TOOLS_INCLUDES})
target_link_libraries(formsim_plot PUBLIC formsim_core formsim_os nlohmann_json::nlohmann_json PRIVATE $<BUILD_INTERFACE:formsim_warnings>)
