// biped9 sweep and merge: the same bytes for any --jobs and for the merge of every shard, rows
// that agree with summary.json, a failed variant that `biped9 report` reproduces from its files,
// refused variants and bad input by name, nothing written when interrupted.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <sstream>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/output_folder.hpp"
#include "support/background_command.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace biped9 {
namespace {

namespace fs = std::filesystem;
using test::appears;
using test::exit_status;
using test::run_command;
using test::slurp;
using test::start_command;

const std::string kExe = BIPED9_EXE;
const std::string kEpoch = "SOURCE_DATE_EPOCH=1700000000 ";

// 12 variants of the step: mu 0.1 (fails: leaves the friction cone) or 0.8, step length 0.2,
// 0.4 or 0.7 m (refused: unreachable), the torso's mass drawn twice per grid point within ±20 %.
constexpr const char* kSweep = R"({"name": "steps", "scenario": "step", "seed": 3, "samples": 2,
  "vary": {"scenario.mu": {"values": [0.1, 0.8]},
           "scenario.step_length": {"values": [0.2, 0.4, 0.7]},
           "robot.torso.mass": {"scale": [0.8, 1.2]}}})";

std::string sweep_in(const test::TempDir& d, const std::string& args) {
  return kEpoch + kExe + " sweep " + (d.path() / "s.json").string() + " --quiet " + args;
}

void expect_same_folders(const fs::path& a, const fs::path& b) {
  for (const char* f : {"runs.csv", "summary.json", "junit.xml", "index.html"})
    EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
  for (const auto& e : fs::recursive_directory_iterator(a / "variants")) {
    if (!e.is_regular_file()) continue;
    EXPECT_EQ(slurp(e.path()), slurp(b / fs::relative(e.path(), a))) << e.path();
  }
}

class SweepRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir;
    dir_->file("s.json", kSweep);
    status_ =
        run_command(sweep_in(*dir_, "--jobs 1 --out " + (dir_->path() / "one").string())).status;
  }
  static void TearDownTestSuite() { delete dir_; }
  static fs::path one() { return dir_->path() / "one"; }
  static test::TempDir* dir_;
  static int status_;
};
test::TempDir* SweepRun::dir_ = nullptr;
int SweepRun::status_ = -1;

TEST_F(SweepRun, GivesTheSameBytesForAnyJobs) {
  ASSERT_EQ(status_, 1);  // some variants fail
  const auto r =
      run_command(sweep_in(*dir_, "--jobs 3 --out " + (dir_->path() / "three").string()));
  ASSERT_EQ(r.status, 1) << r.err;
  expect_same_folders(one(), dir_->path() / "three");
}

TEST_F(SweepRun, MergeOfEveryShardGivesTheUnshardedBytes) {
  std::string shards;
  for (int k = 1; k <= 3; ++k) {
    const fs::path out = dir_->path() / ("shard" + std::to_string(k));
    run_command(
        sweep_in(*dir_, "--jobs 2 --shard " + std::to_string(k) + "/3 --out " + out.string()));
    const auto s = nlohmann::json::parse(slurp(out / "summary.json"));
    EXPECT_EQ(s.at("shard").at("index"), k);
    EXPECT_EQ(s.at("rows"), 4);
    shards = out.string() + " " + shards;  // given in another order
  }
  const fs::path merged = dir_->path() / "merged";
  const auto r =
      run_command(kEpoch + kExe + " merge " + shards + "--quiet --out " + merged.string());
  ASSERT_EQ(r.status, 1) << r.err;
  expect_same_folders(one(), merged);
  const auto missing = run_command(kExe + " merge " + (dir_->path() / "shard1").string() +
                                   " --out " + (dir_->path() / "m2").string());
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(missing.err, "biped9: merge: shard 2 of 3 is missing\n");
  EXPECT_FALSE(fs::exists(dir_->path() / "m2"));
}

