#include "sim/csv_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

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

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& header)
    : path_(path), buffer_(kBufferSize) {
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

CsvWriter::CsvWriter(const os::Dir& folder, const std::string& name, const std::vector<std::string>& header)
    : path_(folder.pathOf(name)), buffer_(kBufferSize) {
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

void CsvWriter::spill() {
  // Only whole rows reach the file; the row being written moves to the front of the buffer.
  // A row longer than half the buffer grows it instead (no row of formsim comes near 1 MiB).
  if (row_begin_ == 0) {
    if (used_ + kMaxField + 1 > buffer_.size()) buffer_.resize(2 * buffer_.size());
    return;
  }
  if (std::fwrite(buffer_.data(), 1, row_begin_, file_) != row_begin_) {
    throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
  }
  std::memmove(buffer_.data(), buffer_.data() + row_begin_, used_ - row_begin_);
  used_ -= row_begin_;
  row_begin_ = 0;
  if (used_ + kMaxField + 1 > buffer_.size()) buffer_.resize(2 * buffer_.size());
}

void CsvWriter::flush() {
  if (!file_) return;
  spill();
  if (std::fflush(file_) != 0) throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
}

void CsvWriter::close() {
  if (!file_) return;
  flush();
  const int rc = std::fclose(file_);
  file_ = nullptr;
  if (rc != 0) throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
}

}  // namespace formsim
