// Every command's --help states the ranges its options are checked against, and a value just
// past each stated limit is refused with the same numbers.
#include <gtest/gtest.h>

#include <cctype>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "support/run_command.hpp"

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
        HelpCase{"Simulate",
                 "simulate",
                 {"simulated time, s: above 0, at most 100 (gaits: at most the plan's length",
                  "time between CSV rows, s, from 0.0001 to 1"},
                 "--scenario flight --duration 100.5",
                 "--duration: must be above 0 and at most 100 s"},
        HelpCase{"Compare",
                 "compare",
                 {"usage: biped9 compare --scenario NAME|FILE [--duration S] [--q0 Q] [--qd0 QD] ",
                  "simulated time, s, from 0.001 to 100", "Box2D steps per 1 ms sample, 1 to 1000",
                  "Box2D velocity iterations, 1 to 10000", "Box2D position iterations, 1 to 10000",
                  "settles (2 ms), 1 to 10000"},
                 "--scenario flight --substeps 1001",
                 "--substeps: must be between 1 and 1000, got 1001"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace biped9
