#pragma once
// Checked access to a parsed scenario YAML tree (internal to the loader).
//
// Every read goes through a Value (a node plus its dotted path and position in the file) or
// a MapReader (a map whose keys were checked against the allowed set when it was opened), so
// any problem becomes a ScenarioError naming the position, the key, what was expected and
// what was found. Paths use dots for map keys and list indices alike ("leader.path.1"),
// which is also the syntax of --set overrides.
//
// Scalars are typed by the YAML 1.2 core schema, not by yaml-cpp's lenient conversions:
// a quoted scalar is always a string, `yes`/`on` are strings, `2.0` is not an integer.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/types.hpp"

namespace formsim::scenario_yaml {

/// Where the document came from, and which of its paths --set overrides replaced (errors
/// there name the override instead of a file position).
class Source {
 public:
  explicit Source(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }

  /// `path` (dotted) now holds the value given by the override text "KEY=VALUE". Overrides
  /// recorded earlier for `path` or paths below it are forgotten: they were replaced.
  void recordOverride(const std::string& path, const std::string& text);

  /// The override text that produced the value at `path`: the one recorded for the longest
  /// prefix of `path` (at a dot boundary), or nullptr.
  const std::string* overrideFor(const std::string& path) const;

  /// Throws the ScenarioError for `path`: at "--set KEY=VALUE" when an override produced it,
  /// else at file:line:col of `mark` (left out when the mark is unknown).
  [[noreturn]] void fail(const std::string& path, const YAML::Mark& mark,
                         const std::string& message) const;

  /// "file:line" (or "--set KEY=VALUE") for messages produced later, e.g. by expectations.
  std::string where(const std::string& path, const YAML::Mark& mark) const;

 private:
  std::string file_;
  std::vector<std::pair<std::string, std::string>> overrides_;  // (path, "KEY=VALUE")
};

/// The bounds of a real-valued key, for checking and for the "expected" text.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;    ///< lo itself excluded
  bool hi_open = false;    ///< hi itself excluded
  bool allow_inf = false;  ///< +.inf accepted as a value (an "unlimited" setting)

  static Range finite() { return {}; }
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false, false}; }
  static Range nonNegative() { return {0.0, std::numeric_limits<double>::infinity(), false, false, false}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false, false}; }
  static Range open(double lo, double hi) { return {lo, hi, true, true, false}; }
  static Range leftOpen(double lo, double hi) { return {lo, hi, true, false, false}; }

  bool contains(double x) const;
  /// E.g. "a finite number > 0", "a number in (0, 1]", "a number > 0 or .inf".
  std::string describe() const;
};

/// The largest |x| or |y| of any point of a scenario [m]: Box2D's single-precision bodies keep
/// about 1 cm resolution out to 1e5 m; beyond it positions are meaningless (and grid indices of
/// the start sampler would overflow).
inline constexpr double kWorldLimit = 1e5;

/// A coordinate of a point: a finite number in [−kWorldLimit, kWorldLimit].
inline Range coordinateRange() { return Range::closed(-kWorldLimit, kWorldLimit); }

/// The largest |theta| of a heading given in a scenario [rad] (about 159 turns): Box2D keeps a
/// body's angle in single precision, where 1e3 rad still resolves 6e-5 rad; a heading of 1e300
/// would become inf there and stop the run. Written headings, and random headings' fixed value.
inline constexpr double kMaxHeading = 1e3;
inline Range headingRange() { return Range::closed(-kMaxHeading, kMaxHeading); }

/// A number as messages show it: shortest round-trip-ish form ("0.2", "1e-09", ".inf").
std::string numberText(double x);

/// Levenshtein distance, for "did you mean" suggestions.
int editDistance(const std::string& a, const std::string& b);

/// The candidate nearest to `word` (compared case-insensitively) if within max_distance
/// edits; ties go to the earlier candidate.
std::optional<std::string> nearest(const std::string& word, const std::vector<std::string>& candidates,
                                   int max_distance = 2);

