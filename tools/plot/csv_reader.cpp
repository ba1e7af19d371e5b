#include "plot/csv_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <system_error>

#include "os/signals.hpp"
#include "plot/error.hpp"

namespace formsim {

namespace {

void split(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields.push_back(line.substr(start));
      return;
    }
    fields.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ",") + n;
  return s;
}

// Long rows are cut in messages: the point is to recognise the line, not to print a megabyte.
std::string shown(std::string_view text) {
  constexpr std::size_t kMax = 60;
  if (text.size() <= kMax) return std::string(text);
  return std::string(text.substr(0, kMax)) + "...";
}

bool readLine(std::ifstream& in, std::string& text) {
  if (!std::getline(in, text)) return false;
  if (!text.empty() && text.back() == '\r') text.pop_back();  // a file saved with CRLF line ends
  return true;
}

}  // namespace

PlotCsvReader::PlotCsvReader(std::string path, const std::vector<std::string>& header, std::size_t min_columns)
    : path_(std::move(path)), header_(header) {
  std::error_code ec;
  // A run folder from a stranger: read its own files, not what a planted link points to.
  if (std::filesystem::is_symlink(path_, ec))
    throw RunReadError(path_ + ": is a symbolic link (formsim reads only the run folder's own files)");
  if (!std::filesystem::is_regular_file(path_, ec)) {
    throw RunReadError(path_ + (std::filesystem::exists(path_, ec) ? ": not a regular file" : ": no such file"));
  }
  in_.open(path_, std::ios::binary);
  if (!in_) throw RunReadError(path_ + ": cannot open the file (missing or unreadable)");
  if (!readLine(in_, text_)) throw RunReadError(path_ + ":1: the file is empty (expected the header '" + joined(header_) + "')");
  line_ = 1;
  // An older file: the header's first n names, n >= min_columns (the longest that matches).
  const std::size_t least = min_columns == 0 ? header.size() : std::min(min_columns, header.size());
  for (std::size_t n = header.size(); n-- > least;) {
    if (text_ == joined(header_)) break;
    header_.resize(n);
  }
  if (text_ != joined(header_)) header_ = header;
  if (text_ != joined(header_)) fail("expected the header '" + joined(header_) + "', found '" + shown(text_) + "'");
}

bool PlotCsvReader::next() {
  // Every reader of a run folder (plot, view, render) goes through here: a stop request is
  // seen within a few thousand rows, whatever the file's size.
  if ((line_ & 4095) == 0 && os::stopSignal() != 0)
    throw ReadStopped(path_ + ": reading stopped at line " + std::to_string(line_) + " (a stop was requested)");
  if (!readLine(in_, text_)) {
    if (in_.bad()) fail("read error after this line");
    return false;
  }
  // formsim ends every row with '\n': a last line without one was cut by a kill during the
  // write of a batch (docs/outputs.md, metrics.json says "running"); it is not a row.
  if (in_.eof()) return false;
  ++line_;
  split(text_, fields_);
  if (fields_.size() != header_.size()) {
    fail("expected " + std::to_string(header_.size()) + " fields, found " + std::to_string(fields_.size()));
  }
  return true;
}

std::optional<double> PlotCsvReader::optionalNumber(std::size_t i) const {
  const std::string_view f = fields_.at(i);
  if (f.empty()) return std::nullopt;
  double value = 0;
  const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), value);
  if (ec != std::errc() || end != f.data() + f.size() || !std::isfinite(value)) {
    fail("column '" + header_[i] + "' (field " + std::to_string(i + 1) + "): expected a finite number, found '" +
         shown(f) + "'");
  }
  return value;
}

double PlotCsvReader::number(std::size_t i) const {
  const std::optional<double> v = optionalNumber(i);
  if (!v) fail("column '" + header_[i] + "' (field " + std::to_string(i + 1) + "): expected a number, found an empty field");
  return *v;
}

long long PlotCsvReader::integer(std::size_t i) const {
  const std::string_view f = fields_.at(i);
  long long value = 0;
  const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), value);
  if (f.empty() || ec != std::errc() || end != f.data() + f.size()) {
    fail("column '" + header_[i] + "' (field " + std::to_string(i + 1) + "): expected an integer, found '" + shown(f) +
         "'");
  }
  return value;
}

void PlotCsvReader::fail(const std::string& what) const {
  throw RunReadError(path_ + ":" + std::to_string(line_) + ": " + what);
}

}  // namespace formsim
