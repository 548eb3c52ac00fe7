// A sweep's rows against the checks that decide them: each margin in runs.csv is threshold −
// value of its check (to the bit) and negative exactly when that check failed, on the slope and
// the stairs; pushes, ground points and a gait file's phase fields are varied into the
// variants' files, which run to the same rows; what cannot be varied is refused by name.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/input_error.hpp"
#include "sim/checks.hpp"
#include "sim/robot_file.hpp"
#include "sim/scenario.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"
#include "sweep/rows.hpp"
#include "sweep/sweep.hpp"

namespace biped9::sweep {
namespace {

namespace fs = std::filesystem;

// The sweep TEXT run into DIR/o (every variant's files when ALL) and its rows read back.
std::vector<Row> sweep_rows(const test::TempDir& dir, const std::string& text, bool all = false) {
  SweepOptions o;
  o.file = dir.file("s.json", text);
  o.out = (dir.path() / "o").string();
  o.jobs = 2;
  o.folders = all ? VariantFolders::all : VariantFolders::failed;
  o.reproduce = [](const VariantFiles&) { return std::string(); };
  run_sweep(o);
  RowReader reader(o.out + "/runs.csv");
  std::vector<Row> rows;
  for (Row r; reader.next(r);) rows.push_back(r);
  return rows;
}

// The physics checks of variant V run again from its files' objects.
std::vector<sim::Check> checks_of(const Variant& v) {
  const model::Robot robot = sim::load_robot_text(v.robot.dump(), "robot.json");
  const sim::Scenario s = sim::load_scenario_text(v.scenario.dump(), "scenario.json");
  return sim::physics_checks(sim::run_scenario(s, robot), robot);
}

const sim::Check& check_of(const std::vector<sim::Check>& checks, const std::string& id) {
  for (const sim::Check& c : checks)
    if (c.id == id) return c;
  throw std::runtime_error("no check " + id);
}

// μ 0.2 leaves the friction cone on both; the others pass.
TEST(SweepMargins, AreTheChecksOwnOnTheSlopeAndTheStairs) {
  for (const char* scenario : {"slope", "stairs"}) {
    test::TempDir d;
    const std::string text = std::string(R"({"name": "m", "scenario": ")") + scenario +
                             R"(", "vary": {"scenario.mu": {"values": [0.2, 0.5, 0.8]}}})";
    const std::vector<Row> rows = sweep_rows(d, text);
    const Sweep sweep = load_sweep(d.path() / "s.json");
    ASSERT_EQ(rows.size(), 3u);
    std::size_t negative = 0;
    for (const Row& row : rows) {
      const std::vector<sim::Check> checks = checks_of(make_variant(sweep, row.id));
      for (std::size_t k = 0; k < kMargins; ++k) {
        const sim::Check& c = check_of(checks, kMarginColumns[k].check_id);
        ASSERT_FALSE(c.at_least);
        EXPECT_EQ(row.metrics[k], c.threshold - c.value) << scenario << " " << row.id << " " << k;
        EXPECT_EQ(row.metrics[k] < 0, !c.pass()) << scenario << " " << row.id << " " << k;
        negative += row.metrics[k] < 0;
      }
      // The check that decided: the first that failed, its margin negative.
      std::string first;
      for (const sim::Check& c : checks)
        if (!c.pass() && first.empty()) first = c.id;
      EXPECT_EQ(row.check, first) << scenario << " " << row.id;
      EXPECT_EQ(row.verdict == Verdict::pass, first.empty());
    }
    EXPECT_EQ(rows[0].verdict, Verdict::fail) << scenario;
    EXPECT_EQ(rows[0].check, "friction_cone") << scenario;
    EXPECT_LT(rows[0].metrics[1], 0.0) << scenario;
    EXPECT_GE(negative, 1u);
  }
}

// Every check of every kind a sweep runs has an id, none shared within a run.
TEST(SweepMargins, EveryCheckHasItsOwnId) {
  for (const char* name : {"flight", "step", "walk", "jump", "run", "slope", "stairs"}) {
    const model::Robot robot = model::Robot::table2();
    sim::Scenario s = sim::find_scenario(name);
    s.duration = std::min(s.duration, 0.05);
    const std::vector<sim::Check> checks = sim::physics_checks(sim::run_scenario(s, robot), robot);
    for (std::size_t i = 0; i < checks.size(); ++i) {
      EXPECT_FALSE(checks[i].id.empty()) << name << ": " << checks[i].name;
      for (std::size_t j = 0; j < i; ++j) EXPECT_NE(checks[i].id, checks[j].id) << name;
    }
  }
}

// A gait file (the step's phase) on a ground profile, with a push.
constexpr const char* kGait = R"({"kind": "gait", "hip_advance": 0.5,
  "ground": [[-2, 0], [1, 0], [4, 0]],
  "pushes": [{"t": 0.2, "duration": 0.1, "force": [5, 0]}],
  "phases": [{"support": "leg1", "duration": 0.7, "toes": [0, -0.5], "hip_height": 1.05,
              "hip_travel": 0.5, "swing_to": 0.5, "clearance": 0.05, "touchdown_speed": 0.05}]})";

