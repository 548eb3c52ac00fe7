// The ground profile: heights, segments, normals and supported soles against hand-computed
// values on flat ground, a ramp and a stair; the scenario field that sets it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "io/input_error.hpp"
#include "model/ground.hpp"
#include "scenario_runs.hpp"
#include "sim/scenario.hpp"

namespace biped9::sim {
namespace {

using model::Vector2;

TEST(Ground, DefaultIsTheFlatFloor) {
  const model::Ground g;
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
  const model::Ground g({Vector2(0, 0), Vector2(1, 0), Vector2(2, rise), Vector2(3, rise)});
  EXPECT_FALSE(g.flat());
  EXPECT_EQ(g.height(-5.0), 0.0);
  EXPECT_EQ(g.height(1.0), 0.0);  // the segment ending at x = 1
  EXPECT_NEAR(g.height(1.25), 0.25 * rise, 1e-16);
  EXPECT_NEAR(g.height(2.0), rise, 1e-16);
  EXPECT_EQ(g.height(7.0), rise);
  const model::GroundSegment s = g.segment_under(1.5);
  EXPECT_NEAR(s.angle(), a, 1e-15);
  EXPECT_NEAR(s.normal().x(), -std::sin(a), 1e-16);
  EXPECT_NEAR(s.normal().y(), std::cos(a), 1e-16);
  EXPECT_NEAR(s.tangent().dot(s.normal()), 0.0, 1e-16);
  EXPECT_NEAR(g.clearance(Vector2(1.5, 0.5)), 0.5 - 0.5 * rise, 1e-16);
}

// A riser at x = 1 (0.12 m): the surface under x = 1 is the lower tread that ends there (a toe
// against the riser stands on it), just beyond it the upper one.
TEST(Ground, RiserBelongsToTheTreadEndingAtIt) {
  const model::Ground g({Vector2(0, 0), Vector2(1, 0), Vector2(1, 0.12), Vector2(2, 0.12)});
  EXPECT_EQ(g.height(1.0), 0.0);
  EXPECT_EQ(g.height(std::nextafter(1.0, 2.0)), 0.12);
  EXPECT_EQ(g.segment_under(1.5).a, Vector2(1, 0.12));
  EXPECT_EQ(g.segment_under(1.5).b, Vector2(2, 0.12));
  EXPECT_EQ(g.height(2.5), 0.12);
}

// The profile between two x: the heights at the ends and every corner between, a riser as its
// two points (the staircase of RiserBelongsToTheTreadEndingAtIt, seen from x = 0.5 to 1.5).
TEST(Ground, ProfileHasTheEndsAndTheCornersBetween) {
  const model::Ground g({Vector2(0, 0), Vector2(1, 0), Vector2(1, 0.12), Vector2(2, 0.12)});
  const std::vector<Vector2> p = g.profile(0.5, 1.5);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0], Vector2(0.5, 0));
  EXPECT_EQ(p[1], Vector2(1, 0));
  EXPECT_EQ(p[2], Vector2(1, 0.12));
  EXPECT_EQ(p[3], Vector2(1.5, 0.12));
  // Beyond the ends the extensions are flat; on the flat floor, just the two ends.
  EXPECT_EQ(g.profile(-3, -1), (std::vector<Vector2>{Vector2(-3, 0), Vector2(-1, 0)}));
  EXPECT_EQ(model::Ground().profile(-1, 4), (std::vector<Vector2>{Vector2(-1, 0), Vector2(4, 0)}));
}

// The sole from heel to toe (0.2 m) clipped to the tread it lies on: a toe 0.1 m onto the
// upper tread has only its front half supported, s ∈ [−0.1, 0]; in the middle of a tread, all.
TEST(Ground, SupportedSoleIsClippedToTheSurface) {
  const model::Ground g({Vector2(0, 0), Vector2(1, 0), Vector2(1, 0.12), Vector2(2, 0.12)});
  model::Ground::Support under = g.support(Vector2(0.9, 0.12), Vector2(1.1, 0.12));
  EXPECT_NEAR(under.s_lo, -0.1, 1e-15);
  EXPECT_EQ(under.s_hi, 0.0);
  EXPECT_EQ(under.surface.a, Vector2(1, 0.12));
  under = g.support(Vector2(1.4, 0.12), Vector2(1.6, 0.12));
  EXPECT_NEAR(under.s_lo, -0.2, 1e-15);
  EXPECT_EQ(under.s_hi, 0.0);
  // On a 30° slope, along the sole's length.
  const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
  const model::Ground slope({Vector2(0, 0), Vector2(10 * c, 10 * s)});
  under = slope.support(Vector2(c, s), Vector2(1.2 * c, 1.2 * s));
  EXPECT_NEAR(under.s_lo, -0.2, 1e-15);
  EXPECT_NEAR(under.surface.angle(), std::numbers::pi / 6, 1e-15);
}

