// The ground profile (docs/CONVENTIONS.md "Contact"): a polyline in Σ0 (m) with x non-decreasing
// (two points with the same x make a vertical riser), extended horizontally beyond its ends.
// The default, no points, is the flat floor y = 0. Every layer that touches the ground (the
// simulator's events and checks, the plans' footholds, the frames, the Box2D ragdoll) takes it.
//
// A foot lies behind its toe (its heel at smaller x when flat), so the surface under a point x
// is the non-vertical segment with x_a < x ≤ x_b (at a riser, the one ending at its x): its
// unit tangent t = (b − a)/|b − a| (pointing +x) and normal n = (−t_y, t_x) (pointing up).
#pragma once

#include <string>
#include <vector>

#include "model/robot.hpp"

namespace biped9::sim {

// A non-vertical piece of the surface, a.x < b.x (an end beyond the polyline's last point is
// at ±kGroundReach).
struct GroundSegment {
  model::Vector2 a, b;
  model::Vector2 tangent() const { return (b - a).normalized(); }
  model::Vector2 normal() const {
    const model::Vector2 t = tangent();
    return {-t.y(), t.x()};
  }
  double angle() const;  // of the tangent from +x, rad, in (−π/2, π/2)
  double height(double x) const { return a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x()); }
};

// How far the horizontal extensions reach, m: far beyond any run (kMaxDuration at any speed
// the legs can reach).
constexpr double kGroundReach = 1e4;
// At most this many points (a file's size bounded), and coordinates within ± kGroundReach / 10.
constexpr int kMaxGroundPoints = 10000;

class Ground {
 public:
  Ground() = default;  // flat, y = 0
  // Throws std::invalid_argument with ground_problem's reason.
  explicit Ground(std::vector<model::Vector2> points);

  const std::vector<model::Vector2>& points() const { return points_; }
  bool flat() const;  // every point at y = 0 (or none)

  // The segment under x (see above).
  GroundSegment segment_under(double x) const;
  // The surface height under x: that segment's height at x.
  double height(double x) const { return segment_under(x).height(x); }
  // How far P is above the surface under its x, m (negative: below).
  double clearance(const model::Vector2& p) const { return p.y() - height(p.x()); }
  // The mean surface height over [x0, x1] (the integral of height / (x1 − x0)); height(x0)
  // when the interval is empty (x1 ≤ x0 in floating point).
  double mean_height(double x0, double x1) const;
  // The surface from x0 to x1 as a polyline to draw: (x0, height(x0)), the points strictly
  // between (a riser as its two points), (x1, height(x1)).
  std::vector<model::Vector2> profile(double x0, double x1) const;
  // The part of a sole from `heel` to `toe` (Σ0) that the segment under the toe supports, as
  // the interval [s_lo, s_hi] of s in p = toe + s t (s ≤ 0 towards the heel): the sole clipped
  // to the segment's ends.
  std::pair<double, double> supported(const model::Vector2& heel, const model::Vector2& toe) const;

 private:
  std::vector<model::Vector2> points_;
};

// What is wrong with POINTS as a ground profile, "" when nothing: at least 2 points (none for
// the flat default), finite coordinates within ± kGroundReach / 10, x non-decreasing, at most
// two points at one x (one riser), at most kMaxGroundPoints.
std::string ground_problem(const std::vector<model::Vector2>& points);

}  // namespace biped9::sim
