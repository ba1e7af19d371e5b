#include "plot/run_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <locale>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "plot/csv_reader.hpp"
#include "plot/decimator.hpp"
#include "plot/error.hpp"

namespace formsim {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// A parsed JSON file and typed access with messages "PATH: 'formation.offsets': ...".
class JsonFile {
 public:
  explicit JsonFile(std::string path) : path_(std::move(path)) {
    std::error_code ec;
    // A run folder from a stranger: read its own files, not what a planted link points to.
    if (fs::is_symlink(path_, ec)) throw RunReadError(path_ + ": is a symbolic link (formsim reads only the run folder's own files)");
    if (!fs::is_regular_file(path_, ec)) throw RunReadError(path_ + (fs::exists(path_, ec) ? ": not a regular file" : ": no such file"));
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw RunReadError(path_ + ": cannot open the file");
    try {
      root_ = json::parse(in);
    } catch (const json::parse_error& e) {
      throw RunReadError(path_ + ": not valid JSON: " + e.what());
    }
    if (!root_.is_object()) throw RunReadError(path_ + ": expected a JSON object at the top level");
  }

  const json& root() const { return root_; }

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw RunReadError(path_ + ": '" + key + "': " + what);
  }

  // The member `key` of `parent` (named `name` in messages), or nullptr when absent.
  const json* find(const json& parent, const char* key) const {
    const auto it = parent.find(key);
    return it == parent.end() ? nullptr : &*it;
  }
  const json& get(const json& parent, const char* key, const std::string& name) const {
    const json* v = find(parent, key);
    if (!v) fail(name, "missing");
    return *v;
  }
  double number(const json& v, const std::string& name) const {
    if (!v.is_number()) fail(name, "expected a number, found " + v.dump());
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(name, "expected a finite number");
    return d;
  }
  std::optional<double> optionalNumber(const json& parent, const char* key, const std::string& name) const {
    const json* v = find(parent, key);
    if (!v || v->is_null()) return std::nullopt;
    return number(*v, name);
  }
  int integer(const json& v, const std::string& name) const {
    if (!v.is_number_integer()) fail(name, "expected an integer, found " + v.dump());
    const auto i = v.get<long long>();
    if (i < std::numeric_limits<int>::min() || i > std::numeric_limits<int>::max()) fail(name, "integer out of range");
    return static_cast<int>(i);
  }
  std::string string(const json& v, const std::string& name) const {
    if (!v.is_string()) fail(name, "expected a string, found " + v.dump());
    return v.get<std::string>();
  }
  const json& array(const json& v, const std::string& name) const {
    if (!v.is_array()) fail(name, "expected an array, found " + v.dump());
    return v;
  }
  Vec2 point(const json& v, const std::string& name) const {
    if (!v.is_array() || v.size() != 2) fail(name, "expected a point [x, y], found " + v.dump());
    return Vec2(number(v[0], name + "[0]"), number(v[1], name + "[1]"));
  }
  std::vector<Vec2> points(const json& v, const std::string& name) const {
    std::vector<Vec2> ps;
    for (std::size_t i = 0; i < array(v, name).size(); ++i) ps.push_back(point(v[i], name + "[" + std::to_string(i) + "]"));
    return ps;
  }

 private:
  std::string path_;
  json root_;
};

