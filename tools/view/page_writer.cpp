#include "view/page_writer.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <type_traits>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

namespace formsim::view {

namespace {

using nlohmann::json;

static_assert(std::endian::native == std::endian::little, "the page's typed arrays are little-endian");

template <class T>
std::string_view bytesOf(const std::vector<T>& v) {
  static_assert(std::is_arithmetic_v<T>);
  return {reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T)};
}

json vec(const Vec2& v) { return json::array({v.x(), v.y()}); }

json obstacleJson(const Obstacle& o) {
  json e = std::visit(
      [](const auto& s) -> json {
        using T = std::decay_t<decltype(s)>;
        json pts = json::array();
        if constexpr (std::is_same_v<T, BoxObstacle>) {
          return {{"kind", "box"}, {"center", vec(s.center)}, {"size", vec(s.size)}, {"angle", s.angle}};
        } else if constexpr (std::is_same_v<T, CircleObstacle>) {
          return {{"kind", "circle"}, {"center", vec(s.center)}, {"radius", s.radius}};
        } else if constexpr (std::is_same_v<T, PolygonObstacle>) {
          for (const Vec2& p : s.vertices) pts.push_back(vec(p));
          return {{"kind", "polygon"}, {"points", pts}};
        } else {
          for (const Vec2& p : s.points) pts.push_back(vec(p));
          return {{"kind", "wall"}, {"points", pts}, {"closed", s.closed}};
        }
      },
      o.shape);
  e["name"] = o.name;
  return e;
}

json quantizer(const Quantizer& q) { return {{"offset", q.offset}, {"scale", q.scale}}; }

json optionalNumber(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

json metaJson(const ViewData& d) {
  const RunInfo& info = d.info;
  json m;
  m["format"] = "formsim-view-1";
  m["name"] = info.name;
  m["controller"] = info.controller;
  m["places"] = info.places;
  m["count"] = info.count;
  m["radius"] = info.robot_radius;
  m["handle_length"] = d.handle_length;
  m["dt"] = d.dt;
  m["trajectory_every"] = d.trajectory_every;
  m["trail_seconds"] = d.trail_seconds;
  m["leader_frame"] = d.leader_frame;
  m["status"] = info.status;
  m["message"] = info.message;
  m["convergence_tolerance"] = info.convergence_tolerance;
  m["converged_time"] = optionalNumber(info.converged_time);
  m["min_robot_distance"] = optionalNumber(info.min_robot_distance);
  m["min_robot_distance_time"] = info.min_robot_distance_time;
  m["min_obstacle_clearance"] = optionalNumber(info.min_obstacle_clearance);
  m["min_obstacle_clearance_time"] = info.min_obstacle_clearance_time;
  json obstacles = json::array();
  for (const Obstacle& o : info.obstacles) obstacles.push_back(obstacleJson(o));
  m["obstacles"] = obstacles;
  json path = json::array();
  for (const Vec2& p : info.leader_path) path.push_back(vec(p));
  m["leader_path"] = path;
  json links = json::array();
  for (const auto& [a, b] : info.links) links.push_back(json::array({a, b}));
  m["links"] = links;
  json offsets = json::array();
  for (const Vec2& o : d.offsets) offsets.push_back(vec(o));
  m["offsets"] = offsets;
  // places.csv: [t, robot, place] (from t on, robot holds place; links join places).
  json place_changes = json::array();
  for (const PlaceChange& c : d.place_changes) place_changes.push_back(json::array({c.t, c.robot, c.place}));
  m["place_changes"] = place_changes;
  json contacts = json::array();
  for (const Contact& c : d.contacts) contacts.push_back(json::array({c.t, c.robot_robot ? 0 : 1, c.a, c.b}));
  m["contacts"] = contacts;  // [t, kind (0 robot–robot, 1 robot–obstacle), a, b]
  m["bounds"] = {d.lo.x(), d.lo.y(), d.hi.x(), d.hi.y()};
  m["quant"] = {{"x", quantizer(d.qx)}, {"y", quantizer(d.qy)}, {"theta", quantizer(d.qtheta)},
                {"v", quantizer(d.qv)}, {"omega", quantizer(d.qomega)}};
  m["recorded_steps"] = d.recorded_steps;
  m["kept_steps"] = d.times.size();
  m["series_rows"] = d.series_rows;
  m["kept_series"] = d.series.size() / 5;
  auto layer = [](const PointLayer& l) {
    return json{{"recorded", l.recorded}, {"rows", l.rows}, {"stride", l.stride}, {"kept", l.robot.size()}};
  };
  m["sensed"] = layer(d.sensed);
  m["rays"] = layer(d.rays);
  return m;
}

/// JSON text that is safe inside <script>: '<' (the only character that could end the
/// element or open a comment) appears only within JSON strings, where \u003c means the same.
std::string scriptSafeJson(const json& j) {
  const std::string text = j.dump(-1, ' ', /*ensure_ascii=*/true);
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '<') out += "\\u003c";
    else out += c;
  }
  return out;
}

