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
  if (marks_.empty()) marks_.resize(static_cast<std::size_t>(kMarkWindow));
  marks_[static_cast<std::size_t>(mark_count_ % kMarkWindow)] = flushed_ + row_begin_;
  ++mark_count_;
}

std::pair<std::int64_t, std::uint64_t> CsvWriter::lastStepWithin(std::uint64_t size) const {
  // Binary search over the window: the marks are non-decreasing.
  std::int64_t lo = std::max<std::int64_t>(0, mark_count_ - kMarkWindow), hi = mark_count_ - 1, found = -1;
  auto at = [&](std::int64_t i) { return marks_[static_cast<std::size_t>(i % kMarkWindow)]; };
  while (lo <= hi) {
    const std::int64_t mid = lo + (hi - lo) / 2;
    if (at(mid) <= size) {
      found = mid;
      lo = mid + 1;
    } else {
      hi = mid - 1;
    }
  }
  return found < 0 ? std::pair<std::int64_t, std::uint64_t>{-1, 0} : std::pair{found, at(found)};
}

void CsvWriter::cutToSteps(std::int64_t steps) {
  if (!whole_steps_ || !file_ || file_mark_ < 0 || steps >= file_mark_ || steps < 0) return;
  if (mark_count_ - steps > kMarkWindow) return;  // older than the window: keep its own end
  const std::uint64_t end = marks_[static_cast<std::size_t>(steps % kMarkWindow)];
  if (::ftruncate(::fileno(file_), static_cast<off_t>(end)) != 0) return;
  flushed_ = end;
  file_mark_ = steps;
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

std::uint64_t CsvWriter::lastWholeEnd(std::uint64_t size, std::size_t written_now) {
  if (whole_steps_) {
    const auto [step, end] = lastStepWithin(size);
    if (step >= 0) {
      file_mark_ = step;
      return end;
    }
    // The file's last whole step is older than the window (steps of a few bytes): whole rows.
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
    throw CsvWriteError(path_, err);
  }
  flushed_ += n;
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
  const std::int64_t last = mark_count_ - 1;
  const std::uint64_t end = marks_[static_cast<std::size_t>(last % kMarkWindow)];
  if (end > flushed_) writeOut(static_cast<std::size_t>(end - flushed_));  // a failure cuts back and throws
  // A step that spill() had already begun in the file is cut off too.
  if (end < flushed_ && ::ftruncate(::fileno(file_), static_cast<off_t>(end)) == 0) flushed_ = end;
  file_mark_ = flushed_ == end ? last : -1;
  // The rest of the buffer belongs to the step that did not end: dropped.
  used_ = row_begin_ = 0;
  row_start_ = true;
  failed_ = true;  // ended: nothing more is written (flush and close do nothing more)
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
