// `biped9 report` on small inputs: a failing check gives exit 1 with the failure in index.html,
// summary.json and junit.xml and a whole report; bad input gives exit 2 and leaves an existing
// report byte for byte untouched; --baseline shows deltas and changed images; the same inputs
// give the same bytes.
#include <gtest/gtest.h>

#include <map>

#include "cli_support.hpp"
#include "report_checks.hpp"
#include "support/number_after.hpp"
#include "support/temp_dir.hpp"

namespace biped9 {
namespace {

namespace fs = std::filesystem;
using test::run_command;
using test::slurp;

using test::kExe;
const std::string kSmall = " --width 96 --height 64 --fps 4";  // frames cost little here

// Every file under dir with its bytes.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = slurp(e.path());
  return out;
}

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// A report written once for the tests of a suite (ctest runs such a suite as one test,
// tests/cli/CMakeLists.txt): the command's result and what it wrote under dir/r.
struct SharedReport {
  test::TempDir dir;
  fs::path out = dir.path() / "r";
  test::CommandResult result;
  nlohmann::json summary;
  std::string html;  // index.html
  std::vector<test::JUnitCase> junit;

  // `scenarios` maps each scenario file's name in dir to its text; `extra` follows them on the
  // command line.
  SharedReport(const std::vector<std::pair<std::string, std::string>>& scenarios,
               const std::string& extra) {
    std::string args;
    for (const auto& [name, text] : scenarios) {
      args += ' ';  // appended, not " " + …: GCC 12 misreads that as -Wrestrict
      args += dir.file(name, text);
    }
    result =
        run_command(kExe + " report --scenario" + args + extra + " --out " + out.string() + kSmall);
    if (!fs::is_regular_file(out / "summary.json")) return;
    summary = test::read_summary(out);
    html = slurp(out / "index.html");
    junit = test::read_junit(out);
  }
};

// Two steps of the walk on ice (the planned forces leave the friction cone) beside the torso.
class CmdReportFailingCheck : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(report_->summary.is_object()) << report_->result.err; }
  static void SetUpTestSuite() {
    report_ = new SharedReport(
        {{"icy.json", R"({"kind": "walk", "name": "icy-walk", "steps": 2, "mu": 0.05})"}},
        " torso");
  }
  static void TearDownTestSuite() {
    delete report_;
    report_ = nullptr;
  }
  static constexpr const char* kCheck = "friction cone |fx| - mu fy, worst";
  static SharedReport* report_;
};
SharedReport* CmdReportFailingCheck::report_ = nullptr;

TEST_F(CmdReportFailingCheck, ExitsWith1NamingTheFailedCheck) {
  const test::CommandResult& r = report_->result;
  ASSERT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find(std::string("FAILED icy-walk: ") + kCheck), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("report: FAIL"), std::string::npos) << r.out;
}

TEST_F(CmdReportFailingCheck, SummaryFailsTheScenarioAndItsCheckAlone) {
  const nlohmann::json& summary = report_->summary;
  EXPECT_EQ(summary["verdict"], "fail");
  const auto& walk = summary["scenarios"][0];
  EXPECT_EQ(walk["name"], "icy-walk");
  EXPECT_EQ(walk["verdict"], "fail");
  EXPECT_EQ(summary["scenarios"][1]["verdict"], "pass");
  std::string failed;
  for (const auto& c : walk["results"])
    if (c["verdict"] == "fail") failed += c["name"].get<std::string>() + ";";
  EXPECT_NE(failed.find(kCheck), std::string::npos) << failed;
  EXPECT_GE(summary["checks"]["failed"].get<int>(), 1);
}

// Every failure of summary.json a <failure> of junit.xml, the friction cone's with its force.
TEST_F(CmdReportFailingCheck, JUnitHasEachFailureWithItsMeasure) {
  bool in_junit = false;
  std::size_t junit_failures = 0;
  for (const test::JUnitCase& k : report_->junit) {
    if (k.verdict != "fail") continue;
    ++junit_failures;
    EXPECT_EQ(k.suite, "icy-walk");
    if (k.name == kCheck) {
      in_junit = true;
      EXPECT_NE(k.message.find(" N > "), std::string::npos) << k.message;
    }
  }
  EXPECT_TRUE(in_junit);
  EXPECT_EQ(junit_failures, report_->summary["checks"]["failed"].get<std::size_t>());
}

