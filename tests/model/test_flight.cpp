// Flight (41) with zero torques for 2 s: energy, horizontal CoM velocity and angular momentum
// about the CoM stay constant, and the CoM accelerates at −g, to 1e-8.
#include <gtest/gtest.h>

#include <array>

#include <boost/numeric/odeint.hpp>

#include "model/dynamics.hpp"
#include "model/energy.hpp"
#include "terms_fixture.hpp"

namespace biped9::model {
namespace {

using test::robot;
using State18 = std::array<double, 2 * kNq>;

void flight_rhs(const State18& x, State18& dxdt, double) {
  const Eigen::Map<const VectorQ> q(x.data()), qd(x.data() + kNq);
  Data d;
  compute_terms(robot(), q, qd, d);
  const VectorQ qdd = forward_dynamics_flight(d, VectorQ::Zero());
  for (int i = 0; i < kNq; ++i) {
    dxdt[i] = qd(i);
    dxdt[kNq + i] = qdd(i);
  }
}

// CoM acceleration Σ m (J q̈ + J̇ q̇) / M, through the body Jacobians.
Vector2 com_acceleration(const Data& d, const VectorQ& qdd) {
  const Robot& r = robot();
  const Vector2 Rr = d.R0v * r.torso.r_cv;
  Vector2 a =
      r.torso.mass * (qdd.head<2>() + qdd(2) * Vector2(-Rr.y(), Rr.x()) - d.qd(2) * d.qd(2) * Rr);
  for (int j = 0; j < kNlegs; ++j) {
    Eigen::Matrix<double, 6, 1> qdd_p;
    qdd_p << qdd.head<3>(), qdd.segment<3>(leg_offset(j));
    for (int k = 0; k < kNlinks; ++k)
      a += r.legs[j][k].mass * (d.leg[j].cm[k].mmJ_v * qdd_p + d.leg[j].cm[k].Jdot_qd);
  }
  return a / r.total_mass();
}

TEST(Flight, InvariantsHoldOverTwoSeconds) {
  State18 x{};
  const double q0[kNq] = {0.0, 2.0, 0.2, 0.4, -0.9, 0.3, -0.5, -0.2, 0.1};
  const double qd0[kNq] = {1.5, 3.0, 0.8, -2.0, 1.0, 3.0, 2.5, -1.5, -2.0};
  std::copy(q0, q0 + kNq, x.begin());
  std::copy(qd0, qd0 + kNq, x.begin() + kNq);

  const auto measure = [](const State18& s) {
    Data d;
    compute_terms(robot(), Eigen::Map<const VectorQ>(s.data()),
                  Eigen::Map<const VectorQ>(s.data() + kNq), d);
    return std::pair{d, compute_energetics(robot(), d)};
  };
  const auto [d0, e0] = measure(x);
  const double energy0 = e0.kinetic + e0.potential;
  const double scale = e0.kinetic + std::abs(e0.potential);

  boost::numeric::odeint::runge_kutta4<State18> rk4;
  const double dt = 2e-4;
  double max_dE = 0, max_dvx = 0, max_dL = 0, max_da = 0, max_dy = 0;
  for (int step = 1; step <= 10000; ++step) {
    rk4.do_step(flight_rhs, x, (step - 1) * dt, dt);
    if (step % 100) continue;
    const double t = step * dt;
    const auto [d, e] = measure(x);
    max_dE = std::max(max_dE, std::abs(e.kinetic + e.potential - energy0) / scale);
    max_dvx = std::max(max_dvx, std::abs(e.com_velocity.x() - e0.com_velocity.x()));
    max_dL = std::max(max_dL, std::abs(e.angular_momentum - e0.angular_momentum));
    // The CoM falls on the parabola of its initial state.
    const double y = e0.com.y() + e0.com_velocity.y() * t - 0.5 * robot().gravity * t * t;
    max_dy = std::max(max_dy, std::abs(e.com.y() - y));
    const Vector2 a = com_acceleration(d, forward_dynamics_flight(d, VectorQ::Zero()));
    max_da = std::max(max_da, (a - Vector2(0.0, -robot().gravity)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(max_dE, 1e-8);
  EXPECT_LT(max_dvx, 1e-8);
  EXPECT_LT(max_dL, 1e-8);
  EXPECT_LT(max_dy, 1e-8);
  EXPECT_LT(max_da, 1e-10);
}

}  // namespace
}  // namespace biped9::model
