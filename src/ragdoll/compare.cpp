// Metrics over rows i = 0..N (model m, ragdoll r):
//   com_position_max = max_i |c_m − c_r|,   angle_max = max_i max_{k ∈ ψ_v, q1..q6} |q_m,k −
//   q_r,k|, wrench_force_rms = sqrt(Σ_S |f_m − f_r|² / |S|),  wrench_moment_rms = sqrt(Σ_S (n_m −
//   n_r)² / |S|)
// over S = {i ≥ 1 in single support}, at the stance toe; joint_drift_max = max_i drift_i.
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

bool Comparison::pass() const {
  return std::all_of(metrics.begin(), metrics.end(), [](const Metric& m) { return m.pass(); });
}

Comparison run_comparison(const model::Robot& robot, const ComparisonSetup& setup, ModelSide& model,
                          const RagdollSettings& settings) {
  const long samples = std::max(1L, std::lround(setup.duration * setup.sample_rate));
  const double h = 1.0 / (setup.sample_rate * settings.substeps);
  Comparison out;
  out.time_step = h;
  out.gravity_offset = 0.5 * robot.gravity * (double(samples) / setup.sample_rate) * h;
  out.rows.reserve(std::size_t(samples) + 1);

  Ragdoll ragdoll(robot, settings.iterations);
  SideSample m = model.start();
  ragdoll.set_state(setup.q0, setup.qd0);
  ragdoll.set_contacts(m.contacts);
  const auto push_row = [&](double t, double drift) {
    out.rows.push_back(
        {t, m, ragdoll_sample(ragdoll), model_com(robot, m.q, m.qd), ragdoll.com(), drift});
  };
  push_row(0.0, ragdoll.joint_drift());

  VectorQ q, qd;
  for (long i = 1; i <= samples; ++i) {
    const double t0 = double(i - 1) / setup.sample_rate;
    const double t1 = double(i) / setup.sample_rate;
    m = model.advance(t1);
    ragdoll.set_contacts(m.contacts);
    double drift = 0.0;
    for (int s = 0; s < settings.substeps; ++s) {
      ragdoll.state(q, qd);
      ragdoll.apply_torques(setup.torques(t0 + double(s) * h, q, qd));
      ragdoll.step(h);
      drift = std::max(drift, ragdoll.joint_drift());
    }
    push_row(t1, drift);
  }
  out.ragdoll_steps = samples * settings.substeps;
  out.clamped_steps = ragdoll.clamped_steps();
  out.metrics = comparison_metrics(out.rows, setup.thresholds);
  return out;
}

std::vector<Metric> comparison_metrics(const std::vector<Row>& rows, const Thresholds& thresholds) {
  double com = 0.0, angle = 0.0, drift = 0.0, force_sq = 0.0, moment_sq = 0.0;
  long support = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    com = std::max(
        com, std::hypot(r.com_model.x() - r.com_ragdoll.x(), r.com_model.y() - r.com_ragdoll.y()));
    for (int k = 2; k < model::kNq; ++k)
      angle = std::max(angle, std::abs(r.model.q(k) - r.ragdoll.q(k)));
    drift = std::max(drift, r.drift);
    if (i == 0 || r.model.contacts.count() != 1) continue;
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
      {"wrench_force_rms", "N", rms(force_sq), thresholds.wrench_force_rms, support},
      {"wrench_moment_rms", "N m", rms(moment_sq), thresholds.wrench_moment_rms, support},
      {"joint_drift_max", "m", drift, thresholds.joint_drift, n},
  };
}

}  // namespace biped9::ragdoll
