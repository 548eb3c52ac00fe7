#include "report/outputs.hpp"

#include <cstdio>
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

// A value, null where the check does not apply.
ordered_json value_json(const CheckValue& v) {
  return v ? ordered_json(*v) : ordered_json(nullptr);
}

ordered_json check_json(const ReportCheck& c) {
  return {{"group", c.group},
          {"name", c.check.name},
          {"value", value_json(c.applicable() ? CheckValue(c.check.value) : std::nullopt)},
          {"threshold", c.check.threshold},
          {"comparison", c.check.at_least ? ">=" : "<="},
          {"unit", c.check.unit},
          {"verdict", c.verdict()},
          {"detail", c.check.detail}};
}

ordered_json player_json(const Player& p) {
  return {{"dir", p.dir},
          {"frames", p.frames},
          {"fps", p.fps},
          {"ghost", p.ghost.empty() ? ordered_json(nullptr) : ordered_json(p.ghost)}};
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
    files["box2d_plots"] = figures_json(s.box2d->figures);
  }
  return {{"name", s.name},
          {"kind", s.kind},
          {"source", s.source},
          {"duration", s.duration},
          {"verdict", counts.failed ? "fail" : "pass"},
          {"checks", counts_json(counts)},
          {"failure", s.failure},
          {"inputs", s.inputs},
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
                      {"value", value_json(d.value)},
                      {"verdict", d.verdict}};
    if (d.baseline) {
      j["baseline"] = value_json(d.baseline->value);
      j["delta"] = value_json(value_delta(d));
      j["baseline_verdict"] = d.baseline->verdict;
      j["value_change"] = value_change_text(d.value_change);
    }
    deltas.push_back(j);
  }
  ordered_json inputs = ordered_json::array();
  for (const InputChange& c : b.inputs)
    inputs.push_back({{"input", input_name(c)},
                      {"field", c.field},
                      {"baseline", c.baseline ? ordered_json(*c.baseline) : ordered_json(nullptr)},
                      {"now", c.now ? ordered_json(*c.now) : ordered_json(nullptr)}});
  return {{"dir", b.dir},
          {"version", b.version},
          {"commit", b.commit},
          {"date", b.date},
          {"pixel_tolerance", b.tolerance},
          {"images_compared", b.images_compared},
          {"changed_images", changed},
          {"new_images", b.new_images},
          {"removed_images", b.removed_images},
          {"value_change_share", kValueChangeShare},
          {"checks", deltas},
          {"removed_checks", b.removed},
          {"inputs_changed", inputs},
          {"inputs_unrecorded", b.inputs_unrecorded}};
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

CheckValue value_delta(const CheckDelta& d) {
  if (!d.value || !d.baseline || !d.baseline->value) return std::nullopt;
  return *d.value - *d.baseline->value;
}

std::string measured_text(const CheckValue& v, const std::string& unit) {
  if (!v) return "n/a";
  return unit.empty() ? format_number(*v) : format_number(*v) + " " + unit;
}

std::string delta_text(const CheckDelta& d) {
  if (d.value_change == ValueChange::became_applicable) return "now applicable";
  if (d.value_change == ValueChange::became_not_applicable) return "no longer applicable";
  const CheckValue delta = value_delta(d);
  return delta ? measured_text(delta, d.unit) : "";
}

const char* value_change_text(ValueChange c) {
  switch (c) {
    case ValueChange::moved:
      return "moved";
    case ValueChange::became_applicable:
      return "became applicable";
    case ValueChange::became_not_applicable:
      return "became not applicable";
    case ValueChange::same:
      break;
  }
  return "same";
}

std::string input_name(const InputChange& c) {
  return c.scenario.empty() ? "robot" : "scenario " + c.scenario;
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
std::string verdicts_markdown(const BaselineComparison& b) {
  std::string rows;
  for (const CheckDelta& d : b.deltas) {
    if (!d.verdict_changed()) continue;
    rows += "| " + markdown_link(d.scenario) + " | " + markdown_cell(d.name) + " | " +
            (d.baseline ? markdown_cell(d.baseline->verdict) : "new") + " → " +
            markdown_cell(d.verdict) + " | " +
            (d.baseline ? markdown_cell(measured_text(d.baseline->value, d.unit)) : "") + " | " +
            markdown_cell(measured_text(d.value, d.unit)) + " | " +
            (d.baseline ? markdown_cell(delta_text(d)) : "") + " |\n";
  }
  return "\n### Verdicts changed since the baseline\n\nbaseline: " + markdown_cell(b.dir) +
         " · biped9 " + markdown_cell(b.version) + " · commit " + markdown_cell(b.commit) + " · " +
         markdown_cell(b.date) + "\n\n" +
         markdown_table(
             "| scenario | check | verdict | baseline | now | delta "
             "|\n|---|---|---|---:|---:|---:|\n",
             rows);
}

// The checks whose value moved by more than kValueChangeShare of the threshold, or became
// (not) applicable.
std::string values_markdown(const BaselineComparison& b) {
  std::string rows;
  for (const CheckDelta& d : b.deltas)
    if (d.baseline && d.value_change != ValueChange::same)
      rows += "| " + markdown_link(d.scenario) + " | " + markdown_cell(d.name) + " | " +
              markdown_cell(measured_text(d.baseline->value, d.unit)) + " | " +
              markdown_cell(measured_text(d.value, d.unit)) + " | " + markdown_cell(delta_text(d)) +
              " |\n";
  char share[16];
  std::snprintf(share, sizeof share, "%g %%", 100 * kValueChangeShare);
  return "\n### Values changed since the baseline\n\nby more than " + std::string(share) +
         " of the check's threshold, or to or from n/a\n\n" +
         markdown_table("| scenario | check | baseline | now | delta |\n|---|---|---:|---:|---:|\n",
                        rows);
}

// The robot's and the scenarios' fields that differ from the baseline's.
std::string inputs_markdown(const BaselineComparison& b) {
  std::string rows;
  for (const InputChange& c : b.inputs)
    rows += "| " + markdown_cell(input_name(c)) + " | " + markdown_cell(c.field) + " | " +
            markdown_cell(c.baseline ? c.baseline->dump() : "absent") + " | " +
            markdown_cell(c.now ? c.now->dump() : "absent") + " |\n";
  std::string out = "\n### Inputs changed since the baseline\n\n" +
                    markdown_table("| input | field | baseline | now |\n|---|---|---|---|\n", rows);
  if (!b.inputs_unrecorded.empty()) {
    out += "\nThe baseline does not record the inputs of:";
    for (const std::string& s : b.inputs_unrecorded) out += " " + markdown_cell(s);
    out += ".\n";
  }
  return out;
}

std::string baseline_markdown(const BaselineComparison& b) {
  std::string out = verdicts_markdown(b) + values_markdown(b) + inputs_markdown(b);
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
