#include "plot/json_file.hpp"

#include <locale>
#include <sstream>

namespace formsim {

using nlohmann::json;

std::vector<std::pair<int, int>> readFormationLinks(const JsonFile& f, const json& formation, bool places, int count) {
  auto robotIndex = [&](const json& v, const std::string& name) {
    const int i = f.integer(v, name);
    if (i < 0 || i >= count) f.fail(name, "robot index " + std::to_string(i) + " out of range 0.." + std::to_string(count - 1));
    return i;
  };
  std::vector<std::pair<int, int>> links;
  if (places) {
    const json& neighbors = f.array(f.get(formation, "neighbors", "formation.neighbors"), "formation.neighbors");
    if (static_cast<int>(neighbors.size()) != count) {
      f.fail("formation.neighbors", "expected one list per robot (" + std::to_string(count) + "), found " +
                                        std::to_string(neighbors.size()));
    }
    for (int i = 0; i < count; ++i) {
      const std::string name = "formation.neighbors[" + std::to_string(i) + "]";
      const json& list = f.array(neighbors[static_cast<std::size_t>(i)], name);
      for (std::size_t k = 0; k < list.size(); ++k) links.emplace_back(i, robotIndex(list[k], name + "[" + std::to_string(k) + "]"));
    }
  } else {
    const json& edges = f.array(f.get(formation, "edges", "formation.edges"), "formation.edges");
    for (std::size_t k = 0; k < edges.size(); ++k) {
      const std::string name = "formation.edges[" + std::to_string(k) + "]";
      const json& e = edges[k];
      if (!e.is_array() || e.size() != 3) f.fail(name, "expected [i, j, distance], found " + shownJson(e));
      links.emplace_back(robotIndex(e[0], name + "[0]"), robotIndex(e[1], name + "[1]"));
    }
  }
  return links;
}

std::string shortNumber(double v) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.precision(10);
  s << v;
  return s.str();
}

Obstacle readObstacle(const JsonFile& f, const json& o, const std::string& name) {
  if (!o.is_object()) f.fail(name, "expected an object, found " + shownJson(o));
  Obstacle ob;
  if (const json* n = f.find(o, "name")) ob.name = shownName(f.string(*n, name + ".name"));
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
    const json& points = f.array(f.get(o, "points", name + ".points"), name + ".points");
    // The size first: a million points are refused before any of them is read.
    if (points.size() < 3 || points.size() > kMaxRunPolygonVertices)
      f.fail(name + ".points", "expected a polygon of 3 to " + std::to_string(kMaxRunPolygonVertices) +
                                   " points (the scenario format's), found " + std::to_string(points.size()));
    p.vertices = f.points(points, name + ".points");
    ob.shape = p;
  } else if (kind == "wall") {
    WallObstacle w;
    w.points = f.points(f.get(o, "points", name + ".points"), name + ".points");
    if (const json* c = f.find(o, "closed")) {
      if (!c->is_boolean()) f.fail(name + ".closed", "expected true or false, found " + shownJson(*c));
      w.closed = c->get<bool>();
    }
    if (w.points.size() < 2) f.fail(name + ".points", "a wall needs at least 2 points");
    ob.shape = w;
  } else {
    f.fail(name + ".kind", "expected box, circle, polygon or wall, found '" + kind + "'");
  }
  return ob;
}

}  // namespace formsim
