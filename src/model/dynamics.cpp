// Flight (41):        H q̈ = τ − b,                      b = C_T q̇ + g_T
// Contact (49), KKT:  [[H, −J_aᵀ], [J_a, 0]] (q̈, F_a) = (τ − b, −J̇_a q̇ − γ_a)
//   with J_a the rows of the held feet, solved by the Schur complement A = J_a H⁻¹ J_aᵀ:
//   A F_a = −J̇_a q̇ − γ_a − J_a H⁻¹ (τ − b),   q̈ = H⁻¹ (τ − b + J_aᵀ F_a).
// H⁻¹ through the blocks of H_T (40): the legs couple only through the torso, so with
//   G_j = H_Aj H_fbj⁻¹ and the torso's Schur complement H̃ = H_tt − Σ_j G_j H_Ajᵀ (SPD),
//   H x = y  ⇔  x_t = H̃⁻¹ (y_t − Σ_j G_j y_j),   x_j = H_fbj⁻¹ (y_j − H_Ajᵀ x_t)
// (block elimination of the legs; the 3×3 inverses in closed form). Foot j's rows of J_c are
// [J_tj | J_mj] on (q_t, q_j) and zero on the other leg, so H⁻¹ J_aᵀ is never formed: with
//   P_j = J_tjᵀ − G_j J_mjᵀ,   K_j = J_mj H_fbj⁻¹,   s = (τ − b)_t − Σ_j G_j (τ − b)_j,
//   A = Pᵀ H̃⁻¹ P + diag_j(K_j J_mjᵀ),   J_a H⁻¹ (τ − b) = Pᵀ H̃⁻¹ s + (K_j (τ − b)_j)_j
// (P = [P_j] over the held feet; H_fbj symmetric makes J_mj H_fbj⁻¹ H_Ajᵀ = (G_j J_mjᵀ)ᵀ).
// Inverse dynamics, single support on leg j: the torso rows of (49) give J_cj,tᵀ F = (H q̈ + b)_t
// (J_cj,t = [[1, 0, J_x], [0, 1, J_y], [0, 0, 1]], always invertible); the leg rows give
// τ_j = (H q̈ + b)_j − J_cj,mᵀ F and τ of the swing leg (H q̈ + b) on its rows.
#include "model/dynamics.hpp"

#include <Eigen/Cholesky>

namespace biped9::model {
namespace {

using Matrix3 = Eigen::Matrix3d;

// H_T⁻¹ by block elimination of the legs (40). Keeps a reference to H.
class MassMatrixSolver {
 public:
  explicit MassMatrixSolver(const MatrixQ& H) : H_(H) {
    Matrix3 H_tilde = H.topLeftCorner<3, 3>();
    for (int j = 0; j < kNlegs; ++j) {
      const int o = leg_offset(j);
      H_fb_inv_[j] = inverse_symmetric_3x3(H.block<3, 3>(o, o));
      // H_Aj's ψ_v row is H_fbj's first row (40), so G_j's is e_0ᵀ and G_j H_Ajᵀ's ψ_v row and
      // column are H_Aj's first column.
      const auto H_A = H.block<3, 3>(0, o);
      G_[j].topRows<2>().noalias() = H_A.topRows<2>() * H_fb_inv_[j];
      G_[j].row(2) << 1.0, 0.0, 0.0;
      H_tilde.topLeftCorner<2, 2>().noalias() -= G_[j].topRows<2>() * H_A.topRows<2>().transpose();
      H_tilde.col(2) -= H_A.col(0);
      H_tilde.row(2).head<2>() -= H_A.col(0).head<2>().transpose();
    }
    H_tilde_inv_ = inverse_symmetric_3x3(H_tilde);
  }

  // The torso's reduced right-hand side y_t − Σ_j G_j y_j.
  Vector3 reduce(const VectorQ& y) const {
    Vector3 y_t = y.head<3>();
    for (int j = 0; j < kNlegs; ++j) {
      y_t.head<2>().noalias() -= G_[j].topRows<2>() * y.segment<3>(leg_offset(j));
      y_t(2) -= y(leg_offset(j));  // G_j's ψ_v row is e_0ᵀ
    }
    return y_t;
  }

