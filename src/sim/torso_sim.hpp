// Sec. IV-A: the torso alone as a free body, by Kirchhoff (13)–(14) in (q_t, ν) and by Lagrange
// (16) in (q_t, q̇_t), side by side with the same integrator, and the closed form they must
// both follow: the CoM on a parabola, ψ̇ constant. Σ0, SI units.
#pragma once

#include <string>
#include <vector>

#include "model/torso.hpp"
#include "sim/integrator.hpp"

namespace biped9::sim {

struct TorsoSample {
  double t;
  model::Vector3 q_k, q_l;  // (x_v, y_v, ψ_v) by Kirchhoff and by Lagrange
  double e_p;               // |P_K − P_L|, the norm of the position difference, m
  double e_p_norms;  // |‖P_K‖ − ‖P_L‖|, the paper's e_p (Fig. 5): a difference of norms, m
};

// The samples at the output times, and why the run stopped before its end ("" when it did not:
// an integrator that gave up, Stepper::gave_up).
struct TorsoRun {
  std::vector<TorsoSample> samples;
  std::string failure;
};

// ν0 in Σ_v as the paper gives it; F = 0.
TorsoRun simulate_torso(const model::Torso& torso, double gravity, const model::Vector3& q0,
                        const model::Vector3& nu0, double duration,
                        const IntegratorSettings& integrator, double output_dt);

// The exact (x_v, y_v, ψ_v) at t.
model::Vector3 torso_closed_form(const model::Torso& torso, double gravity,
                                 const model::Vector3& q0, const model::Vector3& nu0, double t);

}  // namespace biped9::sim
