// `formsim controllers [--markdown]`: the registered control laws and their parameters, from
// their declarations (core/controller_registry.hpp). With --markdown, the tables of
// docs/scenario-format.md's controller section (a test checks that the two are the same).
#include <cstdio>
#include <memory>
#include <string>

#include "cli/subcommands.hpp"
#include "core/controller_registry.hpp"

namespace formsim::cli {
namespace {

std::string typeText(const ParamDecl& d) {
  switch (d.type) {
    case ParamType::Boolean: return "boolean";
    case ParamType::Keyword: return "keyword";
    case ParamType::Number: return "number";
  }
  return "";
}

std::string allowedText(const ParamDecl& d) {
  switch (d.type) {
    case ParamType::Boolean: return "true, false";
    case ParamType::Keyword: {
      std::string s;
      for (std::size_t k = 0; k < d.words.size(); ++k) s += (k ? ", " : "") + d.words[k];
      return s;
    }
    case ParamType::Number:
      return d.range.describe() + (d.inf_word.empty() ? "" : " or " + d.inf_word);
  }
  return "";
}

void printText(const ControllerInfo& law) {
  std::printf("%s: %s\n", law.name.c_str(), law.summary.c_str());
  std::printf("  %-22s %-8s %-8s %-9s %-18s %s\n", "parameter", "type", "unit", "default", "allowed", "meaning");
  for (const ParamDecl& d : law.params)
    std::printf("  %-22s %-8s %-8s %-9s %-18s %s\n", d.name.c_str(), typeText(d).c_str(), d.unit.c_str(),
                d.defaultText().c_str(), allowedText(d).c_str(), d.doc.c_str());
}

void printMarkdown(const ControllerInfo& law) {
  std::printf("### `type: %s`\n\n%s.\n\n", law.name.c_str(), law.summary.c_str());
  std::printf("| key | meaning | unit | default | allowed |\n| --- | --- | --- | --- | --- |\n");
  for (const ParamDecl& d : law.params)
    std::printf("| `%s` | %s | %s | `%s` | %s |\n", d.name.c_str(), d.doc.c_str(), d.unit.c_str(),
                d.defaultText().c_str(), allowedText(d).c_str());
}

}  // namespace

Subcommand addControllersCommand(CLI::App& app) {
  auto markdown = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("controllers", "list the registered control laws and their parameters");
  cmd->add_flag("--markdown", *markdown, "print the tables of docs/scenario-format.md instead");
  return {cmd, [markdown] {
            bool first = true;
            for (const ControllerInfo* law : registeredControllers()) {
              if (!first) std::printf("\n");
              first = false;
              if (*markdown) printMarkdown(*law);
              else printText(*law);
            }
            return 0;
          },
          "formsim controllers --markdown"};
}

}  // namespace formsim::cli