Obstacle readObstacle(const JsonFile& f, const json& o, const std::string& name) {
  if (!o.is_object()) f.fail(name, "expected an object, found " + o.dump());
  Obstacle ob;
  if (const json* n = f.find(o, "name")) ob.name = f.string(*n, name + ".name");
  const std::string kind = f.string(f.get(o, "kind", name + ".kind"), name + ".kind");
  if (kind == "box") {
    BoxObstacle b;
    b.center = f.point(f.get(o, "center", name + ".center"), name + ".center");
    b.size = f.point(f.get(o, "size", name + ".size"), name + ".size");
    if (const json* a = f.find(o, "angle")) b.angle = f.number(*a, name + ".angle");
    if (!(b.size.x() > 0 && b.size.y() > 0)) f.fail(name + ".size", "width and height must be > 0");
    ob.shape = b;
  } else if (kind == "circle") {
    CircleObstacle c;
    c.center = f.point(f.get(o, "center", name + ".center"), name + ".center");
    c.radius = f.number(f.get(o, "radius", name + ".radius"), name + ".radius");
    if (!(c.radius > 0)) f.fail(name + ".radius", "must be > 0");
    ob.shape = c;
  } else if (kind == "polygon") {
    PolygonObstacle p;
    p.vertices = f.points(f.get(o, "points", name + ".points"), name + ".points");
    if (p.vertices.size() < 3) f.fail(name + ".points", "a polygon needs at least 3 points");
    ob.shape = p;
  } else if (kind == "wall") {
    WallObstacle w;
    w.points = f.points(f.get(o, "points", name + ".points"), name + ".points");
    if (const json* c = f.find(o, "closed")) {
      if (!c->is_boolean()) f.fail(name + ".closed", "expected true or false, found " + c->dump());
      w.closed = c->get<bool>();
    }
    if (w.points.size() < 2) f.fail(name + ".points", "a wall needs at least 2 points");
    ob.shape = w;
  } else {
    f.fail(name + ".kind", "expected box, circle, polygon or wall, found '" + kind + "'");
  }
  return ob;
}

void readScenario(const std::string& path, RunInfo& info) {
  const JsonFile f(path);
  const json& r = f.root();
  info.name = f.string(f.get(r, "name", "name"), "name");
  info.controller = f.string(f.get(r, "controller", "controller"), "controller");
  // The formation's meaning: offsets around the leader ("places") or a distance graph
  // ("edges"); folders written before formation_kind existed name only potential or graph.
  std::string kind;
  if (r.contains("formation_kind")) {
    kind = f.string(r.at("formation_kind"), "formation_kind");
  } else if (info.controller == "potential" || info.controller == "graph") {
    kind = info.controller == "potential" ? "places" : "edges";
  }
  if (kind != "places" && kind != "edges") f.fail("formation_kind", "expected places or edges, found '" + kind + "'");
  info.places = kind == "places";
  info.count = f.integer(f.get(r, "count", "count"), "count");
  if (info.count < 1) f.fail("count", "expected at least 1 robot");
  const json& robot = f.get(r, "robot", "robot");
  info.robot_radius = f.number(f.get(robot, "radius", "robot.radius"), "robot.radius");
  if (!(info.robot_radius > 0)) f.fail("robot.radius", "must be > 0");

  const json& obstacles = f.array(f.get(r, "obstacles", "obstacles"), "obstacles");
  for (std::size_t m = 0; m < obstacles.size(); ++m) {
    info.obstacles.push_back(readObstacle(f, obstacles[m], "obstacles[" + std::to_string(m) + "]"));
  }
  const json& leader = f.get(r, "leader", "leader");
  info.leader_path = f.points(f.get(leader, "path", "leader.path"), "leader.path");
  if (info.leader_path.empty()) f.fail("leader.path", "expected at least one point");

  // Links of the final formation: each unordered pair once, in a fixed order (std::set), so
  // that the .dat files are the same bytes for the same folder.
  std::set<std::pair<int, int>> links;
  const json& formation = f.get(r, "formation", "formation");
  auto robotIndex = [&](const json& v, const std::string& name) {
    const int i = f.integer(v, name);
    if (i < 0 || i >= info.count) f.fail(name, "robot index " + std::to_string(i) + " out of range 0.." + std::to_string(info.count - 1));
    return i;
  };
  if (info.places) {
    const json& neighbors = f.array(f.get(formation, "neighbors", "formation.neighbors"), "formation.neighbors");
    if (static_cast<int>(neighbors.size()) != info.count) {
      f.fail("formation.neighbors", "expected one list per robot (" + std::to_string(info.count) + "), found " +
                                        std::to_string(neighbors.size()));
    }
    for (int i = 0; i < info.count; ++i) {
      const std::string name = "formation.neighbors[" + std::to_string(i) + "]";
      const json& list = f.array(neighbors[static_cast<std::size_t>(i)], name);
      for (std::size_t k = 0; k < list.size(); ++k) {
        const int j = robotIndex(list[k], name + "[" + std::to_string(k) + "]");
        if (j != i) links.insert({std::min(i, j), std::max(i, j)});
      }
    }
  } else {
    const json& edges = f.array(f.get(formation, "edges", "formation.edges"), "formation.edges");
    for (std::size_t k = 0; k < edges.size(); ++k) {
      const std::string name = "formation.edges[" + std::to_string(k) + "]";
      const json& e = edges[k];
      if (!e.is_array() || e.size() != 3) f.fail(name, "expected [i, j, distance], found " + e.dump());
      const int i = robotIndex(e[0], name + "[0]");
      const int j = robotIndex(e[1], name + "[1]");
      if (i != j) links.insert({std::min(i, j), std::max(i, j)});
    }
  }
  info.links.assign(links.begin(), links.end());
}

