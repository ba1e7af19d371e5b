#pragma once
// The nearest known name to a mistyped one, for "unknown command 'rnu'; did you mean 'run'?".
// Internal to the CLI (not installed).
#include <string>
#include <vector>

namespace formsim::cli {

/// Edit distance with adjacent transpositions (optimal string alignment): insertions,
/// deletions, substitutions and swaps of two neighbouring characters each cost 1, so
/// "rnu" is 1 from "run".
int editDistance(const std::string& a, const std::string& b);

/// The known name closest to `name` if it is close enough to be a typo (distance at most 2,
/// and less than the length of the shorter name), the first in `known` on a tie; else "".
std::string nearestName(const std::string& name, const std::vector<std::string>& known);

}  // namespace formsim::cli