std::string gait_sweep(const std::string& vary) {
  return std::string(R"({"name": "g", "scenario": )") + kGait + R"(, "vary": )" + vary + "}";
}

TEST(SweepVary, PushesGroundPointsAndPhaseFields) {
  test::TempDir d;
  const std::vector<Row> rows = sweep_rows(d, gait_sweep(R"({
    "scenario.pushes[0].force[0]": {"values": [0, 8]},
    "scenario.pushes[0].t": {"values": [0.25]},
    "scenario.pushes[0].duration": {"uniform": [0.05, 0.1]},
    "scenario.ground[2][1]": {"values": [0, 0.01]},
    "scenario.phases[0].clearance": {"values": [0.05, 0.06]},
    "scenario.phases[0].toes[1]": {"values": [-0.5]}})"),
                                           true);
  const char* const pointers[] = {"/ground/2/1",        "/phases/0/clearance", "/phases/0/toes/1",
                                  "/pushes/0/duration", "/pushes/0/force/0",   "/pushes/0/t"};
  ASSERT_EQ(rows.size(), 8u);
  for (const Row& row : rows) {
    const fs::path dir = d.path() / "o" / "variants" / std::to_string(row.id);
    Variant v;
    v.id = row.id;
    v.values = row.values;
    v.scenario = nlohmann::json::parse(test::slurp(dir / "scenario.json"));
    v.robot = nlohmann::json::parse(test::slurp(dir / "robot.json"));
    for (std::size_t i = 0; i < 6; ++i)
      EXPECT_EQ(v.scenario.at(nlohmann::json::json_pointer(pointers[i])).get<double>(),
                row.values[i])
          << pointers[i];
    // The variant's files run alone to the same row.
    const Outcome o = run_variant(v, false, variant_files("g", row.id));
    RowReader reader((d.path() / "o" / "runs.csv").string());
    Row expected;
    while (reader.next(expected) && expected.id != row.id) {
    }
    EXPECT_EQ(row_line(v, o, false), reader.line());
  }
  // The values reach the run: a push of 0 N (id 0) and one of 8 N (id 1) give different
  // tracking margins.
  EXPECT_EQ(rows[1].values[4], 8.0);
  EXPECT_NE(rows[0].metrics[4], rows[1].metrics[4]);
}

void expect_refused(const std::string& vary, const std::string& message) {
  try {
    load_sweep_text(gait_sweep(vary), "s.json", "");
    ADD_FAILURE() << vary << " accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "s.json: " + message);
  }
}

TEST(SweepVary, WhatCannotBeVariedIsRefusedByName) {
  expect_refused(R"({"scenario.pushes[1].t": {"values": [1]}})",
                 "vary.scenario.pushes[1].t: the base scenario has no pushes[1] (its pushes: "
                 "pushes[0] to pushes[0])");
  expect_refused(R"({"scenario.pushes[0].force[2]": {"values": [1]}})",
                 "vary.scenario.pushes[0].force[2]: not a number of pushes[0] (its numbers: "
                 "pushes[0].duration, pushes[0].force[0..1], pushes[0].t)");
  expect_refused(R"({"scenario.pushes[0].colour": {"values": [1]}})",
                 "vary.scenario.pushes[0].colour: not a number of pushes[0] (its numbers: "
                 "pushes[0].duration, pushes[0].force[0..1], pushes[0].t)");
  expect_refused(R"({"scenario.ground[0][2]": {"values": [1]}})",
                 "vary.scenario.ground[0][2]: not a ground point's number (ground[0][0] its x, "
                 "ground[0][1] its y)");
  expect_refused(R"({"scenario.ground[3][0]": {"values": [1]}})",
                 "vary.scenario.ground[3][0]: the base scenario has no ground[3] (its ground: "
                 "ground[0] to ground[2])");
  expect_refused(R"({"scenario.phases[0].support": {"values": [1]}})",
                 "vary.scenario.phases[0].support: not a number of phases[0] (its numbers: "
                 "phases[0].clearance, phases[0].duration, phases[0].hip_height, "
                 "phases[0].hip_travel, phases[0].swing_to, phases[0].toes[0..1], "
                 "phases[0].touchdown_speed)");
  expect_refused(R"({"scenario.phases.duration": {"values": [1]}})",
                 "vary.scenario.phases.duration: not a field that a sweep varies in this "
                 "scenario (mu, hip_advance, stand_height, pushes[K].…, ground[K][i], "
                 "phases[K].…)");
  expect_refused(R"({"scenario.phases[x].duration": {"values": [1]}})",
                 "vary.scenario.phases[x].duration: 'phases' takes an index: phases[K]");
  try {
    load_sweep_text(
        R"({"name": "w", "scenario": "walk", "vary": {"scenario.pushes[0].t": {"values": [1]}}})",
        "s.json", "");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "s.json: vary.scenario.pushes[0].t: the base scenario has no pushes (give them in "
              "the scenario the sweep varies)");
  }
}

}  // namespace
}  // namespace biped9::sweep
