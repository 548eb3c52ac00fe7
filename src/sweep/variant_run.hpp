// One variant of a sweep run: its scenario and robot loaded as files are (a variant the loaders
// or the planner refuse is "refused", with their message), simulated, checked (and with Box2D
// compared), and the margins that tell how close it came, read from the checks that decide
// its verdict (never computed again). SI units, Σ0.
#pragma once

#include <array>
#include <string>

#include "sweep/outputs.hpp"
#include "sweep/spec.hpp"

namespace biped9::sweep {

enum class Verdict { pass, fail, refused };
const char* verdict_name(Verdict v);

// The margins, in runs.csv's order: each the margin of a physics check (sim::check_margin of
// the check of that id: threshold − value, in the check's unit), so that a margin is negative
// exactly when its check failed; NaN (an empty cell) when the check does not apply or has no
// measure. The checks are the contact wrench's, over every held foot in the frame of the ground
// segment under its toe, the drift's, the tracking's and the hip's advance.
inline constexpr std::size_t kMargins = 6;
struct MarginColumn {
  const char* name;      // runs.csv's column
  const char* check_id;  // sim::Check::id
};
inline constexpr MarginColumn kMarginColumns[kMargins] = {
    {"normal_force_margin_N", "normal_force"}, {"friction_margin_N", "friction_cone"},
    {"cop_margin_Nm", "centre_of_pressure"},   {"toe_drift_margin_m", "toe_drift"},
    {"tracking_margin_m", "tracking"},         {"hip_advance_margin_m", "hip_advance"}};
// --box2d: the comparison's metrics (ragdoll::comparison_metrics, in its order).
inline constexpr std::size_t kBox2dMetrics = 5;
inline constexpr const char* kBox2dNames[kBox2dMetrics] = {
    "box2d_com_position_max_m", "box2d_angle_max_rad", "box2d_wrench_force_rms_N",
    "box2d_wrench_moment_rms_Nm", "box2d_joint_drift_max_m"};

struct Outcome {
  Verdict verdict = Verdict::pass;
  std::string check;  // the first failed check's id ("" for a pass, "refused")
  std::string cause;  // "" for a pass; "CHECK — measured > threshold (where)"; the refusal
  std::array<double, kMargins> margins{};
  std::array<double, kBox2dMetrics> box2d{};
};

// A refusal names the variant's file (FILES: "variants/12/robot.json").
Outcome run_variant(const Variant& v, bool with_box2d, const VariantFiles& files);

}  // namespace biped9::sweep
