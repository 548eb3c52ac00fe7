// Bad input to every subcommand and option: exit status 2, exactly one line on stderr
// naming the option, or the file and field, and what is wrong, nothing on stdout, and nothing
// written: the folder the call works in (its inputs, an earlier CSV, JSON, PNG, frames folder
// and report) is byte for byte what it was, with nothing added. The per-command tables
// (test_cmd_*.cpp) hold the first cases of each command; this one covers the rest, option by
// option. Every field of the robot and scenario files is covered at the loader level
// (tests/sim/test_robot_file.cpp, test_scenario_file.cpp); here each command's --robot and
// --scenario show such a message reaching the command line. A failing environment (no OpenGL 4,
// no font) gives exit status 3, with the same one line and nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "cli_support.hpp"
#include "support/gait_csv.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace biped9 {
namespace {

namespace fs = std::filesystem;

using test::kExe;

struct BadCall {
  const char* name;
  // After `biped9`; in it and in `message`, @dir is the call's folder, @csv a trajectory CSV in
  // it, @file a regular file, @case the file holding `text`, @nodir a folder that does not
  // exist, @gl the default OpenGL backend's name in messages ("OSMesa" or "EGL").
  const char* args;
  const char* message;         // a part of the one error line
  const char* text = nullptr;  // when set, @case holds it
  int status = 2;              // 3: the environment fails (set by `env`), not the input
  const char* env = "";        // variables set for the call
};

// The folder of one call: a trajectory, a regular file, earlier outputs (old.csv, old.json,
// old.png, frames/, a report r/) and, when the case has one, @case.
class BadInput : public ::testing::TestWithParam<BadCall> {
 protected:
  void SetUp() override {
    test::write_gait_csv(path("walk.csv"), test::synthetic_walk(0.2, 0.01));
    dir_.file("file", "a regular file");
    dir_.file("old.csv", "t\n0\n");
    dir_.file("old.json", "{}\n");
    dir_.file("old.png", "\x89PNG, an earlier plot");
    fs::create_directories(dir_.path() / "frames");
    dir_.file("frames/frame_00000.png", "\x89PNG, an earlier frame");
    fs::create_directories(dir_.path() / "r" / "data");
    dir_.file("r/index.html", "<p>an earlier report</p>");
    dir_.file("r/data/walk.csv", "t\n0\n");
    if (GetParam().text) dir_.file("case.json", GetParam().text);
  }
  std::string path(const std::string& name) const { return (dir_.path() / name).string(); }
  std::string expand(std::string s) const {
    for (const auto& [key, value] : {std::pair<std::string, std::string>{"@dir", dir_.path()},
                                     {"@csv", path("walk.csv")},
                                     {"@file", path("file")},
                                     {"@case", path("case.json")},
                                     {"@nodir", path("nonexistent")},
                                     {"@gl", BIPED9_GL_DEFAULT_LABEL}})
      for (std::size_t at; (at = s.find(key)) != std::string::npos;)
        s.replace(at, key.size(), value);
    return s;
  }
  // Every file and folder under the call's folder, with the files' bytes.
  std::map<std::string, std::string> snapshot() const {
    std::map<std::string, std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir_.path()))
      out[fs::relative(e.path(), dir_.path()).string()] =
          e.is_directory() ? "(folder)" : test::slurp(e.path());
    return out;
  }

  test::TempDir dir_;
};

TEST_P(BadInput, ExitsWithOneLineNamingItAndWritesNothing) {
  const auto before = snapshot();
  const auto r =
      test::run_command(expand(GetParam().env) + " " + kExe + " " + expand(GetParam().args));
  EXPECT_EQ(r.status, GetParam().status);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind("biped9: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.empty() ? ' ' : r.err.back(), '\n');
  EXPECT_NE(r.err.find(expand(GetParam().message)), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(), before);
}

// A robot file with a bad field, for every command's --robot.
constexpr const char* kBadRobot =
    R"({"gravity": 9.81, "torso": {"length": 0.42, "mass": 53, "inertia": 3.7541, "com": [0]}})";

// A flight scenario named with 300 letters: too long for a file name on most systems.
const std::string kLongName =
    R"({"kind": "flight", "duration": 0.01, "name": ")" + std::string(300, 'a') + "\"}";
