#include "sim/impact.hpp"

#include <array>

#include <Eigen/Cholesky>

namespace biped9::sim {
namespace {

Impact holding(const model::Data& d, model::Contacts held, const Eigen::LLT<model::MatrixQ>& llt) {
  using RowsA = Eigen::Matrix<double, Eigen::Dynamic, model::kNq, 0, model::kNc, model::kNq>;
  const int n = 3 * held.count();
  Impact out;
  out.held = held;
  out.impulse.setZero();
  out.qd_plus = d.qd;
  if (n == 0) return out;
  RowsA J(n, model::kNq);
  for (int j = 0, r = 0; j < model::kNlegs; ++j)
    if (held.held(j)) {
      J.middleRows<3>(r) = d.Jc.middleRows<3>(3 * j);
      r += 3;
    }
  const Eigen::Matrix<double, model::kNq, Eigen::Dynamic, 0, model::kNq, model::kNc> Hinv_JT =
      llt.solve(J.transpose());
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, model::kNc, model::kNc> A =
      J * Hinv_JT;
  const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, model::kNc, 1> Lambda =
      A.ldlt().solve(-(J * d.qd));
  out.qd_plus = d.qd + Hinv_JT * Lambda;
  for (int j = 0, r = 0; j < model::kNlegs; ++j)
    if (held.held(j)) {
      out.impulse.segment<3>(3 * j) = Lambda.segment<3>(r);
      r += 3;
    }
  return out;
}

}  // namespace

Impact impact_holding(const model::Data& d, model::Contacts held) {
  return holding(d, held, Eigen::LLT<model::MatrixQ>(d.H));
}

Impact plastic_impact(const model::Data& d, model::Contacts touching, double weight,
                      const std::array<model::Vector2, model::kNlegs>& normal) {
  const Eigen::LLT<model::MatrixQ> llt(d.H);
  const double tol = kImpulseTime * weight;
  // The candidate sets, largest first: every touching foot, then each one alone, then none.
  const std::array<model::Contacts, 4> sets = {touching, model::Contacts{touching.foot1, false},
                                               model::Contacts{false, touching.foot2},
                                               model::Contacts{}};
  for (const model::Contacts& held : sets) {
    if (held.count() == 0 && &held != &sets.back()) continue;  // a foot not touching
    const Impact imp = holding(d, held, llt);
    bool consistent = true;
    for (int j = 0; j < model::kNlegs; ++j) {
      if (!touching.held(j)) continue;
      if (held.held(j)) {
        consistent = consistent && normal[j].dot(imp.impulse.segment<2>(3 * j)) >= -tol;
      } else {
        const model::Vector2 toe_v = d.Jc.middleRows<2>(3 * j) * imp.qd_plus;
        consistent = consistent && normal[j].dot(toe_v) >= -kSeparationSpeed;
      }
    }
    if (consistent) return imp;
  }
  return holding(d, touching, llt);  // no consistent set: the checks name the pull
}

}  // namespace biped9::sim
