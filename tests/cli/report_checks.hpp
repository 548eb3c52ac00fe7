// Checks of a report folder shared by the default report's tests and the small reports of
// test_cmd_report.cpp: summary.md against summary.json, and junit.xml against the JUnit schema
// of Jenkins' xUnit plugin.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "report_files.hpp"
#include "sim/checks.hpp"

namespace biped9::test {

// A row of a Markdown table split at its unescaped pipes, each cell trimmed with its
// backslash escapes undone and <br> as a newline.
inline std::vector<std::string> markdown_row(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (std::size_t i = 1; i < line.size(); ++i) {  // past the leading '|'
    if (line[i] == '\\' && i + 1 < line.size()) {
      cell += line[++i];
    } else if (line[i] == '|') {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  for (std::string& c : cells) {
    c.erase(0, std::min(c.size(), c.find_first_not_of(' ')));
    c.erase(c.find_last_not_of(' ') + 1);
    std::string text;
    for (std::size_t i = 0; i < c.size(); ++i) {
      const bool br = c.compare(i, 4, "<br>") == 0;
      text += br ? '\n' : c[i];
      if (br) i += 3;
    }
    c = text;
  }
  return cells;
}

// The rows (header and separator left out) of the table under the heading `heading` of
// summary.md; `none` set when the section says "none" instead.
struct MarkdownSection {
  bool found = false, none = false;
  std::vector<std::vector<std::string>> rows;
};
inline MarkdownSection markdown_section(const std::string& md, const std::string& heading) {
  MarkdownSection out;
  const std::size_t at = md.find("\n" + heading + "\n");
  if (at == std::string::npos) return out;
  out.found = true;
  std::size_t pos = at + heading.size() + 2;
  std::size_t table_lines = 0;
  while (pos < md.size()) {
    const std::size_t end = md.find('\n', pos);
    const std::string line = md.substr(pos, end - pos);
    pos = end == std::string::npos ? md.size() : end + 1;
    if (line.rfind("#", 0) == 0) break;
    if (line == "none") out.none = true;
    if (line.rfind("|", 0) != 0) continue;
    if (++table_lines > 2) out.rows.push_back(markdown_row(line));
  }
  return out;
}

inline std::string link_to(const std::string& scenario) {
  return "[" + scenario + "](index.html#s-" + scenario + ")";
}

// summary.md says what summary.json says: the verdict line with its counts, a row per scenario
// (its counts and verdict, a link to its section of index.html), a row per failed check (its
// value, threshold and where) or "none".
inline void expect_markdown_agrees_with_summary(const std::filesystem::path& report) {
  const nlohmann::json summary = read_summary(report);
  const std::string md = slurp(report / "summary.md");
  const std::string html = slurp(report / "index.html");
  const auto& counts = summary["checks"];
  const int total = counts["total"], passed = counts["passed"], failed = counts["failed"],
            na = counts["not_applicable"];
  EXPECT_EQ(total, passed + failed + na);
  std::string verdict_line =
      std::string("## biped9 report: ") + (summary["verdict"] == "pass" ? "PASS" : "FAIL") + " — " +
      std::to_string(passed) + " of " + std::to_string(total - na) + " checks passed";
  if (failed) verdict_line += ", " + std::to_string(failed) + " failed";
  if (na) verdict_line += " (" + std::to_string(na) + " not applicable)";
  EXPECT_EQ(md.substr(0, md.find('\n')), verdict_line);

  const MarkdownSection scenarios = markdown_section(md, "### Scenarios");
  ASSERT_TRUE(scenarios.found) << md;
  ASSERT_EQ(scenarios.rows.size(), summary["scenarios"].size()) << md;
  std::vector<std::vector<std::string>> failed_rows;
  for (std::size_t i = 0; i < scenarios.rows.size(); ++i) {
    const auto& s = summary["scenarios"][i];
    const std::string name = s["name"];
    const auto& row = scenarios.rows[i];
    ASSERT_EQ(row.size(), 4u) << name;
    const int s_na = s["checks"]["not_applicable"];
    EXPECT_EQ(row[0], link_to(name));
    EXPECT_NE(html.find("id=\"s-" + name + "\""), std::string::npos) << name;
    EXPECT_EQ(row[1], std::to_string(s["checks"]["passed"].get<int>()) + " of " +
                          std::to_string(s["checks"]["total"].get<int>() - s_na));
    EXPECT_EQ(row[2], std::to_string(s_na));
    EXPECT_EQ(row[3], s["verdict"] == "fail" ? "**fail**" : "pass") << name;
    for (const auto& r : s["results"]) {
      if (r["verdict"] != "fail") continue;
      const std::string unit = r["unit"], with_unit = unit.empty() ? "" : " " + unit;
      const double value = r["value"].is_number() ? r["value"].get<double>() : std::nan("");
      failed_rows.push_back({link_to(name), r["name"].get<std::string>(),
                             sim::format_number(value) + with_unit,
                             (r["comparison"] == ">=" ? "≥ " : "≤ ") +
                                 sim::format_number(r["threshold"].get<double>()) + with_unit,
                             r["detail"].get<std::string>()});
    }
  }

  const MarkdownSection failures = markdown_section(md, "### Failed checks");
  ASSERT_TRUE(failures.found) << md;
  EXPECT_EQ(failures.none, failed == 0) << md;
  EXPECT_EQ(failures.rows, failed_rows) << md;
  EXPECT_EQ(failed_rows.size(), static_cast<std::size_t>(failed));
  // The measured values read back as the numbers of summary.json (4 significant digits).
  std::size_t k = 0;
  for (const auto& s : summary["scenarios"])
    for (const auto& r : s["results"]) {
      if (r["verdict"] != "fail" || k >= failures.rows.size()) continue;
      const std::string measured = failures.rows[k++][2];
      if (!r["value"].is_number()) continue;  // NaN: null in summary.json
      const double value = r["value"];
      EXPECT_NEAR(std::stod(measured), value, 1e-3 * std::abs(value)) << measured;
    }

  // Every link is relative: to a file of the report or a section of index.html.
  for (std::size_t at = md.find("]("); at != std::string::npos; at = md.find("](", at + 1)) {
    const std::string target = md.substr(at + 2, md.find(')', at) - at - 2);
    EXPECT_EQ(target.find("//"), std::string::npos) << target;
    const std::size_t hash = target.find('#');
    EXPECT_TRUE(std::filesystem::is_regular_file(report / target.substr(0, hash))) << target;
    if (hash != std::string::npos) {
      EXPECT_NE(html.find("id=\"" + target.substr(hash + 1) + "\""), std::string::npos) << target;
    }
  }
}

// junit-10.xsd, the JUnit schema of Jenkins' xUnit plugin (github.com/jenkinsci/xunit-plugin,
// src/main/resources/org/jenkinsci/plugins/xunit/types/model/xsd/junit-10.xsd), as given at
// configure time (-DBIPED9_JUNIT_XSD=FILE); empty when not given.
inline std::string junit_schema() {
  return BIPED9_JUNIT_XSD;
}
inline constexpr const char* kNoJUnitSchema =
    "configure with -DBIPED9_JUNIT_XSD=FILE, FILE the xUnit plugin's junit-10.xsd, to validate "
    "junit.xml against it";

// `xmllint --noout --schema XSD report/junit.xml` exits 0 and says it validates.
inline void expect_junit_validates(const std::filesystem::path& report, const std::string& xsd) {
  ASSERT_TRUE(std::filesystem::is_regular_file(xsd)) << xsd;
  const CommandResult r = run_command("xmllint --noout --schema '" + xsd + "' '" +
                                      (report / "junit.xml").string() + "'");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("junit.xml validates"), std::string::npos) << r.err;
}

}  // namespace biped9::test
