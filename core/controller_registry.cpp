#include "core/controller_registry.hpp"

#include <algorithm>
#include <charconv>
#include <deque>
#include <cmath>

namespace formsim {

void registerBuiltinControllers();  // builtin_controllers.cpp

namespace {

std::string shortest(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

// A function, not a literal assignment: GCC 12's -Wrestrict misfires on `str = "-"` inlined here.
const std::string& noUnit() {
  static const std::string unit = "-";
  return unit;
}

struct Registry {
  std::deque<ControllerInfo> laws;  // a deque: pointers handed out stay valid
  Registry() {
    // Built-ins registered here, on first use, rather than by static initializers: those are
    // dropped by the linker from a static library when nothing else references their file.
    active = this;
    registerBuiltinControllers();
  }
  static Registry* active;
};
Registry* Registry::active = nullptr;

Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

bool ParamRange::contains(double x) const {
  if (std::isnan(x)) return false;
  if (std::isinf(x)) return allow_inf && x > 0 && hi == std::numeric_limits<double>::infinity();
  if (lo_open ? !(x > lo) : !(x >= lo)) return false;
  if (hi_open ? !(x < hi) : !(x <= hi)) return false;
  return true;
}

std::string ParamRange::describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  std::string s;
  if (has_lo && has_hi) {
    s.append(lo_open ? "(" : "[").append(shortest(lo)).append(", ").append(shortest(hi)).append(hi_open ? ")" : "]");
  } else if (has_lo) {
    s.append(lo_open ? "> " : ">= ").append(shortest(lo));
  } else if (has_hi) {
    s.append(hi_open ? "< " : "<= ").append(shortest(hi));
  } else {
    s.append("any");
  }
  if (allow_inf) s.append(" or inf");
  return s;
}

ParamDecl ParamDecl::number(std::string name, std::string unit, double def, ParamRange range, std::string doc) {
  ParamDecl d;
  d.name = std::move(name);
  d.type = ParamType::Number;
  d.unit = std::move(unit);
  d.default_number = def;
  d.range = range;
  d.doc = std::move(doc);
  return d;
}

ParamDecl ParamDecl::boolean(std::string name, bool def, std::string doc) {
  ParamDecl d;
  d.name = std::move(name);
  d.type = ParamType::Boolean;
  d.unit = noUnit();
  d.default_number = def ? 1.0 : 0.0;
  d.doc = std::move(doc);
  return d;
}

ParamDecl ParamDecl::keyword(std::string name, std::vector<std::string> words, std::string def, std::string doc) {
  ParamDecl d;
  d.name = std::move(name);
  d.type = ParamType::Keyword;
  d.unit = noUnit();
  d.words = std::move(words);
  d.default_word = std::move(def);
  d.doc = std::move(doc);
  return d;
}

std::string ParamDecl::defaultText() const {
  switch (type) {
    case ParamType::Boolean: return default_number != 0.0 ? "true" : "false";
    case ParamType::Keyword: return default_word;
    case ParamType::Number:
      if (std::isinf(default_number) && !inf_word.empty()) return inf_word;
      return std::isinf(default_number) ? ".inf" : shortest(default_number);
  }
  return "";
}

const ParamValues::Value& ParamValues::at(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw std::invalid_argument("controller parameter '" + name + "' is not declared");
  return it->second;
}

ParamValues::Value& ParamValues::set(const std::string& name) { return values_[name]; }

const ParamDecl* ControllerInfo::find(const std::string& param) const {
  for (const ParamDecl& d : params)
    if (d.name == param) return &d;
  return nullptr;
}

ParamValues ControllerInfo::defaults() const {
  ParamValues v;
  for (const ParamDecl& d : params) {
    ParamValues::Value& x = v.values_[d.name];
    x.number = d.default_number;
    x.word = d.default_word;
    x.given = false;
  }
  return v;
}

std::shared_ptr<const Controller> ControllerInfo::build(const ParamValues& values) const {
  for (const ParamDecl& d : params)
    if (!values.has(d.name)) throw std::invalid_argument("controller " + name + ": parameter '" + d.name + "' missing");
  auto law = make(values);
  if (!law) throw std::invalid_argument("controller " + name + ": its factory returned no law");
  return law;
}

std::vector<ParamDecl> avoidRobotsParams(const std::string& gain_unit, double default_gain, const std::string& gain_doc) {
  return {ParamDecl::boolean("avoid_robots.enabled", false, "repel robots nearer than the radius (beyond the thesis)"),
          ParamDecl::number("avoid_robots.radius", "m", 1.5, ParamRange::positive(),
                            "R: robots whose handle point is nearer than this repel"),
          ParamDecl::number("avoid_robots.gain", gain_unit, default_gain, ParamRange::nonNegative(), gain_doc)};
}

AvoidRobots avoidRobots(const ParamValues& v) {
  if (!v.boolean("avoid_robots.enabled")) return {};
  return {v.number("avoid_robots.gain"), v.number("avoid_robots.radius")};
}

void registerController(ControllerInfo info) {
  if (info.name.empty()) throw std::invalid_argument("registerController: empty name");
  if (!info.make) throw std::invalid_argument("registerController: " + info.name + " has no factory");
  for (const ParamDecl& d : info.params) {
    if (d.name.empty() || d.name == "type")
      throw std::invalid_argument("registerController: " + info.name + " declares a parameter named '" + d.name + "'");
    if (d.type == ParamType::Number && !d.range.contains(d.default_number))
      throw std::invalid_argument("registerController: " + info.name + "." + d.name + " default outside its range");
    if (d.type == ParamType::Keyword && std::find(d.words.begin(), d.words.end(), d.default_word) == d.words.end())
      throw std::invalid_argument("registerController: " + info.name + "." + d.name + " default is not one of its words");
  }
  if (info.param_noun.empty()) info.param_noun = "a parameter of controller " + info.name;
  Registry& r = Registry::active ? *Registry::active : registry();
  for (ControllerInfo& existing : r.laws)
    if (existing.name == info.name) {
      existing = std::move(info);
      return;
    }
  r.laws.push_back(std::move(info));
}

const ControllerInfo* findController(const std::string& name) {
  for (const ControllerInfo& law : registry().laws)
    if (law.name == name) return &law;
  return nullptr;
}

std::vector<const ControllerInfo*> registeredControllers() {
  std::vector<const ControllerInfo*> out;
  for (const ControllerInfo& law : registry().laws) out.push_back(&law);
  return out;
}

}  // namespace formsim
