#include "cli/text_file.hpp"

#include "os/read_file.hpp"

namespace formsim {

std::string readTextFile(const std::string& path, std::size_t max_bytes) {
  try {
    return os::readOwnFile(path, max_bytes).value_or("");
  } catch (const os::FileError&) {
    return {};
  }
}

}  // namespace formsim
