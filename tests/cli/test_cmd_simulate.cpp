// `biped9 simulate`: the 9-DOF CSV header (t, phase, q, q̇, τ, toe wrenches, then diagnostics),
// byte-identical runs, the flight options, and bad input refused with exit status 2, one line,
// and no file.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_support.hpp"
#include "io/csv.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace biped9 {
namespace {

using test::run_command;
using test::slurp;

using test::kExe;

TEST(CmdSimulate, WritesTheIssueHeaderAndIsDeterministic) {
  test::TempDir dir;
  const auto a = (dir.path() / "a.csv").string(), b = (dir.path() / "b.csv").string();
  ASSERT_EQ(run_command(kExe + " simulate --scenario step --csv " + a).status, 0);
  ASSERT_EQ(run_command(kExe + " simulate --scenario step --csv " + b).status, 0);
  const std::string text = slurp(a);
  EXPECT_EQ(text, slurp(b));
  EXPECT_EQ(text.rfind("t,phase,x,y,psi,q1,q2,q3,q4,q5,q6,xd,yd,psid,qd1,qd2,qd3,qd4,qd5,qd6,"
                       "tau1,tau2,tau3,tau4,tau5,tau6,fx1,fy1,n1,fx2,fy2,n2,",
                       0),
            0u);
  const io::CsvTable t = io::CsvTable::parse(text, "step");
  EXPECT_EQ(t.rows(), 701u);  // 0 … 0.699 s every 1 ms, and the touchdown at 0.7 s
  EXPECT_EQ(t.numbers("t")[1], 0.001);
  EXPECT_EQ(t.text("phase")[0], "single1");
}

TEST(CmdSimulate, TorsoColumnsAndStdout) {
  const auto r = run_command(kExe + " simulate --scenario torso --output-dt 0.5");
  ASSERT_EQ(r.status, 0) << r.err;
  const io::CsvTable t = io::CsvTable::parse(r.out, "torso");
  EXPECT_EQ(t.columns(),
            (std::vector<std::string>{"t", "x_k", "y_k", "psi_k", "x_l", "y_l", "psi_l", "e_p"}));
  EXPECT_EQ(t.rows(), 11u);
  EXPECT_EQ(t.numbers("x_k")[0], 20.0);
}

TEST(CmdSimulate, FlightTakesInitialStateAndDuration) {
  const auto r = run_command(kExe +
                             " simulate --scenario flight --duration 0.1 --output-dt 0.05 "
                             "--q0 -1,3,0,0,0,0,0,0,0 --qd0 0,0,0,0,0,0,0,0,0");
  ASSERT_EQ(r.status, 0) << r.err;
  const io::CsvTable t = io::CsvTable::parse(r.out, "flight");
  ASSERT_EQ(t.rows(), 3u);
  // At rest, straight legs: the hip falls ½ g t².
  EXPECT_NEAR(t.numbers("y")[2], 3.0 - 0.5 * 9.81 * 0.01, 1e-12);
  EXPECT_NEAR(t.numbers("x")[2], -1.0, 1e-12);
}

struct Bad {
  const char* name;
  const char* args;
  const char* message;
};

class CmdSimulateBadInput : public ::testing::TestWithParam<Bad> {};

TEST_P(CmdSimulateBadInput, ExitsTwoAndWritesNothing) {
  test::TempDir dir;
  const auto out = dir.path() / "out.csv";
  const auto r = run_command(kExe + " simulate " + GetParam().args + " --csv " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, std::string("biped9: ") + GetParam().message + "\n");
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 0);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CmdSimulateBadInput,
    ::testing::Values(
        Bad{"UnknownScenario", "--scenario sprint",
            "--scenario: 'sprint' is neither a built-in scenario (torso, torso-offset, flight, "
            "step, walk, jump, run, slope, stairs) nor a readable file"},
        Bad{"NegativeDuration", "--scenario flight --duration -1",
            "--duration: must be above 0 and at most 100 s, got -1"},
        Bad{"NanDuration", "--scenario flight --duration nan", "--duration: 'nan' is not finite"},
        Bad{"ShortQ0", "--scenario flight --q0 1,2",
            "--q0: expected 9 comma-separated values, got 2"},
        Bad{"Q0NotFlight", "--scenario walk --q0 0,1,0,0,0,0,0,0,0",
            "--q0: applies to the flight scenario only"},
        Bad{"ZeroOutputDt", "--scenario step --output-dt 0",
            "--output-dt: must be from 0.0001 to 1 s, got 0"},
        Bad{"MissingScenario", "--duration 1",
            "simulate: the option '--scenario' is required but missing"},
        Bad{"PrintPhasesWithCsv", "--scenario walk --print-phases",
            "--print-phases: prints the phases, not a CSV (drop --csv)"}),
    [](const auto& info) { return std::string(info.param.name); });

