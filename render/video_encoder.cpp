#include "render/video_encoder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <vector>

extern char** environ;

namespace formsim::render {

namespace {

constexpr std::size_t kStderrKeep = 4096;  // bytes of ffmpeg's error output kept for messages

std::string findOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return {};
  std::string_view rest(path);
  while (true) {
    const auto colon = rest.find(':');
    const std::string_view entry = rest.substr(0, colon);  // empty means the current folder
    const std::filesystem::path dir = entry.empty() ? std::filesystem::path(".")
                                                    : std::filesystem::path(entry);
    const std::string candidate = (dir / program).string();
    struct stat st;
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
        ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  return {};
}

std::string tail(const std::string& s) {
  std::string t;
  if (s.size() > 1000) {
    t = "...";
    t.append(s, s.size() - 1000, std::string::npos);
  } else {
    t = s;
  }
  while (!t.empty() && (t.back() == '\n' || t.back() == '\r')) t.pop_back();
  return t.empty() ? "(no error output)" : t;
}

// Writes all of buf to fd with SIGPIPE blocked in this thread, so a dead reader gives
// EPIPE instead of killing the process; a SIGPIPE left pending by the write is consumed
// before the old mask is restored. Returns 0 or an errno value.
int writeAllNoSigpipe(int fd, const std::uint8_t* buf, std::size_t n) {
  sigset_t pipe_set, old_set;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old_set);
  int err = 0;
  while (n > 0) {
    const ssize_t w = ::write(fd, buf, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      err = errno;
      break;
    }
    buf += w;
    n -= static_cast<std::size_t>(w);
  }
  if (err == EPIPE) {
    sigset_t pending;
    sigpending(&pending);
    if (sigismember(&pending, SIGPIPE)) {
      const timespec zero{0, 0};
      while (sigtimedwait(&pipe_set, nullptr, &zero) < 0 && errno == EINTR) {
      }
    }
  }
  pthread_sigmask(SIG_SETMASK, &old_set, nullptr);
  return err;
}

}  // namespace

bool ffmpegAvailable() { return !findOnPath("ffmpeg").empty(); }

VideoEncoder::VideoEncoder(std::string mp4_path, int width, int height, double fps)
    : path_(std::move(mp4_path)), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    throw std::invalid_argument("VideoEncoder: width and height must be even and > 0 for "
                                "yuv420p (got " + std::to_string(width) + "x" +
                                std::to_string(height) + ")");
  }
  if (!(fps > 0.0 && fps <= 1000.0)) {
    throw std::invalid_argument("VideoEncoder: fps must be in (0, 1000] (got " +
                                std::to_string(fps) + ")");
  }
  const std::string ffmpeg = findOnPath("ffmpeg");
  if (ffmpeg.empty()) {
    throw std::runtime_error("video: cannot write " + path_ +
                             ": the ffmpeg program is not on PATH (install ffmpeg, or turn "
                             "video output off)");
  }
  namespace fs = std::filesystem;
  const fs::path parent = fs::absolute(fs::path(path_)).parent_path();
  std::error_code ec;
  if (!fs::is_directory(parent, ec)) {
    throw std::runtime_error("video: cannot write " + path_ + ": folder " +
                             parent.string() + " does not exist");
  }

  char size[32], rate[32];
  std::snprintf(size, sizeof size, "%dx%d", width, height);
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  std::vector<std::string> args = {ffmpeg, "-y", "-loglevel", "error", "-f", "rawvideo",
                                   "-pix_fmt", "rgba", "-s", size, "-r", rate, "-i", "-",
                                   "-c:v", "libx264", "-pix_fmt", "yuv420p", "-preset",
                                   "veryfast", "-crf", "20", "-movflags", "+faststart",
                                   path_};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  int in_pipe[2], err_pipe[2];
  if (::pipe2(in_pipe, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("VideoEncoder: pipe: ") + std::strerror(errno));
  if (::pipe2(err_pipe, O_CLOEXEC) != 0) {
    const int e = errno;
    ::close(in_pipe[0]);
    ::close(in_pipe[1]);
    throw std::runtime_error(std::string("VideoEncoder: pipe: ") + std::strerror(e));
  }
  // posix_spawn rather than fork: safe in a multi-threaded process. The child gets the
  // pipes as stdin and stderr and /dev/null as stdout; dup2 clears O_CLOEXEC on the copies.
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in_pipe[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(in_pipe[0]);
  ::close(err_pipe[1]);
  if (rc != 0) {
    ::close(in_pipe[1]);
    ::close(err_pipe[0]);
    throw std::runtime_error("VideoEncoder: cannot start " + ffmpeg + ": " + std::strerror(rc));
  }
  pid_ = pid;
  stdin_fd_ = in_pipe[1];
  const int err_fd = err_pipe[0];
  // Drain stderr continuously so ffmpeg never blocks on a full pipe; keep the tail.
  stderr_reader_ = std::thread([this, err_fd] {
    char buf[1024];
    for (;;) {
      const ssize_t n = ::read(err_fd, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      stderr_text_.append(buf, static_cast<std::size_t>(n));
      if (stderr_text_.size() > 2 * kStderrKeep)
        stderr_text_.erase(0, stderr_text_.size() - kStderrKeep);
    }
    ::close(err_fd);
  });
}

VideoEncoder::~VideoEncoder() {
  if (!finished_) {
    finished_ = true;
    stop();
  }
}

void VideoEncoder::push(const Image& frame) {
  if (finished_) throw std::logic_error("VideoEncoder::push after finish() (" + path_ + ")");
  if (frame.width != width_ || frame.height != height_ ||
      frame.rgba.size() != static_cast<std::size_t>(width_) * height_ * 4) {
    throw std::invalid_argument("VideoEncoder::push: frame is " + std::to_string(frame.width) +
                                "x" + std::to_string(frame.height) + ", the video is " +
                                std::to_string(width_) + "x" + std::to_string(height_));
  }
  const int err = writeAllNoSigpipe(stdin_fd_, frame.rgba.data(), frame.rgba.size());
  if (err != 0) {
    finished_ = true;
    std::string why = stop();
    if (why.empty()) why = std::strerror(err);
    throw std::runtime_error("video: ffmpeg stopped while writing " + path_ +
                             " (frame " + std::to_string(frames_) + "): " + why);
  }
  ++frames_;
}

void VideoEncoder::finish() {
  if (finished_) return;
  finished_ = true;
  const std::string why = stop();
  if (!why.empty()) throw std::runtime_error("video: ffmpeg failed writing " + path_ + ": " + why);
}

std::string VideoEncoder::stop() {
  if (stdin_fd_ >= 0) {
    ::close(stdin_fd_);
    stdin_fd_ = -1;
  }
  int status = 0;
  std::string why;
  if (pid_ > 0) {
    while (::waitpid(pid_, &status, 0) < 0) {
      if (errno != EINTR) {
        why = std::string("waitpid: ") + std::strerror(errno);
        break;
      }
    }
    pid_ = -1;
  }
  if (stderr_reader_.joinable()) stderr_reader_.join();
  if (!why.empty()) return why;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return {};
  const std::string code = WIFEXITED(status)
                               ? "exit status " + std::to_string(WEXITSTATUS(status))
                               : "killed by signal " + std::to_string(WTERMSIG(status));
  return code + ": " + tail(stderr_text_);
}

}  // namespace formsim::render
