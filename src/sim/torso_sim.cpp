// Kirchhoff: ẋ = (J_v⁻¹ ν, ν̇) with ν̇ from (13); Lagrange: ẋ = (q̇_t, q̈_t) from (16), q̇_t(0) =
// J_v⁻¹ ν0. Closed form: the CoM c = r_v + R(ψ) r_c/v moves as c0 + ċ0 t − ½ g t² ĵ with
// ċ0 = ṙ_v + ψ̇ ẑ × R r_c/v, and ψ = ψ0 + ω0 t.
#include "sim/torso_sim.hpp"

#include <cmath>

#include <Eigen/LU>

namespace biped9::sim {

using model::Vector2;
using model::Vector3;

TorsoRun simulate_torso(const model::Torso& torso, double gravity, const Vector3& q0,
                        const Vector3& nu0, double duration, const IntegratorSettings& integrator,
                        double output_dt) {
  using State = std::array<double, 6>;
  const auto kirchhoff = [&](const State& x, State& dx, double) {
    const Vector3 nu(x[3], x[4], x[5]);
    const Vector3 qd = model::J_v(x[2]).transpose() * nu;  // J_v⁻¹ = J_vᵀ (a rotation)
    const Vector3 nud = model::kirchhoff_nudot(torso, gravity, x[2], nu, Vector3::Zero());
    dx = {qd(0), qd(1), qd(2), nud(0), nud(1), nud(2)};
  };
  const auto lagrange = [&](const State& x, State& dx, double) {
    const Vector3 q(x[0], x[1], x[2]), qd(x[3], x[4], x[5]);
    const Vector3 qdd = model::lagrange_qdd(torso, gravity, q, qd, Vector3::Zero());
    dx = {qd(0), qd(1), qd(2), qdd(0), qdd(1), qdd(2)};
  };
  const Vector3 qd0 = model::J_v(q0.z()).transpose() * nu0;
  Stepper<6> k(kirchhoff, integrator), l(lagrange, integrator);
  k.reset(0.0, {q0(0), q0(1), q0(2), nu0(0), nu0(1), nu0(2)});
  l.reset(0.0, {q0(0), q0(1), q0(2), qd0(0), qd0(1), qd0(2)});

  TorsoRun out;
  const long n = std::lround(duration / output_dt);
  // Each integrator to t, unless it gives up (Stepper::gave_up); then the run stops with why.
  const auto advance = [&](Stepper<6>& x, double t) {
    while (x.t1() < t) {
      x.step(duration);
      if (out.failure = x.gave_up(); !out.failure.empty()) {
        out.failure += " at t = " + std::to_string(x.t0()) + " s";
        return false;
      }
    }
    return true;
  };
  for (long i = 0; i <= n; ++i) {
    const double t = i * output_dt;
    if (!advance(k, t) || !advance(l, t)) break;
    const auto a = k.state_at(t), b = l.state_at(t);
    TorsoSample s{t, Vector3(a[0], a[1], a[2]), Vector3(b[0], b[1], b[2]), 0.0, 0.0};
    s.e_p = (s.q_k.head<2>() - s.q_l.head<2>()).norm();
    s.e_p_norms = std::abs(s.q_k.head<2>().norm() - s.q_l.head<2>().norm());
    out.samples.push_back(s);
  }
  return out;
}

Vector3 torso_closed_form(const model::Torso& torso, double gravity, const Vector3& q0,
                          const Vector3& nu0, double t) {
  const Vector3 qd0 = model::J_v(q0.z()).transpose() * nu0;
  const Vector2 Rr0 = model::R(q0.z()) * torso.r_cv;
  const Vector2 c0 = q0.head<2>() + Rr0;
  const Vector2 cd0 = qd0.head<2>() + qd0.z() * Vector2(-Rr0.y(), Rr0.x());
  const Vector2 c = c0 + cd0 * t - 0.5 * gravity * t * t * Vector2::UnitY();
  const double psi = q0.z() + nu0.z() * t;
  const Vector2 r = c - model::R(psi) * torso.r_cv;
  return {r.x(), r.y(), psi};
}

}  // namespace biped9::sim
