// g_T, paper (42)–(43): g_T = ∂V/∂q with V = g Σ_b m_b y_b over the bodies' CoMs (torso and
// links), so g_T = g Σ_b m_b (row y of J_b)ᵀ with J_b the CoM Jacobian on q (mmJ_v on a leg's
// columns q_pj, the torso's of (16)). H_T's y_v column gives the same sum: with (40) as
// H_T = Σ_b m_b J_bᵀ J_b + I_b J_ωbᵀ J_ωb, and J_b e_yv = (0, 1) (moving the hip moves every
// point with it) and J_ωb e_yv = 0,
//   H_T e_yv = Σ_b m_b J_bᵀ (0, 1) = Σ_b m_b (row y of J_b)ᵀ,   so   g_T = g H_T e_yv.
#include "model/terms.hpp"

namespace biped9::model {

void compute_gravity(const Robot& robot, Data& data) {
  data.g = robot.gravity * data.H.col(1);
}

}  // namespace biped9::model
