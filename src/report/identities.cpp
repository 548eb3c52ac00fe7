// Model identities at sampled states. Derivatives by central differences with step h = 1e-6
// (error O(h²) ≈ 1e-12 relative, rounding ≈ ε / h ≈ 2e-10 relative), so the thresholds of the
// derivative identities sit two orders above what double precision allows; the algebraic ones
// (symmetry, energy) near ε times the size of the sums.
#include "report/identities.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Eigenvalues>

#include "model/energy.hpp"
#include "model/terms.hpp"

namespace biped9::report {
namespace {

using model::Data;
using model::MatrixQ;
using model::VectorC;
using model::VectorQ;

constexpr double kStep = 1e-6;

Data terms_at(const model::Robot& robot, const VectorQ& q, const VectorQ& qd) {
  Data d;
  model::compute_terms(robot, q, qd, d);
  return d;
}

// Toe positions and foot angles, Σ0: the quantity J_c differentiates.
VectorC toe_poses(const Data& d) {
  VectorC out;
  for (int j = 0; j < model::kNlegs; ++j)
    out.segment<3>(3 * j) << d.leg[j].toe.p, d.leg[j].theta[2];
  return out;
}

double max_abs(const Eigen::Ref<const Eigen::MatrixXd>& m) {
  return m.cwiseAbs().maxCoeff<Eigen::PropagateNaN>();  // a NaN is the worst value
}

// |a| / |b|, 0 when both vanish.
double ratio(double a, double b) {
  return a == 0 ? 0.0 : a / b;
}

// The worst value of one identity over the states, and when (NaN is the worst of all).
struct Identity {
  const char* name;
  double threshold;
  bool at_least;
  double worst = 0, t = 0;
  bool seen = false;
  void add(double value, double time) {
    const bool worse = std::isnan(value) || (at_least ? value < worst : value > worst);
    if (!seen || (worse && !std::isnan(worst))) {
      worst = value;
      t = time;
      seen = true;
    }
  }
};

}  // namespace

namespace {

// The identities' measures at one state, in the order of model_identity_checks' list.
struct IdentityMeasures {
  double symmetry, definiteness, kinetic, skew, gravity, jacobian;
};

// Ḣ = |q̇| dH/ds along the unit direction q̇ / |q̇| (a fixed step in q, whatever the speed).
MatrixQ mass_matrix_rate(const model::Robot& robot, const sim::Sample& s) {
  const double speed = s.qd.norm();
  if (!(speed > 0)) return MatrixQ::Zero();
  const VectorQ dq = kStep * s.qd / speed;
  return (terms_at(robot, s.q + dq, s.qd).H - terms_at(robot, s.q - dq, s.qd).H) *
         (speed / (2 * kStep));
}

// ∂V/∂q and ∂(toe pose)/∂q, coordinate by coordinate.
struct StateDerivatives {
  VectorQ dV;
  model::MatrixC dpose;
};

StateDerivatives central_differences(const model::Robot& robot, const sim::Sample& s) {
  StateDerivatives out;
  for (int c = 0; c < model::kNq; ++c) {
    VectorQ qp = s.q, qm = s.q;
    qp(c) += kStep;
    qm(c) -= kStep;
    const Data dp = terms_at(robot, qp, s.qd), dm = terms_at(robot, qm, s.qd);
    out.dV(c) = (model::compute_energetics(robot, dp).potential -
                 model::compute_energetics(robot, dm).potential) /
                (2 * kStep);
    out.dpose.col(c) = (toe_poses(dp) - toe_poses(dm)) / (2 * kStep);
  }
  return out;
}

IdentityMeasures identity_measures(const model::Robot& robot, const sim::Sample& s) {
  const Data d = terms_at(robot, s.q, s.qd);
  IdentityMeasures m;
  m.symmetry = max_abs(d.H - d.H.transpose()) / max_abs(d.H);
  const Eigen::SelfAdjointEigenSolver<MatrixQ> eig(d.H, Eigen::EigenvaluesOnly);
  m.definiteness = eig.eigenvalues().minCoeff<Eigen::PropagateNaN>() /
                   eig.eigenvalues().maxCoeff<Eigen::PropagateNaN>();
  const double K = model::compute_energetics(robot, d).kinetic;
  m.kinetic = ratio(std::abs(0.5 * s.qd.dot(d.H * s.qd) - K), K);
  const MatrixQ Hdot = mass_matrix_rate(robot, s);
  const MatrixQ C = model::coriolis_matrix(robot, d);
  const MatrixQ N = Hdot - 2.0 * C;
  m.skew = ratio(max_abs(N + N.transpose()), std::max(max_abs(Hdot), max_abs(C)));
  const StateDerivatives fd = central_differences(robot, s);
  m.gravity = max_abs(d.g - fd.dV) / std::max(1.0, max_abs(d.g));
  m.jacobian = max_abs(d.Jc - fd.dpose) / std::max(1.0, max_abs(d.Jc));
  return m;
}

}  // namespace

std::vector<sim::Check> model_identity_checks(const model::Robot& robot,
                                              const std::vector<sim::Sample>& samples, int count) {
  if (samples.empty()) return {};
  std::vector<Identity> ids = {
      {"H_T symmetric, max|H - H^T| / max|H|", 1e-14, false},
      {"H_T positive definite, lambda_min / lambda_max", 1e-12, true},
      {"1/2 qd^T H_T qd = kinetic energy body by body, relative", 1e-12, false},
      {"H_T' - 2 C_T skew-symmetric, relative", 1e-7, false},
      {"g_T = dV/dq (central differences), relative", 1e-8, false},
      {"J_c = d(toe pose)/dq (central differences), relative", 1e-8, false}};

  const std::size_t n = std::min<std::size_t>(samples.size(), std::max(count, 1));
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = n == 1 ? 0 : k * (samples.size() - 1) / (n - 1);
    const sim::Sample& s = samples[i];
    const IdentityMeasures m = identity_measures(robot, s);
    ids[0].add(m.symmetry, s.t);
    ids[1].add(m.definiteness, s.t);
    ids[2].add(m.kinetic, s.t);
    ids[3].add(m.skew, s.t);
    ids[4].add(m.gravity, s.t);
    ids[5].add(m.jacobian, s.t);
  }

  std::vector<sim::Check> out;
  char where[96];
  for (const Identity& id : ids) {
    std::snprintf(where, sizeof where, "worst at t = %.3f s of %zu sampled states", id.t, n);
    out.push_back({id.name, id.worst, id.threshold, id.at_least, "", where});
  }
  return out;
}

}  // namespace biped9::report
