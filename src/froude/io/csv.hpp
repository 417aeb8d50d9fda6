// CSV time series: a writer that keeps every finished row on disk (each row is written whole and
// flushed, so a killed run loses nothing but the row being written, and a full disk leaves the file
// at its last complete row) and a reader for numeric CSV files with a
// header line (the project's own output and the validation data in shared/validation-data/).
#pragma once
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace froude::io {

class CsvSeries {
 public:
  // Creates (or truncates) `file` and writes the header line. Column names must be non-empty and
  // free of commas, quotes and line breaks; at least one column. Throws froude::Error otherwise
  // or when the file cannot be opened.
  CsvSeries(const std::filesystem::path& file, std::vector<std::string> columns);
  // Continues an existing file (a resumed run): its header must be these columns and it must hold at
  // least `keep_bytes` bytes; it is cut back to them (the rows written after a checkpoint go) and
  // rows are appended from there. Throws froude::Error otherwise.
  CsvSeries(const std::filesystem::path& file, std::vector<std::string> columns, long long keep_bytes);

  // Appends one row, numbers printed with 10 significant digits ("%.10g"), and flushes it. The row
  // is built in a buffer and written with one unbuffered fwrite: on a short write (a full disk, a
  // file size limit) the file is truncated back to its last complete row and froude::Error names
  // the file, the row and the system's reason. Throws froude::Error too if values.size() !=
  // columns().size(). After a failed write every later row() throws.
  void row(const std::vector<double>& values);
  std::size_t rows() const { return rows_; }  // complete rows on disk
  long long bytes() const { return committed_; }  // bytes on disk in complete lines (header and rows)

  const std::vector<std::string>& columns() const { return columns_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  static std::string header_line(const std::string& where, const std::vector<std::string>& columns);
  struct Closer {
    void operator()(std::FILE* f) const;
  };
  std::filesystem::path file_;
  std::vector<std::string> columns_;
  std::unique_ptr<std::FILE, Closer> out_;
  std::string line_;  // reused row buffer
  long long committed_ = 0;  // bytes on disk in complete lines (header and rows)
  std::size_t rows_ = 0;
  bool failed_ = false;
};

// A numeric CSV file read column-wise: names[i] is the header of columns[i].
struct CsvTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;

  // The column with this header name; throws froude::Error if there is none.
  const std::vector<double>& col(std::string_view name) const;
  bool has(std::string_view name) const;
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
};

// Reads a CSV file: a header line of comma-separated names, then rows of numbers (anything
// std::from_chars reads as a double, plus "nan"/"inf"; a leading '+' is accepted). Handles "\r\n"
// line ends, a UTF-8 byte-order mark, blank lines, surrounding spaces and double-quoted header
// names. Throws froude::Error (with file and line) on a missing header, duplicate names, a row
// with the wrong number of fields or a field that is not a number.
CsvTable read_csv(const std::filesystem::path& file);

}  // namespace froude::io
