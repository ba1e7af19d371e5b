#pragma once
// The one way formsim creates files: relative to a folder opened once (openat), never by
// following a symbolic link inside it. docs/security.md ("Files") says what this guards.
//
// - The folder is opened with O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC (created first if missing),
//   and everything below it is reached from that descriptor: renaming or replacing the path
//   afterwards does not redirect the writes.
// - A file is created fresh: an old entry of that name (file or symbolic link) is unlinked —
//   the link itself, never its target — and the new one is made with O_CREAT | O_EXCL |
//   O_NOFOLLOW, so a link planted in between makes the create fail instead of being followed.
// - A whole file is written under an unpredictable temporary name (".NAME.XXXXXXXX", made with
//   O_EXCL) and renamed over NAME (renameat: atomic, and it replaces a link, not its target).
// - Only a regular file or a link is ever replaced or removed: a device, pipe, socket or folder
//   where formsim's file goes is an error (FileError), never unlinked.
// - A subfolder that is a symbolic link is replaced by a real folder (the link is removed,
//   its target is not touched); one that is a regular file is an error.

#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace formsim::os {

/// A file or folder that cannot be opened, made or written (names the path and the reason).
struct FileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The folder is locked by another formsim process (Dir::lock).
struct InUseError : FileError {
  using FileError::FileError;
};

class Dir {
 public:
  /// Opens the folder `path`, creating it and its parents when `create` and it is missing.
  /// Its last component must not be a symbolic link. Throws FileError.
  static Dir open(const std::string& path, bool create);

  Dir() = default;
  Dir(Dir&& o) noexcept;
  Dir& operator=(Dir&& o) noexcept;
  Dir(const Dir&) = delete;
  Dir& operator=(const Dir&) = delete;
  ~Dir();

  int fd() const { return fd_; }
  /// The path it was opened by (for messages only: files are reached through fd()).
  const std::string& path() const { return path_; }
  /// path() + "/" + name, for messages.
  std::string pathOf(std::string_view name) const;

  /// An exclusive lock on the folder for as long as this Dir is open (flock LOCK_EX | LOCK_NB
  /// on its descriptor). Throws InUseError ("PATH is in use by another formsim run") at once
  /// when another process holds it.
  void lock(const std::string& what = "formsim run");

  /// The subfolder `name` (one component), made when missing if `create`; a symbolic link
  /// there is replaced by a real folder when `create` (else: FileError).
  Dir subdir(const std::string& name, bool create) const;

  /// A new, empty regular file `name` opened for writing (O_CLOEXEC); an old file or link of
  /// that name is unlinked first (see the file comment). Returns the descriptor.
  int createFile(const std::string& name, int mode = 0644) const;
  /// The same, as a stdio stream ("wb").
  std::FILE* createStream(const std::string& name) const;

  /// A new temporary file beside `name` with an unpredictable name (O_EXCL). Returns the fd
  /// and sets temp_name.
  int createTemp(const std::string& name, std::string& temp_name) const;
  /// renameat(temp_name, name) in this folder. Throws FileError (the temp is then removed).
  void commit(const std::string& temp_name, const std::string& name) const;

  /// Writes `content` to `name` atomically (temp + rename). Throws FileError.
  void writeAtomically(const std::string& name, std::string_view content) const;

  /// Overwrites the existing regular file `name` in place (no temporary, no new name) with
  /// `content`, which must not be longer than the file: its blocks are already allocated, so
  /// this works on a full disk or at the file size limit, where writeAtomically cannot. The
  /// file is then cut to the content's length. For metrics.json's last word when the disk is
  /// full (tools/sim/run.cpp); not atomic: a crash in the middle leaves a mixed file.
  /// Throws FileError (also when `content` is longer than the file).
  void overwriteInPlace(const std::string& name, std::string_view content) const;

  /// Opens an existing regular file for reading (O_NOFOLLOW); -1 with errno when not.
  int openRead(const std::string& name) const;

  /// Removes the file or link `name` (unlinkat; never follows a link); no error when missing.
  void remove(const std::string& name) const;
  /// Removes every file or link whose name `match` accepts (not folders).
  void removeMatching(const std::function<bool(const std::string&)>& match) const;
  /// Whether an entry of that name exists (a link counts, whatever it points to).
  bool exists(const std::string& name) const;
  /// Whether `name` is a real folder (not a link to one).
  bool isFolder(const std::string& name) const;

 private:
  Dir(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}
  int fd_ = -1;
  std::string path_;
};

/// What a failed write met, for a message that names the cause: "no space left on device",
/// "the file size limit (ulimit -f) was reached", "the disk quota was exceeded", "an
/// input/output error", else strerror's text.
std::string describeWriteError(int err);

/// Writes `content` to the file `path` atomically: its folder is opened (Dir::open, not
/// created) and Dir::writeAtomically does the rest. A path the user named: a symbolic link or
/// anything but a regular file there is an error, not replaced. Throws FileError.
void writeFileAtomically(const std::string& path, std::string_view content);

}  // namespace formsim::os
