// Foot j's wrench F_j = (f_x, f_y, n) at its toe p_j, in the frame (t, n̂ = ẑ × t) of its ground:
//   f_t = t · f,   f_n = n̂ · f,   moment about its sole's centre p_j + s_m t: n_m = n − s_m f_n
// (s_m = (s_lo + s_hi) / 2; a force at p_j + s t has the moment s f_n about the toe).
// The resultant about the CoM G: (f_1 + f_2, Σ (p_j − G) × f_j + n_j) = A F, and the objective
//   ½ |W (A F − w*)|² + ½ ε Σ_j (f_t² + f_n² + (n_m / ℓ_j)²),   ℓ_j = (s_hi − s_lo) / 2,
// i.e. Q = Aᵀ W² A + ε Sᵀ S, c = −Aᵀ W² w*. The tracking term has rank 3 in six unknowns; the
// regularisation makes Q positive definite and picks, of the wrenches that track equally, the one
// with the least tangential force, the most even normal forces and each centre of pressure nearest
// its sole's centre: the furthest from every constraint. ε = 1e-6 (the default) changes a
// trackable resultant by about ε of itself (2e-4 N of the weight's 883 N) and keeps Q's condition
// near 1/ε, far from double precision's limits.
// Per foot, as rows of A_in F ≤ b_in:
//   −f_n ≤ −f_min,   f_t − μ f_n ≤ 0,   −f_t − μ f_n ≤ 0,   s_lo f_n − n ≤ 0,   n − s_hi f_n ≤ 0.
#include "control/wrench_distribution.hpp"

namespace biped9::control {
namespace {

using Eigen::RowVector3d;

constexpr int kRowsPerFoot = 5;

// f_t, f_n and n as rows on (f_x, f_y, n).
struct FootRows {
  RowVector3d t, n, moment;
  explicit FootRows(const FootSupport& foot)
      : t(foot.tangent.x(), foot.tangent.y(), 0.0),
        n(-foot.tangent.y(), foot.tangent.x(), 0.0),
        moment(0.0, 0.0, 1.0) {}
};

// Foot j's five inequality rows into A_in, b_in from row 5 j.
void add_foot_constraints(const FootSupport& foot, int j, const WrenchDistributionSettings& s,
                          QpProblem& qp) {
  const FootRows f(foot);
  const int r = kRowsPerFoot * j, c = 3 * j;
  qp.A_in.block<1, 3>(r, c) = -f.n;
  qp.b_in(r) = -s.min_normal_force;
  qp.A_in.block<1, 3>(r + 1, c) = f.t - s.mu * f.n;
  qp.A_in.block<1, 3>(r + 2, c) = -f.t - s.mu * f.n;
  qp.A_in.block<1, 3>(r + 3, c) = foot.s_lo * f.n - f.moment;
  qp.A_in.block<1, 3>(r + 4, c) = f.moment - foot.s_hi * f.n;
}

}  // namespace

FootSupport flat_foot(const model::Data& data, int leg) {
  const model::LegData& l = data.leg[leg];
  return FootSupport{l.toe.p, Vector2(1.0, 0.0), l.r_joint[2].x() - l.toe.p.x(), 0.0};
}

QpProblem wrench_distribution_problem(const std::array<FootSupport, model::kNlegs>& feet,
                                      const model::PlanarWrench& desired,
                                      const WrenchDistributionSettings& settings) {
  constexpr int n = 3 * model::kNlegs;
  Eigen::Matrix<double, 3, n> A = Eigen::Matrix<double, 3, n>::Zero();
  Eigen::Matrix<double, n, n> S = Eigen::Matrix<double, n, n>::Zero();
  QpProblem qp{Eigen::MatrixXd(n, n),
               Eigen::VectorXd(n),
               Eigen::MatrixXd(0, n),
               Eigen::VectorXd(0),
               Eigen::MatrixXd::Zero(kRowsPerFoot * model::kNlegs, n),
               Eigen::VectorXd::Zero(kRowsPerFoot * model::kNlegs)};
  for (int j = 0; j < model::kNlegs; ++j) {
    const FootSupport& foot = feet[j];
    const FootRows f(foot);
    const Vector2 r = foot.toe - desired.point;
    A.block<2, 2>(0, 3 * j).setIdentity();
    A.block<1, 3>(2, 3 * j) << -r.y(), r.x(), 1.0;  // r × f + n
    const double s_m = 0.5 * (foot.s_lo + foot.s_hi), half = 0.5 * (foot.s_hi - foot.s_lo);
    S.block<1, 3>(3 * j, 3 * j) = f.t;
    S.block<1, 3>(3 * j + 1, 3 * j) = f.n;
    S.block<1, 3>(3 * j + 2, 3 * j) = (f.moment - s_m * f.n) / half;
    add_foot_constraints(foot, j, settings, qp);
  }
  const Eigen::Vector3d W2(1.0, 1.0, 1.0 / (settings.moment_length * settings.moment_length));
  const Eigen::Vector3d w(desired.force.x(), desired.force.y(), desired.moment);
  qp.Q = A.transpose() * W2.asDiagonal() * A + settings.regularization * S.transpose() * S;
  qp.c = -(A.transpose() * W2.asDiagonal() * w);
  return qp;
}

WrenchDistribution distribute_wrench(const std::array<FootSupport, model::kNlegs>& feet,
                                     const model::PlanarWrench& desired,
                                     const WrenchDistributionSettings& settings) {
  const QpResult result = solve_qp(wrench_distribution_problem(feet, desired, settings));
  WrenchDistribution out{result.status, model::VectorC::Zero()};
  if (result.status == QpStatus::kOptimal) out.F_c = result.x;
  return out;
}

}  // namespace biped9::control
