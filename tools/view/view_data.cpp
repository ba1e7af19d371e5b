#include "view/view_data.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/geometry.hpp"
#include "plot/csv_reader.hpp"
#include "plot/decimator.hpp"
#include "plot/error.hpp"
#include "plot/json_file.hpp"

namespace formsim::view {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The number at `a.b` of `root` (named so in messages), or `fallback` when absent.
double numberAt(const json& root, const std::string& path, const char* a, const char* b, double fallback) {
  const auto ia = root.find(a);
  if (ia == root.end()) return fallback;
  const auto ib = ia->find(b);
  if (ib == ia->end()) return fallback;
  if (!ib->is_number() || !std::isfinite(ib->get<double>()))
    throw RunReadError(path + ": '" + std::string(a) + "." + b + "': expected a finite number, found " + shownJson(*ib));
  return ib->get<double>();
}

void readScenarioExtras(const std::string& dir, ViewData& d) {
  const std::string path = (fs::path(dir) / "scenario.json").string();
  const json r = readRunJson(path);  // bounded, no links (plot/json_file.hpp)
  d.dt = numberAt(r, path, "sim", "dt", 0);
  if (!(d.dt > 0)) throw RunReadError(path + ": 'sim.dt': expected a number > 0");
  d.handle_length = numberAt(r, path, "robot", "handle_length", 0);
  d.trajectory_every = static_cast<int>(std::max(1.0, numberAt(r, path, "output", "trajectory_every", 1)));
  d.trail_seconds = std::max(0.0, numberAt(r, path, "output", "trail_seconds", 0));
  const json& formation = r.at("formation");  // checked by readRunInfo
  if (const auto f = formation.find("frame"); f != formation.end()) d.leader_frame = f->is_string() && *f == "leader";
  if (!d.info.places) return;
  const auto offsets = formation.find("offsets");
  if (offsets == formation.end() || !offsets->is_array() || static_cast<int>(offsets->size()) != d.info.count)
    throw RunReadError(path + ": 'formation.offsets': expected one [x, y] per robot (" + std::to_string(d.info.count) + ")");
  for (std::size_t i = 0; i < offsets->size(); ++i) {
    const json& o = (*offsets)[i];
    if (!o.is_array() || o.size() != 2 || !o[0].is_number() || !o[1].is_number())
      throw RunReadError(path + ": 'formation.offsets[" + std::to_string(i) + "]': expected [x, y], found " + shownJson(o));
    d.offsets.emplace_back(o[0].get<double>(), o[1].get<double>());
  }
}

void readContacts(const std::string& dir, ViewData& d) {
  const std::string path = (fs::path(dir) / "metrics.json").string();
  const json r = readRunJson(path);  // bounded, no links (plot/json_file.hpp)
  const auto c = r.find("collisions");
  if (c == r.end()) return;  // a run that is still running (or was killed) has none yet
  const auto events = c->find("events");
  if (events == c->end()) return;
  if (!events->is_array()) throw RunReadError(path + ": 'collisions.events': expected an array");
  for (std::size_t k = 0; k < events->size(); ++k) {
    const json& e = (*events)[k];
    const std::string name = path + ": 'collisions.events[" + std::to_string(k) + "]'";
    if (!e.is_object() || !e.contains("time") || !e["time"].is_number() || !e.contains("kind"))
      throw RunReadError(name + ": expected {time, kind, ...}, found " + shownJson(e));
    Contact contact;
    contact.t = e["time"].get<double>();
    contact.robot_robot = e["kind"] == "robot_robot";
    const json& pair = e.value(contact.robot_robot ? "robots" : "robot_obstacle", json());
    if (!pair.is_array() || pair.size() != 2 || !pair[0].is_number_integer() || !pair[1].is_number_integer())
      throw RunReadError(name + ": expected a pair of indices, found " + shownJson(e));
    // Range-checked as the 64-bit integers they are, before any narrowing: 4294967296 must
    // not become robot 0.
    const long long limit_b = contact.robot_robot ? d.info.count : static_cast<long long>(d.info.obstacles.size());
    const auto index = [&](const json& v, long long limit) {
      if (v.is_number_unsigned() ? v.get<unsigned long long>() >= static_cast<unsigned long long>(limit)
                                 : v.get<long long>() < 0 || v.get<long long>() >= limit)
        throw RunReadError(name + ": index out of range, found " + shownJson(e));
      return static_cast<int>(v.get<long long>());
    };
    contact.a = index(pair[0], d.info.count);
    contact.b = index(pair[1], limit_b);
    d.contacts.push_back(contact);
  }
}

void include(Vec2& lo, Vec2& hi, const Vec2& p) {
  lo = lo.cwiseMin(p);
  hi = hi.cwiseMax(p);
}

void includeObstacle(Vec2& lo, Vec2& hi, const Obstacle& o) {
  std::visit(
      [&](const auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, BoxObstacle>) {
          const double r = 0.5 * s.size.norm();
          include(lo, hi, s.center - Vec2(r, r));
          include(lo, hi, s.center + Vec2(r, r));
        } else if constexpr (std::is_same_v<T, CircleObstacle>) {
          include(lo, hi, s.center - Vec2(s.radius, s.radius));
          include(lo, hi, s.center + Vec2(s.radius, s.radius));
        } else if constexpr (std::is_same_v<T, PolygonObstacle>) {
          for (const Vec2& p : s.vertices) include(lo, hi, p);
        } else {
          for (const Vec2& p : s.points) include(lo, hi, p);
        }
      },
      o.shape);
}

