#pragma once
// Reading the numeric CSV files of a run folder (trajectory.csv, leader.csv, series.csv) one
// row at a time, with errors that name the file and the line. The files are the CsvWriter's
// (tools/sim/csv_writer.hpp): a fixed header, then rows of numbers written by std::to_chars, no
// quoting; an empty field is a missing value. Numbers are parsed with std::from_chars, so
// the C locale applies whatever the process's locale is.

#include <cstddef>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace formsim {

class PlotCsvReader {
 public:
  /// Opens `path` (shown as given in messages) and checks its first line against `header`
  /// (the exact column names, comma-separated). Throws RunReadError for a missing or
  /// unreadable file, an empty file or another header. With `min_columns` < header.size(),
  /// the file's header may also be the first min_columns.. names of `header` (an older
  /// formsim's file: columns are only ever appended); columns() says how many it has.
  PlotCsvReader(std::string path, const std::vector<std::string>& header, std::size_t min_columns = 0);

  /// Number of columns of this file's header (rows have exactly as many fields).
  std::size_t columns() const { return header_.size(); }

  /// Reads the next data row; false at the end of the file. Throws RunReadError
  /// ("PATH:LINE: expected 11 fields, found 9") for a row with another field count.
  bool next();

  /// Line number of the current row (the header is line 1).
  std::size_t line() const { return line_; }
  const std::string& path() const { return path_; }

  /// Field i of the current row as a finite number; throws RunReadError naming the column
  /// for an empty field or text that is not a number.
  double number(std::size_t i) const;
  /// Field i as a finite number, or nothing when the field is empty.
  std::optional<double> optionalNumber(std::size_t i) const;
  /// Field i as an integer (digits, optional sign); throws RunReadError otherwise.
  long long integer(std::size_t i) const;

  /// Throws RunReadError "PATH:LINE: what".
  [[noreturn]] void fail(const std::string& what) const;

 private:
  std::string path_;
  std::vector<std::string> header_;
  std::ifstream in_;
  std::string text_;
  std::vector<std::string_view> fields_;
  std::size_t line_ = 0;
};

}  // namespace formsim
