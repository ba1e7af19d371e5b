#include "os/process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include "os/signals.hpp"

extern char** environ;

namespace formsim::os {

namespace {

/// errno as a message that names the resource a limit ran out of (ulimit -n, -v, -u), not the
/// bare strerror ("Invalid argument", "Resource temporarily unavailable").
std::string resourceText(int err) {
  struct rlimit files {};
  ::getrlimit(RLIMIT_NOFILE, &files);
  switch (err) {
    case EMFILE:
    case ENFILE:
    case EINVAL:
      return std::string(std::strerror(err)) + ": no descriptor free (open files limit, ulimit -n: " +
             (files.rlim_cur == RLIM_INFINITY ? std::string("unlimited") : std::to_string(files.rlim_cur)) + ")";
    case ENOMEM:
    case EAGAIN:
      return std::string(std::strerror(err)) +
             ": out of memory or processes for a new process (limits: ulimit -v, ulimit -u)";
    default:
      return std::strerror(err);
  }
}

bool isExecutableFile(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

std::string currentFolder() {
  std::string buf(4096, '\0');
  while (::getcwd(buf.data(), buf.size()) == nullptr) {
    if (errno != ERANGE) return ".";
    buf.resize(buf.size() * 2);
  }
  return buf.c_str();
}

std::string absoluteOf(const std::string& p) { return p.empty() || p[0] == '/' ? p : currentFolder() + "/" + p; }

void closeFd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

// Closes the descriptors of a spawn that failed halfway.
struct FdList {
  std::vector<int> fds;
  ~FdList() {
    for (int fd : fds) ::close(fd);
  }
  int add(int fd) {
    fds.push_back(fd);
    return fd;
  }
};

}  // namespace

std::string findProgram(const std::string& name) {
  if (name.empty()) return {};
  if (name.find('/') != std::string::npos) return isExecutableFile(name) ? absoluteOf(name) : std::string();
  const char* path = std::getenv("PATH");
  if (path == nullptr) return {};
  std::string_view rest(path);
  for (;;) {
    const auto colon = rest.find(':');
    const std::string_view entry = rest.substr(0, colon);
    const std::string candidate = (entry.empty() ? std::string(".") : std::string(entry)) + "/" + name;
    if (isExecutableFile(candidate)) return absoluteOf(candidate);
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  return {};
}

Child& Child::operator=(Child&& o) noexcept {
  if (this != &o) {
    finish();
    pid_ = std::exchange(o.pid_, -1);
    in_ = std::exchange(o.in_, -1);
    out_ = std::exchange(o.out_, -1);
    err_ = std::exchange(o.err_, -1);
    own_group_ = o.own_group_;
    status_ = std::exchange(o.status_, std::nullopt);
  }
  return *this;
}

Child::~Child() { finish(); }

void Child::finish() {
  closeFd(in_);
  closeFd(out_);
  closeFd(err_);
  if (pid_ > 0 && !status_) wait();
  pid_ = -1;
  status_.reset();
}

void Child::closeStdin() { closeFd(in_); }
void Child::closeStdout() { closeFd(out_); }
void Child::closeStderr() { closeFd(err_); }

int Child::wait() {
  if (status_) return *status_;
  if (pid_ <= 0) return 0;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0) {
    if (errno != EINTR) {
      status_ = 0x7f00;  // not ours any more (reaped elsewhere): report exit status 127
      return *status_;
    }
  }
  status_ = status;
  return status;
}

std::optional<int> Child::tryWait() {
  if (status_ || pid_ <= 0) return status_ ? status_ : std::optional<int>(0);
  int status = 0;
  pid_t r;
  do {
    r = ::waitpid(pid_, &status, WNOHANG);
  } while (r < 0 && errno == EINTR);
  if (r == 0) return std::nullopt;
  status_ = r < 0 ? 0x7f00 : status;
  return status_;
}

void Child::kill(int sig) {
  if (pid_ <= 0 || status_) return;
  ::kill(own_group_ ? -pid_ : pid_, sig);
}

void Child::reaped(int status) { status_ = status; }

Child spawn(const std::string& program, const std::vector<std::string>& argv, const SpawnOptions& options) {
  if (argv.empty()) throw SpawnError("cannot start " + program + ": no argv[0]");
  std::vector<std::string> args = argv;
  std::vector<char*> cargv;
  for (std::string& a : args) cargv.push_back(a.data());
  cargv.push_back(nullptr);

  FdList temp;        // closed on return: the child's ends and the high copies
  FdList ours;        // the parent's pipe ends, released into the Child on success
  std::vector<std::pair<int, int>> maps;  // {source fd in this process, fd in the child}
  int parent_end[3] = {-1, -1, -1};
  const Stream streams[3] = {options.in, options.out, options.err};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  struct ActionsGuard {
    posix_spawn_file_actions_t* a;
    ~ActionsGuard() { posix_spawn_file_actions_destroy(a); }
  } actions_guard{&actions};

  // Every descriptor handed over is first copied above every number the child gets (0..2 and
  // the extra ones; O_CLOEXEC), so that no dup2 of one mapping overwrites the source of
  // another, and dup2 always changes the number (which is what clears O_CLOEXEC on the child's
  // copy). Above the highest target, not above a fixed 63: under `ulimit -n 64` or lower that
  // was EINVAL ("Invalid argument") and no helper program could start.
  int above = 3;
  for (const auto& [from, to] : options.extra_fds) above = std::max(above, to + 1);
  auto high = [&](int fd) {
    const int h = ::fcntl(fd, F_DUPFD_CLOEXEC, above);
    if (h < 0) throw SpawnError("cannot start " + program + ": " + resourceText(errno));
    return temp.add(h);
  };
  for (int k = 0; k < 3; ++k) {
    const Stream& s = streams[k];
    switch (s.kind) {
      case Stream::kInherit:
        break;
      case Stream::kNull:
        posix_spawn_file_actions_addopen(&actions, k, "/dev/null", k == 0 ? O_RDONLY : O_WRONLY, 0);
        break;
      case Stream::kFd:
        maps.push_back({high(s.fd), k});
        break;
      case Stream::kPipe: {
        int p[2];
        if (::pipe2(p, O_CLOEXEC) != 0) throw SpawnError("cannot start " + program + ": pipe: " + resourceText(errno));
        const int child_end = k == 0 ? p[0] : p[1];
        parent_end[k] = ours.add(k == 0 ? p[1] : p[0]);
        temp.add(child_end);
        maps.push_back({high(child_end), k});
        break;
      }
    }
  }
  for (const auto& [from, to] : options.extra_fds) maps.push_back({high(from), to});
  for (const auto& [from, to] : maps) posix_spawn_file_actions_adddup2(&actions, from, to);
  if (options.cwd_fd >= 0) posix_spawn_file_actions_addfchdir_np(&actions, options.cwd_fd);

  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  struct AttrGuard {
    posix_spawnattr_t* a;
    ~AttrGuard() { posix_spawnattr_destroy(a); }
  } attr_guard{&attr};
  short flags = POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK;
  sigset_t defaults, empty;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);  // formsim ignores it; an ignored signal stays ignored across exec
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  sigemptyset(&empty);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setsigmask(&attr, &empty);
  if (options.own_process_group) {
    flags |= POSIX_SPAWN_SETPGROUP;
    posix_spawnattr_setpgroup(&attr, 0);
  }
  posix_spawnattr_setflags(&attr, flags);

