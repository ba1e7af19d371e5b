#include "sim/places_csv.hpp"

namespace formsim {

const std::vector<std::string>& placesColumns() {
  static const std::vector<std::string> columns = {"step", "t", "robot", "place"};
  return columns;
}

bool writesPlaces(const ScenarioSpec& spec) {
  return spec.controller.escape.enabled && spec.controller.escape.reassign_period > 0.0;
}

void writePlaceChanges(CsvWriter& out, const Simulation& sim, std::vector<int>& held) {
  const auto now = sim.placeOf();
  if (held.size() != now.size()) {
    held.resize(now.size());
    for (std::size_t i = 0; i < held.size(); ++i) held[i] = static_cast<int>(i);
  }
  for (std::size_t i = 0; i < now.size(); ++i) {
    if (now[i] == held[i]) continue;
    out.field(static_cast<long long>(sim.stepIndex())).field(sim.time());
    out.field(static_cast<long long>(i)).field(static_cast<long long>(now[i]));
    out.endRow();
    held[i] = now[i];
  }
}

}  // namespace formsim
