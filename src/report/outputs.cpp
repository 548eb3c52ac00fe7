#include "report/outputs.hpp"

#include <cstring>

#include "sim/robot_file.hpp"

namespace biped9::report {
namespace {

using nlohmann::ordered_json;

ordered_json counts_json(const CheckCounts& c) {
  return {{"total", c.total},
          {"passed", c.passed},
          {"failed", c.failed},
          {"not_applicable", c.not_applicable}};
}

ordered_json check_json(const ReportCheck& c) {
  return {{"group", c.group},
          {"name", c.check.name},
          {"value", c.check.value},
          {"threshold", c.check.threshold},
          {"comparison", c.check.at_least ? ">=" : "<="},
          {"unit", c.check.unit},
          {"verdict", c.verdict()},
          {"detail", c.check.detail}};
}

ordered_json player_json(const Player& p) {
  return {{"dir", p.dir}, {"frames", p.frames}, {"fps", p.fps}, {"animation", p.animation}};
}

ordered_json figures_json(const std::vector<Figure>& figures) {
  ordered_json out = ordered_json::array();
  for (const Figure& f : figures) out.push_back(f.file);
  return out;
}

ordered_json scenario_json(const ScenarioReport& s) {
  const CheckCounts counts = count_checks(s.checks);
  ordered_json results = ordered_json::array();
  for (const ReportCheck& c : s.checks) results.push_back(check_json(c));
  ordered_json files = {{"csv", s.csv}, {"plots", figures_json(s.figures)}};
  if (s.player) files["frames"] = player_json(*s.player);
  if (s.box2d) {
    files["box2d_csv"] = s.box2d->csv;
    if (s.box2d->player) files["box2d_frames"] = player_json(*s.box2d->player);
    files["box2d_plots"] = figures_json(s.box2d->figures);
  }
  return {{"name", s.name},
          {"kind", s.kind},
          {"source", s.source},
          {"duration", s.duration},
          {"verdict", counts.failed ? "fail" : "pass"},
          {"checks", counts_json(counts)},
          {"failure", s.failure},
          {"results", results},
          {"files", files}};
}

ordered_json baseline_json(const BaselineComparison& b) {
  ordered_json changed = ordered_json::array();
  for (const ImageChange& c : b.changed)
    changed.push_back({{"file", c.file},
                       {"baseline", c.baseline},
                       {"diff", c.diff},
                       {"differing_pixels", c.differing},
                       {"max_difference", c.max_difference},
                       {"note", c.note}});
  ordered_json deltas = ordered_json::array();
  for (const CheckDelta& d : b.deltas) {
    ordered_json j = {{"scenario", d.scenario},
                      {"group", d.group},
                      {"name", d.name},
                      {"value", d.value},
                      {"verdict", d.verdict}};
    if (d.baseline) {
      j["baseline"] = *d.baseline;
      j["delta"] = d.value - *d.baseline;
      j["baseline_verdict"] = d.baseline_verdict;
    }
    deltas.push_back(j);
  }
  return {{"dir", b.dir},
          {"version", b.version},
          {"commit", b.commit},
          {"date", b.date},
          {"pixel_tolerance", b.tolerance},
          {"images_compared", b.images_compared},
          {"changed_images", changed},
          {"new_images", b.new_images},
          {"removed_images", b.removed_images},
          {"checks", deltas},
          {"removed_checks", b.removed}};
}

void count_attributes(std::string& out, const CheckCounts& c, bool with_skipped) {
  junit_counts(out, c.total, c.failed, with_skipped ? c.not_applicable : kNoSkipped);
}

}  // namespace

void xml_attribute(std::string& out, const char* name, const std::string& value) {
  out += ' ';
  out += name;
  out += "=\"";
  out += escape_markup(value);
  out += '"';
}

void junit_counts(std::string& out, std::size_t tests, std::size_t failures, std::size_t skipped) {
  xml_attribute(out, "tests", std::to_string(tests));
  xml_attribute(out, "failures", std::to_string(failures));
  xml_attribute(out, "errors", "0");
  if (skipped != kNoSkipped) xml_attribute(out, "skipped", std::to_string(skipped));
  out += ">\n";
}

CheckCounts count_checks(const std::vector<ReportCheck>& checks) {
  CheckCounts c;
  for (const ReportCheck& x : checks) {
    ++c.total;
    if (!x.applicable())
      ++c.not_applicable;
    else if (x.pass())
      ++c.passed;
    else
      ++c.failed;
  }
  return c;
}

CheckCounts count_checks(const std::vector<ScenarioReport>& scenarios) {
  CheckCounts c;
  for (const ScenarioReport& s : scenarios) {
    const CheckCounts k = count_checks(s.checks);
    c.total += k.total;
    c.passed += k.passed;
    c.failed += k.failed;
    c.not_applicable += k.not_applicable;
  }
  return c;
}

std::string counts_text(const CheckCounts& c) {
  std::string out = std::to_string(c.passed) + " of " + std::to_string(c.total - c.not_applicable) +
                    " checks passed";
  if (c.failed) out += ", " + std::to_string(c.failed) + " failed";
  if (c.not_applicable) out += " (" + std::to_string(c.not_applicable) + " not applicable)";
  return out;
}

ordered_json summary_json(const ReportData& r) {
  const CheckCounts counts = count_checks(r.scenarios);
  ordered_json scenarios = ordered_json::array();
  for (const ScenarioReport& s : r.scenarios) scenarios.push_back(scenario_json(s));
  ordered_json out = {{"biped9", {{"version", r.version}, {"commit", r.commit}}},
                      {"date", r.date},
                      {"verdict", counts.failed ? "fail" : "pass"},
                      {"checks", counts_json(counts)},
                      {"robot", sim::robot_to_json(r.robot)},
                      {"robot_source", r.robot_source},
                      {"frames", {{"width", r.width}, {"height", r.height}, {"fps", r.fps}}},
                      {"scenarios", scenarios}};
  if (r.baseline) out["baseline"] = baseline_json(*r.baseline);
  return out;
}

std::string junit_xml(const ReportData& r) {
  const CheckCounts all = count_checks(r.scenarios);
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites";
  xml_attribute(out, "name", "biped9 report");
  count_attributes(out, all, false);
  for (const ScenarioReport& s : r.scenarios) {
    const CheckCounts c = count_checks(s.checks);
    out += "  <testsuite";
    xml_attribute(out, "name", s.name);
    count_attributes(out, c, true);
    for (const ReportCheck& k : s.checks) {
      out += "    <testcase";
      xml_attribute(out, "classname", "biped9." + s.name + "." + k.group);
      xml_attribute(out, "name", k.check.name);
      const std::string measured = "value " + value_text(k) + ", threshold " + condition_text(k) +
                                   (k.check.detail.empty() ? "" : ", " + k.check.detail);
      if (!k.applicable()) {
        out += ">\n      <skipped";
        xml_attribute(out, "message", k.check.detail);
        out += "/>\n    </testcase>\n";
      } else if (!k.pass()) {
        out += ">\n      <failure";
        xml_attribute(out, "message", failure_message(k));
        xml_attribute(out, "type", "threshold");
        out += '>';
        out += escape_markup(measured);
        out += "</failure>\n    </testcase>\n";
      } else {
        out += ">\n      <system-out>";
        out += escape_markup(measured);
        out += "</system-out>\n    </testcase>\n";
      }
    }
    out += "  </testsuite>\n";
  }
  out += "</testsuites>\n";
  return out;
}

std::string markdown_cell(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (ch == '\r' || ch == '\n') {
      if (ch == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      out += "<br>";
    } else if (ch == '\t') {
      out += ' ';
    } else if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) {
      out += "\xEF\xBF\xBD";
    } else {
      if (std::strchr("\\`*_[]<>|~&$", ch)) out += '\\';
      out += ch;
    }
  }
  return out;
}

