#include "scenario/overrides.hpp"

#include <charconv>

#include "os/printable.hpp"
#include "scenario/error.hpp"
#include "scenario/yaml_scan.hpp"

namespace formsim::scenario_yaml {
namespace {

std::vector<std::string> splitKey(const std::string& key, const std::string& location) {
  std::vector<std::string> segments;
  std::size_t begin = 0;
  while (true) {
    std::size_t dot = key.find('.', begin);
    std::string segment = key.substr(begin, dot == std::string::npos ? std::string::npos : dot - begin);
    if (segment.empty())
      throw ScenarioError("expected KEY=VALUE with KEY a dotted path like controller.k_ob, found key '" + key + "'",
                          location, 0, 0, "");
    segments.push_back(segment);
    if (dot == std::string::npos) break;
    begin = dot + 1;
  }
  // Metric names under expect contain dots themselves: keep them whole.
  if (segments.size() > 2 && segments[0] == "expect") {
    std::string metric = key.substr(segments[0].size() + 1);
    segments = {segments[0], metric};
  }
  return segments;
}

// The list index a segment names in a list of `size` (size itself = append when allowed).
std::size_t listIndex(const std::string& segment, std::size_t size, bool allow_append, const std::string& path,
                      const std::string& location) {
  std::size_t index = 0;
  auto [end, error] = std::from_chars(segment.data(), segment.data() + segment.size(), index);
  bool ok = error == std::errc() && end == segment.data() + segment.size();
  std::size_t limit = allow_append ? size : size - 1;
  if (!ok || size + (allow_append ? 1 : 0) == 0 || index > limit) {
    std::string range = size + (allow_append ? 1 : 0) == 0 ? "none (the list is empty)"
                                                             : "0.." + std::to_string(limit);
    throw ScenarioError("expected a list index in " + range + ", found '" + segment + "'", location, 0, 0, path);
  }
  return index;
}

}  // namespace

void applyOverrides(YAML::Node& root, const std::vector<std::string>& overrides, Source& source) {
  for (const std::string& text : overrides) {
    const std::string location = "--set " + text;
    std::size_t equals = text.find('=');
    if (equals == std::string::npos || equals == 0)
      throw ScenarioError("expected KEY=VALUE, e.g. controller.k_ob=2.0", location, 0, 0, "");
    const std::string key = text.substr(0, equals);
    const std::string value_text = text.substr(equals + 1);
    if (!isValidUtf8(text)) throw ScenarioError("expected KEY=VALUE in UTF-8, found bytes that are not UTF-8", location, 0, 0, "");
    // The same checks as the file's text: no YAML tags.
    scanYamlText(value_text, location, /*is_override=*/true);
    std::vector<std::string> segments = splitKey(key, location);

    YAML::Node value;
    try {
      value = YAML::Load(value_text);
    } catch (const YAML::Exception& e) {
      throw ScenarioError("VALUE is not valid YAML: " + e.msg, location, 0, 0, key);
    }

    // Node handles share the tree: reset() rebinds `cursor`, assignment writes into the tree.
    YAML::Node cursor;
    cursor.reset(root);
    std::string path;
    for (std::size_t k = 0; k < segments.size(); ++k) {
      const std::string& segment = segments[k];
      const bool last = k + 1 == segments.size();
      const std::string child_path = joinPath(path, segment);
      if (cursor.IsNull()) {
        cursor = YAML::Node(YAML::NodeType::Map);  // writes the new map into the tree
        source.recordOverride(path, text);
      }
      if (cursor.IsMap()) {
        if (last) {
          cursor[segment] = value;
        } else {
          YAML::Node child = cursor[segment];
          if (!child.IsDefined() || child.IsNull()) {
            cursor[segment] = YAML::Node(YAML::NodeType::Map);
            source.recordOverride(child_path, text);
          }
          YAML::Node next = cursor[segment];
          cursor.reset(next);
        }
      } else if (cursor.IsSequence()) {
        std::size_t index = listIndex(segment, cursor.size(), last, child_path, location);
        if (last) {
          if (index == cursor.size()) {
            cursor.push_back(value);
          } else {
            cursor[index] = value;
          }
        } else {
          YAML::Node next = cursor[index];
          cursor.reset(next);
        }
      } else {
        throw ScenarioError("cannot set '" + key + "': '" + (path.empty() ? std::string("the scenario") : path) +
                                "' is a single value, not a map or list",
                            location, 0, 0, key);
      }
      path = child_path;
    }
    source.recordOverride(path, text);
  }
}

}  // namespace formsim::scenario_yaml
