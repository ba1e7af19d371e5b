#include "render/frame_sink.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "render/png_writer.hpp"

namespace formsim::render {

std::string FrameSink::frameName(std::size_t index) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "frame_%06zu.png", index);
  return buf;
}

namespace {

int openFolder(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  const int fd = ec ? -1 : ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) {
    throw std::runtime_error("frames: cannot create the frames folder " + dir + ": " +
                             (ec ? ec.message() : std::string(std::strerror(errno))));
  }
  return fd;
}

}  // namespace

FrameSink::FrameSink(std::string frames_dir, std::size_t queue_capacity, int threads)
    : FrameSink(openFolder(frames_dir), frames_dir, queue_capacity, threads, /*adopt=*/true) {}

FrameSink::FrameSink(int dir_fd, std::string display_path, std::size_t queue_capacity, int threads)
    : FrameSink(dir_fd, std::move(display_path), queue_capacity, threads, /*adopt=*/false) {}

FrameSink::FrameSink(int dir_fd, std::string display_path, std::size_t queue_capacity, int threads, bool adopt)
    : dir_(std::move(display_path)), capacity_(queue_capacity) {
  // Own a copy of the folder's descriptor: the caller's may close before the last frame.
  dir_fd_ = adopt ? dir_fd : ::fcntl(dir_fd, F_DUPFD_CLOEXEC, 3);
  if (dir_fd_ < 0) throw std::runtime_error("frames: cannot use the frames folder " + dir_ + ": " + std::strerror(errno));
  if (queue_capacity < 1) throw std::invalid_argument("frames: queue_capacity must be >= 1");
  if (threads < 1 || threads > 64)
    throw std::invalid_argument("frames: threads must be in [1, 64] (got " + std::to_string(threads) + ")");
  // Check writability now, so a bad folder fails before the simulation starts.
  if (::faccessat(dir_fd_, ".", W_OK | X_OK, 0) != 0) {
    throw std::runtime_error("frames: the frames folder " + dir_ + " is not writable: " + std::strerror(errno));
  }
  spare_limit_ = capacity_ + static_cast<std::size_t>(threads);
  workers_.reserve(static_cast<std::size_t>(threads));
  for (int i = 0; i < threads; ++i) workers_.emplace_back([this] { work(); });
}

FrameSink::~FrameSink() {
  try {
    finish();
  } catch (...) {
    // Reported by finish() to callers who ask; a destructor must not throw.
  }
  if (dir_fd_ >= 0) ::close(dir_fd_);
}

void FrameSink::push(const Image& frame) {
  Image copy;
  {
    std::lock_guard lock(mutex_);
    if (!spare_.empty()) {
      copy = std::move(spare_.back());
      spare_.pop_back();
    }
  }
  copy.width = frame.width;
  copy.height = frame.height;
  copy.rgba.assign(frame.rgba.begin(), frame.rgba.end());  // reuses the capacity
  push(std::move(copy));
}

void FrameSink::push(Image&& frame) {
  std::unique_lock lock(mutex_);
  if (closing_) throw std::logic_error("frames: frame pushed after the end");
  if (error_ && !error_reported_) {
    error_reported_ = true;
    std::rethrow_exception(error_);
  }
  not_full_.wait(lock, [this] { return queue_.size() < capacity_; });
  queue_.push_back(Job{next_index_++, std::move(frame)});
  lock.unlock();
  not_empty_.notify_one();
}

void FrameSink::finish() {
  {
    std::lock_guard lock(mutex_);
    if (finished_) return;
    closing_ = true;
  }
  not_empty_.notify_all();
  for (auto& t : workers_)
    if (t.joinable()) t.join();
  std::exception_ptr err;
  {
    std::lock_guard lock(mutex_);
    finished_ = true;
    if (error_ && !error_reported_) {
      error_reported_ = true;
      err = error_;
    }
  }
  if (err) std::rethrow_exception(err);
}

std::size_t FrameSink::written() const {
  std::lock_guard lock(mutex_);
  return written_;
}

void FrameSink::work() {
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      not_empty_.wait(lock, [this] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;  // closing and drained
      job = std::move(queue_.front());
      queue_.pop_front();
    }
    not_full_.notify_one();
    try {
      writePngAt(dir_fd_, frameName(job.index), job.frame);
      std::lock_guard lock(mutex_);
      ++written_;
      if (spare_.size() < spare_limit_) spare_.push_back(std::move(job.frame));
    } catch (const std::exception& e) {
      // Say which folder: writePngAt names the file only.
      std::lock_guard lock(mutex_);
      if (!error_) error_ = std::make_exception_ptr(std::runtime_error("frames: in " + dir_ + ": " + e.what()));
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
    }
  }
}

}  // namespace formsim::render
