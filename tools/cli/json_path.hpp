#pragma once
// Reading a number out of a run's metrics.json by its key path ({"safety", "active_fraction"}),
// for the tables of `formsim sweep` and `formsim challenge`: a run that failed early, or was
// written by another version, may lack the key, and its cell is then empty, not an error.

#include <initializer_list>
#include <optional>

#include <nlohmann/json.hpp>

namespace formsim {

/// The number at `path` below `j`, or nothing when a key is missing or the value is not a
/// number (null included).
inline std::optional<double> numberAt(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* p = &j;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k)) return std::nullopt;
    p = &(*p)[k];
  }
  if (!p->is_number()) return std::nullopt;
  return p->get<double>();
}

}  // namespace formsim
