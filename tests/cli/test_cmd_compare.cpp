// `biped9 compare`: the metrics in the JSON are the ones recomputed from the CSV, bit for bit;
// flight, standing, step and walk pass (exit 0), a run that misses a threshold exits 1 and says
// why (in the JSON and on stderr), the same run writes the same bytes, and bad input (a robot the
// float32 ragdoll cannot carry, a standing q0 off the ground) exits 2 and writes nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "io/csv.hpp"
#include "support/number_after.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace biped9 {
namespace {

using test::run_command;

using test::kExe;
namespace fs = std::filesystem;

struct Recomputed {
  double com = 0, angle = 0, force_rms = 0, moment_rms = 0, drift = 0;
  long support = 0, excluded = 0;
};

// The metrics of compare.hpp from the CSV's columns alone.
Recomputed recompute(const io::CsvTable& csv) {
  Recomputed r;
  const auto col = [&](const std::string& c) { return csv.numbers(c); };
  const auto cx = col("com_x"), cy = col("com_y"), bx = col("com_x_b2d"), by = col("com_y_b2d");
  const auto drift = col("drift_b2d"), before_switch = col("wrench_before_switch");
  const auto phase = csv.text("phase");
  std::vector<std::vector<double>> a, b;
  for (const char* c : {"psi", "q1", "q2", "q3", "q4", "q5", "q6"}) {
    a.push_back(col(c));
    b.push_back(col(std::string(c) + "_b2d"));
  }
  // Per foot j: fx, fy, n of the model, then of the ragdoll.
  std::vector<std::vector<double>> w[2];
  for (int j = 0; j < 2; ++j)
    for (const char* suffix : {"", "_b2d"})
      for (const char* c : {"fx", "fy", "n"})
        w[j].push_back(col(c + std::to_string(j + 1) + suffix));
  double force_sq = 0, moment_sq = 0;
  for (std::size_t i = 0; i < csv.rows(); ++i) {
    r.com = std::max(r.com, std::hypot(cx[i] - bx[i], cy[i] - by[i]));
    for (std::size_t k = 0; k < a.size(); ++k)
      r.angle = std::max(r.angle, std::abs(a[k][i] - b[k][i]));
    r.drift = std::max(r.drift, drift[i]);
    if (i == 0 || (phase[i] != "single1" && phase[i] != "single2")) continue;
    if (before_switch[i] == 1) {
      ++r.excluded;
      continue;
    }
    const auto& f = w[phase[i] == "single1" ? 0 : 1];
    const double dfx = f[0][i] - f[3][i], dfy = f[1][i] - f[4][i], dn = f[2][i] - f[5][i];
    force_sq += dfx * dfx + dfy * dfy;
    moment_sq += dn * dn;
    ++r.support;
  }
  if (r.support > 0) {
    r.force_rms = std::sqrt(force_sq / double(r.support));
    r.moment_rms = std::sqrt(moment_sq / double(r.support));
  }
  return r;
}

// A metric's value; one that covers no sample has none (null), recomputed as 0.
double value_of(const nlohmann::json& metric) {
  if (metric["samples"].get<long>() > 0) return metric["value"].get<double>();
  EXPECT_TRUE(metric["value"].is_null()) << metric;
  EXPECT_EQ(metric["verdict"], "not applicable") << metric;
  return 0.0;
}

void expect_json_matches_csv(const nlohmann::json& j, const io::CsvTable& csv) {
  const Recomputed r = recompute(csv);
  const auto& m = j["metrics"];
  EXPECT_EQ(value_of(m["com_position_max"]), r.com);
  EXPECT_EQ(value_of(m["angle_max"]), r.angle);
  EXPECT_EQ(value_of(m["joint_drift_max"]), r.drift);
  EXPECT_EQ(value_of(m["wrench_force_rms"]), r.force_rms);
  EXPECT_EQ(value_of(m["wrench_moment_rms"]), r.moment_rms);
  EXPECT_EQ(m["wrench_force_rms"]["samples"].get<long>(), r.support);
  EXPECT_EQ(m["wrench_force_rms"].value("excluded", 0L), r.excluded);
  EXPECT_EQ(j["samples"].get<std::size_t>(), csv.rows());
  bool pass = true;
  for (const auto& [name, metric] : m.items()) {
    const bool ok = metric["samples"].get<long>() == 0 ||
                    metric["value"].get<double>() <= metric["threshold"].get<double>();
    EXPECT_EQ(metric["verdict"] == "fail", !ok) << name;
    pass = pass && ok;
  }
  EXPECT_EQ(j["pass"].get<bool>(), pass);
}

TEST(CmdCompare, FlightJsonMetricsAreTheCsvs) {
  test::TempDir dir;
  const auto csv = (dir.path() / "f.csv").string(), json = (dir.path() / "f.json").string();
  const auto r = run_command(kExe + " compare --scenario flight --csv " + csv + " --json " + json);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  const nlohmann::json j = nlohmann::json::parse(test::slurp(json));
  const io::CsvTable table = io::CsvTable::read(csv);
  EXPECT_EQ(table.rows(), 1001u);
  EXPECT_EQ(table.columns().front(), "t");
  EXPECT_EQ(table.columns()[10], "x_b2d");
  EXPECT_EQ(j["scenario"], "flight");
  EXPECT_EQ(j["ragdoll"]["substeps"], 20);
  EXPECT_EQ(j["ragdoll"]["time_step"].get<double>(), 1e-3 / 20);
  EXPECT_EQ(j["metrics"]["wrench_force_rms"]["verdict"], "not applicable");
  EXPECT_TRUE(j["pass"].get<bool>());
  expect_json_matches_csv(j, table);
}

TEST(CmdCompare, StandingJsonMetricsAreTheCsvs) {
  test::TempDir dir;
  const auto csv = (dir.path() / "s.csv").string();
  const auto r = run_command(kExe + " compare --scenario standing --duration 0.3 --csv " + csv);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const io::CsvTable table = io::CsvTable::read(csv);
  EXPECT_EQ(j["metrics"]["wrench_force_rms"]["samples"], 300);
  EXPECT_EQ(table.text("phase").back(), "single1");
  expect_json_matches_csv(j, table);
}

// `biped9 compare ARGS --csv --json` (exit 0): its JSON and CSV.
struct Outputs {
  nlohmann::json json;
  io::CsvTable table;
};
Outputs compare_outputs(const std::string& args) {
  test::TempDir dir;
  const auto csv = (dir.path() / "c.csv").string(), json = (dir.path() / "c.json").string();
  const auto r = run_command(kExe + " compare " + args + " --csv " + csv + " --json " + json);
  EXPECT_EQ(r.status, 0) << r.err;
  return {nlohmann::json::parse(test::slurp(json)), io::CsvTable::read(csv)};
}

// The closed-loop step: single support throughout, one weld (at t = 0), the simulator's settings.
TEST(CmdCompare, StepJsonMetricsAreTheCsvs) {
  const auto [j, table] = compare_outputs("--scenario step");
  EXPECT_EQ(j["scenario"], "step");
  EXPECT_NE(j["model"]["integrator"].get<std::string>().find("sim::Simulator"), std::string::npos);
  EXPECT_EQ(j["welds"].size(), 1u);
  EXPECT_EQ(j["metrics"]["wrench_force_rms"]["samples"].get<std::size_t>(), table.rows() - 1);
  for (const auto& [name, metric] : j["metrics"].items()) EXPECT_EQ(metric["verdict"], "pass");
  expect_json_matches_csv(j, table);
}

// The walk: its touchdowns and releases switch the welds; rows right after a switch (the model's
// sample already past it) are left out of the wrench metrics, the same ones in JSON and CSV.
TEST(CmdCompare, WalkJsonMetricsAreTheCsvs) {
  const auto [j, table] = compare_outputs("--scenario walk");
  std::size_t touchdowns = 0;
  for (const auto& s : j["switches"]) touchdowns += s["impact"].get<bool>() ? 1 : 0;
  EXPECT_EQ(touchdowns, 6u);
  EXPECT_EQ(j["welds"].size(), 7u);
  EXPECT_TRUE(j["pass"].get<bool>());
  expect_json_matches_csv(j, table);
}

// Exit 1, the cause in the JSON and one line per failed metric on stderr, as biped9 report
// prints them.
TEST(CmdCompare, MissedThresholdExitsOneAndSaysWhy) {
  const auto r = run_command(kExe + " compare --scenario flight --substeps 1");
  EXPECT_EQ(r.status, 1) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["pass"].get<bool>());
  std::string expected;
  for (const auto& [name, m] : j["metrics"].items())
    if (m["verdict"] == "fail") {
      char line[200];
      std::snprintf(line, sizeof line, "FAILED compare flight: %s: %.4g %s > %.4g %s\n",
                    name.c_str(), m["value"].get<double>(), m["unit"].get<std::string>().c_str(),
                    m["threshold"].get<double>(), m["unit"].get<std::string>().c_str());
      expected += line;
    }
  EXPECT_EQ(expected.rfind("FAILED compare flight: com_position_max: ", 0), 0u) << expected;
  EXPECT_GT(j["metrics"]["com_position_max"]["value"].get<double>(), 1e-3);
  EXPECT_EQ(j["metrics"]["com_position_max"]["threshold"].get<double>(), 1e-3);
  EXPECT_EQ(r.err, expected);
  EXPECT_EQ(j["metrics"]["com_position_max"]["verdict"], "fail");
  EXPECT_NE(j["metrics"]["com_position_max"]["note"].get<std::string>().find("symplectic Euler"),
            std::string::npos);
  EXPECT_EQ(j["ragdoll"]["gravity_offset"].get<double>(), 0.5 * 9.81 * 1.0 * 1e-3);
}

