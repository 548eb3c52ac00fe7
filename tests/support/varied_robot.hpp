// A robot whose every parameter differs from Table II's (lengths, masses, inertias, CoM
// fractions off the midpoint, the torso's CoM off its axis, gravity), by up to ±30 %, for tests
// where a parameter written in the wrong place must show.
#pragma once

#include <random>

#include "model/robot.hpp"

namespace biped9::test {

inline model::Robot varied_robot(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.7, 1.3);
  model::Robot r = model::Robot::table2();
  r.gravity *= u(rng);
  r.torso = {r.torso.length * u(rng), r.torso.mass * u(rng), r.torso.inertia * u(rng),
             model::Vector2(0.1 * (u(rng) - 1.0), 0.21 * u(rng))};
  for (auto& leg : r.legs)
    for (model::Link& link : leg)
      link = {link.length * u(rng), link.mass * u(rng), link.inertia * u(rng), 0.5 * u(rng)};
  return r;
}

}  // namespace biped9::test
