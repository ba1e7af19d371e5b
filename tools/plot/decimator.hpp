#pragma once
// Streaming decimation of a sequence of unknown length to at most N samples, keeping the
// first and the last: what `formsim plot` does to trajectories of millions of rows.
//
// Samples with index k ≡ 0 (mod stride) are kept; when the kept set is full (N) and another
// sample must be held, the stride doubles and every other kept sample is dropped (what stays
// are exactly the multiples of the new stride, index 0 among them). The newest sample is
// always held, apart from the kept set when it is not a multiple, and appended at the end.
// So the result has between about
// N/2 and N samples, evenly spaced in index apart from the last, with memory bounded by N
// samples; it depends only on the sequence, never on timing.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace formsim {

template <class T>
class Decimator {
 public:
  /// max_samples: most samples finish() returns, >= 2 (the first and the last).
  explicit Decimator(std::size_t max_samples) : max_(max_samples) {
    if (max_samples < 2) throw std::invalid_argument("plot: at most max_samples points, which must be >= 2 (the first and the last sample)");
    kept_.reserve(max_samples);
  }

  /// Offers the next sample. Returns a sample no longer needed (an older "newest" sample that
  /// was not kept), so a caller can reuse its storage; empty when there is none.
  std::optional<T> push(T sample) {
    // Invariant: kept_.size() + (newest_ ? 1 : 0) <= max_. A full kept set is halved (and
    // the stride doubled) only when one more sample must be held beside it.
    if (kept_.size() == max_) compact();
    std::optional<T> displaced;
    if (count_ % stride_ == 0) {
      kept_.push_back(std::move(sample));
      displaced = std::exchange(newest_, std::nullopt);  // older than the sample just kept
    } else {
      displaced = std::exchange(newest_, std::move(sample));
    }
    ++count_;
    return displaced;
  }

  /// Samples offered so far.
  std::int64_t count() const { return count_; }

  /// The decimated sequence: the kept samples and the newest one if it was not kept.
  std::vector<T> finish() && {
    if (newest_) kept_.push_back(std::move(*newest_));
    return std::move(kept_);
  }

 private:
  void compact() {
    std::size_t w = 0;
    for (std::size_t r = 0; r < kept_.size(); r += 2, ++w) {
      if (w != r) kept_[w] = std::move(kept_[r]);  // never self-move: it may empty a vector
    }
    kept_.resize(w);
    stride_ *= 2;
  }

  std::size_t max_;
  std::vector<T> kept_;
  std::optional<T> newest_;
  std::int64_t count_ = 0;
  std::int64_t stride_ = 1;
};

}  // namespace formsim
