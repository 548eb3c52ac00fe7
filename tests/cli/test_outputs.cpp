// Every command that writes a folder (report, sweep, merge, render's frames), pointed where users
// point it (io::OutputFolder's rule): a folder holding the user's files, one holding the
// command's own input, the folder the user stands in, each refused by name (exit 2) with every
// byte as it was; interrupted (SIGINT, SIGTERM) while its output is made, exit 130 with the
// previous output and everything beside it as they were; two processes writing one folder at
// once, both exit 0 and the folder holds one whole output, the same bytes as a run alone. And
// simulate, whose --csv may not be its own scenario or robot file however it is named, and
// which, interrupted while it writes, leaves the previous file and no part; compare and plot,
// interrupted, write nothing.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>

#include <filesystem>
#include <functional>
#include <map>
#include <thread>

#include "cli_support.hpp"
#include "support/background_command.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace biped9::outputs {
namespace {

namespace fs = std::filesystem;
using test::kExe;
using test::run_command;
using test::slurp;

// Every file below DIR (relative path → bytes; folders as "(folder)").
std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir))
    files[fs::relative(e.path(), dir).string()] =
        e.is_regular_file() ? slurp(e.path()) : std::string("(folder)");
  return files;
}

// Beside the call's folder D (so that it is not in D's tree): where a started command's stderr
// goes.
fs::path err_file(const test::TempDir& d) {
  return d.path().parent_path() / (d.path().filename().string() + ".err");
}

// COMMAND (started as PID, its stderr in ERR) sent SIGNAL: exit 130 and its one line.
void expect_interrupted(pid_t pid, int signal, const fs::path& err, const std::string& command) {
  ::kill(pid, signal);
  EXPECT_EQ(test::exit_status(pid), 130) << command << " " << signal;
  EXPECT_EQ(slurp(err), "biped9: " + command + ": interrupted; nothing written\n");
}

// A command that writes a folder: its arguments, given the folder that holds its inputs and
// --out, and its inputs (made in that folder by make_inputs).
struct FolderCommand {
  std::string name;
  std::function<std::string(const fs::path& in, const fs::path& out)> args;
};

const std::vector<FolderCommand>& folder_commands() {
  static const std::vector<FolderCommand> commands = {
      {"report",
       [](const fs::path& in, const fs::path& out) {
         return "report --quiet --scenario " + (in / "step.json").string() + " --out " +
                out.string() + " --width 64 --height 64 --fps 2";
       }},
      {"sweep",
       [](const fs::path& in, const fs::path& out) {
         return "sweep --quiet " + (in / "s.json").string() + " --out " + out.string();
       }},
      {"merge",
       [](const fs::path& in, const fs::path& out) {
         return "merge --quiet " + (in / "shard").string() + " --out " + out.string();
       }},
      {"render",
       [](const fs::path& in, const fs::path& out) {
         return "render --csv " + (in / "step.csv").string() + " --out " + out.string() +
                " --width 32 --height 18 --fps 5";
       }},
  };
  return commands;
}

// The inputs of every command in IN: step.json (the built-in step), s.json (a sweep of two
// variants of it), shard (that sweep's folder), step.csv (its run).
void make_inputs(const fs::path& in) {
  fs::create_directories(in);
  fs::copy_file(fs::path(BIPED9_ASSETS) / "scenarios" / "step.json", in / "step.json");
  std::ofstream(in / "s.json")
      << R"({"name": "o", "scenario": "step", "vary": {"scenario.mu": {"values": [0.6, 0.8]}}})";
  for (const std::string& c :
       {"sweep --quiet " + (in / "s.json").string() + " --out " + (in / "shard").string(),
        "simulate --scenario step --csv " + (in / "step.csv").string()})
    ASSERT_EQ(run_command(kExe + " " + c).status, 0) << c;
}

