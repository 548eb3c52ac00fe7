// summary.json and junit.xml from one ReportData: the same checks, verdicts and counts, failures
// with their message, markup escaped.
#include <gtest/gtest.h>

#include "report/outputs.hpp"
#include "report/page.hpp"
#include "report/scenario_about.hpp"
#include "sim/scenario.hpp"

namespace biped9::report {
namespace {

ReportData sample_report() {
  ReportData r;
  r.version = "9.9.9";
  r.commit = "abc123";
  r.date = "2023-11-14 22:13:20 UTC";
  r.robot = model::Robot::table2();
  r.robot_source = "Table II (built-in)";
  ScenarioReport a;
  a.name = "walk";
  a.kind = "walk";
  a.about = scenario_about(sim::find_scenario("walk"));
  a.checks = {{kPhysicsGroup, {"friction <cone> & \"mu\"", 3.5, 0.001, false, "N", "t = 1 s"}},
              {kPhysicsGroup, {"steps", 6, 6, true, "steps", ""}},
              {kBox2dGroup, {"force RMS", 0, 44, false, "N", "no sample", false}}};
  ScenarioReport b;
  b.name = "torso";
  b.kind = "torso";
  b.about = scenario_about(sim::find_scenario("torso"));
  b.checks = {{kPhysicsGroup, {"gap", 1e-13, 1e-9, false, "m", ""}}};
  r.scenarios = {a, b};
  return r;
}

TEST(Outputs, SummaryCountsAndVerdicts) {
  const nlohmann::ordered_json j = summary_json(sample_report());
  EXPECT_EQ(j["verdict"], "fail");
  EXPECT_EQ(j["checks"]["total"], 4);
  EXPECT_EQ(j["checks"]["passed"], 2);
  EXPECT_EQ(j["checks"]["failed"], 1);
  EXPECT_EQ(j["checks"]["not_applicable"], 1);
  EXPECT_EQ(j["biped9"]["version"], "9.9.9");
  EXPECT_EQ(j["robot"]["torso"]["mass"], 53.0);
  const auto& walk = j["scenarios"][0];
  EXPECT_EQ(walk["verdict"], "fail");
  EXPECT_EQ(walk["results"][0]["verdict"], "fail");
  EXPECT_EQ(walk["results"][0]["value"], 3.5);
  EXPECT_EQ(walk["results"][0]["comparison"], "<=");
  EXPECT_EQ(walk["results"][1]["comparison"], ">=");
  EXPECT_EQ(walk["results"][1]["verdict"], "pass");
  EXPECT_EQ(walk["results"][2]["verdict"], "n/a");
  EXPECT_EQ(j["scenarios"][1]["verdict"], "pass");
}

TEST(Outputs, JUnitHasATestcasePerCheckAndEscapedFailures) {
  const std::string x = junit_xml(sample_report());
  EXPECT_EQ(x.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites", 0), 0u);
  // junit-10.xsd (Jenkins' xUnit plugin) allows skipped on a <testsuite>, not on <testsuites>.
  EXPECT_NE(x.find("<testsuites name=\"biped9 report\" tests=\"4\" failures=\"1\" errors=\"0\">\n"),
            std::string::npos)
      << x;
  EXPECT_NE(
      x.find("<testsuite name=\"walk\" tests=\"3\" failures=\"1\" errors=\"0\" skipped=\"1\">"),
      std::string::npos);
  EXPECT_NE(x.find("name=\"friction &lt;cone&gt; &amp; &quot;mu&quot;\""), std::string::npos);
  EXPECT_NE(x.find("<failure message=\"3.5 N &gt; 0.001 N (t = 1 s)\" type=\"threshold\">"),
            std::string::npos)
      << x;
  EXPECT_NE(x.find("<skipped message=\"no sample\"/>"), std::string::npos);
  EXPECT_EQ(x.find("<cone>"), std::string::npos);
  std::size_t testcases = 0;
  for (std::size_t p = 0; (p = x.find("<testcase ", p)) != std::string::npos; ++p) ++testcases;
  EXPECT_EQ(testcases, 4u);
}

TEST(Outputs, SummaryMarkdownHasTheVerdictTheScenariosAndTheFailedChecks) {
  ReportData r = sample_report();
  r.scenarios[0].checks[0].check.detail = "t = 1 s | foot 1\nthen 2";
  const std::string md = summary_markdown(r);
  EXPECT_EQ(md.rfind("## biped9 report: FAIL — 2 of 3 checks passed, 1 failed (1 not applicable)\n"
                     "\nbiped9 9.9.9 · commit abc123 · 2023-11-14 22:13:20 UTC · 2 scenarios · "
                     "[index.html](index.html) · ",
                     0),
            0u)
      << md;
  EXPECT_NE(md.find("| [walk](index.html#s-walk) | 1 of 2 | 1 | **fail** |\n"
                    "| [torso](index.html#s-torso) | 1 of 1 | 0 | pass |\n"),
            std::string::npos)
      << md;
  // The failed check: its name and where escaped, the row's five cells intact.
  EXPECT_NE(md.find("### Failed checks\n\n| scenario | check | measured | threshold | where |\n"
                    "|---|---|---:|---:|---|\n| [walk](index.html#s-walk) | friction \\<cone\\> "
                    "\\& \"mu\" | 3.5 N | ≤ 0.001 N | t = 1 s \\| foot 1<br>then 2 |\n"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("Verdicts changed"), std::string::npos);

  r.scenarios[0].checks = {r.scenarios[0].checks[1]};
  EXPECT_NE(summary_markdown(r).find("### Failed checks\n\nnone\n"), std::string::npos);
  EXPECT_EQ(summary_markdown(r).rfind("## biped9 report: PASS — 2 of 2 checks passed\n", 0), 0u);
}

TEST(Outputs, SummaryMarkdownListsTheChecksWhoseVerdictChanged) {
  ReportData r = sample_report();
  BaselineComparison b;
  b.dir = "reports/main";
  b.deltas = {
      {"walk", kPhysicsGroup, "steps", "steps", 6, 6, "pass", EarlierCheck{4.0, "fail"},
       ValueChange::moved},
      {"walk", kPhysicsGroup, "gap", "m", 2e-13, 1e-9, "pass", EarlierCheck{1e-13, "pass"},
       ValueChange::same},
      {"torso", kPhysicsGroup, "new one", "", 1, 1, "pass", std::nullopt, ValueChange::same}};
  r.baseline = b;
  const std::string md = summary_markdown(r);
  EXPECT_NE(md.find("### Verdicts changed since the baseline\n\nbaseline: reports/main · "),
            std::string::npos)
      << md;
  EXPECT_NE(
      md.find("| scenario | check | verdict | baseline | now | delta |\n"
              "|---|---|---|---:|---:|---:|\n"
              "| [walk](index.html#s-walk) | steps | fail → pass | 4 steps | 6 steps | 2 steps |\n"
              "| [torso](index.html#s-torso) | new one | new → pass |  | 1 |  |\n"),
      std::string::npos)
      << md;
  EXPECT_EQ(md.find("| gap |"), std::string::npos);  // its value moved, its verdict did not
}

TEST(Outputs, MarkdownCellsEscapeWhatMarkdownWouldRead) {
  EXPECT_EQ(markdown_cell("|fx| - mu fy"), "\\|fx\\| - mu fy");
  EXPECT_EQ(markdown_cell("a*b_c `d` [e](f) <g> & $h$ ~i~ \\"),
            "a\\*b\\_c \\`d\\` \\[e\\](f) \\<g\\> \\& \\$h\\$ \\~i\\~ \\\\");
  EXPECT_EQ(markdown_cell("one\ntwo\r\nthree\rfour\tfive"), "one<br>two<br>three<br>four five");
  EXPECT_EQ(markdown_cell(std::string("a\x01") + "b"),
            "a\xEF\xBF\xBD"
            "b");
  EXPECT_EQ(markdown_cell("ψ ≤ 1e-09 m, t = 0.5 s"), "ψ ≤ 1e-09 m, t = 0.5 s");
}

TEST(Outputs, EscapesMarkupAndControlCharacters) {
  EXPECT_EQ(escape_markup("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
  EXPECT_EQ(escape_markup("x\ty\nz"), "x\ty\nz");
  EXPECT_EQ(escape_markup(std::string("a\x01"
                                      "b")),
            "a\xEF\xBF\xBD"
            "b");
  EXPECT_EQ(escape_markup("ψ ≤ 1"), "ψ ≤ 1");
}

TEST(Outputs, PageListsFailuresBeforeTheScenarios) {
  const std::string html = index_html(sample_report());
  const std::size_t failures = html.find("id=\"failures\"");
  ASSERT_NE(failures, std::string::npos);
  EXPECT_LT(failures, html.find("id=\"s-walk\""));
  EXPECT_LT(html.find("FAIL · 2 of 3 checks passed, 1 failed (1 not applicable)"), failures);
  // Failed scenarios first: walk's section before torso's.
  EXPECT_LT(html.find("id=\"s-walk\""), html.find("id=\"s-torso\""));
  EXPECT_NE(html.find("friction &lt;cone&gt;"), std::string::npos);
  EXPECT_EQ(html.find("<cone>"), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos);  // nothing from the network
}

TEST(Outputs, PageSaysWhichSettingsAreThePapersAndWhatTheControllerDoes) {
  const std::string html = index_html(sample_report());
  const std::size_t walk = html.find("id=\"s-walk\""), torso = html.find("id=\"s-torso\"");
  ASSERT_NE(walk, std::string::npos);
  ASSERT_NE(torso, std::string::npos);
  const std::size_t walk_about = html.find("Paper: a step of 50 cm", walk);
  EXPECT_LT(walk_about, torso);
  EXPECT_LT(html.find("biped9&#39;s own: the walk itself", walk), torso);
  EXPECT_LT(html.find("tracked by inverse dynamics", walk), torso);
  EXPECT_NE(html.find("Sec. IV-A. Paper: the free torso of Table I", torso), std::string::npos);
  EXPECT_EQ(html.find("inverse dynamics", torso), std::string::npos);  // no controller there
}

TEST(ReportChecks, FormatsAndMessages) {
  EXPECT_EQ(format_number(882.9), "882.9");
  EXPECT_EQ(format_number(1.234e-4), "1.234e-04");
  EXPECT_EQ(format_number(0), "0");
  const ReportCheck at_least{kPhysicsGroup, {"flight time", 0.05, 0.1, true, "s", ""}};
  EXPECT_EQ(condition_text(at_least), "≥ 0.1 s");
  EXPECT_EQ(failure_message(at_least), "0.05 s < 0.1 s");
  const ReportCheck nan{kPhysicsGroup, {"x", std::nan(""), 1, false, "", ""}};
  EXPECT_FALSE(nan.pass());
  EXPECT_STREQ(nan.verdict(), "fail");
}

}  // namespace
}  // namespace biped9::report
