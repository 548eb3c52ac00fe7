// The default report (every built-in scenario, written once by the CTest fixture
// report_default: `biped9 report --out BIPED9_DEFAULT_REPORT` with small frames): summary.json
// and junit.xml agree and every check passes; every file it links exists; and in a real
// browser (headless Chromium) the page loads without console errors, every image decodes and
// the player advances frames; each frame is drawn and stored once. A screenshot is kept next to
// the report.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "report_checks.hpp"
#include "sim/scenario.hpp"
#include "support/image_files.hpp"
#include "support/temp_dir.hpp"

namespace biped9 {
namespace {

namespace fs = std::filesystem;

const fs::path kReport = BIPED9_DEFAULT_REPORT;
const std::string kChromium = "/usr/bin/chromium";

TEST(DefaultReport, SummaryAndJUnitAgreeAndEveryCheckPasses) {
  const nlohmann::json summary = test::read_summary(kReport);
  const std::vector<test::JUnitCase> cases = test::read_junit(kReport);
  EXPECT_EQ(summary["verdict"], "pass");
  EXPECT_EQ(summary["checks"]["failed"], 0);

  std::vector<std::string> names;
  std::size_t total = 0, i = 0;
  for (const auto& s : summary["scenarios"]) {
    names.push_back(s["name"]);
    EXPECT_EQ(s["verdict"], "pass") << s["name"];
    EXPECT_EQ(s["checks"]["total"], s["results"].size());
    for (const auto& r : s["results"]) {
      ASSERT_LT(i, cases.size());
      const test::JUnitCase& k = cases[i++];
      EXPECT_EQ(k.suite, s["name"]);
      EXPECT_EQ(k.classname,
                "biped9." + s["name"].get<std::string>() + "." + r["group"].get<std::string>());
      EXPECT_EQ(k.name, r["name"]);
      EXPECT_EQ(k.verdict, r["verdict"]) << k.name;
      EXPECT_NE(r["verdict"], "fail") << s["name"] << ": " << r["name"] << " = " << r["value"];
      ++total;
    }
  }
  EXPECT_EQ(i, cases.size());
  EXPECT_EQ(summary["checks"]["total"], total);
  EXPECT_EQ(names, sim::builtin_scenarios());
  const std::string xml = test::slurp(kReport / "junit.xml");
  EXPECT_NE(xml.find("<testsuites name=\"biped9 report\" tests=\"" + std::to_string(total) +
                     "\" failures=\"0\" errors=\"0\">"),
            std::string::npos);
  // Each gait and the flight carry model identities and Box2D metrics; the torsos Fig. 5.
  std::set<std::string> groups;
  for (const auto& s : summary["scenarios"])
    for (const auto& r : s["results"])
      groups.insert(s["kind"].get<std::string>() + "/" + r["group"].get<std::string>());
  for (const char* kind : {"flight", "step", "walk", "jump", "run"}) {
    EXPECT_TRUE(groups.count(std::string(kind) + "/model identities")) << kind;
    EXPECT_TRUE(groups.count(std::string(kind) + "/Box2D")) << kind;
  }
}

TEST(DefaultReport, SummaryMarkdownAgreesWithSummaryJson) {
  test::expect_markdown_agrees_with_summary(kReport);
  const std::string md = test::slurp(kReport / "summary.md");
  EXPECT_NE(md.find("\n### Failed checks\n\nnone\n"), std::string::npos) << md;
  EXPECT_EQ(md.find("### Verdicts changed since the baseline"), std::string::npos);  // none given
}

TEST(DefaultReportJUnitSchema, ValidatesAgainstTheXunitPluginSchema) {
  const std::string xsd = test::junit_schema();
  if (xsd.empty()) GTEST_SKIP() << test::kNoJUnitSchema;
  test::expect_junit_validates(kReport, xsd);
}

TEST(DefaultReport, EveryLinkedFileExistsAndNothingComesFromTheNetwork) {
  std::size_t images = 0;
  for (const std::string& link : test::page_links(kReport)) {
    if (link.rfind("#", 0) == 0) continue;
    EXPECT_EQ(link.find("//"), std::string::npos) << link;  // relative only
    EXPECT_FALSE(fs::path(link).is_absolute()) << link;
    EXPECT_TRUE(fs::is_regular_file(kReport / link)) << link;
    if (fs::path(link).extension() == ".png" || fs::path(link).extension() == ".webp") ++images;
  }
  EXPECT_GT(images, 40u);
  const nlohmann::json summary = test::read_summary(kReport);
  for (const auto& s : summary["scenarios"]) {
    const auto& files = s["files"];
    const std::string csv = test::gunzip(test::slurp(kReport / files["csv"].get<std::string>()));
    EXPECT_EQ(csv.rfind(s["kind"] == "torso" ? "t,x_k,y_k,psi_k" : "t,phase,x,y,psi,q1", 0), 0u);
    const auto& frames = files["frames"];
    const fs::path dir = kReport / frames["dir"].get<std::string>();
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()),
              frames["frames"].get<long>());
    const std::string first = test::slurp(dir / "frame_00000.webp");
    EXPECT_EQ(first.substr(0, 4), "RIFF");
    EXPECT_EQ(first.substr(8, 8), "WEBPVP8L");  // lossless
    for (const char* key : {"plots", "box2d_plots"}) {
      if (!files.contains(key)) continue;
      for (const auto& p : files[key]) {
        const std::string plot = test::slurp(kReport / p.get<std::string>());
        EXPECT_EQ(plot.substr(0, 4), "RIFF") << p;
        EXPECT_EQ(plot.substr(8, 8), "WEBPVP8L") << p;  // lossless
      }
    }
  }
  const std::string html = test::slurp(kReport / "index.html");
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
}

