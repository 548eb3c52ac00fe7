#include "sweep/rows.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include "io/csv.hpp"
#include "io/input_error.hpp"

namespace biped9::sweep {
namespace {

void append_cell(std::string& line, double x) {
  line += ',';
  if (!std::isnan(x)) io::append_number(line, x);
}

void append_quoted(std::string& line, const std::string& text) {
  line += ",\"";
  for (const char c : text) {
    if (c == '"') line += '"';
    line += c == '\n' || c == '\r' ? ' ' : c;
  }
  line += '"';
}

// The cells of LINE: separated by commas, a cell in double quotes may hold them.
std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      out.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> metric_names(bool with_box2d) {
  std::vector<std::string> out;
  for (const MarginColumn& m : kMarginColumns) out.push_back(m.name);
  if (with_box2d) out.insert(out.end(), kBox2dNames, kBox2dNames + kBox2dMetrics);
  return out;
}

std::string header_line(const std::vector<std::string>& paths, bool with_box2d) {
  std::string line = "id";
  for (const std::string& p : paths) line += "," + p;
  line += ",verdict,check,cause";
  for (const std::string& m : metric_names(with_box2d)) line += "," + m;
  return line;
}

std::string row_line(const Variant& v, const Outcome& o, bool with_box2d) {
  std::string line = std::to_string(v.id);
  for (const double x : v.values) append_cell(line, x);
  line += ',';
  line += verdict_name(o.verdict);
  line += ',' + o.check;
  append_quoted(line, o.cause);
  for (const double x : o.margins) append_cell(line, x);
  if (with_box2d)
    for (const double x : o.box2d) append_cell(line, x);
  return line;
}

RowReader::RowReader(const std::string& file, const std::string& shown)
    : file_(shown.empty() ? file : shown), in_(file, std::ios::binary) {
  if (!in_ || !std::getline(in_, header_)) throw InputError(file_ + ": cannot be read");
  const std::vector<std::string> cells = cells_of(header_);
  std::size_t verdict = 0;
  while (verdict < cells.size() && cells[verdict] != "verdict") ++verdict;
  if (cells.empty() || cells[0] != "id" || verdict + 2 >= cells.size() ||
      cells[verdict + 1] != "check" || cells[verdict + 2] != "cause")
    throw InputError(file_ + ": line 1: not the header of a sweep's runs.csv");
  fields_ = verdict - 1;
  metrics_ = cells.size() - verdict - 3;
}

bool RowReader::next(Row& row) {
  if (!std::getline(in_, last_)) return false;
  const std::string& line = last_;
  ++line_;
  const auto bad = [&](const std::string& why) {
    throw InputError(file_ + ": line " + std::to_string(line_) + ": " + why);
  };
  const std::vector<std::string> cells = cells_of(line);
  const std::size_t width = fields_ + metrics_ + 4;
  if (cells.size() != width)
    bad(std::to_string(cells.size()) + " cells, the header has " + std::to_string(width));
  const auto number = [&](const std::string& cell, bool empty_ok) {
    if (cell.empty() && empty_ok) return std::numeric_limits<double>::quiet_NaN();
    double x = 0;
    const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), x);
    if (ec != std::errc() || end != cell.data() + cell.size())
      bad("'" + cell + "' is not a number");
    return x;
  };
  const auto [end, ec] =
      std::from_chars(cells[0].data(), cells[0].data() + cells[0].size(), row.id);
  if (ec != std::errc() || end != cells[0].data() + cells[0].size() || cells[0].empty())
    bad("id '" + cells[0] + "' is not a whole number");
  row.values.clear();
  for (std::size_t i = 0; i < fields_; ++i) row.values.push_back(number(cells[1 + i], false));
  const std::string& verdict = cells[1 + fields_];
  if (verdict == "pass")
    row.verdict = Verdict::pass;
  else if (verdict == "fail")
    row.verdict = Verdict::fail;
  else if (verdict == "refused")
    row.verdict = Verdict::refused;
  else
    bad("verdict '" + verdict + "' is not pass, fail or refused");
  row.check = cells[2 + fields_];
  row.cause = cells[3 + fields_];
  row.metrics.clear();
  for (std::size_t i = 0; i < metrics_; ++i)
    row.metrics.push_back(number(cells[4 + fields_ + i], true));
  return true;
}

}  // namespace biped9::sweep
