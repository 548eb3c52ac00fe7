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

// max_{k ∈ ψ_v, q1..q6} |q_m,k − q_r,k| of row r.
double angle_gap(const Row& r) {
  double gap = 0.0;
  for (int k = 2; k < model::kNq; ++k) raise_max(gap, std::abs(r.model.q(k) - r.ragdoll.q(k)));
  return gap;
}

SideSample ragdoll_sample(const Ragdoll& ragdoll) {
  SideSample s;
  ragdoll.state(s.q, s.qd);
  s.F_c = ragdoll.toe_wrenches();
  s.contacts = ragdoll.contacts();
  return s;
}

// One comparison as it runs: the ragdoll stepped n times per sample behind the model, the
// model's contact switches applied at the nearest step boundary, new welds watched.
class ComparisonRun {
 public:
  ComparisonRun(const model::Robot& robot, const ComparisonSetup& setup, ModelSide& model,
                const RagdollSettings& settings)
      : robot_(robot),
        setup_(setup),
        model_(model),
        settings_(settings),
        weld_iterations_{settings.weld_velocity_iterations, settings.iterations.position},
        n_(settings.substeps),
        h_(1.0 / (setup.sample_rate * n_)),
        ragdoll_(robot, settings.iterations, setup.ground),
        control_(*setup.controller) {}

  Comparison run() {
    const long samples = std::max(1L, std::lround(setup_.duration * setup_.sample_rate));
    out_.time_step = h_;
    out_.gravity_offset = 0.5 * robot_.gravity * (double(samples) / setup_.sample_rate) * h_;
    out_.rows.reserve(std::size_t(samples) + 1);
    start();
    for (long i = 1; i <= samples; ++i) advance_sample(i);
    close_watches();
    out_.clamped_steps = ragdoll_.clamped_steps();
    out_.metrics = comparison_metrics(out_.rows, setup_.thresholds);
    return std::move(out_);
  }

 private:
  // Both sides at t = 0, the welds held from the start watched.
  void start() {
    m_ = model_.start();
    ragdoll_.set_state(setup_.q0, setup_.qd0);
    ragdoll_.set_contacts(m_.contacts);
    ragdoll_.state(q_, qd_);
    control_.start(q_, qd_);
    push_row(0.0, ragdoll_.joint_drift());
    for (int j = 0; j < model::kNlegs; ++j)
      if (m_.contacts.held(j)) watches_.emplace_back(0.0, j, 0.0, robot_.weight());
  }

  // Sample i: the model to t1, the ragdoll's steps with the model's switches between them.
  void advance_sample(long i) {
    t0_ = double(i - 1) / setup_.sample_rate;
    t1_ = double(i) / setup_.sample_rate;
    const Interval interval = model_.advance(t1_);
    m_ = interval.end;
    drift_ = 0.0;
    k_ = 0;
    bool switch_at_end = false;
    for (const ContactSwitch& s : interval.switches) {
      const int k_s = switch_boundary(t0_, h_, n_, s.t);
      step_to(k_s);
      apply_switch(s, boundary(k_s));
      switch_at_end = k_s == n_;
    }
    step_to(n_);
    push_row(t1_, drift_);
    out_.rows.back().wrench_before_switch = switch_at_end;
    retire_full_watches();
  }

  // The time of step boundary k of the current sample.
  double boundary(int k) const { return k == n_ ? t1_ : t0_ + double(k) * h_; }

  // Box2D steps of h up to boundary k_to.
  void step_to(int k_to) {
    for (; k_ < k_to; ++k_) {
      const double t = boundary(k_);
      ragdoll_.state(q_, qd_);
      ragdoll_.apply_torques(control_.torques(t, q_, qd_));
      ragdoll_.apply_torso_force(mean_push(setup_.pushes, t, h_));
      ragdoll_.step(h_, watches_.empty() ? settings_.iterations : weld_iterations_);
      raise_max(drift_, ragdoll_.joint_drift());
      ++out_.ragdoll_steps;
      for (WeldWatch& w : watches_) w.add(t, h_, ragdoll_.toe_wrenches());
    }
  }

  // The model's switch s, applied at t_s: its new welds watched until their window is full or
  // the next switch.
  void apply_switch(const ContactSwitch& s, double t_s) {
    close_watches();
    const Contacts before = ragdoll_.contacts();
    ragdoll_.set_contacts(s.contacts);
    ragdoll_.state(q_, qd_);
    control_.on_switch(s, q_, qd_);
    out_.switches.push_back(s);
    out_.applied_at.push_back(t_s);
    out_.max_switch_shift = std::max(out_.max_switch_shift, std::abs(t_s - s.t));
    for (int j = 0; j < model::kNlegs; ++j)
      if (s.contacts.held(j) && !before.held(j))
        watches_.emplace_back(t_s, j, s.impulse(3 * j + 1), robot_.weight());
  }

  void close_watches() {
    for (const WeldWatch& w : watches_) out_.welds.push_back(w.result());
    watches_.clear();
  }

  void retire_full_watches() {
    std::erase_if(watches_, [&](const WeldWatch& w) {
      if (w.full(t1_)) out_.welds.push_back(w.result());
      return w.full(t1_);
    });
  }

  void push_row(double t, double drift) {
    out_.rows.push_back(
        {t, m_, ragdoll_sample(ragdoll_), model_com(robot_, m_.q, m_.qd), ragdoll_.com(), drift});
  }

  const model::Robot& robot_;
  const ComparisonSetup& setup_;
  ModelSide& model_;
  const RagdollSettings& settings_;
  const SolverIterations weld_iterations_;
  const int n_;     // Box2D steps per sample
  const double h_;  // Box2D step, s
  Ragdoll ragdoll_;
  RagdollController& control_;
  Comparison out_;
  std::vector<WeldWatch> watches_;
  SideSample m_;                // the model's latest sample
  VectorQ q_, qd_;              // the ragdoll's state before a step
  double t0_ = 0.0, t1_ = 0.0;  // the current sample's interval, s
  int k_ = 0;                   // the ragdoll's next step boundary in it
  double drift_ = 0.0;          // the largest joint drift over its steps, m
};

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
  return ComparisonRun(robot, setup, model, settings).run();
}

std::vector<Metric> comparison_metrics(const std::vector<Row>& rows, const Thresholds& thresholds) {
  double com = 0.0, angle = 0.0, drift = 0.0, force_sq = 0.0, moment_sq = 0.0;
  long support = 0, excluded = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    raise_max(com,
              std::hypot(r.com_model.x() - r.com_ragdoll.x(), r.com_model.y() - r.com_ragdoll.y()));
    raise_max(angle, angle_gap(r));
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

std::optional<AngleDivergence> angle_divergence(const std::vector<Row>& rows, double threshold) {
  double gap_reference = 0.0;
  for (const Row& r : rows) {
    const double gap = angle_gap(r);
    if (r.t <= kDivergenceReference) {
      if (!(gap <= threshold)) return std::nullopt;
      gap_reference = gap;
    } else if (!(gap <= threshold)) {
      if (!(gap_reference > 0.0)) return std::nullopt;
      return AngleDivergence{gap_reference, r.t,
                             (r.t - kDivergenceReference) / std::log(threshold / gap_reference)};
    }
  }
  return std::nullopt;
}

}  // namespace biped9::ragdoll