TEST(CmdCompare, SameRunSameBytes) {
  test::TempDir dir;
  const auto a = (dir.path() / "a.csv").string(), b = (dir.path() / "b.csv").string();
  const std::string args =
      " compare --scenario flight --duration 0.2 --q0 0.1,1.2,0,0.2,-0.3,0,"
      "0.1,-0.2,0.1 --qd0 0,1,0,1,0,0,0,-1,0 --csv ";
  ASSERT_EQ(run_command(kExe + args + a).status, 0);
  ASSERT_EQ(run_command(kExe + args + b).status, 0);
  EXPECT_EQ(test::slurp(a), test::slurp(b));
  EXPECT_EQ(io::CsvTable::read(a).numbers("x").front(), 0.1);
}

TEST(CmdCompare, StepTwiceSameBytes) {
  test::TempDir dir;
  const auto a = (dir.path() / "a").string(), b = (dir.path() / "b").string();
  for (const auto& out : {a, b})
    ASSERT_EQ(run_command(kExe + " compare --scenario step --duration 0.3 --csv " + out +
                          ".csv --json " + out + ".json")
                  .status,
              0);
  EXPECT_EQ(test::slurp(a + ".csv"), test::slurp(b + ".csv"));
  EXPECT_EQ(test::slurp(a + ".json"), test::slurp(b + ".json"));
}

