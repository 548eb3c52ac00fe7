// Flight (41):        H q̈ = τ − b,                      b = C_T q̇ + g_T
// Contact (49), KKT:  [[H, −J_aᵀ], [J_a, 0]] (q̈, F_a) = (τ − b, −J̇_a q̇ − γ_a)
//   solved by the Schur complement: A = J_a H⁻¹ J_aᵀ,  A F_a = −J̇_a q̇ − γ_a − J_a H⁻¹ (τ − b),
//   q̈ = H⁻¹ (τ − b + J_aᵀ F_a), with J_a the rows of the held feet.
// H⁻¹ through the blocks of H_T (40): the legs couple only through the torso, so with
//   G_j = H_Aj H_fbj⁻¹ and the torso's Schur complement H̃ = H_tt − Σ_j G_j H_Ajᵀ (SPD),
//   H x = y  ⇔  x_t = H̃⁻¹ (y_t − Σ_j G_j y_j),   x_j = H_fbj⁻¹ (y_j − H_Ajᵀ x_t)
// (block elimination of the legs; the 3×3 inverses in closed form).
// Inverse dynamics, single support on leg j: the torso rows of (49) give J_cj,tᵀ F = (H q̈ + b)_t
// (J_cj,t = [[1, 0, J_x], [0, 1, J_y], [0, 0, 1]], always invertible); the leg rows give
// τ_j = (H q̈ + b)_j − J_cj,mᵀ F and τ of the swing leg (H q̈ + b) on its rows.
#include "model/dynamics.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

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
      H_fb_inv_[j] = H.block<3, 3>(o, o).inverse();
      G_[j].noalias() = H.block<3, 3>(0, o) * H_fb_inv_[j];
      H_tilde.noalias() -= G_[j] * H.block<3, 3>(o, 0);
    }
    H_tilde_inv_ = H_tilde.inverse();
  }

  // H⁻¹ Y for N right-hand sides.
  template <int N>
  Eigen::Matrix<double, kNq, N> solve(const Eigen::Matrix<double, kNq, N>& Y) const {
    Eigen::Matrix<double, 3, N> y_t = Y.template topRows<3>();
    for (int j = 0; j < kNlegs; ++j)
      y_t.noalias() -= G_[j] * Y.template middleRows<3>(leg_offset(j));
    Eigen::Matrix<double, kNq, N> X;
    X.template topRows<3>().noalias() = H_tilde_inv_ * y_t;
    for (int j = 0; j < kNlegs; ++j) {
      const int o = leg_offset(j);
      const Eigen::Matrix<double, 3, N> y_j =
          Y.template middleRows<3>(o) - H_.block<3, 3>(o, 0) * X.template topRows<3>();
      X.template middleRows<3>(o).noalias() = H_fb_inv_[j] * y_j;
    }
    return X;
  }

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
  Eigen::Matrix<double, N, kNq> J_a;
  Eigen::Matrix<double, N, 1> c_a;
  for (int j = 0, r = 0; j < kNlegs; ++j) {
    if (!contacts.held(j)) continue;
    J_a.template middleRows<3>(r) = data.Jc.middleRows<3>(3 * j);
    c_a.template segment<3>(r) = -data.Jcdot_qd.segment<3>(3 * j) - gamma.segment<3>(3 * j);
    r += 3;
  }
  Eigen::Matrix<double, kNq, N + 1> B;  // [J_aᵀ | τ − b]
  B << J_a.transpose(), rhs;
  const Eigen::Matrix<double, kNq, N + 1> X = solver.solve(B);
  const Eigen::Matrix<double, N, N> A = J_a * X.template leftCols<N>();
  const Eigen::Matrix<double, N, 1> F_a = solve_schur<N>(A, c_a - J_a * X.col(N));

  ContactDynamics out;
  out.qdd = X.col(N) + X.template leftCols<N>() * F_a;
  out.F_c.setZero();
  for (int j = 0, r = 0; j < kNlegs; ++j) {
    if (!contacts.held(j)) continue;
    out.F_c.segment<3>(3 * j) = F_a.template segment<3>(r);
    r += 3;
  }
  return out;
}

}  // namespace

Vector3 solve_3x3(const Matrix3& A, const Vector3& r) {
  const Matrix3 A_inv = A.inverse();
  const Vector3 x = A_inv * r;
  return x + A_inv * (r - A * x);
}

VectorQ forward_dynamics_flight(const Data& data, const VectorQ& tau) {
  return MassMatrixSolver(data.H).solve<1>(tau - data.C_qd - data.g);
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
      return ContactDynamics{solver.solve<1>(rhs), VectorC::Zero()};
  }
}

SingleSupportWrench inverse_dynamics_single(const Data& data, int leg, const VectorQ& qdd) {
  const VectorQ w = data.H.lazyProduct(qdd) + data.C_qd + data.g;
  const auto J = data.Jc.middleRows<3>(3 * leg);
  SingleSupportWrench out;
  // J_cj,tᵀ is unit lower triangular.
  out.F_c = J.leftCols<3>().transpose().triangularView<Eigen::UnitLower>().solve(w.head<3>());
  out.tau_m = w.tail<6>();
  out.tau_m.segment<3>(3 * leg) -= J.middleCols<3>(leg_offset(leg)).transpose() * out.F_c;
  return out;
}

}  // namespace biped9::model
