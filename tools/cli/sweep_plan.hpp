#pragma once
// `formsim sweep`: the plan of a sweep — which runs, in which order, with which arguments.
// Pure (no files, no processes), so it can be tested alone; tools/cli/sweep.hpp runs it.
//
// A sweep is the Cartesian product of the --vary axes (the first axis varies slowest) times the
// seeds 1..N (fastest). Run k (0-based, in that order) is
//   formsim run SCENARIO --seed s --set KEY=VALUE ... --quiet --out DIR/runs/<k>_<KEY=VALUE...>_seed<s>
// and the summary lists runs in that order, whatever order they finished in.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace formsim {

/// One --vary axis: a scenario key (dotted path, as for --set) and its values (YAML text).
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};

/// A --vary argument that is not KEY=A:B:STEPS or KEY=V1,V2,... (a YAML list); the message says why.
struct SweepSyntaxError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// Parses one --vary argument:
///   KEY=A:B:STEPS   STEPS (integer 1..10000) numbers evenly from A to B inclusive (A, B finite;
///                   STEPS = 1 gives A alone); printed with up to 12 significant digits
///   KEY=V1,V2,...   the values of a YAML flow sequence without its brackets: any YAML value,
///                   lists and maps included (false,true; [1, 2],[3, 4]; "a,b",c), none empty;
///                   each kept as flow-style YAML text for --set KEY=VALUE
/// KEY: letters, digits, '_' and dots, no empty part. Throws SweepSyntaxError.
SweepAxis parseVary(const std::string& text);

struct SweepRun {
  std::size_t index = 0;                 ///< position in the sweep's order, 0-based
  std::vector<std::string> values;       ///< one per axis
  std::uint64_t seed = 1;
  std::string name;                      ///< folder under DIR/runs
  std::vector<std::string> overrides;    ///< KEY=VALUE, one per axis
};

/// Every run of the sweep, in order. seeds >= 1; duplicate keys throw SweepSyntaxError.
std::vector<SweepRun> planSweep(const std::vector<SweepAxis>& axes, int seeds);

/// Arguments after the program name for one run: run SCENARIO --seed s --set ... --quiet --out OUT.
std::vector<std::string> runArguments(const std::string& scenario, const SweepRun& run, const std::string& out_dir);

/// A POSIX-shell word: unchanged when made of safe characters, else single-quoted.
std::string shellQuote(const std::string& word);

}  // namespace formsim
