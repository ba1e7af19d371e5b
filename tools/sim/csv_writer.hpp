#pragma once
// Streaming CSV output for the per-step files (trajectory.csv, leader.csv, metrics.csv).
// Rows reach the file whole, in one write each batch, so a folder whose process was killed
// holds only whole rows. Numbers are written with std::to_chars: the shortest text that reads back to the same
// double, with no locale and no per-row allocation, so outputs are byte-identical run to run.

#include <charconv>
#include <cstdio>
#include <string>
#include <vector>

#include "os/dir.hpp"

namespace formsim {

/// A number as every CSV file of formsim writes it (CsvWriter::field, the sweep's summaries):
/// the shortest text that reads back to the same double (std::to_chars), no locale.
std::string csvNumber(double value);

class CsvWriter {
 public:
  /// Opens `path` for writing (truncates; O_NOFOLLOW: a symbolic link there is an error).
  /// Throws std::runtime_error naming the path.
  CsvWriter(const std::string& path, const std::vector<std::string>& header);
  /// Creates `name` in the open folder (os::Dir::createStream: a fresh file, an old file or
  /// planted link of that name unlinked, never followed). Throws std::runtime_error.
  CsvWriter(const os::Dir& folder, const std::string& name, const std::vector<std::string>& header);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  CsvWriter& field(double value);
  CsvWriter& field(long long value);
  CsvWriter& field(int value) { return field(static_cast<long long>(value)); }
  CsvWriter& empty();  ///< an empty field (a missing value)
  void endRow();
  /// Writes every whole row buffered to the file (a row being written stays buffered: the
  /// file only ever holds whole rows) and flushes it; throws on a write error (e.g. a full
  /// disk) naming the path.
  void flush();
  /// flush() and close; throws like flush().
  void close();
  const std::string& path() const { return path_; }

 private:
  void writeHeader(const std::vector<std::string>& header);
  void separator();
  void spill();
  std::string path_;
  std::FILE* file_ = nullptr;
  std::vector<char> buffer_;
  std::size_t used_ = 0;
  std::size_t row_begin_ = 0;  ///< where the row being written starts in buffer_
  bool row_start_ = true;
};

}  // namespace formsim
