// A dense convex quadratic program, solved by the dual active-set method of Goldfarb and Idnani
// (qp.cpp):
//   minimise ½ xᵀ Q x + cᵀ x   subject to   A_eq x = b_eq,   A_in x ≤ b_in,
// for a few dozen variables and constraints. Q must be positive definite on the null space of
// A_eq (positive definite, or positive semidefinite with Zᵀ Q Z positive definite for a basis Z
// of that null space); redundant equalities and inequalities are allowed.
#pragma once

#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace biped9::control {

struct QpProblem {
  Eigen::MatrixXd Q;     // n × n, symmetric (its upper triangle is read)
  Eigen::VectorXd c;     // n
  Eigen::MatrixXd A_eq;  // m_eq × n (0 × n: none)
  Eigen::VectorXd b_eq;
  Eigen::MatrixXd A_in;  // m_in × n (0 × n: none)
  Eigen::VectorXd b_in;
};

enum class QpStatus {
  kOptimal,
  kInfeasible,         // no x meets the constraints: equalities inconsistent, or inequalities
  kNotStrictlyConvex,  // Q is not positive definite on the equalities' null space
  kIterationLimit,     // the active set changed more than 20 (n + m_in) times without an end
  kInvalidInput,       // sizes that do not agree, or an entry that is not finite
};
std::string_view to_string(QpStatus status);

// x, the multipliers and the active set are empty, and objective NaN, unless status is kOptimal.
// The multipliers meet Q x + c + A_eqᵀ λ_eq + A_inᵀ λ_in = 0 with λ_in ≥ 0, zero off `active`.
struct QpResult {
  QpStatus status;
  Eigen::VectorXd x;
  double objective;  // ½ xᵀ Q x + cᵀ x
  Eigen::VectorXd lambda_eq, lambda_in;
  std::vector<int> active;  // rows of A_in in the final active set, in the order added
  int iterations;           // active-set changes (constraints added or dropped)
};

QpResult solve_qp(const QpProblem& problem);

}  // namespace biped9::control
