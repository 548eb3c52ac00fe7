// Runs on ground profiles against the same runs elsewhere (metamorphic, generated from fixed
// seeds): every profile describing the flat floor gives the flat floor's CSV bytes; the world
// moved by (dx, dy) gives the run moved; on ramps, stairs and ridges no point of a foot is more
// than kFootBelowGround under the profile in any row, and a heel or sole that reaches the
// ground before its toe is an event, located where its clearance crosses −kSoleEventDepth; a heel
// that lands with its toe just above the ground is the foot's touchdown.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "io/input_error.hpp"
#include "scenario_runs.hpp"
#include "sim/checks.hpp"
#include "sim/scenario.hpp"

namespace biped9::sim {
namespace {

using model::Vector2;
using test::table2;

// A profile of the flat floor y = 0: 2 to 7 points from a first x anywhere in ±5 m, steps of
// 0 to 2 m (0: a point twice, a riser of no height), the last point anywhere beyond.
std::vector<Vector2> flat_profile(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> first(-5.0, 5.0), gap(0.0, 2.0);
  std::uniform_int_distribution<int> count(2, 7);
  std::bernoulli_distribution twice(0.2);
  std::vector<Vector2> p = {Vector2(first(rng), 0.0)};
  for (int n = count(rng); int(p.size()) < n;) {
    const bool repeat = twice(rng) && (p.size() < 2 || p[p.size() - 2].x() != p.back().x());
    p.emplace_back(repeat ? p.back().x() : p.back().x() + gap(rng), 0.0);
  }
  if (p.back().x() == p.front().x()) p.emplace_back(p.back().x() + 1.0, 0.0);
  return p;
}

// Every profile of the flat floor gives the flat floor's bytes, for the step, the walk, the
// jump and the run, on 8 profiles each, and the run on [[0, 0], [4, 0]] passes every check.
TEST(GroundRuns, EveryFlatProfileGivesTheFlatFloorsBytes) {
  std::mt19937_64 rng(27);
  for (const std::string name : {"step", "walk", "jump", "run"}) {
    const std::string flat = csv_text(test::scenario_run(name));
    for (int i = 0; i < 8; ++i) {
      Scenario s = find_scenario(name);
      const std::vector<Vector2> points =
          i == 0 ? std::vector<Vector2>{Vector2(0, 0), Vector2(4, 0)} : flat_profile(rng);
      s.ground = model::Ground(points);
      ASSERT_EQ(s.ground.surfaces().size(), 1u) << name << " " << i;
      const ScenarioRun run = run_scenario(s, table2());
      EXPECT_TRUE(csv_text(run) == flat)
          << name << " on profile " << i << " (first x " << points.front().x() << ", "
          << points.size() << " points): " << run.sim.failure;
      if (i > 0) continue;
      for (const Check& c : physics_checks(run, table2()))
        EXPECT_TRUE(c.pass()) << name << ": " << c.name << ": " << failure_message(c);
    }
  }
}

// A phase spec moved by (dx, dy): every absolute x and y it states (hip heights are above the
// ground: they move with it).
control::GaitSpec moved(control::GaitSpec spec, double dx, double dy) {
  const auto move = [&](std::optional<std::array<double, 2>>& v, double d0, double d1) {
    if (v) *v = {(*v)[0] + d0, (*v)[1] + d1};
  };
  for (control::PhaseSpec& ph : spec.phases) {
    ph.toes = {ph.toes[0] + dx, ph.toes[1] + dx};
    if (ph.swing_to) *ph.swing_to += dx;
    if (ph.rest_x) *ph.rest_x += dx;
    if (ph.rest_y != 0) ph.rest_y += dy;
    move(ph.com_x, dx, dx);
    move(ph.hip_y, dy, dy);
    move(ph.swing_from, dx, dy);
    move(ph.swing_via, dx, dy);
  }
  return spec;
}

// The scenario's world moved by (dx, dy): its phases as a gait file's, its ground's points.
Scenario moved(const Scenario& s, double dx, double dy) {
  Scenario m = s;
  m.kind = ScenarioKind::gait;
  m.gait = moved(gait_phases(s, table2()), dx, dy);
  std::vector<Vector2> points = s.ground.points();
  if (points.empty()) points = {Vector2(-1, 0), Vector2(1, 0)};
  for (Vector2& p : points) p += Vector2(dx, dy);
  m.ground = model::Ground(points);
  return m;
}

// The world moved by (dx, dy) gives the same run moved: q's x and y by (dx, dy), every other
// column and every transition time as before to rounding. Nothing is exact: a position is the
// hip's plus the links' (x + dx + r ≠ x + r + dx in floating point), so the moved run starts
// from rounding (~4e-15 m at 20 m), which the closed loop amplifies most where a foot is
// released (its unloading and the swing's start). Measured: the step moved by (3, −2) to
// 7e-15 m in q and 1e-10 N in the toe wrenches; the walks to 2.1e-10 m, 1e-8 m/s and 1.2e-5 N
// (1.3e-8 of the weight); the slope moved by (−11.0, 7.0) to 6.8e-9 m, 3.3e-7 m/s, 4.5e-4 N m and
// 4.4e-4 N (5e-7 of the weight), all from the release at t = 4.0 s, where q agrees to 2e-11 m;
// transition times to 4e-13 s. The tolerances are three to ten times those.
TEST(GroundRuns, TheWorldMovedGivesTheRunMoved) {
  struct Case {
    std::string name;
    double dx, dy;
  };
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> shift(-20.0, 20.0);
  std::vector<Case> cases = {{"step", 3, -2}, {"walk", -7, 1}};
  for (const std::string name : {"walk", "slope", "stairs"})
    cases.push_back({name, shift(rng), shift(rng)});
  for (const Case& c : cases) {
    const Scenario base = find_scenario(c.name);
    const ScenarioRun a = run_scenario(base, table2());
    const ScenarioRun b = run_scenario(moved(base, c.dx, c.dy), table2());
    ASSERT_EQ(b.sim.failure, "") << c.name;
    ASSERT_EQ(b.sim.samples.size(), a.sim.samples.size()) << c.name;
    ASSERT_EQ(b.sim.transitions.size(), a.sim.transitions.size()) << c.name;
    double dq = 0, dv = 0, dtau = 0, dF = 0, dt = 0;
    for (std::size_t i = 0; i < a.sim.samples.size(); ++i) {
      const Sample &p = a.sim.samples[i], &r = b.sim.samples[i];
      EXPECT_NEAR(r.t, p.t, 1e-11);
      EXPECT_EQ(r.phase, p.phase);
      model::VectorQ q = r.q;
      q(0) -= c.dx;
      q(1) -= c.dy;
      dq = std::max(dq, (q - p.q).cwiseAbs().maxCoeff());
      dv = std::max(dv, (r.qd - p.qd).cwiseAbs().maxCoeff());
      dtau = std::max(dtau, (r.tau - p.tau).cwiseAbs().maxCoeff());
      dF = std::max(dF, (r.F_c - p.F_c).cwiseAbs().maxCoeff());
    }
    for (std::size_t i = 0; i < a.sim.transitions.size(); ++i)
      dt = std::max(dt, std::abs(b.sim.transitions[i].t - a.sim.transitions[i].t));
    EXPECT_LT(dq, 2e-8) << c.name;
    EXPECT_LT(dv, 1e-6) << c.name;
    EXPECT_LT(dtau, 2e-3) << c.name;
    EXPECT_LT(dF, 2e-6 * table2().weight()) << c.name;
    EXPECT_LT(dt, 2e-12) << c.name;
  }
}

// The lowest clearance of any point of a foot (its toe, heel and the sole between) in a row.
double foot_clearance(const model::Ground& g, const Sample& x, int j) {
  return std::min(g.clearance(x.toe[j]), g.lowest_behind_toe(x.ankle[j], x.toe[j]).clearance);
}

double lowest_foot_point(const ScenarioRun& run) {
  double low = INFINITY;
  for (const Sample& x : run.sim.samples)
    for (int j = 0; j < model::kNlegs; ++j)
      low = std::min(low, foot_clearance(run.plan->ground, x, j));
  return low;
}

// A walk over a random profile: ramps up to ±8°, stairs of up to 0.1 m, ridges and valleys.
Scenario walk_over(std::mt19937_64& rng, int index) {
  std::uniform_real_distribution<double> slope(-0.14, 0.14), rise(-0.1, 0.1), tread(0.4, 1.2);
  std::bernoulli_distribution riser(0.4);
  std::vector<Vector2> p = {Vector2(0.6, 0.0)};
  while (p.back().x() < 5.0) {
    if (riser(rng)) p.emplace_back(p.back().x(), p.back().y() + rise(rng));
    const double w = tread(rng);
    p.emplace_back(p.back().x() + w, p.back().y() + (riser(rng) ? 0.0 : w * slope(rng)));
  }
  Scenario s = find_scenario("walk");
  s.source = "profile-" + std::to_string(index) + ".json";
  s.walk.hip_height = 0.95;
  s.walk.clearance = 0.2;
  s.walk.single_support = 0.8;
  s.ground = model::Ground(p);
  return s;
}

// A step pushed 5 N forward for 0.2 s, which lands its heel before its toe, on GROUND.
Scenario pushed_step(const std::string& ground, int index) {
  Scenario s = load_scenario_text(
      R"({"kind": "step", "pushes": [{"t": 0.3, "duration": 0.2, "force": [5, 0]}], "ground": )" +
          ground + "}",
      "pushed-" + std::to_string(index) + ".json");
  return s;
}

// The stairs of assets/scenarios/stairs.json with a swing CLEARANCE too low for the risers.
Scenario low_stairs(double clearance) {
  Scenario s = load_scenario(std::string(BIPED9_ASSETS) + "/scenarios/stairs.json");
  s.walk.clearance = clearance;
  s.source = "stairs-clearance-" + format_number(clearance) + ".json";
  return s;
}

// On the built-in slope and stairs, 12 random profiles, a pushed step on 4 ramps and the stairs
// with 4 clearances too low, every row of every run keeps each foot point at least
// −kFootBelowGround from the profile (measured: −1.2e-12 m at worst where nothing stops): a run
// passes, fails by name or is refused by name. A run stopped by a heel is stopped at the event:
// its last row at the end of the root's bracket, within 1e-14 s of the stop (TOMS 748 to 50
// bits), the heel there at −kSoleEventDepth to 1e-13 m (its speed ≤ 1 m/s over the bracket);
// one stopped by a riser has its last row before the riser, every foot point above the ground.
TEST(GroundRuns, NoFootPointIsUnderTheProfileInAnyRow) {
  std::vector<Scenario> scenarios = {
      load_scenario(std::string(BIPED9_ASSETS) + "/scenarios/slope.json"),
      load_scenario(std::string(BIPED9_ASSETS) + "/scenarios/stairs.json")};
  std::mt19937_64 rng(9);
  for (int i = 0; i < 12; ++i) scenarios.push_back(walk_over(rng, i));
  const std::vector<std::string> ramps = {"[]", "[[-1, 0], [4, -0.3]]", "[[0.2, 0], [4, 0.3]]",
                                          "[[-1, 0.05], [0, 0.05], [3, 0.3]]"};
  for (std::size_t i = 0; i < ramps.size(); ++i) scenarios.push_back(pushed_step(ramps[i], int(i)));
  for (double clearance : {0.05, 0.1, 0.15, 0.18}) scenarios.push_back(low_stairs(clearance));
  int heels = 0, risers = 0, heel_landings = 0;
  for (const Scenario& s : scenarios) {
    ScenarioRun run;
    try {
      run = run_scenario(s, table2());
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(": the plan is unreachable: "), std::string::npos)
          << e.what();
      continue;
    }
    const double low = lowest_foot_point(run);
    EXPECT_GE(low, -model::kFootBelowGround) << s.source << ": " << run.sim.failure;
    // A heel-first landing: the touchdown at the heel's event.
    for (const Transition& tr : run.sim.transitions)
      for (int j = 0; j < model::kNlegs; ++j)
        if (tr.cause.find("touchdown of foot " + std::to_string(j + 1)) != std::string::npos &&
            std::abs(run.plan->ground.clearance(tr.heel[j]) + model::kSoleEventDepth) < 1e-13)
          ++heel_landings;
    const bool heel =
        run.sim.failure.find("'s heel reached the ground before its toe") != std::string::npos;
    const bool riser = run.sim.failure.find("ran into the riser") != std::string::npos;
    if (!heel && !riser) continue;
    const Sample& last = run.sim.samples.back();
    EXPECT_NEAR(last.t, run.sim.end_time, 1e-14) << s.source;
    const double c = std::min(foot_clearance(run.plan->ground, last, 0),
                              foot_clearance(run.plan->ground, last, 1));
    if (heel) {
      ++heels;
      EXPECT_NEAR(c, -model::kSoleEventDepth, 1e-13) << s.source << ": " << run.sim.failure;
    } else {
      ++risers;
      EXPECT_GE(c, -model::kFootBelowGround) << s.source << ": " << run.sim.failure;
    }
  }
  EXPECT_EQ(heels, 0);
  EXPECT_EQ(heel_landings, 2);  // the pushed steps on the flat floor and the rising ramp
  EXPECT_EQ(risers, 4);
}

}  // namespace
}  // namespace biped9::sim
