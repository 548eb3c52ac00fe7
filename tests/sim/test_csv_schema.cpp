// The CSV schema: a run's file has the schema's header, and each named column holds that
// quantity of the run's samples (the writer and the names cannot drift apart).
#include <gtest/gtest.h>

#include <set>

#include "io/csv.hpp"
#include "scenario_runs.hpp"
#include "sim/csv_schema.hpp"
#include "sim/run.hpp"

namespace biped9::sim {
namespace {

ScenarioRun short_run(const std::string& name, double duration) {
  Scenario s = find_scenario(name);
  s.duration = duration;
  s.settings.output_dt = 0.01;
  return run_scenario(s, test::table2());
}

TEST(CsvSchema, StepColumnsHoldTheirQuantities) {
  const ScenarioRun run = short_run("step", 0.3);
  const io::CsvTable t = io::CsvTable::parse(csv_text(run), "step.csv");
  ASSERT_EQ(t.columns(), run_columns());
  const std::vector<Sample>& v = run.sim.samples;
  ASSERT_EQ(t.rows(), v.size());
  const auto column_is = [&](const char* name, auto of) {
    const std::vector<double> c = t.numbers(name);
    for (std::size_t i = 0; i < v.size(); ++i) ASSERT_EQ(c[i], of(v[i])) << name << " " << i;
  };
  column_is(kTimeColumn.name, [](const Sample& s) { return s.t; });
  for (int k = 0; k < model::kNq; ++k) {
    column_is(kQColumns[k].name, [k](const Sample& s) { return s.q(k); });
    column_is(kQdColumns[k].name, [k](const Sample& s) { return s.qd(k); });
  }
  for (int k = 0; k < 6; ++k)
    column_is(kTauColumns[k].name, [k](const Sample& s) { return s.tau(k); });
  for (int k = 0; k < model::kNc; ++k)
    column_is(kWrenchColumns[k].name, [k](const Sample& s) { return s.F_c(k); });
  column_is("com_y", [](const Sample& s) { return s.e.com.y(); });
  column_is("kinetic", [](const Sample& s) { return s.e.kinetic; });
  column_is("L_com", [](const Sample& s) { return s.e.angular_momentum; });
  column_is("psi_ref", [](const Sample& s) { return s.hip_ref(2); });
  column_is("drift", [](const Sample& s) { return s.drift; });
  column_is("toe2_y", [](const Sample& s) { return s.toe[1].y(); });
  column_is("push_fy", [](const Sample& s) { return s.push.y(); });
  const std::vector<std::string> phases = t.text(kPhaseColumn.name);
  for (std::size_t i = 0; i < v.size(); ++i) EXPECT_EQ(phases[i], model::phase_name(v[i].phase));
}

TEST(CsvSchema, TorsoColumnsHoldTheirQuantities) {
  const ScenarioRun run = short_run("torso", 0.2);
  const io::CsvTable t = io::CsvTable::parse(csv_text(run), "torso.csv");
  ASSERT_EQ(t.columns(), torso_columns());
  ASSERT_EQ(t.rows(), run.torso.size());
  const std::vector<double> psi_l = t.numbers("psi_l"), e_p = t.numbers("e_p");
  for (std::size_t i = 0; i < run.torso.size(); ++i) {
    EXPECT_EQ(psi_l[i], run.torso[i].q_l(2));
    EXPECT_EQ(e_p[i], run.torso[i].e_p);
  }
}

// Every header names each column once, and every column has a quantity and (but the text and
// flag columns) a unit.
TEST(CsvSchema, HeadersNameKnownColumnsOnce) {
  for (const std::vector<std::string>& header :
       {run_columns(), torso_columns(), compare_columns(), ragdoll_columns()}) {
    EXPECT_EQ(std::set<std::string>(header.begin(), header.end()).size(), header.size());
    for (const std::string& c : header) {
      const std::optional<CsvColumn> info = find_column(c);
      ASSERT_TRUE(info) << c;
      EXPECT_NE(std::string(info->quantity), "") << c;
      EXPECT_EQ(std::string(info->unit).empty(),
                c == kPhaseColumn.name || c == kWrenchBeforeSwitchColumn.name)
          << c;
    }
  }
}

TEST(CsvSchema, RagdollColumnsAreFoundByTheirModelName) {
  const std::optional<CsvColumn> fy = find_column("fy2_b2d");
  ASSERT_TRUE(fy);
  EXPECT_EQ(std::string(fy->name), "fy2");
  EXPECT_EQ(std::string(fy->unit), "N");
  EXPECT_EQ(std::string(find_column("psi_b2d")->unit), "rad");
  EXPECT_FALSE(find_column("nope"));
  EXPECT_FALSE(find_column("_b2d"));
  EXPECT_FALSE(find_column("nope_b2d"));
}

}  // namespace
}  // namespace biped9::sim
