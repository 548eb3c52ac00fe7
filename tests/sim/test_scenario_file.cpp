// Scenario files: the ones in assets/ are the built-ins, bad ones are refused naming the field.
#include <gtest/gtest.h>

#include "scenario_runs.hpp"
#include "sim/input_error.hpp"
#include "support/temp_dir.hpp"

namespace biped9::sim {
namespace {

const std::string kDir = std::string(BIPED9_ASSETS) + "/scenarios/";

TEST(ScenarioFile, AssetsAreTheBuiltIns) {
  for (const std::string& name : builtin_scenarios()) {
    Scenario a = load_scenario(kDir + name + ".json"), b = find_scenario(name);
    a.settings.output_dt = 0.01;
    b.settings.output_dt = 0.01;
    if (a.kind != ScenarioKind::torso) a.duration = b.duration = 0.2;
    EXPECT_EQ(csv_text(run_scenario(a, test::table2())), csv_text(run_scenario(b, test::table2())))
        << name;
  }
}

struct Bad {
  const char* name;
  const char* json;
  const char* message;
};

class BadScenarioFile : public ::testing::TestWithParam<Bad> {};

TEST_P(BadScenarioFile, IsRefused) {
  test::TempDir dir;
  const std::string f = dir.file("s.json", GetParam().json);
  try {
    run_scenario(load_scenario(f), test::table2());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), f + ": " + GetParam().message);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadScenarioFile,
    ::testing::Values(
        Bad{"NoKind", R"({"steps": 3})", "kind: missing"},
        Bad{"BadKind", R"({"kind": "run"})",
            "kind: must be one of torso, flight, step, walk, jump (got 'run')"},
        Bad{"UnknownKey", R"({"kind": "walk", "stepz": 3})", "stepz: unknown key"},
        Bad{"StepsType", R"({"kind": "walk", "steps": 2.5})", "steps: must be an integer"},
        Bad{"StepsRange", R"({"kind": "walk", "steps": 0})",
            "steps: must be between 1 and 1000 (got 0)"},
        Bad{"Duration", R"({"kind": "flight", "duration": -1})",
            "duration: must be positive (got -1.0)"},
        Bad{"Q0", R"({"kind": "flight", "q0": [1, 2]})", "q0: must be an array of 9 numbers"},
        Bad{"Method", R"({"kind": "flight", "integrator": {"method": "euler"}})",
            "integrator.method: must be rk4 or dopri5 (got 'euler')"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace biped9::sim
