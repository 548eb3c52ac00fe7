// The dual active-set QP solver (control/qp.hpp): against brute force over every active set on
// random small problems (strictly convex, and semidefinite with equalities that make them so),
// the KKT conditions on larger ones, infeasible problems reported as such, degenerate ones
// (duplicated, dependent and weakly active constraints), and what it refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "brute_force_qp.hpp"
#include "control/qp.hpp"
#include "support/finite_diff.hpp"

namespace biped9::control {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// x and the objective against brute force, relative to max(1, |value|): both solve the same
// KKT systems of random data, whose conditioning they carry (measured 1.1e-11).
constexpr double kAgreement = 1e-10;
// Stationarity relative to its terms' scale (|Q| |x| + |c| + |A|ᵀ |λ|): the rounding of the
// multipliers' solve, a few hundred ε (measured 6e-14).
constexpr double kStationarity = 1e-12;
// The rows' residuals (b − A x, and λ (b − A x)) relative to |b| + |A| |x| (and max(1, λ)): the
// active rows hold to the conditioning of the active set's system, up to ~1e4 on the random
// 20-variable problems (measured 8.5e-12).
constexpr double kRowResidual = 1e-10;

MatrixXd random_matrix(std::mt19937& rng, int rows, int cols) {
  std::normal_distribution<double> g;
  return MatrixXd::NullaryExpr(rows, cols, [&] { return g(rng); });
}

enum class Curvature { kDefinite, kSemidefinite };

// Random data about a point x0: Q = M Mᵀ (+ I/10 if definite; M of rank n − m_eq if not),
// equalities through x0, inequalities at a slack from [lo, 1] at x0 (lo < 0: x0 may violate
// them, and the problem may be infeasible).
QpProblem random_problem(std::mt19937& rng, int n, int m_eq, int m_in, Curvature curvature,
                         double lo) {
  std::uniform_real_distribution<double> slack(lo, 1.0);
  const int rank = curvature == Curvature::kDefinite ? n : n - m_eq;
  const MatrixXd M = random_matrix(rng, n, rank);
  QpProblem p;
  p.Q = M * M.transpose();
  if (curvature == Curvature::kDefinite) p.Q += 0.1 * MatrixXd::Identity(n, n);
  p.c = random_matrix(rng, n, 1);
  const VectorXd x0 = random_matrix(rng, n, 1);
  p.A_eq = random_matrix(rng, m_eq, n);
  p.b_eq = p.A_eq * x0;
  p.A_in = random_matrix(rng, m_in, n);
  p.b_in = p.A_in * x0 + VectorXd::NullaryExpr(m_in, [&] { return slack(rng); });
  return p;
}

// One problem against brute force: returns whether it was feasible.
bool matches_brute_force(const QpProblem& p) {
  const test::BruteForceSolution bf = test::brute_force_qp(p);
  const QpResult r = solve_qp(p);
  if (!bf.feasible) {
    EXPECT_EQ(r.status, QpStatus::kInfeasible);
    EXPECT_EQ(r.x.size(), 0);
    return false;
  }
  EXPECT_EQ(r.status, QpStatus::kOptimal) << to_string(r.status);
  if (r.status != QpStatus::kOptimal) return true;
  EXPECT_LT(test::rel_error(r.x, bf.x), kAgreement);
  EXPECT_LT(std::abs(r.objective - bf.objective) / std::max(1.0, std::abs(bf.objective)),
            kAgreement);
  return true;
}

class BruteForce : public ::testing::TestWithParam<Curvature> {};

TEST_P(BruteForce, MatchesEveryActiveSetsBest) {
  std::mt19937 rng(41);
  std::uniform_int_distribution<int> n_of(1, 6), m_of(0, 10);
  int feasible = 0, infeasible = 0;
  for (int i = 0; i < 400; ++i) {
    const int n = n_of(rng);
    const int m_eq = std::min(n - 1, std::uniform_int_distribution<int>(
                                         GetParam() == Curvature::kDefinite ? 0 : 1, 2)(rng));
    if (m_eq < 0 || (GetParam() == Curvature::kSemidefinite && m_eq < 1)) continue;
    const double lo = i % 2 ? 0.0 : -1.0;
    (matches_brute_force(random_problem(rng, n, m_eq, m_of(rng), GetParam(), lo)) ? feasible
                                                                                  : infeasible)++;
  }
  // Both outcomes are exercised (the counts depend on the seed only).
  EXPECT_GT(feasible, 150);
  EXPECT_GT(infeasible, 10);
}

INSTANTIATE_TEST_SUITE_P(Curvatures, BruteForce,
                         ::testing::Values(Curvature::kDefinite, Curvature::kSemidefinite));

// Stationarity, primal and dual feasibility and complementarity, each within its tolerance.
void expect_kkt(const QpProblem& p, const QpResult& r) {
  ASSERT_EQ(r.status, QpStatus::kOptimal) << to_string(r.status);
  const MatrixXd Q = p.Q.selfadjointView<Eigen::Upper>();
  const VectorXd grad =
      Q * r.x + p.c + p.A_eq.transpose() * r.lambda_eq + p.A_in.transpose() * r.lambda_in;
  const VectorXd grad_scale = Q.cwiseAbs() * r.x.cwiseAbs() + p.c.cwiseAbs() +
                              p.A_eq.cwiseAbs().transpose() * r.lambda_eq.cwiseAbs() +
                              p.A_in.cwiseAbs().transpose() * r.lambda_in.cwiseAbs();
  EXPECT_LT((grad.array().abs() / (1.0 + grad_scale.array())).maxCoeff(), kStationarity);
  const VectorXd eq_scale = p.b_eq.cwiseAbs() + p.A_eq.cwiseAbs() * r.x.cwiseAbs();
  if (p.A_eq.rows() > 0) {
    EXPECT_LT(((p.A_eq * r.x - p.b_eq).array().abs() / (1.0 + eq_scale.array())).maxCoeff(),
              kRowResidual);
  }
  const VectorXd slack = p.b_in - p.A_in * r.x;
  const VectorXd in_scale = 1.0 + (p.b_in.cwiseAbs() + p.A_in.cwiseAbs() * r.x.cwiseAbs()).array();
  for (int i = 0; i < p.A_in.rows(); ++i) {
    EXPECT_GE(slack(i), -kRowResidual * in_scale(i)) << "row " << i;
    EXPECT_GE(r.lambda_in(i), 0.0) << "row " << i;
    EXPECT_LT(std::abs(r.lambda_in(i) * slack(i)),
              kRowResidual * in_scale(i) * std::max(1.0, r.lambda_in(i)))
        << "row " << i;
  }
}

TEST(Qp, MeetsTheKktConditionsOnLargerProblems) {
  std::mt19937 rng(42);
  int active = 0;
  for (int i = 0; i < 100; ++i) {
    const int n = 12 + i % 9, m_eq = i % 5, m_in = 2 * n;
    const Curvature curvature =
        i % 3 == 0 && m_eq > 0 ? Curvature::kSemidefinite : Curvature::kDefinite;
    const QpProblem p = random_problem(rng, n, m_eq, m_in, curvature, 0.0);
    const QpResult r = solve_qp(p);
    expect_kkt(p, r);
    active += int(r.active.size());
  }
  EXPECT_GT(active, 300);  // the constraints take part: several active per problem
}

QpProblem box_1d(double lo, double hi) {  // min ½ x² − x over lo ≤ x ≤ hi
  QpProblem p{MatrixXd::Identity(1, 1), -VectorXd::Ones(1), MatrixXd(0, 1), VectorXd(0),
              MatrixXd(2, 1),           VectorXd(2)};
  p.A_in << 1.0, -1.0;
  p.b_in << hi, -lo;
  return p;
}

TEST(Qp, ClosedFormsOfABox) {
  for (const auto& [lo, hi, x] : {std::array{-2.0, 2.0, 1.0}, std::array{-2.0, 0.5, 0.5},
                                  std::array{1.5, 3.0, 1.5}, std::array{1.0, 1.0, 1.0}}) {
    const QpResult r = solve_qp(box_1d(lo, hi));
    ASSERT_EQ(r.status, QpStatus::kOptimal);
    EXPECT_EQ(r.x(0), x);
    EXPECT_EQ(r.objective, 0.5 * x * x - x);
  }
}

TEST(Qp, ReportsInfeasibility) {
  // An empty box; inconsistent equalities; an equality outside the inequalities; a point fixed by
  // the equalities outside an inequality; two half-planes apart.
  EXPECT_EQ(solve_qp(box_1d(1.0, 0.0)).status, QpStatus::kInfeasible);
  QpProblem eq{MatrixXd::Identity(2, 2), VectorXd::Zero(2), MatrixXd(2, 2), VectorXd(2),
               MatrixXd(0, 2),           VectorXd(0)};
  eq.A_eq << 1.0, 1.0, 2.0, 2.0;
  eq.b_eq << 1.0, 3.0;
  EXPECT_EQ(solve_qp(eq).status, QpStatus::kInfeasible);
  QpProblem mixed = box_1d(-1.0, 1.0);
  mixed.A_eq = MatrixXd::Ones(1, 1);
  mixed.b_eq = VectorXd::Constant(1, 2.0);
  EXPECT_EQ(solve_qp(mixed).status, QpStatus::kInfeasible);
  QpProblem fixed = eq;
  fixed.A_eq << 1.0, 0.0, 0.0, 1.0;
  fixed.b_eq << 1.0, 1.0;
  fixed.A_in = MatrixXd::Ones(1, 2);
  fixed.b_in = VectorXd::Constant(1, 1.5);
  EXPECT_EQ(solve_qp(fixed).status, QpStatus::kInfeasible);
  fixed.b_in(0) = 2.0;  // the same point on the inequality's edge is the answer
  EXPECT_EQ(solve_qp(fixed).status, QpStatus::kOptimal);
  std::mt19937 rng(43);
  for (int i = 0; i < 50; ++i) {
    QpProblem apart = random_problem(rng, 5, i % 3, 6, Curvature::kDefinite, 0.0);
    const MatrixXd a = random_matrix(rng, 1, 5);
    apart.A_in.row(0) = a;
    apart.A_in.row(1) = -2.0 * a;
    apart.b_in(0) = -1.0;  // a x ≤ −1 and a x ≥ 0.5
    apart.b_in(1) = -1.0;
    const QpResult r = solve_qp(apart);
    EXPECT_EQ(r.status, QpStatus::kInfeasible);
    EXPECT_EQ(r.x.size(), 0);
    EXPECT_TRUE(std::isnan(r.objective));
  }
}

// A problem built around its answer: x*, active rows through it with multipliers λ (some of them
// zero: active with no force), and c = −Q x* − Aᵀ λ. Duplicated and scaled copies of the active
// rows, an equality repeated as a combination of the others, and rows redundant at the optimum.
TEST(Qp, DegenerateConstraints) {
  std::mt19937 rng(44);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const int n = 4 + i % 5, m_eq = 1 + i % 2;
    QpProblem p = random_problem(rng, n, m_eq, 0, Curvature::kDefinite, 0.0);
    const VectorXd x_star = random_matrix(rng, n, 1);
    const int n_active = 1 + i % (n - m_eq);
    const MatrixXd A_act = random_matrix(rng, n_active, n);
    VectorXd lambda = VectorXd::NullaryExpr(n_active, [&] { return u(rng) < 0.4 ? 0.0 : u(rng); });
    // Equalities through x*: two random rows and their sum.
    p.A_eq.conservativeResize(m_eq + 1, n);
    p.A_eq.row(m_eq) = p.A_eq.topRows(m_eq).colwise().sum();
    p.b_eq = p.A_eq * x_star;
    const VectorXd lambda_eq = random_matrix(rng, m_eq + 1, 1);
    // Inequalities: the active rows, a copy, a scaled copy, and slack ones.
    const int m_in = 3 * n_active + 3;
    p.A_in = MatrixXd(m_in, n);
    p.A_in << A_act, A_act, 2.5 * A_act, random_matrix(rng, 3, n);
    p.b_in = p.A_in * x_star;
    p.b_in.tail(3).array() += 0.5;
    p.c = -(p.Q * x_star) - A_act.transpose() * lambda - p.A_eq.transpose() * lambda_eq;
    const QpResult r = solve_qp(p);
    expect_kkt(p, r);
    EXPECT_LT(test::rel_error(r.x, x_star), kAgreement);
    if (m_in <= 9) matches_brute_force(p);  // brute force: 2^m_in active sets
  }
}

