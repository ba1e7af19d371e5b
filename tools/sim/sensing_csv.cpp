#include "sim/sensing_csv.hpp"

namespace formsim {

const std::vector<std::string>& sensingColumns() {
  static const std::vector<std::string> columns = {"t", "robot", "x", "y"};
  return columns;
}

void writeSensedRows(CsvWriter& out, double t, const Simulation& sim) {
  const int n = static_cast<int>(sim.snapshot().size());
  for (int i = 0; i < n; ++i) {
    for (const SensedObstacle& s : sim.sensedBy(i)) {
      out.field(t).field(static_cast<long long>(i)).field(s.p_W.x()).field(s.p_W.y());
      out.endRow();
    }
  }
}

void writeRayRows(CsvWriter& out, double t, const Simulation& sim, std::vector<Vec2>& scratch) {
  const int n = static_cast<int>(sim.snapshot().size());
  for (int i = 0; i < n; ++i) {
    sim.world().senseRays(i, scratch);
    for (const Vec2& e : scratch) {
      out.field(t).field(static_cast<long long>(i)).field(e.x()).field(e.y());
      out.endRow();
    }
  }
}

}  // namespace formsim
