#pragma once
// places.csv of a run folder (written when the escape layer gives the places anew,
// tools/sim/places_csv.hpp): which robot held which formation place from which step. Read
// whole (one row per robot that changed place): `formsim render` and `formsim view` draw each
// robot's place and the neighbour links from it.

#include <cstdint>
#include <string>
#include <vector>

namespace formsim {

struct PlaceChange {
  std::int64_t step = 0;  ///< from this step on (time step·dt)
  double t = 0;           ///< [s]
  int robot = 0, place = 0;
};

/// Reads and checks `path` for a run of `count` robots: the header, steps that never decrease,
/// robots and places in 0..count−1, and after each step's rows every place held by exactly one
/// robot. Throws RunReadError (plot/error.hpp) "PATH:LINE: ...".
std::vector<PlaceChange> readPlaceChanges(const std::string& path, int count);

/// Applies the changes of steps up to `step` that follow index `next` of `changes` to
/// place_of (robot -> place; made the identity for `count` robots when its size differs) and
/// returns the new `next`. Steps must be asked in increasing order.
std::size_t applyPlaceChanges(const std::vector<PlaceChange>& changes, std::int64_t step, std::size_t next, int count,
                              std::vector<int>& place_of);

}  // namespace formsim