// summary.md: FAIL, the same counts and failed checks as summary.json; the check's name has
// pipes, escaped so that the row keeps its five cells.
TEST_F(CmdReportFailingCheck, SummaryMarkdownAgreesAndEscapesTheCheckName) {
  test::expect_markdown_agrees_with_summary(report_->out);
  const std::string md = slurp(report_->out / "summary.md");
  EXPECT_EQ(md.rfind("## biped9 report: FAIL — ", 0), 0u) << md;
  EXPECT_NE(
      md.find("| [icy-walk](index.html#s-icy-walk) | friction cone \\|fx\\| - mu fy, worst |"),
      std::string::npos)
      << md;
}

// The page: FAIL at the top, the failure listed before any scenario section.
TEST_F(CmdReportFailingCheck, PageListsTheFailureBeforeTheScenarios) {
  const std::string& html = report_->html;
  const std::size_t verdict = html.find("FAIL · "), failures = html.find("id=\"failures\"");
  ASSERT_NE(verdict, std::string::npos);
  ASSERT_NE(failures, std::string::npos);
  EXPECT_LT(verdict, failures);
  EXPECT_LT(html.find(kCheck, failures), html.find("class=\"scenario\""));
}

// A whole report, nothing left beside it.
TEST_F(CmdReportFailingCheck, IsWholeWithNothingBesideIt) {
  for (const char* f : {"index.html", "summary.json", "junit.xml", "summary.md",
                        "data/icy-walk.csv.gz", "data/icy-walk_box2d.csv.gz", "data/torso.csv.gz",
                        "frames/icy-walk/frame_00000.webp", "frames/torso/frame_00000.webp"})
    EXPECT_TRUE(fs::is_regular_file(report_->out / f)) << f;
  EXPECT_EQ(listing(report_->dir.path()), (std::vector<std::string>{"icy.json", "r"}));
}

// Runs that stop early through their scenario files alone: a step in a seventh of its time (the
// controller saturates), one that saturates before its first 1 ms sample (nothing for Box2D to
// compare, still a failed run), a flight whose RK4 steps of 0.2 s blow up (its velocities pass
// 1e6 at the first step); the healthy torso beside them.
class CmdReportStoppedRuns : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(report_->summary.is_object()) << report_->result.err; }
  static void SetUpTestSuite() {
    report_ = new SharedReport(
        {{"rushed.json", R"({"kind": "step", "name": "rushed-step", "step_time": 0.1})"},
         {"stalled.json", R"({"kind": "step", "name": "stalled-step", "step_time": 0.05})"},
         {"wild.json", R"({"kind": "flight", "name": "wild-flight",
            "qd0": [10, 98, 6, 20, -20, 10, -20, 10, 6],
            "integrator": {"method": "rk4", "dt": 0.2}})"}},
        " torso");
  }
  static void TearDownTestSuite() {
    delete report_;
    report_ = nullptr;
  }
  // The stopped runs' entries in summary.json.
  static std::vector<nlohmann::json> stopped() {
    std::vector<nlohmann::json> out;
    for (const auto& s : report_->summary["scenarios"])
      if (s["name"] != "torso") out.push_back(s);
    return out;
  }
  static SharedReport* report_;
};
SharedReport* CmdReportStoppedRuns::report_ = nullptr;

TEST_F(CmdReportStoppedRuns, ExitWith1AndAFailedReport) {
  ASSERT_EQ(report_->result.status, 1) << report_->result.err;
  EXPECT_EQ(report_->summary["verdict"], "fail");
  const std::vector<nlohmann::json> runs = stopped();
  ASSERT_EQ(runs.size(), 3u);
  for (const auto& s : runs) EXPECT_EQ(s["verdict"], "fail") << s["name"];
}

