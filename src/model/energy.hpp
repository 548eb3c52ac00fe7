// Energy and momenta of the whole robot, summed body by body (not from H_T: the tests set one
// against the other). Σ0; J, m, m/s, kg·m/s, kg·m²/s.
#pragma once

#include "model/data.hpp"

namespace biped9::model {

struct Energetics {
  double kinetic;    // Σ ½ m |v_cm|² + ½ I ω²
  double potential;  // Σ m g y_cm
  Vector2 com;       // centre of mass
  Vector2 com_velocity;
  Vector2 linear_momentum;  // M · com_velocity
  double angular_momentum;  // about the CoM, around z
};

// Needs forward_kinematics on data.
Energetics compute_energetics(const Robot& robot, const Data& data);

}  // namespace biped9::model
