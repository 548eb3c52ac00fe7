// Reproducible random states of the biped for the identity tests.
#pragma once

#include <random>

#include "model/robot.hpp"

namespace biped9::test {

struct State {
  model::VectorQ q, qd;
};

// Joint angles within ±1.2 rad, torso anywhere near the origin, velocities of a brisk gait.
inline State random_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  State s;
  s.q << 3 * u(rng), 1.0 + 0.3 * u(rng), 0.8 * u(rng), 1.2 * u(rng), 1.2 * u(rng), 1.2 * u(rng),
      1.2 * u(rng), 1.2 * u(rng), 1.2 * u(rng);
  for (int i = 0; i < model::kNq; ++i) s.qd(i) = 2.0 * u(rng);
  return s;
}

// Joint torques of a brisk gait: τ = (0, 0, 0, τ_m), τ_m uniform in ±50 N·m.
inline model::VectorQ random_actuation(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  model::VectorQ tau = model::VectorQ::Zero();
  for (int k = 3; k < model::kNq; ++k) tau(k) = u(rng);
  return tau;
}

}  // namespace biped9::test
