// Scenario files: the ones in assets/ are the built-ins; every field of every kind, with every
// kind of bad value, is refused naming the file and the field.
#include <gtest/gtest.h>

#include "field_cases.hpp"
#include "io/input_error.hpp"
#include "scenario_runs.hpp"
#include "support/run_command.hpp"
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

// The loader's fields (scenario.cpp) by kind, each optional but for kind.
std::vector<test::Field> scenario_fields(const std::string& kind) {
  using test::Rule;
  std::vector<test::Field> f = {{"name", Rule::text},
                                {"duration", Rule::positive_max, false, 0, kMaxDuration},
                                {"output_dt", Rule::range, false, kMinOutputDt, 1.0},
                                {"baumgarte", Rule::positive_max, false, 0, kMaxBaumgarte},
                                {"integrator", Rule::object},
                                {"integrator.method", Rule::text},
                                {"integrator.dt", Rule::range, false, kMinStepDt, 1.0},
                                {"integrator.abs_tol", Rule::range, false, kMinTolerance, 1.0},
                                {"integrator.rel_tol", Rule::range, false, kMinTolerance, 1.0},
                                {"integrator.max_steps", Rule::count, false, 1, kMaxSteps}};
  const auto add = [&](Rule rule, std::initializer_list<const char*> keys, int size = 0) {
    for (const char* k : keys) f.push_back({k, rule, false, 0, 0, size});
  };
  if (kind == "torso") {
    add(Rule::positive, {"mass", "inertia"});
    add(Rule::vector, {"com"}, 2);
    add(Rule::vector, {"q0", "nu0"}, 3);
  } else if (kind == "flight") {
    add(Rule::vector, {"q0", "qd0"}, 9);
  } else if (kind == "step") {
    add(Rule::positive, {"step_length", "hip_height", "step_time", "touchdown_speed"});
    add(Rule::non_negative, {"clearance", "mu"});
  } else if (kind == "walk") {
    f.push_back({"steps", Rule::count, false, 1, 1000});
    add(Rule::positive, {"step_length", "hip_height", "single_support", "double_support", "stop",
                         "touchdown_speed"});
    add(Rule::non_negative, {"settle", "clearance", "mu"});
  } else if (kind == "run") {
    f.push_back({"strides", Rule::count, false, 1, 1000});
    f.push_back({"stop_strides", Rule::count, false, 1, 1000});
    add(Rule::positive, {"speed", "stop_speed", "hip_height", "stance_time", "flight_time", "stop",
                         "touchdown_speed"});
    add(Rule::non_negative, {"tuck", "settle", "clearance", "mu"});
  } else {
    add(Rule::positive, {"stand_height", "crouch_height", "takeoff_height", "takeoff_speed",
                         "crouch_time", "push_time", "tuck_time", "land_time"});
    add(Rule::non_negative, {"tuck", "settle", "mu"});
  }
  return f;
}

// The asset of a kind with every common field set too.
nlohmann::json full_scenario(const std::string& kind) {
  nlohmann::json doc = nlohmann::json::parse(test::slurp(kDir + kind + ".json"));
  doc.update({{"duration", 1.0}, {"output_dt", 0.01}, {"baumgarte", 20.0}});
  doc["integrator"] = {{"method", "rk4"}, {"dt", 1e-3}, {"abs_tol", 1e-9}, {"rel_tol", 1e-9}};
  return doc;
}

