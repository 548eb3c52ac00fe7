// Plastic impact at touchdown with unilateral contacts. For a set A of feet held after it
// (J_A: their rows of J_c):
//   H (q̇⁺ − q̇⁻) = J_Aᵀ Λ,   J_A q̇⁺ = 0   ⇒   Λ = −(J_A H⁻¹ J_Aᵀ)⁻¹ J_A q̇⁻
// (N·s, Σ0, at the toes); the kinetic energy lost is ½ (q̇⁻ − q̇⁺)ᵀ H (q̇⁻ − q̇⁺) ≥ 0.
// The ground can push a foot but not pull it: of the touching feet, A is the largest set whose
// normal impulses n_j · Λ_j are all non-negative and whose other feet leave the ground afterwards
// (their toes' velocity along n_j in q̇⁺ not negative), the complementarity of a rigid unilateral
// impact; n_j is the normal of the ground surface foot j lies on (Ground::support).
#pragma once

#include <array>

#include "model/data.hpp"
#include "model/dynamics.hpp"

namespace biped9::sim {

struct Impact {
  model::VectorQ qd_plus;
  model::VectorC impulse;  // zero on the rows of free feet
  model::Contacts held;    // the feet held after the impact
};

// Impulses smaller than the robot's weight acting for this long count as zero, s; toe
// velocities below kSeparationSpeed (m/s) as at rest.
constexpr double kImpulseTime = 1e-6;
constexpr double kSeparationSpeed = 1e-9;

// `d` holds the terms at the pre-impact state. The impact with exactly the feet in `held` kept
// on the ground:
Impact impact_holding(const model::Data& d, model::Contacts held);
// The unilateral impact of the feet in `touching` (on the ground at the impact: held before it
// or landing now); `weight` (N) scales the tolerance of a zero impulse; `normal`: the unit
// normal of the ground under each toe, Σ0.
Impact plastic_impact(const model::Data& d, model::Contacts touching, double weight,
                      const std::array<model::Vector2, model::kNlegs>& normal);

}  // namespace biped9::sim
