#include "scenario/yaml.hpp"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <sstream>
#include <unordered_set>

#include "scenario/error.hpp"

namespace formsim::scenario_yaml {
namespace {

bool isPlain(const YAML::Node& node) { return node.Tag() != "!"; }

bool isDigits(const std::string& s, std::size_t from, std::size_t to) {
  if (from >= to) return false;
  for (std::size_t k = from; k < to; ++k)
    if (s[k] < '0' || s[k] > '9') return false;
  return true;
}

// YAML 1.2 core schema: [-+]? [0-9]+
bool isIntegerText(const std::string& s) {
  std::size_t start = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
  return isDigits(s, start, s.size());
}

bool isInfText(const std::string& s) {
  std::string t = s;
  if (!t.empty() && (t[0] == '-' || t[0] == '+')) t.erase(0, 1);
  return t == ".inf" || t == ".Inf" || t == ".INF";
}

bool isNanText(const std::string& s) { return s == ".nan" || s == ".NaN" || s == ".NAN"; }

// YAML 1.2 core schema float: [-+]? ( \. [0-9]+ | [0-9]+ ( \. [0-9]* )? ) ( [eE] [-+]? [0-9]+ )?
bool isFloatText(const std::string& s) {
  std::size_t k = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
  std::size_t int_begin = k;
  while (k < s.size() && s[k] >= '0' && s[k] <= '9') ++k;
  bool int_digits = k > int_begin;
  bool frac_digits = false;
  if (k < s.size() && s[k] == '.') {
    ++k;
    std::size_t frac_begin = k;
    while (k < s.size() && s[k] >= '0' && s[k] <= '9') ++k;
    frac_digits = k > frac_begin;
  }
  if (!int_digits && !frac_digits) return false;
  if (k < s.size() && (s[k] == 'e' || s[k] == 'E')) {
    ++k;
    std::size_t exp_begin = (k < s.size() && (s[k] == '-' || s[k] == '+')) ? k + 1 : k;
    if (!isDigits(s, exp_begin, s.size())) return false;
    k = s.size();
  }
  return k == s.size();
}

bool isNumberText(const std::string& s) { return isFloatText(s) || isInfText(s) || isNanText(s); }

bool isBoolText(const std::string& s) {
  return s == "true" || s == "True" || s == "TRUE" || s == "false" || s == "False" || s == "FALSE";
}


std::string lower(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

std::string joinWords(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t k = 0; k < words.size(); ++k) out += (k ? ", " : "") + words[k];
  return out;
}

}  // namespace

std::string numberText(double x) {
  if (std::isnan(x)) return ".nan";
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  std::ostringstream out;
  out.precision(10);
  out << x;
  return out.str();
}

// ---------------------------------------------------------------------------- Source

void Source::recordOverride(const std::string& path, const std::string& text) {
  std::erase_if(overrides_, [&](const auto& entry) {
    return entry.first == path || entry.first.starts_with(path + ".");
  });
  overrides_.emplace_back(path, text);
}

const std::string* Source::overrideFor(const std::string& path) const {
  const std::string* best = nullptr;
  std::size_t best_length = 0;
  for (const auto& [prefix, text] : overrides_) {
    bool covers = path == prefix || path.starts_with(prefix + ".");
    if (covers && (best == nullptr || prefix.size() >= best_length)) {
      best = &text;
      best_length = prefix.size();
    }
  }
  return best;
}

void Source::fail(const std::string& path, const YAML::Mark& mark, const std::string& message) const {
  if (const std::string* text = overrideFor(path)) throw ScenarioError(message, "--set " + *text, 0, 0, path);
  int line = mark.line >= 0 ? mark.line + 1 : 0;
  int column = mark.column >= 0 && line > 0 ? mark.column + 1 : 0;
  throw ScenarioError(message, file_, line, column, path);
}

std::string Source::where(const std::string& path, const YAML::Mark& mark) const {
  if (const std::string* text = overrideFor(path)) return "--set " + *text;
  if (mark.line < 0) return file_;
  return file_ + ":" + std::to_string(mark.line + 1);
}

// ----------------------------------------------------------------------------- Range

bool Range::contains(double x) const {
  if (std::isnan(x)) return false;
  if (std::isinf(x) && !(allow_inf && x > 0 && hi == std::numeric_limits<double>::infinity())) return false;
  if (lo_open ? !(x > lo) : !(x >= lo)) return false;
  if (std::isinf(x)) return true;
  return hi_open ? x < hi : x <= hi;
}

std::string Range::describe() const {
  bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  std::string out;
  if (has_lo && has_hi) {
    out = "a number in " + std::string(lo_open ? "(" : "[") + numberText(lo) + ", " + numberText(hi) +
          (hi_open ? ")" : "]");
  } else if (has_lo) {
    out = std::string(allow_inf ? "a number " : "a finite number ") + (lo_open ? "> " : ">= ") + numberText(lo);
  } else if (has_hi) {
    out = std::string("a finite number ") + (hi_open ? "< " : "<= ") + numberText(hi);
  } else {
    out = allow_inf ? "a number" : "a finite number";
  }
  if (allow_inf) out += " or .inf";
  return out;
}

// ----------------------------------------------------------------------- suggestions

int editDistance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      int above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::optional<std::string> nearest(const std::string& word, const std::vector<std::string>& candidates,
                                   int max_distance) {
  std::optional<std::string> best;
  int best_distance = max_distance + 1;
  for (const std::string& candidate : candidates) {
    int d = editDistance(lower(word), lower(candidate));
    // A one-letter word is "near" every other one-letter word: only suggest real fixes.
    if (d < best_distance && d < static_cast<int>(std::max(word.size(), candidate.size()))) {
      best = candidate;
      best_distance = d;
    }
  }
  return best;
}

std::string joinPath(const std::string& parent, const std::string& child) {
  return parent.empty() ? child : parent + "." + child;
}

// ----------------------------------------------------------------------------- Value

bool Value::isWord(const std::string& word) const {
  return node_.IsScalar() && isPlain(node_) && node_.Scalar() == word;
}

std::string Value::describe() const {
  if (!node_.IsDefined() || node_.IsNull()) return "null";
  if (node_.IsMap()) return node_.size() == 0 ? "an empty map" : "a map";
  if (node_.IsSequence()) {
    if (node_.size() == 0) return "an empty list";
    return "a list of " + std::to_string(node_.size());
  }
  std::string s = node_.Scalar();
  if (isPlain(node_) && (isNumberText(s) || isBoolText(s))) return s;
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return "string '" + s + "'";
}

void Value::fail(const std::string& message) const { source_->fail(path_, mark_, message); }

void Value::expected(const std::string& what) const { fail("expected " + what + ", found " + describe()); }

double Value::number(const Range& range, const std::string& what_override) const {
  const std::string what = what_override.empty() ? range.describe() : what_override;
  if (!node_.IsScalar() || !isPlain(node_)) expected(what);
  const std::string& s = node_.Scalar();
  double x;
  if (isNanText(s)) {
    x = std::numeric_limits<double>::quiet_NaN();
  } else if (isInfText(s)) {
    x = s[0] == '-' ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  } else if (isFloatText(s)) {
    x = std::strtod(s.c_str(), nullptr);  // overflow gives ±HUGE_VAL = ±inf: rejected below
  } else {
    expected(what);
  }
  if (!range.contains(x)) expected(what);
  return x;
}

long long Value::integer(long long lo, long long hi) const {
  std::string what;
  constexpr long long kMin = std::numeric_limits<long long>::min();
  constexpr long long kMax = std::numeric_limits<long long>::max();
  if (lo != kMin && hi != kMax) {
    what = "an integer in " + std::to_string(lo) + ".." + std::to_string(hi);
  } else if (lo != kMin) {
    what = "an integer >= " + std::to_string(lo);
  } else if (hi != kMax) {
    what = "an integer <= " + std::to_string(hi);
  } else {
    what = "an integer";
  }
  if (!node_.IsScalar() || !isPlain(node_) || !isIntegerText(node_.Scalar())) expected(what);
  const std::string& s = node_.Scalar();
  const char* begin = s.data() + (s[0] == '+' ? 1 : 0);
  long long x = 0;
  auto [end, error] = std::from_chars(begin, s.data() + s.size(), x);
  if (error != std::errc() || end != s.data() + s.size() || x < lo || x > hi) expected(what);
  return x;
}

std::uint64_t Value::unsignedInteger() const {
  const std::string what = "an integer in 0..18446744073709551615";
  if (!node_.IsScalar() || !isPlain(node_) || !isIntegerText(node_.Scalar())) expected(what);
  const std::string& s = node_.Scalar();
  if (s[0] == '-') expected(what);
  const char* begin = s.data() + (s[0] == '+' ? 1 : 0);
  std::uint64_t x = 0;
  auto [end, error] = std::from_chars(begin, s.data() + s.size(), x);
  if (error != std::errc() || end != s.data() + s.size()) expected(what);
  return x;
}

bool Value::boolean() const {
  if (!node_.IsScalar() || !isPlain(node_) || !isBoolText(node_.Scalar())) expected("true or false");
  return node_.Scalar()[0] == 't' || node_.Scalar()[0] == 'T';
}

std::string Value::text() const {
  if (!node_.IsScalar()) expected("a string");
  return node_.Scalar();
}

std::string Value::keyword(const std::vector<std::string>& allowed) const {
  std::string what = "one of " + joinWords(allowed);
  if (!node_.IsScalar() || !isPlain(node_)) expected(what);
  const std::string& s = node_.Scalar();
  if (std::find(allowed.begin(), allowed.end(), s) != allowed.end()) return s;
  std::string message = "expected " + what + ", found " + describe();
  if (auto suggestion = nearest(s, allowed)) message += "; did you mean '" + *suggestion + "'?";
  fail(message);
}

std::vector<Value> Value::list(std::size_t min, std::size_t max) const {
  std::string what = "a list";
  if (min == max) {
    what = "a list of " + std::to_string(min);
  } else if (max != std::numeric_limits<std::size_t>::max()) {
    what = "a list of " + std::to_string(min) + " to " + std::to_string(max);
  } else if (min > 0) {
    what = "a list of at least " + std::to_string(min);
  }
  if (!node_.IsSequence() || node_.size() < min || node_.size() > max) expected(what);
  std::vector<Value> items;
  items.reserve(node_.size());
  std::size_t index = 0;
  for (const YAML::Node& item : node_) {
    // A null element's own mark points past it; the list's position is the useful one.
    YAML::Mark mark = item.IsNull() ? mark_ : item.Mark();
    items.emplace_back(*source_, item, joinPath(path_, std::to_string(index)), mark);
    ++index;
  }
  return items;
}

Vec2 Value::point() const {
  if (!node_.IsSequence() || node_.size() != 2) expected("a point [x, y]");
  auto items = list(2, 2);
  return Vec2(items[0].number(coordinateRange()), items[1].number(coordinateRange()));
}

MapReader Value::map(std::vector<std::string> allowed) const { return MapReader(*this, std::move(allowed)); }

// ------------------------------------------------------------------------- MapReader

std::vector<std::pair<std::string, Value>> Value::entries() const {
  std::vector<std::pair<std::string, Value>> out;
  if (!node_.IsDefined() || node_.IsNull()) return out;  // `sim:` with nothing: all defaults
  if (!node_.IsMap()) expected("a map");
  std::unordered_set<std::string> seen;
  seen.reserve(node_.size());
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const YAML::Node key_node = it->first;
    const YAML::Node value_node = it->second;
    if (!key_node.IsScalar()) Value(*source_, key_node, path_, key_node.Mark()).expected("a key name");
    const std::string key = key_node.Scalar();
    const std::string path = joinPath(path_, key);
    // A hash set: linear in the number of keys (a 100k-key map is checked in milliseconds).
    if (!seen.insert(key).second) source_->fail(path, key_node.Mark(), "duplicate key '" + key + "'");
    // A null value's own mark points at the next token; the key's position is the useful one.
    YAML::Mark mark = value_node.IsNull() ? key_node.Mark() : value_node.Mark();
    out.emplace_back(key, Value(*source_, value_node, path, mark));
  }
  return out;
}

