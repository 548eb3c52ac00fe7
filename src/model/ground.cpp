// The ground profile: the segment under x by binary search over the points (x non-decreasing),
// the horizontal extensions y = y_0 for x ≤ x_0 and y = y_n for x > x_n. The surfaces join
// the extended profile's segments left to right while every point of a run lies within
// kCollinear of the chord from its first point to its last (a riser ends a run).
#include "model/ground.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace biped9::model {

using model::Vector2;

double GroundSegment::angle() const {
  return std::atan2(b.y() - a.y(), b.x() - a.x());
}

std::string ground_problem(const std::vector<Vector2>& points) {
  if (points.empty()) return "";
  if (points.size() < 2) return "must have at least 2 points (or none: the flat floor y = 0)";
  if (points.size() > std::size_t(kMaxGroundPoints))
    return "must have at most " + std::to_string(kMaxGroundPoints) + " points (got " +
           std::to_string(points.size()) + ")";
  const double limit = 0.1 * kGroundReach;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string at = "point " + std::to_string(i);
    if (!points[i].allFinite() || points[i].cwiseAbs().maxCoeff() > limit) {
      std::ostringstream s;
      s << at << ": coordinates must be finite and within ±" << limit << " m";
      return s.str();
    }
    if (i == 0) continue;
    if (points[i].x() < points[i - 1].x())
      return at + ": x must not decrease (x non-decreasing, a riser as two points at one x)";
    if (i >= 2 && points[i].x() == points[i - 2].x())
      return at + ": three points at one x (a riser is two)";
  }
  if (points.front().x() == points.back().x()) return "must span some x (all points at one x)";
  return "";
}

Ground::Ground() {
  join_surfaces();
}

Ground::Ground(std::vector<Vector2> points) : points_(std::move(points)) {
  if (const std::string why = ground_problem(points_); !why.empty())
    throw std::invalid_argument(why);
  join_surfaces();
}

std::vector<Vector2> Ground::extended() const {
  const double y0 = points_.empty() ? 0.0 : points_.front().y();
  const double y1 = points_.empty() ? 0.0 : points_.back().y();
  std::vector<Vector2> p = {Vector2(-kGroundReach, y0)};
  p.insert(p.end(), points_.begin(), points_.end());
  p.emplace_back(kGroundReach, y1);
  return p;
}

namespace {

// Whether P[i..j] lie within kCollinear of the chord P_i P_j (a chord of no length: its
// points are one).
bool collinear(const std::vector<Vector2>& p, std::size_t i, std::size_t j) {
  const Vector2 c = p[j] - p[i];
  const double length = c.norm();
  for (std::size_t m = i + 1; m < j && length > 0; ++m) {
    const Vector2 r = p[m] - p[i];
    if (std::abs(c.x() * r.y() - c.y() * r.x()) > kCollinear * length) return false;
  }
  return true;
}

}  // namespace

void Ground::join_surfaces() {
  const std::vector<Vector2> p = extended();
  surface_of_.assign(p.size() - 1, -1);
  std::size_t start = 0;  // the current run's first point
  for (std::size_t k = 0; k + 1 < p.size(); ++k) {
    if (p[k].x() == p[k + 1].x() && p[k].y() != p[k + 1].y()) {  // a riser ends the run
      start = k + 1;
      continue;
    }
    if (start == k || !collinear(p, start, k + 1)) {
      start = k;
      surfaces_.push_back({p[k], p[k + 1]});
    }
    surfaces_.back().b = p[k + 1];
    surface_of_[k] = int(surfaces_.size()) - 1;
  }
}

std::size_t Ground::index_under(double x) const {
  if (points_.empty() || x <= points_.front().x()) return 0;
  if (x > points_.back().x()) return points_.size();
  return std::size_t(std::lower_bound(points_.begin(), points_.end(), x,
                                      [](const Vector2& p, double v) { return p.x() < v; }) -
                     points_.begin());
}

bool Ground::flat() const {
  return std::all_of(points_.begin(), points_.end(), [](const Vector2& p) { return p.y() == 0; });
}

