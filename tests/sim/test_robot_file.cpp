// Robot files: assets/robots/table2.json is Table II, and every kind of bad file is refused
// with a message naming the file, the field and the reason.
#include <gtest/gtest.h>

#include <string>

#include "sim/input_error.hpp"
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

struct BadCase {
  const char* name;
  std::string (*edit)(std::string);
  const char* message;  // how the error starts after "FILE: "
};

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  return p == std::string::npos ? s : s.replace(p, from.size(), to);
}

class BadRobotFile : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadRobotFile, IsRefusedNamingFileFieldAndReason) {
  test::TempDir dir;
  const std::string text = robot_to_json(model::Robot::table2()).dump();
  const std::string f = dir.file("bad.json", GetParam().edit(text));
  try {
    load_robot(f);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string expected = f + ": " + GetParam().message;
    EXPECT_EQ(std::string(e.what()).substr(0, expected.size()), expected) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadRobotFile,
    ::testing::Values(
        BadCase{"Empty", [](std::string) { return std::string(); }, "is empty"},
        BadCase{"NotAnObject", [](std::string) { return std::string("[1, 2]"); },
                "must hold one JSON object"},
        BadCase{"Truncated", [](std::string s) { return s.substr(0, s.size() / 2); },
                "malformed JSON: parse error"},
        BadCase{"MissingGravity", [](std::string s) { return replace(s, "\"gravity\":9.81,", ""); },
                "gravity: missing"},
        BadCase{"NegativeMass",
                [](std::string s) { return replace(s, "\"mass\":9.5", "\"mass\":-9.5"); },
                "leg1.thigh.mass: must be positive (got -9.5)"},
        BadCase{"ZeroLength",
                [](std::string s) { return replace(s, "\"length\":0.42", "\"length\":0"); },
                "torso.length: must be positive (got 0.0)"},
        BadCase{"Overflow",
                [](std::string s) { return replace(s, "\"inertia\":3.7541", "\"inertia\":1e999"); },
                "malformed JSON: number overflow parsing '1e999'"},
        BadCase{
            "WrongType",
            [](std::string s) { return replace(s, "\"gravity\":9.81", "\"gravity\":\"9.81\""); },
            "gravity: must be a number"},
        BadCase{"ShortCom", [](std::string s) { return replace(s, "[0.0,0.21]", "[0.21]"); },
                "torso.com: must be an array of 2 numbers"},
        BadCase{"ComFraction",
                [](std::string s) {
                  return replace(s, "\"com_fraction\":0.5", "\"com_fraction\":1.5");
                },
                "leg1.foot.com_fraction: must lie in [0, 1]"},
        BadCase{"UnknownKey", [](std::string s) { return replace(s, "{", "{\"gravty\":9.8,"); },
                "gravty: unknown key"}),
    [](const auto& info) { return std::string(info.param.name); });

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
