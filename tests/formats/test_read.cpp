// Robots read back from MJCF and URDF (src/formats): the exported files of Table II and of robots
// with every parameter changed read back as the same robot, every number the same double (a CoM
// fraction of 17 digits: the same CoM, see expect_same_link); what
// biped9's model cannot represent (a centre of mass off a link's axis, a fourth link, a joint
// about another axis, a limited or rotated joint, gravity along z) is refused by an InputError
// naming the file and the element.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "formats/mjcf.hpp"
#include "formats/mjcf_read.hpp"
#include "formats/urdf.hpp"
#include "formats/urdf_read.hpp"
#include "io/input_error.hpp"
#include "support/temp_dir.hpp"
#include "support/varied_robot.hpp"

namespace biped9 {
namespace {

// A's fraction: B's exactly where B's is written as a robot file's author writes it (a short
// decimal), else one that puts the CoM at the same distance from the joint, to the last bit
// (all the model and the ragdoll compute with: kinematics.cpp, body_map.cpp).
void expect_same_link(const model::Link& a, const model::Link& b, bool short_fractions) {
  EXPECT_EQ(a.length, b.length);
  EXPECT_EQ(a.mass, b.mass);
  EXPECT_EQ(a.inertia, b.inertia);
  if (short_fractions) {
    EXPECT_EQ(a.com_fraction, b.com_fraction);
  }
  EXPECT_EQ(a.com_fraction * a.length, b.com_fraction * b.length);
}

void expect_same_robot(const model::Robot& a, const model::Robot& b, bool short_fractions) {
  EXPECT_EQ(a.gravity, b.gravity);
  EXPECT_EQ(a.torso.length, b.torso.length);
  EXPECT_EQ(a.torso.mass, b.torso.mass);
  EXPECT_EQ(a.torso.inertia, b.torso.inertia);
  EXPECT_EQ(a.torso.r_cv, b.torso.r_cv);
  for (int leg = 0; leg < model::kNlegs; ++leg)
    for (int k = 0; k < model::kNlinks; ++k)
      expect_same_link(a.legs[leg][k], b.legs[leg][k], short_fractions);
}

// ROBOT's CoM fractions rounded to DIGITS decimals, as a robot file's author writes them.
model::Robot with_short_fractions(model::Robot robot, int digits) {
  const double scale = std::pow(10.0, digits);
  for (auto& leg : robot.legs)
    for (model::Link& link : leg) link.com_fraction = std::round(link.com_fraction * scale) / scale;
  return robot;
}

void expect_read_back(const model::Robot& robot, bool short_fractions) {
  const test::TempDir dir;
  expect_same_robot(formats::load_mjcf(dir.file("r.xml", formats::mjcf_of(robot))), robot,
                    short_fractions);
  expect_same_robot(formats::load_urdf(dir.file("r.urdf", formats::urdf_of(robot))), robot,
                    short_fractions);
}

TEST(FormatsRead, ExportedRobotsReadBackExactly) {
  std::mt19937 rng(32);
  expect_read_back(model::Robot::table2(), true);
  for (int i = 0; i < 60; ++i) {
    const model::Robot robot = test::varied_robot(rng);
    expect_read_back(with_short_fractions(robot, 1 + i % 6), true);
    expect_read_back(robot, false);
  }
}

// The message of loading TEXT, changed by replacing FROM with TO, as FILE.
std::string refusal(const std::string& text, const std::string& from, const std::string& to,
                    const std::string& name) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  std::string changed = text;
  changed.replace(at, from.size(), to);
  const test::TempDir dir;
  const std::string file = dir.file(name, changed);
  try {
    name.ends_with(".urdf") ? formats::load_urdf(file) : formats::load_mjcf(file);
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(file + ": ", 0), 0u) << message;
    return message.substr(file.size() + 2);
  }
  ADD_FAILURE() << "not refused: " << from << " -> " << to;
  return "";
}

struct Refusal {
  const char* name;
  const char* from;  // in the exported file
  const char* to;
  const char* message;  // a part of the message, after "FILE: "
};

class MjcfRefusal : public ::testing::TestWithParam<Refusal> {};
class UrdfRefusal : public ::testing::TestWithParam<Refusal> {};

TEST_P(MjcfRefusal, NamesTheFileAndElement) {
  const std::string m =
      refusal(formats::mjcf_of(model::Robot::table2()), GetParam().from, GetParam().to, "r.xml");
  EXPECT_NE(m.find(GetParam().message), std::string::npos) << m;
}

