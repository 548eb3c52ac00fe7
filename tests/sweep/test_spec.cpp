// Sweep files: the grid's mixed-radix order, random draws that depend only on (seed, id) with
// the moments of their distributions, and every bad field refused by name.
#include <gtest/gtest.h>

#include <cmath>

#include "io/input_error.hpp"
#include "sim/robot_file.hpp"
#include "sweep/spec.hpp"

namespace biped9::sweep {
namespace {

Sweep sweep_of(const std::string& text) {
  return load_sweep_text(text, "s.json", "");
}

TEST(SweepSpec, GridVariantsRunThroughTheValuesLastFieldFastest) {
  const Sweep s = sweep_of(R"({"name": "g", "scenario": "walk", "vary": {
      "scenario.step_length": {"linspace": [0.3, 0.6, 4]}, "scenario.mu": {"values": [0.4, 0.8]}}})");
  ASSERT_EQ(s.variants(), 8u);
  ASSERT_EQ(s.fields[0].path, "scenario.mu");  // path order
  const double lengths[4] = {0.3, 0.3 + 0.3 / 3, 0.3 + 0.6 / 3, 0.6};
  for (std::size_t id = 0; id < 8; ++id) {
    const Variant v = make_variant(s, id);
    EXPECT_EQ(v.values[0], id < 4 ? 0.4 : 0.8);
    EXPECT_EQ(v.values[1], lengths[id % 4]) << id;
    EXPECT_EQ(v.scenario.at("step_length").get<double>(), lengths[id % 4]);
    EXPECT_EQ(v.scenario.at("kind"), "walk");
    EXPECT_EQ(v.robot, sim::robot_to_json(model::Robot::table2()));
  }
}

// The built-ins with a robot are those of simulate and report (one table, sim/scenario_kind):
// the files among them as compiled in, the others their kind's defaults; the gait kind is no
// built-in, the free torso has no robot.
TEST(SweepSpec, BuiltinScenariosAreThoseOfTheOtherCommands) {
  for (const char* name : {"flight", "step", "walk", "jump", "run", "slope", "stairs"}) {
    const Sweep s = sweep_of(std::string(R"({"name": "b", "scenario": ")") + name +
                             R"(", "vary": {"robot.torso.mass": {"values": [53]}}})");
    EXPECT_EQ(s.scenario.at("kind"),
              std::string(name) == "slope" || std::string(name) == "stairs" ? "walk" : name);
  }
  EXPECT_TRUE(sweep_of(R"({"name": "b", "scenario": "stairs",
      "vary": {"robot.torso.mass": {"values": [53]}}})")
                  .scenario.contains("ground"));
  const std::pair<const char*, const char*> refused[] = {
      {"gait",
       "s.json: scenario: 'gait' is neither a built-in scenario (flight, step, walk, jump, run, "
       "slope, stairs) nor a readable file"},
      {"torso-offset",
       "s.json: scenario: a torso scenario has no robot to vary: sweeps take flight, step, walk, "
       "jump, run, slope, stairs or a file of one"}};
  for (const auto& [name, message] : refused) {
    try {
      sweep_of(std::string(R"({"name": "b", "scenario": ")") + name +
               R"(", "vary": {"robot.torso.mass": {"values": [53]}}})");
      ADD_FAILURE() << name;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), message);
    }
  }
}

// A linspace of one point is its start (n − 1 = 0 would divide by zero).
TEST(SweepSpec, LinspaceOfOnePointIsItsStart) {
  const Sweep s = sweep_of(R"({"name": "g", "scenario": "walk", "vary": {
      "scenario.step_length": {"linspace": [0.35, 0.6, 1]}}})");
  ASSERT_EQ(s.variants(), 1u);
  EXPECT_EQ(make_variant(s, 0).values[0], 0.35);
  EXPECT_EQ(make_variant(s, 0).scenario.at("step_length").get<double>(), 0.35);
}

