// Flight (41):        H q̈ = τ − b,                      b = C_T q̇ + g_T
// Contact (49), KKT:  [[H, −J_aᵀ], [J_a, 0]] (q̈, F_a) = (τ − b, −J̇_a q̇ − γ_a)
//   with J_a the rows of the held feet. Foot j's rows of J_c are [J_tj | J_mj] on (q_t, q_j) and
//   zero on the other leg, with J_tj = [[1, 0, J_x], [0, 1, J_y], [0, 0, 1]] (48).
// The legs couple only through the torso (40), so a leg j is eliminated by
//   G_j = H_Aj H_fbj⁻¹,   H_tt ← H_tt − G_j H_Ajᵀ,   y_t ← y_t − G_j y_j,
//   and recovered by x_j = H_fbj⁻¹ (y_j − H_Ajᵀ x_t) (the 3×3 inverses in closed form). With
//   both legs eliminated, H̃ = H_tt − Σ_j G_j H_Ajᵀ (SPD), and H x = y is
//   x_t = H̃⁻¹ (y_t − Σ_j G_j y_j).
// Single support on foot s, by the null space of J_s (J_ts is invertible): the constraint fixes
//   q̈_t = e + E q̈_s,   E = −J_ts⁻¹ J_ms = [[J_xy 1ᵀ − J_ms,xy], [−1ᵀ]],   e = J_ts⁻¹ c_s.
//   With the swing leg w eliminated (H' = H_tt − G_w H_Awᵀ, y' = y_t − G_w y_w) what is left is
//   H_r = [[H', H_As], [H_Asᵀ, H_fbs]] on (q̈_t, q̈_s); Z = [E; I] spans J_s's null space there,
//   so Zᵀ removes F: Zᵀ (H_r (Z q̈_s + (e, 0)) − (y', y_s)) = 0, i.e.
//   M q̈_s = r,   M = H_fbs + H_Asᵀ E + Eᵀ B,   B = H' E + H_As,   r = y_s − H_Asᵀ e + Eᵀ v,
//   v = y' − H' e; then the torso rows give J_tsᵀ F = H' q̈_t + H_As q̈_s − y' = B q̈_s − v.
// Double support, by the Schur complement A = J_a H⁻¹ J_aᵀ:
//   A F_a = −J̇_a q̇ − γ_a − J_a H⁻¹ (τ − b),   q̈ = H⁻¹ (τ − b + J_aᵀ F_a),
//   where H⁻¹ J_aᵀ is never formed: with P_j = J_tjᵀ − G_j J_mjᵀ, K_j = J_mj H_fbj⁻¹ and
//   s = (τ − b)_t − Σ_j G_j (τ − b)_j,
//   A = Pᵀ H̃⁻¹ P + diag_j(K_j J_mjᵀ),   J_a H⁻¹ (τ − b) = Pᵀ H̃⁻¹ s + (K_j (τ − b)_j)_j
//   (P = [P_j] over the feet; H_fbj symmetric makes J_mj H_fbj⁻¹ H_Ajᵀ = (G_j J_mjᵀ)ᵀ).
// Inverse dynamics, single support on leg j: the torso rows of (49) give J_cj,tᵀ F = (H q̈ + b)_t
// (J_cj,t = [[1, 0, J_x], [0, 1, J_y], [0, 0, 1]], always invertible); the leg rows give
// τ_j = (H q̈ + b)_j − J_cj,mᵀ F and τ of the swing leg (H q̈ + b) on its rows.
#include "model/dynamics.hpp"

#include <Eigen/Cholesky>

namespace biped9::model {
namespace {

using Matrix3 = Eigen::Matrix3d;

// Leg j eliminated from H x = y (G_j's ψ_v row is e_0ᵀ, since H_Aj's ψ_v row is H_fbj's first
// row (40); so G_j H_Ajᵀ's ψ_v row and column are H_Aj's first column, and only G_j's x_v, y_v
// rows are kept). Keeps a reference to H.
struct LegElimination {
  const MatrixQ& H;
  int o;  // the leg's offset in q
  Matrix3 H_fb_inv;
  Matrix23 G;  // G_j's x_v, y_v rows

