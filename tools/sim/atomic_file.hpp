#pragma once
// Files that are either whole or absent: written under an unpredictable temporary name in
// the same folder (created with O_EXCL | O_NOFOLLOW), then renamed over <path> (atomic on
// POSIX file systems, and it replaces a planted link instead of following it), so a crash
// never leaves a half file that looks whole. See tools/os/dir.hpp.

#include <string>
#include <string_view>

#include "os/dir.hpp"

namespace formsim {

/// Throws std::runtime_error naming the path and the reason (e.g. a full disk).
void writeFileAtomically(const std::string& path, std::string_view content);

/// Creates the directory (and parents) and checks that a file can be written in it.
/// Throws std::runtime_error naming the directory and the reason.
void prepareOutputDirectory(const std::string& dir);

/// The output folder of a run: created if missing, opened once (its last component must not
/// be a symbolic link), checked writable and locked for as long as the Dir is open, so that a
/// second formsim writing into it fails at once with os::InUseError ("DIR is in use by another
/// formsim run"). Throws os::FileError (a std::runtime_error) naming the folder.
os::Dir openOutputFolder(const std::string& dir, const std::string& what = "formsim run");

}  // namespace formsim
