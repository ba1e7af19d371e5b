#pragma once
// places.csv (docs/outputs.md), written by `formsim run` when the escape layer gives the places
// anew (controller.escape with reassign_period > 0): which robot holds which formation place,
// so that `formsim render` and `formsim view` draw each robot's place and the neighbour links
// as the run had them.
//   places.csv  step, t, robot, place: from that step on, robot holds place (the offset
//               formation.offsets[place] and that place's neighbours). Only changes are
//               written; before its first row a robot holds the place of its own index.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/csv_writer.hpp"
#include "sim/simulation.hpp"

namespace formsim {

/// The header of places.csv: step, t, robot, place.
const std::vector<std::string>& placesColumns();

/// Whether a run of this spec writes places.csv.
bool writesPlaces(const ScenarioSpec& spec);

/// Appends a row for every robot whose place differs from `held` at the simulation's current
/// step (call after senseAndControl), then sets `held` to the simulation's places.
void writePlaceChanges(CsvWriter& out, const Simulation& sim, std::vector<int>& held);

}  // namespace formsim
