#pragma once
// Reading the JSON files of a run folder (scenario.json, metrics.json) with messages that name
// the file and the key ("DIR/scenario.json: 'formation.offsets': expected ..."), as
// RunReadError (plot/error.hpp). Used by `formsim plot` and `formsim render`.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/geometry.hpp"
#include "core/types.hpp"
#include "plot/error.hpp"

namespace formsim {

// A parsed JSON file and typed access with messages "PATH: 'formation.offsets': ...".
class JsonFile {
 public:
  using json = nlohmann::json;
  explicit JsonFile(std::string path) : path_(std::move(path)) {
    std::error_code ec;
    namespace fs = std::filesystem;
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

/// The formation links of scenario.json's "formation" object, in file order: every entry of
/// every neighbour set when `places` (formation.neighbors, one list per robot), else every
/// edge's pair (formation.edges, [i, j, distance]). Self-links and repeats are kept; an index
/// outside 0..count-1 is the file's error.
std::vector<std::pair<int, int>> readFormationLinks(const JsonFile& f, const nlohmann::json& formation, bool places,
                                                    int count);

/// A time or value for a message: up to 10 significant digits, "C" locale ("12.5", not "12,5").
std::string shortNumber(double v);

/// One obstacle of scenario.json's "obstacles" (tools/sim/run_spec_json.hpp); `name` is its
/// key path in messages ("obstacles[3]").
Obstacle readObstacle(const JsonFile& f, const nlohmann::json& o, const std::string& name);

}  // namespace formsim
