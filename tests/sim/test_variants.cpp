// Generated variants of each gait kind, with fixed seeds: Table II's masses, lengths and
// inertias and every gait field drawn at random. Each run must end in exactly one of
//   right:   the run completed and every physics check passes (exit 0),
//   failed:  the run stopped with a cause, or a check fails by name (exit 1),
//   refused: bad input, an InputError naming the scenario file and a field (exit 2);
// anything else (an abort, another exception, a hang) fails the test. Two populations:
// - wide: every gait field across its range (a quarter to four times the default, zero where
//   zero is allowed, up to the 1000-step limit), the robot within ±30 %;
// - near: every field and the robot within ±20 % of the defaults, walks of 1 to 20 steps.
// gait-walk and gait-jump vary every number of the phases of the walk's and the jump's gait files
// (make_phase_variant). The counts are printed (docs/files.md "Generality";
// BIPED9_VARIANTS_VERBOSE=1 prints each cause). BIPED9_VARIANTS_SAMPLE=K runs a sample of each
// population: its first K variants whose plan lasts at most kSampledPlan (or that the planner
// refuses), each the same variant as in a full run (the sanitized stage of CI runs a sample: ASan
// is ~20 times slower, and the wide walks of hundreds of steps repeat the same code for minutes).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "io/input_error.hpp"
#include "scenario_runs.hpp"
#include "sim/checks.hpp"
#include "sim/robot_file.hpp"
#include "sim/run.hpp"
#include "sim/scenario.hpp"
#include "variants.hpp"

namespace biped9::sim {
namespace {

enum class Outcome { right, failed, refused };

struct Verdict {
  Outcome outcome;
  std::string why;
};

Verdict classify(const test::Variant& v) {
  ScenarioRun run;
  try {
    const Scenario s =
        v.file_text.empty() ? v.scenario : load_scenario_text(v.file_text, v.scenario.source);
    run = run_scenario(s, v.robot);
  } catch (const InputError& e) {
    return {Outcome::refused, e.what()};
  }
  if (!run.sim.failure.empty()) return {Outcome::failed, run.sim.failure};
  for (const Check& c : physics_checks(run, v.robot))
    if (!c.pass()) return {Outcome::failed, c.name + ": " + failure_message(c)};
  return {Outcome::right, ""};
}

struct Tally {
  int right = 0, failed = 0, refused = 0;
  int total() const { return right + failed + refused; }
};

// How many variants BIPED9_VARIANTS_SAMPLE asks for (0: the whole population).
int sample_size() {
  const char* sample = std::getenv("BIPED9_VARIANTS_SAMPLE");
  return sample ? std::max(std::atoi(sample), 1) : 0;
}

// The longest plan a sampled variant may have, s.
constexpr double kSampledPlan = 30.0;

bool in_sample(const test::Variant& v) {
  try {
    return plan_length(v.scenario, v.robot) <= kSampledPlan;
  } catch (const InputError&) {
    return true;
  }
}

// Runs the population, or its sample, and counts the outcomes.
Tally run_population(const std::string& kind, test::Spread spread, int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  const int sample = sample_size();
  Tally tally;
  for (int i = 0; i < count && (sample == 0 || tally.total() < sample); ++i) {
    const test::Variant v = test::make_variant(kind, spread, i, rng);
    if (sample != 0 && !in_sample(v)) continue;
    const Verdict r = classify(v);
    switch (r.outcome) {
      case Outcome::right:
        ++tally.right;
        break;
      case Outcome::failed:
        ++tally.failed;
        EXPECT_FALSE(r.why.empty()) << v.label;
        if (std::getenv("BIPED9_VARIANTS_VERBOSE"))
          std::printf("%s: %s\n", v.label.c_str(), r.why.c_str());
        break;
      case Outcome::refused:
        ++tally.refused;
        if (std::getenv("BIPED9_VARIANTS_VERBOSE"))
          std::printf("%s: REFUSED %s\n", v.label.c_str(), r.why.c_str());
        // Named: the file, then a field or the fields that make the plan unreachable.
        EXPECT_EQ(r.why.rfind(v.scenario.source + ": ", 0), 0u) << v.label << ": " << r.why;
        EXPECT_GT(r.why.size(), v.scenario.source.size() + 2) << v.label;
        break;
    }
  }
  std::printf("variants %s %s: %d: %d right, %d failed by name, %d refused by name\n", kind.c_str(),
              spread == test::Spread::wide ? "wide" : "near", tally.total(), tally.right,
              tally.failed, tally.refused);
  return tally;
}

class Variants : public ::testing::TestWithParam<const char*> {};

// Every variant ran (or the whole sample), and each ended in one of the three outcomes.
int expected_total(int count) {
  const int sample = sample_size();
  return sample == 0 ? count : std::min(sample, count);
}

TEST_P(Variants, WideRangeEndsRightFailedOrRefusedByName) {
  const Tally t = run_population(GetParam(), test::Spread::wide, 150, 11);
  EXPECT_EQ(t.total(), expected_total(150));
}

TEST_P(Variants, NearTheDefaultsEndRightFailedOrRefusedByName) {
  const Tally t = run_population(GetParam(), test::Spread::near, 100, 23);
  EXPECT_EQ(t.total(), expected_total(100));
}

// Beyond any range a gait is drawn in: walks with a push of 1 N to 1e12 N on the torso (flights
// take none), walks and flights with one link's mass times 1e-3 to 1e8, both log-uniform. A run the
// integrator cannot follow gives up by name (a budget of 1e5 steps here, to keep the test short);
// none may hang.
TEST(ExtremeVariants, PushesAndMassesEndRightFailedOrRefusedByName) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Tally tally;
  for (int i = 0; i < 24; ++i) {
    test::Variant v{find_scenario(i % 2 ? "flight" : "walk"), test::table2(), "", ""};
    v.label = std::string(i % 2 ? "flight" : "walk") + " extreme variant " + std::to_string(i);
    v.scenario.settings.integrator.max_steps = 100000;
    const double push = std::pow(10.0, 12.0 * unit(rng)),
                 mass = std::pow(10.0, 11.0 * unit(rng) - 3.0);
    const Push p{0.2 * unit(rng), 0.1, model::Vector2(push, -push * unit(rng))};
    if (i % 2 == 0) v.scenario.settings.pushes = {p};
    const int link = int(6 * unit(rng));
    v.robot.legs[link / 3][link % 3].mass *= mass;
    const Verdict r = classify(v);
    tally.right += r.outcome == Outcome::right;
    tally.failed += r.outcome == Outcome::failed;
    tally.refused += r.outcome == Outcome::refused;
    if (r.outcome != Outcome::right) {
      EXPECT_FALSE(r.why.empty()) << v.label;
    }
    if (std::getenv("BIPED9_VARIANTS_VERBOSE"))
      std::printf("%s (push %.3g N, mass x %.3g): %s\n", v.label.c_str(), push, mass,
                  r.why.c_str());
  }
  std::printf("variants extreme: %d: %d right, %d failed by name, %d refused by name\n",
              tally.total(), tally.right, tally.failed, tally.refused);
  EXPECT_EQ(tally.total(), 24);
}

// gait-walk, gait-jump: the walk's and the jump's gait files (their phases varied).
INSTANTIATE_TEST_SUITE_P(Gaits, Variants,
                         ::testing::Values("step", "walk", "jump", "gait-walk", "gait-jump"),
                         [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace biped9::sim