// One line, exit 2, naming --out and saying WHY; nothing below the test's folder changed.
void expect_refused(const test::TempDir& d, const std::string& command, const std::string& why) {
  const auto before = tree(d.path());
  const auto r = run_command(command);
  EXPECT_EQ(r.status, 2) << command;
  EXPECT_EQ(r.err.rfind("biped9: --out: ", 0), 0u) << command << ": " << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_NE(r.err.find(why), std::string::npos) << command << ": " << r.err;
  EXPECT_EQ(tree(d.path()), before) << command;
}

TEST(FolderOutputs, AFolderHoldingTheUsersFilesIsRefused) {
  for (const FolderCommand& c : folder_commands()) {
    test::TempDir d;
    make_inputs(d.path() / "in");
    fs::create_directories(d.path() / "src" / "notes");
    d.file("src/notes/todo.txt", "mine");
    expect_refused(d, kExe + " " + c.args(d.path() / "in", d.path() / "src"),
                   "holds files that biped9 did not write");
  }
}

TEST(FolderOutputs, AFolderHoldingItsOwnInputIsRefused) {
  for (const FolderCommand& c : folder_commands()) {
    test::TempDir d;
    make_inputs(d.path() / "src");
    expect_refused(d, kExe + " " + c.args(d.path() / "src", d.path() / "src"),
                   "holds " + d.path().string() + "/src/");
  }
}

TEST(FolderOutputs, TheFolderItRunsInIsRefusedHoweverItIsNamed) {
  for (const FolderCommand& c : folder_commands()) {
    test::TempDir d;
    make_inputs(d.path() / "in");
    fs::create_directory(d.path() / "inner");
    for (const std::string& out :
         {std::string("../inner"), std::string(".././inner/"), d.path().string() + "/inner"})
      expect_refused(d,
                     "cd " + (d.path() / "inner").string() + " && " + kExe + " " +
                         c.args(d.path() / "in", out),
                     "holds the working folder");
  }
}

// Two at once into the same folder, none there before: both succeed and the folder is one whole
// output with the bytes of a run alone (SOURCE_DATE_EPOCH fixes the date the pages carry);
// nothing else is left beside it.
TEST(FolderOutputs, TwoProcessesWritingOneFolderLeaveOneWholeOutput) {
  for (const FolderCommand& c : folder_commands()) {
    test::TempDir d;
    make_inputs(d.path() / "in");
    const std::string env = "SOURCE_DATE_EPOCH=0 ";
    ASSERT_EQ(run_command(env + kExe + " " + c.args(d.path() / "in", d.path() / "alone")).status,
              0);
    const std::string both =
        env + kExe + " " + c.args(d.path() / "in", d.path() / "o") + " >/dev/null";
    const auto r = run_command("(" + both + " & p=$!; " + both + " & q=$!; wait $p; a=$?; " +
                               "wait $q; echo $a $?)");
    EXPECT_EQ(r.out, "0 0\n") << c.name << ": " << r.err;
    EXPECT_EQ(tree(d.path() / "o"), tree(d.path() / "alone")) << c.name;
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(d.path())) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"alone", "in", "o"})) << c.name;
  }
}

// SIGINT and SIGTERM while the report's output is made (its temporary folder holds its
// frames' folder): exit 130, one line, the previous report and everything beside it as they were.
// The walk's 30 frames a second at 640x360 take far longer than the wait.
TEST(FolderOutputs, AnInterruptedReportLeavesThePreviousOneAsItWas) {
  for (const int signal : {SIGINT, SIGTERM}) {
    test::TempDir d;
    make_inputs(d.path() / "in");
    const fs::path out = d.path() / "r";
    ASSERT_EQ(run_command(kExe + " " + folder_commands()[0].args(d.path() / "in", out)).status, 0);
    const auto before = tree(d.path());
    const fs::path err = err_file(d);
    const pid_t pid =
        test::start_command(kExe + " report --quiet --scenario walk --out " + out.string(), err);
    ASSERT_TRUE(test::appears_in(d.path(), ".r.tmp-", "frames"));
    expect_interrupted(pid, signal, err, "report");
    fs::remove(err);
    EXPECT_EQ(tree(d.path()), before) << signal;
  }
}

