#pragma once
// Writes a sequence of frames as numbered PNG files on background threads, so the
// simulation and the renderer do not wait for zlib.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/image.hpp"

namespace formsim::render {

/// Frames pushed in order 0, 1, 2, ... are written as frames_dir/frame_000000.png,
/// frame_000001.png, ...: the name comes from the push index, so the sequence is the same
/// whichever thread encodes which frame. push blocks while queue_capacity frames wait,
/// which bounds the memory (capacity × 3.7 MB at 1280×720).
class FrameSink {
 public:
  /// frames_dir: created (with parents) if missing; it must be writable, which is checked
  ///   here, before the run (std::runtime_error naming the folder and the reason).
  /// queue_capacity: frames waiting for an encoder, >= 1.
  /// threads: encoder threads, 1..64 (std::invalid_argument otherwise).
  FrameSink(std::string frames_dir, std::size_t queue_capacity = 8, int threads = 1);
  /// The same into an open folder (formsim's output folder opened once, see tools/os/dir.hpp):
  /// every frame is created relative to dir_fd (a copy is kept), never through a symbolic
  /// link; display_path names the folder in messages.
  FrameSink(int dir_fd, std::string display_path, std::size_t queue_capacity = 8, int threads = 1);
  /// Writes what is queued and joins the threads; never throws (call finish() to learn
  /// about write errors).
  ~FrameSink();
  FrameSink(const FrameSink&) = delete;
  FrameSink& operator=(const FrameSink&) = delete;

  /// Queues the next frame, blocking while the queue is full. Throws the first write
  /// error already seen by an encoder (so a run stops early on a full disk), and
  /// std::logic_error after finish().
  void push(Image&& frame);
  /// The same with a copy of `frame`, made into the pixel buffer of an already written
  /// frame when there is one (no allocation, no page faults per frame).
  void push(const Image& frame);

  /// Waits until every pushed frame is written and joins the threads; then rethrows the
  /// first write error, if any (once). Calling it again does nothing.
  void finish();

  /// Frames written so far (successfully).
  std::size_t written() const;

  /// The file name of frame `index`, e.g. "frame_000042.png" (more digits past 999999).
  static std::string frameName(std::size_t index);

 private:
  struct Job {
    std::size_t index = 0;
    Image frame;
  };
  FrameSink(int dir_fd, std::string display_path, std::size_t queue_capacity, int threads, bool adopt);
  void work();

  std::string dir_;  // for messages
  int dir_fd_ = -1;
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable not_full_, not_empty_;
  std::deque<Job> queue_;
  std::vector<Image> spare_;  // buffers of written frames, for push(const Image&)
  std::size_t spare_limit_ = 0;  // capacity + threads: every buffer in flight at most
  std::size_t next_index_ = 0;
  std::size_t written_ = 0;
  bool closing_ = false;
  bool finished_ = false;
  std::exception_ptr error_;
  bool error_reported_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace formsim::render