TEST_F(SweepRun, RowsAgreeWithTheSummaryAndTheVariantsFiles) {
  const auto summary = nlohmann::json::parse(slurp(one() / "summary.json"));
  const std::string csv = slurp(one() / "runs.csv");
  std::size_t pass = 0, fail = 0, refused = 0, lines = 0;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line); ++lines) {
    if (lines == 0) {
      EXPECT_EQ(line.substr(0, 72),
                "id,robot.torso.mass,scenario.mu,scenario.step_length,verdict,check,cause");
      continue;
    }
    const bool passed = line.find(",pass,,\"\",") != std::string::npos;
    pass += passed;
    fail += line.find(",fail,friction_cone,\"friction cone") != std::string::npos;
    refused += line.find(",refused,refused,\"variants/") != std::string::npos;
    const std::string id = line.substr(0, line.find(','));
    // Only the variants that did not pass have files.
    EXPECT_EQ(fs::exists(one() / "variants" / id), !passed) << line;
    if (passed) continue;
    const auto scenario = nlohmann::json::parse(slurp(one() / "variants" / id / "scenario.json"));
    const auto robot = nlohmann::json::parse(slurp(one() / "variants" / id / "robot.json"));
    const std::string mass = nlohmann::json(robot.at("torso").at("mass")).dump();
    EXPECT_EQ(line.substr(id.size() + 1, mass.size() + 1), mass + ",") << line;
    EXPECT_EQ(scenario.at("kind"), "step");
  }
  EXPECT_EQ(lines, 13u);
  EXPECT_EQ(summary.at("verdicts").at("pass"), pass);
  EXPECT_EQ(summary.at("verdicts").at("fail"), fail);
  EXPECT_EQ(summary.at("verdicts").at("refused"), refused);
  EXPECT_EQ(pass, 4u);
  EXPECT_EQ(fail, 4u);
  EXPECT_EQ(refused, 4u);
  const std::string junit = slurp(one() / "junit.xml");
  EXPECT_NE(junit.find("<testsuite name=\"steps\" tests=\"12\" failures=\"" + std::to_string(fail) +
                       "\" errors=\"0\" skipped=\"4\">"),
            std::string::npos);
}

// index.html: a pass-rate chart per field and a map per pair of the 3 (top) fields, a histogram
// per margin (each measured in some variant), the causes' shares by check id, the 8 failed and
// refused variants listed with their reproducing command.
TEST_F(SweepRun, IndexShowsThePairsTheMarginsAndTheFailedVariants) {
  const std::string html = slurp(one() / "index.html");
  std::size_t svgs = 0, commands = 0;
  for (std::size_t at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1))
    ++svgs;
  for (std::size_t at = html.find("<code>biped9 report --scenario variants/");
       at != std::string::npos; at = html.find("<code>biped9 report --scenario variants/", at + 1))
    ++commands;
  EXPECT_EQ(svgs, 3u + 3u + 6u);
  EXPECT_EQ(commands, 8u);
  EXPECT_NE(html.find("<tr><td><code>friction_cone</code></td><td>friction cone |fx| - mu fy, "
                      "worst</td><td>4</td>"),
            std::string::npos);
  EXPECT_NE(html.find("<tr><td><code>refused</code></td><td>refused</td><td>4</td>"),
            std::string::npos);
  EXPECT_NE(html.find("4 of 12 variants passed (33.3 %), 4 failed, 4 refused"), std::string::npos);
}

TEST_F(SweepRun, AFailedVariantIsReproducedByReportFromItsFiles) {
  const std::string csv = slurp(one() / "runs.csv");
  const std::size_t at = csv.find(",fail,");
  ASSERT_NE(at, std::string::npos);
  const std::size_t start = csv.rfind('\n', at) + 1, cause = csv.find(",\"", at) + 2;
  const std::string id = csv.substr(start, csv.find(',', start) - start);
  const std::string check = csv.substr(cause, csv.find(" — ", cause) - cause);
  const fs::path v = one() / "variants" / id;
  const auto r =
      run_command(kExe + " report --quiet --scenario " + (v / "scenario.json").string() +
                  " --robot " + (v / "robot.json").string() + " --width 64 --height 64 " +
                  "--fps 1 --out " + (dir_->path() / "report").string());
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find(check), std::string::npos) << check << "\n" << r.err;
}

// LINE from its Nth comma on (the cells after a row's id and N - 1 values).
std::string cells_after(const std::string& line, int n) {
  std::size_t at = 0;
  for (int k = 0; k < n; ++k) at = line.find(',', at) + 1;
  return line.substr(at);
}