// No threshold names an issue: each basis says what it requires.
TEST(CmdCompare, ThresholdBasesSayWhatTheyRequire) {
  const auto r = run_command(kExe + " compare --scenario flight --duration 0.01");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(r.out.find("issue"), std::string::npos);
  EXPECT_EQ(j["metrics"]["com_position_max"]["basis"].get<std::string>().rfind(
                "1 mm: the CoM agreement required of the 1 s flight", 0),
            0u);
  EXPECT_EQ(
      j["metrics"]["wrench_force_rms"]["basis"].get<std::string>().rfind("5 % of the weight: ", 0),
      0u);
}

// Bad input (more in tests/cli/test_bad_input.cpp): exit 2, one line naming the option or the
// file and field, nothing on stdout, nothing written.
void expect_refused(const std::string& args, const std::string& line_start) {
  test::TempDir dir;
  const auto json = (dir.path() / "out.json").string();
  const auto r = run_command(kExe + " compare " + args + " --json " + json);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind("biped9: " + line_start, 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(json));
  EXPECT_FALSE(std::filesystem::exists(json + ".part"));
}

// A robot the float32 ragdoll cannot carry is refused before any Box2D call (a 1e-9 kg m^2 foot
// used to abort in b2Body::SetMassData); a heavy one that it can carry runs to a verdict.
TEST(CmdCompare, RefusesARobotTheFloat32RagdollCannotRepresent) {
  test::TempDir dir;
  std::string text = test::slurp(std::string(BIPED9_ASSETS) + "/robots/table2.json");
  const auto write = [&](const std::string& name, const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    const auto path = (dir.path() / name).string();
    std::ofstream(path) << t;
    return path;
  };
  const std::string foot = write("foot.json", "\"inertia\": 0.01186", "\"inertia\": 1e-9");
  for (const char* scenario : {"flight", "standing", "walk"})
    expect_refused(std::string("--scenario ") + scenario + " --robot " + foot,
                   foot +
                       ": leg1.foot.inertia: 1e-09 kg m^2 is below what the float32 ragdoll "
                       "can represent (Box2D holds the inertia about the link's origin");
  expect_refused(
      "--scenario flight --robot " + write("light.json", "\"mass\": 53", "\"mass\": 1e-40"),
      (dir.path() / "light.json").string() + ": torso.mass: 1e-40 kg is below");
  expect_refused("--scenario flight --robot " +
                     write("dense.json", "\"inertia\": 3.7541", "\"inertia\": 1e30"),
                 (dir.path() / "dense.json").string() + ": torso.inertia: 1e+30 kg m^2 is above");
  // A 1e6 kg thigh (its inertia scaled with it) under the 53 kg torso.
  const std::string heavy = write("heavy.json", "\"mass\": 9.5, \"inertia\": 0.29196",
                                  "\"mass\": 1e6, \"inertia\": 30733");
  const auto r = run_command(kExe + " compare --scenario flight --duration 0.05 --robot " + heavy);
  EXPECT_TRUE(r.status == 0 || r.status == 1) << r.status << r.err;
  EXPECT_TRUE(nlohmann::json::parse(r.out).contains("pass"));
}