// A CSV whose rows are out of time order (the third before the second), and one with only
// its header.
constexpr const char* kRowsOutOfOrder =
    "t,x,y,psi,q1,q2,q3,q4,q5,q6\n0,0,1,0,0,0,0,0,0,0\n0.2,0,1,0,0,0,0,0,0,0\n"
    "0.1,0,1,0,0,0,0,0,0,0\n";
constexpr const char* kHeaderOnly = "t,x,y,psi,q1,q2,q3,q4,q5,q6\n";

INSTANTIATE_TEST_SUITE_P(
    Cases, BadInput,
    ::testing::Values(
        // biped9 itself
        BadCall{"NoCommand", "", "no command given (biped9 --help lists them)"},
        // an output naming an input, however spelt (output_paths.hpp)
        BadCall{"PlotOutIsItsCsv", "plot --csv @dir/old.png --columns t --out @dir/./old.png",
                "--out: names @dir/./old.png, which --csv reads (@dir/old.png)"},
        BadCall{"RenderOutIsItsCsv", "render --csv @csv --out @dir/nonexistent/../walk.csv",
                "--out: names @dir/nonexistent/../walk.csv, which --csv reads (@csv)"},
        BadCall{"RenderOutIsItsGhost", "render --csv @csv --ghost @file --out @file",
                "--out: names @file, which --ghost reads"},
        BadCall{"RenderOutIsItsRobot", "render --csv @csv --robot @case --out @case",
                "--out: names @case, which --robot reads", "{}"},
        BadCall{"RenderOutIsItsScenario", "render --csv @csv --scenario @case --out @case",
                "--out: names @case, which --scenario reads", "{}"},
        BadCall{"ReportOutIsItsBaseline",
                "report --scenario flight --out @dir/r --baseline @dir/r/.",
                "--out: names @dir/r, which --baseline reads (@dir/r)"},
        BadCall{"ReportOutIsItsScenario", "report --scenario @case --out @case",
                "--out: names @case, which --scenario reads", R"({"kind": "flight"})"},
        BadCall{"ReportOutIsItsRobot", "report --scenario flight --robot @case --out @case",
                "--out: names @case, which --robot reads", "{}"},
        BadCall{"OptionForACommand", "--q 0", "unknown command '--q'"},
        // export: --format, --robot, --out
        BadCall{"ExportBadFormat", "export --format obj --out @dir/robot.xml",
                "--format: must be mjcf or urdf, got 'obj'"},
        BadCall{"ExportNoOut", "export --format mjcf", "'--out'"},
        BadCall{"ExportOutIsItsRobot", "export --format urdf --robot @case --out @dir/./case.json",
                "--out: names @dir/./case.json, which --robot reads", "{}"},
        BadCall{"ExportBadRobot", "export --format mjcf --robot @case --out @dir/robot.xml",
                "@case: torso.com: must be an array of 2 numbers", kBadRobot},
        BadCall{"ModelRobotUrdfMissing", "model --q 0,1,0,0,0,0,0,0,0 --robot @dir/none.urdf",
                "@dir/none.urdf: cannot be read"},
        BadCall{"SimulateRobotMjcfMissing", "simulate --scenario walk --robot @dir/none.xml",
                "@dir/none.xml: cannot be read"},
        BadCall{"ExportOutInNoFolder", "export --format urdf --out @nodir/robot.urdf",
                "@nodir/robot.urdf: cannot be written"},
        // model: --q, --qd, --robot
        BadCall{"ModelQOverflow", "model --q 0,1e999,0,0,0,0,0,0,0",
                "--q: '1e999' is out of range"},
        BadCall{"ModelQWithoutValue", "model --q", "'--q'"},
        BadCall{"ModelQTwice", "model --q 0,1,0,0,0,0,0,0,0 --q 0,1,0,0,0,0,0,0,0", "'--q'"},
        BadCall{"ModelStrayArgument", "model stray --q 0,1,0,0,0,0,0,0,0", "'stray'"},
        BadCall{"ModelQdCount", "model --q 0,1,0,0,0,0,0,0,0 --qd 1,2",
                "--qd: expected 9 comma-separated values, got 2"},
        BadCall{"ModelQdNotANumber", "model --q 0,1,0,0,0,0,0,0,0 --qd 0,0,0,0,0,0,0,0,zero",
                "--qd: 'zero' is not a number"},
        BadCall{"ModelQdInfinite", "model --q 0,1,0,0,0,0,0,0,0 --qd 0,0,0,0,0,0,0,0,-inf",
                "--qd: '-inf' is not finite"},
        BadCall{"ModelKineticEnergyOverflow",
                "model --q 0,1,0,0,0,0,0,0,0 --qd 1e200,1e200,1e200,1e200,1e200,1e200,1e200,"
                "1e200,1e200",
                "--qd: kinetic_energy is not finite (the values are too large)"},
        BadCall{"ModelQdOneHugeValue", "model --q 0,1,0,0,0,0,0,0,0 --qd 0,0,0,0,0,0,0,0,1e300",
                "--qd: kinetic_energy is not finite"},
        BadCall{"ModelCentreOfMassOverflow", "model --q 0,1e308,0,0,0,0,0,0,0",
                "--q: com is not finite (the values are too large)"},
        BadCall{"ModelRobotBom", "model --q 0,1,0,0,0,0,0,0,0 --robot @case", "@case: is empty",
                "\xEF\xBB\xBF\n"},
        BadCall{"ModelRobotField", "model --q 0,1,0,0,0,0,0,0,0 --robot @case",
                "@case: torso.com: must be an array of 2 numbers", kBadRobot},
        BadCall{"ModelRobotEmpty", "model --q 0,1,0,0,0,0,0,0,0 --robot @case", "@case: is empty",
                ""},
        BadCall{"ModelRobotTruncated", "model --q 0,1,0,0,0,0,0,0,0 --robot @case",
                "@case: torso.mass: malformed JSON", R"({"gravity": 9.81, "torso": {"mass": 5)"},
        BadCall{"ModelRobotFolder", "model --q 0,1,0,0,0,0,0,0,0 --robot @dir",
                "@dir: is a folder, not a file"},
        // push-recovery: --scenario, --duration, --max, --resolution, --robot
        BadCall{"PushRecoveryNotAGait", "push-recovery --scenario flight",
                "--scenario: push-recovery takes a gait"},
        BadCall{"PushRecoveryDuration", "push-recovery --scenario walk --duration 0",
                "--duration: must be above 0 and at most 1, got 0"},
        BadCall{"PushRecoveryMax", "push-recovery --scenario walk --max 2000",
                "--max: must be above 0 and at most 1000, got 2000"},
        BadCall{"PushRecoveryResolution", "push-recovery --scenario walk --max 10 --resolution 20",
                "--resolution: must be above 0 and at most 10, got 20"},
        BadCall{"PushRecoveryRobot", "push-recovery --scenario walk --robot @dir",
                "@dir: is a folder, not a file"},
        BadCall{"PushRecoveryScenarioField", "push-recovery --scenario @case",
                "@case: balance: \"pd\": expected one of playback, capture_point",
                R"({"kind": "walk", "balance": "pd"})"},
        // simulate: --scenario, --duration, --q0, --qd0, --output-dt, --csv, --robot
        BadCall{"SimulateScenarioField", "simulate --scenario @case --csv @dir/old.csv",
                "@case: hip_height: must be positive (got -1.0)",
                R"({"kind": "step", "hip_height": -1})"},
        BadCall{"SimulateScenarioEmpty", "simulate --scenario @case", "@case: is empty", ""},
        BadCall{"SimulateScenarioTruncated", "simulate --scenario @case",
                "@case: q0[1]: malformed JSON", R"({"kind": "flight", "q0": [0, 1)"},
        BadCall{"SimulateScenarioFolder", "simulate --scenario @dir", "--scenario: '@dir'"},
        BadCall{"SimulateScenarioTwice", "simulate --scenario step --scenario walk",
                "'--scenario'"},
        BadCall{"SimulatePlanTooLong", "simulate --scenario @case", "@case: the plan lasts",
                R"({"kind": "walk", "steps": 1000})"},
        BadCall{"SimulateZeroDuration", "simulate --scenario flight --duration 0",
                "--duration: must be above 0 and at most 100 s"},
        BadCall{"SimulateLongDuration", "simulate --scenario flight --duration 1000",
                "--duration: must be above 0 and at most 100 s"},
        BadCall{"SimulateDurationPastThePlan", "simulate --scenario walk --duration 9",
                "--duration: 9 s is longer than the plan (5.3 s)"},
        BadCall{"SimulateFileDurationPastThePlan", "simulate --scenario @case --csv @dir/old.csv",
                "@case: duration: 9 s is longer than the plan (5.3 s)",
                R"({"kind": "walk", "duration": 9})"},
        BadCall{"SimulateDurationPastAShortPlan",
                "simulate --scenario @case --duration 0.75 --csv @dir/old.csv",
                "--duration: 0.75 s is longer than the plan (0.7 s)", R"({"kind": "step"})"},
        BadCall{"SimulateLongName", "simulate --scenario @case --csv @dir/old.csv",
                "@case: name: must be at most 64 characters (got 300)", kLongName.c_str()},
        BadCall{"SimulateHiddenName", "simulate --scenario @case --csv @dir/old.csv",
                "@case: name: must not start with '.'", R"({"kind": "flight", "name": ".hidden"})"},
        BadCall{"SimulateNameWithSlash", "simulate --scenario @case",
                "@case: name: must hold only letters, digits, '.', '_' and '-', characters safe in "
                "a file name (got '/')",
                R"({"kind": "flight", "name": "a/b"})"},
        BadCall{"SimulateEmptyName", "simulate --scenario @case", "@case: name: must not be empty",
                R"({"kind": "flight", "name": ""})"},
        BadCall{"SimulateInfiniteDuration", "simulate --scenario flight --duration inf",
                "--duration: 'inf' is not finite"},
        BadCall{"SimulateOverflowingDuration", "simulate --scenario flight --duration 1e999",
                "--duration: '1e999' is out of range"},
        BadCall{"SimulateDurationText", "simulate --scenario flight --duration soon",
                "--duration: 'soon' is not a number"},
        BadCall{"SimulateDurationWithoutValue", "simulate --scenario flight --duration",
                "'--duration'"},
        BadCall{"SimulateQ0NaN", "simulate --scenario flight --q0 0,nan,0,0,0,0,0,0,0",
                "--q0: 'nan' is not finite"},
        BadCall{"SimulateQd0Count", "simulate --scenario flight --qd0 1",
                "--qd0: expected 9 comma-separated values, got 1"},
        BadCall{"SimulateQd0NotFlight", "simulate --scenario torso --qd0 0,0,0,0,0,0,0,0,0",
                "--qd0: applies to the flight scenario only"},
        BadCall{"SimulateTinyOutputDt", "simulate --scenario flight --output-dt 1e-9",
                "--output-dt: must be from 0.0001 to 1 s"},
        BadCall{"SimulateNegativeOutputDt", "simulate --scenario flight --output-dt -0.001",
                "--output-dt: must be from 0.0001 to 1 s"},
        BadCall{"SimulateCsvInMissingFolder",
                "simulate --scenario flight --duration 0.01 --csv @nodir/x.csv",
                "@nodir/x.csv: cannot be written"},
        BadCall{"SimulateCsvUnderAFile", "simulate --scenario flight --duration 0.01 --csv @file/x",
                "@file/x: cannot be written"},
        BadCall{"SimulateCsvIsAFolder", "simulate --scenario flight --duration 0.01 --csv @dir/r",
                "@dir/r: cannot be written"},
        BadCall{"SimulateRobotField", "simulate --scenario flight --robot @case --csv @dir/old.csv",
                "@case: torso.com", kBadRobot},
        BadCall{"SimulateEmptyCsv", "simulate --scenario step --csv ''",
                "biped9: --csv: is empty, not a file or folder name\n"},
        BadCall{"SimulateEmptyRobot", "simulate --scenario step --robot ''",
                "biped9: --robot: is empty, not a file or folder name\n"},
        BadCall{"SimulateUnknownOption", "simulate --scenario step --speed 2", "'--speed'"},
        // render: --csv, --out, --fps, --ghost, --ghost-suffix, --width, --height, --robot
        BadCall{"RenderFpsNaN", "render --csv @csv --out @dir/frames --fps nan",
                "--fps: 'nan' is not finite"},
        BadCall{"RenderFpsOverflow", "render --csv @csv --out @dir/frames --fps 1e999",
                "--fps: '1e999' is out of range"},
        BadCall{"RenderFpsTooHigh", "render --csv @csv --out @dir/frames --fps 1e9",
                "--fps: must be above 0 and at most 1000"},
        BadCall{"RenderNegativeFps", "render --csv @csv --out @dir/frames --fps -30",
                "--fps: must be above 0 and at most 1000"},
        BadCall{"RenderWidthText", "render --csv @csv --out @dir/frames --width wide",
                "--width: 'wide' is not a number"},
        BadCall{"RenderHeightTooLarge", "render --csv @csv --out @dir/frames --height 9000",
                "--height: '9000' is not a whole number from 1 to 8192"},
        BadCall{"RenderGhostSuffixAlone", "render --csv @csv --out @dir/frames --ghost-suffix _b2d",
                "--ghost-suffix: applies only with --ghost"},
        BadCall{"RenderCsvFolder", "render --csv @dir --out @dir/frames",
                "@dir: is a folder, not a file"},
        BadCall{"RenderCsvEmpty", "render --csv @case --out @dir/frames", "@case: is empty", ""},
        // The columns are there (render checks them first, reading the file as a stream).
        BadCall{"RenderCsvTruncated", "render --csv @case --out @dir/frames",
                "@case: line 3: 1 cells, the header has 11",
                "t,phase,x,y,psi,q1,q2,q3,q4,q5,q6\n0,flight,0,1,0,0,0,0,0,0,0\n0.1"},
        BadCall{"RenderCsvNonFinite", "render --csv @case --out @dir/frames",
                "@case: line 2: column 'x': 'nan' is not a finite number",
                "t,phase,x,y,psi,q1,q2,q3,q4,q5,q6\n0,flight,nan,1,0,0,0,0,0,0,0\n"},
        BadCall{
            "RenderCsvBadPhase", "render --csv @case --out @dir/frames",
            "@case: line 2: column 'phase': 'walking' is not flight, single1, single2 or double",
            "t,phase,x,y,psi,q1,q2,q3,q4,q5,q6\n0,walking,0,1,0,0,0,0,0,0,0\n"},
        BadCall{"RenderTimeNotIncreasing", "render --csv @case --out @dir/frames",
                "@case: line 3: column 't': 0 is not greater than 0 on line 2 (rows out of order)",
                "t,x,y,psi,q1,q2,q3,q4,q5,q6\n0,0,1,0,0,0,0,0,0,0\n0,0,1,0,0,0,0,0,0,0\n"},
        BadCall{"RenderRowsOutOfOrder", "render --csv @case --out @dir/frames",
                "@case: line 4: column 't': 0.1 is not greater than 0.2 on line 3 (rows out of "
                "order)",
                kRowsOutOfOrder},
        BadCall{"RenderHeaderOnly", "render --csv @case --out @dir/frames",
                "@case: has no rows, only the header", kHeaderOnly},
        BadCall{"RenderBadPhaseAfterBlankLine", "render --csv @case --out @dir/frames",
                "@case: line 4: column 'phase': 'walking' is not",
                "t,phase,x,y,psi,q1,q2,q3,q4,q5,q6\n0,flight,0,1,0,0,0,0,0,0,0\n\n"
                "0.1,walking,0,1,0,0,0,0,0,0,0\n"},
        BadCall{"RenderMissingColumn", "render --csv @case --out @dir/frames",
                "@case: column 'q6': not in the header",
                "t,x,y,psi,q1,q2,q3,q4,q5\n0,0,1,0,0,0,0,0,0\n"},
        BadCall{"RenderOutIsAFile", "render --csv @csv --out @file",
                "--out: @file exists and is not a folder"},
        BadCall{"RenderIntoEarlierFramesWithBadFps", "render --csv @csv --out @dir/frames --fps 0",
                "--fps"},
        BadCall{"RenderRobotField", "render --csv @csv --out @dir/frames --robot @case",
                "@case: torso.com", kBadRobot},
        BadCall{"RenderUnknownOption", "render --csv @csv --out @dir/frames --frames 3",
                "'--frames'"},
        // plot: --csv, --columns, --out, --x, --title, --log, --width, --height
        BadCall{"PlotMissingColumns", "plot --csv @csv --out @dir/p.png", "'--columns'"},
        BadCall{"PlotMissingOut", "plot --csv @csv --columns q1", "'--out'"},
        BadCall{"PlotMissingCsv", "plot --columns q1 --out @dir/p.png", "'--csv'"},
        BadCall{"PlotTextColumn", "plot --csv @csv --columns phase --out @dir/old.png",
                "column 'phase': 'single1' is not a finite number"},
        BadCall{"PlotTextX", "plot --csv @csv --columns q1 --x phase --out @dir/old.png",
                "column 'phase': 'single1' is not a finite number"},
        BadCall{"PlotCsvEmpty", "plot --csv @case --columns q1 --out @dir/p.png", "@case: is empty",
                ""},
        BadCall{"PlotCsvFolder", "plot --csv @dir --columns q1 --out @dir/p.png",
                "@dir: is a folder, not a file"},
        BadCall{"PlotOutIsAFolder", "plot --csv @csv --columns q1 --out @dir/frames",
                "--out: '@dir/frames' does not end in .png (it is a PNG)"},
        BadCall{"PlotOutJpeg", "plot --csv @csv --columns q1 --out @dir/x.jpg",
                "--out: '@dir/x.jpg' does not end in .png (it is a PNG)"},
        BadCall{"PlotRowsOutOfOrder", "plot --csv @case --columns q1 --out @dir/p.png",
                "@case: line 4: column 't': 0.1 is not greater than 0.2 on line 3 (rows out of "
                "order)",
                kRowsOutOfOrder},
        BadCall{"PlotRowsOutOfOrderAgainstAnotherX",
                "plot --csv @case --columns q1 --x x --out @dir/p.png",
                "@case: line 4: column 't': 0.1 is not greater than 0.2", kRowsOutOfOrder},
        BadCall{"PlotHeaderOnly", "plot --csv @case --columns q1 --out @dir/p.png",
                "@case: has no rows, only the header", kHeaderOnly},
        BadCall{"PlotBomOnly", "plot --csv @case --columns q1 --out @dir/p.png", "@case: is empty",
                "\xEF\xBB\xBF"},
        BadCall{"PlotOutInMissingFolder", "plot --csv @csv --columns q1 --out @nodir/p.png",
                "@nodir/p.png: cannot be written (No such file or directory)"},
        BadCall{"PlotLogWithValue", "plot --csv @csv --columns q1 --out @dir/p.png --log=yes",
                "'--log'"},
        BadCall{"PlotWidthNaN", "plot --csv @csv --columns q1 --out @dir/old.png --width nan",
                "--width: 'nan' is not finite"},
        BadCall{"PlotHeightFraction", "plot --csv @csv --columns q1 --out @dir/p.png --height 0.5",
                "--height: '0.5' is not a whole number"},
        BadCall{"PlotUnknownOption", "plot --csv @csv --columns q1 --out @dir/p.png --logx",
                "'--logx'"},
        // compare: --scenario, --duration, --q0, --qd0, the Box2D counts, --csv, --json, --robot
        BadCall{"CompareUnknownScenario", "compare --scenario hop --csv @dir/x.csv",
                "--scenario: 'hop' is neither a comparison (flight, standing, step, walk, jump, "
                "run, slope, stairs) "
                "nor a readable scenario file"},
        BadCall{"CompareTorso", "compare --scenario torso --csv @dir/x.csv",
                "--scenario: torso: a torso scenario has no legs to compare (use flight, standing "
                "or a gait)"},
        BadCall{"CompareMissingScenario", "compare --duration 1",
                "compare: the option '--scenario' is required but missing"},
        BadCall{"CompareScenarioField", "compare --scenario @case --json @dir/old.json",
                "@case: steps: must be from 1 to 1000 (got 0)", R"({"kind": "walk", "steps": 0})"},
        BadCall{"CompareZeroDuration", "compare --scenario flight --duration 0",
                "--duration: must be from 0.001 to 100 s, got 0"},
        BadCall{"CompareLongDuration", "compare --scenario flight --duration 101",
                "--duration: must be from 0.001 to 100 s, got 101"},
        BadCall{"CompareDurationPastThePlan", "compare --scenario walk --duration 9",
                "--duration: 9 s is longer than the plan (5.3 s)"},
        BadCall{"CompareDurationNaN", "compare --scenario flight --duration nan",
                "--duration: 'nan' is not finite"},
        BadCall{"CompareQ0Count", "compare --scenario flight --q0 1,2",
                "--q0: expected 9 comma-separated values, got 2"},
        BadCall{"CompareQ0Gait", "compare --scenario step --q0 0,1,0,0,0,0,0,0,0",
                "--q0: applies to flight and standing only (a gait starts from its plan)"},
        BadCall{"CompareQd0Count", "compare --scenario standing --qd0 1,2,3",
                "--qd0: expected 9 comma-separated values, got 3"},
        BadCall{"CompareQd0Gait", "compare --scenario walk --qd0 0,0,0,0,0,0,0,0,0",
                "--qd0: applies to flight and standing only"},
        BadCall{"CompareZeroSubsteps", "compare --scenario flight --substeps 0 --csv @dir/x.csv",
                "--substeps: must be from 1 to 1000, got 0"},
        BadCall{"CompareSubstepsText", "compare --scenario flight --substeps many", "'--substeps'"},
        BadCall{"CompareVelocityIterationsZero",
                "compare --scenario flight --velocity-iterations 0",
                "--velocity-iterations: must be from 1 to 10000, got 0"},
        BadCall{"ComparePositionIterationsTooMany",
                "compare --scenario flight --position-iterations 10001",
                "--position-iterations: must be from 1 to 10000, got 10001"},
        BadCall{"CompareWeldIterationsFraction",
                "compare --scenario flight --weld-velocity-iterations 2.5",
                "'--weld-velocity-iterations'"},
        BadCall{"CompareJsonInMissingFolder",
                "compare --scenario flight --duration 0.01 --csv @dir/x.csv --json @nodir/x.json",
                "@nodir/x.json: cannot be written"},
        BadCall{"CompareJsonUnderAFile",
                "compare --scenario flight --duration 0.01 --json @file/x.json",
                "@file/x.json: cannot be written"},
        BadCall{"CompareCsvInMissingFolder",
                "compare --scenario flight --duration 0.01 --csv @nodir/x.csv --json @dir/x.json",
                "@nodir/x.csv: cannot be written"},
        BadCall{"CompareRobotField", "compare --scenario flight --robot @case --csv @dir/old.csv",
                "@case: torso.com", kBadRobot},
        BadCall{"CompareEmptyJson", "compare --scenario step --json ''",
                "biped9: --json: is empty, not a file or folder name\n"},
        BadCall{"CompareEmptyCsv", "compare --scenario step --csv ''",
                "biped9: --csv: is empty, not a file or folder name\n"},
        BadCall{"CompareUnknownOption", "compare --scenario flight --solver ode", "'--solver'"},
        BadCall{"CompareUnknownEngine", "compare --scenario flight --engine ode",
                "biped9: --engine: must be box2d or mujoco, got 'ode'\n"},
        // report: --scenario, --robot, --out, --baseline, --width, --height, --fps (each with
        // an earlier report in r/ that must stay as it was)
        BadCall{"ReportScenarioField", "report --scenario @case --out @dir/r",
                "@case: crouch_height = 1.2: must be below stand_height",
                R"({"kind": "jump", "crouch_height": 1.2})"},
        BadCall{"ReportLongName", "report --scenario @case --out @dir/r",
                "@case: name: must be at most 64 characters (got 300)", kLongName.c_str()},
        BadCall{"ReportHiddenName", "report --scenario @case --out @dir/r",
                "@case: name: must not start with '.'", R"({"kind": "flight", "name": ".hidden"})"},
        BadCall{"ReportFileDurationPastThePlan", "report --scenario @case --out @dir/r",
                "@case: duration: 9 s is longer than the plan (5.3 s)",
                R"({"kind": "walk", "duration": 9})"},
        BadCall{"ReportWidthBelowItsRange", "report --scenario torso --width 63 --out @dir/r",
                "--width: '63' is not a whole number from 64 to 4096"},
        BadCall{"ReportHeightAboveItsRange", "report --scenario torso --height 4097 --out @dir/r",
                "--height: '4097' is not a whole number from 64 to 4096"},
        BadCall{"ReportScenarioTruncated", "report --scenario torso @case --out @dir/r",
                "@case: kind: malformed JSON", R"({"kind": "wal)"},
        BadCall{"ReportScenarioWithoutValue", "report --out @dir/r --scenario", "'--scenario'"},
        BadCall{"ReportEmptyOut", "report --scenario torso --out ''",
                "biped9: --out: is empty, not a file or folder name\n"},
        BadCall{"ReportEmptyBaseline", "report --scenario torso --out @dir/r --baseline ''",
                "biped9: --baseline: is empty, not a file or folder name\n"},
        BadCall{"ReportRobotField", "report --scenario torso --robot @case --out @dir/r",
                "@case: torso.com", kBadRobot},
        BadCall{"ReportRobotMissing", "report --scenario torso --robot @nodir/r.json --out @dir/r",
                "@nodir/r.json: cannot be read"},
        BadCall{"ReportBaselineMissing", "report --scenario torso --baseline @nodir --out @dir/r",
                "@nodir: is not a folder (a baseline is an earlier report's)"},
        BadCall{"ReportBaselineIsAFile", "report --scenario torso --baseline @file --out @dir/r",
                "@file: is not a folder"},
        BadCall{"ReportWidthText", "report --scenario torso --width wide --out @dir/r",
                "--width: 'wide' is not a number"},
        BadCall{"ReportHeightFraction", "report --scenario torso --height 100.5 --out @dir/r",
                "--height: '100.5' is not a whole number"},
        BadCall{"ReportFpsNaN", "report --scenario torso --fps nan --out @dir/r",
                "--fps: 'nan' is not finite"},
        BadCall{"ReportFpsOverflow", "report --scenario torso --fps 1e999 --out @dir/r",
                "--fps: '1e999' is out of range"},
        BadCall{"ReportFpsTooHigh", "report --scenario torso --fps 241 --out @dir/r",
                "--fps: must be above 0 and at most 240, got 241"},
        BadCall{"ReportUnknownOption", "report --scenario torso --out @dir/r --frames 3",
                "'--frames'"},
        BadCall{"ReportQuietAndVerbose", "report --scenario torso --out @dir/r --quiet --verbose",
                "--quiet and --verbose: one or the other, not both"}),
    [](const auto& info) { return std::string(info.param.name); });

