#include "scenario/error.hpp"
#include "os/printable.hpp"

#include <utility>


namespace formsim {
namespace {

std::string compose(const std::string& message, const std::string& file, int line, int column,
                    const std::string& key) {
  std::string out = file;
  if (!file.empty() && line > 0) {
    out += ':' + std::to_string(line);
    if (column > 0) out += ':' + std::to_string(column);
  }
  if (!out.empty()) out += ": ";
  if (!key.empty()) out += key + ": ";
  // The file name, the key and the message can all hold user text: a message is shown on a
  // terminal, so everything in it is printable.
  return printable(out + message);
}

}  // namespace

ScenarioError::ScenarioError(std::string message, std::string file, int line, int column,
                             std::string key)
    : std::runtime_error(compose(message, file, line, column, key)),
      detail_(std::move(message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)) {}

}  // namespace formsim
