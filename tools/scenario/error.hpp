#pragma once
// The error every scenario-loading problem becomes: one message that says where (file,
// line, column, or the --set override), which key, what was expected and what was found.

#include <stdexcept>
#include <string>

namespace formsim {

/// A user-input error in a scenario file or a --set override. what() is the full message:
///   "<file>:<line>:<col>: <dotted.key>: <message>"
/// where <message> is usually "expected <what>, found <what>". line and column are 1-based;
/// a value <= 0 leaves that part out (whole-file problems). For an override, `file` is
/// "--set KEY=VALUE" and line, column are 0. An empty key leaves the key part out.
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string message, std::string file, int line, int column, std::string key);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& key() const { return key_; }
  /// The message without the location and key prefix.
  const std::string& detail() const { return detail_; }

 private:
  std::string detail_, file_;
  int line_ = 0, column_ = 0;
  std::string key_;
};

}  // namespace formsim