// --csv naming the scenario or robot file, however spelled: refused naming both options, the
// file unchanged.
TEST(FileOutputs, SimulateRefusesToWriteItsOwnInput) {
  test::TempDir d;
  make_inputs(d.path());
  fs::copy_file(fs::path(BIPED9_ASSETS) / "robots" / "table2.json", d.path() / "robot.json");
  fs::create_symlink(d.path() / "step.json", d.path() / "link.json");
  fs::create_hard_link(d.path() / "step.json", d.path() / "hard.json");
  const std::string run = "cd " + d.path().string() + " && " + kExe + " simulate ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--scenario step.json --csv step.json", "which --scenario reads"},
      {"--scenario step.json --csv ./sub/../step.json", "which --scenario reads"},
      {"--scenario link.json --csv step.json", "which --scenario reads"},
      {"--scenario step.json --csv link.json", "which --scenario reads"},
      {"--scenario hard.json --csv step.json", "which --scenario reads"},
      {"--scenario step --robot robot.json --csv robot.json", "which --robot reads"},
  };
  fs::create_directory(d.path() / "sub");
  const auto before = tree(d.path());
  for (const auto& [args, why] : cases) {
    const auto r = run_command(run + args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(r.err.rfind("biped9: --csv: ", 0), 0u) << args << ": " << r.err;
    EXPECT_NE(r.err.find(why), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(r.out, "");
  }
  EXPECT_EQ(tree(d.path()), before);
}

// SIGINT and SIGTERM once simulate writes its CSV (the part file exists): exit 130, one line, the
// previous file as it was and no part. A 48 s walk at 0.1 ms rows is 480 001 rows, far more
// than the wait.
TEST(FileOutputs, AnInterruptedSimulateLeavesThePreviousFileAndNoPart) {
  for (const int signal : {SIGINT, SIGTERM}) {
    test::TempDir d;
    d.file("long.json", R"({"kind": "walk", "steps": 60})");
    d.file("s.csv", "previous");
    const auto before = tree(d.path());
    const fs::path err = err_file(d);
    const pid_t pid =
        test::start_command(kExe + " simulate --scenario " + (d.path() / "long.json").string() +
                                " --csv " + (d.path() / "s.csv").string() + " --output-dt 1e-4",
                            err);
    ASSERT_TRUE(test::appears(d.path() / "s.csv.part"));
    expect_interrupted(pid, signal, err, "simulate");
    fs::remove(err);
    EXPECT_EQ(tree(d.path()), before) << signal;
  }
}

// compare and plot interrupted (SIGINT, SIGTERM) before they write: exit 130, one line, no file.
// compare's 100 s flight takes seconds, far more than the wait; plot reads its CSV from a FIFO
// that the test fills only after the signal.
TEST(FileOutputs, AnInterruptedCompareOrPlotWritesNothing) {
  for (const int signal : {SIGINT, SIGTERM}) {
    test::TempDir d;
    const auto before = tree(d.path());
    const fs::path err = err_file(d);
    const pid_t compare = test::start_command(
        kExe + " compare --scenario flight --duration 100 --csv " + (d.path() / "c.csv").string() +
            " --json " + (d.path() / "c.json").string(),
        err);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    expect_interrupted(compare, signal, err, "compare");
    EXPECT_EQ(tree(d.path()), before) << signal;

    const fs::path fifo = d.path() / "in.csv";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const pid_t plot =
        test::start_command(kExe + " plot --csv " + fifo.string() + " --columns y --out " +
                                (d.path() / "p.png").string(),
                            err);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // plot waits in the FIFO
    ::kill(plot, signal);
    std::ofstream(fifo) << "t,y\n0,1\n1,2\n";
    EXPECT_EQ(test::exit_status(plot), 130);
    EXPECT_EQ(slurp(err), "biped9: plot: interrupted; nothing written\n");
    fs::remove(err);
    fs::remove(fifo);
    EXPECT_EQ(tree(d.path()), before) << signal;
  }
}

}  // namespace
}  // namespace biped9::outputs
