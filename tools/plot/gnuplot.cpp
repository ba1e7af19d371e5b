#include "plot/gnuplot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "plot/error.hpp"

extern char** environ;

namespace formsim {

namespace {

constexpr std::size_t kErrorKeep = 2000;  // bytes of gnuplot's stderr kept for the message

bool isExecutableFile(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s.empty() ? "(no error output)" : s;
}

}  // namespace

std::string findGnuplot(const std::string& program) {
  if (program.find('/') != std::string::npos) return isExecutableFile(program) ? program : std::string();
  const char* path = std::getenv("PATH");
  if (path == nullptr) return {};
  std::string_view rest(path);
  for (;;) {
    const auto colon = rest.find(':');
    const std::string_view entry = rest.substr(0, colon);
    const std::filesystem::path folder = entry.empty() ? std::filesystem::path(".") : std::filesystem::path(entry);
    const std::string candidate = (folder / program).string();
    if (isExecutableFile(candidate)) return candidate;
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  return {};
}

void runGnuplot(const std::string& gnuplot_path, const std::string& dir, const std::string& script,
                const std::string& outfile) {
  if (outfile.find('\'') != std::string::npos) throw std::invalid_argument("runGnuplot: output name contains a quote: " + outfile);
  std::vector<std::string> args = {gnuplot_path, "--default-settings", "-e", "outfile='" + outfile + "'", script};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  int err_pipe[2];
  if (::pipe2(err_pipe, O_CLOEXEC) != 0) throw PlotError(std::string("cannot run gnuplot: pipe: ") + std::strerror(errno));
  // posix_spawn rather than fork: safe in a multi-threaded process. The child's working
  // folder is the plots folder, so the script's relative file names resolve there.
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], STDERR_FILENO);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  pid_t pid = -1;
  const int rc = ::posix_spawn(&pid, gnuplot_path.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(err_pipe[1]);
  if (rc != 0) {
    ::close(err_pipe[0]);
    throw PlotError("cannot run " + gnuplot_path + " for " + script + ": " + std::strerror(rc));
  }

  // Read stderr to its end (gnuplot exits and closes it), keeping the tail.
  std::string errors;
  char buf[1024];
  for (;;) {
    const ssize_t r = ::read(err_pipe[0], buf, sizeof buf);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    errors.append(buf, static_cast<std::size_t>(r));
    if (errors.size() > 2 * kErrorKeep) errors.erase(0, errors.size() - kErrorKeep);
  }
  ::close(err_pipe[0]);
  if (errors.size() > kErrorKeep) errors = "..." + errors.substr(errors.size() - kErrorKeep);

  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw PlotError("gnuplot on " + script + ": waitpid: " + std::strerror(errno));
  }
  if (WIFSIGNALED(status)) {
    throw PlotError("gnuplot was killed by signal " + std::to_string(WTERMSIG(status)) + " running " + dir + "/" + script +
                    ": " + trimmed(errors));
  }
  if (WEXITSTATUS(status) != 0) {
    // posix_spawn reports a failed exec of the child as exit status 127.
    throw PlotError("gnuplot failed (exit status " + std::to_string(WEXITSTATUS(status)) + ") running " + dir + "/" +
                    script + ": " + trimmed(errors));
  }
}

}  // namespace formsim
