#pragma once
// The `formsim` command line as a library entry: tools/cli/main.cpp is only a call to runCli,
// and a program of its own (with its own control laws registered first) can hand over to it
// and get every subcommand.
//
// Exit codes: 0 success, 1 failure while running, 2 bad input (nothing simulated), 3 an
// `expect:` check failed.

namespace formsim {

/// Parses argv, runs the subcommand and returns the process exit code. When a run was stopped
/// by SIGINT or SIGTERM, runCli does not return: once the run's files are written it ends the
/// process by that signal (default action restored, raised), as formsim itself does.
int runCli(int argc, char** argv);

}  // namespace formsim
