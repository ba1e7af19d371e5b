#include "plot/options.hpp"

#include <stdexcept>

namespace formsim {

void validatePlotOptions(const PlotOptions& o) {
  if (o.width < 320 || o.width > 8000) throw std::invalid_argument("plot width must be in 320..8000 pixels, got " + std::to_string(o.width));
  if (o.height < 240 || o.height > 8000) throw std::invalid_argument("plot height must be in 240..8000 pixels, got " + std::to_string(o.height));
  if (o.max_points < 2) throw std::invalid_argument("plot max_points must be >= 2 (the first and the last step), got " + std::to_string(o.max_points));
  if (o.legend_max_robots < 0) throw std::invalid_argument("plot legend_max_robots must be >= 0, got " + std::to_string(o.legend_max_robots));
  if (o.gnuplot.empty()) throw std::invalid_argument("plot gnuplot program must not be empty");
}

}  // namespace formsim