Quantizer spanning(double lo, double hi) {
  Quantizer q;
  q.offset = 0.5 * (lo + hi);
  q.scale = std::max(0.5 * (hi - lo) / 32767.0, 1e-9);
  return q;
}

double wrapAngle(double a) {
  const double w = std::remainder(a, 2 * std::numbers::pi);  // [−π, π]
  return w;
}

/// Reads sensed.csv or rays.csv (t, robot, x, y at trajectory times): the rows at the kept
/// times, every stride-th kept time so that at most max_points are kept.
void readPoints(const std::string& dir, const char* file, const ViewData& d, std::size_t max_points, PointLayer& layer) {
  const std::string path = (fs::path(dir) / file).string();
  std::error_code ec;
  if (!fs::exists(path, ec)) return;
  layer.recorded = true;
  const std::size_t kept = d.times.size();
  // Pass 1: points per kept time step. Pass 2: the points of every stride-th kept step.
  std::vector<std::size_t> per_step(kept, 0);
  const auto scan = [&](const std::function<void(std::size_t, const PlotCsvReader&)>& row) {
    PlotCsvReader csv(path, {"t", "robot", "x", "y"});
    std::size_t k = 0;  // the kept time step at or after the row's time
    double prev_t = -std::numeric_limits<double>::infinity();
    std::int64_t rows = 0;
    while (csv.next()) {
      const double t = csv.number(0);
      if (t < prev_t) csv.fail("time " + std::to_string(t) + " s goes back (rows are in time order)");
      prev_t = t;
      const long long robot = csv.integer(1);
      if (robot < 0 || robot >= d.info.count)
        csv.fail("robot " + std::to_string(robot) + " out of range 0.." + std::to_string(d.info.count - 1));
      ++rows;
      while (k < kept && d.times[k] < t - 1e-9 * std::max(1.0, std::abs(t))) ++k;
      if (k < kept && std::abs(d.times[k] - t) <= 1e-9 * std::max(1.0, std::abs(t))) row(k, csv);
    }
    layer.rows = rows;
  };
  scan([&](std::size_t k, const PlotCsvReader&) { ++per_step[k]; });
  std::size_t total = 0;
  for (std::size_t n : per_step) total += n;
  layer.stride = 1;
  // Every stride-th step, the stride doubled until the points fit. Once only the first step is
  // kept (stride >= kept) and it alone has more than the limit, the layer is left out: it looped
  // for ever here (1,000 robots x 400 rays).
  while (total > max_points && static_cast<std::size_t>(layer.stride) < kept) {
    layer.stride *= 2;
    total = 0;
    for (std::size_t k = 0; k < kept; k += static_cast<std::size_t>(layer.stride)) total += per_step[k];
  }
  layer.omitted = total > max_points;
  const auto stride = static_cast<std::size_t>(layer.stride);
  const auto keep = [&](std::size_t k) { return !layer.omitted && k % stride == 0; };
  layer.start.assign(kept + 1, 0);
  for (std::size_t k = 0; k < kept; ++k) layer.start[k + 1] = layer.start[k] + static_cast<std::uint32_t>(keep(k) ? per_step[k] : 0);
  layer.xy.resize(2 * static_cast<std::size_t>(layer.start[kept]));
  layer.robot.resize(layer.start[kept]);
  std::vector<std::uint32_t> fill(layer.start.begin(), layer.start.end() - 1);
  if (layer.omitted) return;
  scan([&](std::size_t k, const PlotCsvReader& csv) {
    if (!keep(k)) return;
    const std::uint32_t at = fill[k]++;
    layer.xy[2 * at] = d.qx.encode(csv.number(2));
    layer.xy[2 * at + 1] = d.qy.encode(csv.number(3));
    layer.robot[at] = static_cast<std::uint16_t>(csv.integer(1));
  });
}

}  // namespace

