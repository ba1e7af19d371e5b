#pragma once
// The run's pre-flight: everything about the machine that can make a run fail before it
// starts, checked before the output folder is touched, so that a run refused for it (exit 2)
// leaves the disk exactly as it was. The facts of the scenario itself (counts, ranges,
// strings) are the loader's checks; these are the environment's:
//   - the external programs the outputs need are on PATH (ffmpeg for video);
//   - the output folder is usable: an existing directory we may write in, or a path whose
//     nearest existing ancestor is one (not a file, not read-only);
//   - the names formsim writes inside it are not in the way (a directory called
//     metrics.json, a file called frames).

#include <string>

#include "scenario/spec.hpp"

namespace formsim {

/// Throws std::runtime_error naming the path or program and the reason. Touches nothing.
void checkRunEnvironment(const ScenarioSpec& spec, const std::string& out_dir);

/// The same path checks for one subfolder of a run folder that a later step writes
/// (`frames`, `plots`): a directory we may write in, or absent.
void checkOutputSubfolder(const std::string& out_dir, const std::string& name);

}  // namespace formsim
