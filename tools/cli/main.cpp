// formsim: the command line. The subcommands live one per file beside this one
// (run.cpp, validate.cpp, plot.cpp, reproduce.cpp, sweep.cpp, bench.cpp); app.cpp wires them.
#include "cli/app.hpp"
#include "os/signals.hpp"

int main(int argc, char** argv) {
  // Before anything opens a file: /dev/null onto a closed 0, 1 or 2, and SIGPIPE ignored
  // (docs/security.md, "Signals and streams").
  formsim::os::setUpProcess();
  return formsim::runCli(argc, argv);
}
