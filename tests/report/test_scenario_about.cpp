// The report's text on a scenario states the scenario's own values: each number of a scenario
// file (every field of its kind, generated from the kind's table) set to a value of its own
// appears in the text, and the built-in slope's and stairs' values (10 steps, hip height 0.95 m)
// are theirs, not the walk's defaults.
#include <gtest/gtest.h>

#include <sstream>

#include "report/scenario_about.hpp"
#include "sim/scenario.hpp"

namespace biped9::report {
namespace {

// A value as the text writes it: six significant digits, shortest.
std::string num(double x) {
  std::ostringstream text;
  text << x;
  return text.str();
}

TEST(ScenarioAbout, StatesEveryValueTheFileSets) {
  for (const char* kind : {"step", "walk", "jump", "run", "gait"}) {
    // Each field its own value, 7.01, 7.02, … (no two alike, none a default).
    std::string text = std::string(R"({"kind": ")") + kind + "\"";
    if (std::string(kind) == "gait")
      text +=
          R"(, "phases": [{"support": "both", "duration": 1.5, "toes": [0, 0], "com_x": [0, 0]}])";
    std::vector<std::pair<std::string, double>> set;
    sim::Scenario probe = sim::load_scenario_text(text + "}", "probe.json");
    int k = 0;
    for (const sim::GaitField& f : sim::gait_fields(probe)) {
      const double v = 7.0 + 0.01 * ++k;
      set.push_back({f.key, v});
      text += ", \"" + std::string(f.key) + "\": " + num(v);
    }
    for (const sim::CountField& c : sim::kind_info(probe.kind).counts(probe)) {
      const int n = c.min + 10 + k++;
      set.push_back({c.key, n});
      text += ", \"" + std::string(c.key) + "\": " + std::to_string(n);
    }
    const sim::Scenario s = sim::load_scenario_text(text + "}", "file.json");
    const std::string about = scenario_about(s);
    for (const auto& [key, v] : set)
      EXPECT_NE(about.find(num(v)), std::string::npos)
          << kind << ": " << key << " = " << v << " not stated: " << about;
  }
}

TEST(ScenarioAbout, SlopeAndStairsStateTheirOwnSteps) {
  for (const char* name : {"slope", "stairs"}) {
    const sim::Scenario s = sim::find_scenario(name);
    const std::string about = scenario_about(s);
    EXPECT_NE(about.find("(10 steps,"), std::string::npos) << about;
    EXPECT_NE(about.find("the hip height (0.95 m)"), std::string::npos) << about;
    EXPECT_NE(about.find("the swing clearance (" + num(s.walk.clearance) + " m)"),
              std::string::npos)
        << about;
    EXPECT_NE(about.find("on a ground profile of " + std::to_string(s.ground.points().size()) +
                         " points"),
              std::string::npos)
        << about;
    EXPECT_EQ(about.find("6 steps"), std::string::npos) << about;
    EXPECT_EQ(about.find("(1 m)"), std::string::npos) << about;
  }
  EXPECT_NE(scenario_about(sim::find_scenario("walk")).find("(6 steps,"), std::string::npos);
  EXPECT_NE(scenario_about(sim::find_scenario("slope")).find("the swing clearance (0.08 m)"),
            std::string::npos);
}

}  // namespace
}  // namespace biped9::report
