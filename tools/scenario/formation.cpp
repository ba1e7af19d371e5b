// `formation:` — offsets, neighbour sets J_i and graph edges (docs/scenario-format.md,
// "formation"; docs/model.md §2 for J_i, §3 for the formation graph and rigidity).

#include <map>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "core/rigidity.hpp"
#include "core/shapes.hpp"
#include "scenario/sections.hpp"

namespace formsim::scenario_yaml {
namespace {

/// Why `neighbors: rigid` (and shape offsets' default neighbours) stop at a count.
std::string rigidNeighborsLimitText(int count) {
  return "a rigid neighbour graph is made for at most " + std::to_string(kMaxRigidNeighborsRobots) +
         " robots, found " + std::to_string(count) + " (each pair is tested against the rows kept so far: O(n^3))";
}

const std::vector<std::string> kShapes = {"diamond", "line", "triangle", "circle", "v",
                                          "square",  "grid", "offsets"};

ShapeKind shapeKind(const std::string& name) {
  if (name == "diamond") return ShapeKind::Diamond;
  if (name == "line") return ShapeKind::Line;
  if (name == "triangle") return ShapeKind::Triangle;
  if (name == "circle") return ShapeKind::Circle;
  if (name == "v") return ShapeKind::V;
  if (name == "square") return ShapeKind::Square;
  return ShapeKind::Grid;
}

// Which shapes use each parameter key (for "not used by" messages).
const std::vector<std::pair<std::string, std::vector<std::string>>> kShapeKeys = {
    {"spacing", {"diamond", "line", "triangle", "circle", "v", "square", "grid"}},
    {"radius", {"circle"}},
    {"angle", {"v"}},
    {"angle_deg", {"v"}},
    {"columns", {"grid"}},
    {"column", {"line"}},
};

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t k = 0; k < names.size(); ++k) out += (k ? ", " : "") + names[k];
  return out;
}

std::vector<Vec2> readOffsets(const Value& value, int count) {
  if (!value.isList() || static_cast<int>(value.node().size()) != count)
    value.expected("a list of " + std::to_string(count) + " offsets [x, y] (one per robot, robots.count)");
  std::vector<Vec2> offsets;
  for (const Value& item : value.list()) offsets.push_back(item.point());
  return offsets;
}

std::vector<std::vector<int>> readNeighbors(const Value& value, int count) {
  if (!value.isList() || static_cast<int>(value.node().size()) != count)
    value.expected("a list of " + std::to_string(count) +
                   " neighbour lists (one per robot, robots.count), or one of shape, rigid, none");
  std::vector<std::vector<int>> neighbors;
  int i = 0;
  for (const Value& list : value.list()) {
    if (!list.isList()) list.expected("the list J_" + std::to_string(i) + " of robot " + std::to_string(i) + "'s neighbours");
    std::vector<int> set;
    for (const Value& item : list.list()) {
      int j = static_cast<int>(item.integer(0, count - 1));
      if (j == i) item.fail("robot " + std::to_string(i) + " lists itself as a neighbour (a self-loop)");
      for (int earlier : set)
        if (earlier == j) item.fail("robot " + std::to_string(i) + " lists robot " + std::to_string(j) + " twice");
      set.push_back(j);
    }
    neighbors.push_back(std::move(set));
    ++i;
  }
  return neighbors;
}