  LegElimination(const MatrixQ& H_T, int j)
      : H(H_T), o(leg_offset(j)), H_fb_inv(inverse_symmetric_3x3(H_T.block<3, 3>(o, o))) {
    G.noalias() = H.block<2, 3>(0, o) * H_fb_inv;
  }
  // H_tt ← H_tt − G_j H_Ajᵀ.
  void reduce(Matrix3& H_tt) const {
    const auto H_A = H.block<3, 3>(0, o);
    H_tt.topLeftCorner<2, 2>().noalias() -= G * H_A.topRows<2>().transpose();
    H_tt.col(2) -= H_A.col(0);
    H_tt.row(2).head<2>() -= H_A.col(0).head<2>().transpose();
  }
  // y_t ← y_t − G_j y_j.
  void reduce(const VectorQ& y, Vector3& y_t) const {
    y_t.head<2>().noalias() -= G * y.segment<3>(o);
    y_t(2) -= y(o);
  }
  // x_j = H_fbj⁻¹ (y_j − H_Ajᵀ x_t).
  Vector3 recover(const VectorQ& y, const Vector3& x_t) const {
    return H_fb_inv * (y.segment<3>(o) - H.block<3, 3>(o, 0) * x_t);
  }
};

// H_T⁻¹ by block elimination of both legs (40). Keeps a reference to H.
class MassMatrixSolver {
 public:
  explicit MassMatrixSolver(const MatrixQ& H) : legs_{{{H, 0}, {H, 1}}} {
    Matrix3 H_tilde = H.topLeftCorner<3, 3>();
    for (const LegElimination& leg : legs_) leg.reduce(H_tilde);
    H_tilde_inv_ = inverse_symmetric_3x3(H_tilde);
  }

  // The torso's reduced right-hand side y_t − Σ_j G_j y_j.
  Vector3 reduce(const VectorQ& y) const {
    Vector3 y_t = y.head<3>();
    for (const LegElimination& leg : legs_) leg.reduce(y, y_t);
    return y_t;
  }

  // H⁻¹ y.
  VectorQ solve(const VectorQ& y) const {
    VectorQ x;
    x.head<3>().noalias() = H_tilde_inv_ * reduce(y);
    for (const LegElimination& leg : legs_) x.segment<3>(leg.o) = leg.recover(y, x.head<3>());
    return x;
  }

  const LegElimination& leg(int j) const { return legs_[j]; }
  const Matrix3& H_tilde_inv() const { return H_tilde_inv_; }