// Per kind: its asset with every common field set, then each field spoilt; then the cases of
// the kind itself, of the file as a whole and of the plan's relations.
std::vector<test::FieldCase> scenario_cases() {
  std::vector<test::FieldCase> cases = {
      {"Empty", "", "is empty"},
      {"NotAnObject", "\"walk\"", "must hold one JSON object"},
      {"Truncated", R"({"kind": "walk", "steps": )", "steps: malformed JSON: parse error"},
      {"TruncatedInArray", R"({"kind": "flight", "q0": [0, 1)",
       "q0[1]: malformed JSON: parse error"},
      {"NoKind", R"({"steps": 3})", "kind: missing"},
      {"KindNumber", R"({"kind": 3})", "kind: must be a string"},
      {"BadKind", R"({"kind": "sprint"})",
       "kind: must be one of torso, flight, step, walk, jump, run, gait (got 'sprint')"},
      {"DuplicateKey", R"({"kind": "walk", "steps": 3, "steps": 4})", "steps: duplicate key"},
      {"FieldOfAnotherKind", R"({"kind": "flight", "steps": 3})", "steps: unknown key"},
      {"Method", R"({"kind": "flight", "integrator": {"method": "euler"}})",
       "integrator.method: must be rk4 or dopri5 (got 'euler')"},
      {"JumpCrouchAboveStand", R"({"kind": "jump", "crouch_height": 1.1})",
       "crouch_height = 1.1: must be below stand_height"},
      {"JumpTakeoffBelowCrouch", R"({"kind": "jump", "takeoff_height": 0.8})",
       "takeoff_height = 0.8: must be above crouch_height"},
      {"WalkLongerThanTheLimit", R"({"kind": "walk", "steps": 200})",
       "the plan lasts 160.5 s, more than 100 s (set a shorter duration)"},
      {"GroundNotAnArray", R"({"kind": "walk", "ground": 0})",
       "ground: must be an array of [x, y] points"},
      {"GroundPointNotAPair", R"({"kind": "walk", "ground": [[0, 0], [1]]})",
       "ground: point 1 must be an array of 2 numbers [x, y]"},
      {"GroundPointText", R"({"kind": "walk", "ground": [[0, 0], [1, "a"]]})",
       "ground: point 1 must be an array of 2 numbers [x, y]"},
      {"GroundOnePoint", R"({"kind": "walk", "ground": [[0, 0]]})",
       "ground: must have at least 2 points (or none: the flat floor y = 0)"},
      {"GroundBackwards", R"({"kind": "walk", "ground": [[0, 0], [1, 0], [0.5, 0]]})",
       "ground: point 2: x must not decrease (x non-decreasing, a riser as two points at one x)"},
      {"GroundThreeAtOneX", R"({"kind": "step", "ground": [[0, 0], [1, 0], [1, 1], [1, 2]]})",
       "ground: point 3: three points at one x (a riser is two)"},
      {"GroundFar", R"({"kind": "jump", "ground": [[0, 0], [1e4, 0]]})",
       "ground: point 1: coordinates must be finite and within ±1000 m"},
      {"GroundOverflow", R"({"kind": "jump", "ground": [[0, 0], [1, 1e999]]})",
       "ground[1][1]: malformed JSON"},
      {"GroundOneX", R"({"kind": "jump", "ground": [[0, 0], [0, 1]]})",
       "ground: must span some x (all points at one x)"},
      {"GroundOfAFlight", R"({"kind": "flight", "ground": [[0, 0], [1, 0]]})",
       "ground: applies only to gait scenarios (step, walk, jump, run, gait)"}};
  for (const std::string kind : {"torso", "flight", "step", "walk", "jump", "run"}) {
    for (test::FieldCase& c :
         test::field_cases(full_scenario(kind), scenario_fields(kind), kind + "_"))
      cases.push_back(c);
  }
  return cases;
}

class BadScenarioFile : public ::testing::TestWithParam<test::FieldCase> {};

// Refused when loaded or, for a gait, when planned: the plan's messages name the file too.
TEST_P(BadScenarioFile, IsRefusedNamingFileFieldAndReason) {
  test::expect_refused(GetParam(), [](const std::string& f) {
    const Scenario s = load_scenario(f);
    if (s.kind != ScenarioKind::torso && s.kind != ScenarioKind::flight) plan_of(s, test::table2());
  });
}

INSTANTIATE_TEST_SUITE_P(Cases, BadScenarioFile, ::testing::ValuesIn(scenario_cases()),
                         [](const auto& info) { return info.param.name; });

// Every field of the list is one the loader reads: set to a good value, the file loads.
TEST(ScenarioFile, EveryListedFieldIsRead) {
  test::TempDir dir;
  for (const std::string kind : {"torso", "flight", "step", "walk", "jump", "run"}) {
    const nlohmann::json doc = full_scenario(kind);
    std::size_t listed = 0;
    for (const test::Field& f : scenario_fields(kind))
      listed += f.path.find('.') == std::string::npos;
    EXPECT_EQ(doc.size(), listed + 1) << kind;  // + kind
    const Scenario s = load_scenario(dir.file(kind + ".json", doc.dump()));
    EXPECT_EQ(s.settings.integrator.method, Method::rk4) << kind;
    EXPECT_EQ(s.settings.output_dt, 0.01) << kind;
    EXPECT_EQ(s.source, dir.path() / (kind + ".json"));
  }
}

}  // namespace
}  // namespace biped9::sim