// Standing is single support on leg 1: a q0 whose toe is off the ground, or whose foot is not
// flat, is refused.
TEST(CmdCompare, StandingRefusesAStanceFootOffTheGround) {
  expect_refused("--scenario standing --q0 0,5,0,0,0,0,0,0,0",
                 "--q0: the stance foot (leg 1) must be on the ground for standing: its toe is "
                 "3.84 m above the ground (toe y = 3.84 m");
  expect_refused("--scenario standing --q0 0,1.16,0,0,0,0.01,0,0,0",
                 "--q0: the stance foot (leg 1) must be on the ground for standing: its toe is "
                 "0.003 m above the ground");
  // The ankle bent by 0.01 rad and the hip lowered by 0.3 sin(0.01) m: the toe on the ground, the
  // foot tilted.
  expect_refused("--scenario standing --q0 0,1.157000049999583,0,0,0,0.01,0,0,0",
                 "--q0: the stance foot (leg 1) must be flat on the ground for standing: it is "
                 "tilted by 0.01 rad (tolerance 1e-09 rad)");
  expect_refused("--scenario standing --q0 0,1.16000001,0,0,0,0,0,0,0",
                 "--q0: the stance foot (leg 1) must be on the ground for standing: its toe is "
                 "1e-08 m above the ground");
  const auto r = run_command(kExe +
                             " compare --scenario standing --duration 0.01 --q0 "
                             "0,1.16,0,0,0,0,0,0,0");
  EXPECT_EQ(r.status, 0) << r.err;
}

// A gait whose run stops before its first 1 ms sample: exit 1 (a failed run, not bad input),
// the JSON saying why, and one FAILED line.
TEST(CmdCompare, ARunStoppedBeforeItsFirstSampleFailsByName) {
  test::TempDir dir;
  const std::string f = dir.file("stalled.json", R"({"kind": "step", "step_time": 0.05})");
  const std::string json = dir.file("c.json", "");
  const auto r = run_command(kExe + " compare --scenario " + f + " --json " + json);
  EXPECT_EQ(r.status, 1) << r.err;
  const nlohmann::json j = nlohmann::json::parse(test::slurp(json));
  EXPECT_EQ(j["pass"], false);
  const std::string failure = j["model"]["failure"];
  EXPECT_EQ(failure.rfind("the controller saturated (|tau| > ", 0), 0u) << failure;
  EXPECT_EQ(test::number_after(failure, "|tau| > "), 5000.0) << failure;  // N·m, the default
  EXPECT_LT(test::number_after(failure, " at t = "), 1e-3) << failure;    // s: at once
  EXPECT_EQ(r.err,
            "FAILED compare stalled: model: the simulation stopped early: " + failure + "\n");
}

