// The gait controller (control/controller.hpp) on its own, at states built from the plan:
//   on the plan (y = y_ref, ẏ = ẏ_ref) the commanded outputs accelerate as the references,
//     ÿ = J q̈ + J̇ q̇ = ÿ_ref, with ÿ_ref the references' second central differences in τ
//     (Richardson-extrapolated);
//   off it, ÿ* = ÿ_ref + 2ω_n (ẏ_ref − ẏ) + ω_n² (y_ref − y) (ω_n = 20 rad/s);
//   the torques and toe wrenches it returns produce its accelerations through (49),
//     H q̈ + C q̇ + g = (0, τ) + J_cᵀ F_c, with F_c = 0 on free feet and in flight;
//   double support splits the load with both normal forces positive and each centre of
//   pressure on its sole.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <Eigen/LU>

#include "control/controller.hpp"
#include "control/ik.hpp"
#include "model/terms.hpp"
#include "sim/scenario.hpp"

namespace biped9::sim {
namespace {

using model::Vector2;
using model::Vector3;
using model::VectorQ;

const model::Robot& ctl_robot() {
  static const model::Robot robot = model::Robot::table2();
  return robot;
}

// The references of a phase at τ as Σ0 outputs: hip x, y, torso angle, and per leg its toe
// x, y and foot angle (held feet: their planned pose).
struct PlannedOutputs {
  Vector3 hip;
  std::array<Vector3, model::kNlegs> foot;
};

PlannedOutputs planned_outputs(const control::GaitPhase& ph, double tau) {
  PlannedOutputs out;
  out.hip << ph.hip_x(tau).p, ph.hip_y(tau).p, ph.psi(tau).p;
  const model::Contacts held = model::contacts_of(ph.phase);
  for (int j = 0; j < model::kNlegs; ++j) {
    const control::FootPose pose = held.held(j) ? ph.feet[j] : [&] {
      const control::FootRef f = control::swing_reference(ph.swing[j], ph.duration, tau);
      return control::FootPose{f.ankle, f.pitch};
    }();
    const Vector2 toe = control::toe_of(ctl_robot().legs[j][2], pose);
    out.foot[j] << toe.x(), toe.y(), std::numbers::pi / 2 + pose.pitch;
  }
  return out;
}

// First and second derivatives of the planned outputs in τ: central differences of steps h and
// h/2 combined by Richardson extrapolation, (4 D(h/2) − D(h)) / 3, which cancels their h² terms.
struct PlannedRates {
  Vector3 hip_v, hip_a;
  std::array<Vector3, model::kNlegs> foot_v, foot_a;
};

PlannedRates reference_differences(const control::GaitPhase& ph, double tau, double h) {
  const PlannedOutputs m = planned_outputs(ph, tau - h), c = planned_outputs(ph, tau),
                       p = planned_outputs(ph, tau + h);
  PlannedRates r;
  r.hip_v = (p.hip - m.hip) / (2 * h);
  r.hip_a = (p.hip - 2 * c.hip + m.hip) / (h * h);
  for (int j = 0; j < model::kNlegs; ++j) {
    r.foot_v[j] = (p.foot[j] - m.foot[j]) / (2 * h);
    r.foot_a[j] = (p.foot[j] - 2 * c.foot[j] + m.foot[j]) / (h * h);
  }
  return r;
}

PlannedRates planned_rates(const control::GaitPhase& ph, double tau) {
  const double h = 2e-3;
  const PlannedRates coarse = reference_differences(ph, tau, h),
                     fine = reference_differences(ph, tau, h / 2);
  const auto extrapolate = [](const Vector3& c, const Vector3& f) { return (4 * f - c) / 3; };
  PlannedRates r;
  r.hip_v = extrapolate(coarse.hip_v, fine.hip_v);
  r.hip_a = extrapolate(coarse.hip_a, fine.hip_a);
  for (int j = 0; j < model::kNlegs; ++j) {
    r.foot_v[j] = extrapolate(coarse.foot_v[j], fine.foot_v[j]);
    r.foot_a[j] = extrapolate(coarse.foot_a[j], fine.foot_a[j]);
  }
  return r;
}

// The state on the plan at τ: the hip and torso at their references, each leg by inverse
// kinematics at its planned pose; the velocities those of the references (the legs' joint
// rates from J_c q̇ = ẏ_foot).
model::Data state_on_plan(const control::GaitPhase& ph, double tau) {
  const model::Robot& robot = ctl_robot();
  const PlannedOutputs y = planned_outputs(ph, tau);
  const PlannedRates rates = planned_rates(ph, tau);
  VectorQ q = VectorQ::Zero(), qd = VectorQ::Zero();
  q.head<3>() = y.hip;
  qd.head<3>() = rates.hip_v;
  for (int j = 0; j < model::kNlegs; ++j) {
    const double L3 = robot.legs[j][2].length, pitch = y.foot[j](2) - std::numbers::pi / 2;
    const Vector2 ankle = y.foot[j].head<2>() - L3 * Vector2(std::cos(pitch), std::sin(pitch));
    const auto joints = control::leg_ik(robot, j, y.hip.head<2>(), y.hip(2), {ankle, pitch});
    EXPECT_TRUE(joints.has_value()) << "leg " << j;
    if (joints) q.segment<3>(model::leg_offset(j)) = *joints;
  }
  model::Data d;
  model::compute_terms(robot, q, qd, d);
  for (int j = 0; j < model::kNlegs; ++j) {
    const int o = model::leg_offset(j);
    const auto J = d.Jc.middleRows<3>(3 * j);
    const Vector3 rest = rates.foot_v[j] - J.leftCols<3>() * qd.head<3>();
    qd.segment<3>(o) = J.middleCols<3>(o).partialPivLu().solve(rest);
  }
  model::compute_terms(robot, q, qd, d);
  return d;
}

// The phases of the walk and the step whose references are the plan's own (not restarted from
// the state at entry, wholly or the hip's x).
std::vector<std::pair<std::string, std::size_t>> planned_phases() {
  std::vector<std::pair<std::string, std::size_t>> out;
  for (const char* name : {"step", "walk"}) {
    const control::GaitPlan plan = plan_of(find_scenario(name), ctl_robot());
    for (std::size_t i = 0; i < plan.phases.size(); ++i) {
      const control::GaitPhase& ph = plan.phases[i];
      if (ph.phase != model::Phase::flight && !ph.from_state && !ph.hip_from_state && !ph.com_x &&
          !ph.regulate_L && ph.hip_x_restart == 0)
        out.emplace_back(name, i);
    }
  }
  return out;
}

// Each output's acceleration J q̈ + J̇ q̇ under the controller's q̈.
struct OutputAccelerations {
  Vector3 hip;
  std::array<Vector3, model::kNlegs> foot;
};

OutputAccelerations output_accelerations(const model::Data& d, const VectorQ& qdd) {
  OutputAccelerations a;
  a.hip = qdd.head<3>();
  for (int j = 0; j < model::kNlegs; ++j)
    a.foot[j] = d.Jc.middleRows<3>(3 * j) * qdd + d.Jcdot_qd.segment<3>(3 * j);
  return a;
}

// The residual of (49) for the controller's output, relative to the largest term in it.
double equation_of_motion_residual(const model::Data& d, const control::ControlOutput& out) {
  const VectorQ lhs = d.H * out.qdd + d.C_qd + d.g;
  const VectorQ rhs = model::actuation(out.tau) + d.Jc.transpose() * out.F_c;
  const double scale = std::max({(d.H * out.qdd).cwiseAbs().maxCoeff(), d.g.cwiseAbs().maxCoeff(),
                                 (d.Jc.transpose() * out.F_c).cwiseAbs().maxCoeff()});
  return (lhs - rhs).cwiseAbs().maxCoeff() / scale;
}

TEST(Controller, OnThePlanTheOutputsAccelerateAsTheReferences) {
  const auto phases = planned_phases();
  ASSERT_GE(phases.size(), 12u);  // the step's single support, the walk's 6 steps and more
  for (const auto& [name, index] : phases) {
    SCOPED_TRACE(name + " phase " + std::to_string(index));
    const control::GaitPlan plan = plan_of(find_scenario(name), ctl_robot());
    const control::GaitPhase& ph = plan.phases[index];
    control::GaitController ctl(ctl_robot(), plan);
    const double tau = 0.4 * ph.duration;
    const model::Data d = state_on_plan(ph, tau);
    ctl.enter(index, 0.0, d);
    const control::ControlOutput out = ctl.control(tau, d, model::VectorC::Zero());
    EXPECT_LT(out.e_track, 1e-12);

    const PlannedRates ref = planned_rates(ph, tau);
    const OutputAccelerations a = output_accelerations(d, out.qdd);
    const model::Contacts held = model::contacts_of(ph.phase);
    // The differences' round-off (about ε |y| / h²) and their truncation: measured up to 4e-8.
    EXPECT_LT((a.hip - ref.hip_a).cwiseAbs().maxCoeff(), 1e-7) << a.hip.transpose();
    for (int j = 0; j < model::kNlegs; ++j) {
      if (held.held(j)) {
        // A held foot stays put: J_c q̈ + J̇_c q̇ = −γ = 0.
        EXPECT_LT(a.foot[j].cwiseAbs().maxCoeff(), 1e-12) << "leg " << j;
        EXPECT_EQ(ref.foot_a[j].cwiseAbs().maxCoeff(), 0.0);
      } else {
        EXPECT_LT((a.foot[j] - ref.foot_a[j]).cwiseAbs().maxCoeff(), 1e-7)
            << "leg " << j << ": " << a.foot[j].transpose() << " vs " << ref.foot_a[j].transpose();
        EXPECT_GT(ref.foot_a[j].cwiseAbs().maxCoeff(), 0.1);  // a swing that does accelerate
      }
    }
    EXPECT_LT(equation_of_motion_residual(d, out), 1e-13);
  }
}

// Off the plan by (δy, δẏ) in the hip's height, the commanded ÿ_hip changes by
// −ω_n² δy − 2ω_n δẏ, and the other outputs' commands do not.
TEST(Controller, TrackingErrorsDecayAtTheBandwidth) {
  const control::GaitPlan plan = plan_of(find_scenario("walk"), ctl_robot());
  std::size_t index = 0;  // the first single support
  while (index < plan.phases.size() && plan.phases[index].phase != model::Phase::single1) ++index;
  ASSERT_LT(index, plan.phases.size());
  const control::GaitPhase& ph = plan.phases[index];
  const double tau = 0.3 * ph.duration, omega_n = 20.0, dy = 2e-3, dyd = -5e-3;
  model::Data on = state_on_plan(ph, tau);
  control::GaitController ctl(ctl_robot(), plan, omega_n);
  ctl.enter(index, 0.0, on);
  const control::ControlOutput out_on = ctl.control(tau, on, model::VectorC::Zero());

  model::Data off;
  VectorQ q = on.q, qd = on.qd;
  q(1) += dy;
  qd(1) += dyd;
  model::compute_terms(ctl_robot(), q, qd, off);
  const control::ControlOutput out_off = ctl.control(tau, off, model::VectorC::Zero());
  EXPECT_NEAR(out_off.qdd(1) - out_on.qdd(1), -omega_n * omega_n * dy - 2 * omega_n * dyd, 1e-12);
  EXPECT_NEAR(out_off.qdd(0), out_on.qdd(0), 1e-12);
  EXPECT_NEAR(out_off.qdd(2), out_on.qdd(2), 1e-12);
  EXPECT_NEAR(out_off.e_track, dy, 1e-12);
  EXPECT_LT(equation_of_motion_residual(off, out_off), 1e-13);
}

// Double support: the total wrench split between the feet with f_n > 0 each, and each centre of
// pressure toe + n / f_y on its sole (flat ground: toe − L3 ≤ p ≤ toe), in the first half of each
// phase (a foot to be released is unloaded over the second).
TEST(Controller, DoubleSupportLoadsBothSolesWithinTheirFeet) {
  const control::GaitPlan plan = plan_of(find_scenario("walk"), ctl_robot());
  int both_loaded = 0;
  for (std::size_t index = 0; index < plan.phases.size(); ++index) {
    const control::GaitPhase& ph = plan.phases[index];
    if (ph.phase != model::Phase::double_support || ph.hip_from_state || ph.hip_x_restart > 0)
      continue;
    SCOPED_TRACE("phase " + std::to_string(index));
    control::GaitController ctl(ctl_robot(), plan);
    const double tau = 0.25 * ph.duration;  // before a released foot is unloaded (from T/2)
    const model::Data d = state_on_plan(ph, tau);
    ctl.enter(index, 0.0, d);
    const control::ControlOutput out = ctl.control(tau, d, model::VectorC::Zero());
    int loaded = 0;
    for (int j = 0; j < model::kNlegs; ++j) {
      const double fy = out.F_c(3 * j + 1), n = out.F_c(3 * j + 2);
      const double toe = d.leg[j].toe.p.x(), L3 = ctl_robot().legs[j][2].length;
      EXPECT_GE(fy, 0.0) << "leg " << j;
      if (fy == 0.0) {
        EXPECT_EQ(n, 0.0) << "leg " << j;  // an unloaded foot: no moment either
        continue;
      }
      ++loaded;
      EXPECT_GE(toe + n / fy, toe - L3 - 1e-12) << "leg " << j;
      EXPECT_LE(toe + n / fy, toe + 1e-12) << "leg " << j;
    }
    EXPECT_LT(equation_of_motion_residual(d, out), 1e-13);
    both_loaded += loaded == 2;
  }
  // Between steps the ZMP lies between the feet (the stop restarts the hip's x from the state).
  EXPECT_EQ(both_loaded, 5);
}

// Flight: nothing acts on the torso rows, H_t q̈ = −b_t; the toes' references start where the
// toes are, so a flight entered at any state has no tracking error at τ = 0.
TEST(Controller, FlightTorquesLeaveTheTorsoBallistic) {
  const control::GaitPlan plan = plan_of(find_scenario("jump"), ctl_robot());
  std::size_t index = 0;
  while (index < plan.phases.size() && plan.phases[index].phase != model::Phase::flight) ++index;
  ASSERT_LT(index, plan.phases.size());
  VectorQ qd = plan.qd0;
  qd << 0.4, 1.5, 0.2, -1.0, 0.5, 0.3, 0.8, -0.6, -0.2;
  model::Data d;
  model::compute_terms(ctl_robot(), plan.q0, qd, d);
  control::GaitController ctl(ctl_robot(), plan);
  ctl.enter(index, 0.0, d);
  const control::ControlOutput at_entry = ctl.control(0.0, d, model::VectorC::Zero());
  EXPECT_LT(at_entry.e_track, 1e-12);
  const control::ControlOutput out = ctl.control(0.03, d, model::VectorC::Zero());
  EXPECT_EQ(out.F_c.cwiseAbs().maxCoeff(), 0.0);
  const Vector3 torso = d.H.topRows<3>() * out.qdd + (d.C_qd + d.g).head<3>();
  EXPECT_LT(torso.cwiseAbs().maxCoeff(), 1e-12 * d.g.cwiseAbs().maxCoeff());
  EXPECT_LT(equation_of_motion_residual(d, out), 1e-13);
}

}  // namespace
}  // namespace biped9::sim
