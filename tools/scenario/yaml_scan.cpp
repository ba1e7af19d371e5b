#include "scenario/yaml_scan.hpp"

#include <cstdio>
#include <sstream>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/parser.h>

#include "os/printable.hpp"
#include "scenario/error.hpp"

namespace formsim::scenario_yaml {
namespace {

/// A tag as the user wrote it: yaml-cpp resolves `!!x` to "tag:yaml.org,2002:x".
std::string tagAsWritten(const std::string& tag) {
  const std::string core = "tag:yaml.org,2002:";
  if (tag.rfind(core, 0) == 0) return "!!" + tag.substr(core.size());
  return tag;
}

class Scanner : public YAML::EventHandler {
 public:
  Scanner(const std::string& where, bool is_override) : where_(where), is_override_(is_override) {}

  void OnDocumentStart(const YAML::Mark& mark) override { mark_ = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t, const std::string& value) override {
    checkTag(mark, tag);
    if (!isValidUtf8(value)) {
      std::string shown = value.size() > 40 ? value.substr(0, 37) + "..." : value;
      fail(mark, "expected text in UTF-8, found bytes that are not UTF-8 in '" + shown + "'");
    }
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    checkTag(mark, tag);
    enter(mark);
  }
  void OnSequenceEnd() override { --depth_; }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t, YAML::EmitterStyle::value) override {
    checkTag(mark, tag);
    enter(mark);
  }
  void OnMapEnd() override { --depth_; }

  const YAML::Mark& documentMark() const { return mark_; }

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& message) const {
    if (is_override_) throw ScenarioError(message, where_, 0, 0, "");
    throw ScenarioError(message, where_, mark.line >= 0 ? mark.line + 1 : 0, mark.column >= 0 ? mark.column + 1 : 0,
                        "");
  }

 private:
  // "?" is an untagged plain node, "!" a quoted scalar (YAML's non-specific tags); anything
  // else was written by the user.
  void checkTag(const YAML::Mark& mark, const std::string& tag) const {
    if (tag.empty() || tag == "?" || tag == "!") return;
    fail(mark, "YAML tags are not accepted, found '" + tagAsWritten(tag) +
                   "': write the value without a tag (quote it to make it a string)");
  }

  // A map or list opened at `mark`, inside depth_ others: refused past kMaxYamlNesting, at
  // its place, before yaml-cpp's own recursion guard ends the parse with "bad file".
  void enter(const YAML::Mark& mark) {
    if (++depth_ > kMaxYamlNesting)
      fail(mark, "maps and lists are nested more than " + std::to_string(kMaxYamlNesting) +
                     " deep here (the limit of a scenario file; a scenario needs fewer than 10 levels)");
  }

  std::string where_;
  bool is_override_;
  int depth_ = 0;
  YAML::Mark mark_ = YAML::Mark::null_mark();
};

}  // namespace

void scanYamlText(const std::string& text, const std::string& where, bool is_override) {
  // YAML's character set (YAML 1.2, c-printable) has no C0 control but tab, line feed and
  // carriage return, and no DEL. yaml-cpp 0.7 passes them through, and a NUL inside a plain
  // scalar even changes how the rest of it is read: refuse them at their place, before parsing.
  for (std::size_t k = 0, line = 1, column = 1; k < text.size(); ++k) {
    const unsigned char c = static_cast<unsigned char>(text[k]);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F) {
      char code[64];
      std::snprintf(code, sizeof code, "U+%04X (write it as \"\\x%02X\" in a double-quoted string)",
                    static_cast<unsigned>(c), static_cast<unsigned>(c));
      const std::string message = std::string("a control character is not allowed in YAML text, found ") + code;
      if (is_override) throw ScenarioError(message, where, 0, 0, "");
      throw ScenarioError(message, where, static_cast<int>(line), static_cast<int>(column), "");
    }
    if (c == '\n') {
      ++line;
      column = 1;
    } else if ((c & 0xC0u) != 0x80u) {
      ++column;  // columns count characters, not the continuation bytes of UTF-8
    }
  }
  // yaml-cpp 0.7's LoadAll never returns on some malformed input (a ',' outside any flow
  // collection, e.g. a file starting ", [3]]": it yields an endless stream of null documents
  // and grows memory; yaml-cpp issue 1040, fixed upstream by PR 1319, Debian 12 ships 0.7).
  // Found by tests/fuzz. A scenario has one document; the multi-document error needs a few.
  constexpr int kDocumentLimit = 64;
  std::istringstream in(text);
  YAML::Parser parser(in);
  Scanner scanner(where, is_override);
  try {
    for (int n = 0; parser.HandleNextDocument(scanner);) {
      if (++n > kDocumentLimit)
        scanner.fail(scanner.documentMark(), "YAML syntax error: no value parses here (a ',' outside [ ] or { }?)");
      // A --set value is one YAML value: a second document ("---") would be dropped unread.
      if (is_override && n > 1)
        scanner.fail(scanner.documentMark(), "VALUE holds more than one YAML document (a line '---'): give one value");
    }
  } catch (const YAML::Exception&) {
    // A syntax error: the tree parse that follows reports it with its position.
  }
}

}  // namespace formsim::scenario_yaml
