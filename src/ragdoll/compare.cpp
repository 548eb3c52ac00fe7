// Metrics over rows i = 0..N (model m, ragdoll r):
//   com_position_max = max_i |c_m − c_r|,   angle_max = max_i max_{k ∈ ψ_v, q1..q6} |q_m,k −
//   q_r,k|, wrench_force_rms = sqrt(Σ_S |f_m − f_r|² / |S|),  wrench_moment_rms = sqrt(Σ_S (n_m −
//   n_r)² / |S|)
// over S = {i ≥ 1 in single support, not wrench_before_switch}, at the stance toe;
// joint_drift_max = max_i drift_i. The ragdoll's torso is pushed with the pushes' mean force
// over each Box2D step (the impulse ∫ f dt of the step, exactly).
#include "ragdoll/compare.hpp"

#include <algorithm>
#include <cmath>

#include "model/energy.hpp"
#include "model/kinematics.hpp"

namespace biped9::ragdoll {
namespace {

Vector2 model_com(const model::Robot& robot, const VectorQ& q, const VectorQ& qd) {
  model::Data data;
  data.q = q;
  data.qd = qd;
  model::forward_kinematics(robot, data);
  return model::compute_energetics(robot, data).com;
}

// A running max that keeps a NaN: a ragdoll gone non-finite fails its metrics (std::max would
// drop the NaN).
void raise_max(double& max, double x) {
  if (!std::isnan(max) && !(x <= max)) max = x;
}

// The pushes' mean force over the Box2D step [t, t + h]: Σ_p f_p |[t, t + h] ∩ [t_p, t_p + d_p]| /
// h, so that each step carries the pushes' exact impulse, wherever a push starts or stops.
Vector2 mean_push(const std::vector<sim::Push>& pushes, double t, double h) {
  Vector2 impulse = Vector2::Zero();
  for (const sim::Push& p : pushes) {
    const double overlap = std::min(t + h, p.t + p.duration) - std::max(t, p.t);
    if (overlap > 0) impulse += overlap * p.force;
  }
  return impulse / h;
}

SideSample ragdoll_sample(const Ragdoll& ragdoll) {
  SideSample s;
  ragdoll.state(s.q, s.qd);
  s.F_c = ragdoll.toe_wrenches();
  s.contacts = ragdoll.contacts();
  return s;
}

}  // namespace

Thresholds default_thresholds(const model::Robot& robot) {
  const double foot = std::min(robot.legs[0][2].length, robot.legs[1][2].length);
  return {1e-3, 0.01, 0.05 * robot.weight(), 0.05 * robot.weight() * foot, 1e-4};
}

int switch_boundary(double t0, double h, int n, double t) {
  const double k = std::round((t - t0) / h);
  if (!(k > 0.0)) return 0;
  return k >= double(n) ? n : int(k);
}

bool Comparison::pass() const {
  return std::all_of(metrics.begin(), metrics.end(), [](const Metric& m) { return m.pass(); });
}

Comparison run_comparison(const model::Robot& robot, const ComparisonSetup& setup, ModelSide& model,
                          const RagdollSettings& settings) {
  const long samples = std::max(1L, std::lround(setup.duration * setup.sample_rate));
  const int n = settings.substeps;
  const double h = 1.0 / (setup.sample_rate * n);
  Comparison out;
  out.time_step = h;
  out.gravity_offset = 0.5 * robot.gravity * (double(samples) / setup.sample_rate) * h;
  out.rows.reserve(std::size_t(samples) + 1);

  Ragdoll ragdoll(robot, settings.iterations, setup.ground);
  const SolverIterations weld_iterations{settings.weld_velocity_iterations,
                                         settings.iterations.position};
  RagdollController& control = *setup.controller;
  SideSample m = model.start();
  VectorQ q, qd;
  ragdoll.set_state(setup.q0, setup.qd0);
  ragdoll.set_contacts(m.contacts);
  ragdoll.state(q, qd);
  control.start(q, qd);
  const auto push_row = [&](double t, double drift) {
    out.rows.push_back(
        {t, m, ragdoll_sample(ragdoll), model_com(robot, m.q, m.qd), ragdoll.com(), drift});
  };
  push_row(0.0, ragdoll.joint_drift());
  // New welds (those at t = 0 too) watched until their window is full or the next switch.
  std::vector<WeldWatch> watches;
  for (int j = 0; j < model::kNlegs; ++j)
    if (m.contacts.held(j)) watches.emplace_back(0.0, j, 0.0, robot.weight());
  const auto close_watches = [&] {
    for (const WeldWatch& w : watches) out.welds.push_back(w.result());
    watches.clear();
  };

  for (long i = 1; i <= samples; ++i) {
    const double t0 = double(i - 1) / setup.sample_rate;
    const double t1 = double(i) / setup.sample_rate;
    const Interval interval = model.advance(t1);
    m = interval.end;
    const auto boundary = [&](int k) { return k == n ? t1 : t0 + double(k) * h; };
    // Box2D steps of h up to boundary k_to.
    double drift = 0.0;
    int k = 0;
    const auto step_to = [&](int k_to) {
      for (; k < k_to; ++k) {
        const double t = boundary(k);
        ragdoll.state(q, qd);
        ragdoll.apply_torques(control.torques(t, q, qd));
        ragdoll.apply_torso_force(mean_push(setup.pushes, t, h));
        ragdoll.step(h, watches.empty() ? settings.iterations : weld_iterations);
        raise_max(drift, ragdoll.joint_drift());
        ++out.ragdoll_steps;
        for (WeldWatch& w : watches) w.add(t, h, ragdoll.toe_wrenches());
      }
    };
    bool switch_at_end = false;
    for (const ContactSwitch& s : interval.switches) {
      const int k_s = switch_boundary(t0, h, n, s.t);
      step_to(k_s);
      const double t_s = boundary(k_s);
      close_watches();
      const Contacts before = ragdoll.contacts();
      ragdoll.set_contacts(s.contacts);
      ragdoll.state(q, qd);
      control.on_switch(s, q, qd);
      out.switches.push_back(s);
      out.applied_at.push_back(t_s);
      out.max_switch_shift = std::max(out.max_switch_shift, std::abs(t_s - s.t));
      for (int j = 0; j < model::kNlegs; ++j)
        if (s.contacts.held(j) && !before.held(j))
          watches.emplace_back(t_s, j, s.impulse(3 * j + 1), robot.weight());
      switch_at_end = k_s == n;
    }
    step_to(n);
    push_row(t1, drift);
    out.rows.back().wrench_before_switch = switch_at_end;
    std::erase_if(watches, [&](const WeldWatch& w) {
      if (w.full(t1)) out.welds.push_back(w.result());
      return w.full(t1);
    });
  }
  for (const WeldWatch& w : watches) out.welds.push_back(w.result());
  out.clamped_steps = ragdoll.clamped_steps();
  out.metrics = comparison_metrics(out.rows, setup.thresholds);
  return out;
}

std::vector<Metric> comparison_metrics(const std::vector<Row>& rows, const Thresholds& thresholds) {
  double com = 0.0, angle = 0.0, drift = 0.0, force_sq = 0.0, moment_sq = 0.0;
  long support = 0, excluded = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    raise_max(com,
              std::hypot(r.com_model.x() - r.com_ragdoll.x(), r.com_model.y() - r.com_ragdoll.y()));
    for (int k = 2; k < model::kNq; ++k) raise_max(angle, std::abs(r.model.q(k) - r.ragdoll.q(k)));
    raise_max(drift, r.drift);
    if (i == 0 || r.model.contacts.count() != 1) continue;
    if (r.wrench_before_switch) {
      ++excluded;
      continue;
    }
    const int o = r.model.contacts.foot1 ? 0 : 3;
    const double dfx = r.model.F_c(o) - r.ragdoll.F_c(o);
    const double dfy = r.model.F_c(o + 1) - r.ragdoll.F_c(o + 1);
    const double dn = r.model.F_c(o + 2) - r.ragdoll.F_c(o + 2);
    force_sq += dfx * dfx + dfy * dfy;
    moment_sq += dn * dn;
    ++support;
  }
  const long n = long(rows.size());
  const auto rms = [support](double sum_sq) {
    return support > 0 ? std::sqrt(sum_sq / double(support)) : 0.0;
  };
  return {
      {"com_position_max", "m", com, thresholds.com_position, n},
      {"angle_max", "rad", angle, thresholds.angle, n},
      {"wrench_force_rms", "N", rms(force_sq), thresholds.wrench_force_rms, support, excluded},
      {"wrench_moment_rms", "N m", rms(moment_sq), thresholds.wrench_moment_rms, support, excluded},
      {"joint_drift_max", "m", drift, thresholds.joint_drift, n},
  };
}

}  // namespace biped9::ragdoll
