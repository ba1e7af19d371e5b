#pragma once
// Running a shell command line from a test, as a user at a terminal would, and keeping what it
// printed: the tests of the formsim program's exit codes and messages.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace formsim::test {

struct ShellResult {
  int code;            ///< the exit status; -1 when the shell could not start or was killed by a signal
  std::string output;  ///< stdout and stderr together
};

/// `sh -c "COMMAND 2>&1"`, reading everything it prints.
inline ShellResult shell(const std::string& command) {
  std::FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return {-1, "popen failed"};
  std::string out;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace formsim::test
