// Reproducibility: the same inputs give byte-identical CSV, JSON and PNG output in two
// separate processes. Every built-in scenario is simulated twice (10 ms rows keep it cheap;
// the integration is the same); one short simulated step is rendered twice; one comparison
// writes its JSON twice.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_support.hpp"
#include "io/csv.hpp"
#include "io/output_folder.hpp"
#include "sim/scenario.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace biped9 {
namespace {

namespace fs = std::filesystem;
using test::run_command;
using test::slurp;

using test::kExe;

class Reproducible : public ::testing::TestWithParam<std::string> {};

TEST_P(Reproducible, SimulateTwiceGivesTheSameCsvBytes) {
  test::TempDir dir;
  const auto a = (dir.path() / "a.csv").string(), b = (dir.path() / "b.csv").string();
  const std::string args = " simulate --scenario " + GetParam() + " --output-dt 0.01 --csv ";
  const auto ra = run_command(kExe + args + a);
  ASSERT_EQ(ra.status, 0) << ra.err;
  const auto rb = run_command(kExe + args + b);
  ASSERT_EQ(rb.status, 0) << rb.err;
  const std::string text = slurp(a);
  EXPECT_EQ(text, slurp(b));
  EXPECT_EQ(ra.err, rb.err);  // the transition log too
  // Rows every 10 ms from t = 0: the output-dt option reached the run.
  const io::CsvTable t = io::CsvTable::parse(text, a);
  ASSERT_GE(t.rows(), 3u);
  EXPECT_EQ(t.numbers("t")[0], 0.0);
  EXPECT_EQ(t.numbers("t")[1], 0.01);
}

INSTANTIATE_TEST_SUITE_P(BuiltinScenarios, Reproducible,
                         ::testing::ValuesIn(sim::builtin_scenarios()));

TEST(ReproducibleRender, RenderTwiceGivesTheSamePngBytes) {
  test::TempDir dir;
  const auto csv = (dir.path() / "step.csv").string();
  const auto rs = run_command(kExe + " simulate --scenario step --output-dt 0.1 --csv " + csv);
  ASSERT_EQ(rs.status, 0) << rs.err;
  for (const char* out : {"a", "b"}) {
    const auto r = run_command(kExe + " render --csv " + csv + " --out " +
                               (dir.path() / out).string() + " --width 160 --height 90 --fps 10");
    ASSERT_EQ(r.status, 0) << r.err;
  }
  int frames = 0;
  for (const auto& e : fs::directory_iterator(dir.path() / "a")) {
    if (e.path().filename() == io::kMarkFile) continue;
    const std::string png = slurp(e.path());
    EXPECT_EQ(png.substr(0, 4), "\x89PNG") << e.path();
    EXPECT_EQ(png, slurp(dir.path() / "b" / e.path().filename())) << e.path().filename();
    ++frames;
  }
  EXPECT_EQ(frames, 8);  // 0 … 0.7 s at 10 frames per second
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path() / "b"), fs::directory_iterator()),
            frames + 1);  // and the mark
}

TEST(ReproducibleCompare, CompareTwiceGivesTheSameJsonBytes) {
  test::TempDir dir;
  const std::string args = " compare --scenario flight --duration 0.1 --csv " +
                           (dir.path() / "f.csv").string() + " --json ";
  const auto a = (dir.path() / "a.json").string(), b = (dir.path() / "b.json").string();
  const auto ra = run_command(kExe + args + a);
  ASSERT_EQ(ra.status, 0) << ra.err;
  const auto rb = run_command(kExe + args + b);
  ASSERT_EQ(rb.status, 0) << rb.err;
  const std::string json = slurp(a);
  EXPECT_EQ(json.front(), '{');
  EXPECT_EQ(json, slurp(b));
}

}  // namespace
}  // namespace biped9