 private:
  std::array<LegElimination, kNlegs> legs_;
  Matrix3 H_tilde_inv_;
};

// Single support on foot s by the null space of its rows (the file's opening lines).
ContactDynamics single_support_dynamics(const Data& data, const VectorQ& y, int s,
                                        const VectorC& gamma) {
  const MatrixQ& H = data.H;
  const int w = 1 - s, o = leg_offset(s);
  const LegElimination swing(H, w);
  Matrix3 H_t = H.topLeftCorner<3, 3>();  // H' once the swing leg is eliminated
  swing.reduce(H_t);
  Vector3 y_t = y.head<3>();
  swing.reduce(y, y_t);

  // q̈_t = e + E q̈_s from J_ts q̈_t + J_ms q̈_s = c_s (J_ms's foot row is 1ᵀ).
  const Vector2 J_xy = data.Jc.col(2).segment<2>(3 * s);
  Matrix3 E;
  E.topRows<2>() = J_xy.replicate<1, 3>() - data.Jc.block<2, 3>(3 * s, o);
  E.row(2).setConstant(-1.0);
  const Vector3 c = -data.Jcdot_qd.segment<3>(3 * s) - gamma.segment<3>(3 * s);
  const Vector3 e(c(0) - J_xy.x() * c(2), c(1) - J_xy.y() * c(2), c(2));

  const auto H_As = H.block<3, 3>(0, o);
  const Matrix3 B = H_t * E + H_As;
  const Matrix3 M = H.block<3, 3>(o, o) + H_As.transpose() * E + E.transpose() * B;
  const Vector3 v = y_t - H_t * e;
  const Vector3 qdd_s = solve_3x3(M, y.segment<3>(o) - H_As.transpose() * e + E.transpose() * v);

  ContactDynamics out;
  out.qdd.segment<3>(o) = qdd_s;
  out.qdd.head<3>() = e + E * qdd_s;
  out.qdd.segment<3>(swing.o) = swing.recover(y, out.qdd.head<3>());
  // J_tsᵀ F = u with J_tsᵀ = [[1, 0, 0], [0, 1, 0], [J_x, J_y, 1]].
  const Vector3 u = B * qdd_s - v;
  out.F_c.setZero();
  out.F_c.segment<3>(3 * s) = Vector3(u(0), u(1), u(2) - J_xy.dot(u.head<2>()));
  return out;
}

// Double support: the KKT system of (49) with both feet's rows of J_c, by the Schur complement
// (the file's opening lines), solved by Eigen's pivoting LDLT.
ContactDynamics double_support_dynamics(const Data& data, const MassMatrixSolver& solver,
                                        const VectorQ& rhs, const VectorC& gamma) {
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  // Per foot: P_j, and its diagonal block of A and row block of the right-hand side.
  // P_j's ψ_v row is zero: a foot's ψ_v column of J_c is its hip column (48), and G_j's ψ_v row
  // is e_0ᵀ; so only its x_v, y_v rows are kept.
  Eigen::Matrix<double, 2, 6> P;
  Matrix6 A = Matrix6::Zero();
  Vector6 c_a;
  for (int j = 0; j < kNlegs; ++j) {
    const int o = leg_offset(j), r = 3 * j;
    const Matrix3 J_m = data.Jc.block<3, 3>(r, o);
    P.middleCols<3>(r).noalias() = -solver.leg(j).G * J_m.transpose();
    P.middleCols<2>(r).diagonal().array() += 1.0;  // J_tjᵀ's x_v, y_v rows: [I₂ | 0]
    const Matrix3 K = J_m * solver.leg(j).H_fb_inv;
    A.block<3, 3>(r, r).noalias() = K * J_m.transpose();
    c_a.segment<3>(r) = -data.Jcdot_qd.segment<3>(r) - gamma.segment<3>(r);
    c_a.segment<3>(r).noalias() -= K * rhs.segment<3>(o);
  }
  // The torso's share through H̃⁻¹.
  const Eigen::Matrix<double, 2, 6> Ht_P = solver.H_tilde_inv().topLeftCorner<2, 2>() * P;
  A.noalias() += P.transpose() * Ht_P;
  const Vector2 Ht_s = solver.H_tilde_inv().topRows<2>() * solver.reduce(rhs);
  c_a.noalias() -= P.transpose() * Ht_s;

  ContactDynamics out;
  out.F_c = A.ldlt().solve(c_a);
  VectorQ rhs_F = rhs;  // τ − b + J_aᵀ F_a
  for (int j = 0; j < kNlegs; ++j) {
    const Vector3 F_j = out.F_c.segment<3>(3 * j);
    // J_cjᵀ F_j on its nonzero columns (q_t, q_j); J_tjᵀ F_j = (F_x, F_y, J_x F_x + J_y F_y + n).
    rhs_F.head<3>() +=
        Vector3(F_j(0), F_j(1), data.Jc.col(2).segment<2>(3 * j).dot(F_j.head<2>()) + F_j(2));
    rhs_F.segment<3>(leg_offset(j)).noalias() +=
        data.Jc.block<3, 3>(3 * j, leg_offset(j)).transpose() * F_j;
  }
  out.qdd = solver.solve(rhs_F);
  return out;
}

}  // namespace

VectorQ forward_dynamics_flight(const Data& data, const VectorQ& tau) {
  return MassMatrixSolver(data.H).solve(tau - data.C_qd - data.g);
}

ContactDynamics forward_dynamics_contact(const Data& data, const VectorQ& tau, Contacts contacts,
                                         const VectorC& gamma) {
  const VectorQ rhs = tau - data.C_qd - data.g;
  switch (contacts.count()) {
    case 1:
      return single_support_dynamics(data, rhs, contacts.foot1 ? 0 : 1, gamma);
    case 2:
      return double_support_dynamics(data, MassMatrixSolver(data.H), rhs, gamma);
    default:
      return ContactDynamics{MassMatrixSolver(data.H).solve(rhs), VectorC::Zero()};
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
