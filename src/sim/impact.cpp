#include "sim/impact.hpp"

#include <Eigen/Cholesky>

namespace biped9::sim {

Impact plastic_impact(const model::Data& d, model::Contacts after) {
  using RowsA = Eigen::Matrix<double, Eigen::Dynamic, model::kNq, 0, model::kNc, model::kNq>;
  const int n = 3 * after.count();
  RowsA J(n, model::kNq);
  for (int j = 0, r = 0; j < model::kNlegs; ++j)
    if (after.held(j)) {
      J.middleRows<3>(r) = d.Jc.middleRows<3>(3 * j);
      r += 3;
    }
  const Eigen::LLT<model::MatrixQ> llt(d.H);
  const Eigen::Matrix<double, model::kNq, Eigen::Dynamic, 0, model::kNq, model::kNc> Hinv_JT =
      llt.solve(J.transpose());
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, model::kNc, model::kNc> A =
      J * Hinv_JT;
  const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, model::kNc, 1> Lambda =
      A.ldlt().solve(-(J * d.qd));
  Impact out;
  out.qd_plus = d.qd + Hinv_JT * Lambda;
  out.impulse.setZero();
  for (int j = 0, r = 0; j < model::kNlegs; ++j)
    if (after.held(j)) {
      out.impulse.segment<3>(3 * j) = Lambda.segment<3>(r);
      r += 3;
    }
  return out;
}

}  // namespace biped9::sim