// Collinear points make one surface, the horizontal extensions included: a flat floor written
// as points is the flat floor's one surface (the whole sole supported wherever it stands, the
// normal exactly up); a ramp written as three collinear points supports a sole across its
// middle point; a bend of kCollinear / 2 joins, one of 2 kCollinear does not.
TEST(Ground, CollinearSegmentsAreOneSurface) {
  const model::Ground flat({Vector2(-0.1, 0), Vector2(0, 0), Vector2(0, 0), Vector2(3, 0)});
  ASSERT_EQ(flat.surfaces().size(), 1u);
  EXPECT_EQ(flat.surfaces()[0].a, Vector2(-model::kGroundReach, 0));
  EXPECT_EQ(flat.surfaces()[0].b, Vector2(model::kGroundReach, 0));
  for (double toe : {-0.1, -0.05, 0.0, 1e-13, 0.1, 3.0, 3.1}) {
    const model::Ground::Support under = flat.support(Vector2(toe - 0.2, 0), Vector2(toe, 0));
    EXPECT_EQ(under.s_lo, (toe - 0.2) - toe) << toe;  // the whole sole, as rounded
    EXPECT_EQ(under.s_hi, 0.0) << toe;
    EXPECT_EQ(under.surface.normal(), Vector2(0, 1)) << toe;
  }
  const model::Ground ramp({Vector2(0, 0), Vector2(1, 0.1), Vector2(3, 0.3), Vector2(4, 0.3)});
  EXPECT_EQ(ramp.surfaces().size(), 3u);  // level, the ramp, level
  const Vector2 t = Vector2(1, 0.1).normalized();
  const model::Ground::Support over =
      ramp.support(Vector2(1, 0.1) - 0.1 * t, Vector2(1, 0.1) + 0.1 * t);
  EXPECT_NEAR(over.s_lo, -0.2, 1e-15);
  EXPECT_EQ(over.surface.a, Vector2(0, 0));
  EXPECT_EQ(over.surface.b, Vector2(3, 0.3));
  EXPECT_EQ(model::Ground({Vector2(0, 0), Vector2(1, 0.5 * model::kCollinear), Vector2(2, 0)})
                .surfaces()
                .size(),
            1u);
  EXPECT_EQ(model::Ground({Vector2(0, 0), Vector2(1, 2 * model::kCollinear), Vector2(2, 0)})
                .surfaces()
                .size(),
            4u);
}

// A sole lies on the surface nearest its line: a foot flat on the floor with its toe at a
// valley's corner, or just past it by rounding, is on the floor (not on the ramp that starts
// there); one flat on a plateau with its heel over the ramp below is on the plateau, supported
// from the ridge to the toe.
TEST(Ground, TheSoleLiesOnTheNearestSurface) {
  const double rise = 0.1;
  const model::Ground valley({Vector2(0, 0), Vector2(1, rise), Vector2(2, rise)});
  for (double toe : {0.0, 1e-13, 1e-9}) {
    const model::Ground::Support under = valley.support(Vector2(toe - 0.2, 0), Vector2(toe, 0));
    EXPECT_EQ(under.surface.normal(), Vector2(0, 1)) << toe;
    EXPECT_EQ(under.s_hi, std::min(0.0, -toe)) << toe;
    EXPECT_NEAR(under.s_lo, -0.2, 1e-15) << toe;
  }
  const model::Ground::Support ridge = valley.support(Vector2(0.9, rise), Vector2(1.1, rise));
  EXPECT_EQ(ridge.surface.a, Vector2(1, rise));
  EXPECT_NEAR(ridge.s_lo, -0.1, 1e-15);
  EXPECT_EQ(ridge.s_hi, 0.0);
}