// --variant ID writes the bytes a sweep writes in variants/ID/ (every variant's with
// --variant-files all), whatever the variant's verdict; its files reproduce the row: simulate's
// verdict and, for a failed variant, the check that decided.
TEST_F(SweepRun, AnyVariantsFilesAreWrittenAloneByItsId) {
  const fs::path all = dir_->path() / "all";
  ASSERT_EQ(run_command(sweep_in(*dir_, "--variant-files all --out " + all.string())).status, 1);
  EXPECT_EQ(slurp(all / "runs.csv"), slurp(one() / "runs.csv"));
  std::istringstream rows(slurp(one() / "runs.csv"));
  std::string line;
  std::getline(rows, line);
  for (std::size_t id = 0; std::getline(rows, line); ++id) {
    const fs::path v = dir_->path() / ("v" + std::to_string(id));
    const auto w = run_command(kExe + " sweep " + (dir_->path() / "s.json").string() +
                               " --variant " + std::to_string(id) + " --out " + v.string());
    ASSERT_EQ(w.status, 0) << w.err;
    for (const char* f : {"scenario.json", "robot.json"})
      EXPECT_EQ(slurp(v / f), slurp(all / "variants" / std::to_string(id) / f)) << id << f;
    if (line.find(",refused,") != std::string::npos) continue;
    // A sweep of the files alone (gravity varied to its own value): the same verdict, check,
    // cause and margins.
    const std::string g = nlohmann::json::parse(slurp(v / "robot.json")).at("gravity").dump();
    const std::string alone = dir_->file(
        "alone.json", R"({"name": "alone", "scenario": ")" + (v / "scenario.json").string() +
                          R"(", "robot": ")" + (v / "robot.json").string() +
                          R"(", "vary": {"robot.gravity": {"values": [)" + g + "]}}}");
    const fs::path again = dir_->path() / ("again" + std::to_string(id));
    run_command(kExe + " sweep " + alone + " --quiet --out " + again.string());
    const std::string rerun = slurp(again / "runs.csv");
    EXPECT_EQ(cells_after(rerun.substr(rerun.find('\n') + 1), 2), cells_after(line, 4) + "\n")
        << id;
    const auto r =
        run_command(kExe + " simulate --scenario " + (v / "scenario.json").string() + " --robot " +
                    (v / "robot.json").string() + " --csv " + (v / "run.csv").string());
    const bool failed = line.find(",fail,friction_cone,") != std::string::npos;
    EXPECT_EQ(r.status, failed ? 1 : 0) << line << "\n" << r.err;
    if (failed) {
      EXPECT_NE(r.err.find(": friction cone |fx| - mu fy, worst: "), std::string::npos);
    }
  }
  const std::string file = (dir_->path() / "s.json").string();
  const std::pair<std::string, std::string> bad[] = {
      {"--variant 12", "--variant: 12 is not a variant of " + file + " (its ids are 0 to 11)"},
      {"--variant x", "--variant: 'x' is not a whole number from 0 to 9999999"},
      {"--variant 1 --shard 1/2", "--shard: does not apply with --variant (which runs nothing)"},
      {"--variant 1 --variant-files all",
       "--variant-files: does not apply with --variant (which runs nothing)"},
      {"--variant 1 --out " + one().string(),
       "--out: " + one().string() +
           " holds biped9's sweep, not its variant: give another folder or remove it"}};
  for (const auto& [args, message] : bad) {
    const auto r = run_command(kExe + " sweep " + file + " " + args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(r.err, "biped9: " + message + "\n");
  }
  EXPECT_TRUE(fs::is_regular_file(one() / "index.html"));
}

// With only the failed variants' files, merge checks each row that did not pass has its folder
// and no passing row has one.
TEST_F(SweepRun, MergeChecksTheFoldersOfTheRowsThatDidNotPass) {
  const fs::path a = dir_->path() / "fa", b = dir_->path() / "fb", o = dir_->path() / "fo";
  for (const auto& [k, out] : {std::pair{1, a}, std::pair{2, b}})
    ASSERT_EQ(
        run_command(sweep_in(*dir_, "--shard " + std::to_string(k) + "/2 --out " + out.string()))
            .status,
        1);
  const auto merge = [&] {
    return run_command(kExe + " merge " + a.string() + " " + b.string() + " --quiet --out " +
                       o.string());
  };
  fs::copy(b / "variants" / "10", b / "variants" / "6");  // 6 passed
  auto r = merge();
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "biped9: " + (b / "variants" / "6").string() +
                       ": not a variant of the shard with files (only the variants that did not "
                       "pass have files)\n");
  fs::remove_all(b / "variants" / "6");
  fs::remove_all(a / "variants" / "2");  // 2 failed
  r = merge();
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "biped9: " + (a / "variants" / "2" / "scenario.json").string() +
                       ": missing (variant 2's scenario.json and robot.json reproduce it)\n");
  EXPECT_FALSE(fs::exists(o));
}

TEST(Sweep, AnUnreachableVariantIsRefusedByName) {
  test::TempDir d;
  d.file(
      "s.json",
      R"({"name": "far", "scenario": "step", "vary": {"scenario.step_length": {"values": [0.4, 5]}}})");
  const auto r = run_command(sweep_in(d, "--out " + (d.path() / "o").string()));
  EXPECT_EQ(r.status, 1) << r.err;
  const std::string csv = slurp(d.path() / "o" / "runs.csv");
  EXPECT_NE(csv.find("\n0,0.4,pass,,\"\","), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n1,5,refused,refused,\"variants/1/scenario.json: step_length = 5"),
            std::string::npos)
      << csv;
  EXPECT_NE(slurp(d.path() / "o" / "junit.xml").find("<skipped message=\"variants/1/scenario.json"),
            std::string::npos);
}

