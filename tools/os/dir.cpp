#include "os/dir.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

namespace formsim::os {

namespace {

std::string why(int err) { return std::strerror(err); }

// "a/b/" -> "a/b"; "/" stays.
std::string withoutTrailingSlashes(std::string p) {
  while (p.size() > 1 && p.back() == '/') p.pop_back();
  return p;
}

void makeParents(const std::string& path) {
  for (std::size_t i = 1; i <= path.size(); ++i) {
    if (i != path.size() && path[i] != '/') continue;
    const std::string prefix = path.substr(0, i);
    if (::mkdir(prefix.c_str(), 0755) != 0 && errno != EEXIST)
      throw FileError("cannot create the folder " + prefix + ": " + why(errno));
  }
}

void checkName(const std::string& name) {
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos)
    throw FileError("not a file name in a folder: '" + name + "'");
}

// 8 characters from [a-z0-9]: 41 bits, from the system's entropy source. Only temporary
// names use it; nothing formsim writes depends on it.
std::string randomSuffix() {
  static thread_local std::random_device device;
  static constexpr char kChars[] = "abcdefghijklmnopqrstuvwxyz0123456789";
  std::string s;
  for (int i = 0; i < 8; ++i) s += kChars[device() % 36];
  return s;
}

// Throws unless `name` is missing, a regular file or a symbolic link: formsim replaces only
// those (never a device, a pipe or a socket someone put there, nor a folder).
void checkReplaceable(int dir_fd, const std::string& name, const std::string& path, bool link_ok = true) {
  struct stat st;
  if (::fstatat(dir_fd, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) return;
  if (S_ISREG(st.st_mode) || (link_ok && S_ISLNK(st.st_mode))) return;
  throw FileError("cannot write " + path + ": " +
                  (S_ISDIR(st.st_mode) ? "it is a folder" : S_ISLNK(st.st_mode) ? "it is a symbolic link" : "it is not a regular file"));
}

}  // namespace

Dir Dir::open(const std::string& path_in, bool create) {
  if (path_in.empty()) throw FileError("the output folder name is empty");
  const std::string path = withoutTrailingSlashes(path_in);
  if (create) {
    const auto slash = path.rfind('/');
    if (slash != std::string::npos && slash > 0) makeParents(path.substr(0, slash));
    if (::mkdir(path.c_str(), 0755) != 0 && errno != EEXIST) throw FileError("cannot create the folder " + path + ": " + why(errno));
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) {
    const int e = errno;
    struct stat st;
    if (::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode))
      throw FileError(path + " is a symbolic link; give the folder itself");
    if (e == ENOTDIR) throw FileError(path + " is not a folder");
    throw FileError("cannot open the folder " + path + ": " + why(e));
  }
  return Dir(fd, path);
}

Dir::Dir(Dir&& o) noexcept : fd_(o.fd_), path_(std::move(o.path_)) { o.fd_ = -1; }
Dir& Dir::operator=(Dir&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.fd_;
    path_ = std::move(o.path_);
    o.fd_ = -1;
  }
  return *this;
}
Dir::~Dir() {
  if (fd_ >= 0) ::close(fd_);
}

std::string Dir::pathOf(std::string_view name) const { return path_ + "/" + std::string(name); }

void Dir::lock(const std::string& what) {
  while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    if (errno == EINTR) continue;
    if (errno == EWOULDBLOCK) throw InUseError(path_ + " is in use by another " + what + " (one run per folder at a time)");
    throw FileError("cannot lock " + path_ + ": " + why(errno));
  }
}

Dir Dir::subdir(const std::string& name, bool create) const {
  checkName(name);
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (create && ::mkdirat(fd_, name.c_str(), 0755) != 0 && errno != EEXIST)
      throw FileError("cannot create the folder " + pathOf(name) + ": " + why(errno));
    const int fd = ::openat(fd_, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd >= 0) return Dir(fd, pathOf(name));
    const int e = errno;
    struct stat st;
    const bool is_link = ::fstatat(fd_, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISLNK(st.st_mode);
    if (is_link && create && attempt == 0) {
      // A link where formsim's folder goes: remove the link (never what it points to).
      if (::unlinkat(fd_, name.c_str(), 0) != 0 && errno != ENOENT)
        throw FileError("cannot replace the symbolic link " + pathOf(name) + ": " + why(errno));
      continue;
    }
    if (is_link) throw FileError(pathOf(name) + " is a symbolic link, not a folder");
    if (e == ENOTDIR) throw FileError(pathOf(name) + " is not a folder");
    throw FileError("cannot open the folder " + pathOf(name) + ": " + why(e));
  }
  throw FileError("cannot create the folder " + pathOf(name) + ": it keeps being replaced");
}

int Dir::createFile(const std::string& name, int mode) const {
  checkName(name);
  checkReplaceable(fd_, name, pathOf(name));
  if (::unlinkat(fd_, name.c_str(), 0) != 0 && errno != ENOENT) {
    const int e = errno;
    throw FileError("cannot write " + pathOf(name) + ": " + (e == EISDIR ? std::string("it is a folder") : why(e)));
  }
  const int fd = ::openat(fd_, name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, mode);
  if (fd < 0) throw FileError("cannot write " + pathOf(name) + ": " + why(errno));
  return fd;
}

