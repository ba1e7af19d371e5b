#pragma once
// The one way formsim reads a file it did not just write itself: the files of a run folder,
// a sweep folder or a scenario given by someone else (docs/security.md, "Reading a stranger's
// folder"). Bounded, no links, regular files only, never blocking:
// - opened with O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, relative to a folder opened without
//   following links (os::Dir) or by a path whose last component must not be a link;
// - a symbolic link, FIFO, socket or device is refused before a byte is read (a FIFO would
//   block for ever, /dev/zero would never end);
// - at most `max_bytes` are read: a larger file (or one that grows while it is read) is refused.
// Messages name the path through printable(), so a hostile name reaches no terminal raw.

#include <cstddef>
#include <optional>
#include <string>

#include "os/dir.hpp"

namespace formsim::os {

/// The whole regular file `name` in `folder`, at most max_bytes long; std::nullopt when there
/// is no such entry. Throws FileError (a link, not a regular file, too large, unreadable).
std::optional<std::string> readOwnFile(const Dir& folder, const std::string& name, std::size_t max_bytes);

/// The same for a path (its last component must not be a link; the folders on the way are the
/// caller's own choice, as a path on the command line is).
std::optional<std::string> readOwnFile(const std::string& path, std::size_t max_bytes);

}  // namespace formsim::os
