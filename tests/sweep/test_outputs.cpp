// index.html and summary.json answer which fields decide the verdict: on a synthetic runs.csv
// where field a alone decides it (a = 0 fails, a = 1 passes) and field b has the same pass rate
// in each of its bins, a ranks first with I = 1 bit and b has I = 0, both to the bit, with
// Miller–Madow's chance (B − 1) / (2 N ln 2); each cause's share is its count over the failures.
#include <gtest/gtest.h>

#include <numbers>

#include "support/run_command.hpp"
#include "support/temp_dir.hpp"
#include "sweep/outputs.hpp"
#include "sweep/rows.hpp"

namespace biped9::sweep {
namespace {

TEST(SweepOutputs, RankTheFieldThatDecidesTheVerdictFirst) {
  test::TempDir d;
  std::string csv = header_line({"scenario.b", "scenario.a"}, false) + "\n";
  for (std::size_t id = 0; id < 8; ++id) {
    Variant v;
    v.id = id;
    const double a = double(id % 2), b = double(id / 2);
    v.values = {b, a};
    Outcome o;
    o.margins.fill(1.0);
    if (a == 0) {
      o.verdict = Verdict::fail;
      o.check = id == 0 ? "friction_cone" : "tracking";
      o.cause = id == 0 ? "friction — x" : "tracking — x";
    }
    csv += row_line(v, o, false) + "\n";
  }
  d.file("runs.csv", csv);
  const SweepInfo info{"syn",
                       nlohmann::json::object(),
                       nlohmann::json::object(),
                       false,
                       VariantFolders::failed,
                       8,
                       std::nullopt,
                       "today"};
  const Verdicts v = write_outputs(d.path(), "syn", info,
                                   [](const VariantFiles&) { return std::string("again"); });
  EXPECT_EQ(v.pass, 4u);
  const auto summary = nlohmann::json::parse(test::slurp(d.path() / "summary.json"));
  const auto& fields = summary.at("fields");
  ASSERT_EQ(fields.size(), 2u);
  EXPECT_EQ(fields[0].at("path"), "scenario.a");
  EXPECT_EQ(fields[0].at("information_bits").get<double>(), 1.0);
  EXPECT_EQ(fields[0].at("chance_bits").get<double>(), 1.0 / (2.0 * 8.0 * std::numbers::ln2));
  EXPECT_EQ(fields[0].at("pass_rate_spread").get<double>(), 1.0);
  EXPECT_EQ(fields[1].at("path"), "scenario.b");
  EXPECT_EQ(fields[1].at("information_bits").get<double>(), 0.0);
  EXPECT_EQ(fields[1].at("chance_bits").get<double>(), 3.0 / (2.0 * 8.0 * std::numbers::ln2));
  EXPECT_EQ(fields[1].at("beyond_chance_bits").get<double>(), 0.0);
  EXPECT_EQ(fields[1].at("pass_rate_spread").get<double>(), 0.0);
  EXPECT_EQ(summary.at("causes"), nlohmann::json::parse(R"([
    {"check": "tracking", "cause": "tracking", "count": 3},
    {"check": "friction_cone", "cause": "friction", "count": 1}])"));
  const std::string html = test::slurp(d.path() / "index.html");
  const std::size_t a = html.find("<tr><td>1</td><td>scenario.a</td><td>1.0000</td>");
  const std::size_t b = html.find("<tr><td>2</td><td>scenario.b</td><td>0.0000</td>");
  EXPECT_NE(a, std::string::npos);
  EXPECT_NE(b, std::string::npos);
  EXPECT_NE(html.find("<td>3</td><td><span style=\"display:inline-block;width:150px;"),
            std::string::npos);
  EXPECT_NE(html.find("</span> 75.0 %</td>"), std::string::npos);
  // One pass-rate chart per field and the single pair's map, with its cells' values.
  EXPECT_NE(html.find(">100%</text>"), std::string::npos);
  EXPECT_NE(html.find(">50%</text>"), std::string::npos);
}

}  // namespace
}  // namespace biped9::sweep