/// "a.b" from "a" and "b"; just "b" when parent is empty (the top level).
std::string joinPath(const std::string& parent, const std::string& child);

class MapReader;

/// One node of the tree with its dotted path and position.
class Value {
 public:
  Value(const Source& source, YAML::Node node, std::string path, YAML::Mark mark)
      : source_(&source), node_(std::move(node)), path_(std::move(path)), mark_(mark) {}

  const Source& source() const { return *source_; }
  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  const YAML::Mark& mark() const { return mark_; }

  bool isNull() const { return node_.IsNull(); }
  bool isMap() const { return node_.IsMap(); }
  bool isList() const { return node_.IsSequence(); }
  bool isScalar() const { return node_.IsScalar(); }
  /// A plain (unquoted) scalar spelled exactly `word`.
  bool isWord(const std::string& word) const;

  /// What was found, for messages: "a map", "a list of 3", "null", "string 'abc'", "-1".
  std::string describe() const;

  [[noreturn]] void fail(const std::string& message) const;
  /// Fails with "expected <what>, found <describe()>".
  [[noreturn]] void expected(const std::string& what) const;

  /// A real number within `range` (NaN, .inf where not allowed, strings, ... fail).
  /// `what` replaces range.describe() in the message when given.
  double number(const Range& range = Range::finite(), const std::string& what = "") const;
  /// A decimal integer in [lo, hi].
  long long integer(long long lo = std::numeric_limits<long long>::min(),
                    long long hi = std::numeric_limits<long long>::max()) const;
  /// A decimal integer in [0, 2^64 − 1].
  std::uint64_t unsignedInteger() const;
  bool boolean() const;
  /// Any non-null scalar, as written.
  std::string text() const;
  /// One of `allowed` (plain scalars), with a suggestion when misspelt.
  std::string keyword(const std::vector<std::string>& allowed) const;
  /// The elements of a list (paths "<path>.0", ...), with min <= size <= max.
  std::vector<Value> list(std::size_t min = 0,
                          std::size_t max = std::numeric_limits<std::size_t>::max()) const;
  /// A point [x, y] of finite numbers [m].
  Vec2 point() const;
  /// A map whose keys must all be in `allowed` (null counts as an empty map).
  MapReader map(std::vector<std::string> allowed) const;
  /// The (key, value) pairs of a map with any keys (null counts as an empty map): each key a
  /// scalar, none repeated. Paths "<path>.<key>".
  std::vector<std::pair<std::string, Value>> entries() const;

 private:
  const Source* source_;
  YAML::Node node_;
  std::string path_;
  YAML::Mark mark_;
};

/// A map whose keys were checked on opening: each a scalar, none repeated, all in the
/// allowed set (else an "unknown key" error with the nearest allowed key suggested).
class MapReader {
 public:
  MapReader(const Value& self, std::vector<std::string> allowed);

  const Value& self() const { return self_; }
  bool has(const std::string& key) const;
  std::optional<Value> find(const std::string& key) const;
  /// The value of a required key; fails at the map when it is missing.
  Value require(const std::string& key) const;
  /// The keys present, in document order.
  std::vector<std::string> keys() const;

  double number(const std::string& key, double fallback, const Range& range) const;
  long long integer(const std::string& key, long long fallback, long long lo, long long hi) const;
  bool boolean(const std::string& key, bool fallback) const;
  /// Fails when both keys are present ("give a or b, not both").
  void exclusive(const std::string& a, const std::string& b) const;
  /// Fails at `key` (which must be present) saying it is not used in this context.
  [[noreturn]] void notUsed(const std::string& key, const std::string& reason) const;
  /// An angle [rad] from `key` (radians) or `key_deg` (degrees), at most one of them given.
  std::optional<double> angle(const std::string& key, const std::string& key_deg,
                              const Range& range_rad = Range::finite()) const;

 private:
  struct Entry {
    std::string key;
    Value value;
  };
  const Entry* entry(const std::string& key) const;

  Value self_;
  std::vector<std::string> allowed_;
  std::vector<Entry> entries_;
};

}  // namespace formsim::scenario_yaml
