// One variant of a sweep run: its scenario and robot loaded as files are (a variant the loaders
// or the planner refuse is "refused", with their message), simulated, checked (and with Box2D
// compared), and the margins that tell how close it came. SI units, Σ0.
#pragma once

#include <array>
#include <string>

#include "sweep/outputs.hpp"
#include "sweep/spec.hpp"

namespace biped9::sweep {

enum class Verdict { pass, fail, refused };
const char* verdict_name(Verdict v);

// The margins, in runs.csv's order (NaN: not measured, an empty cell). The contact margins are
// over single support (at a release or a touchdown every force passes through zero):
//   min_normal_force_N    the stance foot's smallest normal force f_y (N);
//   friction_margin_N     min of μ f_y − |f_x| (N; negative: the friction cone was left);
//   cop_margin_m          min distance of the centre of pressure inside the foot, from the toe
//                         or the ankle (m; negative: off the foot);
//   tracking_error_m      the largest Cartesian tracking error (m);
//   toe_drift_m           the largest stance toe drift (m);
//   hip_advance_error_m   |hip advance − planned| over the whole plan (m).
inline constexpr std::size_t kMargins = 6;
inline constexpr const char* kMarginNames[kMargins] = {"min_normal_force_N", "friction_margin_N",
                                                       "cop_margin_m",       "tracking_error_m",
                                                       "toe_drift_m",        "hip_advance_error_m"};
// --box2d: the comparison's metrics (ragdoll::comparison_metrics, in its order).
inline constexpr std::size_t kBox2dMetrics = 5;
inline constexpr const char* kBox2dNames[kBox2dMetrics] = {
    "box2d_com_position_max_m", "box2d_angle_max_rad", "box2d_wrench_force_rms_N",
    "box2d_wrench_moment_rms_Nm", "box2d_joint_drift_max_m"};

struct Outcome {
  Verdict verdict = Verdict::pass;
  std::string cause;  // "" for a pass; "CHECK — measured > threshold (where)"; the refusal
  std::array<double, kMargins> margins{};
  std::array<double, kBox2dMetrics> box2d{};
};

// A refusal names the variant's file (FILES: "variants/12/robot.json").
Outcome run_variant(const Variant& v, bool with_box2d, const VariantFiles& files);

}  // namespace biped9::sweep
