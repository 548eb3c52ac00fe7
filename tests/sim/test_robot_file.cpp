// Robot files: assets/robots/table2.json is Table II, and every kind of bad file, every field
// with every kind of bad value, is refused with a message naming the file, the field and why.
#include <gtest/gtest.h>

#include <string>

#include "field_cases.hpp"
#include "io/input_error.hpp"
#include "sim/robot_file.hpp"
#include "support/temp_dir.hpp"

namespace biped9::sim {
namespace {

const std::string kTable2 = std::string(BIPED9_ASSETS) + "/robots/table2.json";

TEST(RobotFile, Table2FileIsTheBuiltInDefault) {
  const model::Robot a = load_robot(kTable2), b = model::Robot::table2();
  EXPECT_EQ(robot_to_json(a), robot_to_json(b));
  EXPECT_DOUBLE_EQ(a.total_mass(), 90.0);
  EXPECT_NEAR(a.weight(), 882.9, 1e-12);
}

TEST(RobotFile, JsonRoundTrip) {
  test::TempDir dir;
  const std::string f = dir.file("r.json", robot_to_json(model::Robot::table2()).dump());
  EXPECT_EQ(robot_to_json(load_robot(f)), robot_to_json(model::Robot::table2()));
}

// The loader's fields (robot_file.cpp): every one required, unknown keys refused.
std::vector<test::Field> robot_fields() {
  using test::Rule;
  std::vector<test::Field> f = {
      {"gravity", Rule::positive, true},       {"torso", Rule::object, true},
      {"torso.length", Rule::positive, true},  {"torso.mass", Rule::positive, true},
      {"torso.inertia", Rule::positive, true}, {"torso.com", Rule::vector, true, 0, 0, 2}};
  for (const std::string leg : {"leg1", "leg2"}) {
    f.push_back({leg, Rule::object, true});
    for (const std::string link : {"thigh", "shank", "foot"}) {
      const std::string p = leg + "." + link;
      f.push_back({p, Rule::object, true});
      for (const char* key : {"length", "mass", "inertia"})
        f.push_back({p + "." + key, Rule::positive, true});
      f.push_back({p + ".com_fraction", Rule::fraction, true});
    }
  }
  return f;
}

// The whole-file cases: empty, not an object, cut short, a key given twice, one unknown.
std::vector<test::FieldCase> robot_cases() {
  const nlohmann::json good = robot_to_json(model::Robot::table2());
  const std::string text = good.dump();
  std::vector<test::FieldCase> cases = {
      {"Empty", "", "is empty"},
      {"Blank", " \n\t", "is empty"},
      {"NotAnObject", "[1, 2]", "must hold one JSON object"},
      {"Truncated", text.substr(0, text.find("\"shank\":{\"com_fraction\":") + 24),
       "leg1.shank.com_fraction: malformed JSON: parse error"},
      {"TruncatedAtStart", "{", "malformed JSON: parse error"},
      {"DuplicateKey", "{\"gravity\": 1, " + text.substr(1), "gravity: duplicate key"},
      {"UnknownKey", "{\"gravty\": 9.8, " + text.substr(1), "gravty: unknown key"}};
  for (test::FieldCase& c : test::field_cases(good, robot_fields())) cases.push_back(c);
  return cases;
}

class BadRobotFile : public ::testing::TestWithParam<test::FieldCase> {};

TEST_P(BadRobotFile, IsRefusedNamingFileFieldAndReason) {
  test::expect_refused(GetParam(), [](const std::string& f) { load_robot(f); });
}

INSTANTIATE_TEST_SUITE_P(Cases, BadRobotFile, ::testing::ValuesIn(robot_cases()),
                         [](const auto& info) { return info.param.name; });

TEST(RobotFile, FolderIsNamed) {
  test::TempDir dir;
  try {
    load_robot(dir.path().string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir.path().string() + ": is a folder, not a file");
  }
}

TEST(RobotFile, UnreadableFileIsNamed) {
  try {
    load_robot("/nonexistent/robot.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/robot.json: cannot be read");
  }
}

}  // namespace
}  // namespace biped9::sim
