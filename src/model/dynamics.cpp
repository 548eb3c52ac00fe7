// Flight (41):        H q̈ = τ − b,                      b = C_T q̇ + g_T
// Contact (49), KKT:  [[H, −J_aᵀ], [J_a, 0]] (q̈, F_a) = (τ − b, −J̇_a q̇ − γ_a)
//   solved by the Schur complement: A = J_a H⁻¹ J_aᵀ,  A F_a = −J̇_a q̇ − γ_a − J_a H⁻¹ (τ − b),
//   q̈ = H⁻¹ (τ − b + J_aᵀ F_a), with J_a the rows of the held feet.
// Inverse dynamics, single support on leg j: the torso rows of (49) give J_cj,tᵀ F = (H q̈ + b)_t
// (J_cj,t = [[1, 0, J_x], [0, 1, J_y], [0, 0, 1]], always invertible); the leg rows give
// τ_j = (H q̈ + b)_j − J_cj,mᵀ F and τ of the swing leg (H q̈ + b) on its rows.
#include "model/dynamics.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace biped9::model {

VectorQ forward_dynamics_flight(const Data& data, const VectorQ& tau) {
  return data.H.llt().solve(tau - data.C_qd - data.g);
}

ContactDynamics forward_dynamics_contact(const Data& data, const VectorQ& tau, Contacts contacts,
                                         const VectorC& gamma) {
  using RowsA = Eigen::Matrix<double, Eigen::Dynamic, kNq, 0, kNc, kNq>;
  using SquareA = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kNc, kNc>;
  using VecA = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kNc, 1>;

  const int n = 3 * contacts.count();
  RowsA J_a(n, kNq);
  VecA c_a(n);
  for (int j = 0, r = 0; j < kNlegs; ++j) {
    if (!contacts.held(j)) continue;
    J_a.middleRows<3>(r) = data.Jc.middleRows<3>(3 * j);
    c_a.segment<3>(r) = -data.Jcdot_qd.segment<3>(3 * j) - gamma.segment<3>(3 * j);
    r += 3;
  }
  const Eigen::LLT<MatrixQ> llt(data.H);
  const VectorQ rhs = tau - data.C_qd - data.g;
  ContactDynamics out;
  out.F_c.setZero();
  if (n == 0) {
    out.qdd = llt.solve(rhs);
    return out;
  }
  const Eigen::Matrix<double, kNq, Eigen::Dynamic, 0, kNq, kNc> Hinv_JT =
      llt.solve(J_a.transpose());
  const SquareA A = J_a * Hinv_JT;
  const VecA F_a = A.ldlt().solve(c_a - J_a * llt.solve(rhs));
  out.qdd = llt.solve(rhs + J_a.transpose() * F_a);
  for (int j = 0, r = 0; j < kNlegs; ++j) {
    if (!contacts.held(j)) continue;
    out.F_c.segment<3>(3 * j) = F_a.segment<3>(r);
    r += 3;
  }
  return out;
}

SingleSupportWrench inverse_dynamics_single(const Data& data, int leg, const VectorQ& qdd) {
  const VectorQ w = data.H * qdd + data.C_qd + data.g;
  const auto J = data.Jc.middleRows<3>(3 * leg);
  SingleSupportWrench out;
  out.F_c = J.leftCols<3>().transpose().partialPivLu().solve(w.head<3>());
  out.tau_m = w.tail<6>();
  out.tau_m.segment<3>(3 * leg) -= J.middleCols<3>(leg_offset(leg)).transpose() * out.F_c;
  return out;
}

}  // namespace biped9::model