  // H⁻¹ y.
  VectorQ solve(const VectorQ& y) const {
    VectorQ x;
    x.head<3>().noalias() = H_tilde_inv_ * reduce(y);
    for (int j = 0; j < kNlegs; ++j) {
      const int o = leg_offset(j);
      const Vector3 y_j = y.segment<3>(o) - H_.block<3, 3>(o, 0) * x.head<3>();
      x.segment<3>(o).noalias() = H_fb_inv_[j] * y_j;
    }
    return x;
  }

  const Matrix3& G(int j) const { return G_[j]; }
  const Matrix3& H_fb_inv(int j) const { return H_fb_inv_[j]; }
  const Matrix3& H_tilde_inv() const { return H_tilde_inv_; }

 private:
  const MatrixQ& H_;
  std::array<Matrix3, kNlegs> H_fb_inv_, G_;
  Matrix3 H_tilde_inv_;
};

// A x = r for the SPD Schur complement A of N constraint rows. One foot: A is 3×3 and never
// singular (J_cj,t is invertible), so solve_3x3 (the constraint residual that of a
// backward-stable solve). Both feet: Eigen's pivoting LDLT.
template <int N>
Eigen::Matrix<double, N, 1> solve_schur(const Eigen::Matrix<double, N, N>& A,
                                        const Eigen::Matrix<double, N, 1>& r) {
  if constexpr (N == 3) {
    return solve_3x3(A, r);
  } else {
    return A.ldlt().solve(r);
  }
}

// The KKT system of (49) with the N = 3 · (held feet) rows of J_c.
template <int N>
ContactDynamics contact_dynamics(const Data& data, const MassMatrixSolver& solver,
                                 const VectorQ& rhs, Contacts contacts, const VectorC& gamma) {
  // Per held foot: P_j, and its diagonal block of A and row block of the right-hand side.
  // P_j's ψ_v row is zero: a foot's ψ_v column of J_c is its hip column (48), and G_j's ψ_v row
  // is e_0ᵀ; so only its x_v, y_v rows are kept.
  Eigen::Matrix<double, 2, N> P;
  Eigen::Matrix<double, N, N> A = Eigen::Matrix<double, N, N>::Zero();
  Eigen::Matrix<double, N, 1> c_a;
  for (int j = 0, r = 0; j < kNlegs; ++j) {
    if (!contacts.held(j)) continue;
    const int o = leg_offset(j);
    const Matrix3 J_m = data.Jc.block<3, 3>(3 * j, o);
    P.template middleCols<3>(r).noalias() = -solver.G(j).topRows<2>() * J_m.transpose();
    P.template middleCols<2>(r).diagonal().array() += 1.0;  // J_tjᵀ's x_v, y_v rows: [I₂ | 0]
    const Matrix3 K = J_m * solver.H_fb_inv(j);
    A.template block<3, 3>(r, r).noalias() = K * J_m.transpose();
    c_a.template segment<3>(r) = -data.Jcdot_qd.segment<3>(3 * j) - gamma.segment<3>(3 * j);
    c_a.template segment<3>(r).noalias() -= K * rhs.segment<3>(o);
    r += 3;
  }
  // The torso's share through H̃⁻¹.
  const Eigen::Matrix<double, 2, N> Ht_P = solver.H_tilde_inv().topLeftCorner<2, 2>() * P;
  A.noalias() += P.transpose() * Ht_P;
  const Vector2 Ht_s = solver.H_tilde_inv().topRows<2>() * solver.reduce(rhs);
  c_a.noalias() -= P.transpose() * Ht_s;
  const Eigen::Matrix<double, N, 1> F_a = solve_schur<N>(A, c_a);

  ContactDynamics out;
  out.F_c.setZero();
  VectorQ rhs_F = rhs;  // τ − b + J_aᵀ F_a
  for (int j = 0, r = 0; j < kNlegs; ++j) {
    if (!contacts.held(j)) continue;
    const Vector3 F_j = F_a.template segment<3>(r);
    out.F_c.segment<3>(3 * j) = F_j;
    // J_cjᵀ F_j on its nonzero columns (q_t, q_j); J_tjᵀ F_j = (F_x, F_y, J_x F_x + J_y F_y + n).
    rhs_F.head<3>() +=
        Vector3(F_j(0), F_j(1), data.Jc.col(2).segment<2>(3 * j).dot(F_j.head<2>()) + F_j(2));
    rhs_F.segment<3>(leg_offset(j)).noalias() +=
        data.Jc.block<3, 3>(3 * j, leg_offset(j)).transpose() * F_j;
    r += 3;
  }
  out.qdd = solver.solve(rhs_F);
  return out;
}

}  // namespace

Vector3 solve_3x3(const Matrix3& A, const Vector3& r) {
  const Matrix3 A_inv = inverse_symmetric_3x3(A);
  const Vector3 x = A_inv * r;
  return x + A_inv * (r - A * x);
}

Vector3 solve_leg_block(const Matrix3& J_m, const Vector3& b) {
  const Vector2 c_3 = J_m.col(2).head<2>();
  const Vector2 d_1 = J_m.col(0).head<2>() - c_3, d_2 = J_m.col(1).head<2>() - c_3;
  const Vector2 r = b.head<2>() - b(2) * c_3;
  const double det = cross(d_1, d_2);
  const double x_1 = cross(r, d_2) / det, x_2 = cross(d_1, r) / det;
  return {x_1, x_2, b(2) - x_1 - x_2};
}

VectorQ forward_dynamics_flight(const Data& data, const VectorQ& tau) {
  return MassMatrixSolver(data.H).solve(tau - data.C_qd - data.g);
}

ContactDynamics forward_dynamics_contact(const Data& data, const VectorQ& tau, Contacts contacts,
                                         const VectorC& gamma) {
  const MassMatrixSolver solver(data.H);
  const VectorQ rhs = tau - data.C_qd - data.g;
  switch (contacts.count()) {
    case 1:
      return contact_dynamics<3>(data, solver, rhs, contacts, gamma);
    case 2:
      return contact_dynamics<6>(data, solver, rhs, contacts, gamma);
    default:
      return ContactDynamics{solver.solve(rhs), VectorC::Zero()};
  }
}

VectorQ inverse_dynamics(const Data& data, const VectorQ& qdd) {
  const MatrixQ& H = data.H;
  VectorQ w = data.C_qd + data.g;
  w.head<3>().noalias() += H.topLeftCorner<3, 3>() * qdd.head<3>();
  for (int j = 0; j < kNlegs; ++j) {
    const int o = leg_offset(j);
    w.head<3>().noalias() += H.block<3, 3>(0, o) * qdd.segment<3>(o);
    w.segment<3>(o).noalias() += H.block<3, 3>(o, 0) * qdd.head<3>();
    w.segment<3>(o).noalias() += H.block<3, 3>(o, o) * qdd.segment<3>(o);
  }
  return w;
}

SingleSupportWrench inverse_dynamics_single(const Data& data, int leg, const VectorQ& qdd) {
  const VectorQ w = inverse_dynamics(data, qdd);
  const auto J = data.Jc.middleRows<3>(3 * leg);
  // J_cj,tᵀ F = w_t with J_cj,tᵀ = [[1, 0, 0], [0, 1, 0], [J_x, J_y, 1]], in registers (a
  // triangular solve stored F one coefficient at a time and loaded it in pairs).
  const Vector3 F(w(0), w(1), w(2) - J(0, 2) * w(0) - J(1, 2) * w(1));
  SingleSupportWrench out;
  out.tau_m = w.tail<6>();
  out.tau_m.segment<3>(3 * leg) -= J.middleCols<3>(leg_offset(leg)).transpose() * F;
  out.F_c = F;
  return out;
}

}  // namespace biped9::model
