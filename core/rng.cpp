#include "core/rng.hpp"

#include <cmath>
#include <numbers>

namespace formsim {

namespace {
constexpr std::uint64_t kGolden = 0x9e3779b97f4a7c15ULL;

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

// Top 53 bits → [0, 1), exactly representable in a double.
double toUnit(std::uint64_t x) { return static_cast<double>(x >> 11) * 0x1.0p-53; }

// Box–Muller from two uniforms in [0, 1): u1 is mapped to (0, 1] so log never sees 0.
void boxMuller(double u1, double u2, double& z0, double& z1) {
  const double r = std::sqrt(-2.0 * std::log(1.0 - u1));
  const double a = 2.0 * std::numbers::pi * u2;
  z0 = r * std::cos(a);
  z1 = r * std::sin(a);
}
}  // namespace

std::uint64_t mix64(std::uint64_t z) {
  // SplitMix64 output function (Steele, Lea, Flood 2014).
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

Rng::Rng(std::uint64_t seed) {
  // Seed xoshiro's 256-bit state with SplitMix64, as its authors recommend; this never
  // yields the all-zero state (mix64 is a bijection of distinct counters).
  std::uint64_t x = seed;
  for (auto& w : s_) {
    x += kGolden;
    w = mix64(x);
  }
}

std::uint64_t Rng::next() {
  // xoshiro256** 1.0 (Blackman & Vigna 2018).
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::uniform(double a, double b) { return a + (b - a) * toUnit(next()); }

double Rng::normal(double mean, double stddev) {
  if (has_spare_) {
    has_spare_ = false;
    return mean + stddev * spare_;
  }
  const double u1 = toUnit(next());
  const double u2 = toUnit(next());
  double z0 = 0.0, z1 = 0.0;
  boxMuller(u1, u2, z0, z1);
  spare_ = z1;
  has_spare_ = true;
  return mean + stddev * z0;
}

Rng Rng::split(std::uint64_t stream) const {
  // Hash the whole current state together with the stream index into a fresh seed chain:
  // different streams (or different parent states) give unrelated generators.
  Rng child;
  std::uint64_t h = mix64(stream + kGolden);
  for (int k = 0; k < 4; ++k) h = mix64(h ^ s_[k]);
  std::uint64_t x = h;
  for (auto& w : child.s_) {
    x += kGolden;
    w = mix64(x);
  }
  if ((child.s_[0] | child.s_[1] | child.s_[2] | child.s_[3]) == 0) child.s_[0] = 1;  // unreachable in practice
  return child;
}

namespace {
std::uint64_t hash4(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c, std::uint64_t salt) {
  // Chained SplitMix64 finalisers: each counter is mixed in after a full avalanche, so
  // (seed, a, b, c) permutations give unrelated values.
  std::uint64_t h = mix64(seed + kGolden * (salt + 1));
  h = mix64(h ^ (a + kGolden));
  h = mix64(h ^ (b + 2 * kGolden));
  h = mix64(h ^ (c + 3 * kGolden));
  return h;
}
}  // namespace

double hashUniform(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  return toUnit(hash4(seed, a, b, c, 0));
}

double hashNormal(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  const double u1 = toUnit(hash4(seed, a, b, c, 1));
  const double u2 = toUnit(hash4(seed, a, b, c, 2));
  double z0 = 0.0, z1 = 0.0;
  boxMuller(u1, u2, z0, z1);
  return z0;
}

}  // namespace formsim