void readMetrics(const std::string& path, RunInfo& info) {
  const JsonFile f(path);
  const json& r = f.root();
  info.convergence_tolerance = f.number(f.get(r, "convergence_tolerance", "convergence_tolerance"), "convergence_tolerance");
  if (info.convergence_tolerance < 0) f.fail("convergence_tolerance", "must be >= 0");
  if (const json* s = f.find(r, "status")) info.status = f.string(*s, "status");
  if (const json* m = f.find(r, "message")) info.message = f.string(*m, "message");
  info.converged_time = f.optionalNumber(r, "converged_time", "converged_time");
  info.min_robot_distance = f.optionalNumber(r, "min_robot_distance", "min_robot_distance");
  if (info.min_robot_distance) {
    info.min_robot_distance_time = f.number(f.get(r, "min_robot_distance_time", "min_robot_distance_time"),
                                            "min_robot_distance_time");
  }
  info.min_obstacle_clearance = f.optionalNumber(r, "min_obstacle_clearance", "min_obstacle_clearance");
  if (info.min_obstacle_clearance) {
    info.min_obstacle_clearance_time = f.number(f.get(r, "min_obstacle_clearance_time", "min_obstacle_clearance_time"),
                                                "min_obstacle_clearance_time");
  }
  info.robot_distance_horizon = f.optionalNumber(r, "robot_distance_horizon", "robot_distance_horizon");
}

std::string shortNumber(double v) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.precision(10);
  s << v;
  return s.str();
}