// --box2d: the comparison's five metrics as columns, measured (the step's comparison passes its
// thresholds: CoM within 1 mm, angles within 0.01 rad).
TEST(Sweep, Box2dAddsTheComparisonsMetrics) {
  test::TempDir d;
  d.file("s.json",
         R"({"name": "b2", "scenario": "step", "vary": {"scenario.mu": {"values": [0.8]}}})");
  const auto r = run_command(sweep_in(d, "--box2d --out " + (d.path() / "o").string()));
  EXPECT_EQ(r.status, 0) << r.err;
  std::istringstream csv(slurp(d.path() / "o" / "runs.csv"));
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  EXPECT_EQ(header.substr(header.find(",box2d_")),
            ",box2d_com_position_max_m,box2d_angle_max_rad,box2d_wrench_force_rms_N,"
            "box2d_wrench_moment_rms_Nm,box2d_joint_drift_max_m");
  std::vector<double> cells;
  std::istringstream cols(row.substr(row.find("\"\",") + 3));
  for (std::string cell; std::getline(cols, cell, ',');) cells.push_back(std::stod(cell));
  ASSERT_EQ(cells.size(), 6u + 5u);
  EXPECT_GT(cells[6], 0.0);
  EXPECT_LT(cells[6], 1e-3);
  EXPECT_LT(cells[7], 0.01);
}

TEST(Sweep, BadInputIsOneLineAndWritesNothing) {
  test::TempDir d;
  d.file("s.json",
         R"({"name": "b", "scenario": "step", "vary": {"scenario.mu": {"linspace": [0, 1, 0]}}})");
  d.file("ok.json",
         R"({"name": "b", "scenario": "step", "vary": {"scenario.mu": {"values": [0.5]}}})");
  const std::string out = " --out " + (d.path() / "o").string();
  const std::pair<std::string, std::string> cases[] = {
      {(d.path() / "s.json").string(),
       "s.json: vary.scenario.mu.linspace: the count (third number)"},
      {(d.path() / "ok.json").string() + " --shard 4/3",
       "--shard: '4' is not a whole number from 1 to 3"},
      {(d.path() / "ok.json").string() + " --shard 1", "--shard: '1' is not K/N"},
      {(d.path() / "ok.json").string() + " --jobs 0",
       "--jobs: '0' is not a whole number from 1 to 1024"},
      {(d.path() / "ok.json").string() + " --variant-files some",
       "--variant-files: 'some' is not failed or all"},
      {"", "sweep: no sweep file given"}};
  for (const auto& [args, message] : cases) {
    const auto r = run_command(kExe + " sweep " + args + out);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(d.path() / "o"));
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(d.path()), fs::directory_iterator()), 2);
}

// One line on stderr, exit 2, nothing written: the sweep file's message for the sweep ARGS.
void expect_refused(const test::TempDir& d, const std::string& args, const std::string& message) {
  const auto r = run_command(kExe + " sweep " + args + " --quiet");
  EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
  EXPECT_EQ(r.err, "biped9: " + message + "\n") << args;
  EXPECT_FALSE(fs::exists(d.path() / "o")) << args;
}

// The run's strides and stop_strides and the walk's steps are written as integers, at any value
// of a grid; a fraction is refused by the scenario loader, a random draw up front.
TEST(Sweep, WholeNumbersStayWholeInTheVariantsFiles) {
  test::TempDir d;
  d.file("s.json", R"({"name": "r", "scenario": "run", "vary": {
    "scenario.strides": {"values": [8, 8.5]}, "scenario.stop_strides": {"linspace": [2, 4, 2]}}})");
  const auto r = run_command(sweep_in(d, "--variant-files all --out " + (d.path() / "r").string()));
  EXPECT_EQ(r.status, 1) << r.err;
  const std::string csv = slurp(d.path() / "r" / "runs.csv");
  for (const char* row : {"\n0,2,8,", "\n2,4,8,pass,",
                          "\n1,2,8.5,refused,refused,\"variants/1/scenario.json: strides: must be "
                          "an integer\""})
    EXPECT_NE(csv.find(row), std::string::npos) << row << "\n" << csv;
  const auto run =
      nlohmann::json::parse(slurp(d.path() / "r" / "variants" / "2" / "scenario.json"));
  EXPECT_TRUE(run.at("strides").is_number_integer());
  EXPECT_TRUE(run.at("stop_strides").is_number_integer());

  d.file("w.json",
         R"({"name": "w", "scenario": "walk", "vary": {"scenario.steps": {"values": [2]}}})");
  const auto w = run_command(kExe + " sweep " + (d.path() / "w.json").string() +
                             " --quiet --variant-files all --out " + (d.path() / "w").string());
  EXPECT_EQ(w.status, 0) << w.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(d.path() / "w" / "variants" / "0" / "scenario.json"))
                .at("steps")
                .dump(),
            "2");

  const std::pair<const char*, const char*> draws[] = {
      {R"("scenario": "run", "vary": {"scenario.strides": {"uniform": [1, 3]}})",
       "vary.scenario.strides.uniform: 'strides' is a whole number: vary it by values or "
       "linspace, not a random draw"},
      {R"("scenario": "run", "vary": {"scenario.stop_strides": {"normal": [2, 1]}})",
       "vary.scenario.stop_strides.normal: 'stop_strides' is a whole number: vary it by values "
       "or linspace, not a random draw"},
      {R"("scenario": "walk", "vary": {"scenario.steps": {"scale": [1, 2]}})",
       "vary.scenario.steps.scale: 'steps' is a whole number: vary it by values or linspace, not "
       "a random draw"}};
  for (const auto& [fields, message] : draws) {
    d.file("x.json", std::string(R"({"name": "x", )") + fields + "}");
    expect_refused(d, (d.path() / "x.json").string() + " --out " + (d.path() / "o").string(),
                   (d.path() / "x.json").string() + ": " + message);
  }
}

