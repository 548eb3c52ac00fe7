#include "report/check_format.hpp"

namespace biped9::report {
const char* ReportCheck::verdict() const {
  if (!applicable()) return "n/a";
  return check.pass() ? "pass" : "fail";
}

std::vector<ReportCheck> in_group(const std::string& group, const std::vector<sim::Check>& checks) {
  std::vector<ReportCheck> out;
  for (const sim::Check& c : checks) out.push_back({group, c});
  return out;
}

std::string value_text(const ReportCheck& c) {
  return sim::value_text(c.check);
}

std::string condition_text(const ReportCheck& c) {
  return sim::condition_text(c.check);
}

std::string failure_message(const ReportCheck& c) {
  return c.pass() ? "" : sim::failure_message(c.check);
}

}  // namespace biped9::report