TEST(SweepSpec, RandomDrawsDependOnlyOnSeedAndId) {
  const std::string text = R"({"name": "r", "scenario": "walk", "samples": 3, "seed": 42, "vary": {
      "robot.torso.mass": {"scale": [0.8, 1.2]}, "scenario.mu": {"values": [0.4, 0.8]}}})";
  const Sweep a = sweep_of(text), b = sweep_of(text);
  for (std::size_t id = 0; id < 6; ++id) {
    const Variant va = make_variant(a, id), vb = make_variant(b, 5 - id);
    EXPECT_EQ(make_variant(b, id).values, va.values);  // another sweep object, another order
    const double mass = va.robot.at("torso").at("mass").get<double>();
    EXPECT_EQ(mass, va.values[0]);
    EXPECT_GE(mass, 0.8 * model::Robot::table2().torso.mass);
    EXPECT_LT(mass, 1.2 * model::Robot::table2().torso.mass);
    EXPECT_NE(va.values[0], vb.values[0]);
  }
  const Sweep other =
      sweep_of(R"({"name": "r", "scenario": "walk", "samples": 3, "seed": 43, "vary": {
      "robot.torso.mass": {"scale": [0.8, 1.2]}, "scenario.mu": {"values": [0.4, 0.8]}}})");
  EXPECT_NE(make_variant(other, 0).values[0], make_variant(a, 0).values[0]);
}

// Sample mean and standard deviation within 5 standard errors of the distribution's.
void expect_moments(const Sweep& s, double mean, double sd, double lo, double hi) {
  const std::size_t n = s.variants();
  double sum = 0, sq = 0;
  for (std::size_t id = 0; id < n; ++id) {
    const double x = make_variant(s, id).values[0];
    EXPECT_GE(x, lo);
    EXPECT_LT(x, hi);
    sum += x;
    sq += x * x;
  }
  const double m = sum / double(n), v = sq / double(n) - m * m;
  EXPECT_NEAR(m, mean, 5 * sd / std::sqrt(double(n)));
  EXPECT_NEAR(std::sqrt(v), sd, 5 * sd / std::sqrt(2.0 * double(n)));
}

TEST(SweepSpec, UniformAndNormalDrawsHaveTheirDistributionsMoments) {
  expect_moments(sweep_of(R"({"name": "u", "scenario": "walk", "samples": 20000,
                     "vary": {"scenario.mu": {"uniform": [0.4, 0.8]}}})"),
                 0.6, 0.4 / std::sqrt(12.0), 0.4, 0.8);
  expect_moments(sweep_of(R"({"name": "n", "scenario": "walk", "samples": 20000,
                     "vary": {"scenario.mu": {"normal": [0.6, 0.05]}}})"),
                 0.6, 0.05, 0.6 - 0.05 * 8.6, 0.6 + 0.05 * 8.6);  // |z| ≤ √(−2 ln 2^-53)
}

struct BadSweep {
  const char* name;
  const char* text;
  const char* message;
};

class BadSweepFile : public ::testing::TestWithParam<BadSweep> {};