// Values or draws that would not be finite numbers are refused up front, naming the field.
TEST(Sweep, NonFiniteValuesOrDrawsAreBadInput) {
  test::TempDir d;
  const std::pair<const char*, const char*> cases[] = {
      {R"({"scenario.mu": {"linspace": [-1e308, 1e308, 2]}})",
       "vary.scenario.mu.linspace: the points a + (b - a) k / (n - 1) are not all finite numbers "
       "(a and b too far apart)"},
      {R"({"scenario.mu": {"linspace": [0, 1.5e308, 100000]}})",
       "vary.scenario.mu.linspace: the points a + (b - a) k / (n - 1) are not all finite numbers "
       "(a and b too far apart)"},
      {R"({"scenario.mu": {"uniform": [-1e308, 1e308]}})",
       "vary.scenario.mu.uniform: the draws a + (b - a) u are not all finite numbers (a and b "
       "too far apart)"},
      {R"({"robot.torso.mass": {"scale": [1e307, 1e307]}})",
       "vary.robot.torso.mass.scale: the draws base (lo + (hi - lo) u) are not all finite "
       "numbers (base 53.0)"},
      {R"({"scenario.mu": {"normal": [1e308, 1e308]}})",
       "vary.scenario.mu.normal: the draws are not all finite numbers (mean or standard "
       "deviation too large)"}};
  for (const auto& [vary, message] : cases) {
    const std::string s = d.file(
        "s.json",
        std::string(R"({"name": "n", "scenario": "step", "samples": 2, "vary": )") + vary + "}");
    expect_refused(d, s + " --out " + (d.path() / "o").string(), s + ": " + message);
  }
}

// Two shards of a sweep of 4 variants (ids 0, 1 and 2, 3), copied for each test to tamper
// with: merge refuses them by name, exit 2, nothing written.
class MergeChecks : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    shards_ = new test::TempDir;
    shards_->file("s.json", R"({"name": "m", "scenario": "step",
      "vary": {"scenario.mu": {"values": [0.7, 0.8, 0.9, 1.0]}}})");
    for (int k = 1; k <= 2; ++k)
      run_command(sweep_in(*shards_, "--jobs 2 --variant-files all --shard " + std::to_string(k) +
                                         "/2 --out " +
                                         (shards_->path() / ("t" + std::to_string(k))).string()));
  }
  static void TearDownTestSuite() { delete shards_; }
  void SetUp() override {
    for (const char* t : {"t1", "t2"})
      fs::copy(shards_->path() / t, d_.path() / t, fs::copy_options::recursive);
  }
  fs::path t(int k) const { return d_.path() / ("t" + std::to_string(k)); }
  // merge t1 t2: exit 2 with MESSAGE, nothing at --out.
  void expect_refused(const std::string& message) const {
    const auto r = run_command(kExe + " merge " + t(1).string() + " " + t(2).string() +
                               " --quiet --out " + (d_.path() / "o").string());
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err, "biped9: " + message + "\n");
    EXPECT_FALSE(fs::exists(d_.path() / "o"));
  }
  static test::TempDir* shards_;
  test::TempDir d_;
};
test::TempDir* MergeChecks::shards_ = nullptr;

TEST_F(MergeChecks, TheUntamperedShardsMerge) {
  const auto r = run_command(kExe + " merge " + t(1).string() + " " + t(2).string() +
                             " --quiet --out " + (d_.path() / "o").string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(d_.path() / "o" / "variants" / "3" / "robot.json"));
}

TEST_F(MergeChecks, EachRowsVariantFolderMustBeThereWhole) {
  fs::remove(t(2) / "variants" / "3" / "robot.json");
  expect_refused((t(2) / "variants" / "3" / "robot.json").string() +
                 ": missing (variant 3's scenario.json and robot.json reproduce it)");
  fs::remove_all(t(2) / "variants" / "3");
  expect_refused((t(2) / "variants" / "3" / "scenario.json").string() +
                 ": missing (variant 3's scenario.json and robot.json reproduce it)");
}