  pid_t pid = -1;
  const int rc = ::posix_spawn(&pid, program.c_str(), &actions, &attr, cargv.data(), environ);
  if (rc != 0) throw SpawnError("cannot start " + program + ": " + resourceText(rc));
  Child child;
  child.pid_ = pid;
  child.own_group_ = options.own_process_group;
  child.in_ = parent_end[0];
  child.out_ = parent_end[1];
  child.err_ = parent_end[2];
  ours.fds.clear();  // now the Child's
  return child;
}

std::pair<pid_t, int> waitAny() {
  int status = 0;
  for (;;) {
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid >= 0) return {pid, status};
    if (errno != EINTR) return {-1, errno};
  }
}

std::string describeStatus(int s) {
  if (WIFEXITED(s)) return "exit status " + std::to_string(WEXITSTATUS(s));
  if (WIFSIGNALED(s)) {
    const char* name = ::sigabbrev_np(WTERMSIG(s));
    return "killed by signal " + std::to_string(WTERMSIG(s)) + (name ? std::string(" (SIG") + name + ")" : "");
  }
  return "wait status " + std::to_string(s);
}

int exitCode(int s) {
  if (WIFEXITED(s)) return WEXITSTATUS(s);
  if (WIFSIGNALED(s)) return 128 + WTERMSIG(s);
  return 1;
}

namespace {

// The readers below keep the last `keep` bytes of what they read: appended, and cut back to
// `keep` whenever it grows past twice that (so memory stays bounded however much comes).
void keepTail(std::string& text, const char* data, std::size_t size, std::size_t keep, bool& cut) {
  text.append(data, size);
  if (text.size() > 2 * keep) {
    text.erase(0, text.size() - keep);
    cut = true;
  }
}

std::string tailText(std::string text, std::size_t keep, bool cut) {
  if (text.size() > keep) {
    text.erase(0, text.size() - keep);
    cut = true;
  }
  return cut ? "..." + text : text;
}

}  // namespace

std::string readTail(int fd, std::size_t keep) {
  std::string text;
  bool cut = false;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    keepTail(text, buf, static_cast<std::size_t>(n), keep, cut);
  }
  return tailText(text, keep, cut);
}

std::optional<std::string> readTailUnlessStopped(int fd, std::size_t keep) {
  std::string text;
  bool cut = false;
  char buf[4096];
  for (;;) {
    if (stopSignal() != 0) return std::nullopt;
    pollfd p{fd, POLLIN, 0};
    const int r = ::poll(&p, 1, 100);
    if (r < 0 && errno != EINTR) break;
    if (r <= 0) continue;  // the slice passed (or a signal): check the flag again
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n <= 0) break;
    keepTail(text, buf, static_cast<std::size_t>(n), keep, cut);
  }
  return tailText(text, keep, cut);
}

std::optional<int> waitUnlessStopped(Child& child) {
  for (;;) {
    if (const std::optional<int> status = child.tryWait()) return status;
    if (stopSignal() != 0) return std::nullopt;
    sleepUnlessStopped(20);
  }
}

}  // namespace formsim::os
