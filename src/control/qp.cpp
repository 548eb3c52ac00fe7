// The dual active-set method of D. Goldfarb and A. Idnani, "A numerically stable dual method for
// solving strictly convex quadratic programs", Mathematical Programming 27 (1983) 1–33.
//
// Equalities first, by their null space: A_eqᵀ P = [Y Z] [R_e; 0] (Householder QR with column
// pivoting; its rank r drops dependent rows), x = x_p + Z y with x_p = Y R_e⁻ᵀ Pᵀ b_eq on the
// first r rows, the others checked for consistency. What is left is strictly convex in y:
//   minimise ½ yᵀ G y + gᵀ y,   G = Zᵀ Q Z,   g = Zᵀ (Q x_p + c),   s(y) = d − C y ≥ 0,
//   C = A_in Z,   d = b_in − A_in x_p,
// so Q may be singular where A_eq fixes x. Goldfarb–Idnani then start at the unconstrained
// minimum y = −G⁻¹ g (dual feasible) and add violated constraints one at a time, keeping the
// primal optimum on the active set and its multipliers u ≥ 0. With G = L Lᵀ, J = L⁻ᵀ Q_a
// (Q_a orthogonal) and N the active normals (n_i = −C_iᵀ), Jᵀ N = [R; 0], R upper triangular.
// For a violated p, with d_p = Jᵀ n_p = (d₁, d₂) split at the q active constraints:
//   z = J₂ d₂ (the primal step),   r = R⁻¹ d₁ (the active multipliers' rate, u ← u − t r),
//   t₁ = min_{r_j > 0} u_j / r_j (an active constraint's multiplier reaches 0: it is dropped),
//   t₂ = −s_p / zᵀ n_p (p becomes active: it is added), zᵀ n_p = |d₂|².
// z = 0 (n_p in the span of the active normals) takes the dual step t₁ alone; with no r_j > 0 as
// well no step can reduce p's violation: the constraints are infeasible. Adding p rotates d₂
// onto its first entry by Givens rotations (applied to J's columns) and appends d₁ and that entry
// to R; dropping column k of R restores its triangle by rotations on rows k … q (and J's columns).
// The dual objective rises at every step with t > 0, so no active set repeats (Sec. 3 of the
// paper); a cap on the changes guards the ties of degenerate steps (t = 0).
#include "control/qp.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/QR>

