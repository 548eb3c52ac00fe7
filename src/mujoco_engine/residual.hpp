// The run's equations of motion in MuJoCo's terms, at one sample of (q, q̇, q̈, τ, F_c, f):
//   r = M(q) q̈ + b(q, q̇) − S τ − J_cᵀ F_c − J_cmᵀ f
// with M q̈ + b from mj_inverse (qfrc_inverse: no passive or constraint forces in this model),
// S τ = (0, 0, 0, τ1..τ6), J_c the toe sites' Jacobians (mj_jacSite: rows x, y of the position
// and z of the rotation, the toe's (f_x, f_y, n)), J_cmᵀ f the push on the torso's CoM
// (mj_applyFT at the torso body's xipos). Rows x, y in N, the others in N·m. Beside it, the
// magnitude the rounding of each row scales with, ‖terms‖_i = Σ_j |M_ij q̈_j| + |b_i| + |S τ|_i +
// Σ_k |J_c,ki F_c,k| + |J_cmᵀ f|_i: a residual near ε ‖terms‖ says the two models agree to
// rounding, one near a term says a force is missing or wrong.
#pragma once

#include <vector>

#include "mujoco_engine/mujoco_robot.hpp"
#include "sim/simulator.hpp"

namespace biped9::mujoco_engine {

struct SampleResidual {
  model::VectorQ r;      // N (x, y), N·m (ψ_v, q1..q6)
  model::VectorQ terms;  // ‖terms‖_i, same units
};
SampleResidual sample_residual(MujocoRobot& robot, const sim::Sample& s);

// The largest |r_i| over the samples, split by unit, and the largest ‖terms‖_i beside them;
// and each sample's r.
struct ResidualSummary {
  std::vector<model::VectorQ> per_sample;
  double force = 0, moment = 0;              // N (rows x, y), N·m (rows ψ_v, q1..q6)
  double force_terms = 0, moment_terms = 0;  // N, N·m
  double force_at = 0, moment_at = 0;        // s, the sample of each largest residual
  long samples = 0;
};
ResidualSummary run_residual(MujocoRobot& robot, const std::vector<sim::Sample>& samples);

}  // namespace biped9::mujoco_engine
