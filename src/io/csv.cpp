#include "io/csv.hpp"

#include <algorithm>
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

// Where a reader's bytes come from: a file through zlib (which reads a gzip file decompressed
// and any other file as it is), or a text in memory.
struct CsvSource {
  std::string file;  // "" for a text
  std::unique_ptr<gzFile_s, int (*)(gzFile)> gz{nullptr, gzclose};
  std::string_view text;

  // Appends up to a chunk to `out`; false at the end. A gzip stream cut short reads as far as
  // it goes, then reports Z_BUF_ERROR; zlib's message starts with the path.
  bool read(std::string& out) {
    if (!gz) {
      if (text.empty()) return false;
      const std::size_t n = std::min<std::size_t>(text.size(), kChunk);
      out.append(text.substr(0, n));
      text.remove_prefix(n);
      return true;
    }
    char buf[kChunk];
    const int n = gzread(gz.get(), buf, sizeof buf);
    int code = Z_OK;
    std::string why = gzerror(gz.get(), &code);
    if (n < 0 || code != Z_OK) {
      if (why.starts_with(file + ": ")) why.erase(0, file.size() + 2);
      throw InputError(file + ": cannot be read (" + why + ")");
    }
    out.append(buf, std::size_t(n));
    return n > 0;
  }
  static constexpr std::size_t kChunk = 1 << 16;
};

namespace {

// The cells of a line, split at every comma, into `cells`.
void split(std::string_view line, std::vector<std::string_view>& cells) {
  cells.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(
        line.substr(start, comma == std::string_view::npos ? line.npos : comma - start));
    if (comma == std::string_view::npos) return;
    start = comma + 1;
  }
}

}  // namespace

std::optional<double> finite_number(std::string_view s) {
  double x = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (s.empty() || ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(x))
    return std::nullopt;
  return x;
}

CsvReader::CsvReader(const std::string& file)
    : name_(file), source_(std::make_unique<CsvSource>()) {
  if (std::filesystem::is_directory(file)) throw InputError(file + ": is a folder, not a file");
  source_->file = file;
  source_->gz.reset(gzopen(file.c_str(), "rb"));
  if (!source_->gz) throw InputError(file + ": cannot be read");
  next();  // the header
}

CsvReader::CsvReader(const std::string& text, const std::string& name)
    : name_(name), source_(std::make_unique<CsvSource>()) {
  source_->text = text;
  next();
}

CsvReader::~CsvReader() = default;

bool CsvReader::refill() {
  buffer_.erase(0, pos_);
  pos_ = 0;
  return source_->read(buffer_);
}

bool CsvReader::read_line(std::string_view& line) {
  for (;;) {
    std::size_t end = buffer_.find('\n', pos_);
    while (end == std::string::npos) {
      const std::size_t searched = buffer_.size() - pos_;
      if (!refill()) {
        if (pos_ == buffer_.size()) return false;
        end = buffer_.size();  // the last line, without its newline
        break;
      }
      end = buffer_.find('\n', searched);
    }
    line = std::string_view(buffer_).substr(pos_, end - pos_);
    pos_ = std::min(end + 1, buffer_.size());
    if (line_ == 0) line = without_bom(line);
    ++line_;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!line.empty()) return true;
  }
}

bool CsvReader::next() {
  std::string_view line;
  if (!read_line(line)) {
    if (columns_.empty()) throw InputError(name_ + ": is empty");
    if (rows_ == 0) throw InputError(name_ + ": has no rows, only the header");
    return false;
  }
  split(line, cells_);
  if (columns_.empty()) {
    std::set<std::string_view> seen;
    const std::string where = name_ + ": line " + std::to_string(line_) + ": ";
    for (const std::string_view c : cells_) {
      if (c.empty()) throw InputError(where + "empty column name");
      if (!seen.insert(c).second)
        throw InputError(where + "duplicate column '" + std::string(c) + "'");
    }
    columns_.assign(cells_.begin(), cells_.end());
    return true;
  }
  if (cells_.size() != columns_.size())
    throw InputError(name_ + ": line " + std::to_string(line_) + ": " +
                     std::to_string(cells_.size()) + " cells, the header has " +
                     std::to_string(columns_.size()));
  ++rows_;
  return true;
}

bool CsvReader::has(const std::string& column) const {
  return std::find(columns_.begin(), columns_.end(), column) != columns_.end();
}

std::size_t CsvReader::index(const std::string& column) const {
  const auto found = std::find(columns_.begin(), columns_.end(), column);
  if (found == columns_.end())
    throw InputError(name_ + ": column '" + column + "': not in the header");
  return static_cast<std::size_t>(found - columns_.begin());
}

void CsvReader::fail(std::size_t k, const std::string& reason) const {
  throw InputError(name_ + ": line " + std::to_string(line_) + ": column '" + columns_[k] +
                   "': " + reason);
}

double CsvReader::number(std::size_t k) const {
  const std::optional<double> x = finite_number(cells_[k]);
  if (!x) fail(k, "'" + std::string(cells_[k]) + "' is not a finite number");
  return *x;
}

CsvTable CsvTable::read(const std::string& file,
                        const std::optional<std::vector<std::string>>& keep) {
  CsvReader reader(file);
  return from(reader, keep);
}

CsvTable CsvTable::parse(const std::string& text, const std::string& name) {
  CsvReader reader(text, name);
  return from(reader, std::nullopt);
}

CsvTable CsvTable::from(CsvReader& reader, const std::optional<std::vector<std::string>>& keep) {
  CsvTable t;
  t.name_ = reader.name();
  std::vector<std::size_t> held;  // the reader's indices of the columns held
  for (std::size_t k = 0; k < reader.columns().size(); ++k) {
    const std::string& c = reader.columns()[k];
    if (keep && std::find(keep->begin(), keep->end(), c) == keep->end()) continue;
    held.push_back(k);
    t.columns_.push_back(c);
  }
  while (reader.next()) {
    for (const std::size_t k : held) {
      t.text_.append(reader.cell(k));
      t.ends_.push_back(t.text_.size());
    }
    t.line_of_row_.push_back(reader.line());
  }
  return t;
}

std::string_view CsvTable::cell(std::size_t row, std::size_t k) const {
  const std::size_t i = row * columns_.size() + k;
  const std::size_t begin = i == 0 ? 0 : ends_[i - 1];
  return std::string_view(text_).substr(begin, ends_[i] - begin);
}

bool CsvTable::has(const std::string& column) const {
  return std::find(columns_.begin(), columns_.end(), column) != columns_.end();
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
  out.reserve(rows());
  for (std::size_t r = 0; r < rows(); ++r) {
    const std::optional<double> x = finite_number(cell(r, k));
    if (!x) fail(r, column, "'" + std::string(cell(r, k)) + "' is not a finite number");
    out.push_back(*x);
  }
  return out;
}

std::vector<double> CsvTable::increasing(const std::string& column) const {
  std::vector<double> out = numbers(column);
  const std::size_t k = index(column);
  for (std::size_t r = 1; r < out.size(); ++r)
    if (!(out[r] > out[r - 1]))
      fail(r, column,
           std::string(cell(r, k)) + " is not greater than " + std::string(cell(r - 1, k)) +
               " on line " + std::to_string(line_of_row_[r - 1]) + " (rows out of order)");
  return out;
}

std::vector<std::string> CsvTable::text(const std::string& column) const {
  const std::size_t k = index(column);
  std::vector<std::string> out;
  out.reserve(rows());
  for (std::size_t r = 0; r < rows(); ++r) out.emplace_back(cell(r, k));
  return out;
}

}  // namespace biped9::io
