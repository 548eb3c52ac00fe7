// The text entry points of the loaders (load_robot_text, load_scenario_text; the fuzz targets
// use them): the text of a file gives what the file gives, and messages name NAME.
#include <gtest/gtest.h>

#include <string>

#include "io/input_error.hpp"
#include "scenario_runs.hpp"
#include "sim/robot_file.hpp"
#include "support/run_command.hpp"

namespace biped9::sim {
namespace {

const std::string kAssets = BIPED9_ASSETS;

std::string error_of(void (*load)(const std::string&), const std::string& text) {
  try {
    load(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(TextLoaders, RobotTextIsTheRobotFile) {
  const std::string file = kAssets + "/robots/table2.json";
  EXPECT_EQ(robot_to_json(load_robot_text(test::slurp(file), "mem.json")),
            robot_to_json(load_robot(file)));
}

TEST(TextLoaders, RobotTextErrorsNameTheGivenName) {
  const auto robot = [](const std::string& t) { load_robot_text(t, "mem.json"); };
  EXPECT_EQ(error_of(robot, " \n"), "mem.json: is empty");
  EXPECT_EQ(error_of(robot, "[1]"), "mem.json: must hold one JSON object");
  EXPECT_EQ(error_of(robot, "{\"gravity\": 1").rfind("mem.json: gravity: malformed JSON: ", 0), 0u);
  EXPECT_EQ(error_of(robot, "{\"gravity\": -1}").rfind("mem.json: gravity: must be positive", 0),
            0u);
}

TEST(TextLoaders, ScenarioTextIsTheScenarioFile) {
  for (const std::string& name : builtin_scenarios()) {
    const std::string file = kAssets + "/scenarios/" + name + ".json";
    Scenario a = load_scenario_text(test::slurp(file), file), b = load_scenario(file);
    EXPECT_EQ(a.name, b.name);
    a.settings.output_dt = b.settings.output_dt = 0.01;
    if (a.kind != ScenarioKind::torso) a.duration = b.duration = 0.05;
    EXPECT_EQ(csv_text(run_scenario(a, test::table2())), csv_text(run_scenario(b, test::table2())))
        << name;
  }
}

TEST(TextLoaders, ScenarioTextNamesAfterTheStem) {
  EXPECT_EQ(load_scenario_text("{\"kind\": \"flight\"}", "dir/my-flight.json").name, "my-flight");
  const auto scenario = [](const std::string& t) { load_scenario_text(t, "mem.json"); };
  EXPECT_EQ(error_of(scenario, ""), "mem.json: is empty");
  EXPECT_EQ(error_of(scenario, "{\"kind\": \"flight\", \"spare\": 1}"),
            "mem.json: spare: unknown key");
}

}  // namespace
}  // namespace biped9::sim
