// formsim_completion: prints the bash completion script of formsim (cli/application.hpp) on
// stdout. Run at build time; not installed.
#include <cstdio>

#include "cli/application.hpp"

int main() {
  const auto application = formsim::cli::makeApplication();
  std::fputs(formsim::cli::bashCompletion(*application).c_str(), stdout);
  return std::fflush(stdout) == 0 ? 0 : 1;
}
