#include "report/checks.hpp"

#include <cmath>
#include <cstdio>

namespace biped9::report {
namespace {

std::string with_unit(double x, const std::string& unit) {
  return unit.empty() ? format_number(x) : format_number(x) + " " + unit;
}

}  // namespace

const char* ReportCheck::verdict() const {
  if (!applicable) return "n/a";
  return check.pass() ? "pass" : "fail";
}

std::vector<ReportCheck> in_group(const std::string& group, const std::vector<sim::Check>& checks) {
  std::vector<ReportCheck> out;
  for (const sim::Check& c : checks) out.push_back({group, c, true});
  return out;
}

std::string format_number(double x) {
  if (std::isnan(x)) return "NaN";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[32];
  const double a = std::abs(x);
  std::snprintf(buf, sizeof buf, a != 0 && (a < 1e-3 || a >= 1e5) ? "%.3e" : "%.4g", x);
  return buf;
}

std::string value_text(const ReportCheck& c) {
  return with_unit(c.check.value, c.check.unit);
}

std::string condition_text(const ReportCheck& c) {
  return std::string(c.check.at_least ? "≥ " : "≤ ") + with_unit(c.check.threshold, c.check.unit);
}

std::string failure_message(const ReportCheck& c) {
  if (c.pass()) return "";
  std::string out = with_unit(c.check.value, c.check.unit) + (c.check.at_least ? " < " : " > ") +
                    with_unit(c.check.threshold, c.check.unit);
  if (std::isnan(c.check.value)) out = "value is NaN (threshold " + condition_text(c) + ")";
  if (!c.check.detail.empty()) out += " (" + c.check.detail + ")";
  return out;
}

}  // namespace biped9::report
