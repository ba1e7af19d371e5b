#pragma once
// Deterministic pseudo-random numbers, identical on every platform and standard library.
//
// Why our own: std:: distributions (std::normal_distribution, ...) are
// implementation-defined, so the same seed gives different runs with libstdc++ and libc++.
// Here the generator is xoshiro256** (Blackman & Vigna), seeded through SplitMix64, and
// the normal variate is Box–Muller on our own uniforms; only IEEE-754 double arithmetic
// and std::log / std::sqrt / std::cos are used.

#include <cstdint>

namespace formsim {

class Rng {
 public:
  /// Any 64-bit seed is valid (0 included: SplitMix64 expands it to a non-zero state).
  explicit Rng(std::uint64_t seed);

  /// Next raw 64-bit output of xoshiro256**.
  std::uint64_t next();

  /// Uniform in [a, b) (a == b returns a). Uses the top 53 bits: exactly representable.
  double uniform(double a, double b);

  /// Normal with the given mean and standard deviation (stddev >= 0), Box–Muller.
  /// The second Box–Muller variate is cached, so calls alternate generating/consuming.
  double normal(double mean, double stddev);

  /// An independent generator for sub-stream `stream` (e.g. one per robot), derived from
  /// this generator's current state and the stream index only; does not advance *this.
  Rng split(std::uint64_t stream) const;

 private:
  Rng() = default;
  std::uint64_t s_[4] = {0, 0, 0, 0};
  bool has_spare_ = false;
  double spare_ = 0.0;
};

/// SplitMix64 finaliser: a bijective 64-bit mix (good avalanche). Building block for
/// counter-based hashing.
std::uint64_t mix64(std::uint64_t x);

/// A standard normal N(0, 1) computed purely from (seed, a, b, c), e.g.
/// (run seed, robot index, step index, ray index): the same counters always give the same
/// value, independent of call order or threads. Box–Muller on two hashed uniforms.
double hashNormal(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c);

/// A uniform in [0, 1) computed purely from (seed, a, b, c); see hashNormal.
double hashUniform(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c);

}  // namespace formsim
