#include "sim/csv_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace formsim {

namespace {
constexpr std::size_t kBufferSize = 1 << 20;
constexpr std::size_t kMaxField = 64;
}  // namespace

std::string csvNumber(double value) {
  char buf[kMaxField];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
  if (ec != std::errc()) return {};  // unreachable: 64 characters hold any double
  return std::string(buf, end);
}

CsvWriteError::CsvWriteError(const std::string& p, int e)
    : std::runtime_error("cannot write " + p + ": " + std::strerror(e)), path(p), error(e) {}

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& header, bool whole_steps)
    : path_(path), whole_steps_(whole_steps), buffer_(kBufferSize) {
  // A path the caller named (it may be a device such as /dev/full): opened in place, but
  // never through a symbolic link.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0644);
  file_ = fd < 0 ? nullptr : ::fdopen(fd, "wb");
  if (!file_) {
    const int e = errno;
    if (fd >= 0) ::close(fd);
    throw std::runtime_error("cannot write " + path + ": " + std::strerror(e));
  }
  writeHeader(header);
}

CsvWriter::CsvWriter(const os::Dir& folder, const std::string& name, const std::vector<std::string>& header,
                     bool whole_steps)
    : path_(folder.pathOf(name)), whole_steps_(whole_steps), buffer_(kBufferSize) {
  file_ = folder.createStream(name);
  writeHeader(header);
}

void CsvWriter::writeHeader(const std::vector<std::string>& header) {
  // No stdio buffer: this class buffers whole rows itself, and a stdio buffer would hand the
  // file a partial row whenever it filled up (seen in a folder after a kill -9).
  std::setvbuf(file_, nullptr, _IONBF, 0);
  for (const std::string& h : header) {
    separator();
    if (used_ + h.size() + 2 > buffer_.size()) buffer_.resize(used_ + h.size() + 2 + kMaxField);
    std::memcpy(buffer_.data() + used_, h.data(), h.size());
    used_ += h.size();
  }
  endRow();
  if (whole_steps_) endStep();  // a file cut back to its header is still a CSV file
}

CsvWriter::~CsvWriter() {
  if (file_) {
    try {
      flush();
    } catch (...) {  // a destructor must not throw; close() reports errors to callers that care
    }
    std::fclose(file_);
  }
}

void CsvWriter::separator() {
  if (used_ + kMaxField > buffer_.size()) spill();
  if (!row_start_) buffer_[used_++] = ',';
  row_start_ = false;
}

CsvWriter& CsvWriter::field(double value) {
  separator();
  auto [end, ec] = std::to_chars(buffer_.data() + used_, buffer_.data() + buffer_.size(), value);
  if (ec != std::errc()) throw std::runtime_error("cannot format a number for " + path_);
  used_ = static_cast<std::size_t>(end - buffer_.data());
  return *this;
}

CsvWriter& CsvWriter::field(long long value) {
  separator();
  auto [end, ec] = std::to_chars(buffer_.data() + used_, buffer_.data() + buffer_.size(), value);
  if (ec != std::errc()) throw std::runtime_error("cannot format a number for " + path_);
  used_ = static_cast<std::size_t>(end - buffer_.data());
  return *this;
}

CsvWriter& CsvWriter::empty() {
  separator();
  return *this;
}

void CsvWriter::endRow() {
  if (used_ + 1 > buffer_.size()) spill();
  buffer_[used_++] = '\n';
  row_start_ = true;
  row_begin_ = used_;
}

void CsvWriter::endStep() {
  if (!whole_steps_) return;
  if (!row_start_) throw std::logic_error("CsvWriter::endStep inside a row of " + path_);
  marks_.push_back(flushed_ + row_begin_);
}

void CsvWriter::spill() {
  // Only whole rows reach the file; the row being written moves to the front of the buffer.
  // A row longer than half the buffer grows it instead (no row of formsim comes near 1 MiB).
  if (row_begin_ == 0) {
    if (used_ + kMaxField + 1 > buffer_.size()) buffer_.resize(2 * buffer_.size());
    return;
  }
  if (failed_) {
    // The file was cut back and ends here: what the caller still writes is dropped.
    used_ = row_begin_ = 0;
    row_start_ = true;
    return;
  }
  writeOut(row_begin_);
  std::memmove(buffer_.data(), buffer_.data() + row_begin_, used_ - row_begin_);
  used_ -= row_begin_;
  row_begin_ = 0;
  if (used_ + kMaxField + 1 > buffer_.size()) buffer_.resize(2 * buffer_.size());
}

std::uint64_t CsvWriter::lastWholeEnd(std::uint64_t size, std::size_t written_now) const {
  if (whole_steps_) {
    // marks_ are in order: the last one inside the file, else the last one written before.
    const auto past = std::upper_bound(marks_.begin(), marks_.end(), size);
    return past == marks_.begin() ? file_step_ : *(past - 1);
  }
  // The newline that ends the last whole row of this write; before it, the file ended at a row.
  for (std::size_t i = written_now; i > 0; --i)
    if (buffer_[i - 1] == '\n') return flushed_ + i;
  return flushed_;
}

void CsvWriter::writeOut(std::size_t n) {
  // write(2) on the descriptor, not stdio: a short write says exactly how much reached the
  // file, which is what the cut below needs.
  const int fd = ::fileno(file_);
  std::size_t done = 0;
  int err = 0;
  while (done < n) {
    const ssize_t w = ::write(fd, buffer_.data() + done, n - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      err = w < 0 ? errno : EIO;
      break;
    }
    done += static_cast<std::size_t>(w);
  }
  if (err != 0) {
    // A full disk (ENOSPC), the file size limit (EFBIG, SIGXFSZ ignored), an I/O error: the
    // part of a row (or step) that got in is cut off, so that the file ends with whole rows
    // and every reader sees the run up to a step boundary. Shrinking a file needs no space.
    failed_ = true;
    const std::uint64_t end = lastWholeEnd(flushed_ + done, done);
    if (end < flushed_ + done) (void)::ftruncate(fd, static_cast<off_t>(end));  // a device (/dev/full) cannot be cut
    flushed_ = end;
    marks_.clear();
    throw CsvWriteError(path_, err);
  }
  flushed_ += n;
  const auto past = std::upper_bound(marks_.begin(), marks_.end(), flushed_);
  if (past != marks_.begin()) {
    file_step_ = *(past - 1);
    marks_.erase(marks_.begin(), past);
  }
}

void CsvWriter::flush() {
  if (!file_ || failed_) return;
  spill();
}

void CsvWriter::endAtLastStep() {
  if (!file_ || failed_) return;
  if (!whole_steps_) {
    flush();
    return;
  }
  const std::uint64_t end = marks_.empty() ? file_step_ : marks_.back();
  if (end > flushed_) writeOut(static_cast<std::size_t>(end - flushed_));
  // A step that spill() had already begun in the file is cut off too.
  if (end < flushed_ && ::ftruncate(::fileno(file_), static_cast<off_t>(end)) == 0) flushed_ = end;
  // The rest of the buffer belongs to the step that did not end: dropped.
  used_ = row_begin_ = 0;
  row_start_ = true;
  marks_.clear();
  file_step_ = flushed_;
}

void CsvWriter::close() {
  if (!file_) return;
  if (failed_) {
    // The failed write was reported when it happened; the file is already cut back.
    std::fclose(file_);
    file_ = nullptr;
    return;
  }
  flush();
  const int rc = std::fclose(file_);
  file_ = nullptr;
  if (rc != 0) throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
}

}  // namespace formsim
