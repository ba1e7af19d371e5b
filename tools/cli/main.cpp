// formsim: the command line. The subcommands live one per file beside this one
// (run.cpp, validate.cpp, plot.cpp, reproduce.cpp, sweep.cpp, bench.cpp); app.cpp wires them.
#include "cli/app.hpp"

int main(int argc, char** argv) { return formsim::runCli(argc, argv); }
