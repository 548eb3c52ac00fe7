// The zero-moment point (ZMP) and the centroidal moment pivot (CMP) on flat ground y = y_ground
// (zmp.cpp), from the toe wrenches or from the centroidal momentum rate and gravity. Σ0.
#pragma once

#include <optional>

#include "model/centroidal.hpp"

namespace biped9::model {

// A wrench in the plane: a force (N) and its moment about `point` (N·m, around +z).
struct PlanarWrench {
  Vector2 force;
  double moment;
  Vector2 point;
};

// The resultant of the toe wrenches F_c = (f_x1, f_y1, n1, f_x2, f_y2, n2) about `point`
// (forward_kinematics done on data): (Σ f_j, Σ (p_cj − point) × f_j + n_j).
PlanarWrench contact_wrench(const Data& data, const VectorC& F_c, const Vector2& point);

// The ground's reaction that the motion needs, about p_G: (ḣ_lin − M g⃗, k̇_G), g⃗ = (0, −g).
PlanarWrench ground_reaction(const Centroidal& c, const Vector3& hdot, double gravity);

// The point of y = y_ground about which the wrench has no moment: on flat ground the centre of
// pressure of the ground's reaction (all feet together). None unless the force pushes up (f_y > 0).
std::optional<Vector2> zero_moment_point(const PlanarWrench& w, double y_ground);

// Where the line through p_G along the reaction's force meets y = y_ground: the ZMP of the same
// force without the moment about G (the two agree when k̇_G = 0). None unless f_y > 0.
std::optional<Vector2> centroidal_moment_pivot(const Vector2& com, const Vector2& force,
                                               double y_ground);

}  // namespace biped9::model
