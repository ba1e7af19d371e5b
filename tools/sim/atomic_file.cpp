#include "sim/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace formsim {

void writeFileAtomically(const std::string& path, std::string_view content) { os::writeFileAtomically(path, content); }

os::Dir openOutputFolder(const std::string& dir, const std::string& what) {
  os::Dir d = os::Dir::open(dir, /*create=*/true);
  d.lock(what);
  if (::faccessat(d.fd(), ".", W_OK | X_OK, 0) != 0)
    throw os::FileError("cannot write in output directory " + dir + ": " + std::strerror(errno));
  return d;
}

void prepareOutputDirectory(const std::string& dir) {
  const os::Dir d = os::Dir::open(dir, /*create=*/true);
  if (::faccessat(d.fd(), ".", W_OK | X_OK, 0) != 0)
    throw os::FileError("cannot write in output directory " + dir + ": " + std::strerror(errno));
}

}  // namespace formsim
