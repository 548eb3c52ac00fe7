// CSV files of biped9: a header line of column names, then one row per sample. Numbers are
// written in the shortest form that reads back to the same double (std::to_chars), so the same
// run gives the same bytes; a column may hold text (the phase). Files are read as a stream
// (CsvReader: a line at a time, from 64 KiB chunks), so that what a reader keeps is only the
// columns and rows it asks for.
#pragma once

#include <cstdio>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace biped9::io {

// Appends x alone, no separator (the caller adds the comma), to a line buffer in the shortest
// form that reads back to the same double; −0 is written as "0".
void append_number(std::string& line, double x);

// Streams rows to a file; the file is written under part_path(path) and renamed into place by
// commit() (io/part_file.hpp), so a failed run leaves no half-written CSV.
class CsvWriter {
 public:
  CsvWriter(const std::string& path, const std::vector<std::string>& columns);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  void write_line(std::string_view line);  // one row, without the newline
  void commit();                           // flush, close, rename into place

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
};

// A CSV file row by row: the header on construction, then next() for each row, whose cells
// stay valid until the next call. Its messages are CsvTable's.
class CsvReader {
 public:
  // Reads FILE, gzipped or not (InputError when it cannot be read, or is a folder).
  explicit CsvReader(const std::string& file);
  // The text of a file named `name` in messages.
  CsvReader(const std::string& text, const std::string& name);
  ~CsvReader();
  CsvReader(const CsvReader&) = delete;
  CsvReader& operator=(const CsvReader&) = delete;

  const std::string& name() const { return name_; }
  const std::vector<std::string>& columns() const { return columns_; }
  bool has(const std::string& column) const;
  // The column's position in the header; InputError ("FILE: column 'c': not in the header").
  std::size_t index(const std::string& column) const;

  // Moves to the next row (InputError for one with the wrong number of cells); false after the
  // last, and InputError when the file has no row at all.
  bool next();
  std::string_view cell(std::size_t k) const { return cells_[k]; }
  // The cell as a finite number, else InputError naming the line and the column.
  double number(std::size_t k) const;
  std::size_t line() const { return line_; }  // of the current row, 1-based, blank lines counted
  [[noreturn]] void fail(std::size_t k, const std::string& reason) const;

 private:
  bool read_line(std::string_view& line);  // the next non-blank line, false at the end
  bool refill();                           // appends a chunk to buffer_, false at the end

  std::string name_;
  std::unique_ptr<struct CsvSource> source_;
  std::string buffer_;
  std::size_t pos_ = 0, line_ = 0, rows_ = 0;
  std::vector<std::string> columns_;
  std::vector<std::string_view> cells_;
};

// The cells of a CSV file in memory: every column, or the ones asked for.
class CsvTable {
 public:
  // Reads FILE, gzipped or not; throws InputError naming the file, the line and the problem
  // (unreadable, empty, a header without rows, a row with the wrong number of cells, duplicate
  // column names). A leading UTF-8 byte order mark is skipped. Every message is "FILE: reason",
  // "FILE: line N: reason" or "FILE: column 'c': reason", N the line in the file (1-based,
  // blank lines counted). With `keep`, only those of its columns that the file has are held
  // (every row is still checked); the others are then not in the table.
  static CsvTable read(const std::string& file,
                       const std::optional<std::vector<std::string>>& keep = std::nullopt);
  static CsvTable parse(const std::string& text, const std::string& name);

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return line_of_row_.size(); }
  // The cells held: rows() × columns().size().
  std::size_t cells() const { return ends_.size(); }
  bool has(const std::string& column) const;
  // A column as numbers; throws InputError for an unknown column ("FILE: column 'c': not in
  // the header") or a cell that is not a finite number ("FILE: line N: column 'c': 'v' is not
  // a finite number").
  std::vector<double> numbers(const std::string& column) const;
  // The same for a column whose every row must be greater than the one before (time): rows
  // out of order are refused, naming the line.
  std::vector<double> increasing(const std::string& column) const;
  // A column as text.
  std::vector<std::string> text(const std::string& column) const;
  // Throws InputError("FILE: line N: column 'c': reason") for the cell of ROW (0-based).
  [[noreturn]] void fail(std::size_t row, const std::string& column,
                         const std::string& reason) const;

 private:
  static CsvTable from(CsvReader& reader, const std::optional<std::vector<std::string>>& keep);
  std::size_t index(const std::string& column) const;
  std::string_view cell(std::size_t row, std::size_t k) const;

  std::string name_;
  std::vector<std::string> columns_;
  std::string text_;                      // the cells held, row by row, back to back
  std::vector<std::size_t> ends_;         // where each cell ends in text_
  std::vector<std::size_t> line_of_row_;  // 1-based line number in the file
};

// `s` as a finite number, or nothing.
std::optional<double> finite_number(std::string_view s);

}  // namespace biped9::io