GroundSegment Ground::segment_under(double x) const {
  if (points_.empty()) return {Vector2(-kGroundReach, 0), Vector2(kGroundReach, 0)};
  const Vector2 &first = points_.front(), &last = points_.back();
  if (x <= first.x()) return {Vector2(-kGroundReach, first.y()), first};
  if (x > last.x()) return {last, Vector2(kGroundReach, last.y())};
  // The first point with x_b ≥ x; its predecessor has x_a < x (x > x_0).
  const auto b = std::lower_bound(points_.begin(), points_.end(), x,
                                  [](const Vector2& p, double v) { return p.x() < v; });
  return {*(b - 1), *b};
}

std::vector<Vector2> Ground::profile(double x0, double x1) const {
  std::vector<Vector2> out = {{x0, height(x0)}};
  for (const Vector2& p : points_)
    if (p.x() > x0 && p.x() < x1) out.push_back(p);
  out.emplace_back(x1, height(x1));
  return out;
}

double Ground::mean_height(double x0, double x1) const {
  if (!(x1 > x0)) return height(x0);
  // The trapezoids between x0, the points inside (x0, x1) and x1.
  double area = 0.0, x = x0, y = height(x0);
  for (const Vector2& p : points_)
    if (p.x() > x0 && p.x() < x1) {
      area += 0.5 * (y + segment_under(p.x()).height(p.x())) * (p.x() - x);
      x = p.x();
      y = segment_under(std::nextafter(x, x1)).height(x);
    }
  area += 0.5 * (y + height(x1)) * (x1 - x);
  return area / (x1 - x0);
}

Ground::Support Ground::support(const Vector2& heel, const Vector2& toe) const {
  // The surfaces under the sole's x span, from the toe's to the heel's (the segments under a
  // point are never risers: the loop's ends have a surface).
  const long k_heel = long(index_under(heel.x())), k_toe = long(index_under(toe.x()));
  const long step = k_heel <= k_toe ? -1 : 1;
  const GroundSegment* best = nullptr;
  double best_distance = 0.0;
  for (long k = k_toe; k != k_heel + step; k += step) {
    if (surface_of_[std::size_t(k)] < 0) continue;
    const GroundSegment& s = surfaces_[std::size_t(surface_of_[std::size_t(k)])];
    if (&s == best) continue;
    const Vector2 n = s.normal();
    const double d = std::max(std::abs(n.dot(heel - s.a)), std::abs(n.dot(toe - s.a)));
    if (!best || d < best_distance) {
      best = &s;
      best_distance = d;
    }
  }
  const Vector2 t = best->tangent();
  const double s_heel = (heel - toe).dot(t);
  const double s_a = (best->a - toe).dot(t), s_b = (best->b - toe).dot(t);
  return {*best, std::max(std::min(s_heel, 0.0), s_a), std::min(std::max(s_heel, 0.0), s_b)};
}

Ground::SolePoint Ground::lowest_behind_toe(const Vector2& heel, const Vector2& toe) const {
  SolePoint low{SolePoint::Kind::heel, heel.x(), clearance(heel)};
  const double x_lo = std::min(heel.x(), toe.x()), x_hi = std::max(heel.x(), toe.x());
  // The corners strictly inside (x_lo, x_hi), where the sole's height is its chord's.
  for (auto p = std::upper_bound(points_.begin(), points_.end(), x_lo,
                                 [](double v, const Vector2&q) { return v < q.x(); });
       p != points_.end() && p->x() < x_hi; ++p) {
    const double y = heel.y() + (toe.y() - heel.y()) * (p->x() - heel.x()) / (toe.x() - heel.x());
    const bool riser = (p != points_.begin() && (p - 1)->x() == p->x()) ||
                       (p + 1 != points_.end() && (p + 1)->x() == p->x());
    if (y - p->y() < low.clearance)
      low = {riser ? SolePoint::Kind::riser : SolePoint::Kind::corner, p->x(), y - p->y()};
  }
  return low;
}

}  // namespace biped9::model
