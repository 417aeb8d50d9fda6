#include "froude/io/csv.hpp"

#include <sys/types.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>
#include <utility>

#include "froude/core/error.hpp"

namespace froude::io {

namespace {

std::string_view trim(std::string_view s) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields.push_back(trim(line.substr(start)));
      return fields;
    }
    fields.push_back(trim(line.substr(start, comma - start)));
    start = comma + 1;
  }
}

bool parse_double(std::string_view s, double& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, out);
  if (ec == std::errc::result_out_of_range) {
    // Underflow to zero or overflow to infinity: accept what strtod makes of it.
    out = std::strtod(std::string(s).c_str(), nullptr);
    return ptr == end;
  }
  return ec == std::errc() && ptr == end;
}

}  // namespace

void CsvSeries::Closer::operator()(std::FILE* f) const {
  if (f != nullptr) std::fclose(f);
}

std::string CsvSeries::header_line(const std::string& where, const std::vector<std::string>& columns) {
  if (columns.empty()) throw Error(where + "no columns");
  std::string header;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const std::string& c = columns[i];
    if (c.empty() || c.find_first_of(",\"\r\n") != std::string::npos) {
      throw Error(where + "invalid column name '" + c +
                  "' (empty, or contains a comma, quote or line break)");
    }
    if (i > 0) header += ',';
    header += c;
  }
  header += '\n';
  return header;
}

CsvSeries::CsvSeries(const std::filesystem::path& file, std::vector<std::string> columns, long long keep_bytes)
    : file_(file), columns_(std::move(columns)) {
  const std::string where = "CSV '" + file_.string() + "': ";
  const std::string header = header_line(where, columns_);
  std::string kept;
  {
    std::ifstream in(file_, std::ios::binary);
    if (!in) throw Error(where + "cannot open the file to continue it");
    kept.resize(static_cast<std::size_t>(std::max(0LL, keep_bytes)));
    in.read(kept.data(), static_cast<std::streamsize>(kept.size()));
    if (in.gcount() != static_cast<std::streamsize>(kept.size()))
      throw Error(where + "holds fewer than the " + std::to_string(keep_bytes) + " bytes the checkpoint recorded");
  }
  if (kept.compare(0, header.size(), header) != 0 || (!kept.empty() && kept.back() != '\n'))
    throw Error(where + "its header or its last kept row differs from the checkpoint's");
  out_.reset(std::fopen(file_.c_str(), "r+b"));
  if (!out_) throw Error(where + "cannot open: " + std::strerror(errno));
  std::setvbuf(out_.get(), nullptr, _IONBF, 0);
  const int fd = ::fileno(out_.get());
  if (::ftruncate(fd, static_cast<off_t>(keep_bytes)) != 0 || std::fseek(out_.get(), 0, SEEK_END) != 0)
    throw Error(where + "cannot cut it back to the checkpoint: " + std::strerror(errno));
  committed_ = keep_bytes;
  rows_ = static_cast<std::size_t>(std::count(kept.begin(), kept.end(), '\n')) - 1;
}

CsvSeries::CsvSeries(const std::filesystem::path& file, std::vector<std::string> columns)
    : file_(file), columns_(std::move(columns)) {
  const std::string where = "CSV '" + file_.string() + "': ";
  const std::string header = header_line(where, columns_);
  out_.reset(std::fopen(file_.c_str(), "wb"));
  if (!out_) throw Error(where + "cannot create: " + std::strerror(errno));
  // Unbuffered: each fwrite goes to the file at once, so that nothing of a failed row stays in a
  // buffer to be written later, after the truncation.
  std::setvbuf(out_.get(), nullptr, _IONBF, 0);
  if (std::fwrite(header.data(), 1, header.size(), out_.get()) != header.size() ||
      std::fflush(out_.get()) != 0) {
    const int err = errno;
    failed_ = true;
    if (::ftruncate(::fileno(out_.get()), 0) != 0) { /* the error below stands */ }
    throw Error(where + "cannot write the header: " + std::strerror(err != 0 ? err : EIO));
  }
  committed_ = static_cast<long long>(header.size());
}