// Each cause, and the number in it: the torque limit (N·m) or the state limit.
TEST_F(CmdReportStoppedRuns, EachCauseNamesItsLimit) {
  const std::map<std::string, std::pair<std::string, double>> causes = {
      {"rushed-step", {"the controller saturated (|tau| > ", 5000.0}},
      {"stalled-step", {"the controller saturated (|tau| > ", 5000.0}},
      {"wild-flight", {"the state diverged (a coordinate or velocity beyond ", 1e6}}};
  for (const auto& s : stopped()) {
    const std::string name = s["name"], failure = s["failure"];
    SCOPED_TRACE(name);
    const auto& [cause, limit] = causes.at(name);
    EXPECT_EQ(failure.rfind(cause, 0), 0u) << failure;
    EXPECT_EQ(test::number_after(failure, cause), limit) << failure;
  }
}

// The time of the stop is where the run ends, before its planned end: the wild flight's first
// RK4 step (0.2 s), the stalled step's first millisecond.
TEST_F(CmdReportStoppedRuns, EachEndsAtTheTimeOfItsStop) {
  for (const auto& s : stopped()) {
    const std::string name = s["name"], failure = s["failure"];
    SCOPED_TRACE(name);
    const double t_stop = test::number_after(failure, " at t = ");
    EXPECT_NEAR(s["duration"].get<double>(), t_stop, 5e-7);
    if (name == "wild-flight") {
      EXPECT_NEAR(t_stop, 0.2, 5e-7);
    }
    EXPECT_LT(t_stop, name == "wild-flight" ? 1.0 : name == "stalled-step" ? 1e-3 : 0.1);
  }
}

// "run completed" fails with the cause as its detail, on stderr, in summary.json and junit.xml.
TEST_F(CmdReportStoppedRuns, RunCompletedFailsWithTheCauseEverywhere) {
  for (const auto& s : stopped()) {
    const std::string name = s["name"], failure = s["failure"];
    SCOPED_TRACE(name);
    EXPECT_NE(
        report_->result.err.find("FAILED " + name + ": run completed: 0 < 1 (" + failure + ")"),
        std::string::npos)
        << report_->result.err;
    bool checked = false;
    for (const auto& c : s["results"])
      if (c["name"] == "run completed") {
        checked = true;
        EXPECT_EQ(c["verdict"], "fail");
        EXPECT_EQ(c["detail"], failure);
      }
    EXPECT_TRUE(checked);
    const std::vector<test::JUnitCase>& junit = report_->junit;
    const auto in_junit = std::find_if(junit.begin(), junit.end(), [&](const test::JUnitCase& k) {
      return k.suite == name && k.name == "run completed";
    });
    ASSERT_NE(in_junit, junit.end());
    EXPECT_EQ(in_junit->verdict, "fail");
    EXPECT_NE(in_junit->message.find(failure), std::string::npos) << in_junit->message;
  }
}

// Each scenario's section of the page says that its simulation stopped early, and why.
TEST_F(CmdReportStoppedRuns, PageNotesEachStopInItsSection) {
  const std::string html = test::unescape_markup(report_->html);
  for (const auto& s : stopped()) {
    const std::string name = s["name"], failure = s["failure"];
    SCOPED_TRACE(name);
    const std::size_t section = html.find("<section class=\"scenario\" id=\"s-" + name + "\"");
    ASSERT_NE(section, std::string::npos);
    const std::size_t note =
        html.find("<p class=\"failure-note\">The simulation stopped early: " + failure + "</p>");
    EXPECT_GT(note, section);
    EXPECT_LT(note, html.find("<section", section + 1));
  }
}

// The torso beside them: its section, every check passing, all its frames.
TEST_F(CmdReportStoppedRuns, TheTorsoBesideThemPassesWithAllItsFrames) {
  const auto& torso = report_->summary["scenarios"][3];
  ASSERT_EQ(torso["name"], "torso");
  EXPECT_EQ(torso["verdict"], "pass");
  EXPECT_EQ(torso["failure"], "");
  EXPECT_EQ(torso["checks"]["failed"], 0);
  EXPECT_GE(torso["checks"]["passed"].get<int>(), 3);
  EXPECT_NE(report_->html.find("<section class=\"scenario\" id=\"s-torso\""), std::string::npos);
  EXPECT_EQ(torso["files"]["frames"]["frames"], 21);  // 0, 0.25, …, 5 s
  for (int k = 0; k < 21; ++k) {
    char frame[32];
    std::snprintf(frame, sizeof frame, "frames/torso/frame_%05d.webp", k);
    EXPECT_EQ(slurp(report_->out / frame).substr(8, 4), "WEBP") << frame;
  }
}

