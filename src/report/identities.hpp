// The model's identities, checked at states sampled from a run of the simulator: the terms of
// (41) computed by src/model against independent references (energy summed body by body, and
// derivatives by central differences of the potential, of H_T and of the toe poses).
#pragma once

#include <vector>

#include "model/robot.hpp"
#include "sim/checks.hpp"
#include "sim/simulator.hpp"

namespace biped9::report {

// `count` states evenly spaced over `samples` (all of them when there are fewer), and per
// identity the worst value over them, with its time:
//   H_T symmetric: max|H − Hᵀ| / max|H| ≤ 1e-14
//   H_T positive definite: λ_min(H) / λ_max(H) ≥ 1e-12 (λ from Eigen's self-adjoint solver)
//   ½ q̇ᵀ H_T q̇ = Σ ½ m |v_cm|² + ½ I ω²: |difference| / K ≤ 1e-12
//   Ḣ_T − 2 C_T skew, Ḣ_T = |q̇| (H(q + h u) − H(q − h u)) / 2h with u = q̇ / |q̇|:
//     max|N + Nᵀ| / max(|Ḣ|, |C|) ≤ 1e-7 (N = Ḣ_T − 2 C_T)
//   g_T = ∂V/∂q by central differences: max|g − ∇V| / max(1, |g|) ≤ 1e-8
//   J_c = ∂(toe x, toe y, foot angle)/∂q by central differences: likewise ≤ 1e-8
// Dimensionless values; an empty `samples` gives no checks.
std::vector<sim::Check> model_identity_checks(const model::Robot& robot,
                                              const std::vector<sim::Sample>& samples,
                                              int count = 10);

}  // namespace biped9::report
