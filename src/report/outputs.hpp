// The machine-readable outputs of a report: summary.json (nlohmann::json) and junit.xml (the
// JUnit XML that GitLab and Jenkins read: a testsuite per scenario, a testcase per check, a
// <failure message="…"> for each failed check, <skipped> for one not applicable).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "report/results.hpp"

namespace biped9::report {

// {"biped9": {version, commit}, date, verdict, checks: {total, passed, failed, not_applicable},
//  robot, frames: {width, height, fps}, scenarios: [{name, kind, source, duration, verdict,
//  checks: {...counts}, failure, results: [{group, name, value, threshold, comparison ("<=" or
//  ">="), unit, verdict, detail}], files: {csv, frames, frame_count, plots, box2d_csv, …}}],
//  baseline: {dir, version, commit, date, changed_images, …} when compared}.
nlohmann::ordered_json summary_json(const ReportData& report);

std::string junit_xml(const ReportData& report);

// Text for XML and HTML: & < > " ' as entities, control characters other than tab and newline
// (not allowed in XML 1.0) as U+FFFD.
std::string escape_markup(const std::string& text);

}  // namespace biped9::report