TEST_F(MergeChecks, NothingButTheShardsVariantsIsCopied) {
  fs::copy(t(2) / "variants" / "3", t(1) / "variants" / "999");
  expect_refused((t(1) / "variants" / "999").string() +
                 ": not a variant of the shard with files (its ids are 0 to 1)");
  fs::remove_all(t(1) / "variants" / "999");
  fs::copy(t(2) / "variants" / "3", t(1) / "variants" / "3");
  expect_refused((t(1) / "variants" / "3").string() +
                 ": not a variant of the shard with files (its ids are 0 to 1)");
  fs::remove_all(t(1) / "variants" / "3");
  std::ofstream(t(1) / "variants" / "1" / "notes.txt") << "x";
  expect_refused((t(1) / "variants" / "1").string() +
                 ": holds more than scenario.json and robot.json");
}

TEST_F(MergeChecks, OutMustNotHoldAShardNorBeAnotherFolder) {
  const auto r = run_command(kExe + " merge " + t(1).string() + " " + t(2).string() +
                             " --quiet --out " + t(1).string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "biped9: --out: " + t(1).string() + " holds " + t(1).string() +
                       ", which replacing the folder would delete: give another folder\n");
  const fs::path other = d_.path() / "other";
  fs::create_directory(other);
  std::ofstream(other / "notes.txt") << "mine";
  const auto o = run_command(kExe + " merge " + t(1).string() + " " + t(2).string() +
                             " --quiet --out " + other.string());
  EXPECT_EQ(o.status, 2);
  EXPECT_EQ(o.err, "biped9: --out: " + other.string() +
                       " holds files that biped9 did not write (no .biped9-output), which "
                       "replacing it would delete: give another folder or remove it\n");
  EXPECT_EQ(slurp(other / "notes.txt"), "mine");
  EXPECT_TRUE(fs::is_regular_file(t(1) / "summary.json"));
}

TEST_F(MergeChecks, ATamperedShardIsNamedInPlainWords) {
  const fs::path runs = t(2) / "runs.csv";
  const std::string rows = slurp(runs);
  std::ofstream(runs, std::ios::binary) << rows.substr(0, rows.rfind('\n', rows.size() - 2) + 1);
  expect_refused(runs.string() + ": ends at id 2, the shard holds ids 2 to 3");
  std::ofstream(runs, std::ios::binary) << rows.substr(0, rows.find('\n') + 1);
  expect_refused(runs.string() + ": holds no row, the shard holds ids 2 to 3");
  std::ofstream(runs, std::ios::binary) << rows;

  const fs::path summary = t(2) / "summary.json";
  const auto good = nlohmann::json::parse(slurp(summary));
  const std::pair<const char*, nlohmann::json> fields[] = {
      {"variants", "4"}, {"box2d", 0}, {"name", 1}, {"base", nullptr}};
  for (const auto& [key, value] : fields) {
    auto j = good;
    j[key] = value;
    std::ofstream(summary) << j.dump();
    expect_refused(summary.string() + ": " + key + ": " +
                   (std::string(key) == "variants" ? "must be an integer"
                    : std::string(key) == "box2d"  ? "must be true or false"
                    : std::string(key) == "name"   ? "must be a string"
                                                   : "must be an object"));
  }
  auto j = good;
  j["shard"]["index"] = "1";
  std::ofstream(summary) << j.dump();
  expect_refused(summary.string() + ": shard.index: must be an integer");
  std::ofstream(summary) << R"({"name": "a report", "verdict": "pass"})";
  expect_refused(summary.string() + ": not a sweep's summary.json (no 'sweep' field: a report's?)");
}

// --out replaces an empty folder or a sweep's, never another folder nor one holding the sweep's
// files.
TEST(Sweep, OutReplacesOnlyASweepsFolder) {
  test::TempDir d;
  fs::create_directory(d.path() / "sub");
  d.file("sub/sc.json", R"({"kind": "step"})");
  const std::string s = d.file(
      "s.json",
      R"({"name": "o", "scenario": "sub/sc.json", "vary": {"scenario.mu": {"values": [0.8]}}})");
  const auto refused = [&](const fs::path& out, const std::string& why) {
    const auto r = run_command(kExe + " sweep " + s + " --quiet --out " + out.string());
    EXPECT_EQ(r.status, 2) << out;
    EXPECT_EQ(r.err, "biped9: --out: " + out.string() + why + "\n");
  };
  refused(d.path(),
          " holds " + s + ", which replacing the folder would delete: give another folder");
  refused(d.path() / "sub", " holds " + (d.path() / "sub" / "sc.json").string() +
                                ", which replacing the folder would delete: give another folder");
  fs::create_directory(d.path() / "other");
  d.file("other/notes.txt", "mine");
  refused(d.path() / "other",
          " holds files that biped9 did not write (no .biped9-output), which replacing it "
          "would delete: give another folder or remove it");
  EXPECT_EQ(slurp(d.path() / "other" / "notes.txt"), "mine");
  EXPECT_TRUE(fs::is_regular_file(s));
  fs::create_directory(d.path() / "empty");
  for (int k = 0; k < 2; ++k) {  // an empty folder, then the sweep's own
    const auto r =
        run_command(kExe + " sweep " + s + " --quiet --out " + (d.path() / "empty").string());
    EXPECT_EQ(r.status, 0) << r.err;
  }
}