// Whole: every link of the page resolves, nothing left beside the report.
TEST_F(CmdReportStoppedRuns, IsWholeWithNothingBesideIt) {
  for (const std::string& link : test::page_links(report_->out))
    EXPECT_TRUE(link.rfind("#", 0) == 0 || fs::is_regular_file(report_->out / link)) << link;
  EXPECT_EQ(listing(report_->dir.path()),
            (std::vector<std::string>{"r", "rushed.json", "stalled.json", "wild.json"}));
}

// junit.xml of a failing report (a failed run with its Box2D checks not applicable: <failure>
// and <skipped> in it) against the xUnit plugin's JUnit schema.
TEST(CmdReportJUnitSchema, AFailingReportValidatesAgainstTheXunitPluginSchema) {
  const std::string xsd = test::junit_schema();
  if (xsd.empty()) GTEST_SKIP() << test::kNoJUnitSchema;
  test::TempDir dir;
  const std::string stalled =
      dir.file("stalled.json", R"({"kind": "step", "name": "stalled-step", "step_time": 0.05})");
  const std::string torso = dir.file("short.json", R"({"kind": "torso", "duration": 0.5})");
  const fs::path out = dir.path() / "r";
  const auto r = run_command(kExe + " report --scenario " + stalled + " " + torso + " --out " +
                             out.string() + kSmall);
  ASSERT_EQ(r.status, 1) << r.err;
  const nlohmann::json summary = test::read_summary(out);
  ASSERT_GE(summary["checks"]["failed"].get<int>(), 1);
  ASSERT_GE(summary["checks"]["not_applicable"].get<int>(), 1);
  test::expect_junit_validates(out, xsd);
  test::expect_markdown_agrees_with_summary(out);
}

