#include "model/robot.hpp"

namespace biped9::model {

double Robot::total_mass() const {
  double m = torso.mass;
  for (const auto& leg : legs)
    for (const Link& link : leg) m += link.mass;
  return m;
}

Robot Robot::table2() {
  const Link thigh{0.58, 9.5, 0.29196, 0.5};
  const Link shank{0.58, 7.5, 0.2225, 0.5};
  const Link foot{0.30, 1.5, 0.01186, 0.5};
  Robot robot;
  robot.torso = Torso{0.42, 53.0, 3.7541, Vector2(0.0, 0.21)};
  robot.legs = {{{thigh, shank, foot}, {thigh, shank, foot}}};
  robot.gravity = 9.81;
  return robot;
}

Torso Torso::table1(Vector2 r_cv) {
  return Torso{0.42, 58.0, 4.20, r_cv};
}

}  // namespace biped9::model