TEST(Qp, RefusesWhatItDoesNotSolve) {
  // Q indefinite, Q zero (a linear program), Q semidefinite where no equality fixes its null
  // space: not strictly convex.
  QpProblem p = box_1d(-1.0, 1.0);
  p.Q(0, 0) = -1.0;
  EXPECT_EQ(solve_qp(p).status, QpStatus::kNotStrictlyConvex);
  p.Q(0, 0) = 0.0;
  EXPECT_EQ(solve_qp(p).status, QpStatus::kNotStrictlyConvex);
  QpProblem semi{MatrixXd::Zero(2, 2), VectorXd::Ones(2), MatrixXd(1, 2),
                 VectorXd::Zero(1),    MatrixXd(0, 2),    VectorXd(0)};
  semi.Q(0, 0) = 1.0;
  semi.A_eq << 1.0, 0.0;  // fixes x_0, which Q already curves: x_1 is free
  EXPECT_EQ(solve_qp(semi).status, QpStatus::kNotStrictlyConvex);
  semi.A_eq << 0.0, 1.0;  // fixes x_1: strictly convex on what is left
  const QpResult r = solve_qp(semi);
  ASSERT_EQ(r.status, QpStatus::kOptimal);
  EXPECT_EQ(r.x, Eigen::Vector2d(-1.0, 0.0));
  // Sizes that do not agree, and a NaN.
  QpProblem bad = box_1d(-1.0, 1.0);
  bad.b_in = VectorXd::Zero(3);
  EXPECT_EQ(solve_qp(bad).status, QpStatus::kInvalidInput);
  bad = box_1d(-1.0, 1.0);
  bad.c(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solve_qp(bad).status, QpStatus::kInvalidInput);
  EXPECT_EQ(to_string(QpStatus::kInfeasible), "infeasible");
}

}  // namespace
}  // namespace biped9::control