// BIPED9_GL other than a built-in backend's name, for a command that draws and one that does not.
INSTANTIATE_TEST_SUITE_P(
    GlBackendVariable, BadInput,
    ::testing::Values(
        BadCall{"RenderWithUnknownBackend", "render --csv @csv --out @dir/frames",
                "biped9: BIPED9_GL = 'glx': not an OpenGL backend of this build, one of ", nullptr,
                2, "BIPED9_GL=glx"},
        BadCall{"ReportWithUpperCaseName",
                "report --scenario torso --out @dir/r --width 64 --height 64",
                "biped9: BIPED9_GL = 'EGL': not an OpenGL backend of this build", nullptr, 2,
                "BIPED9_GL=EGL"},
        BadCall{"SimulateWithUnknownBackend", "simulate --scenario walk --csv @dir/old.csv",
                "BIPED9_GL = 'none'", nullptr, 2, "BIPED9_GL=none"}),
    [](const auto& info) { return std::string(info.param.name); });

// Not the input but the environment: no OpenGL 4 context, no font. Exit status 3, one line.
INSTANTIATE_TEST_SUITE_P(
    EnvironmentFailure, BadInput,
    ::testing::Values(
        BadCall{"PlotWithoutFont", "plot --csv @csv --columns q1 --out @dir/old.png",
                "biped9: plot: BIPED9_FONT=@nodir/font.ttf: no such font file; nothing written",
                nullptr, 3, "BIPED9_FONT=@nodir/font.ttf"},
        BadCall{"RenderWithoutOpenGl4", "render --csv @csv --out @dir/new-frames",
                "biped9: render: @gl: cannot create an OpenGL 4.0 core-profile context; nothing "
                "written",
                nullptr, 3, "MESA_GL_VERSION_OVERRIDE=2.1"},
        BadCall{"ReportWithoutOpenGl4",
                "report --scenario torso --out @dir/new-report --width 64 --height 64",
                "biped9: report: @gl: cannot create an OpenGL 4.0 core-profile context; "
                "nothing written",
                nullptr, 3, "MESA_GL_VERSION_OVERRIDE=2.1"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace biped9
