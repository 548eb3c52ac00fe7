// Plastic impact at touchdown: H (q̇⁺ − q̇⁻) = J_aᵀ Λ with J_a q̇⁺ = 0 for the feet held after it
// (J_a: their rows of J_c). Λ = −(J_a H⁻¹ J_aᵀ)⁻¹ J_a q̇⁻ is the impulse (N·s, Σ0, at the toes);
// the kinetic energy lost is ½ (q̇⁻ − q̇⁺)ᵀ H (q̇⁻ − q̇⁺) ≥ 0.
#pragma once

#include "model/data.hpp"
#include "model/dynamics.hpp"

namespace biped9::sim {

struct Impact {
  model::VectorQ qd_plus;
  model::VectorC impulse;  // zero on the rows of free feet
};

// `d` holds the terms at the pre-impact state.
Impact plastic_impact(const model::Data& d, model::Contacts after);

}  // namespace biped9::sim
