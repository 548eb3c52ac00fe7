// `biped9 model`: the JSON holds the library's numbers bit for bit, values may start with '-',
// and bad input exits 2 with one line on stderr and nothing on stdout.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "model/energy.hpp"
#include "model/terms.hpp"
#include "support/run_command.hpp"

namespace biped9 {
namespace {

using test::run_command;

using test::kExe;

TEST(CmdModel, PrintsTheLibraryTermsExactly) {
  const auto r = run_command(kExe +
                             " model --q -0.1,1.1,0.05,0.3,-0.6,0.2,-0.2,-0.3,0.4"
                             " --qd 0.8,-0.1,0.2,1,-2,0.5,-1,1.5,-0.3 --robot " +
                             std::string(BIPED9_ASSETS) + "/robots/table2.json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const nlohmann::json j = nlohmann::json::parse(r.out);

  model::VectorQ q, qd;
  q << -0.1, 1.1, 0.05, 0.3, -0.6, 0.2, -0.2, -0.3, 0.4;
  qd << 0.8, -0.1, 0.2, 1, -2, 0.5, -1, 1.5, -0.3;
  const model::Robot robot = model::Robot::table2();
  model::Data d;
  model::compute_terms(robot, q, qd, d);
  const model::Energetics e = model::compute_energetics(robot, d);

  for (int i = 0; i < 9; ++i) {
    EXPECT_EQ(j["q"][i].get<double>(), q(i));
    EXPECT_EQ(j["C_qd"][i].get<double>(), d.C_qd(i));
    EXPECT_EQ(j["g"][i].get<double>(), d.g(i));
    for (int k = 0; k < 9; ++k) EXPECT_EQ(j["H"][i][k].get<double>(), d.H(i, k));
  }
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(j["Jcdot_qd"][i].get<double>(), d.Jcdot_qd(i));
    for (int k = 0; k < 9; ++k) EXPECT_EQ(j["Jc"][i][k].get<double>(), d.Jc(i, k));
  }
  EXPECT_EQ(j["toes"][1][0].get<double>(), d.leg[1].toe.p.x());
  EXPECT_EQ(j["com"][1].get<double>(), e.com.y());
  EXPECT_EQ(j["kinetic_energy"].get<double>(), e.kinetic);
  EXPECT_EQ(j["potential_energy"].get<double>(), e.potential);
}

TEST(CmdModel, StandingPoseHasItsToesOnTheGround) {
  const auto r = run_command(kExe + " model --q 0,1.16,0,0,0,0,0,0,0");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["toes"][0][1].get<double>(), 0.0);
  EXPECT_NEAR(j["toes"][0][0].get<double>(), 0.3, 1e-15);
  EXPECT_EQ(j["kinetic_energy"].get<double>(), 0.0);
}

using test::BadArgs;

class CmdModelBadInput : public ::testing::TestWithParam<BadArgs> {};

TEST_P(CmdModelBadInput, ExitsTwoWithOneLineAndNoOutput) {
  const auto r = run_command(kExe + " model " + GetParam().args);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, std::string("biped9: ") + GetParam().message + "\n");
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CmdModelBadInput,
    ::testing::Values(BadArgs{"WrongCount", "--q 1,2,3",
                              "--q: expected 9 comma-separated values, got 3"},
                      BadArgs{"NotANumber", "--q 0,1,0,0,x,0,0,0,0", "--q: 'x' is not a number"},
                      BadArgs{"NaN", "--q 0,1,0,0,0,0,0,0,0 --qd 0,0,0,0,nan,0,0,0,0",
                              "--qd: 'nan' is not finite"},
                      BadArgs{"Infinite", "--q 0,1,0,0,inf,0,0,0,0", "--q: 'inf' is not finite"},
                      BadArgs{"Empty", "--q 0,1,0,,0,0,0,0,0", "--q: '' is not a number"},
                      BadArgs{"Missing", "--qd 0,0,0,0,0,0,0,0,0",
                              "model: the option '--q' is required but missing"},
                      BadArgs{"Unknown", "--q 0,1,0,0,0,0,0,0,0 --bogus 1",
                              "model: unrecognised option '--bogus'"},
                      BadArgs{"BadRobot", "--q 0,1,0,0,0,0,0,0,0 --robot /nonexistent.json",
                              "/nonexistent.json: cannot be read"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Cli, UnknownCommandExitsTwo) {
  const auto r = run_command(kExe + " frobnicate");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "biped9: unknown command 'frobnicate' (biped9 --help lists them)\n");
}

TEST(Cli, HelpListsTheCommandsAndTheExitStatuses) {
  const auto r = run_command(kExe + " --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.err, "");
  for (const char* text : {"report", "simulate", "compare", "exit status: 0 success, 1 ",
                           "2 bad input", "3 an environment or internal failure"})
    EXPECT_NE(r.out.find(text), std::string::npos) << text;
}

TEST(Cli, HelpDocumentsTheCommand) {
  const auto r = run_command(kExe + " model --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("--qd"), std::string::npos);
  EXPECT_NE(r.out.find("--robot"), std::string::npos);
}

}  // namespace
}  // namespace biped9
