#include "plot/place_changes.hpp"

#include "plot/csv_reader.hpp"

namespace formsim {

std::vector<PlaceChange> readPlaceChanges(const std::string& path, int count) {
  PlotCsvReader csv(path, {"step", "t", "robot", "place"});
  const auto n = static_cast<std::size_t>(count);
  std::vector<PlaceChange> changes;
  std::vector<int> place_of(n), holders(n, 1);
  for (std::size_t i = 0; i < n; ++i) place_of[i] = static_cast<int>(i);
  std::int64_t step = -1;
  auto checkPermutation = [&] {
    for (std::size_t p = 0; p < n; ++p) {
      if (holders[p] != 1)
        csv.fail("after the rows of step " + std::to_string(step) + ", place " + std::to_string(p) + " is held by " +
                 std::to_string(holders[p]) + " robots (expected 1)");
    }
  };
  while (csv.next()) {
    const long long k = csv.integer(0);
    const double t = csv.number(1);
    const long long robot = csv.integer(2), place = csv.integer(3);
    if (k < 0) csv.fail("step " + std::to_string(k) + " is negative");
    if (k < step) csv.fail("step " + std::to_string(k) + " is before the previous row's " + std::to_string(step));
    if (robot < 0 || robot >= count)
      csv.fail("robot " + std::to_string(robot) + " out of range 0.." + std::to_string(count - 1));
    if (place < 0 || place >= count)
      csv.fail("place " + std::to_string(place) + " out of range 0.." + std::to_string(count - 1));
    if (k != step && step >= 0) checkPermutation();
    step = k;
    const auto r = static_cast<std::size_t>(robot);
    --holders[static_cast<std::size_t>(place_of[r])];
    place_of[r] = static_cast<int>(place);
    ++holders[static_cast<std::size_t>(place)];
    changes.push_back({k, t, static_cast<int>(robot), static_cast<int>(place)});
  }
  if (step >= 0) checkPermutation();
  return changes;
}

std::size_t applyPlaceChanges(const std::vector<PlaceChange>& changes, std::int64_t step, std::size_t next, int count,
                              std::vector<int>& place_of) {
  if (place_of.size() != static_cast<std::size_t>(count)) {
    place_of.resize(static_cast<std::size_t>(count));
    for (std::size_t i = 0; i < place_of.size(); ++i) place_of[i] = static_cast<int>(i);
  }
  for (; next < changes.size() && changes[next].step <= step; ++next)
    place_of[static_cast<std::size_t>(changes[next].robot)] = changes[next].place;
  return next;
}

}  // namespace formsim