// trajectory.csv and leader.csv in lock-step: each complete time step of the trajectory is
// matched with the next leader row, then offered to the decimator.
void readTrajectory(const std::string& dir, std::size_t max_samples, RunData& data) {
  const int n = data.info.count;
  PlotCsvReader traj((fs::path(dir) / "trajectory.csv").string(),
                     {"t", "robot", "x", "y", "theta", "v", "omega", "hx", "hy", "F", "T"});
  PlotCsvReader lead((fs::path(dir) / "leader.csv").string(), {"t", "x", "y", "vx", "vy"});
  Decimator<TrajectorySample> decimator(max_samples);
  TrajectorySample cur;
  cur.p_WH.resize(static_cast<std::size_t>(n));
  int expected = 0;  // robot index the next row must have
  bool any = false;
  double prev_t = 0;
  while (traj.next()) {
    const double t = traj.number(0);
    const long long robot = traj.integer(1);
    for (std::size_t i = 2; i < 11; ++i) (void)traj.number(i);  // every field must be a number
    if (robot != expected) {
      traj.fail("expected robot " + std::to_string(expected) + ", found robot " + std::to_string(robot) +
                " (the rows of one time are robots 0.." + std::to_string(n - 1) + " in order; scenario.json has count " +
                std::to_string(n) + ")");
    }
    if (expected == 0) {
      if (any && !(t > prev_t)) {
        traj.fail("time " + shortNumber(t) + " s does not increase (the previous time step is at " + shortNumber(prev_t) + " s)");
      }
      cur.t = t;
    } else if (t != cur.t) {
      traj.fail("time " + shortNumber(t) + " s differs from " + shortNumber(cur.t) + " s of robot 0 of this time step");
    }
    cur.p_WH[static_cast<std::size_t>(robot)] = Vec2(traj.number(7), traj.number(8));
    if (++expected < n) continue;

    // A complete time step: the leader's row of the same time.
    if (!lead.next()) {
      lead.fail("the file ends, but trajectory.csv has a time step at t = " + shortNumber(cur.t) + " s (line " +
                std::to_string(traj.line()) + ")");
    }
    const double lt = lead.number(0);
    for (std::size_t i = 1; i < 5; ++i) (void)lead.number(i);
    if (std::abs(lt - cur.t) > 1e-9 * std::max(1.0, std::abs(cur.t))) {
      lead.fail("time " + shortNumber(lt) + " s does not match the time step t = " + shortNumber(cur.t) +
                " s of trajectory.csv (line " + std::to_string(traj.line()) + ")");
    }
    cur.p_WVL = Vec2(lead.number(1), lead.number(2));
    prev_t = cur.t;
    any = true;
    expected = 0;
    std::optional<TrajectorySample> reuse = decimator.push(std::move(cur));
    cur = reuse ? std::move(*reuse) : TrajectorySample{};
    cur.p_WH.resize(static_cast<std::size_t>(n));
  }
  if (expected != 0) {
    traj.fail("the file ends inside the time step t = " + shortNumber(cur.t) + " s: rows for robots 0.." +
              std::to_string(expected - 1) + " of " + std::to_string(n) + " (robots 0.." + std::to_string(n - 1) + ")");
  }
  if (!any) traj.fail("no data rows after the header");
  if (lead.next()) {
    lead.fail("more rows than trajectory.csv has time steps (" + std::to_string(decimator.count()) + ")");
  }
  data.trajectory_steps = decimator.count();
  data.trajectory = std::move(decimator).finish();
}

void readSeries(const std::string& dir, std::size_t max_samples, RunData& data) {
  // The Procrustes columns (issue 14) are not plotted; a folder of an older formsim, without
  // them, reads as well.
  PlotCsvReader csv((fs::path(dir) / "series.csv").string(),
                    {"t", "formation_error", "shape_error", "min_robot_distance", "min_obstacle_clearance",
                     "procrustes_error", "procrustes_error_mirrored", "procrustes_scale"},
                    5);
  Decimator<SeriesSample> decimator(max_samples);
  bool any = false;
  double prev_t = 0;
  while (csv.next()) {
    SeriesSample s;
    s.t = csv.number(0);
    s.formation_error = csv.number(1);
    s.shape_error = csv.number(2);
    s.min_robot_distance = csv.optionalNumber(3);
    s.min_obstacle_clearance = csv.optionalNumber(4);
    if (any && !(s.t > prev_t)) {
      csv.fail("time " + shortNumber(s.t) + " s does not increase (the previous row is at " + shortNumber(prev_t) + " s)");
    }
    prev_t = s.t;
    any = true;
    decimator.push(std::move(s));
  }
  if (!any) csv.fail("no data rows after the header");
  data.series_rows = decimator.count();
  data.series = std::move(decimator).finish();
}

}  // namespace

RunData readRun(const std::string& dir, std::size_t max_samples) {
  if (max_samples < 2) throw std::invalid_argument("readRun: max_samples must be >= 2 (the first and the last sample)");
  std::error_code ec;
  if (!fs::exists(dir, ec)) throw RunReadError(dir + ": no such run folder");
  if (!fs::is_directory(dir, ec)) throw RunReadError(dir + ": not a folder (expected a run folder written by formsim run)");
  RunData data;
  data.dir = dir;
  readScenario((fs::path(dir) / "scenario.json").string(), data.info);
  readMetrics((fs::path(dir) / "metrics.json").string(), data.info);
  readTrajectory(dir, max_samples, data);
  readSeries(dir, max_samples, data);
  return data;
}

}  // namespace formsim
