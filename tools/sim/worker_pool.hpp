#pragma once
// A small persistent pool for the run's per-robot phases (sense, control, metrics).
//
// run(task) calls task(c) once for every chunk c in [0, size()): chunk 0 on the calling
// thread, chunk c > 0 on worker c, and returns when all are done. The partition of work into
// chunks is the caller's (Simulation uses fixed contiguous blocks of robots, chunkBegin), so
// which thread computes which robot never depends on timing: results are the same for any
// thread count as long as each chunk writes only its own outputs.
//
// Workers sleep on an atomic generation counter (C++20 atomic wait: a futex, no busy loop
// between steps) and are joined by the destructor.

#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <thread>
#include <vector>

namespace formsim {

class WorkerPool {
 public:
  /// threads [-] in 1..64 (1 = no worker threads, everything on the caller); throws
  /// std::invalid_argument outside that range.
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  /// task(c) for every c in [0, size()), concurrently; rethrows the first exception (by chunk
  /// order) once all chunks have finished. Not re-entrant.
  void run(const std::function<void(int)>& task);

  /// First index of chunk c when n items are split into `chunks` contiguous blocks
  /// (chunkBegin(n, chunks, chunks) == n); block sizes differ by at most one.
  static int chunkBegin(int n, int chunks, int c) {
    return static_cast<int>(static_cast<std::int64_t>(n) * c / chunks);
  }

 private:
  void loop(int chunk);

  std::vector<std::thread> workers_;
  const std::function<void(int)>* task_ = nullptr;
  std::vector<std::exception_ptr> errors_;  ///< per chunk, written only by its thread
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<int> pending_{0};
  std::atomic<bool> stop_{false};
};

}  // namespace formsim
