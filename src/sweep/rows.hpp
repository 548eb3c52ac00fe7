// runs.csv, one row per variant in id order:
//   id,<varied path>…,verdict,check,cause,<margin>…[,<Box2D metric>…]
// numbers in the shortest form that reads back to the same double (an empty cell: not
// measured), verdict pass|fail|refused, check the first failed check's id (sim::Check::id;
// "refused"; empty for a pass), cause in double quotes ("" for a quote; line breaks as
// spaces). Written by the sweep, read back (streamed) for summary.json, junit.xml, index.html
// and by merge, so that those are the same bytes whichever wrote the rows.
#pragma once

#include <cstddef>
#include <fstream>
#include <string>
#include <vector>

#include "sweep/variant_run.hpp"

namespace biped9::sweep {

std::vector<std::string> metric_names(bool with_box2d);
std::string header_line(const std::vector<std::string>& paths, bool with_box2d);
std::string row_line(const Variant& v, const Outcome& o, bool with_box2d);

struct Row {
  std::size_t id = 0;
  std::vector<double> values;  // one per varied field
  Verdict verdict = Verdict::pass;
  std::string check, cause;
  std::vector<double> metrics;  // margins then Box2D metrics, NaN for an empty cell
};

// Reads FILE's rows one at a time; throws InputError("FILE: line N: reason") for a line that
// is not a row of the header's sweep, naming it SHOWN when given (a temporary folder's file).
class RowReader {
 public:
  explicit RowReader(const std::string& file, const std::string& shown = "");
  const std::string& header() const { return header_; }
  std::size_t fields() const { return fields_; }
  std::size_t metrics() const { return metrics_; }
  bool next(Row& row);                               // false at the end
  const std::string& line() const { return last_; }  // the row's line as read

 private:
  std::string file_, header_, last_;
  std::ifstream in_;
  std::size_t line_ = 1, fields_ = 0, metrics_ = 0;
};

}  // namespace biped9::sweep