std::FILE* Dir::createStream(const std::string& name) const {
  const int fd = createFile(name);
  std::FILE* f = ::fdopen(fd, "wb");
  if (!f) {
    const int e = errno;
    ::close(fd);
    throw FileError("cannot write " + pathOf(name) + ": " + why(e));
  }
  return f;
}

int Dir::createTemp(const std::string& name, std::string& temp_name) const {
  checkName(name);
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string t = "." + name + "." + randomSuffix();
    const int fd = ::openat(fd_, t.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd >= 0) {
      temp_name = std::move(t);
      return fd;
    }
    if (errno != EEXIST) throw FileError("cannot write " + pathOf(name) + ": " + why(errno));
  }
  throw FileError("cannot write " + pathOf(name) + ": no free temporary name");
}

void Dir::commit(const std::string& temp_name, const std::string& name) const {
  if (::renameat(fd_, temp_name.c_str(), fd_, name.c_str()) != 0) {
    const int e = errno;
    ::unlinkat(fd_, temp_name.c_str(), 0);
    throw FileError("cannot write " + pathOf(name) + ": " + why(e));
  }
}

void Dir::writeAtomically(const std::string& name, std::string_view content) const {
  checkReplaceable(fd_, name, pathOf(name));
  std::string temp;
  const int fd = createTemp(name, temp);
  const char* p = content.data();
  std::size_t left = content.size();
  int err = 0;
  while (left > 0) {
    const ssize_t w = ::write(fd, p, left);
    if (w < 0) {
      if (errno == EINTR) continue;
      err = errno;
      break;
    }
    p += w;
    left -= static_cast<std::size_t>(w);
  }
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err != 0) {
    ::unlinkat(fd_, temp.c_str(), 0);
    throw FileError("cannot write " + pathOf(name) + ": " + why(err));
  }
  commit(temp, name);
}

void Dir::overwriteInPlace(const std::string& name, std::string_view content) const {
  checkName(name);
  const int fd = ::openat(fd_, name.c_str(), O_WRONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) throw FileError("cannot write " + pathOf(name) + ": " + why(errno));
  struct stat st;
  int err = 0;
  if (::fstat(fd, &st) != 0) {
    err = errno;
  } else if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    throw FileError("cannot write " + pathOf(name) + ": it is not a regular file");
  } else if (static_cast<std::uint64_t>(st.st_size) < content.size()) {
    ::close(fd);
    throw FileError("cannot write " + pathOf(name) + " in place: " + std::to_string(content.size()) +
                    " bytes do not fit in its " + std::to_string(st.st_size));
  }
  std::size_t done = 0;
  while (err == 0 && done < content.size()) {
    const ssize_t w = ::pwrite(fd, content.data() + done, content.size() - done, static_cast<off_t>(done));
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) err = w < 0 ? errno : EIO;
    else done += static_cast<std::size_t>(w);
  }
  if (err == 0 && ::ftruncate(fd, static_cast<off_t>(content.size())) != 0) err = errno;
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err != 0) throw FileError("cannot write " + pathOf(name) + ": " + why(err));
}

int Dir::openRead(const std::string& name) const {
  return ::openat(fd_, name.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
}

void Dir::remove(const std::string& name) const {
  checkName(name);
  checkReplaceable(fd_, name, pathOf(name));
  if (::unlinkat(fd_, name.c_str(), 0) != 0 && errno != ENOENT)
    throw FileError("cannot remove " + pathOf(name) + ": " + why(errno));
}

void Dir::removeMatching(const std::function<bool(const std::string&)>& match) const {
  const int copy = ::openat(fd_, ".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (copy < 0) throw FileError("cannot list " + path_ + ": " + why(errno));
  DIR* d = ::fdopendir(copy);
  if (!d) {
    const int e = errno;
    ::close(copy);
    throw FileError("cannot list " + path_ + ": " + why(e));
  }
  std::vector<std::string> names;
  while (const dirent* e = ::readdir(d)) {
    const std::string n = e->d_name;
    if (n != "." && n != ".." && match(n)) names.push_back(n);
  }
  ::closedir(d);
  for (const std::string& n : names) {
    struct stat st;
    if (::fstatat(fd_, n.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISDIR(st.st_mode)) continue;
    remove(n);
  }
}

bool Dir::exists(const std::string& name) const {
  struct stat st;
  return ::fstatat(fd_, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0;
}

bool Dir::isFolder(const std::string& name) const {
  struct stat st;
  return ::fstatat(fd_, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISDIR(st.st_mode);
}

std::string describeWriteError(int err) {
  switch (err) {
    case ENOSPC: return "no space left on device";
    case EFBIG: return "the file size limit (ulimit -f) was reached";
    case EDQUOT: return "the disk quota was exceeded";
    case EIO: return "an input/output error";
    default: return why(err);
  }
}

void writeFileAtomically(const std::string& path, std::string_view content) {
  const auto slash = path.rfind('/');
  const std::string folder = slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  Dir d = Dir::open(folder, false);
  // A path the user named: a link there is not replaced (nor followed).
  checkReplaceable(d.fd(), name, path, /*link_ok=*/false);
  d.writeAtomically(name, content);
}

}  // namespace formsim::os
