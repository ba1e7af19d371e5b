#include "sim/worker_pool.hpp"

#include <stdexcept>

namespace formsim {

WorkerPool::WorkerPool(int threads) {
  if (threads < 1 || threads > 64) throw std::invalid_argument("sim.threads must be in 1..64");
  errors_.resize(static_cast<std::size_t>(threads));
  workers_.reserve(static_cast<std::size_t>(threads - 1));
  for (int c = 1; c < threads; ++c) workers_.emplace_back([this, c] { loop(c); });
}

WorkerPool::~WorkerPool() {
  stop_.store(true);
  generation_.fetch_add(1);
  generation_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void WorkerPool::loop(int chunk) {
  std::uint64_t seen = 0;
  for (;;) {
    generation_.wait(seen);
    seen = generation_.load();
    if (stop_.load()) return;
    try {
      (*task_)(chunk);
    } catch (...) {
      errors_[static_cast<std::size_t>(chunk)] = std::current_exception();
    }
    // The last worker to finish wakes the caller.
    if (pending_.fetch_sub(1) == 1) pending_.notify_one();
  }
}

void WorkerPool::run(const std::function<void(int)>& task) {
  if (workers_.empty()) {
    task(0);
    return;
  }
  task_ = &task;
  pending_.store(static_cast<int>(workers_.size()));
  generation_.fetch_add(1);  // publishes task_ and pending_ (sequentially consistent)
  generation_.notify_all();
  try {
    task(0);
  } catch (...) {
    errors_[0] = std::current_exception();
  }
  for (int p = pending_.load(); p != 0; p = pending_.load()) pending_.wait(p);
  task_ = nullptr;
  for (std::exception_ptr& e : errors_) {
    if (e) {
      std::exception_ptr first = e;
      for (std::exception_ptr& x : errors_) x = nullptr;
      std::rethrow_exception(first);
    }
  }
}

}  // namespace formsim
