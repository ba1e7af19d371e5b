#include "sim/video_encoder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <vector>

#include "os/signals.hpp"

namespace formsim {

namespace {

constexpr std::size_t kStderrKeep = 1000;  // bytes of ffmpeg's error output kept for messages

std::string tail(std::string t) {
  while (!t.empty() && (t.back() == '\n' || t.back() == '\r')) t.pop_back();
  return t.empty() ? "(no error output)" : t;
}

}  // namespace

bool ffmpegAvailable() { return !os::findProgram("ffmpeg").empty(); }

VideoEncoder::VideoEncoder(const os::Dir& folder, const std::string& name, int width, int height, double fps)
    : path_(folder.pathOf(name)), name_(name), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    throw std::invalid_argument("video: width and height must be even and > 0 for yuv420p (got " +
                                std::to_string(width) + "x" + std::to_string(height) + ")");
  }
  if (!(fps > 0.0 && fps <= 1000.0)) {
    throw std::invalid_argument("video: fps must be in (0, 1000] (got " + std::to_string(fps) + ")");
  }
  const std::string ffmpeg = os::findProgram("ffmpeg");
  if (ffmpeg.empty()) {
    throw std::runtime_error("video: cannot write " + path_ +
                             ": the ffmpeg program is not on PATH (install ffmpeg, or turn video output off)");
  }
  // The file is opened here, relative to the output folder, read-write: ffmpeg's +faststart
  // reads the file back to move the index to the front.
  const int out_fd = [&] {
    const int fd = folder.createFile(name);
    ::close(fd);
    const int rw = ::openat(folder.fd(), name.c_str(), O_RDWR | O_NOFOLLOW | O_CLOEXEC);
    if (rw < 0) throw std::runtime_error("video: cannot open " + path_ + ": " + std::strerror(errno));
    return rw;
  }();
  char size[32], rate[32];
  std::snprintf(size, sizeof size, "%dx%d", width, height);
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  const std::vector<std::string> args = {
      "ffmpeg", "-nostdin", "-hide_banner", "-loglevel", "error", "-protocol_whitelist", "file,pipe",
      "-f", "rawvideo", "-pix_fmt", "rgba", "-s", size, "-r", rate, "-i", "pipe:0",
      "-c:v", "libx264", "-pix_fmt", "yuv420p", "-preset", "veryfast", "-crf", "20",
      "-movflags", "+faststart", "-f", "mp4", "-y", "file:/dev/fd/3"};
  os::SpawnOptions o;
  o.in = os::Stream::pipe();
  o.out = os::Stream::null();
  o.err = os::Stream::pipe();
  o.extra_fds = {{out_fd, 3}};
  o.own_process_group = true;
  try {
    child_ = os::spawn(ffmpeg, args, o);
  } catch (const os::SpawnError& e) {
    ::close(out_fd);
    throw std::runtime_error(std::string("video: ") + e.what());
  }
  ::close(out_fd);
  // After the spawn, so that a low descriptor limit (ulimit -n) still lets ffmpeg start;
  // without it a failed MP4 just stays (removeUnplayable).
  dir_fd_ = ::fcntl(folder.fd(), F_DUPFD_CLOEXEC, 0);
  // A larger pipe (Linux: up to /proc/sys/fs/pipe-max-size, 1 MiB by default) means fewer
  // wake-ups per frame; the default 64 KiB is kept where that is refused.
  ::fcntl(child_.stdinFd(), F_SETPIPE_SZ, 1 << 20);
  const int err_fd = child_.stderrFd();
  // Drain stderr continuously so ffmpeg never blocks on a full pipe; keep the tail.
  stderr_reader_ = std::thread([this, err_fd] { stderr_text_ = os::readTail(err_fd, kStderrKeep); });
}

VideoEncoder::~VideoEncoder() {
  if (!finished_) {
    finished_ = true;
    if (!stop().empty()) removeUnplayable();
  }
  if (dir_fd_ >= 0) ::close(dir_fd_);
}

