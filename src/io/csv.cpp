#include "io/csv.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>
#include <set>

#include <zlib.h>

#include "io/input_error.hpp"
#include "io/part_file.hpp"
#include "io/utf8_bom.hpp"

namespace biped9::io {

void append_number(std::string& line, double x) {
  char buf[32];
  if (x == 0.0) x = 0.0;  // no "-0"
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  line.append(buf, end);
}

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns)
    : path_(path) {
  file_ = std::fopen(part_path(path).c_str(), "wb");
  if (!file_) fail_write(path, std::strerror(errno));
  std::string header;
  for (std::size_t i = 0; i < columns.size(); ++i) header += (i ? "," : "") + columns[i];
  write_line(header);
}

CsvWriter::~CsvWriter() {
  if (file_) {
    std::fclose(file_);
    discard_part(path_);
  }
}

void CsvWriter::write_line(std::string_view line) {
  std::fwrite(line.data(), 1, line.size(), file_);
  std::fputc('\n', file_);
}

void CsvWriter::commit() {
  const bool ok = std::fflush(file_) == 0 && !std::ferror(file_);
  const int error = errno;
  std::fclose(file_);
  file_ = nullptr;
  if (!ok) {
    discard_part(path_);
    fail_write(path_, std::strerror(error));
  }
  commit_part(path_);
}

CsvTable CsvTable::read(const std::string& file) {
  if (std::filesystem::is_directory(file)) throw InputError(file + ": is a folder, not a file");
  // zlib reads a gzip file decompressed and any other file as it is.
  const std::unique_ptr<gzFile_s, int (*)(gzFile)> in(gzopen(file.c_str(), "rb"), gzclose);
  if (!in) throw InputError(file + ": cannot be read");
  std::string text;
  char buf[1 << 16];
  int n;
  while ((n = gzread(in.get(), buf, sizeof buf)) > 0) text.append(buf, std::size_t(n));
  // A gzip stream cut short reads as far as it goes, then reports Z_BUF_ERROR; zlib's message
  // starts with the path.
  int code = Z_OK;
  std::string why = gzerror(in.get(), &code);
  if (why.starts_with(file + ": ")) why.erase(0, file.size() + 2);
  if (n < 0 || code != Z_OK) throw InputError(file + ": cannot be read (" + why + ")");
  return parse(text, file);
}

namespace {

std::vector<std::string> split(std::string_view line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.emplace_back(
        line.substr(start, comma == std::string_view::npos ? line.npos : comma - start));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

}  // namespace

CsvTable CsvTable::parse(const std::string& text, const std::string& name) {
  CsvTable t;
  t.name_ = name;
  std::size_t pos = text.size() - without_bom(text).size(), line_no = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = end + 1;
    ++line_no;
    if (line.empty()) continue;
    std::vector<std::string> cells = split(line);
    if (t.columns_.empty()) {
      std::set<std::string> seen;
      for (const auto& c : cells) {
        const std::string where = name + ": line " + std::to_string(line_no) + ": ";
        if (c.empty()) throw InputError(where + "empty column name");
        if (!seen.insert(c).second) throw InputError(where + "duplicate column '" + c + "'");
      }
      t.columns_ = std::move(cells);
    } else if (cells.size() != t.columns_.size()) {
      throw InputError(name + ": line " + std::to_string(line_no) + ": " +
                       std::to_string(cells.size()) + " cells, the header has " +
                       std::to_string(t.columns_.size()));
    } else {
      t.cells_.push_back(std::move(cells));
      t.line_of_row_.push_back(line_no);
    }
  }
  if (t.columns_.empty()) throw InputError(name + ": is empty");
  if (t.cells_.empty()) throw InputError(name + ": has no rows, only the header");
  return t;
}

bool CsvTable::has(const std::string& column) const {
  for (const auto& c : columns_)
    if (c == column) return true;
  return false;
}

std::size_t CsvTable::index(const std::string& column) const {
  for (std::size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i] == column) return i;
  throw InputError(name_ + ": column '" + column + "': not in the header");
}

void CsvTable::fail(std::size_t row, const std::string& column, const std::string& reason) const {
  throw InputError(name_ + ": line " + std::to_string(line_of_row_[row]) + ": column '" + column +
                   "': " + reason);
}

std::vector<double> CsvTable::numbers(const std::string& column) const {
  const std::size_t k = index(column);
  std::vector<double> out;
  out.reserve(cells_.size());
  for (std::size_t r = 0; r < cells_.size(); ++r) {
    const std::string& s = cells_[r][k];
    double x = 0.0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
    if (s.empty() || ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(x))
      fail(r, column, "'" + s + "' is not a finite number");
    out.push_back(x);
  }
  return out;
}

std::vector<double> CsvTable::increasing(const std::string& column) const {
  std::vector<double> out = numbers(column);
  for (std::size_t r = 1; r < out.size(); ++r)
    if (!(out[r] > out[r - 1]))
      fail(r, column,
           cells_[r][index(column)] + " is not greater than " + cells_[r - 1][index(column)] +
               " on line " + std::to_string(line_of_row_[r - 1]) + " (rows out of order)");
  return out;
}

std::vector<std::string> CsvTable::text(const std::string& column) const {
  const std::size_t k = index(column);
  std::vector<std::string> out;
  out.reserve(cells_.size());
  for (const auto& row : cells_) out.push_back(row[k]);
  return out;
}

}  // namespace biped9::io
