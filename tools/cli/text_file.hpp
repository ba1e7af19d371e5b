#pragma once
// A whole file as text, for the commands that read back what a run wrote (metrics.json,
// run.json): a file that is missing or cannot be read reads as "", and the caller's parse then
// says what is wrong with it (an empty cell, an error naming the folder). The read is
// os::readOwnFile's (bounded, no links, regular files only): a link, a FIFO, a device or a file
// larger than `max_bytes` reads as "" too, without blocking and without reading it whole.

#include <cstddef>
#include <string>

namespace formsim {

/// The most read of a run's metrics.json (it lists each contact event: a few MB for long,
/// crowded runs) and of its run.json (versions and the command line, far below ARG_MAX).
inline constexpr std::size_t kMaxMetricsJsonBytes = std::size_t{256} << 20;
inline constexpr std::size_t kMaxRunJsonBytes = std::size_t{4} << 20;

std::string readTextFile(const std::string& path, std::size_t max_bytes);

}  // namespace formsim
