// Every command's --help states the ranges its options are checked against, and a value just
// past each stated limit is refused with the same numbers.
#include <gtest/gtest.h>

#include <cctype>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace biped9 {
namespace {

using test::run_command;

using test::kExe;

struct HelpCase {
  const char* name;
  const char* command;
  std::vector<std::string> states;  // parts of the --help text
  const char* past_limit;           // arguments with a value just past one stated limit
  const char* message;              // a part of its one error line
};

class Help : public ::testing::TestWithParam<HelpCase> {};

TEST_P(Help, StatesTheRangesTheCommandEnforces) {
  const auto help = run_command(kExe + " " + GetParam().command + " --help");
  ASSERT_EQ(help.status, 0) << help.err;
  // Boost wraps the descriptions: compare with every run of spaces and newlines as one space.
  std::string text;
  for (const char c : help.out)
    if (!std::isspace(static_cast<unsigned char>(c)) || (!text.empty() && text.back() != ' '))
      text += std::isspace(static_cast<unsigned char>(c)) ? ' ' : c;
  for (const std::string& part : GetParam().states)
    EXPECT_NE(text.find(part), std::string::npos) << part << "\n" << help.out;
  const auto bad = run_command(kExe + " " + GetParam().command + " " + GetParam().past_limit);
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.out, "");
  EXPECT_NE(bad.err.find(GetParam().message), std::string::npos) << bad.err;
}

INSTANTIATE_TEST_SUITE_P(
    Commands, Help,
    ::testing::Values(
        HelpCase{"Report",
                 "report",
                 {"frame width, pixels, 64 to 4096", "frame height, pixels, 64 to 4096",
                  "frames per second of simulated time, above 0, at most 240"},
                 "--scenario torso --fps 240.5 --out /nonexistent/r",
                 "--fps: must be above 0 and at most 240, got 240.5"},
        HelpCase{
            "Sweep",
            "sweep",
            {"variants run at once, 1 to 1024", "run only shard K of N (1 <= K <= N <= 1000000)"},
            "nofile.json --jobs 1025",
            "--jobs: '1025' is not a whole number from 1 to 1024"},
        HelpCase{"Render",
                 "render",
                 {"image width, pixels, 1 to 8192", "image height, pixels, 1 to 8192",
                  "frames per second of trajectory time, above 0, at most 1000, and at most "
                  "100000 frames in all"},
                 "--csv x.csv --out d --width 8193",
                 "--width: '8193' is not a whole number from 1 to 8192"},
        HelpCase{
            "Plot",
            "plot",
            {"image width, pixels, 1 to 8192", "image height, pixels, 1 to 8192", "--out FILE.png"},
            "--csv x.csv --columns q1 --out p.png --height 8193",
            "--height: '8193' is not a whole number from 1 to 8192"},
        HelpCase{
            "Simulate",
            "simulate",
            {"simulated time, s: above 0, at most 100 (gaits: at most the plan's length",
             "time between CSV rows, s, from 0.0001 to 1", "--quiet no transition log on stderr"},
            "--scenario flight --duration 100.5",
            "--duration: must be above 0 and at most 100 s, got 100.5"},
        HelpCase{
            "Compare",
            "compare",
            {"usage: biped9 compare --scenario NAME|FILE [--engine box2d|mujoco] [--duration S] "
             "[--q0 Q] [--qd0 QD] ",
             "box2d: the Box2D ragdoll side by side; mujoco: the run's equations of motion",
             "simulated time, s, from 0.001 to 100", "Box2D steps per 1 ms sample, 1 to 1000",
             "Box2D velocity iterations, 1 to 10000", "Box2D position iterations, 1 to 10000",
             "settles (2 ms), 1 to 10000"},
            "--scenario flight --substeps 1001",
            "--substeps: must be from 1 to 1000, got 1001"}),
    [](const auto& info) { return std::string(info.param.name); });

// The command list names every built-in scenario and kind, and the WebP outputs.
TEST(TopLevelHelp, ListsTheScenariosKindsAndFormats) {
  const auto help = run_command(kExe + " --help");
  ASSERT_EQ(help.status, 0);
  for (const char* line :
       {"  report         the main job: every built-in scenario (torso, torso-offset, flight, "
        "step, "
        "walk, jump, run, slope, stairs) simulated, checked, compared with Box2D and drawn, as an "
        "HTML report with WebP animations, summary.json and junit.xml\n",
        "  simulate       run a scenario (torso, torso-offset, flight, step, walk, jump, run, "
        "slope, "
        "stairs, or a scenario file of kind torso, flight, step, walk, jump, run, gait) and write "
        "its CSV\n",
        "  render         draw a trajectory CSV as PNG frames or an animated WebP (stick figure, "
        "forces, phases)\n"})
    EXPECT_NE(help.out.find(line), std::string::npos) << line << help.out;
}

// A range is stated whole whichever end a value is past, with the value: zero and a negative
// duration read alike, in an option as in a file's field and a gait file's phase.
TEST(Messages, RangesReadAlikeAtEitherEnd) {
  test::TempDir dir;
  // simulate on a file NAME holding TEXT, refused with "biped9: FILE: MESSAGE".
  const auto file = [&](const std::string& name, const std::string& text,
                        const std::string& message) {
    return std::pair{"simulate --scenario " + dir.file(name, text),
                     "biped9: " + (dir.path() / name).string() + ": " + message + "\n"};
  };
  const auto phase = [](const char* duration) {
    return std::string(R"({"kind": "gait", "phases": [{"support": "both", "duration": )") +
           duration + R"(, "toes": [0, 0], "com_x": [0, 0]}]})";
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"simulate --scenario flight --duration -1",
       "biped9: --duration: must be above 0 and at most 100 s, got -1\n"},
      {"simulate --scenario flight --duration 0",
       "biped9: --duration: must be above 0 and at most 100 s, got 0\n"},
      file("d.json", R"({"kind": "step", "duration": -1})",
           "duration: must be above 0 and at most 100.0 (got -1.0)"),
      file("z.json", R"({"kind": "step", "duration": 0})",
           "duration: must be above 0 and at most 100.0 (got 0.0)"),
      file("p.json", phase("-1"),
           "phases[0].duration: (both) must be from 1e-06 to 100 s (got -1)"),
      file("q.json", phase("0"), "phases[0].duration: (both) must be from 1e-06 to 100 s (got 0)"),
      {"compare --scenario flight --duration 0",
       "biped9: --duration: must be from 0.001 to 100 s, got 0\n"},
      file("r.json", R"({"kind": "run", "stop_strides": 0})",
           "stop_strides: must be from 1 to 1000 (got 0)"),
  };
  for (const auto& [args, line] : cases) {
    const auto r = run_command(kExe + " " + args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(r.err, line) << args;
  }
}

// simulate --quiet: the CSV, no transition log; one frame is "1 frame".
TEST(Messages, QuietSimulateAndOneFrame) {
  test::TempDir dir;
  const auto loud = run_command(kExe + " simulate --scenario step");
  const auto quiet = run_command(kExe + " simulate --quiet --scenario step");
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
  EXPECT_NE(loud.err.find("touchdown of foot 2"), std::string::npos) << loud.err;
  EXPECT_TRUE(quiet.out == loud.out);
  const std::string csv = dir.file("step.csv", quiet.out);
  const std::string out = (dir.path() / "frames").string();
  const auto one = run_command(kExe + " render --csv " + csv + " --out " + out +
                               " --fps 1 --width 64 --height 48");
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_EQ(one.out, "wrote 1 frame (64x48) to " + out + "\n");
}

}  // namespace
}  // namespace biped9
