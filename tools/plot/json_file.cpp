#include "plot/json_file.hpp"

namespace formsim {

using nlohmann::json;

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

}  // namespace formsim