std::vector<Edge> readEdges(const Value& value, const std::vector<Vec2>& offsets) {
  const int count = static_cast<int>(offsets.size());
  if (!value.isList()) value.expected("a list of edges [i, j] or [i, j, distance]");
  std::vector<Edge> edges;
  std::map<std::pair<int, int>, std::size_t> seen;  // (i, j) -> index of its first edge
  for (const Value& item : value.list()) {
    if (!item.isList() || item.node().size() < 2 || item.node().size() > 3)
      item.expected("an edge [i, j] or [i, j, distance]");
    auto parts = item.list();
    Edge edge;
    edge.i = static_cast<int>(parts[0].integer(0, count - 1));
    edge.j = static_cast<int>(parts[1].integer(0, count - 1));
    if (edge.i == edge.j) item.fail("robot " + std::to_string(edge.i) + " aligned to itself (a self-loop)");
    auto [it, inserted] = seen.emplace(std::make_pair(edge.i, edge.j), edges.size());
    if (!inserted)
      item.fail("duplicate edge [" + std::to_string(edge.i) + ", " + std::to_string(edge.j) + "] (first as edge " +
                std::to_string(it->second) + ")");
    if (parts.size() == 3) {
      // At most the diagonal of the world (two points within ±kWorldLimit).
      edge.distance = parts[2].number(Range::leftOpen(0.0, 2.0 * std::sqrt(2.0) * kWorldLimit));
    } else {
      edge.distance = (offsets[edge.i] - offsets[edge.j]).norm();
      if (!(edge.distance > 0.0))
        item.fail("the offsets of robots " + std::to_string(edge.i) + " and " + std::to_string(edge.j) +
                  " coincide, so the distance cannot be derived: give it as [i, j, distance]");
    }
    edges.push_back(edge);
  }
  return edges;
}

// Default edges, one per entry of J_i with d_ij = ‖o_i − o_j‖ (edgesFromFormation), with a
// message naming the pair when two neighbours' offsets coincide.
std::vector<Edge> edgesFromNeighbors(const Formation& formation, const Value& where) {
  for (std::size_t i = 0; i < formation.neighbors.size(); ++i)
    for (int j : formation.neighbors[i])
      if (!((formation.offsets[i] - formation.offsets[j]).norm() > 0.0))
        where.fail("the offsets of neighbours " + std::to_string(i) + " and " + std::to_string(j) +
                   " coincide: the graph controller needs a distance d_ij > 0; give formation.edges");
  return edgesFromFormation(formation);
}

}  // namespace