// The data are the commands' own: each scenario's data/NAME.csv.gz, decompressed by the gzip
// tool (its own inflate, not zlib's), is `biped9 simulate`'s CSV of it byte for byte; the Box2D
// side's file decompresses alike, to the ragdoll's columns and a row per 1 ms sample of the run
// it was compared with (at 0 s, 1 ms, … up to its duration).
TEST(DefaultReport, EachCsvGunzipsToTheSimulatorsBytes) {
  constexpr double kSamplesPerSecond = 1000;  // the comparison's 1 ms samples
  // The run's end time sums its steps: within 1e-12 s of the whole samples it covers, far
  // inside a millionth of a sample.
  constexpr double kEndRoundingSamples = 1e-6;
  const nlohmann::json summary = test::read_summary(kReport);
  test::TempDir dir;
  const std::string ragdoll_header =
      "t,phase,x,y,psi,q1,q2,q3,q4,q5,q6,fx1,fy1,n1,fx2,fy2,n2,"
      "com_x,com_y,com_error,angle_error,drift\n";
  for (const auto& s : summary["scenarios"]) {
    const std::string name = s["name"], plain = (dir.path() / (name + ".csv")).string();
    const auto gunzip = [&](const std::string& file) {
      const test::CommandResult r = test::run_command("gzip -dc " + (kReport / file).string());
      EXPECT_EQ(r.status, 0) << file << ": " << r.err;
      return r.out;
    };
    const std::string csv = gunzip(s["files"]["csv"]);
    const test::CommandResult sim = test::run_command(
        std::string(BIPED9_EXE) + " simulate --quiet --scenario " + name + " --csv " + plain);
    ASSERT_EQ(sim.status, 0) << sim.err;
    EXPECT_EQ(csv, test::slurp(plain)) << name;
    if (!s["files"].contains("box2d_csv")) continue;
    const std::string ragdoll = gunzip(s["files"]["box2d_csv"]);
    EXPECT_EQ(ragdoll.rfind(ragdoll_header, 0), 0u) << name;
    const long samples = std::lround(std::floor(s["duration"].get<double>() * kSamplesPerSecond +
                                                kEndRoundingSamples)) +
                         1;
    EXPECT_EQ(std::count(ragdoll.begin(), ragdoll.end(), '\n') - 1, samples) << name;
  }
}

