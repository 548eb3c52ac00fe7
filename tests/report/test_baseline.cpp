// --baseline: a check that does not apply has no value (null) in every output, and the
// comparison reports n/a on one side as such rather than comparing numbers; values that move
// beyond kValueChangeShare of their threshold are listed with verdict changes; the robot's and
// the scenarios' fields that differ are listed with both values; and the baseline is read once,
// so that one replaced after it was loaded is not mixed in.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include "render/png.hpp"
#include "report/baseline.hpp"
#include "report/outputs.hpp"
#include "support/temp_dir.hpp"

namespace biped9::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

ReportCheck check(const char* name, double value, bool applicable = true) {
  return {kPhysicsGroup, {name, value, 10.0, false, "m", "", applicable}};
}

// Now: a within tolerance of the baseline, b beyond it, c n/a on both sides, d n/a then and 0
// now (the baseline written as older reports wrote n/a: value 0), e 0 then and n/a now.
ReportData current() {
  ReportData r;
  r.robot = model::Robot::table2();
  r.robot.torso.mass = 55;
  ScenarioReport s;
  s.name = "walk";
  s.checks = {check("a", 1.0), check("b", 2.0), check("c", 0.0, false), check("d", 0.0),
              check("e", 0.0, false)};
  s.inputs = {{"kind", "walk"}, {"steps", 10}};
  r.scenarios = {s};
  return r;
}

json baseline_summary() {
  json j = summary_json(current());
  j["robot"]["torso"]["mass"] = 53;
  json& results = j["scenarios"][0]["results"];
  results[0]["value"] = 1.0 + 0.5 * kValueChangeShare * 10.0;
  results[1]["value"] = 2.5;
  results[3]["value"] = 0.0;
  results[3]["verdict"] = "n/a";
  results[4]["value"] = 0.0;
  results[4]["verdict"] = "pass";
  j["scenarios"][0]["inputs"] = {{"kind", "walk"}, {"steps", 6}, {"clearance", 0.08}};
  return j;
}

void write(const fs::path& file, const std::string& bytes) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << bytes;
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// A 4×4 PNG of one grey level, at FILE.
void grey_png(const fs::path& file, std::uint8_t level) {
  render::Image image;
  image.resize(4, 4);
  std::fill(image.rgb.begin(), image.rgb.end(), level);
  fs::create_directories(file.parent_path());
  render::write_png(image, file.string());
}

std::map<std::string, CheckDelta> by_name(const BaselineComparison& b) {
  std::map<std::string, CheckDelta> out;
  for (const CheckDelta& d : b.deltas) out.emplace(d.name, d);
  return out;
}

// current() against a baseline folder in DIR holding SUMMARY alone, as a report holds it.
ReportData compared_with_baseline(const test::TempDir& dir, const json& summary) {
  write(dir.path() / "base/summary.json", summary.dump(2));
  fs::create_directories(dir.path() / "now");
  ReportData r = current();
  r.baseline = compare_with_baseline(load_baseline((dir.path() / "base").string()), r,
                                     dir.path() / "now", 0);
  return r;
}

TEST(Baseline, NotApplicableIsNullAndComparedAsSuch) {
  test::TempDir dir;
  const ReportData r = compared_with_baseline(dir, baseline_summary());
  const auto d = by_name(*r.baseline);
  EXPECT_EQ(d.at("a").value_change, ValueChange::same);
  EXPECT_EQ(d.at("b").value_change, ValueChange::moved);
  EXPECT_EQ(d.at("c").value_change, ValueChange::same);
  EXPECT_EQ(d.at("d").value_change, ValueChange::became_applicable);
  EXPECT_EQ(d.at("e").value_change, ValueChange::became_not_applicable);
  EXPECT_FALSE(d.at("d").baseline->value);  // n/a, whatever value the baseline wrote

  const json j = summary_json(r);
  const json& results = j["scenarios"][0]["results"];
  EXPECT_TRUE(results[2]["value"].is_null()) << results[2];
  EXPECT_TRUE(results[4]["value"].is_null()) << results[4];
  EXPECT_EQ(results[3]["value"], 0.0);
  const json& checks = j["baseline"]["checks"];
  EXPECT_TRUE(checks[3]["baseline"].is_null() && checks[3]["delta"].is_null()) << checks[3];
  EXPECT_EQ(checks[3]["value_change"], "became applicable");
  EXPECT_TRUE(checks[4]["value"].is_null() && checks[4]["delta"].is_null()) << checks[4];
  EXPECT_EQ(checks[4]["baseline"], 0.0);
  EXPECT_EQ(checks[4]["value_change"], "became not applicable");
  EXPECT_EQ(checks[1]["delta"], 2.0 - 2.5);

  const std::string md = summary_markdown(r);
  EXPECT_NE(md.find("### Values changed since the baseline\n\nby more than 1 % of the check's "
                    "threshold, or to or from n/a\n\n"
                    "| scenario | check | baseline | now | delta |\n|---|---|---:|---:|---:|\n"
                    "| [walk](index.html#s-walk) | b | 2.5 m | 2 m | -0.5 m |\n"
                    "| [walk](index.html#s-walk) | d | n/a | 0 m | now applicable |\n"
                    "| [walk](index.html#s-walk) | e | 0 m | n/a | no longer applicable |\n\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| [walk](index.html#s-walk) | d | n/a → pass | n/a | 0 m | now applicable |\n"
                    "| [walk](index.html#s-walk) | e | pass → n/a | 0 m | n/a | no longer "
                    "applicable |\n"),
            std::string::npos)
      << md;
}

