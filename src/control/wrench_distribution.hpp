// Double support as a small QP (wrench_distribution.cpp): the two toe wrenches
// F_c = (f_x1, f_y1, n1, f_x2, f_y2, n2) (Σ0; n_j about toe j, docs/CONVENTIONS.md "Contact")
// closest to a desired resultant about the CoM, within each foot's friction cone, with its normal
// force at least a minimum and its centre of pressure on its supported sole.
#pragma once

#include <array>

#include "control/qp.hpp"
#include "model/data.hpp"
#include "model/zmp.hpp"

namespace biped9::control {

using model::Vector2;

// A foot held flat on a ground segment: its toe, the segment's unit tangent t (pointing +x; the
// normal is ẑ × t, up) and the supported part of its sole, toe + s t for s in [s_lo, s_hi].
struct FootSupport {
  Vector2 toe;
  Vector2 tangent;
  double s_lo, s_hi;  // m, s_lo < s_hi ≤ 0
};

// Foot `leg` of data (forward_kinematics done) flat on the horizontal line through its toe: the
// whole sole, from the ankle (the heel) to the toe.
FootSupport flat_foot(const model::Data& data, int leg);

struct WrenchDistributionSettings {
  double mu;                      // friction coefficient, |f_t| ≤ μ f_n
  double min_normal_force = 0.0;  // N, f_n ≥ this on each foot
  // m: a moment error τ counts as the force error τ / moment_length (a force's error at the
  // height of the CoM above the feet makes about this moment).
  double moment_length = 1.0;
  // ε, dimensionless, of the regularisation (wrench_distribution.cpp).
  double regularization = 1e-6;
};

// ½ |W (A F − w*)|² + ½ ε |S F|² over F_c, with W = diag(1, 1, 1 / moment_length), A F the
// resultant about `desired.point` (the CoM) and w* = (desired.force, desired.moment); the
// inequalities five per foot.
QpProblem wrench_distribution_problem(const std::array<FootSupport, model::kNlegs>& feet,
                                      const model::PlanarWrench& desired,
                                      const WrenchDistributionSettings& settings);

struct WrenchDistribution {
  QpStatus status;
  model::VectorC F_c;  // zero unless status is kOptimal
};

// The desired resultant about the CoM from a desired momentum rate ḣ*: model::ground_reaction
// (gravity compensation is ḣ* = 0).
WrenchDistribution distribute_wrench(const std::array<FootSupport, model::kNlegs>& feet,
                                     const model::PlanarWrench& desired,
                                     const WrenchDistributionSettings& settings);

}  // namespace biped9::control
