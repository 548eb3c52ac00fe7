// The reference the QP solver is tested against: every subset S of the inequalities taken as
// equalities with A_eq, its KKT system [[Q, A_Sᵀ], [A_S, 0]] (x, λ) = (−c, b_S) solved (least
// squares, so that dependent rows do no harm; a subset whose system has no solution is skipped),
// and of the solutions that meet every constraint the one of least objective. Exponential in the
// inequalities: for a dozen at most.
#pragma once

#include <cmath>
#include <limits>

#include <Eigen/QR>

#include "control/qp.hpp"

namespace biped9::test {

// A KKT solution's residual and a point's violation, relative to the rows' scale: well above the
// rounding of a 20 × 20 least-squares solve, well below any real violation the tests make.
inline constexpr double kBruteForceTolerance = 1e-9;

struct BruteForceSolution {
  bool feasible = false;
  Eigen::VectorXd x;
  double objective = std::numeric_limits<double>::infinity();
};

// b − A x ≥ −tol (|b| + |A| |x|) row by row.
inline bool within(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x) {
  const Eigen::VectorXd scale = b.cwiseAbs() + A.cwiseAbs() * x.cwiseAbs();
  return ((b - A * x).array() >= -kBruteForceTolerance * (1.0 + scale.array())).all();
}

inline BruteForceSolution brute_force_qp(const control::QpProblem& p) {
  const int n = int(p.Q.rows()), m_eq = int(p.A_eq.rows()), m_in = int(p.A_in.rows());
  const Eigen::MatrixXd Q = p.Q.selfadjointView<Eigen::Upper>();
  BruteForceSolution best;
  for (unsigned mask = 0; mask < (1u << m_in); ++mask) {
    const int k = m_eq + __builtin_popcount(mask);
    Eigen::MatrixXd A(k, n);
    Eigen::VectorXd b(k);
    A.topRows(m_eq) = p.A_eq;
    b.head(m_eq) = p.b_eq;
    for (int i = 0, r = m_eq; i < m_in; ++i)
      if (mask & (1u << i)) {
        A.row(r) = p.A_in.row(i);
        b(r++) = p.b_in(i);
      }
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + k, n + k);
    K.topLeftCorner(n, n) = Q;
    K.topRightCorner(n, k) = A.transpose();
    K.bottomLeftCorner(k, n) = A;
    Eigen::VectorXd rhs(n + k);
    rhs << -p.c, b;
    const Eigen::VectorXd sol = K.completeOrthogonalDecomposition().solve(rhs);
    const double scale =
        1.0 + K.cwiseAbs().maxCoeff() * sol.cwiseAbs().maxCoeff() + rhs.cwiseAbs().maxCoeff();
    if ((K * sol - rhs).cwiseAbs().maxCoeff() > kBruteForceTolerance * scale) continue;
    const Eigen::VectorXd x = sol.head(n);
    if (!within(p.A_in, p.b_in, x)) continue;
    const double f = 0.5 * x.dot(Q * x) + p.c.dot(x);
    if (f < best.objective) best = {true, x, f};
  }
  return best;
}

}  // namespace biped9::test