// --quiet: nothing at all on a passing report (no progress, no verdict line); the report is
// written. --verbose: after the verdict line, a row of wall seconds per scenario and their sum,
// a column per stage; every stage but the encoding (which overlaps the frames) runs on the
// scenario's own thread, one after the other.
TEST(CmdReport, QuietPrintsNothingAndVerboseTheTimeOfEachStage) {
  test::TempDir dir;
  const std::string torso = dir.file("short.json", R"({"kind": "torso", "duration": 0.5})");
  const std::string args = kExe + " report --scenario " + torso + " flight" + kSmall + " --out ";
  const auto quiet = run_command(args + (dir.path() / "q").string() + " --quiet");
  EXPECT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_EQ(quiet.out, "");
  EXPECT_EQ(quiet.err, "");
  EXPECT_EQ(test::read_summary(dir.path() / "q")["verdict"], "pass");

  const auto verbose = run_command(args + (dir.path() / "v").string() + " --verbose");
  ASSERT_EQ(verbose.status, 0) << verbose.err;
  std::vector<std::string> lines;
  for (std::size_t pos = 0; pos < verbose.out.size();) {
    const std::size_t end = verbose.out.find('\n', pos);
    lines.push_back(verbose.out.substr(pos, end - pos));
    pos = end + 1;
  }
  ASSERT_EQ(lines.size(), 9u) << verbose.out;
  EXPECT_EQ(lines[0].rfind("report: PASS, ", 0), 0u) << lines[0];
  EXPECT_EQ(lines[1],
            "stage times, wall seconds (scenarios run two at a time, each encoding its frames on "
            "a second thread while it renders them):");
  const std::vector<std::string> stages = {"simulation", "Box2D", "MuJoCo",  "model identities",
                                           "frames",     "plots", "encoding"};
  std::istringstream header(lines[2]);
  std::string word;
  header >> word;
  EXPECT_EQ(word, "scenario");
  for (const std::string& stage : stages)
    EXPECT_NE(lines[2].find("  " + stage), std::string::npos) << lines[2];
  // The rows: short (the torso), flight, their sum; seven numbers each.
  std::vector<std::vector<double>> rows;
  for (const auto& [line, name] :
       {std::pair{lines[3], "short"}, {lines[4], "flight"}, {lines[5], "sum over scenarios"}}) {
    ASSERT_EQ(line.rfind(name, 0), 0u) << line;
    std::istringstream in(line.substr(std::string(name).size()));
    std::vector<double> seconds;
    for (double x; in >> x;) seconds.push_back(x);
    ASSERT_EQ(seconds.size(), stages.size()) << line;
    for (double x : seconds) EXPECT_GE(x, 0.0) << line;
    rows.push_back(seconds);
  }
  for (std::size_t k = 0; k < stages.size(); ++k)
    EXPECT_NEAR(rows[2][k], rows[0][k] + rows[1][k], 0.0015) << stages[k];
  // The flight is simulated, compared with Box2D, checked by MuJoCo, drawn and encoded (its
  // model identities may take less than half a millisecond); the torso has no Box2D or MuJoCo
  // side and no model identities.
  for (std::size_t k : {0, 1, 2, 4, 5, 6}) EXPECT_GT(rows[1][k], 0.0) << stages[k];
  EXPECT_GT(rows[0][6], 0.0);
  EXPECT_EQ(rows[0][1], 0.0);
  EXPECT_EQ(rows[0][2], 0.0);
  EXPECT_EQ(rows[0][3], 0.0);
  EXPECT_GT(rows[0][4], 0.0);
  EXPECT_EQ(lines[6].rfind("baseline comparison: ", 0), 0u) << lines[6];
  EXPECT_EQ(test::number_after(lines[6], "baseline comparison: "), 0.0) << lines[6];  // none
  EXPECT_EQ(lines[7].rfind("summary.json, junit.xml, summary.md, index.html and the rename: ", 0),
            0u)
      << lines[7];
  ASSERT_EQ(lines[8].rfind("whole report: ", 0), 0u) << lines[8];
  // The whole call took at least as long as either scenario's stages on its own thread, and
  // as its encoding.
  const double whole = std::stod(lines[8].substr(14));
  for (const auto& row : {rows[0], rows[1]}) {
    double sum = 0;
    for (std::size_t k = 0; k + 1 < stages.size(); ++k) sum += row[k];
    EXPECT_GE(whole + 0.004, sum);
    EXPECT_GE(whole + 0.004, row[6]);
  }
}

class CmdReportBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(out_ / "data");
    dir_.file("r/index.html", "<p>an earlier report</p>");
    dir_.file("r/data/walk.csv", "t\n0\n");
    before_ = snapshot(out_);
  }
  // Exit 2, one line naming `what` on stderr, nothing on stdout, the old report untouched and
  // nothing new beside it.
  void expect_refused(const std::string& args, const std::string& what) {
    const auto r = run_command(kExe + " report " + args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(snapshot(out_), before_) << args;
    EXPECT_EQ(listing(dir_.path()), (std::vector<std::string>{"file", "r"})) << args;
  }

  test::TempDir dir_;
  const fs::path out_ = dir_.path() / "r";
  const std::string file_ = dir_.file("file", "a regular file");
  std::map<std::string, std::string> before_;
};

TEST_F(CmdReportBadInput, OutUnderARegularFile) {
  expect_refused("--scenario torso --out " + file_ + "/report",
                 file_ + ": cannot create the folder");
  expect_refused("--scenario torso --out " + file_,
                 "--out: " + file_ + " exists and is not a folder");
}

TEST_F(CmdReportBadInput, BadScenarioLeavesTheReportUntouched) {
  expect_refused("--scenario torso nosuch --out " + out_.string(), "nosuch");
  expect_refused("--scenario " + file_ + " --out " + out_.string(), file_);
}

TEST_F(CmdReportBadInput, BadSizesRobotAndBaseline) {
  const std::string o = " --scenario torso --out " + out_.string();
  expect_refused(o + " --width 10", "--width");
  expect_refused(o + " --height 100000", "--height");
  expect_refused(o + " --fps 0", "--fps");
  expect_refused(o + " --fps abc", "--fps");
  expect_refused(o + " --robot " + file_, file_);
  expect_refused(o + " --baseline " + dir_.path().string(),
                 (dir_.path() / "summary.json").string() + ": cannot be read");
  expect_refused(o + " --scenario torso", "two scenarios are named 'torso'");
  expect_refused(o + " --quiet --verbose", "--quiet and --verbose");
}

