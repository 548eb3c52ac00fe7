#include "report/page.hpp"

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <tuple>

#include "report/outputs.hpp"
#include "report/page_assets.hpp"

namespace biped9::report {
namespace {

std::string esc(const std::string& s) {
  return escape_markup(s);
}

std::string anchor(const std::string& scenario) {
  return "s-" + scenario;
}

std::string badge(const std::string& verdict) {
  const std::string cls = verdict == "n/a" ? "na" : verdict;
  return "<span class=\"badge " + cls + "\">" + esc(verdict) + "</span>";
}

std::string fixed(double x, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  return buf;
}

std::string checks_table(const std::vector<ReportCheck>& checks, bool with_group) {
  std::string out = "<table class=\"checks\"><thead><tr><th>check</th>";
  if (with_group) out += "<th>group</th>";
  out += "<th>measured</th><th>threshold</th><th>verdict</th><th>where</th></tr></thead><tbody>\n";
  for (const ReportCheck& c : checks) {
    out += c.pass() ? "<tr>" : "<tr class=\"fail\">";
    out += "<td>" + esc(c.check.name) + "</td>";
    if (with_group) out += "<td>" + esc(c.group) + "</td>";
    out += "<td class=\"num\">" + (c.applicable() ? esc(value_text(c)) : "—") +
           "</td><td class=\"num\">" + esc(condition_text(c)) + "</td><td>" + badge(c.verdict()) +
           "</td><td class=\"where\">" + esc(c.check.detail) + "</td></tr>\n";
  }
  return out + "</tbody></table>\n";
}

std::string player_html(const Player& p, const std::string& label) {
  const std::string first = render::frame_name(0, kFrameFormat);
  std::string out = "<div class=\"player\" tabindex=\"0\" data-dir=\"" + esc(p.dir) +
                    "\" data-ext=\"" + first.substr(first.rfind('.')) + "\" data-count=\"" +
                    std::to_string(p.frames) + "\" data-fps=\"" + format_number(p.fps) + "\">\n";
  out += "<img class=\"frame\" src=\"" + esc(p.dir) + "/" + first + "\" width=\"" +
         std::to_string(p.width) + "\" height=\"" + std::to_string(p.height) + "\" alt=\"" +
         esc(label) + "\">\n<div class=\"controls\">";
  for (const auto& [act, text, title] : {std::tuple{"first", "«", "first frame (Home)"},
                                         {"prev", "‹", "previous frame (←)"},
                                         {"play", "▶", "play (space)"},
                                         {"next", "›", "next frame (→)"},
                                         {"last", "»", "last frame (End)"}})
    out += std::string("<button type=\"button\" data-act=\"") + act + "\" title=\"" + title +
           "\">" + text + "</button>";
  out += "<input type=\"range\" min=\"0\" max=\"" + std::to_string(p.frames ? p.frames - 1 : 0) +
         "\" value=\"0\" aria-label=\"frame\"><span class=\"time\"></span>"
         "<select class=\"speed\" aria-label=\"speed\" title=\"speed (+ / −)\">";
  for (const char* s : {"0.1", "0.25", "0.5", "1", "2", "4"})
    out += std::string("<option value=\"") + s + "\"" + (std::string(s) == "1" ? " selected" : "") +
           ">" + s + "×</option>";
  out += "</select></div>\n<div class=\"keys\">" + std::to_string(p.frames) + " frames at " +
         format_number(p.fps) +
         " fps of simulated time · keys: space play/pause, ← → step, Home/End, + − speed</div>"
         "</div>\n";
  return out;
}

std::string figures_html(const std::vector<Figure>& figures) {
  std::string out = "<div class=\"figures\">\n";
  for (const Figure& f : figures)
    out += "<figure><a href=\"" + esc(f.file) + "\"><img src=\"" + esc(f.file) + "\" alt=\"" +
           esc(f.title) + "\"></a><figcaption>" + esc(f.caption) + "</figcaption></figure>\n";
  return out + "</div>\n";
}

std::string header_html(const ReportData& r, const CheckCounts& c) {
  const bool pass = c.failed == 0;
  std::string out = std::string("<header class=\"") + (pass ? "pass" : "fail") +
                    "\"><div class=\"inner\">\n<h1>biped9 validation report</h1>\n";
  out += "<p class=\"verdict\">" + std::string(pass ? "PASS" : "FAIL") + " · " + counts_text(c) +
         "</p>\n";
  out += "<p class=\"meta\">biped9 " + esc(r.version) + " · commit <code>" + esc(r.commit) +
         "</code> · " + esc(r.date) + " · " + std::to_string(r.scenarios.size()) +
         " scenarios · <a style=\"color:#fff\" href=\"summary.json\">summary.json</a> · <a "
         "style=\"color:#fff\" href=\"junit.xml\">junit.xml</a></p>\n</div></header>\n";
  return out;
}

std::string failures_html(const ReportData& r) {
  std::string rows;
  for (const ScenarioReport& s : r.scenarios)
    for (const ReportCheck& c : s.checks)
      if (!c.pass())
        rows += "<tr class=\"fail\"><td><a href=\"#" + esc(anchor(s.name)) + "\">" + esc(s.name) +
                "</a></td><td>" + esc(c.group) + "</td><td>" + esc(c.check.name) + "</td><td>" +
                esc(failure_message(c)) + "</td></tr>\n";
  if (rows.empty()) return "";
  return "<section class=\"failures\" id=\"failures\"><h2>Failed checks</h2>\n<table><thead><tr>"
         "<th>scenario</th><th>group</th><th>check</th><th>measured vs threshold</th></tr>"
         "</thead><tbody>\n" +
         rows + "</tbody></table></section>\n";
}

std::string overview_html(const ReportData& r) {
  std::string out =
      "<section id=\"overview\"><h2>Scenarios</h2>\n<table><thead><tr><th>scenario</th>"
      "<th>kind</th><th>source</th><th>simulated</th><th>checks passed</th><th>verdict</th>"
      "</tr></thead><tbody>\n";
  for (const ScenarioReport& s : r.scenarios) {
    const CheckCounts c = count_checks(s.checks);
    out += std::string(c.failed ? "<tr class=\"fail\">" : "<tr>") + "<td><a href=\"#" +
           esc(anchor(s.name)) + "\">" + esc(s.name) + "</a></td><td>" + esc(s.kind) + "</td><td>" +
           esc(s.source) + "</td><td class=\"num\">" + fixed(s.duration, 3) +
           " s</td><td class=\"num\">" + std::to_string(c.passed) + " / " +
           std::to_string(c.total - c.not_applicable) + "</td><td>" +
           badge(c.failed ? "fail" : "pass") + "</td></tr>\n";
  }
  return out + "</tbody></table></section>\n";
}

std::string robot_html(const ReportData& r) {
  const model::Robot& robot = r.robot;
  std::string out = "<section id=\"robot\"><h2>Robot</h2>\n<p class=\"meta\">" +
                    esc(r.robot_source) + " · total mass " + format_number(robot.total_mass()) +
                    " kg · weight " + format_number(robot.weight()) + " N · gravity " +
                    format_number(robot.gravity) +
                    " m/s² along −y</p>\n<table><thead><tr><th>body</th><th>length (m)</th>"
                    "<th>mass (kg)</th><th>inertia about its CoM (kg m²)</th><th>centre of mass"
                    "</th></tr></thead><tbody>\n";
  out += "<tr><td>torso</td><td class=\"num\">" + format_number(robot.torso.length) +
         "</td><td class=\"num\">" + format_number(robot.torso.mass) + "</td><td class=\"num\">" +
         format_number(robot.torso.inertia) + "</td><td>r_c/v = (" +
         format_number(robot.torso.r_cv.x()) + ", " + format_number(robot.torso.r_cv.y()) +
         ") m in Σ_v</td></tr>\n";
  const char* links[3] = {"thigh", "shank", "foot"};
  for (int leg = 0; leg < model::kNlegs; ++leg)
    for (int k = 0; k < model::kNlinks; ++k) {
      const model::Link& l = robot.legs[leg][k];
      out += "<tr><td>leg " + std::to_string(leg + 1) + " " + links[k] + "</td><td class=\"num\">" +
             format_number(l.length) + "</td><td class=\"num\">" + format_number(l.mass) +
             "</td><td class=\"num\">" + format_number(l.inertia) + "</td><td>" +
             format_number(l.com_fraction) + " of the length from the proximal joint</td></tr>\n";
    }
  out += "</tbody></table>\n<p class=\"meta\" style=\"margin-top:10px\">Frames " +
         std::to_string(r.width) + "×" + std::to_string(r.height) + " px at " +
         format_number(r.fps) + " fps of simulated time.</p></section>\n";
  return out;
}

// The checks whose value (beyond kValueChangeShare of the threshold) or verdict changed, or
// that are new, as a table, and how many did not.
std::string check_deltas_html(const BaselineComparison& b) {
  std::string rows;
  std::size_t unchanged = 0;
  for (const CheckDelta& d : b.deltas) {
    if (!d.verdict_changed() && d.value_change == ValueChange::same) {
      ++unchanged;
      continue;
    }
    rows += std::string(d.verdict == "fail" ? "<tr class=\"fail\">" : "<tr>") + "<td>" +
            esc(d.scenario) + "</td><td>" + esc(d.name) + "</td><td class=\"num\">" +
            (d.baseline ? esc(measured_text(d.baseline->value, d.unit)) : "new") +
            "</td><td class=\"num\">" + esc(measured_text(d.value, d.unit)) +
            "</td><td class=\"num\">" + (d.baseline ? esc(delta_text(d)) : "") + "</td><td>" +
            (d.baseline ? badge(d.baseline->verdict) + " → " : "") + badge(d.verdict) +
            "</td></tr>\n";
  }
  std::string out =
      "<h3>Check values</h3>\n<p class=\"meta\">" + std::to_string(unchanged) +
      " checks unchanged (within " + format_number(100 * kValueChangeShare) +
      " % of their threshold)" +
      (b.removed.empty() ? "" : "; only in the baseline: " + std::to_string(b.removed.size())) +
      ".</p>\n";
  if (!rows.empty())
    out +=
        "<table><thead><tr><th>scenario</th><th>check</th><th>baseline</th><th>now</th>"
        "<th>delta</th><th>verdict</th></tr></thead><tbody>\n" +
        rows + "</tbody></table>\n";
  for (const std::string& r : b.removed) out += "<p class=\"meta\">removed: " + esc(r) + "</p>\n";
  return out;
}

// The robot's and the scenarios' fields that differ from the baseline's.
std::string input_changes_html(const BaselineComparison& b) {
  std::string out = "<h3>Inputs</h3>\n<p class=\"meta\">" + std::to_string(b.inputs.size()) +
                    " fields of the robot and the scenario files differ";
  for (const std::string& s : b.inputs_unrecorded)
    out += "; the baseline does not record the inputs of " + esc(s);
  out += ".</p>\n";
  if (b.inputs.empty()) return out;
  out +=
      "<table><thead><tr><th>input</th><th>field</th><th>baseline</th><th>now</th></tr>"
      "</thead><tbody>\n";
  for (const InputChange& c : b.inputs)
    out += "<tr><td>" + esc(input_name(c)) + "</td><td>" + esc(c.field) + "</td><td>" +
           esc(c.baseline ? c.baseline->dump() : "absent") + "</td><td>" +
           esc(c.now ? c.now->dump() : "absent") + "</td></tr>\n";
  return out + "</tbody></table>\n";
}

// A changed image: the baseline's, the new one and, for the same size, their difference.
std::string image_change_html(const ImageChange& c) {
  std::string out = "<div><strong>" + esc(c.file) + "</strong> <span class=\"meta\">" +
                    (c.note.empty() ? std::to_string(c.differing) + " pixels differ, by up to " +
                                          std::to_string(c.max_difference) + "/255"
                                    : esc(c.note)) +
                    "</span><div class=\"sbs\">";
  out += "<figure><img src=\"" + esc(c.baseline) +
         "\" alt=\"baseline\"><figcaption>baseline"
         "</figcaption></figure>";
  out += "<figure><img src=\"" + esc(c.file) +
         "\" alt=\"now\"><figcaption>now</figcaption>"
         "</figure>";
  if (!c.diff.empty())
    out += "<figure><img src=\"" + esc(c.diff) +
           "\" alt=\"difference\"><figcaption>"
           "difference (red)</figcaption></figure>";
  return out + "</div></div>\n";
}

// How many images were compared, changed, new and gone; then each changed one.
std::string image_changes_html(const BaselineComparison& b) {
  std::string out = "<h3>Images</h3>\n<p class=\"meta\">" + std::to_string(b.images_compared) +
                    " frames and plots compared, " + std::to_string(b.changed.size()) +
                    " differ by more than " + std::to_string(b.tolerance) + "/255 in some channel";
  if (!b.new_images.empty()) out += "; new: " + std::to_string(b.new_images.size());
  if (!b.removed_images.empty())
    out += "; only in the baseline: " + std::to_string(b.removed_images.size());
  out += ".</p>\n";
  for (const ImageChange& c : b.changed) out += image_change_html(c);
  return out;
}

std::string baseline_html(const BaselineComparison& b) {
  return "<section id=\"baseline\"><h2>Compared with a baseline</h2>\n<p class=\"meta\">" +
         esc(b.dir) + " · biped9 " + esc(b.version) + " · commit <code>" + esc(b.commit) +
         "</code> · " + esc(b.date) + "</p>\n" + input_changes_html(b) + check_deltas_html(b) +
         image_changes_html(b) + "</section>\n";
}

// What the scenario is (its settings, the paper's and its own, and what drives the robot).
std::string about_html(const std::string& text) {
  return text.empty() ? std::string() : "<p class=\"about\">" + esc(text) + "</p>\n";
}

std::string scenario_html(const ScenarioReport& s) {
  const CheckCounts c = count_checks(s.checks);
  std::string out = "<section class=\"scenario\" id=\"" + esc(anchor(s.name)) + "\">\n<h2>" +
                    esc(s.name) + " " + badge(c.failed ? "fail" : "pass") + "</h2>\n";
  out += "<p class=\"meta\">" + esc(s.kind) + " · " + esc(s.source) + " · " + fixed(s.duration, 3) +
         " s simulated · " + counts_text(c) + " · data: <a href=\"" + esc(s.csv) + "\">" +
         esc(s.csv) + "</a></p>\n";
  out += about_html(s.about);
  if (!s.failure.empty())
    out += "<p class=\"failure-note\">The simulation stopped early: " + esc(s.failure) + "</p>\n";
  if (s.player)
    out += player_html(
        *s.player,
        s.name + " animation" + (s.player->ghost.empty() ? "" : ", with the " + s.player->ghost));
  if (!s.figures.empty()) out += "<h3>Plots</h3>\n" + figures_html(s.figures);
  std::vector<ReportCheck> own;
  std::copy_if(s.checks.begin(), s.checks.end(), std::back_inserter(own), [](const ReportCheck& k) {
    return k.group != kBox2dGroup && k.group != kMujocoGroup;
  });
  out += "<h3>Checks</h3>\n" + checks_table(own, true);
  if (s.kind != "torso")
    out += "<h3>Phase transitions</h3>\n<pre class=\"log\">" +
           (s.transitions.empty() ? std::string("(none)") : esc(s.transitions)) + "</pre>\n";
  if (s.box2d) {
    const Box2dSection& b = *s.box2d;
    out +=
        "<h3>Box2D comparison</h3>\n<p class=\"meta\">The same initial state in the Box2D "
        "ragdoll (src/ragdoll)" +
        std::string(s.player && !s.player->ghost.empty()
                        ? ": drawn behind the model in violet in the frames above"
                        : "") +
        ". Data: <a href=\"" + esc(b.csv) + "\">" + esc(b.csv) + "</a></p>\n";
    out += "<ul class=\"meta\">";
    for (const std::string& line : b.settings) out += "<li>" + esc(line) + "</li>";
    out += "</ul>\n" + checks_table(b.checks, false);
    out += figures_html(b.figures);
  }
  if (s.mujoco) {
    out +=
        "<h3>MuJoCo check</h3>\n<p class=\"meta\">The run in MuJoCo's model of the robot's "
        "MJCF (src/mujoco_engine): its torques and toe wrenches in MuJoCo's equations of motion "
        "at every sample, and each flight integrated by MuJoCo from lift-off to touchdown.</p>\n"
        "<ul class=\"meta\">";
    for (const std::string& line : s.mujoco->settings) out += "<li>" + esc(line) + "</li>";
    out += "</ul>\n" + checks_table(s.mujoco->checks, false);
  }
  return out + "</section>\n";
}

}  // namespace

std::string index_html(const ReportData& r) {
  const CheckCounts counts = count_checks(r.scenarios);
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta "
      "name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>biped9 report: " +
      std::string(counts.failed ? "FAIL" : "PASS") + "</title>\n<style>" + kPageCss +
      "</style>\n</head>\n<body>\n";
  out += header_html(r, counts);
  out += "<main>\n" + failures_html(r);

  // Failed scenarios first, otherwise in the order given.
  std::vector<const ScenarioReport*> order;
  for (const ScenarioReport& s : r.scenarios) order.push_back(&s);
  std::stable_partition(order.begin(), order.end(),
                        [](const ScenarioReport* s) { return count_checks(s->checks).failed > 0; });
  out += overview_html(r);
  if (r.baseline) out += baseline_html(*r.baseline);
  out += robot_html(r);
  for (const ScenarioReport* s : order) out += scenario_html(*s);
  out += "</main>\n<footer>biped9 " + esc(r.version) + " (" + esc(r.commit) +
         ") · <code>biped9 report</code> · this folder is self-contained: index.html, "
         "summary.json, junit.xml, summary.md, data/, frames/, "
         "plots/</footer>\n<script>" +
         std::string(kPageJs) + "</script>\n</body>\n</html>\n";
  return out;
}

}  // namespace biped9::report