// Shards run with different contents of the robot file that the sweep file names.
TEST(Sweep, MergeRefusesShardsOfChangedFiles) {
  test::TempDir d;
  auto robot = nlohmann::json::parse(slurp(std::string(BIPED9_ASSETS) + "/robots/table2.json"));
  d.file("r.json", robot.dump());
  d.file("s.json", R"({"name": "f", "scenario": "step", "robot": "r.json",
    "vary": {"scenario.mu": {"values": [0.8, 0.9]}}})");
  const auto shard = [&](int k) {
    return run_command(sweep_in(d, "--shard " + std::to_string(k) + "/2 --out " +
                                       (d.path() / std::to_string(k)).string()))
        .status;
  };
  ASSERT_EQ(shard(1), 0);
  robot["torso"]["mass"] = 60.0;
  d.file("r.json", robot.dump());
  ASSERT_EQ(shard(2), 0);
  const auto r = run_command(kExe + " merge " + (d.path() / "1").string() + " " +
                             (d.path() / "2").string() + " --out " + (d.path() / "o").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "biped9: " + (d.path() / "2").string() +
                       "/summary.json: base.robot.torso.mass differs from " +
                       (d.path() / "1").string() +
                       "'s (the scenario or robot file the sweep file names changed between "
                       "shards)\n");
  EXPECT_FALSE(fs::exists(d.path() / "o"));
  const auto s = nlohmann::json::parse(slurp(d.path() / "1" / "summary.json"));
  EXPECT_EQ(s.at("base").at("scenario").at("kind"), "step");
  EXPECT_EQ(s.at("base").at("robot").at("torso").at("mass"), 53.0);
}

// The built-ins slope and stairs, as simulate and report run them.
TEST(Sweep, RunsTheSlopeAndTheStairs) {
  test::TempDir d;
  for (const char* name : {"slope", "stairs"}) {
    const std::string s = d.file("s.json", std::string(R"({"name": "b", "scenario": ")") + name +
                                               R"(", "vary": {"scenario.mu": {"values": [0.8]}}})");
    const auto r = run_command(kExe + " sweep " + s + " --quiet --variant-files all --out " +
                               (d.path() / name).string());
    EXPECT_EQ(r.status, 0) << name << "\n" << r.err;
    EXPECT_TRUE(nlohmann::json::parse(slurp(d.path() / name / "variants" / "0" / "scenario.json"))
                    .contains("ground"));
  }
}

// The robot field named when it names no file; a count too large is out of range.
TEST(Sweep, RobotAndSamplesAreNamedInPlainWords) {
  test::TempDir d;
  fs::create_directory(d.path() / "sub");
  const std::pair<const char*, const char*> cases[] = {
      {R"("robot": "")", "robot: is empty, not a file name"},
      {R"("robot": "sub")", "robot: 'sub' is not a readable file"},
      {R"("samples": 1e12, "vary": {"scenario.mu": {"uniform": [0.5, 0.8]}})",
       "samples: must be from 1 to 10000000 (got 1000000000000.0)"}};
  for (const auto& [fields, message] : cases) {
    const std::string s =
        d.file("s.json", std::string(R"({"name": "p", "scenario": "step", )") + fields +
                             (std::string(fields).find("vary") == std::string::npos
                                  ? R"(, "vary": {"scenario.mu": {"values": [0.8]}}})"
                                  : "}"));
    expect_refused(d, s + " --out " + (d.path() / "o").string(), s + ": " + message);
  }
}

TEST(Sweep, SlurmArrayTaskIsTheShardWhenNoneIsGiven) {
  test::TempDir d;
  d.file(
      "s.json",
      R"({"name": "b", "scenario": "step", "vary": {"scenario.mu": {"values": [0.5, 0.6, 0.7]}}})");
  const auto r =
      run_command("SLURM_ARRAY_TASK_ID=5 SLURM_ARRAY_TASK_MIN=4 SLURM_ARRAY_TASK_COUNT=3 " +
                  sweep_in(d, "--out " + (d.path() / "o").string()));
  EXPECT_EQ(r.status, 0) << r.err;
  const auto s = nlohmann::json::parse(slurp(d.path() / "o" / "summary.json"));
  EXPECT_EQ(s.at("shard").at("index"), 2);
  EXPECT_EQ(s.at("shard").at("count"), 3);
  EXPECT_EQ(slurp(d.path() / "o" / "runs.csv").substr(0, 2), "id");
  EXPECT_NE(slurp(d.path() / "o" / "runs.csv").find("\n1,0.6,pass"), std::string::npos);
  const auto bad = run_command("SLURM_ARRAY_TASK_ID=7 SLURM_ARRAY_TASK_COUNT=3 " +
                               sweep_in(d, "--out " + (d.path() / "p").string()));
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("SLURM_ARRAY_TASK_ID: '7' is not a whole number from 0 to 2"),
            std::string::npos)
      << bad.err;
}

