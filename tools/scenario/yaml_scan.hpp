#pragma once
// The checks made on the YAML text itself, before it becomes a tree (internal to the loader):
// one pass of yaml-cpp's event parser, linear in the text (an alias is one event, however
// much it would expand to in a tree), that rejects
//   - YAML tags (`!!str 5`, `!!float "1"`, `!custom x`): a value means what it looks like;
//     docs/scenario-format.md, "Strict typing";
//   - scalars (values and keys) that are not well-formed UTF-8;
//   - more than a few documents (see requireFewDocuments in yaml_scan.cpp);
//   - maps and lists nested deeper than kMaxYamlNesting (yaml-cpp's own guard says only
//     "bad file", with no place).
// Errors are ScenarioErrors at file:line:col of the offending value (or at the --set
// override that holds it).

#include <string>

namespace formsim::scenario_yaml {

/// The deepest nesting of maps and lists a scenario text may have (the deepest key of the
/// format, e.g. formation.neighbors.3.0 or obstacles.0.wall.points.2.0, is 5 levels down).
inline constexpr int kMaxYamlNesting = 64;

/// `where` names the text in messages: the file name, or "--set KEY=VALUE" for an override's
/// value (then no line and column are given). Throws ScenarioError; YAML syntax errors are
/// left to the parse that follows (this pass stops quietly at them).
void scanYamlText(const std::string& text, const std::string& where, bool is_override);

}  // namespace formsim::scenario_yaml
