#pragma once
// Files that are either whole or absent: written to "<path>.tmp", flushed, then renamed over
// <path> (rename is atomic on POSIX file systems), so a crash never leaves a half file that
// looks whole.

#include <string>
#include <string_view>

namespace formsim {

/// Throws std::runtime_error naming the path and the reason (e.g. a full disk).
void writeFileAtomically(const std::string& path, std::string_view content);

/// Creates the directory (and parents) and checks that a file can be written in it.
/// Throws std::runtime_error naming the directory and the reason.
void prepareOutputDirectory(const std::string& dir);

}  // namespace formsim
