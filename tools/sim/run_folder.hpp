#pragma once
// The output-folder policy (docs/outputs.md, "One run per folder"), as git and ffmpeg do it:
// a folder never holds the files of two runs.
//
// - A folder that holds a run — any file or folder of formsim's names below (metrics.json,
//   trajectory.csv, frames/, ...) — is refused (RunFolderError, exit 2, nothing touched)
//   unless `force`; then those files are removed first, so stale frames of an earlier run
//   never survive beside new CSVs.
// - Only formsim's names are ever removed: a user's other files in the folder (and in
//   frames/ and plots/) stay. A folder that holds other files but no run is used as it is:
//   formsim writes beside them and never touches them.
// - The run's input files are never removed or replaced: an input that is one of the
//   entries formsim would replace or remove (the same file, by device and inode, whatever
//   path or link leads to it) is refused, with or without `force`.

#include <stdexcept>
#include <string>
#include <vector>

#include "os/dir.hpp"

namespace formsim {

/// A folder the policy refuses; the message says why and what to do.
struct RunFolderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The file names formsim writes at the top of a run folder (a run of any command, with any
/// outputs); frames/ and plots/ are its folders.
const std::vector<std::string>& runFileNames();

/// The formsim entries present in the folder, for messages ("metrics.json", "frames/").
std::vector<std::string> runEntriesIn(const os::Dir& folder);

/// Applies the policy to the opened (and locked) folder: throws RunFolderError when an input
/// (a path, as given) is among formsim's entries in it, or when it holds a run and !force;
/// with force, removes formsim's entries (files of formsim's names and their temporaries,
/// frames/frame_*.png, plots/ files of plot's kinds, render/video.mp4 and
/// render/frames/frame_*.png; each of those folders itself when it is then empty). `flag` names the option in messages ("--force").
void claimRunFolder(const os::Dir& folder, bool force, const std::vector<std::string>& inputs,
                    const std::string& flag = "--force");

/// The same checks for a folder that does not have to exist yet, touching nothing: for the
/// commands that check every run folder before starting any run (reproduce, sweep).
void checkRunFolder(const std::string& path, bool force, const std::vector<std::string>& inputs,
                    const std::string& flag = "--force");

/// For the commands that write many run folders under one output folder (reproduce,
/// challenge), with --force: below `root`, every folder that holds a run and is not one of
/// `keep` (paths relative to root, "beyond_corner/rotation_on_seed3"; a kept folder's whole
/// subtree is kept) loses formsim's entries as claimRunFolder would remove them, and is
/// removed itself when nothing is left in it. Folders that hold no run are searched down to
/// `depth` levels (and removed when that empties them); a user's files are never removed. A
/// re-run with fewer seeds or scenarios then leaves no stale runs beside the new ones.
void removeStaleRuns(const std::string& root, const std::vector<std::string>& keep, int depth);

}  // namespace formsim
