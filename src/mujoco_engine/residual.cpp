// Per sample: qpos, qvel, qacc set, mj_inverse; the applied forces subtracted from
// qfrc_inverse one by one, their absolute values summed into ‖terms‖ beside.
#include "mujoco_engine/residual.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

namespace biped9::mujoco_engine {
namespace {

using RowMajorQ = Eigen::Matrix<double, model::kNq, model::kNq, Eigen::RowMajor>;
using Jacobian3 = Eigen::Matrix<double, 3, model::kNq, Eigen::RowMajor>;

void set_state(const mjModel* m, mjData* d, const sim::Sample& s) {
  for (int i = 0; i < model::kNq; ++i) {
    d->qpos[i] = s.q(i);
    d->qvel[i] = s.qd(i);
    d->qacc[i] = s.qdd(i);
  }
  mj_inverse(m, d);
}

// J_cᵀ F_c of the two toes, and its absolute row sums.
void add_toe_wrenches(MujocoRobot& robot, const sim::Sample& s, SampleResidual& out) {
  Jacobian3 jacp, jacr;
  for (int leg = 0; leg < model::kNlegs; ++leg) {
    mj_jacSite(robot.model(), robot.data(), jacp.data(), jacr.data(), robot.toe_site(leg));
    const model::Vector3 F = s.F_c.segment<3>(3 * leg);
    for (int i = 0; i < model::kNq; ++i) {
      const double parts[3] = {jacp(0, i) * F(0), jacp(1, i) * F(1), jacr(2, i) * F(2)};
      for (const double p : parts) {
        out.r(i) -= p;
        out.terms(i) += std::abs(p);
      }
    }
  }
}

// J_cmᵀ f of the push on the torso's CoM.
void add_push(MujocoRobot& robot, const sim::Sample& s, SampleResidual& out) {
  if (s.push.isZero()) return;
  const mjModel* m = robot.model();
  mjData* d = robot.data();
  const mjtNum force[3] = {s.push.x(), s.push.y(), 0.0}, torque[3] = {0.0, 0.0, 0.0};
  model::VectorQ generalized = model::VectorQ::Zero();
  mj_applyFT(m, d, force, torque, d->xipos + 3 * robot.torso_body(), robot.torso_body(),
             generalized.data());
  out.r -= generalized;
  out.terms += generalized.cwiseAbs();
}

}  // namespace

SampleResidual sample_residual(MujocoRobot& robot, const sim::Sample& s) {
  const mjModel* m = robot.model();
  mjData* d = robot.data();
  set_state(m, d, s);
  RowMajorQ M;
  mj_fullM(m, M.data(), d->qM);
  SampleResidual out;
  out.r = Eigen::Map<const model::VectorQ>(d->qfrc_inverse);
  out.terms =
      (M.cwiseAbs() * s.qdd.cwiseAbs()) + Eigen::Map<const model::VectorQ>(d->qfrc_bias).cwiseAbs();
  out.r.tail<6>() -= s.tau;
  out.terms.tail<6>() += s.tau.cwiseAbs();
  add_toe_wrenches(robot, s, out);
  add_push(robot, s, out);
  return out;
}

ResidualSummary run_residual(MujocoRobot& robot, const std::vector<sim::Sample>& samples) {
  ResidualSummary out;
  out.per_sample.reserve(samples.size());
  for (const sim::Sample& s : samples) {
    const SampleResidual r = sample_residual(robot, s);
    const double force = r.r.head<2>().cwiseAbs().maxCoeff();
    const double moment = r.r.tail<7>().cwiseAbs().maxCoeff();
    // A NaN is kept (it fails the check): !(x <= max).
    if (!(force <= out.force)) out.force = force, out.force_at = s.t;
    if (!(moment <= out.moment)) out.moment = moment, out.moment_at = s.t;
    out.force_terms = std::max(out.force_terms, r.terms.head<2>().maxCoeff());
    out.moment_terms = std::max(out.moment_terms, r.terms.tail<7>().maxCoeff());
    out.per_sample.push_back(r.r);
    ++out.samples;
  }
  return out;
}

}  // namespace biped9::mujoco_engine