TEST(CmdReport, SameInputsGiveTheSameBytes) {
  test::TempDir dir;
  const std::string scenario = dir.file("short.json", R"({"kind": "torso", "duration": 0.5})");
  const std::string args = " report --scenario " + scenario + " flight" + kSmall + " --out ";
  for (const char* out : {"a", "b"}) {
    const auto r =
        run_command("SOURCE_DATE_EPOCH=1700000000 " + kExe + args + (dir.path() / out).string());
    ASSERT_EQ(r.status, 0) << r.err;
  }
  const auto a = snapshot(dir.path() / "a"), b = snapshot(dir.path() / "b");
  EXPECT_EQ(a, b);
  EXPECT_GT(a.size(), 20u);
  EXPECT_NE(a.at("index.html").find("2023-11-14 22:13:20 UTC"), std::string::npos);
  EXPECT_NE(a.at("summary.md").find("2023-11-14 22:13:20 UTC"), std::string::npos);
}

TEST(CmdReport, BaselineShowsDeltasAndChangedImages) {
  test::TempDir dir;
  const std::string before = dir.file("t.json", R"({"kind": "torso", "duration": 0.5})");
  const fs::path a = dir.path() / "a", b = dir.path() / "b", c = dir.path() / "c";
  ASSERT_EQ(
      run_command(kExe + " report --scenario " + before + kSmall + " --out " + a.string()).status,
      0);

  // The same report against itself: every image compared, none changed, no delta.
  ASSERT_EQ(run_command(kExe + " report --scenario " + before + kSmall + " --out " + b.string() +
                        " --baseline " + a.string())
                .status,
            0);
  const nlohmann::json same = test::read_summary(b)["baseline"];
  EXPECT_GT(same["images_compared"].get<int>(), 5);
  EXPECT_EQ(same["changed_images"].size(), 0u);
  for (const auto& d : same["checks"]) EXPECT_EQ(d["delta"], 0.0) << d;

  const std::string same_md = slurp(b / "summary.md");
  EXPECT_NE(same_md.find("### Verdicts changed since the baseline\n\nbaseline: "),
            std::string::npos)
      << same_md;
  EXPECT_TRUE(test::markdown_section(same_md, "### Verdicts changed since the baseline").none);

  // A faster launch: other values, other frames and plots; and a baseline whose first check
  // failed (its verdict edited), so that summary.md lists that one as fail → pass.
  nlohmann::json edited = test::read_summary(a);
  edited["scenarios"][0]["results"][0]["verdict"] = "fail";
  dir.file("a/summary.json", edited.dump(2));
  dir.file("t.json", R"({"kind": "torso", "duration": 0.5, "nu0": [0.2, 3.0, 0.5]})");
  const auto r = run_command(kExe + " report --scenario " + before + kSmall + " --out " +
                             c.string() + " --baseline " + a.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json base = test::read_summary(c)["baseline"];
  ASSERT_GT(base["changed_images"].size(), 3u);
  for (const auto& ch : base["changed_images"]) {
    const std::string file = ch["file"];
    EXPECT_GT(ch["differing_pixels"].get<int>(), 0) << file;
    EXPECT_EQ(slurp(c / ch["baseline"].get<std::string>()), slurp(a / file)) << file;
    EXPECT_EQ(slurp(c / ch["diff"].get<std::string>()).substr(0, 4), "\x89PNG") << file;
  }
  bool moved = false;
  for (const auto& d : base["checks"]) moved = moved || d["delta"] != 0.0;
  EXPECT_TRUE(moved);
  const std::string md = slurp(c / "summary.md");
  const test::MarkdownSection changed =
      test::markdown_section(md, "### Verdicts changed since the baseline");
  ASSERT_EQ(changed.rows.size(), 1u) << md;
  const auto& first = base["checks"][0];
  const auto& row = changed.rows[0];
  ASSERT_EQ(row.size(), 6u) << md;
  EXPECT_EQ(row[0], "[t](index.html#s-t)");
  EXPECT_EQ(row[1], first["name"]);
  EXPECT_EQ(row[2], "fail → pass");
  EXPECT_NEAR(std::stod(row[3]), first["baseline"].get<double>(),
              1e-3 * std::abs(first["baseline"].get<double>()));
  EXPECT_NEAR(std::stod(row[4]), first["value"].get<double>(),
              1e-3 * std::abs(first["value"].get<double>()));
  EXPECT_NEAR(std::stod(row[5]), first["delta"].get<double>(),
              1e-3 * std::abs(first["delta"].get<double>()));
  const std::string html = slurp(c / "index.html");
  EXPECT_NE(html.find("id=\"baseline\""), std::string::npos);
  EXPECT_NE(html.find("src=\"diff/frames/t/frame_00001.png\""), std::string::npos);
}

// A robot whose torso mass goes 53 → 55 and a scenario file whose duration goes 0.2 → 0.25: the
// baseline comparison names both fields with both values (summary.json and summary.md), and
// summary.md lists exactly the checks whose value moved beyond 1 % of their threshold.
TEST(CmdReport, BaselineNamesTheInputsThatChangedAndTheValuesThatMoved) {
  test::TempDir dir;
  const std::string table2 = slurp(fs::path(BIPED9_ASSETS) / "robots/table2.json");
  std::string heavier = table2;
  heavier.replace(heavier.find("\"mass\": 53"), 10, "\"mass\": 55");
  const std::string r53 = dir.file("r53.json", table2), r55 = dir.file("r55.json", heavier);
  const std::string fly = dir.file("fly.json", R"({"kind": "flight", "duration": 0.2})");
  const fs::path a = dir.path() / "a", b = dir.path() / "b";
  const std::string args = kExe + " report --scenario " + fly + kSmall;
  ASSERT_EQ(run_command(args + " --robot " + r53 + " --out " + a.string()).status, 0);
  dir.file("fly.json", R"({"kind": "flight", "duration": 0.25})");
  const auto r =
      run_command(args + " --robot " + r55 + " --out " + b.string() + " --baseline " + a.string());
  ASSERT_LE(r.status, 1) << r.err;
  const nlohmann::json summary = test::read_summary(b), base = summary["baseline"];
  EXPECT_EQ(base["inputs_changed"], nlohmann::json::parse(R"([
              {"input": "robot", "field": "torso.mass", "baseline": 53.0, "now": 55.0},
              {"input": "scenario fly", "field": "duration", "baseline": 0.2, "now": 0.25}])"));
  const std::string md = slurp(b / "summary.md");
  const test::MarkdownSection inputs =
      test::markdown_section(md, "### Inputs changed since the baseline");
  ASSERT_EQ(inputs.rows.size(), 2u) << md;
  EXPECT_EQ(inputs.rows[0], (std::vector<std::string>{"robot", "torso.mass", "53.0", "55.0"}));
  EXPECT_EQ(inputs.rows[1], (std::vector<std::string>{"scenario fly", "duration", "0.2", "0.25"}));
  // The values table: the checks whose value moved beyond the share of their threshold.
  std::vector<std::string> moved;
  const auto& results = summary["scenarios"][0]["results"];
  for (std::size_t i = 0; i < base["checks"].size(); ++i) {
    const auto& d = base["checks"][i];
    if (!d.contains("baseline")) continue;
    const bool both = d["value"].is_number() && d["baseline"].is_number();
    const double tolerance = 0.01 * std::abs(results[i]["threshold"].get<double>());
    const bool changed =
        both ? std::abs(d["value"].get<double>() - d["baseline"].get<double>()) > tolerance
             : d["value"].is_null() != d["baseline"].is_null();
    EXPECT_EQ(d["value_change"] != "same", changed) << d;
    if (changed) moved.push_back(d["name"]);
  }
  const test::MarkdownSection values =
      test::markdown_section(md, "### Values changed since the baseline");
  ASSERT_EQ(values.rows.size(), moved.size()) << md;
  ASSERT_GT(moved.size(), 0u);
  for (std::size_t k = 0; k < moved.size(); ++k) EXPECT_EQ(values.rows[k][1], moved[k]) << md;
}

}  // namespace
}  // namespace biped9
