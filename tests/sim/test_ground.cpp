// The ground profile: heights, segments, normals and supported soles against hand-computed
// values on flat ground, a ramp and a stair; the scenario field that sets it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "io/input_error.hpp"
#include "scenario_runs.hpp"
#include "sim/ground.hpp"
#include "sim/scenario.hpp"

namespace biped9::sim {
namespace {

using model::Vector2;

TEST(Ground, DefaultIsTheFlatFloor) {
  const Ground g;
  EXPECT_TRUE(g.flat());
  for (double x : {-1e3, -1.0, 0.0, 0.3, 999.0}) {
    EXPECT_EQ(g.height(x), 0.0);
    EXPECT_EQ(g.segment_under(x).normal(), Vector2(0, 1));
    EXPECT_EQ(g.segment_under(x).angle(), 0.0);
  }
  EXPECT_EQ(g.clearance(Vector2(0.4, 0.25)), 0.25);
}

// A 5° ramp from x = 1 to x = 2, flat before and after: heights on the line, the extensions
// horizontal, the tangent and normal of the ramp.
TEST(Ground, RampHeightsAndNormal) {
  const double a = 5.0 * std::numbers::pi / 180, rise = std::tan(a);
  const Ground g({Vector2(0, 0), Vector2(1, 0), Vector2(2, rise), Vector2(3, rise)});
  EXPECT_FALSE(g.flat());
  EXPECT_EQ(g.height(-5.0), 0.0);
  EXPECT_EQ(g.height(1.0), 0.0);  // the segment ending at x = 1
  EXPECT_NEAR(g.height(1.25), 0.25 * rise, 1e-16);
  EXPECT_NEAR(g.height(2.0), rise, 1e-16);
  EXPECT_EQ(g.height(7.0), rise);
  const GroundSegment s = g.segment_under(1.5);
  EXPECT_NEAR(s.angle(), a, 1e-15);
  EXPECT_NEAR(s.normal().x(), -std::sin(a), 1e-16);
  EXPECT_NEAR(s.normal().y(), std::cos(a), 1e-16);
  EXPECT_NEAR(s.tangent().dot(s.normal()), 0.0, 1e-16);
  EXPECT_NEAR(g.clearance(Vector2(1.5, 0.5)), 0.5 - 0.5 * rise, 1e-16);
}

// A riser at x = 1 (0.12 m): the surface under x = 1 is the lower tread that ends there (a toe
// against the riser stands on it), just beyond it the upper one.
TEST(Ground, RiserBelongsToTheTreadEndingAtIt) {
  const Ground g({Vector2(0, 0), Vector2(1, 0), Vector2(1, 0.12), Vector2(2, 0.12)});
  EXPECT_EQ(g.height(1.0), 0.0);
  EXPECT_EQ(g.height(std::nextafter(1.0, 2.0)), 0.12);
  EXPECT_EQ(g.segment_under(1.5).a, Vector2(1, 0.12));
  EXPECT_EQ(g.segment_under(1.5).b, Vector2(2, 0.12));
  EXPECT_EQ(g.height(2.5), 0.12);
}

// The profile between two x: the heights at the ends and every corner between, a riser as its
// two points (the staircase of RiserBelongsToTheTreadEndingAtIt, seen from x = 0.5 to 1.5).
TEST(Ground, ProfileHasTheEndsAndTheCornersBetween) {
  const Ground g({Vector2(0, 0), Vector2(1, 0), Vector2(1, 0.12), Vector2(2, 0.12)});
  const std::vector<Vector2> p = g.profile(0.5, 1.5);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0], Vector2(0.5, 0));
  EXPECT_EQ(p[1], Vector2(1, 0));
  EXPECT_EQ(p[2], Vector2(1, 0.12));
  EXPECT_EQ(p[3], Vector2(1.5, 0.12));
  // Beyond the ends the extensions are flat; on the flat floor, just the two ends.
  EXPECT_EQ(g.profile(-3, -1), (std::vector<Vector2>{Vector2(-3, 0), Vector2(-1, 0)}));
  EXPECT_EQ(Ground().profile(-1, 4), (std::vector<Vector2>{Vector2(-1, 0), Vector2(4, 0)}));
}