MapReader::MapReader(const Value& self, std::vector<std::string> allowed)
    : self_(self), allowed_(std::move(allowed)) {
  for (auto& [key, value] : self_.entries()) {
    if (std::find(allowed_.begin(), allowed_.end(), key) == allowed_.end()) {
      std::string where = self_.path().empty() ? "at the top level" : "in " + self_.path();
      std::string message = "unknown key '" + key + "' " + where;
      if (auto suggestion = nearest(key, allowed_)) {
        message += "; did you mean '" + *suggestion + "'?";
      } else {
        message += " (allowed: " + joinWords(allowed_) + ")";
      }
      // Point at the key itself, not at its value.
      YAML::Mark key_mark = value.mark();
      for (auto it = self_.node().begin(); it != self_.node().end(); ++it) {
        const YAML::Node key_node = it->first;
        if (key_node.IsScalar() && key_node.Scalar() == key) key_mark = key_node.Mark();
      }
      self_.source().fail(value.path(), key_mark, message);
    }
    entries_.push_back({key, value});
  }
}

const MapReader::Entry* MapReader::entry(const std::string& key) const {
  for (const Entry& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}

bool MapReader::has(const std::string& key) const {
  assert(std::find(allowed_.begin(), allowed_.end(), key) != allowed_.end() && "key not declared allowed");
  return entry(key) != nullptr;
}

std::optional<Value> MapReader::find(const std::string& key) const {
  assert(std::find(allowed_.begin(), allowed_.end(), key) != allowed_.end() && "key not declared allowed");
  if (const Entry* e = entry(key)) return e->value;
  return std::nullopt;
}

Value MapReader::require(const std::string& key) const {
  if (auto value = find(key)) return *value;
  std::string where = self_.path().empty() ? "at the top level" : "in " + self_.path();
  self_.source().fail(joinPath(self_.path(), key), self_.mark(), "missing required key '" + key + "' " + where);
}

std::vector<std::string> MapReader::keys() const {
  std::vector<std::string> out;
  for (const Entry& e : entries_) out.push_back(e.key);
  return out;
}

double MapReader::number(const std::string& key, double fallback, const Range& range) const {
  auto value = find(key);
  return value ? value->number(range) : fallback;
}

long long MapReader::integer(const std::string& key, long long fallback, long long lo, long long hi) const {
  auto value = find(key);
  return value ? value->integer(lo, hi) : fallback;
}

bool MapReader::boolean(const std::string& key, bool fallback) const {
  auto value = find(key);
  return value ? value->boolean() : fallback;
}

void MapReader::exclusive(const std::string& a, const std::string& b) const {
  if (has(a) && has(b)) find(b)->fail("give '" + a + "' or '" + b + "', not both");
}

void MapReader::notUsed(const std::string& key, const std::string& reason) const {
  auto value = find(key);
  assert(value && "notUsed of an absent key");
  value->fail("'" + key + "' is not used " + reason);
}

std::optional<double> MapReader::angle(const std::string& key, const std::string& key_deg,
                                       const Range& range_rad) const {
  exclusive(key, key_deg);
  if (auto value = find(key)) return value->number(range_rad);
  if (auto value = find(key_deg)) {
    constexpr double kDeg = 180.0 / std::numbers::pi;
    Range range_deg = range_rad;
    range_deg.lo *= kDeg;
    range_deg.hi *= kDeg;
    return value->number(range_deg) / kDeg;
  }
  return std::nullopt;
}

}  // namespace formsim::scenario_yaml