namespace biped9::control {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kEps = std::numeric_limits<double>::epsilon();
// A pivot of the equalities' QR below this fraction of the largest is a dependent row (rounding
// of a combination of the others is a few n ε of the largest).
constexpr double kRankTolerance = 1e-10;
// Equalities are consistent when A_eq x_p − b_eq is within this fraction of |A_eq| |x_p| + |b_eq|
// (a backward-stable solve leaves a few n ε).
constexpr double kResidualTolerance = 1e-10;
// G = Zᵀ Q Z is positive definite when its Cholesky pivots exceed this fraction of its largest
// diagonal entry: a condition number up to 1e12 keeps x's rounding under 1e-4 relative.
constexpr double kCurvatureTolerance = 1e-12;
// A constraint is violated when b_i − A_i x < −kFeasibility (|b_i| + |A_i| |x|): the rounding
// bound of the row's product is n ε of that scale, and x carries the solve's own few ε.
constexpr double kFeasibility = 1e3 * kEps;
// n_p lies in the span of the active normals when |d₂| ≤ kDependence |d_p| (rounding in d_p is a
// few n ε of |d_p|).
constexpr double kDependence = 1e3 * kEps;

bool valid(const QpProblem& p) {
  const Eigen::Index n = p.Q.rows();
  return p.Q.cols() == n && p.c.size() == n && p.A_eq.cols() == n &&
         p.b_eq.size() == p.A_eq.rows() && p.A_in.cols() == n && p.b_in.size() == p.A_in.rows() &&
         p.Q.allFinite() && p.c.allFinite() && p.A_eq.allFinite() && p.b_eq.allFinite() &&
         p.A_in.allFinite() && p.b_in.allFinite();
}

// x = x_p + Z y over the equalities' null space (consistent: whether A_eq x_p = b_eq holds).
struct Reduction {
  Eigen::ColPivHouseholderQR<MatrixXd> qr;  // of A_eqᵀ, for λ_eq
  MatrixXd Z;
  VectorXd x_p;
  bool consistent;
};

Reduction reduce(const QpProblem& p) {
  const Eigen::Index n = p.Q.rows();
  Reduction red{{}, MatrixXd::Identity(n, n), VectorXd::Zero(n), true};
  if (p.A_eq.rows() == 0) return red;  // (Eigen's QR of an n × 0 matrix is not defined)
  red.qr.setThreshold(kRankTolerance);
  red.qr.compute(p.A_eq.transpose());
  const Eigen::Index r = red.qr.rank();
  const MatrixXd basis = red.qr.householderQ() * MatrixXd::Identity(n, n);
  red.Z = basis.rightCols(n - r);
  // Rᵀ Qᵀ x = Pᵀ b on the first r rows: w₁ = R₁₁⁻ᵀ (Pᵀ b)₁, x_p = Y w₁.
  const VectorXd Pb = red.qr.colsPermutation().transpose() * p.b_eq;
  const auto R11 = red.qr.matrixR().topLeftCorner(r, r).triangularView<Eigen::Upper>();
  const VectorXd w1 = R11.transpose().solve(Pb.head(r));
  red.x_p = basis.leftCols(r) * w1;
  const double scale =
      p.A_eq.cwiseAbs().maxCoeff() * red.x_p.cwiseAbs().sum() + p.b_eq.cwiseAbs().maxCoeff();
  red.consistent = (p.A_eq * red.x_p - p.b_eq).cwiseAbs().maxCoeff() <= kResidualTolerance * scale;
  return red;
}

// kFeasibility's scale of inequality i at x.
double feasibility_tolerance(const QpProblem& p, int i, const VectorXd& x) {
  return kFeasibility * (std::abs(p.b_in(i)) + p.A_in.row(i).cwiseAbs().dot(x.cwiseAbs()));
}

// Whether x meets every inequality within its tolerance.
bool meets_inequalities(const QpProblem& p, const VectorXd& x) {
  for (int i = 0; i < p.A_in.rows(); ++i)
    if (p.b_in(i) - p.A_in.row(i).dot(x) < -feasibility_tolerance(p, i, x)) return false;
  return true;
}

// Givens rotation (c, s) taking (a, b) to (h, 0).
struct Givens {
  double c, s;
  Givens(double a, double b) {
    const double h = std::hypot(a, b);
    c = h == 0.0 ? 1.0 : a / h;
    s = h == 0.0 ? 0.0 : b / h;
  }
};

// Goldfarb–Idnani on the reduced problem (the file's opening lines).
class DualActiveSet {
 public:
  DualActiveSet(const QpProblem& p, const Reduction& red, const MatrixXd& J, const VectorXd& y0)
      : p_(p),
        red_(red),
        J_(J),
        R_(MatrixXd::Zero(y0.size(), y0.size())),
        y_(y0),
        C_(p.A_in * red.Z),
        d_(p.b_in - p.A_in * red.x_p) {}

  QpStatus run(int max_changes);
  const VectorXd& y() const { return y_; }
  const std::vector<int>& active() const { return active_; }
  const std::vector<double>& multipliers() const { return u_; }
  int changes() const { return changes_; }

 private:
  double tolerance(int i) const;
  int most_violated() const;
  QpStatus enter(int p, int max_changes);
  void add(int p, VectorXd d_p, double u_p);
  void drop(int k);