// Two outputs that name one file, however spelt (relative, ./, d/.., a link, absolute), and an
// output that names an input: refused (exit 2) naming both options, before anything is written.
TEST(CmdCompare, OutputsNamingOneFileOrAnInputAreRefusedBeforeAnyIsWritten) {
  test::TempDir dir;
  const fs::path d = dir.path();
  fs::create_directory(d / "sub");
  fs::create_symlink(d / "F", d / "link");  // dangling: writing through it creates F
  const std::string robot =
      dir.file("robot.json", test::slurp(BIPED9_ASSETS "/robots/table2.json"));
  const std::string scenario = dir.file("fly.json", R"({"kind": "flight", "duration": 0.01})");
  const std::string in = "cd " + d.string() + " && " + kExe + " compare --duration 0.01 ";
  const auto before = [&] {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(d)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  };
  const std::vector<std::string> listing = before();
  for (const std::string& csv :
       std::vector<std::string>{"F", "./F", "sub/../F", "link", (d / "F").string()}) {
    const auto r = run_command(in + "--scenario flight --json F --csv " + csv);
    EXPECT_EQ(r.status, 2) << csv << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("biped9: --csv and --json: both name " + (d / "F").string(), 0), 0u)
        << csv << "\n"
        << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(before(), listing) << csv;
  }
  const auto stdout_too = run_command(in + "--scenario flight --csv /dev/stdout");
  EXPECT_EQ(stdout_too.status, 2) << stdout_too.err;
  EXPECT_EQ(
      stdout_too.err.rfind("biped9: --csv and standard output (without --json): both name", 0), 0u)
      << stdout_too.err;
  const std::string robot_text = test::slurp(robot), scenario_text = test::slurp(scenario);
  for (const auto& [args, line] : std::vector<std::pair<std::string, std::string>>{
           {"--scenario flight --robot robot.json --csv ./robot.json",
            "biped9: --csv: names ./robot.json, which --robot reads"},
           {"--scenario fly.json --json sub/../fly.json",
            "biped9: --json: names sub/../fly.json, which --scenario reads"}}) {
    const auto r = run_command(in + args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind(line, 0), 0u) << r.err;
  }
  EXPECT_EQ(test::slurp(robot), robot_text);
  EXPECT_EQ(test::slurp(scenario), scenario_text);
  EXPECT_EQ(before(), listing);
}

