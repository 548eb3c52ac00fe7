// The machine-readable outputs of a report: summary.json (nlohmann::json), junit.xml (the
// JUnit XML that GitLab and Jenkins read: a testsuite per scenario, a testcase per check, a
// <failure message="…"> for each failed check, <skipped> for one not applicable) and
// summary.md (GitHub-flavoured Markdown for a CI job summary or a merge-request note).
#pragma once

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include "report/results.hpp"

namespace biped9::report {

// {"biped9": {version, commit}, date, verdict, checks: {total, passed, failed, not_applicable},
//  robot, frames: {width, height, fps}, scenarios: [{name, kind, source, duration, verdict,
//  checks: {...counts}, failure, results: [{group, name, value, threshold, comparison ("<=" or
//  ">="), unit, verdict, detail}], files: {csv, frames: {dir, frames, fps, ghost}, plots,
//  box2d_csv, …}}], baseline: {dir, version, commit, date, changed_images, …} when compared}.
nlohmann::ordered_json summary_json(const ReportData& report);

std::string junit_xml(const ReportData& report);

// summary.md: "## biped9 report: PASS — <counts_text>", the build and date, links to index.html,
// summary.json and junit.xml; a table of scenarios (linked to their sections of index.html,
// #s-NAME); the failed checks (scenario, check, measured, threshold, where) or "none"; with a
// baseline, the checks whose verdict changed (baseline → now, value delta) or "none". Every
// link is relative to the report folder.
std::string summary_markdown(const ReportData& report);

// Text for a cell of a Markdown table: the characters that a table, emphasis, code, links,
// HTML, entities or GitHub's math would read (\ ` * _ [ ] < > | ~ & $) backslash-escaped, each
// line break as <br>, a tab as a space, other control characters as U+FFFD.
std::string markdown_cell(const std::string& text);

// Appends ` NAME="VALUE"` (VALUE through escape_markup) to an XML start tag being written.
void xml_attribute(std::string& out, const char* name, const std::string& value);
// Appends a JUnit element's tests, failures and errors (0: a check that cannot run fails) and
// skipped unless it is kNoSkipped (the JUnit schema of Jenkins' xUnit plugin, junit-10.xsd,
// allows no skipped on <testsuites>), then closes the start tag (">\n").
inline constexpr std::size_t kNoSkipped = std::size_t(-1);
void junit_counts(std::string& out, std::size_t tests, std::size_t failures, std::size_t skipped);

// Text for XML and HTML: & < > " ' as entities, control characters other than tab and newline
// (not allowed in XML 1.0) as U+FFFD.
std::string escape_markup(const std::string& text);

}  // namespace biped9::report
