#include "render/frame_sink.hpp"

#include <cstdio>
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

FrameSink::FrameSink(std::string frames_dir, std::size_t queue_capacity, int threads)
    : dir_(std::move(frames_dir)), capacity_(queue_capacity) {
  if (queue_capacity < 1) throw std::invalid_argument("FrameSink: queue_capacity must be >= 1");
  if (threads < 1 || threads > 64)
    throw std::invalid_argument("FrameSink: threads must be in [1, 64] (got " +
                                std::to_string(threads) + ")");
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_)) {
    throw std::runtime_error("frames: cannot create the frames folder " + dir_ + ": " +
                             (ec ? ec.message() : std::string("not a directory")));
  }
  // Probe writability now, so a bad folder fails before the simulation starts.
  const fs::path probe = fs::path(dir_) / ".formsim_write_probe";
  {
    std::ofstream f(probe, std::ios::binary);
    if (!(f << "probe") || !f.flush()) {
      throw std::runtime_error("frames: the frames folder " + dir_ + " is not writable");
    }
  }
  fs::remove(probe, ec);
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
  if (closing_) throw std::logic_error("FrameSink::push after finish()");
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
    const std::string path = (std::filesystem::path(dir_) / frameName(job.index)).string();
    try {
      writePng(path, job.frame);
      std::lock_guard lock(mutex_);
      ++written_;
      if (spare_.size() < spare_limit_) spare_.push_back(std::move(job.frame));
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
    }
  }
}

}  // namespace formsim::render
