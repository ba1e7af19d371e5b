#include "cli/sweep_plan.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <set>

#include <yaml-cpp/yaml.h>

namespace formsim {

namespace {

bool validKey(const std::string& key) {
  if (key.empty() || key.front() == '.' || key.back() == '.' || key.find("..") != std::string::npos) return false;
  for (char c : key)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '.') return false;
  return true;
}

bool parseNumber(const std::string& s, double& out) {
  if (s.empty()) return false;
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, out);
  return ec == std::errc() && ptr == end && std::isfinite(out);
}

std::string numberText(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", x);
  return buf;
}

// A YAML value in flow style, as --set parses it: plain scalars as written, quoted ones
// double-quoted (so "1" stays a string), lists as [a, b], maps as {k: v}.
std::string flowText(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Sequence: {
      std::string s = "[";
      for (std::size_t i = 0; i < node.size(); ++i) s += (i ? ", " : "") + flowText(node[i]);
      return s + "]";
    }
    case YAML::NodeType::Map: {
      std::string s = "{";
      bool first = true;
      for (const auto& kv : node) {
        s += (first ? "" : ", ") + flowText(kv.first) + ": " + flowText(kv.second);
        first = false;
      }
      return s + "}";
    }
    case YAML::NodeType::Scalar:
      if (node.Tag() == "!") {  // quoted in the text
        YAML::Emitter out;
        out << YAML::DoubleQuoted << node.Scalar();
        return out.c_str();
      }
      return node.Scalar();
    default:
      return "null";
  }
}

// Folder names: keep the value readable but only of characters safe in any file system.
std::string folderPart(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_' || c == '=') ? c : '_';
  return out;
}

}  // namespace

SweepAxis parseVary(const std::string& text) {
  const std::string usage = "--vary '" + text + "': expected KEY=A:B:STEPS (numbers A, B; STEPS an integer 1..10000) or KEY=V1,V2,... (the items of a YAML list, e.g. false,true or [1, 2],[3, 4])";
  const auto eq = text.find('=');
  if (eq == std::string::npos) throw SweepSyntaxError(usage + " (no '=')");
  SweepAxis axis;
  axis.key = text.substr(0, eq);
  const std::string rhs = text.substr(eq + 1);
  if (!validKey(axis.key))
    throw SweepSyntaxError(usage + " (the key must be a dotted path of letters, digits and _, e.g. controller.k_ob)");
  if (rhs.empty()) throw SweepSyntaxError(usage + " (no values)");
  // A range has no YAML flow indicators or quotes (a map {a: 1} or "x:y" is a list value).
  if (rhs.find(':') != std::string::npos && rhs.find_first_of("[]{}\"',") == std::string::npos) {
    const auto c1 = rhs.find(':'), c2 = rhs.find(':', c1 + 1);
    if (c2 == std::string::npos || rhs.find(':', c2 + 1) != std::string::npos)
      throw SweepSyntaxError(usage + " (a range has exactly three parts A:B:STEPS)");
    double a = 0, b = 0, steps_d = 0;
    if (!parseNumber(rhs.substr(0, c1), a) || !parseNumber(rhs.substr(c1 + 1, c2 - c1 - 1), b))
      throw SweepSyntaxError(usage + " (A and B must be finite numbers)");
    const std::string steps_text = rhs.substr(c2 + 1);
    if (!parseNumber(steps_text, steps_d) || steps_d != std::floor(steps_d) || steps_d < 1 || steps_d > 10000 ||
        steps_text.find_first_not_of("0123456789") != std::string::npos)
      throw SweepSyntaxError(usage + " (STEPS must be an integer 1..10000)");
    const int steps = static_cast<int>(steps_d);
    for (int k = 0; k < steps; ++k)
      axis.values.push_back(numberText(steps == 1 ? a : a + (b - a) * k / (steps - 1)));
    return axis;
  }
  // A list: the text between the brackets of a YAML flow sequence, so that any YAML value is a
  // value, lists and maps included: `false,true` is two values, `[1, 2],[3, 4]` two lists,
  // `[1, 2]` one list, `"a,b",c` two strings.
  YAML::Node list;
  try {
    list = YAML::Load("[" + rhs + "]");
  } catch (const YAML::Exception& e) {
    throw SweepSyntaxError(usage + " (the values are not a YAML list: " + e.msg + ")");
  }
  if (!list.IsSequence() || list.size() == 0) throw SweepSyntaxError(usage + " (no values)");
  for (const YAML::Node& v : list) {
    if (v.IsNull() && v.Tag() != "!" && v.Scalar().empty()) throw SweepSyntaxError(usage + " (an empty value in the list)");
    axis.values.push_back(flowText(v));
  }
  return axis;
}

std::vector<SweepRun> planSweep(const std::vector<SweepAxis>& axes, int seeds) {
  if (seeds < 1) throw SweepSyntaxError("--seeds must be >= 1");
  std::set<std::string> keys;
  std::size_t combos = 1;
  for (const SweepAxis& a : axes) {
    if (!keys.insert(a.key).second) throw SweepSyntaxError("--vary: the key '" + a.key + "' is varied twice");
    if (a.values.empty()) throw SweepSyntaxError("--vary " + a.key + ": no values");
    combos *= a.values.size();
  }
  const std::size_t total = combos * static_cast<std::size_t>(seeds);
  const int width = static_cast<int>(std::to_string(total - 1).size());
  std::vector<SweepRun> runs;
  runs.reserve(total);
  for (std::size_t c = 0; c < combos; ++c) {
    // Mixed-radix digits of c, the first axis most significant.
    std::vector<std::string> values(axes.size());
    std::size_t rest = c;
    for (std::size_t a = axes.size(); a-- > 0;) {
      values[a] = axes[a].values[rest % axes[a].values.size()];
      rest /= axes[a].values.size();
    }
    for (int s = 1; s <= seeds; ++s) {
      SweepRun run;
      run.index = runs.size();
      run.values = values;
      run.seed = static_cast<std::uint64_t>(s);
      std::string idx = std::to_string(run.index);
      run.name = std::string(static_cast<std::size_t>(width) - idx.size(), '0') + idx;
      for (std::size_t a = 0; a < axes.size(); ++a) {
        run.overrides.push_back(axes[a].key + "=" + values[a]);
        run.name += '_';
        run.name += folderPart(run.overrides.back());
      }
      run.name += "_seed";
      run.name += std::to_string(s);
      runs.push_back(std::move(run));
    }
  }
  return runs;
}

std::vector<std::string> runArguments(const std::string& scenario, const SweepRun& run, const std::string& out_dir) {
  std::vector<std::string> args = {"run", scenario, "--seed", std::to_string(run.seed)};
  for (const std::string& o : run.overrides) {
    args.push_back("--set");
    args.push_back(o);
  }
  args.push_back("--quiet");
  args.push_back("--out");
  args.push_back(out_dir);
  return args;
}

std::string shellQuote(const std::string& word) {
  bool safe = !word.empty();
  for (char c : word)
    safe = safe && (std::isalnum(static_cast<unsigned char>(c)) || std::string("_./=:,+-@%").find(c) != std::string::npos);
  if (safe) return word;
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace formsim
