#include "cli/text_file.hpp"

#include <fstream>
#include <sstream>

namespace formsim {

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace formsim