  const QpProblem& p_;
  const Reduction& red_;
  MatrixXd J_, R_;
  VectorXd y_;
  const MatrixXd C_;  // A_in Z
  const VectorXd d_;  // b_in − A_in x_p
  std::vector<int> active_;
  std::vector<double> u_;
  std::vector<bool> is_active_ = std::vector<bool>(d_.size(), false);
  int changes_ = 0;
};

// kFeasibility's scale of row i at x = x_p + Z y.
double DualActiveSet::tolerance(int i) const {
  return feasibility_tolerance(p_, i, red_.x_p + red_.Z * y_);
}

// The inactive constraint with the largest violation per unit normal, or −1.
int DualActiveSet::most_violated() const {
  int p = -1;
  double worst = 0.0;
  for (int i = 0; i < C_.rows(); ++i) {
    if (is_active_[i]) continue;
    const double s = d_(i) - C_.row(i).dot(y_);
    if (s >= -tolerance(i)) continue;
    const double violation = -s / std::max(C_.row(i).norm(), std::numeric_limits<double>::min());
    if (violation > worst) {
      worst = violation;
      p = i;
    }
  }
  return p;
}

QpStatus DualActiveSet::run(int max_changes) {
  for (int p = most_violated(); p >= 0; p = most_violated()) {
    const QpStatus status = enter(p, max_changes);
    if (status != QpStatus::kOptimal) return status;
  }
  return QpStatus::kOptimal;
}

// Steps on the violated p until it is active (kOptimal; dropping constraints on the way), or
// reports the constraints infeasible or the cap on changes reached.
QpStatus DualActiveSet::enter(int p, int max_changes) {
  const VectorXd n_p = -C_.row(p).transpose();
  double u_p = 0.0;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  while (changes_ < max_changes) {
    const Eigen::Index q = Eigen::Index(active_.size()), n = y_.size();
    const VectorXd d_p = J_.transpose() * n_p;
    const VectorXd z = J_.rightCols(n - q) * d_p.tail(n - q);
    const VectorXd r = R_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solve(d_p.head(q));
    // t₁: the first active multiplier to reach zero.
    double t1 = kInf;
    int k = -1;
    for (int j = 0; j < q; ++j)
      if (r(j) > 0.0 && u_[j] / r(j) < t1) {
        t1 = u_[j] / r(j);
        k = j;
      }
    // t₂: the full step, unless n_p depends on the active normals.
    const double d2 = d_p.tail(n - q).norm();
    const double t2 =
        d2 <= kDependence * d_p.norm() ? kInf : -(d_(p) - C_.row(p).dot(y_)) / (d2 * d2);
    if (t1 == kInf && t2 == kInf) return QpStatus::kInfeasible;
    const double t = std::min(t1, t2);
    if (t2 < kInf) y_ += t * z;
    for (int j = 0; j < q; ++j) u_[j] -= t * r(j);
    u_p += t;
    ++changes_;
    if (t2 <= t1) {
      add(p, d_p, u_p);
      return QpStatus::kOptimal;
    }
    drop(k);
  }
  return QpStatus::kIterationLimit;
}

// p joins the active set: d_p's tail rotated onto its entry q (J's columns alike), R's column q.
void DualActiveSet::add(int p, VectorXd d_p, double u_p) {
  const Eigen::Index q = Eigen::Index(active_.size());
  for (Eigen::Index i = y_.size() - 1; i > q; --i) {
    const Givens g(d_p(i - 1), d_p(i));
    d_p(i - 1) = g.c * d_p(i - 1) + g.s * d_p(i);
    d_p(i) = 0.0;
    const VectorXd a = J_.col(i - 1), b = J_.col(i);
    J_.col(i - 1) = g.c * a + g.s * b;
    J_.col(i) = -g.s * a + g.c * b;
  }
  R_.col(q).head(q + 1) = d_p.head(q + 1);
  active_.push_back(p);
  u_.push_back(u_p);
  is_active_[p] = true;
}

// The active constraint at position k leaves: R's column k removed, its triangle restored.
void DualActiveSet::drop(int k) {
  const Eigen::Index q = Eigen::Index(active_.size());
  is_active_[active_[k]] = false;
  active_.erase(active_.begin() + k);
  u_.erase(u_.begin() + k);
  for (Eigen::Index j = k; j < q - 1; ++j) R_.col(j) = R_.col(j + 1);
  R_.col(q - 1).setZero();
  for (Eigen::Index j = k; j < q - 1; ++j) {
    const Givens g(R_(j, j), R_(j + 1, j));
    const Eigen::RowVectorXd a = R_.row(j), b = R_.row(j + 1);
    R_.row(j) = g.c * a + g.s * b;
    R_.row(j + 1) = -g.s * a + g.c * b;
    R_(j + 1, j) = 0.0;
    const VectorXd ja = J_.col(j), jb = J_.col(j + 1);
    J_.col(j) = g.c * ja + g.s * jb;
    J_.col(j + 1) = -g.s * ja + g.c * jb;
  }
}

QpResult failure(QpStatus status, int iterations) {
  return QpResult{status, {}, std::numeric_limits<double>::quiet_NaN(), {}, {}, {}, iterations};
}

}  // namespace