void CsvSeries::row(const std::vector<double>& values) {
  if (values.size() != columns_.size()) {
    throw Error("CSV '" + file_.string() + "': row has " + std::to_string(values.size()) +
                " values, expected " + std::to_string(columns_.size()));
  }
  line_.clear();
  char buf[40];
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) line_ += ',';
    const int len = std::snprintf(buf, sizeof buf, "%.10g", values[i]);
    line_.append(buf, static_cast<std::size_t>(len));
  }
  line_ += '\n';
  if (failed_)
    throw Error("CSV '" + file_.string() + "': an earlier row could not be written; the file ends at row " +
                std::to_string(rows_));
  errno = 0;
  if (std::fwrite(line_.data(), 1, line_.size(), out_.get()) != line_.size() ||
      std::fflush(out_.get()) != 0) {
    const int err = errno != 0 ? errno : EIO;
    failed_ = true;
    // Whole rows or nothing: cut the part of this row that reached the file.
    const int fd = ::fileno(out_.get());
    const bool cut = ::ftruncate(fd, static_cast<off_t>(committed_)) == 0 &&
                     ::lseek(fd, static_cast<off_t>(committed_), SEEK_SET) >= 0;
    std::clearerr(out_.get());
    throw Error("CSV '" + file_.string() + "': cannot write row " + std::to_string(rows_ + 1) + ": " +
                std::strerror(err) +
                (cut ? "; the file is kept up to its last complete row (" + std::to_string(rows_) + " rows)"
                     : "; the file could not be truncated back to its last complete row"));
  }
  committed_ += static_cast<long long>(line_.size());
  ++rows_;
}

const std::vector<double>& CsvTable::col(std::string_view name) const {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return columns[i];
  }
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw Error("CSV has no column '" + std::string(name) + "' (columns: " + known + ")");
}

bool CsvTable::has(std::string_view name) const {
  for (const auto& n : names) {
    if (n == name) return true;
  }
  return false;
}

CsvTable read_csv(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot open CSV '" + file.string() + "': " + std::strerror(errno));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = std::move(buffer).str();
  if (in.bad()) throw Error("cannot read CSV '" + file.string() + "'");

  std::string_view rest = text;
  if (rest.substr(0, 3) == "\xEF\xBB\xBF") rest.remove_prefix(3);

  CsvTable table;
  bool have_header = false;
  std::size_t line_no = 0;
  while (!rest.empty()) {
    const std::size_t nl = rest.find('\n');
    const std::string_view raw = rest.substr(0, nl);
    rest = nl == std::string_view::npos ? std::string_view{} : rest.substr(nl + 1);
    ++line_no;
    const std::string_view line = trim(raw);
    if (line.empty()) continue;
    const std::string where = "CSV '" + file.string() + "' line " + std::to_string(line_no) + ": ";
    const auto fields = split_fields(line);
    if (!have_header) {
      for (auto f : fields) {
        if (f.size() >= 2 && f.front() == '"' && f.back() == '"') f = f.substr(1, f.size() - 2);
        if (f.empty()) throw Error(where + "empty column name in header");
        if (table.has(f)) throw Error(where + "duplicate column name '" + std::string(f) + "'");
        table.names.emplace_back(f);
      }
      table.columns.resize(table.names.size());
      have_header = true;
      continue;
    }
    if (fields.size() != table.names.size()) {
      throw Error(where + std::to_string(fields.size()) + " fields, expected " +
                  std::to_string(table.names.size()));
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      double v = 0.0;
      if (!parse_double(fields[i], v)) {
        throw Error(where + "field " + std::to_string(i + 1) + " ('" + std::string(fields[i]) +
                    "') is not a number");
      }
      table.columns[i].push_back(v);
    }
  }
  if (!have_header) throw Error("CSV '" + file.string() + "' is empty (no header line)");
  return table;
}

}  // namespace froude::io
