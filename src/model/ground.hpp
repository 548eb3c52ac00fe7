// The ground profile (docs/CONVENTIONS.md "Contact"): a polyline in Σ0 (m) with x non-decreasing
// (two points with the same x make a vertical riser), extended horizontally beyond its ends.
// The default, no points, is the flat floor y = 0. Every layer that touches the ground (the
// simulator's events and checks, the plans' footholds, the frames, the Box2D ragdoll) takes it.
//
// A foot lies behind its toe (its heel at smaller x when flat), so the segment under a point x
// is the non-vertical segment with x_a < x ≤ x_b (at a riser, the one ending at its x): its
// unit tangent t = (b − a)/|b − a| (pointing +x) and normal n = (−t_y, t_x) (pointing up).
// A surface is a maximal run of collinear segments (within kCollinear, the horizontal
// extensions included), one straight piece however many points describe it: a sole lies on
// the surface nearest its line and is supported where it is over that surface.
#pragma once

#include <string>
#include <vector>

#include "model/robot.hpp"

namespace biped9::model {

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
// A point within this distance of the chord of its neighbours' run is on it (collinear), m:
// above the rounding of coordinates within ±kGroundReach (~2e-12 m), far below
// kFootBelowGround, so that a surface deviates from the profile by nothing a foot can feel.
constexpr double kCollinear = 1e-10;
// How far below the ground a point of a foot may be, m: the rounding of a foot lying on the
// ground (a held sole, a heel resting on it at the end of a heel-first swing: ≤ 5e-12 m
// measured) with a wide margin. A free foot's heel or sole going further is an event that
// stops the run (simulator.hpp), a foothold whose sole would is refused (gait.hpp).
constexpr double kFootBelowGround = 1e-9;
// How far under the ground a free foot's heel or sole is when its event is located, m: half of
// kFootBelowGround, so that a foot held where its heel landed (simulator.cpp, kFlatLanding),
// which then moves by the constraint's drift (≤ 1e-12 m measured), stays within it.
constexpr double kSoleEventDepth = 0.5 * kFootBelowGround;
// At most this many points (a file's size bounded), and coordinates within ± kGroundReach / 10.
constexpr int kMaxGroundPoints = 10000;

class Ground {
 public:
  Ground();  // flat, y = 0
  // Throws std::invalid_argument with ground_problem's reason.
  explicit Ground(std::vector<model::Vector2> points);

  const std::vector<model::Vector2>& points() const { return points_; }
  // The straight surfaces, left to right: each run's chord, from its first point to its last.
  const std::vector<GroundSegment>& surfaces() const { return surfaces_; }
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
  // The surface containing the segment under x.
  const GroundSegment& surface_under(double x) const {
    return surfaces_[std::size_t(surface_of_[index_under(x)])];
  }
  // What supports a sole from `heel` to `toe` (Σ0): of the surfaces under its x span, the one
  // nearest its line (the least of the larger distance of heel and toe from it; on a tie the
  // one nearer the toe), and the part of the sole over it as [s_lo, s_hi] of s in p = toe + s t
  // (t that surface's tangent, s ≤ 0 towards the heel): the sole clipped to its ends.
  struct Support {
    GroundSegment surface;
    double s_lo, s_hi;
  };
  Support support(const model::Vector2& heel, const model::Vector2& toe) const;
  // The lowest point of a sole from `heel` to `toe` but its toe (whose touchdown is the
  // simulator's event): the heel or a corner of the profile strictly between them in x (a
  // riser's, either of its two), its clearance (m, the sole's height there above the corner).
  struct SolePoint {
    enum class Kind { heel, corner, riser } kind;
    double x, clearance;
  };
  SolePoint lowest_behind_toe(const model::Vector2& heel, const model::Vector2& toe) const;

 private:
  // The index of the segment under x in the profile extended to ±kGroundReach: 0 the left
  // extension, i the segment ending at points_[i − 1]… (points_.size() the right extension).
  std::size_t index_under(double x) const;
  // The profile with its extensions' far ends, P_0 = (−kGroundReach, y_0) … P_n+1.
  std::vector<model::Vector2> extended() const;
  void join_surfaces();

  std::vector<model::Vector2> points_;
  std::vector<GroundSegment> surfaces_;  // never empty (the flat floor: one)
  std::vector<int> surface_of_;          // per extended segment; -1 for a riser
};

// What is wrong with POINTS as a ground profile, "" when nothing: at least 2 points (none for
// the flat default), finite coordinates within ± kGroundReach / 10, x non-decreasing, at most
// two points at one x (one riser), at most kMaxGroundPoints.
std::string ground_problem(const std::vector<model::Vector2>& points);

}  // namespace biped9::model