TEST(Baseline, ListsTheInputFieldsThatDiffer) {
  test::TempDir dir;
  const ReportData r = compared_with_baseline(dir, baseline_summary());
  const std::vector<InputChange>& inputs = r.baseline->inputs;
  ASSERT_EQ(inputs.size(), 3u);
  EXPECT_EQ(inputs[0].scenario, "");
  EXPECT_EQ(inputs[0].field, "torso.mass");
  EXPECT_EQ(*inputs[0].baseline, 53);
  EXPECT_EQ(*inputs[0].now, 55);
  EXPECT_EQ(inputs[1].field, "clearance");
  EXPECT_FALSE(inputs[1].now);
  EXPECT_EQ(inputs[2].field, "steps");
  const std::string md = summary_markdown(r);
  EXPECT_NE(md.find("### Inputs changed since the baseline\n\n| input | field | baseline | now |\n"
                    "|---|---|---|---|\n| robot | torso.mass | 53 | 55.0 |\n"
                    "| scenario walk | clearance | 0.08 | absent |\n"
                    "| scenario walk | steps | 6 | 10 |\n"),
            std::string::npos)
      << md;
  const json changed = summary_json(r)["baseline"]["inputs_changed"];
  ASSERT_EQ(changed.size(), 3u);
  EXPECT_EQ(changed[0],
            json({{"input", "robot"}, {"field", "torso.mass"}, {"baseline", 53}, {"now", 55.0}}));
  EXPECT_TRUE(changed[1]["now"].is_null());
  // A baseline from before inputs were recorded: said so, no field invented.
  json old = baseline_summary();
  old["scenarios"][0].erase("inputs");
  test::TempDir other;
  const BaselineComparison b = *compared_with_baseline(other, old).baseline;
  ASSERT_EQ(b.inputs.size(), 1u);
  EXPECT_EQ(b.inputs_unrecorded, std::vector<std::string>{"walk"});
}

// Loaded, then replaced whole (its old files gone) before the comparison: the comparison is
// wholly against what was loaded, checks and images alike.
TEST(Baseline, IsReadOnceSoAReplacementIsNotMixedIn) {
  test::TempDir dir;
  const fs::path base = dir.path() / "base", now = dir.path() / "now";
  write(base / "summary.json", baseline_summary().dump(2));
  grey_png(base / "frames/walk/frame_00000.png", 10);
  grey_png(base / "plots/walk_p.png", 200);
  grey_png(now / "frames/walk/frame_00000.png", 90);
  grey_png(now / "plots/walk_p.png", 200);
  const std::string first_frame = slurp(base / "frames/walk/frame_00000.png");
  const Baseline loaded = load_baseline(base.string());

  fs::remove_all(base);
  json other = baseline_summary();
  other["scenarios"][0]["results"][0]["value"] = 5.0;
  write(base / "summary.json", other.dump(2));
  grey_png(base / "frames/walk/frame_00000.png", 90);  // as now: would be unchanged
  grey_png(base / "plots/walk_p.png", 0);              // would be changed

  const BaselineComparison b = compare_with_baseline(loaded, current(), now, 0);
  EXPECT_EQ(b.images_compared, 2u);
  ASSERT_EQ(b.changed.size(), 1u);
  EXPECT_EQ(b.changed[0].file, "frames/walk/frame_00000.png");
  EXPECT_EQ(b.changed[0].max_difference, 80);
  EXPECT_EQ(slurp(now / b.changed[0].baseline), first_frame);
  EXPECT_EQ(*by_name(b).at("a").baseline->value, 1.0 + 0.5 * kValueChangeShare * 10.0);
}

}  // namespace
}  // namespace biped9::report
