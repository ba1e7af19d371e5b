// Deterministic random numbers: reference values and statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/rng.hpp"

namespace formsim {
namespace {

TEST(Rng, MatchesReferenceAlgorithm) {
  // SplitMix64's first output for seed 0 (published reference value).
  EXPECT_EQ(mix64(0x9e3779b97f4a7c15ULL), 0xe220a8397b1dcdafULL);
  // xoshiro256** seeded by SplitMix64(42), computed independently from the reference C code.
  Rng r(42);
  EXPECT_EQ(r.next(), 0x15780b2e0c2ec716ULL);
  EXPECT_EQ(r.next(), 0x6104d9866d113a7eULL);
  EXPECT_EQ(r.next(), 0xae17533239e499a1ULL);
  Rng z(0);
  EXPECT_EQ(z.next(), 0x99ec5f36cb75f2b4ULL);
}

TEST(Rng, SameSeedSameSequence) {
  Rng a(123), b(123), c(124);
  bool differs = false;
  for (int k = 0; k < 100; ++k) {
    const double x = a.normal(0, 1);
    EXPECT_EQ(x, b.normal(0, 1));
    differs = differs || x != c.normal(0, 1);
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, UniformRangeAndMoments) {
  Rng r(5);
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double x = r.uniform(-2.0, 3.0);
    ASSERT_GE(x, -2.0);
    ASSERT_LT(x, 3.0);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 0.05);          // σ_mean = 5/√12/√n ≈ 0.01
  EXPECT_NEAR(var, 25.0 / 12.0, 0.08);
  EXPECT_EQ(r.uniform(1.5, 1.5), 1.5);
}

TEST(Rng, NormalMoments) {
  Rng r(6);
  double sum = 0, sum2 = 0, sum4 = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double x = r.normal(1.0, 2.0);
    ASSERT_TRUE(std::isfinite(x));
    const double z = (x - 1.0) / 2.0;
    sum += z;
    sum2 += z * z;
    sum4 += z * z * z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.03);
  EXPECT_NEAR(sum2 / n, 1.0, 0.04);
  EXPECT_NEAR(sum4 / n, 3.0, 0.25);  // kurtosis of a normal
}

TEST(Rng, SplitGivesIndependentDeterministicStreams) {
  const Rng parent(77);
  Rng s1 = parent.split(1), s1b = parent.split(1), s2 = parent.split(2);
  std::set<std::uint64_t> seen;
  for (int k = 0; k < 50; ++k) {
    const std::uint64_t a = s1.next();
    EXPECT_EQ(a, s1b.next());
    seen.insert(a);
    seen.insert(s2.next());
  }
  EXPECT_EQ(seen.size(), 100u);  // no overlap between the streams' first outputs
  EXPECT_NE(Rng(77).next(), parent.split(0).next());  // a child is not a copy of the parent
}

TEST(Rng, HashNormalIsACounterBasedStandardNormal) {
  EXPECT_EQ(hashNormal(1, 2, 3, 4), hashNormal(1, 2, 3, 4));
  EXPECT_NE(hashNormal(1, 2, 3, 4), hashNormal(1, 2, 4, 3));
  EXPECT_NE(hashNormal(1, 2, 3, 4), hashNormal(2, 2, 3, 4));
  double sum = 0, sum2 = 0;
  int n = 0;
  for (std::uint64_t a = 0; a < 20; ++a)
    for (std::uint64_t b = 0; b < 1000; ++b) {
      const double z = hashNormal(9, a, b, 0);
      ASSERT_TRUE(std::isfinite(z));
      sum += z;
      sum2 += z * z;
      ++n;
    }
  EXPECT_NEAR(sum / n, 0.0, 0.03);
  EXPECT_NEAR(sum2 / n, 1.0, 0.04);
  // Neighbouring counters are uncorrelated.
  double cov = 0;
  for (std::uint64_t b = 0; b < 20000; ++b) cov += hashNormal(3, 0, b, 0) * hashNormal(3, 0, b + 1, 0);
  EXPECT_NEAR(cov / 20000, 0.0, 0.03);
  const double u = hashUniform(1, 2, 3, 4);
  EXPECT_GE(u, 0.0);
  EXPECT_LT(u, 1.0);
}

}  // namespace
}  // namespace formsim