// The lowest point of a sole behind its toe: the heel, or a corner of the profile under the
// sole (a ridge, a riser's top), its clearance the sole's height above it.
TEST(Ground, LowestPointBehindTheToe) {
  const model::Ground stair({Vector2(0, 0), Vector2(1, 0), Vector2(1, 0.12), Vector2(2, 0.12)});
  model::Ground::SolePoint p = stair.lowest_behind_toe(Vector2(0.5, 0.05), Vector2(0.7, 0.02));
  EXPECT_EQ(p.kind, model::Ground::SolePoint::Kind::heel);
  EXPECT_EQ(p.clearance, 0.05);
  // A sole from (0.9, 0.2) to (1.1, 0.1) passes x = 1 at 0.15, 0.03 above the riser's top.
  p = stair.lowest_behind_toe(Vector2(0.9, 0.2), Vector2(1.1, 0.1));
  EXPECT_EQ(p.kind, model::Ground::SolePoint::Kind::riser);
  EXPECT_EQ(p.x, 1.0);
  EXPECT_NEAR(p.clearance, 0.03, 1e-15);
  // Tilted down the other way, the heel is lowest again.
  p = stair.lowest_behind_toe(Vector2(0.9, 0.02), Vector2(1.1, 0.3));
  EXPECT_EQ(p.kind, model::Ground::SolePoint::Kind::heel);
  EXPECT_EQ(p.clearance, 0.02);
  // Over a ridge at (1, 0.1), a sole from (0.9, 0.15) to (1.1, 0.09) is 0.02 above it.
  const model::Ground ridge({Vector2(0, 0), Vector2(1, 0.1), Vector2(2, 0)});
  p = ridge.lowest_behind_toe(Vector2(0.9, 0.15), Vector2(1.1, 0.09));
  EXPECT_EQ(p.kind, model::Ground::SolePoint::Kind::corner);
  EXPECT_EQ(p.x, 1.0);
  EXPECT_NEAR(p.clearance, 0.02, 1e-15);
}

// A foothold whose sole, flat on the surface under its toe, would pass under the profile (the
// toe just past a valley's corner, the heel behind it) is refused naming the ground and where:
// the step's swing toe at 0.5 m on the ramp of slope 1/12 from x = 0.4 m, the 0.3 m foot's heel
// at x = 0.5 − 0.3 cos(atan(1/12)) = 0.201036 m, (0.4 − 0.201036)/12 = 0.0165803 m under y = 0.
TEST(Ground, AFootholdUnderTheProfileIsRefused) {
  const Scenario s =
      load_scenario_text(R"({"kind": "step", "ground": [[0.4, 0], [4, 0.3]]})", "valley.json");
  try {
    plan_of(s, test::table2());
    ADD_FAILURE() << "refused";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "valley.json: ground (reachable on the flat floor): the plan is unreachable: leg 2's "
              "foot with its toe at x = 0.5 m lies 0.0165803 m below the ground at x = 0.201036 m "
              "(flat on the surface under its toe)")
        << e.what();
  }
}

TEST(Ground, ProblemsAreNamed) {
  EXPECT_EQ(model::ground_problem({}), "");
  EXPECT_EQ(model::ground_problem({Vector2(0, 0), Vector2(1, 0)}), "");
  EXPECT_EQ(model::ground_problem({Vector2(0, 0)}),
            "must have at least 2 points (or none: the flat floor y = 0)");
  EXPECT_EQ(model::ground_problem({Vector2(0, 0), Vector2(-1, 0)}),
            "point 1: x must not decrease (x non-decreasing, a riser as two points at one x)");
  EXPECT_EQ(model::ground_problem({Vector2(0, 0), Vector2(1, std::nan(""))}),
            "point 1: coordinates must be finite and within ±1000 m");
  EXPECT_THROW(model::Ground({Vector2(0, 0)}), std::invalid_argument);
}

// The file field reaches the plan: a walk's footholds lie on the profile, each foot flat on
// the segment under its toe, and the hip is hip_height above the stance foot's ground.
TEST(Ground, ScenarioFieldPlacesTheFootholds) {
  const Scenario s = load_scenario_text(
      R"({"kind": "walk", "steps": 2, "ground": [[-5, 0.1], [0.25, 0.1], [5, 0.1]]})", "up.json");
  EXPECT_EQ(s.ground.points().size(), 3u);
  const control::GaitPlan plan = plan_of(s, test::table2());
  for (const control::GaitPhase& ph : plan.phases)
    for (int j = 0; j < model::kNlegs; ++j) {
      if (!model::in_contact(ph.phase, j)) continue;
      EXPECT_NEAR(control::toe_of(test::table2().legs[j][2], ph.feet[j]).y(), 0.1, 1e-15);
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
