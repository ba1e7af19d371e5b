// Decimator: at most N samples, first and last kept, evenly spaced, for any length.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "plot/decimator.hpp"

namespace formsim {
namespace {

std::vector<int> decimate(int length, std::size_t max) {
  Decimator<int> d(max);
  for (int k = 0; k < length; ++k) d.push(k);
  EXPECT_EQ(d.count(), length);
  return std::move(d).finish();
}

TEST(PlotDecimator, KeepsEverythingWhenShort) {
  const std::vector<int> r = decimate(10, 10);
  ASSERT_EQ(r.size(), 10u);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(r[static_cast<std::size_t>(k)], k);
  EXPECT_TRUE(decimate(0, 5).empty());
  EXPECT_EQ(decimate(1, 5), std::vector<int>{0});
}

TEST(PlotDecimator, BoundedEvenlySpacedWithFirstAndLast) {
  for (const std::size_t max : {2u, 3u, 4u, 7u, 50u, 2000u}) {
    for (const int length : {2, 3, 5, 11, 64, 65, 1000, 4001, 100003}) {
      SCOPED_TRACE("max " + std::to_string(max) + ", length " + std::to_string(length));
      const std::vector<int> r = decimate(length, max);
      ASSERT_GE(r.size(), 2u);
      EXPECT_LE(r.size(), max);
      EXPECT_EQ(r.front(), 0);
      EXPECT_EQ(r.back(), length - 1);
      // Every gap but the last equals the final stride; the last is no longer than it.
      if (r.size() >= 3) {
        const int stride = r[1] - r[0];
        for (std::size_t i = 1; i + 1 < r.size(); ++i) EXPECT_EQ(r[i] - r[i - 1], stride);
        EXPECT_GT(r.back() - r[r.size() - 2], 0);
        EXPECT_LE(r.back() - r[r.size() - 2], stride);
        // Not wastefully sparse: at least about half the budget is used.
        if (static_cast<std::size_t>(length) > max && max >= 4) {
          EXPECT_GE(r.size(), max / 2);
        }
      }
    }
  }
}

TEST(PlotDecimator, DisplacedSamplesAreReturnedForReuse) {
  Decimator<std::vector<double>> d(4);
  int returned = 0;
  for (int k = 0; k < 100; ++k) {
    if (auto old = d.push(std::vector<double>(3, k))) {
      ++returned;
      EXPECT_EQ(old->size(), 3u);
      EXPECT_LT((*old)[0], k);  // an older sample, never the one just pushed
    }
  }
  EXPECT_GT(returned, 80);
  const auto r = std::move(d).finish();
  // Samples survive compaction whole (the first one too, which is never moved).
  ASSERT_GE(r.size(), 2u);
  for (const auto& v : r) EXPECT_EQ(v.size(), 3u);
  EXPECT_EQ(r.front()[0], 0);
  EXPECT_EQ(r.back()[0], 99);
}

TEST(PlotDecimator, RejectsFewerThanTwo) {
  EXPECT_THROW(Decimator<int>(1), std::invalid_argument);
  EXPECT_THROW(Decimator<int>(0), std::invalid_argument);
}

}  // namespace
}  // namespace formsim
