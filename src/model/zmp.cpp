// A wrench (f, τ_a) about a point a has the moment τ_p = τ_a + (a − p) × f about p. On the line
// y = y_g, p = (x_p, y_g), it vanishes at
//   x_p = a_x + (τ_a − (a_y − y_g) f_x) / f_y      (f_y > 0),
// the zero-moment point: on flat ground, the centre of pressure of the ground's reaction, which
// is either the toe wrenches' resultant or, by Newton and Euler on the whole robot
// (centroidal.cpp), (ḣ_lin − M g⃗, k̇_G) about p_G. The centroidal moment pivot is the same point
// with τ_G = 0:
//   x_cmp = x_G − (y_G − y_g) f_x / f_y   (Popovic, Goswami and Herr, IJRR 24, 2005).
#include "model/zmp.hpp"

namespace biped9::model {

PlanarWrench contact_wrench(const Data& data, const VectorC& F_c, const Vector2& point) {
  PlanarWrench w{Vector2::Zero(), 0.0, point};
  for (int j = 0; j < kNlegs; ++j) {
    const Vector2 f = F_c.segment<2>(3 * j);
    w.force += f;
    w.moment += cross(data.leg[j].toe.p - point, f) + F_c(3 * j + 2);
  }
  return w;
}

PlanarWrench ground_reaction(const Centroidal& c, const Vector3& hdot, double gravity) {
  return {hdot.head<2>() + Vector2(0.0, c.mass * gravity), hdot(2), c.com};
}

std::optional<Vector2> zero_moment_point(const PlanarWrench& w, double y_ground) {
  if (!(w.force.y() > 0.0)) return std::nullopt;
  const double x = w.point.x() + (w.moment - (w.point.y() - y_ground) * w.force.x()) / w.force.y();
  return Vector2(x, y_ground);
}

std::optional<Vector2> centroidal_moment_pivot(const Vector2& com, const Vector2& force,
                                               double y_ground) {
  return zero_moment_point(PlanarWrench{force, 0.0, com}, y_ground);
}

}  // namespace biped9::model
