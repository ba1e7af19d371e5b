#include "sim/trajectory_csv.hpp"

namespace formsim {

const std::vector<std::string>& trajectoryColumns() {
  static const std::vector<std::string> columns = {"t", "robot", "x", "y", "theta", "v", "omega", "hx", "hy", "F", "T"};
  return columns;
}

void writeTrajectoryRows(CsvWriter& out, double t, std::span<const RobotSnapshot> snapshot) {
  for (std::size_t i = 0; i < snapshot.size(); ++i) {
    const RobotSnapshot& r = snapshot[i];
    out.field(t).field(static_cast<long long>(i)).field(r.state.p_WA.x()).field(r.state.p_WA.y())
        .field(r.state.theta).field(r.state.v).field(r.state.omega).field(r.handle.p_WH.x())
        .field(r.handle.p_WH.y()).field(r.input.force).field(r.input.torque);
    out.endRow();
  }
}

}  // namespace formsim