namespace {

// A scenario's name linked to its section of index.html.
std::string markdown_link(const std::string& scenario) {
  std::string out = "[";  // appended, not "[" + …: GCC 12 misreads that as -Wrestrict
  out += markdown_cell(scenario);
  out += "](index.html#s-" + scenario + ")";
  return out;
}

// ROWS under HEADER (its two lines), or "none".
std::string markdown_table(const char* header, const std::string& rows) {
  return rows.empty() ? "none\n" : header + rows;
}

std::string scenarios_markdown(const ReportData& r) {
  std::string out =
      "### Scenarios\n\n| scenario | checks passed | not applicable | verdict |\n"
      "|---|---:|---:|---|\n";
  for (const ScenarioReport& s : r.scenarios) {
    const CheckCounts c = count_checks(s.checks);
    out += "| " + markdown_link(s.name) + " | " + std::to_string(c.passed) + " of " +
           std::to_string(c.total - c.not_applicable) + " | " + std::to_string(c.not_applicable) +
           " | " + (c.failed ? "**fail**" : "pass") + " |\n";
  }
  return out;
}

std::string failed_checks_markdown(const ReportData& r) {
  std::string rows;
  for (const ScenarioReport& s : r.scenarios)
    for (const ReportCheck& c : s.checks)
      if (!c.pass())
        rows += "| " + markdown_link(s.name) + " | " + markdown_cell(c.check.name) + " | " +
                markdown_cell(value_text(c)) + " | " + markdown_cell(condition_text(c)) + " | " +
                markdown_cell(c.check.detail) + " |\n";
  return "\n### Failed checks\n\n" + markdown_table(
                                         "| scenario | check | measured | threshold | where |\n"
                                         "|---|---|---:|---:|---|\n",
                                         rows);
}

// The checks whose verdict changed since the baseline (or that are new), with both values.
std::string baseline_markdown(const BaselineComparison& b) {
  std::string out =
      "\n### Verdicts changed since the baseline\n\nbaseline: " + markdown_cell(b.dir) +
      " · biped9 " + markdown_cell(b.version) + " · commit " + markdown_cell(b.commit) + " · " +
      markdown_cell(b.date) + "\n\n";
  std::string rows;
  for (const CheckDelta& d : b.deltas) {
    if (d.baseline && d.verdict == d.baseline_verdict) continue;
    const std::string unit = d.unit.empty() ? "" : " " + d.unit;
    rows += "| " + markdown_link(d.scenario) + " | " + markdown_cell(d.name) + " | " +
            (d.baseline ? markdown_cell(d.baseline_verdict) : "new") + " → " +
            markdown_cell(d.verdict) + " | " +
            (d.baseline ? markdown_cell(format_number(*d.baseline) + unit) : "") + " | " +
            markdown_cell(format_number(d.value) + unit) + " | " +
            (d.baseline ? markdown_cell(format_number(d.value - *d.baseline) + unit) : "") + " |\n";
  }
  out += markdown_table(
      "| scenario | check | verdict | baseline | now | delta |\n|---|---|---|---:|---:|---:|\n",
      rows);
  if (!b.removed.empty())
    out += "\nOnly in the baseline: " + std::to_string(b.removed.size()) + " checks.\n";
  return out;
}

}  // namespace

std::string summary_markdown(const ReportData& r) {
  const CheckCounts all = count_checks(r.scenarios);
  std::string out = std::string("## biped9 report: ") + (all.failed ? "FAIL" : "PASS") + " — " +
                    counts_text(all) + "\n\n";
  out += "biped9 " + markdown_cell(r.version) + " · commit " + markdown_cell(r.commit) + " · " +
         markdown_cell(r.date) + " · " + std::to_string(r.scenarios.size()) +
         " scenarios · [index.html](index.html) · [summary.json](summary.json) · "
         "[junit.xml](junit.xml)\n\n";
  out += scenarios_markdown(r);
  out += failed_checks_markdown(r);
  if (r.baseline) out += baseline_markdown(*r.baseline);
  return out;
}

std::string escape_markup(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        if (static_cast<unsigned char>(ch) < 0x20 && ch != '\t' && ch != '\n')
          out += "\xEF\xBF\xBD";
        else
          out += ch;
    }
  }
  return out;
}

}  // namespace biped9::report