TEST(Sweep, InterruptedLeavesNoFolder) {
  test::TempDir d;
  d.file(
      "s.json",
      R"({"name": "long", "scenario": "walk", "vary": {"scenario.mu": {"linspace": [0.5, 0.8, 400]}}})");
  const auto r =
      run_command("timeout --preserve-status -s INT 1 " + kExe + " sweep " +
                  (d.path() / "s.json").string() + " --jobs 1 --out " + (d.path() / "o").string());
  EXPECT_EQ(r.status, 130) << r.err;
  EXPECT_EQ(r.err, "biped9: sweep: interrupted; nothing written\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(d.path()), fs::directory_iterator()), 1);
}

// A previous sweep's folder OUT: a sweep's summary.json and a marker, listed in its mark as
// what the sweep wrote (io::OutputFolder).
void make_previous_folder(const fs::path& out) {
  fs::create_directory(out);
  std::ofstream(out / "marker") << "previous";
  std::ofstream(out / "summary.json")
      << R"({"name": "long", "sweep": {}, "base": {}, "box2d": false, "variant_files": "failed",)"
         R"( "variants": 1})";
  std::ofstream(out / io::kMarkFile) << "sweep\nmarker\nsummary.json\n";
}

// What is left beside a previous folder OUT that an interrupted command was to replace: OUT's
// files alone, no temporary folder.
void expect_only_the_previous_folder(const fs::path& out) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(out.parent_path()))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, std::vector<std::string>({"o", "s.json"}));
  EXPECT_EQ(slurp(out / "marker"), "previous");
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 3);
}

// SIGTERM once the first variant is being written (its files in the temporary folder): the
// sweep's 400 walks take far longer than the wait for the variants running at that moment.
TEST(Sweep, TerminatedMidwayLeavesThePreviousFolderAndNoTemporaryOne) {
  test::TempDir d;
  d.file(
      "s.json",
      R"({"name": "long", "scenario": "walk", "vary": {"scenario.mu": {"linspace": [0.5, 0.8, 400]}}})");
  const fs::path out = d.path() / "o",
                 err = d.path().parent_path() / (d.path().filename().string() + ".err");
  make_previous_folder(out);
  const pid_t pid = start_command(kExe + " sweep " + (d.path() / "s.json").string() +
                                      " --jobs 2 --variant-files all --out " + out.string(),
                                  err);
  ASSERT_TRUE(test::appears_in(d.path(), ".o.tmp-", fs::path("variants") / "0" / "robot.json"));
  ::kill(pid, SIGTERM);
  EXPECT_EQ(exit_status(pid), 130);
  EXPECT_EQ(slurp(err), "biped9: sweep: interrupted; nothing written\n");
  fs::remove(err);
  expect_only_the_previous_folder(out);
}

// Merge interrupted: the first shard's runs.csv is a FIFO, so the merge waits in it, its
// temporary folder made, until the test has sent SIGINT and then writes the rows.
TEST(Sweep, MergeInterruptedLeavesThePreviousFolderAndNoTemporaryOne) {
  test::TempDir shards;
  shards.file("s.json", kSweep);
  for (int k = 1; k <= 2; ++k)
    ASSERT_EQ(run_command(sweep_in(shards, "--jobs 2 --shard " + std::to_string(k) + "/2 --out " +
                                               (shards.path() / std::to_string(k)).string()))
                  .status,
              1);
  const fs::path runs = shards.path() / "1" / "runs.csv";
  const std::string rows = slurp(runs);
  fs::remove(runs);
  ASSERT_EQ(::mkfifo(runs.c_str(), 0600), 0);

  test::TempDir d;
  d.file("s.json", "{}");
  const fs::path out = d.path() / "o", err = shards.path() / "err";
  make_previous_folder(out);
  const pid_t pid = start_command(kExe + " merge " + (shards.path() / "2").string() + " " +
                                      (shards.path() / "1").string() + " --out " + out.string(),
                                  err);
  ASSERT_TRUE(test::appears_in(d.path(), ".o.tmp-"));
  ::kill(pid, SIGINT);
  // The rows, once merge has the FIFO open for reading (at most 60 s).
  int fifo = -1;
  for (int k = 0; k < 6000 && fifo < 0; ++k) {
    fifo = ::open(runs.c_str(), O_WRONLY | O_NONBLOCK);
    if (fifo < 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_GE(fifo, 0) << "merge never read the first shard's runs.csv";
  ::fcntl(fifo, F_SETFL, 0);
  EXPECT_EQ(::write(fifo, rows.data(), rows.size()), static_cast<ssize_t>(rows.size()));
  ::close(fifo);
  EXPECT_EQ(exit_status(pid), 130);
  EXPECT_EQ(slurp(err), "biped9: merge: interrupted; nothing written\n");
  expect_only_the_previous_folder(out);
}

}  // namespace
}  // namespace biped9