bool VideoEncoder::hasIndex() const {
  if (dir_fd_ < 0) return true;  // cannot look: as before
  const int fd = ::openat(dir_fd_, name_.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return false;
  // An MP4 is a row of boxes: a 4-byte big-endian size, then the type. +faststart writes
  // "ftyp" first and "moov" (the index) right after it.
  unsigned char head[8];
  bool ok = false;
  if (::pread(fd, head, 8, 0) == 8 && std::memcmp(head + 4, "ftyp", 4) == 0) {
    const off_t next = (off_t{head[0]} << 24) | (off_t{head[1]} << 16) | (off_t{head[2]} << 8) | off_t{head[3]};
    unsigned char box[8];
    ok = ::pread(fd, box, 8, next) == 8 && std::memcmp(box + 4, "moov", 4) == 0;
  }
  ::close(fd);
  return ok;
}

void VideoEncoder::removeUnplayable() {
  if (dir_fd_ >= 0) ::unlinkat(dir_fd_, name_.c_str(), 0);
}

void VideoEncoder::push(const render::Image& frame) {
  if (finished_) throw std::logic_error("video: frame pushed after the end (" + path_ + ")");
  if (frame.width != width_ || frame.height != height_ ||
      frame.rgba.size() != static_cast<std::size_t>(width_) * height_ * 4) {
    throw std::invalid_argument("video: frame is " + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + ", the video is " + std::to_string(width_) + "x" +
                                std::to_string(height_));
  }
  const int err = os::writeAllUnlessStopped(child_.stdinFd(), frame.rgba.data(), frame.rgba.size());
  if (err == -1) return;  // a stop request: the caller ends the run and calls finish()
  if (err != 0) {
    finished_ = true;
    std::string why = stop();
    if (why.empty()) why = std::strerror(err);
    removeUnplayable();
    throw std::runtime_error("video: ffmpeg stopped while writing " + path_ + " (frame " + std::to_string(frames_) +
                             "): " + why + " (the unplayable file was removed)");
  }
  ++frames_;
}

void VideoEncoder::finish() {
  if (finished_) return;
  finished_ = true;
  const std::string why = stop();
  if (!why.empty()) {
    removeUnplayable();
    throw std::runtime_error("video: ffmpeg failed writing " + path_ + ": " + why + " (the unplayable file was removed)");
  }
}

std::string VideoEncoder::stop() {
  child_.closeStdin();
  // Wait for ffmpeg to write the file; once a stop was asked for, only for a grace period.
  using Clock = std::chrono::steady_clock;
  std::optional<Clock::time_point> stop_seen;
  bool killed = false;
  std::optional<int> status;
  while (!(status = child_.tryWait())) {
    if (os::stopSignal() != 0 && !stop_seen) stop_seen = Clock::now();
    if (stop_seen && !killed && Clock::now() - *stop_seen > std::chrono::duration<double>(kStopGraceSeconds)) {
      child_.kill(SIGKILL);
      killed = true;
    }
    ::usleep(10000);
  }
  if (stderr_reader_.joinable()) stderr_reader_.join();
  if (killed) {
    return "ffmpeg did not finish within " + std::to_string(static_cast<int>(kStopGraceSeconds)) +
           " s of the stop request and was killed (the MP4 is incomplete)";
  }
  if (WIFEXITED(*status) && WEXITSTATUS(*status) == 0) {
    // ffmpeg 5 exits 0 after "Error writing trailer ...: File too large" (a full disk,
    // ulimit -f): the file then lacks the index that +faststart puts after its first box.
    if (!hasIndex()) return "ffmpeg ended, but the MP4 has no index (it was not finished): " + tail(stderr_text_);
    return {};
  }
  return os::describeStatus(*status) + ": " + tail(stderr_text_);
}

}  // namespace formsim