std::string_view to_string(QpStatus status) {
  switch (status) {
    case QpStatus::kOptimal:
      return "optimal";
    case QpStatus::kInfeasible:
      return "infeasible";
    case QpStatus::kNotStrictlyConvex:
      return "not strictly convex";
    case QpStatus::kIterationLimit:
      return "iteration limit";
    case QpStatus::kInvalidInput:
      return "invalid input";
  }
  return "unknown";
}

QpResult solve_qp(const QpProblem& p) {
  if (!valid(p)) return failure(QpStatus::kInvalidInput, 0);
  const Reduction red = reduce(p);
  if (!red.consistent) return failure(QpStatus::kInfeasible, 0);

  // The reduced problem in y, and G = L Lᵀ.
  const MatrixXd Q = p.Q.selfadjointView<Eigen::Upper>();
  const MatrixXd G = red.Z.transpose() * Q * red.Z;
  const VectorXd g = red.Z.transpose() * (Q * red.x_p + p.c);
  const Eigen::LLT<MatrixXd> llt(G);
  const Eigen::Index n_r = G.rows();
  if (n_r > 0 && (llt.info() != Eigen::Success ||
                  llt.matrixL().toDenseMatrix().diagonal().array().square().minCoeff() <=
                      kCurvatureTolerance * G.diagonal().maxCoeff()))
    return failure(QpStatus::kNotStrictlyConvex, 0);
  // Equalities that fix x leave x_p, optimal if it meets the inequalities (none active).
  QpResult out{QpStatus::kOptimal, red.x_p, 0.0, VectorXd(), VectorXd::Zero(p.A_in.rows()), {}, 0};
  if (n_r == 0) {
    if (!meets_inequalities(p, red.x_p)) return failure(QpStatus::kInfeasible, 0);
  } else {
    const MatrixXd J = llt.matrixU().solve(MatrixXd::Identity(n_r, n_r));  // L⁻ᵀ
    DualActiveSet solver(p, red, J, -llt.solve(g));
    const QpStatus status = solver.run(int(20 * (p.Q.rows() + p.A_in.rows())));
    if (status != QpStatus::kOptimal) return failure(status, solver.changes());
    out.x += red.Z * solver.y();
    out.active = solver.active();
    out.iterations = solver.changes();
    for (std::size_t j = 0; j < out.active.size(); ++j)
      out.lambda_in(out.active[j]) = solver.multipliers()[j];
  }
  out.objective = 0.5 * out.x.dot(Q * out.x) + p.c.dot(out.x);
  // A_eqᵀ λ_eq = −(Q x + c + A_inᵀ λ_in), by the equalities' QR (consistent by construction).
  out.lambda_eq =
      p.A_eq.rows() == 0
          ? VectorXd()
          : VectorXd(red.qr.solve(-(Q * out.x + p.c + p.A_in.transpose() * out.lambda_in)));
  return out;
}

}  // namespace biped9::control
