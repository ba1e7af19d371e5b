#pragma once
// The one way formsim starts another program (ffmpeg, gnuplot, the sweep's workers, bench's
// measuring child): posix_spawn with the arguments as a vector, never a shell, so no argument
// is ever parsed as shell text. docs/security.md lists every program and how its arguments
// are made.

#include <sys/types.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace formsim::os {

/// A program that could not be started (names the program and the reason).
struct SpawnError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The program's absolute path: `name` itself when it contains a '/' (made absolute against
/// the current folder), else the first executable regular file of that name in the folders
/// of PATH (an empty entry is the current folder). Empty when there is none. The one PATH
/// search of formsim.
std::string findProgram(const std::string& name);

/// What one of the child's standard streams is connected to.
struct Stream {
  enum Kind { kInherit, kNull, kPipe, kFd };
  Kind kind = kInherit;
  int fd = -1;  ///< kFd: a descriptor of the parent, given to the child (the parent keeps it)
  static Stream inherit() { return {}; }
  static Stream null() { return {kNull, -1}; }
  static Stream pipe() { return {kPipe, -1}; }
  static Stream file(int fd) { return {kFd, fd}; }
};

struct SpawnOptions {
  Stream in = Stream::null();  ///< stdin: /dev/null unless asked otherwise
  Stream out = Stream::inherit();
  Stream err = Stream::inherit();
  /// More descriptors for the child: {parent fd, child fd}, child fd >= 3.
  std::vector<std::pair<int, int>> extra_fds;
  /// The child's working folder, as a descriptor of an open folder (-1: this process's).
  int cwd_fd = -1;
  /// Start the child in a process group of its own, so that a Ctrl-C to the terminal's
  /// foreground group reaches formsim only, and formsim decides how the child ends.
  bool own_process_group = false;
};

/// A started child. Descriptors of the pipes asked for are O_CLOEXEC in this process. The
/// child starts with the default dispositions of SIGPIPE, SIGINT and SIGTERM and an empty
/// signal mask, whatever formsim set for itself.
class Child {
 public:
  Child() = default;
  Child(Child&& o) noexcept { *this = std::move(o); }
  Child& operator=(Child&& o) noexcept;
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  /// Closes the pipes and waits for the child if it was not waited for.
  ~Child();

  pid_t pid() const { return pid_; }
  int stdinFd() const { return in_; }
  int stdoutFd() const { return out_; }
  int stderrFd() const { return err_; }
  void closeStdin();
  void closeStdout();
  void closeStderr();

  /// Waits for the child to end (EINTR retried); returns its wait status (<sys/wait.h>).
  /// Calling it again returns the same status.
  int wait();
  /// The wait status when the child has ended, nullopt while it runs (does not block).
  std::optional<int> tryWait();
  /// Sends `sig` to the child (to its whole group when it has its own); nothing after it ended.
  void kill(int sig);
  /// Records that the child was reaped elsewhere (e.g. by waitAny) with this status.
  void reaped(int status);
  bool running() const { return pid_ > 0 && !status_; }

 private:
  void finish();  // closes the pipes, waits if not yet waited for, forgets the child
  friend Child spawn(const std::string&, const std::vector<std::string>&, const SpawnOptions&);
  pid_t pid_ = -1;
  int in_ = -1, out_ = -1, err_ = -1;
  bool own_group_ = false;
  std::optional<int> status_;
};

/// Starts `program` (a path, as findProgram gives; no PATH search here) with argv (argv[0]
/// included). Throws SpawnError naming the program when it cannot be started.
Child spawn(const std::string& program, const std::vector<std::string>& argv, const SpawnOptions& options = {});

/// Waits for any child of this process (EINTR retried): {pid, wait status}, or {-1, errno}.
std::pair<pid_t, int> waitAny();

/// "exit status N" or "killed by signal N (NAME)".
std::string describeStatus(int wait_status);

/// 0 for a clean exit, the exit status, or 128 + the signal (as a shell reports it).
int exitCode(int wait_status);

/// Reads fd to its end (EINTR retried), keeping the last `keep` bytes ("..." before a cut).
std::string readTail(int fd, std::size_t keep);

/// As readTail, but waiting in poll() in 100 ms slices and checking stopSignal() between
/// them (os/signals.hpp): nothing when a stop was requested before the end of the stream, so
/// a child that writes nothing for a long time never holds formsim past a Ctrl-C.
std::optional<std::string> readTailUnlessStopped(int fd, std::size_t keep);

/// Waits for the child to end, checking stopSignal() every 20 ms: its wait status, or nothing
/// when a stop was requested first (the child is then still running; kill it or wait).
std::optional<int> waitUnlessStopped(Child& child);

}  // namespace formsim::os
