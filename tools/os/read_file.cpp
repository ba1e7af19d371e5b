// Bounded reads of a stranger's files (os/read_file.hpp).
#include "os/read_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "os/printable.hpp"

namespace formsim::os {
namespace {

std::string kindOf(mode_t m) {
  if (S_ISDIR(m)) return "a folder";
  if (S_ISFIFO(m)) return "a named pipe (FIFO)";
  if (S_ISSOCK(m)) return "a socket";
  if (S_ISCHR(m) || S_ISBLK(m)) return "a device";
  return "not a regular file";
}

std::optional<std::string> readOpened(int dir_fd, const std::string& name, const std::string& shown,
                                      std::size_t max_bytes) {
  // lstat first: a FIFO must not even be opened (O_NONBLOCK covers a reader-side open, but
  // a device's open may have side effects), a link is named as one.
  struct stat st;
  if (::fstatat(dir_fd, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) {
    if (errno == ENOENT) return std::nullopt;
    throw FileError("cannot read " + printable(shown) + ": " + std::strerror(errno));
  }
  if (S_ISLNK(st.st_mode))
    throw FileError(printable(shown) + " is a symbolic link (formsim reads only the folder's own files, never "
                    "what a link points to)");
  if (!S_ISREG(st.st_mode)) throw FileError(printable(shown) + " is " + kindOf(st.st_mode) + ", not a regular file");
  const int fd = ::openat(dir_fd, name.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENOENT) return std::nullopt;
    throw FileError("cannot read " + printable(shown) + ": " + std::strerror(errno));
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  // The same checks on what was opened (the entry may have been replaced in between).
  if (::fstat(fd, &st) != 0) throw FileError("cannot read " + printable(shown) + ": " + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw FileError(printable(shown) + " is " + kindOf(st.st_mode) + ", not a regular file");
  const auto too_large = [&] {
    return FileError(printable(shown) + " is larger than " + std::to_string(max_bytes) +
                     " bytes, the most formsim reads of this file");
  };
  if (static_cast<unsigned long long>(st.st_size) > max_bytes) throw too_large();
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t got = 0;
  for (;;) {
    if (got == text.size()) {
      if (text.size() > max_bytes) throw too_large();
      text.resize(std::min(max_bytes + 1, text.size() + 4096));  // it grew: read on, up to the limit + 1
    }
    const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw FileError("cannot read " + printable(shown) + ": " + std::strerror(errno));
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  if (got > max_bytes) throw too_large();
  text.resize(got);
  return text;
}

}  // namespace

std::optional<std::string> readOwnFile(const Dir& folder, const std::string& name, std::size_t max_bytes) {
  return readOpened(folder.fd(), name, folder.pathOf(name), max_bytes);
}

std::optional<std::string> readOwnFile(const std::string& path, std::size_t max_bytes) {
  return readOpened(AT_FDCWD, path, path, max_bytes);
}

}  // namespace formsim::os