// A 100 s flight falls 49 km: the CoM gap is Box2D's symplectic Euler offset 1/2 g T h, to within
// the CoM threshold (the ragdoll's frame falls with it, so float32 adds no more), the joints hold,
// and the angles, which the free chain's chaotic divergence carries apart, fail with a note whose
// figures are the CSV's: the gap at 1 s, the first row past the threshold, the e-folding time.
TEST(CmdCompare, LongFlightGapIsTheIntegratorsAndTheAnglesDivergenceSaysSo) {
  test::TempDir dir;
  const auto csv = (dir.path() / "f.csv").string(), json = (dir.path() / "f.json").string();
  const auto r = run_command(kExe + " compare --scenario flight --duration 100 --csv " + csv +
                             " --json " + json);
  ASSERT_EQ(r.status, 1) << r.err;
  const nlohmann::json j = nlohmann::json::parse(test::slurp(json));
  const io::CsvTable table = io::CsvTable::read(csv);
  expect_json_matches_csv(j, table);
  const auto& m = j["metrics"];
  const double offset = j["ragdoll"]["gravity_offset"].get<double>();
  EXPECT_EQ(offset, 0.5 * 9.81 * 100.0 * 5e-5);
  EXPECT_NEAR(m["com_position_max"]["value"].get<double>(), offset,
              m["com_position_max"]["threshold"].get<double>());
  EXPECT_LT(table.numbers("y").back(), -4.8e4);  // m: the fall
  EXPECT_EQ(m["joint_drift_max"]["verdict"], "pass");
  const std::string note = m["angle_max"]["note"];
  ASSERT_EQ(note.rfind("chaotic divergence: ", 0), 0u) << note;
  double at_1s = 0, crossed = 0;
  const std::vector<double> t = table.numbers("t");
  std::vector<std::vector<double>> a, b;
  for (const char* c : {"psi", "q1", "q2", "q3", "q4", "q5", "q6"}) {
    a.push_back(table.numbers(c));
    b.push_back(table.numbers(std::string(c) + "_b2d"));
  }
  for (std::size_t i = 0; i < t.size() && crossed == 0; ++i) {
    double gap = 0;
    for (std::size_t k = 0; k < a.size(); ++k) gap = std::max(gap, std::abs(a[k][i] - b[k][i]));
    if (t[i] <= 1.0) at_1s = gap;
    if (t[i] > 1.0 && gap > 0.01) crossed = t[i];
  }
  EXPECT_NEAR(test::number_after(note, "grew from "), at_1s, 5e-3 * at_1s) << note;
  EXPECT_NEAR(test::number_after(note.substr(note.find("past")), "at t = "), crossed, 1e-3) << note;
  EXPECT_NEAR(test::number_after(note, "a factor e every "),
              (crossed - 1.0) / std::log(0.01 / at_1s), 2e-3)
      << note;
}

// --engine: anything but box2d and mujoco, Box2D's options with mujoco, and standing (a contact
// schedule, not a run of the simulator) with mujoco are refused naming the option.
TEST(CmdCompare, EngineRefusals) {
  expect_refused("--scenario walk --engine foo", "--engine: must be box2d or mujoco, got 'foo'");
  expect_refused("--scenario walk --engine mujoco --substeps 3",
                 "--substeps: applies to --engine box2d only");
  expect_refused("--scenario standing --engine mujoco", "--engine: mujoco checks a run of the");
}

// --engine mujoco: the JSON's residual checks are the CSV's residual columns' largest |value|,
// bit for bit, every check passes for the jump (exit 0), and its one flight is checked.
TEST(CmdCompare, MujocoJsonResidualsAreTheCsvs) {
  test::TempDir dir;
  const std::string csv = (dir.path() / "r.csv").string(), json = (dir.path() / "r.json").string();
  const auto r = run_command(kExe + " compare --scenario jump --engine mujoco --csv " + csv +
                             " --json " + json);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(test::slurp(json));
  const io::CsvTable table = io::CsvTable::read(csv);
  double force = 0, moment = 0;
  for (const char* c : {"x", "y"})
    for (const double v : table.numbers(std::string(c) + "_residual"))
      force = std::max(force, std::abs(v));
  for (const char* c : {"psi", "q1", "q2", "q3", "q4", "q5", "q6"})
    for (const double v : table.numbers(std::string(c) + "_residual"))
      moment = std::max(moment, std::abs(v));
  EXPECT_EQ(j["metrics"]["residual_force_max"]["value"].get<double>(), force);
  EXPECT_EQ(j["metrics"]["residual_moment_max"]["value"].get<double>(), moment);
  EXPECT_EQ(j["samples"].get<std::size_t>(), table.rows());
  for (const char* k :
       {"residual_force_max", "residual_moment_max", "flight_com_gap_max", "flight_angle_gap_max"})
    EXPECT_EQ(j["metrics"][k]["verdict"], "pass") << k;
  EXPECT_EQ(j["flights"].size(), 1u);
  EXPECT_EQ(j["pass"], true);
}

// A walk has no flight: its flight checks are not applicable (null value), and it passes.
TEST(CmdCompare, MujocoWalkHasNoFlightCheck) {
  const auto r = run_command(kExe + " compare --scenario walk --engine mujoco");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["metrics"]["flight_com_gap_max"]["verdict"], "not applicable");
  EXPECT_TRUE(j["metrics"]["flight_com_gap_max"]["value"].is_null());
  EXPECT_EQ(j["flights"].size(), 0u);
}

}  // namespace
}  // namespace biped9