// The sole from heel to toe (0.2 m) clipped to the tread under the toe: a toe 0.1 m onto the
// upper tread has only its front half supported, s ∈ [−0.1, 0]; in the middle of a tread, all.
TEST(Ground, SupportedSoleIsClippedToTheSegment) {
  const Ground g({Vector2(0, 0), Vector2(1, 0), Vector2(1, 0.12), Vector2(2, 0.12)});
  auto [lo, hi] = g.supported(Vector2(0.9, 0.12), Vector2(1.1, 0.12));
  EXPECT_NEAR(lo, -0.1, 1e-15);
  EXPECT_EQ(hi, 0.0);
  std::tie(lo, hi) = g.supported(Vector2(1.4, 0.12), Vector2(1.6, 0.12));
  EXPECT_NEAR(lo, -0.2, 1e-15);
  EXPECT_EQ(hi, 0.0);
  // On a 30° slope, along the sole's length.
  const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
  const Ground slope({Vector2(0, 0), Vector2(10 * c, 10 * s)});
  std::tie(lo, hi) = slope.supported(Vector2(c, s), Vector2(1.2 * c, 1.2 * s));
  EXPECT_NEAR(lo, -0.2, 1e-15);
}

TEST(Ground, ProblemsAreNamed) {
  EXPECT_EQ(ground_problem({}), "");
  EXPECT_EQ(ground_problem({Vector2(0, 0), Vector2(1, 0)}), "");
  EXPECT_EQ(ground_problem({Vector2(0, 0)}),
            "must have at least 2 points (or none: the flat floor y = 0)");
  EXPECT_EQ(ground_problem({Vector2(0, 0), Vector2(-1, 0)}),
            "point 1: x must not decrease (x non-decreasing, a riser as two points at one x)");
  EXPECT_EQ(ground_problem({Vector2(0, 0), Vector2(1, std::nan(""))}),
            "point 1: coordinates must be finite and within ±1000 m");
  EXPECT_THROW(Ground({Vector2(0, 0)}), std::invalid_argument);
}

// The file field reaches the plan: a walk's footholds lie on the profile, each foot flat on
// the segment under its toe, and the hip is hip_height above the stance foot's ground.
TEST(Ground, ScenarioFieldPlacesTheFootholds) {
  const Scenario s = load_scenario_text(
      R"({"kind": "walk", "steps": 2, "ground": [[-5, 0.1], [0.25, 0.1], [5, 0.1]]})", "up.json");
  EXPECT_EQ(s.ground.points().size(), 3u);
  const GaitPlan plan = plan_of(s, test::table2());
  for (const GaitPhase& ph : plan.phases)
    for (int j = 0; j < model::kNlegs; ++j) {
      if (!in_contact(ph.phase, j)) continue;
      EXPECT_NEAR(toe_of(test::table2().legs[j][2], ph.feet[j]).y(), 0.1, 1e-15);
      EXPECT_NEAR(ph.feet[j].ankle.y(), 0.1, 1e-15);
    }
  EXPECT_NEAR(plan.phases.front().hip_y(0).p, s.walk.hip_height + 0.1, 1e-15);
  EXPECT_NEAR(plan.q0(1), s.walk.hip_height + 0.1, 1e-12);
}

// A step up the legs cannot reach is refused naming the ground, not the walk's own fields.
TEST(Ground, UnreachableProfileIsNamed) {
  const Scenario s = load_scenario_text(
      R"({"kind": "walk", "steps": 2, "ground": [[0.6, 0], [0.6, 0.6], [3, 0.6]]})", "wall.json");
  try {
    plan_of(s, test::table2());
    ADD_FAILURE() << "refused";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("wall.json: ground (reachable on the flat floor): the "
                                          "plan is unreachable: ",
                                          0),
              0u)
        << e.what();
  }
}

}  // namespace
}  // namespace biped9::sim