FormationSpec readFormation(const Value& section, int count, const ControllerSpec& controller,
                            std::vector<std::string>& warnings) {
  MapReader map = section.map({"shape", "spacing", "radius", "angle", "angle_deg", "columns", "column", "offsets",
                               "neighbors", "edges", "frame"});
  FormationSpec spec;
  Value shape_value = map.require("shape");
  spec.shape = shape_value.keyword(kShapes);
  const bool explicit_offsets = map.has("offsets");
  if (spec.shape == "offsets" && !explicit_offsets) map.require("offsets");

  // Shape parameters apply to the named shape they belong to, and not when the offsets
  // are given explicitly (they would have no effect).
  for (const auto& [key, shapes] : kShapeKeys) {
    if (!map.has(key)) continue;
    if (explicit_offsets) map.notUsed(key, "when offsets are given");
    bool used = false;
    for (const std::string& s : shapes) used = used || s == spec.shape;
    if (!used) map.notUsed(key, "by shape " + spec.shape + " (used by: " + joinNames(shapes) + ")");
  }

  if (explicit_offsets) {
    spec.formation.offsets = readOffsets(*map.find("offsets"), count);
    if (spec.shape == "offsets") {
      // No shape to take neighbours from: a minimally rigid graph, shortest pairs first, unless
      // `neighbors` says otherwise (read below; then this costly default is not made).
      if (map.has("neighbors")) {
        spec.formation.neighbors.assign(static_cast<std::size_t>(count), {});
      } else {
        if (count > kMaxRigidNeighborsRobots)
          map.find("offsets")->fail(rigidNeighborsLimitText(count) + ": give formation.neighbors (lists, or none)");
        spec.formation.neighbors = rigidNeighbors(spec.formation.offsets);
      }
    } else {
      spec.formation.neighbors = defaultNeighbors(spec.formation.offsets, shapeKind(spec.shape));
    }
  } else {
    ShapeParams params;
    params.kind = shapeKind(spec.shape);
    params.count = count;
    map.exclusive("spacing", "radius");
    params.spacing = map.number("spacing", params.spacing, Range::positive());
    params.radius = map.number("radius", params.radius, Range::positive());
    if (auto angle = map.angle("angle", "angle_deg", Range::open(0.0, std::numbers::pi / 2))) params.v_angle = *angle;
    params.columns = static_cast<int>(map.integer("columns", params.columns, 1, count));
    params.column = map.boolean("column", params.column);
    try {
      spec.formation = makeShape(params);
    } catch (const std::invalid_argument& e) {
      shape_value.fail("shape " + spec.shape + " cannot hold robots.count = " + std::to_string(count) + ": " +
                       e.what());
    }
    // The offsets are derived from spacing or radius: each must be a point of the world, as
    // a written offset is (a spacing of 1e300 would make every error and metric overflow).
    double reach = 0.0;
    for (const Vec2& o : spec.formation.offsets) reach = std::max(reach, o.cwiseAbs().maxCoeff());
    if (!(reach <= kWorldLimit)) {
      const std::optional<Value> where = map.find(map.has("radius") ? "radius" : map.has("spacing") ? "spacing" : "shape");
      const std::string why = "the " + spec.shape + " formation's offsets reach " + numberText(reach) +
                 " m from the leader, beyond the world's limit of " + numberText(kWorldLimit) +
                 " m: choose a smaller spacing or radius";
      if (where) where->fail(why);
      section.fail(why);
    }
  }

  if (auto value = map.find("neighbors")) {
    if (value->isWord("rigid")) {
      if (count > kMaxRigidNeighborsRobots)
        value->fail(rigidNeighborsLimitText(count) + ": give neighbour lists, or edges with the graph law");
      spec.formation.neighbors = rigidNeighbors(spec.formation.offsets);
    } else if (value->isWord("none")) {
      // One empty J_i per robot: the runner indexes J_i for every robot.
      spec.formation.neighbors.assign(static_cast<std::size_t>(count), {});
    } else if (value->isWord("shape")) {
      if (spec.shape == "offsets") value->fail("shape offsets has no default neighbours: use rigid, none or lists");
    } else {
      spec.formation.neighbors = readNeighbors(*value, count);
    }
  }
  try {
    validateFormation(spec.formation);
  } catch (const std::invalid_argument& e) {
    section.fail(e.what());  // already checked entry by entry; core's rule is the backstop
  }

  if (auto value = map.find("frame"))
    spec.frame = value->keyword({"world", "leader"}) == "leader" ? OffsetFrame::Leader : OffsetFrame::World;

  if (controller.formation == FormationKind::Edges) {
    if (auto value = map.find("edges")) {
      spec.edges = readEdges(*value, spec.formation.offsets);
    } else {
      spec.edges = edgesFromNeighbors(spec.formation, map.find("neighbors").value_or(section));
    }
    try {
      makeFormationGraph(count, spec.edges);
    } catch (const std::invalid_argument& e) {
      section.fail(e.what());
    }
    // A unique shape needs 2n − 3 independent distance constraints (docs/model.md §3).
    RigidityReport rigidity = checkRigidity(spec.formation.offsets, spec.edges);
    if (!rigidity.checked)
      warnings.push_back("the formation graph's rigidity is not checked above " +
                         std::to_string(kMaxRigidityCheckRobots) + " robots (" + std::to_string(count) +
                         " here: the rank of its rigidity matrix is a dense O(n^3) computation)");
    else if (!rigidity.rigid)
      warnings.push_back("formation graph is not rigid: " + std::to_string(rigidity.missing) + " of the " +
                         std::to_string(rigidity.required) +
                         " independent distance constraints (2n−3) are missing; the graph controller may "
                         "settle in a distorted shape");
  } else if (map.has("edges")) {
    map.notUsed("edges", "by controller type " + controller.type + " (it aligns to J_i = neighbors)");
  }
  return spec;
}

}  // namespace formsim::scenario_yaml
