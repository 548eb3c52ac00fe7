// A check as the report shows it (formatting only; sim/checks computes the checks): a sim::Check
// (measured value against a threshold) with the group it belongs to, and the words and numbers the
// three outputs (index.html, summary.json, junit.xml) print for it, so that they always agree.
#pragma once

#include <string>
#include <vector>

#include "sim/checks.hpp"

namespace biped9::report {

inline constexpr const char* kPhysicsGroup = "physics";
inline constexpr const char* kIdentityGroup = "model identities";
inline constexpr const char* kBox2dGroup = "Box2D";
inline constexpr const char* kMujocoGroup = "MuJoCo";

struct ReportCheck {
  std::string group;  // kPhysicsGroup, kIdentityGroup, kBox2dGroup or kMujocoGroup
  sim::Check check;
  // false: the check does not apply (a Box2D metric without single support, a gait check the
  // gait has nothing for), its detail says why.
  bool applicable() const { return check.applicable; }
  bool pass() const { return check.pass(); }
  // "pass", "fail" or "n/a" (not applicable, counted as passed).
  const char* verdict() const;
};

std::vector<ReportCheck> in_group(const std::string& group, const std::vector<sim::Check>& checks);

using sim::format_number;
// The measured value with its unit: "1.234e-04 m", "0.5".
std::string value_text(const ReportCheck& c);
// "≤ 1e-09 m", "≥ 6 steps".
std::string condition_text(const ReportCheck& c);
// The failure line: "0.0123 N > 0.000883 N (t = 1.234 s, foot 1)"; empty when it passes.
std::string failure_message(const ReportCheck& c);

}  // namespace biped9::report