// Each frame is drawn and stored once: one player per scenario, its frames those of every
// 1 / fps of its run (one file each in frames/NAME/, nothing else under frames/, no other copy),
// the Box2D ragdoll drawn in them as a ghost where it was compared; index.html shows each
// player once.
TEST(DefaultReport, EachScenarioHasOnePlayerWithTheGhostWhereCompared) {
  const nlohmann::json summary = test::read_summary(kReport);
  const std::string html = test::slurp(kReport / "index.html");
  const double fps = summary["frames"]["fps"];
  std::size_t players = 0, frames = 0;
  for (const auto& s : summary["scenarios"]) {
    const auto& files = s["files"];
    ASSERT_TRUE(files.contains("frames")) << s["name"];
    EXPECT_FALSE(files.contains("box2d_frames")) << s["name"];
    const auto& player = files["frames"];
    EXPECT_FALSE(player.contains("animation")) << s["name"];
    const std::string dir = player["dir"];
    EXPECT_EQ(dir, "frames/" + s["name"].get<std::string>());
    const std::size_t n = player["frames"];
    EXPECT_EQ(n, static_cast<std::size_t>(std::floor(s["duration"].get<double>() * fps + 1e-9)) + 1)
        << s["name"];
    EXPECT_EQ(std::distance(fs::directory_iterator(kReport / dir), fs::directory_iterator()), n);
    if (s["kind"] == "torso")
      EXPECT_TRUE(player["ghost"].is_null()) << s["name"];
    else
      EXPECT_EQ(player["ghost"], "Box2D ragdoll") << s["name"];
    EXPECT_NE(html.find("data-dir=\"" + dir + "\""), std::string::npos) << dir;
    ++players;
    frames += n;
  }
  EXPECT_EQ(players, sim::builtin_scenarios().size());
  std::size_t stored = 0;
  for (const auto& f : fs::recursive_directory_iterator(kReport / "frames"))
    stored += f.is_regular_file() && f.path().extension() == ".webp";
  EXPECT_EQ(stored, frames);
  EXPECT_FALSE(fs::exists(kReport / "animations"));
  std::size_t shown = 0;
  for (std::size_t at = html.find("<div class=\"player\""); at != std::string::npos;
       at = html.find("<div class=\"player\"", at + 1))
    ++shown;
  EXPECT_EQ(shown, players);
}

// Chromium's flags for this machine: no sandbox, no GPU, no network services, a fresh profile.
std::string chromium(const test::TempDir& profile) {
  return kChromium +
         " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
         "--disable-background-networking --disable-component-update --disable-sync "
         "--user-data-dir=" +
         profile.path().string();
}

TEST(DefaultReport, OpensInABrowserWithNoErrorsAndThePlayerAdvances) {
  ASSERT_TRUE(fs::exists(kChromium)) << "scripts/setup-deps.sh --test installs chromium";
  const std::string url = "file://" + fs::absolute(kReport / "index.html").string();
  test::TempDir profile;
  // The page's self-test (#selftest) records what it found into <pre id="selftest">.
  const test::CommandResult r =
      test::run_command(chromium(profile) +
                        " --enable-logging=stderr --v=0 --virtual-time-budget=30000 --dump-dom '" +
                        url + "#selftest'");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::size_t begin = r.out.find("<pre id=\"selftest\">");
  ASSERT_NE(begin, std::string::npos) << "the self-test did not finish";
  const std::size_t start = begin + std::string("<pre id=\"selftest\">").size();
  const nlohmann::json result = nlohmann::json::parse(
      test::unescape_markup(r.out.substr(start, r.out.find("</pre>", start) - start)));
  EXPECT_TRUE(result["pass"].get<bool>()) << result.dump();
  EXPECT_EQ(result["broken"].size(), 0u) << result.dump();
  EXPECT_EQ(result["broken_frames"].size(), 0u) << result.dump();
  EXPECT_GT(result["images"].get<int>(), 40);
  EXPECT_GT(result["frames"].get<int>(), 100);
  EXPECT_GT(result["frame_after_play"].get<int>(), 0);
  EXPECT_TRUE(result["shown_decoded"].get<bool>());
  // Any console message (errors, uncaught exceptions) is logged as ":CONSOLE"; the page logs none.
  EXPECT_EQ(r.err.find(":CONSOLE"), std::string::npos) << r.err;

  // A screenshot with the test output.
  const fs::path shot = kReport.parent_path() / "report-default-screenshot.png";
  fs::remove(shot);
  test::TempDir profile2;
  const test::CommandResult s =
      test::run_command(chromium(profile2) + " --screenshot=" + shot.string() +
                        " --window-size=1400,2000 '" + url + "'");
  ASSERT_EQ(s.status, 0) << s.err;
  EXPECT_EQ(test::slurp(shot).substr(0, 4), "\x89PNG");
}

}  // namespace
}  // namespace biped9