std::string htmlEscape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

/// The template with each {{name}} replaced by its value; the values are not scanned again
/// (a scenario named "{{css}}" stays that text).
std::string fill(std::string_view tmpl, const std::vector<std::pair<std::string_view, std::string_view>>& values) {
  std::string out;
  std::size_t at = 0;
  while (true) {
    const std::size_t open = tmpl.find("{{", at);
    if (open == std::string_view::npos) break;
    const std::size_t close = tmpl.find("}}", open);
    if (close == std::string_view::npos) break;
    const std::string_view name = tmpl.substr(open + 2, close - open - 2);
    const auto it = std::find_if(values.begin(), values.end(), [&](const auto& v) { return v.first == name; });
    if (it == values.end()) throw std::logic_error("view page template: unknown {{" + std::string(name) + "}}");
    out.append(tmpl.substr(at, open - at));
    out.append(it->second);
    at = close + 2;
  }
  out.append(tmpl.substr(at));
  return out;
}

std::string blob(const char* id, std::string_view bytes) {
  return std::string("<script type=\"application/octet-stream\" id=\"") + id + "\">" + base64(bytes) + "</script>\n";
}

}  // namespace

std::string base64(std::string_view bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  const auto byte = [&](std::size_t k) { return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[k])); };
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = byte(i) << 16 | byte(i + 1) << 8 | byte(i + 2);
    for (int s = 18; s >= 0; s -= 6) out += kAlphabet[(v >> s) & 63];
  }
  if (const std::size_t rest = bytes.size() - i; rest > 0) {
    const std::uint32_t v = byte(i) << 16 | (rest == 2 ? byte(i + 1) << 8 : 0);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += rest == 2 ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string pageHtml(const ViewData& d) {
  std::string data = "<script type=\"application/json\" id=\"formsim-meta\">" + scriptSafeJson(metaJson(d)) + "</script>\n";
  data += blob("formsim-times", bytesOf(d.times));
  data += blob("formsim-poses", bytesOf(d.poses));
  data += blob("formsim-leader", bytesOf(d.leader));
  data += blob("formsim-series", bytesOf(d.series));
  for (const auto& [name, layer] : {std::pair{"sensed", &d.sensed}, std::pair{"rays", &d.rays}}) {
    if (!layer->recorded) continue;
    data += blob((std::string("formsim-") + name + "-start").c_str(), bytesOf(layer->start));
    data += blob((std::string("formsim-") + name + "-xy").c_str(), bytesOf(layer->xy));
    data += blob((std::string("formsim-") + name + "-robot").c_str(), bytesOf(layer->robot));
  }
  const std::string title = htmlEscape(d.info.name);
  return fill(assets::htmlTemplate(), {{"title", title}, {"css", assets::css()}, {"data", data}, {"js", assets::js()}});
}

}  // namespace formsim::view
