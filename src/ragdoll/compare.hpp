// The comparison engine: the model (a ModelSide) and the Box2D ragdoll run side by side from the
// same state, each under the same torque source evaluated on its own state, the ragdoll welding
// the feet the model holds and switching them when the model does. Output: one Row per sample
// and the metrics against their thresholds. SI units, Σ0.
//
// Timing: sample i at t_i = i / sample_rate; per sample interval the model advances once and the
// ragdoll takes `substeps` Box2D steps of exactly h = 1 / (sample_rate · substeps), the torques
// evaluated before each. Every Box2D step is h: a switch of the model's contacts at t_s is
// applied at the step boundary nearest t_s (switch_boundary), moved by at most h / 2, and never
// cuts a step. Box2D warm-starts each step with the last step's impulses scaled by the ratio of
// the two steps' lengths, and reports a weld's wrench as impulse / step: a cut leaving a sliver
// (a transition 1e-11 s past a boundary) gave the next step a ratio of 1e6 on the touchdown's
// impact impulse and a weld force of 1e10 N. A cut of any size would still put a ratio of up to
// 1 / piece on the impact impulse, which the weld delivers over its first steps. Moving the
// switch instead is negligible for the ragdoll: h / 2 (25 µs at the default h) is a fraction of
// the 0.2–1 ms over which Box2D's sequential impulses spread a touchdown anyway, the weld is made
// at the foot's pose at the boundary, and the controller keeps the model's phase clock (it is
// told s.t itself, docs/box2d.md).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ragdoll/control.hpp"
#include "ragdoll/model_side.hpp"
#include "ragdoll/ragdoll.hpp"
#include "ragdoll/weld_transient.hpp"
#include "sim/simulator.hpp"

namespace biped9::ragdoll {

struct Thresholds {
  double com_position;       // max |CoM difference|, m
  double angle;              // max |difference| of ψ_v, q1..q6, rad
  double wrench_force_rms;   // RMS |(f_x, f_y) difference| of the stance toe, single support, N
  double wrench_moment_rms;  // RMS |n difference| of the stance toe, single support, N·m
  double joint_drift;        // max distance between the two anchors of a ragdoll joint, m
};

// The agreement required of the 1 s flight, kept for every scenario: CoM 1 mm, angles 0.01 rad,
// toe force 5 % of the weight; the moment at 5 % of weight × the shorter foot (n = (p_x − toe_x)
// f_y spans the foot, docs/CONVENTIONS.md "Contact"); drift 0.1 mm (a tenth of the CoM goal, since
// drift moves the CoM).
Thresholds default_thresholds(const model::Robot& robot);

struct ComparisonSetup {
  std::string scenario;
  VectorQ q0, qd0;
  double duration;              // s, rounded to whole samples (at least one)
  double sample_rate = 1000.0;  // samples per second, 1/s
  double sample_dt() const { return 1.0 / sample_rate; }
  std::shared_ptr<RagdollController> controller;  // the ragdoll's torques
  Thresholds thresholds;
  model::Ground ground;  // the ragdoll's ground (the scenario's; flat by default)
  // On the ragdoll's torso CoM, as their mean force over each Box2D step (the model side has
  // them in its own dynamics).
  std::vector<sim::Push> pushes;
};

// The step boundary, 0..n, nearest t in the sample interval [t0, t0 + n h] (t outside it: the
// nearer end): a switch at t is applied after that many of the interval's Box2D steps.
int switch_boundary(double t0, double h, int n, double t);

// Defaults chosen for agreement at a cost that keeps the walk under 1 s (README "Box2D
// comparison"): h = 50 µs at 1 ms samples, 20 velocity iterations, 200 while a new weld settles.
struct RagdollSettings {
  int substeps = 20;  // Box2D steps per sample
  SolverIterations iterations;
  // Velocity iterations over the kWeldWindow after a weld is made (at t = 0 too), where the
  // solver has no warm start for it.
  int weld_velocity_iterations = 200;
};

struct Row {
  double t;
  SideSample model, ragdoll;
  Vector2 com_model, com_ragdoll;
  double drift;  // max joint drift over the Box2D steps of the interval ending at t (t = 0: now)
  // A switch applied at t, after the interval's last Box2D step: the model's sample already shows
  // it, the ragdoll's toe wrench (a step's mean) is from before it.
  bool wrench_before_switch = false;
};

struct Metric {
  std::string name, unit;
  double value, threshold;
  long samples;  // rows it covers; 0: not applicable (e.g. no single support), counted as a pass
  long excluded = 0;  // rows left out (wrench metrics: wrench_before_switch)
  bool applicable() const { return samples > 0; }
  bool pass() const { return !applicable() || value <= threshold; }
};

struct Comparison {
  std::vector<Row> rows;
  std::vector<Metric> metrics;
  double time_step;  // Box2D h, s
  long ragdoll_steps = 0, clamped_steps = 0;
  std::vector<ContactSwitch> switches;  // the model's, in order
  std::vector<double> applied_at;       // per switch, the step boundary the ragdoll applied it at
  double max_switch_shift = 0.0;        // max |applied_at − t| over the switches, s (≤ h / 2)
  std::vector<WeldTransient> welds;     // one per weld made (at t = 0 too)
  // Box2D's symplectic Euler under gravity: x_n = x_0 + v_0 t + ½ g t² + ½ g t h, an offset of
  // ½ g T h at the end time T, m.
  double gravity_offset;
  bool pass() const;
};

Comparison run_comparison(const model::Robot& robot, const ComparisonSetup& setup, ModelSide& model,
                          const RagdollSettings& settings);

// The metrics of the rows, in this order: com_position_max, angle_max, wrench_force_rms,
// wrench_moment_rms, joint_drift_max. The wrench metrics cover the rows t > 0 whose model
// contacts are single support (the ragdoll has no reaction before its first step), except those
// with wrench_before_switch (the model's toe wrench jumps at a switch; the ragdoll's has not yet
// been through a step after it).
std::vector<Metric> comparison_metrics(const std::vector<Row>& rows, const Thresholds& thresholds);

// How an angle gap that grows past the threshold got there: from `gap_reference` at
// kDivergenceReference (the 1 s flight that the thresholds are set for) to the threshold at
// `t_threshold`, growing by a factor e every `e_folding` seconds if exponentially, as two runs of
// a chaotic system (a free chain of seven bodies) diverge from any difference in their states.
inline constexpr double kDivergenceReference = 1.0;  // s
struct AngleDivergence {
  double gap_reference;  // rad, at kDivergenceReference
  double t_threshold;    // s, the first row whose gap exceeds the threshold
  double e_folding;  // s, (t_threshold − kDivergenceReference) / ln(threshold / gap_reference)
};
// Nothing when the gap stays within `threshold` or exceeds it by kDivergenceReference already.
std::optional<AngleDivergence> angle_divergence(const std::vector<Row>& rows, double threshold);

}  // namespace biped9::ragdoll