std::int16_t Quantizer::encode(double value) const {
  const double q = std::round((value - offset) / scale);
  return static_cast<std::int16_t>(std::clamp(q, -32767.0, 32767.0));
}

ViewData readViewData(const std::string& dir, const ViewLimits& limits) {
  if (limits.max_series < 2) throw std::invalid_argument("view: the series limit must be >= 2");
  if (limits.max_points < 1) throw std::invalid_argument("view: the point limit must be >= 1");
  ViewData d;
  d.dir = dir;
  d.info = readRunInfo(dir);
  const int n = d.info.count;
  if (n > 65535) throw RunReadError(dir + ": more robots (" + std::to_string(n) + ") than the view can show (65535)");
  if (limits.max_poses < 2 * static_cast<std::size_t>(n))
    throw std::invalid_argument("view: the pose limit must be >= 2 × robots (" + std::to_string(2 * n) + ")");
  readScenarioExtras(dir, d);
  readContacts(dir, d);

  Decimator<TrajectoryStep> decimator(limits.max_poses / static_cast<std::size_t>(n));
  d.recorded_steps = forEachTrajectoryStep(dir, n, [&](TrajectoryStep& step) { decimator.push(std::move(step)); });
  const std::vector<TrajectoryStep> steps = std::move(decimator).finish();

  // The world's box and the ranges of the quantized quantities.
  Vec2 lo = d.info.leader_path.front(), hi = lo;
  double v_max = 0, w_max = 0;
  for (const Vec2& p : d.info.leader_path) include(lo, hi, p);
  for (const Obstacle& o : d.info.obstacles) includeObstacle(lo, hi, o);
  for (const TrajectoryStep& s : steps) {
    include(lo, hi, s.p_WVL);
    for (const TrajectoryRow& r : s.robots) {
      include(lo, hi, r.p_WA);
      v_max = std::max(v_max, std::abs(r.v));
      w_max = std::max(w_max, std::abs(r.omega));
    }
  }
  const Vec2 margin = Vec2::Constant(2 * d.info.robot_radius + d.handle_length);
  d.lo = lo - margin;
  d.hi = hi + margin;
  d.qx = spanning(d.lo.x(), d.hi.x());
  d.qy = spanning(d.lo.y(), d.hi.y());
  d.qtheta = spanning(-std::numbers::pi, std::numbers::pi);
  d.qv = spanning(-v_max, v_max);
  d.qomega = spanning(-w_max, w_max);

  // The leader's heading: the direction of its velocity, held while it stands (before it
  // starts: its path's first segment; the sim's heading is the current segment's direction).
  double heading = 0;
  const std::vector<Vec2>& path = d.info.leader_path;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Vec2 seg = path[k] - path[k - 1];
    if (seg.norm() > 0) {
      heading = std::atan2(seg.y(), seg.x());
      break;
    }
  }
  d.times.reserve(steps.size());
  d.poses.reserve(steps.size() * static_cast<std::size_t>(n) * 5);
  for (const TrajectoryStep& s : steps) {
    d.times.push_back(s.t);
    if (s.v_WVL.norm() > 0) heading = std::atan2(s.v_WVL.y(), s.v_WVL.x());
    d.leader.insert(d.leader.end(), {static_cast<float>(s.p_WVL.x()), static_cast<float>(s.p_WVL.y()), static_cast<float>(heading)});
    for (const TrajectoryRow& r : s.robots) {
      d.poses.insert(d.poses.end(), {d.qx.encode(r.p_WA.x()), d.qy.encode(r.p_WA.y()), d.qtheta.encode(wrapAngle(r.theta)),
                                     d.qv.encode(r.v), d.qomega.encode(r.omega)});
    }
  }

  const std::vector<SeriesSample> series = readSeries(dir, limits.max_series, d.series_rows);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (const SeriesSample& s : series) {
    d.series.insert(d.series.end(), {static_cast<float>(s.t), static_cast<float>(s.formation_error), static_cast<float>(s.shape_error),
                                     s.min_robot_distance ? static_cast<float>(*s.min_robot_distance) : nan,
                                     s.min_obstacle_clearance ? static_cast<float>(*s.min_obstacle_clearance) : nan});
  }
  readPoints(dir, "sensed.csv", d, limits.max_points, d.sensed);
  readPoints(dir, "rays.csv", d, limits.max_points, d.rays);
  {
    std::error_code ec;
    const fs::path places = fs::path(dir) / "places.csv";
    if (fs::exists(places, ec)) d.place_changes = readPlaceChanges(places.string(), d.info.count);
  }
  return d;
}

}  // namespace formsim::view
