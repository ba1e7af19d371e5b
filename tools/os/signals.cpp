#include "os/signals.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <ctime>
#include <mutex>

namespace formsim::os {

namespace {

std::atomic<int> g_stop{0};
static_assert(std::atomic<int>::is_always_lock_free, "the stop flag is set in a signal handler");

extern "C" void onStopSignal(int sig) { g_stop.store(sig); }

struct sigaction g_old_int, g_old_term;

}  // namespace

void setUpProcess() {
  for (int fd = 0; fd <= 2; ++fd) {
    if (::fcntl(fd, F_GETFD) == -1 && errno == EBADF) {
      // open returns the lowest free number: fd itself, as 0..fd-1 are open by now.
      const int n = ::open("/dev/null", fd == 0 ? O_RDONLY : O_WRONLY);
      if (n >= 0 && n != fd) {
        ::dup2(n, fd);
        ::close(n);
      }
    }
  }
  struct sigaction ignore{};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  ::sigaction(SIGPIPE, &ignore, nullptr);
}

// Shared by every StopSignals alive (a command's, and each run's inside it, on any thread): the
// first installs the handlers and starts a new stop session (a request from before is
// forgotten), the last restores the old handlers.
std::mutex g_sessions_mutex;
int g_sessions = 0;

StopSignals::StopSignals() {
  std::lock_guard<std::mutex> lock(g_sessions_mutex);
  if (g_sessions++ > 0) return;
  g_stop.store(0);
  struct sigaction sa{};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &sa, &g_old_int);
  ::sigaction(SIGTERM, &sa, &g_old_term);
}

StopSignals::~StopSignals() {
  std::lock_guard<std::mutex> lock(g_sessions_mutex);
  if (--g_sessions > 0) return;
  ::sigaction(SIGINT, &g_old_int, nullptr);
  ::sigaction(SIGTERM, &g_old_term, nullptr);
}

int stopSignal() { return g_stop.load(); }
void clearStopSignal() { g_stop.store(0); }

void sleepUnlessStopped(int ms) {
  for (int left = ms; left > 0 && stopSignal() == 0; left -= 20) {
    const int slice = left < 20 ? left : 20;
    struct timespec ts{0, slice * 1000000L};
    ::nanosleep(&ts, nullptr);
  }
}

namespace {

// While one exists, SIGPIPE is blocked in this thread, so a write to a pipe whose reader is
// gone gives EPIPE even in a program that did not ignore SIGPIPE (formsim as a library); a
// SIGPIPE left pending by such a write is consumed before the old mask comes back.
class NoSigpipeHere {
 public:
  NoSigpipeHere() {
    sigemptyset(&pipe_set_);
    sigaddset(&pipe_set_, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_set_, &old_set_);
  }
  ~NoSigpipeHere() {
    sigset_t pending;
    sigpending(&pending);
    if (!sigismember(&old_set_, SIGPIPE) && sigismember(&pending, SIGPIPE)) {
      const timespec zero{0, 0};
      while (sigtimedwait(&pipe_set_, nullptr, &zero) < 0 && errno == EINTR) {
      }
    }
    pthread_sigmask(SIG_SETMASK, &old_set_, nullptr);
  }

 private:
  sigset_t pipe_set_, old_set_;
};

}  // namespace

int writeAllUnlessStopped(int fd, const void* data, unsigned long size, int slice_ms) {
  const NoSigpipeHere no_sigpipe;
  // Non-blocking, so that a write takes what fits and never waits; the waiting is poll's,
  // in slices. (The descriptor is formsim's own end of a pipe: the flag affects no one else.)
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0 && (flags & O_NONBLOCK) == 0) ::fcntl(fd, F_SETFL, flags | O_NONBLOCK);
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    if (stopSignal() != 0) return -1;
    const ssize_t w = ::write(fd, p, size);
    if (w > 0) {
      p += w;
      size -= static_cast<unsigned long>(w);
      continue;
    }
    if (w < 0 && errno == EINTR) continue;
    if (w < 0 && errno != EAGAIN && errno != EWOULDBLOCK) return errno;
    pollfd pfd{fd, POLLOUT, 0};
    const int r = ::poll(&pfd, 1, slice_ms);
    if (r < 0 && errno != EINTR) return errno;
    if (r > 0 && (pfd.revents & POLLOUT) == 0 && (pfd.revents & (POLLERR | POLLHUP)) != 0) return EPIPE;
  }
  return 0;
}

}  // namespace formsim::os