TEST_P(UrdfRefusal, NamesTheFileAndElement) {
  const std::string m =
      refusal(formats::urdf_of(model::Robot::table2()), GetParam().from, GetParam().to, "r.urdf");
  EXPECT_NE(m.find(GetParam().message), std::string::npos) << m;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MjcfRefusal,
    ::testing::Values(
        Refusal{"ComOffAxis", R"(<inertial pos="0 -0.29 0" mass="9.5")",
                R"(<inertial pos="0.01 -0.29 0" mass="9.5")",
                "body 'thigh1': the centre of mass (0.01, -0.29) is off the link's axis"},
        Refusal{"FourthLink", R"(<site name="toe1" pos="0.3 0 0"/>)",
                R"(<site name="toe1" pos="0.3 0 0"/><body name="toe_link"><joint name="q7"/>)"
                R"(<inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/></body>)",
                "body 'toe_link': a fourth link or a branch"},
        Refusal{"JointAboutX", R"(<joint name="q2" type="hinge" axis="0 0 1"/>)",
                R"(<joint name="q2" type="hinge" axis="1 0 0"/>)",
                "<joint 'q2'>: axis must be 0 0 1 (the model's), got 1 0 0"},
        Refusal{"KneeOffTheThigh", R"(<body name="shank1" pos="0 -0.58 0">)",
                R"(<body name="shank1" pos="0.02 -0.58 0">)",
                "body 'thigh1': the joint of 'shank1' at (0.02, -0.58) is not on the link's axis"},
        Refusal{"LimitedJoint", R"(<joint name="q5" type="hinge" axis="0 0 1"/>)",
                R"(<joint name="q5" type="hinge" axis="0 0 1" range="-1 1"/>)",
                "<joint 'q5'>: range: biped9's joints have no limits"},
        Refusal{"RotatedBody", R"(<body name="foot2" pos="0 -0.58 0">)",
                R"(<body name="foot2" pos="0 -0.58 0" euler="0 0 1.57">)",
                "<body 'foot2'>: euler: biped9's body frames are not rotated"},
        Refusal{"GravityAlongZ", R"(<option gravity="0 -9.81 0"/>)",
                R"(<option gravity="0 0 -9.81"/>)", "<option gravity>: must point along -y"},
        Refusal{"TorsoAway", R"(<body name="torso" pos="0 0 0">)",
                R"(<body name="torso" pos="0 1 0">)",
                "body 'torso': must be at the world's origin (the planar root's slides are x_v, "
                "y_v), got (0, 1)"},
        Refusal{"NoToe", R"(<site name="toe2" pos="0.3 0 0"/>)", "", "no toe named toe2"},
        Refusal{"OutOfThePlane", R"(<body name="thigh2" pos="0 0 0">)",
                R"(<body name="thigh2" pos="0 0 0.1">)",
                "<body 'thigh2'>: pos: must lie in the plane z = 0, got z = 0.1"},
        Refusal{"NotXml", "<mujoco", "<<mujoco", "line 2: not well-formed XML"}),
    [](const auto& info) { return std::string(info.param.name); });

INSTANTIATE_TEST_SUITE_P(
    Cases, UrdfRefusal,
    ::testing::Values(
        Refusal{"ComOffAxis", R"(<origin xyz="0.15 0 0" rpy="0 0 0"/>)",
                R"(<origin xyz="0.15 0.01 0" rpy="0 0 0"/>)",
                "link 'foot1': the centre of mass (0.15, 0.01) is off the link's axis"},
        Refusal{"FourthLink", R"(<link name="toe1"/>)",
                R"(<link name="toe1"/><link name="extra"><inertial><mass value="1"/>)"
                R"(<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>)"
                R"(<joint name="q7" type="continuous"><parent link="foot1"/><child link="extra"/>)"
                R"(<axis xyz="0 0 1"/></joint>)",
                "link 'extra': a fourth link or a branch"},
        Refusal{"JointAboutY", R"(<child link="shank2"/>)",
                R"(<child link="shank2"/><axis xyz="0 1 0"/>)",
                "joint 'q5': axis must be 0 0 1 (the model's)"},
        Refusal{"Revolute", R"(<joint name="q1" type="continuous">)",
                R"(<joint name="q1" type="revolute"><limit lower="-1" upper="1" effort="1" )"
                R"(velocity="1"/>)",
                "joint 'q1': must be continuous, got revolute (biped9's joints have no limits)"},
        Refusal{"RotatedJoint", R"(<origin xyz="0 -0.58 0" rpy="0 0 0"/>)",
                R"(<origin xyz="0 -0.58 0" rpy="0 0 0.3"/>)",
                "joint 'q2': origin rpy must be 0 0 0"},
        Refusal{"MassiveSlider", R"(<link name="x_slider"/>)",
                R"(<link name="x_slider"><inertial><mass value="1"/><inertia ixx="1" ixy="0" )"
                R"(ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>)",
                "link 'x_slider': a link of the planar root must be massless"},
        // A link its own child, or its own ancestor, and a link with two parents (found by
        // fuzz_urdf: urdfdom's shared pointers then hold each other and leak, on its error
        // paths too), refused before urdfdom links them.
        Refusal{"SelfLoop", R"(<parent link="x_slider"/>)", R"(<parent link="y_slider"/>)",
                "joint 'y': makes link 'y_slider' its own ancestor"},
        Refusal{"Cycle", R"(<parent link="y_slider"/>)", R"(<parent link="shank1"/>)",
                "joint 'q2': makes link 'shank1' its own ancestor"},
        Refusal{"TwoParents", R"(<child link="shank2"/>)", R"(<child link="shank1"/>)",
                "link 'shank1': is the child of more than one joint"},
        Refusal{"NotAUrdf", "<robot name=\"biped9\">", "<robt name=\"biped9\">",
                "not well-formed XML"},
        // Bytes XML does not allow (found by fuzz_urdf: urdfdom's TinyXML read past the end).
        Refusal{"NotUtf8", "<robot name=\"biped9\">", "<robot name=\"biped9\x8a\x9f\">",
                "not UTF-8 text"},
        Refusal{"ControlCharacter", "<robot name=\"biped9\">", "<robot name=\"biped9\x14\">",
                "line 3: a control character, which XML does not allow"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(FormatsRead, AMissingFileIsNamed) {
  const test::TempDir dir;
  const std::string file = (dir.path() / "none.urdf").string();
  try {
    formats::load_urdf(file);
    ADD_FAILURE() << "not refused";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), file + ": cannot be read");
  }
}

}  // namespace
}  // namespace biped9