// --print-phases writes the walk as a gait file that simulates to the built-in's bytes; a
// scenario that is not a gait is refused by name, nothing printed.
TEST(CmdSimulate, PrintPhasesRunsToTheSameBytes) {
  test::TempDir dir;
  const auto p = run_command(kExe + " simulate --scenario walk --print-phases");
  ASSERT_EQ(p.status, 0) << p.err;
  EXPECT_EQ(p.out.rfind("{\n  \"kind\": \"gait\",", 0), 0u) << p.out.substr(0, 80);
  const std::string f = dir.file("walk-phases.json", p.out);
  const auto a = run_command(kExe + " simulate --scenario " + f);
  const auto b = run_command(kExe + " simulate --scenario walk");
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_TRUE(a.out == b.out);
  const auto torso = run_command(kExe + " simulate --scenario torso --print-phases");
  EXPECT_EQ(torso.status, 2);
  EXPECT_EQ(torso.out, "");
  EXPECT_EQ(
      torso.err,
      "biped9: --print-phases: applies to gait scenarios only (step, walk, jump, run, gait), not "
      "torso\n");
}

TEST(CmdSimulate, UnreachableStepIsRefusedBeforeTheRun) {
  test::TempDir dir;
  const std::string f = dir.file("long.json", R"({"kind": "step", "step_length": 1.2})");
  const auto r = run_command(kExe + " simulate --scenario " + f);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("step_length = 1.2 (at most 0.5799; reachable with 0.5): the plan is "
                       "unreachable: at t = 0 s of phase single1, leg 2's ankle is"),
            std::string::npos)
      << r.err;
}

TEST(CmdSimulate, ADurationShorterThanThePlanCutsTheRun) {
  const auto r = run_command(kExe + " simulate --scenario walk --duration 1 --output-dt 0.1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(io::CsvTable::parse(r.out, "walk").numbers("t").back(), 1.0);
  // The rows of the whole 5.3 s plan up to 1 s, and no more.
  const auto all = run_command(kExe + " simulate --scenario walk --output-dt 0.1");
  ASSERT_EQ(all.status, 0) << all.err;
  EXPECT_EQ(all.out.substr(0, r.out.size()), r.out);
  EXPECT_NEAR(io::CsvTable::parse(all.out, "walk").numbers("t").back(), 5.3, 1e-9);
  // The plan's own length (the step's touchdown at 0.7 s) is not longer than the plan.
  const auto whole = run_command(kExe + " simulate --scenario step --output-dt 0.1");
  const auto same = run_command(kExe + " simulate --scenario step --output-dt 0.1 --duration 0.7");
  ASSERT_EQ(same.status, 0) << same.err;
  EXPECT_EQ(same.out, whole.out);
}

TEST(CmdSimulate, ScenarioAndRobotFilesMayStartWithAByteOrderMark) {
  test::TempDir dir;
  const std::string bom = "\xEF\xBB\xBF";
  const std::string scenario =
      dir.file("bom.json", bom + R"({"kind": "flight", "duration": 0.01, "name": "bom"})");
  const std::string robot =
      dir.file("robot.json", bom + slurp(std::string(BIPED9_ASSETS) + "/robots/table2.json"));
  const auto r = run_command(kExe + " simulate --scenario " + scenario + " --robot " + robot);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, run_command(kExe + " simulate --scenario flight --duration 0.01").out);
}

TEST(CmdSimulate, UnwritableCsvIsRefused) {
  const auto r = run_command(kExe + " simulate --scenario step --csv /nonexistent/dir/x.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.substr(r.err.rfind("biped9:")),
            "biped9: /nonexistent/dir/x.csv: cannot be written (No such file or directory)\n");
}

}  // namespace
}  // namespace biped9
