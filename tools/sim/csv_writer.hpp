#pragma once
// Streaming CSV output for the per-step files (trajectory.csv, leader.csv, metrics.csv).
// Rows reach the file whole, in one write each batch, so a folder whose process was killed
// holds only whole rows. A write that fails (a full disk, the file size limit, an I/O error)
// cuts the file back to the end of its last whole row, or of its last whole step for a writer
// that groups its rows by step, and the writer stops: the file never ends inside a row. Numbers are written with std::to_chars: the shortest text that reads back to the same
// double, with no locale and no per-row allocation, so outputs are byte-identical run to run.

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "os/dir.hpp"

namespace formsim {

/// A failed write of a CSV file (CsvWriter). what() is "cannot write PATH: REASON"; the file
/// was cut back to its last whole row (or step) before this was thrown.
struct CsvWriteError : std::runtime_error {
  CsvWriteError(const std::string& path, int error);
  std::string path;  ///< the file, as the writer was given it
  int error;         ///< errno of the failed write (ENOSPC, EFBIG, EIO, ...)
};

/// A number as every CSV file of formsim writes it (CsvWriter::field, the sweep's summaries):
/// the shortest text that reads back to the same double (std::to_chars), no locale.
std::string csvNumber(double value);

class CsvWriter {
 public:
  /// Opens `path` for writing (truncates; O_NOFOLLOW: a symbolic link there is an error).
  /// Throws std::runtime_error naming the path.
  /// `whole_steps`: the rows come in groups that end with endStep(), and a failed write cuts
  /// the file back to the end of the last whole group (a step of trajectory.csv is a row per
  /// robot), not only of the last whole row.
  CsvWriter(const std::string& path, const std::vector<std::string>& header, bool whole_steps = false);
  /// Creates `name` in the open folder (os::Dir::createStream: a fresh file, an old file or
  /// planted link of that name unlinked, never followed). Throws std::runtime_error.
  CsvWriter(const os::Dir& folder, const std::string& name, const std::vector<std::string>& header,
            bool whole_steps = false);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  CsvWriter& field(double value);
  CsvWriter& field(long long value);
  CsvWriter& field(int value) { return field(static_cast<long long>(value)); }
  CsvWriter& empty();  ///< an empty field (a missing value)
  void endRow();
  /// The rows since the last endStep() are one whole step (only with whole_steps).
  void endStep();
  /// Writes every whole row buffered to the file (a row being written stays buffered: the
  /// file only ever holds whole rows) and flushes it; throws on a write error (e.g. a full
  /// disk) naming the path.
  void flush();
  /// For a run that ends early: writes the whole steps buffered and cuts the file back to the
  /// end of the last whole step (rows of a step that was being written are dropped). Throws
  /// like flush().
  void endAtLastStep();
  /// flush() and close; throws like flush().
  void close();
  /// Whether the writer has stopped: a write failed (the file is cut back), or
  /// endAtLastStep() ended it; nothing more is written.
  bool failed() const { return failed_; }
  /// After endAtLastStep() or a failed write (with whole_steps): how many steps the file
  /// holds whole (the header not counted), else -1.
  std::int64_t stepsInFile() const { return file_mark_ < 0 ? -1 : file_mark_; }
  /// Cuts the ended file back to its first `steps` steps, so that all files of a run that
  /// ended early end at the same step. Does nothing when it holds no more, or when that step
  /// is older than the last 65,536 (then it keeps its own end).
  void cutToSteps(std::int64_t steps);
  const std::string& path() const { return path_; }

 private:
  void writeHeader(const std::vector<std::string>& header);
  void separator();
  void spill();
  /// Writes buffer_[0, n) to the file; on an error cuts the file back and throws CsvWriteError.
  void writeOut(std::size_t n);
  /// The end of the last whole row (or step) among the first `size` bytes of the file.
  std::uint64_t lastWholeEnd(std::uint64_t size, std::size_t written_now);
  std::string path_;
  bool whole_steps_ = false;
  bool failed_ = false;
  std::uint64_t flushed_ = 0;  ///< bytes in the file: whole rows (with whole_steps, a batch may end inside a step)
  /// With whole_steps: where each of the last kMarkWindow steps ends in the file (file offsets,
  /// non-decreasing), step i at marks_[i % kMarkWindow]; step 0 is the header.
  static constexpr std::int64_t kMarkWindow = 1 << 16;
  std::vector<std::uint64_t> marks_;
  std::int64_t mark_count_ = 0;  ///< steps ended so far (the header counts as step 0)
  std::int64_t file_mark_ = -1;  ///< after a cut: the last step the file holds whole
  /// The last step that ends at or before `size` in the file, and its end; {-1, 0} if that
  /// step is older than the window.
  std::pair<std::int64_t, std::uint64_t> lastStepWithin(std::uint64_t size) const;
  std::FILE* file_ = nullptr;
  std::vector<char> buffer_;
  std::size_t used_ = 0;
  std::size_t row_begin_ = 0;  ///< where the row being written starts in buffer_
  bool row_start_ = true;
};

}  // namespace formsim
