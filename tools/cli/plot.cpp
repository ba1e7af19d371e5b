// `formsim plot DIR`: the plots of a finished run folder (plot/plots.hpp).
#include <memory>

#include "cli/subcommands.hpp"
#include "plot/plots.hpp"

namespace formsim::cli {

Subcommand addPlotCommand(CLI::App& app) {
  struct Args {
    std::string dir;
    PlotOptions options;
  };
  auto a = std::make_shared<Args>();
  CLI::App* plot = app.add_subcommand("plot", "make the plots of a finished run: DIR/plots/{trajectory,offsets,series}.png");
  plot->add_option("dir", a->dir, "a run's output directory")->required();
  plot->add_option("--width", a->options.width, "plot width in pixels")->capture_default_str();
  plot->add_option("--height", a->options.height, "plot height in pixels")->capture_default_str();
  return {plot, [a] { return plotRun(a->dir, a->options); }, "formsim plot out/diamond"};
}

}  // namespace formsim::cli