TEST_P(BadSweepFile, IsRefusedNamingTheField) {
  try {
    sweep_of(GetParam().text);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().message), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Fields, BadSweepFile,
    ::testing::Values(
        BadSweep{"NoName", R"({"scenario": "walk", "vary": {"scenario.mu": {"values": [1]}}})",
                 "s.json: name: missing"},
        BadSweep{"BadName",
                 R"({"name": ".x", "scenario": "walk", "vary": {"scenario.mu": {"values": [1]}}})",
                 "s.json: name: must not start with '.'"},
        BadSweep{
            "UnknownKey",
            R"({"name": "b", "scenario": "walk", "runs": 3, "vary": {"scenario.mu": {"values": [1]}}})",
            "s.json: runs: unknown key"},
        BadSweep{
            "TorsoScenario",
            R"({"name": "b", "scenario": "torso", "vary": {"robot.gravity": {"values": [1]}}})",
            "s.json: scenario: a torso scenario has no robot"},
        BadSweep{
            "NoSuchScenario",
            R"({"name": "b", "scenario": "nofile.json", "vary": {"robot.gravity": {"values": [1]}}})",
            "s.json: scenario: 'nofile.json' is neither"},
        BadSweep{
            "InlineScenarioField",
            R"({"name": "b", "scenario": {"kind": "walk", "step_length": -1}, "vary": {"robot.gravity": {"values": [1]}}})",
            "s.json: scenario: step_length: must be positive"},
        BadSweep{"NoVary", R"({"name": "b", "scenario": "walk", "vary": {}})",
                 "s.json: vary: must name 1 to 64"},
        BadSweep{
            "ScenarioPath",
            R"({"name": "b", "scenario": "walk", "vary": {"scenario.speed": {"values": [1]}}})",
            "s.json: vary.scenario.speed: not a field that a sweep varies in this scenario (steps, "
            "step_length"},
        BadSweep{
            "RobotPath",
            R"({"name": "b", "scenario": "walk", "vary": {"robot.leg3.mass": {"values": [1]}}})",
            "s.json: vary.robot.leg3.mass: not a robot field"},
        BadSweep{"OtherPath",
                 R"({"name": "b", "scenario": "walk", "vary": {"mu": {"values": [1]}}})",
                 "s.json: vary.mu: must start with 'scenario.' or 'robot.'"},
        BadSweep{
            "TwoDraws",
            R"({"name": "b", "scenario": "walk", "vary": {"scenario.mu": {"values": [1], "uniform": [0, 1]}}})",
            "s.json: vary.scenario.mu: must hold exactly one of"},
        BadSweep{"UnknownDraw",
                 R"({"name": "b", "scenario": "walk", "vary": {"scenario.mu": {"range": [0, 1]}}})",
                 "s.json: vary.scenario.mu.range: unknown key"},
        BadSweep{
            "ValueNotNumber",
            R"({"name": "b", "scenario": "walk", "vary": {"scenario.mu": {"values": [1, "x"]}}})",
            "s.json: vary.scenario.mu.values[1]: must be a finite number"},
        BadSweep{"NoValues",
                 R"({"name": "b", "scenario": "walk", "vary": {"scenario.mu": {"values": []}}})",
                 "s.json: vary.scenario.mu.values: must be an array of 1 to"},
        BadSweep{
            "LinspaceCount",
            R"({"name": "b", "scenario": "walk", "vary": {"scenario.mu": {"linspace": [0, 1, 2.5]}}})",
            "s.json: vary.scenario.mu.linspace: the count (third number) must be a whole number"},
        BadSweep{
            "LinspaceShape",
            R"({"name": "b", "scenario": "walk", "vary": {"scenario.mu": {"linspace": [0, 1]}}})",
            "s.json: vary.scenario.mu.linspace: must be an array of 3 numbers"},
        BadSweep{
            "UniformOrder",
            R"({"name": "b", "scenario": "walk", "vary": {"scenario.mu": {"uniform": [1, 0]}}})",
            "s.json: vary.scenario.mu.uniform: the lower bound must not exceed"},
        BadSweep{
            "NormalSd",
            R"({"name": "b", "scenario": "walk", "vary": {"scenario.mu": {"normal": [1, -0.1]}}})",
            "s.json: vary.scenario.mu.normal: the standard deviation must not be negative"},
        BadSweep{
            "ScaleOrder",
            R"({"name": "b", "scenario": "walk", "vary": {"scenario.mu": {"scale": [1.2, 0.8]}}})",
            "s.json: vary.scenario.mu.scale: the lower factor must not exceed"},
        BadSweep{
            "SamplesWithoutDraws",
            R"({"name": "b", "scenario": "walk", "samples": 2, "vary": {"scenario.mu": {"values": [1]}}})",
            "s.json: samples: must be 1 when no field is drawn at random"},
        BadSweep{
            "Seed",
            R"({"name": "b", "scenario": "walk", "seed": -1, "vary": {"scenario.mu": {"uniform": [0, 1]}}})",
            "s.json: seed: must be a whole number from 0 to 2^64 - 1"},
        BadSweep{
            "TooMany",
            R"({"name": "b", "scenario": "walk", "vary": {"scenario.mu": {"linspace": [0, 1, 100000]}, "scenario.step_length": {"linspace": [0.3, 0.6, 101]}}})",
            "s.json: vary: the grid times samples makes 10100000 variants, more than 10000000"},
        BadSweep{
            "Robot",
            R"({"name": "b", "scenario": "walk", "robot": "none.json", "vary": {"scenario.mu": {"values": [1]}}})",
            "s.json: robot: 'none.json' is not a readable file"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace biped9::sweep
