// CSV files of biped9: a header line of column names, then one row per sample. Numbers are
// written in the shortest form that reads back to the same double (std::to_chars), so the same
// run gives the same bytes; a column may hold text (the phase).
#pragma once

#include <cstdio>
#include <iosfwd>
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

// A whole CSV file in memory.
class CsvTable {
 public:
  // Reads FILE, gzipped or not; throws InputError naming the file, the line and the problem
  // (unreadable, empty, a header without rows, a row with the wrong number of cells, duplicate
  // column names). A leading UTF-8 byte order mark is skipped. Every message is "FILE: reason",
  // "FILE: line N: reason" or "FILE: column 'c': reason", N the line in the file (1-based,
  // blank lines counted).
  static CsvTable read(const std::string& file);
  static CsvTable parse(const std::string& text, const std::string& name);

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return cells_.size(); }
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
  std::size_t index(const std::string& column) const;

  std::string name_;
  std::vector<std::string> columns_;
  std::vector<std::vector<std::string>> cells_;
  std::vector<std::size_t> line_of_row_;  // 1-based line number in the file
};

}  // namespace biped9::io
