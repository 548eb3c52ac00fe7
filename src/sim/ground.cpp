// The ground profile: the segment under x by binary search over the points (x non-decreasing),
// the horizontal extensions y = y_0 for x ≤ x_0 and y = y_n for x > x_n.
#include "sim/ground.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace biped9::sim {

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

Ground::Ground(std::vector<Vector2> points) : points_(std::move(points)) {
  if (const std::string why = ground_problem(points_); !why.empty())
    throw std::invalid_argument(why);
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

std::pair<double, double> Ground::supported(const Vector2& heel, const Vector2& toe) const {
  const GroundSegment seg = segment_under(toe.x());
  const Vector2 t = seg.tangent();
  const double s_heel = (heel - toe).dot(t);
  const double s_a = (seg.a - toe).dot(t), s_b = (seg.b - toe).dot(t);
  return {std::max(std::min(s_heel, 0.0), s_a), std::min(std::max(s_heel, 0.0), s_b)};
}

}  // namespace biped9::sim
