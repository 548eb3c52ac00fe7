// What the pushes a scenario states (sim::Push) add to the laws its checks compare a flight
// with. Their force f(t) = Σ_p f_p [t_p ≤ t < t_p + d_p] on the torso's CoM p_v is piecewise
// constant, so over [t0, t1] exactly
//   J = ∫ f dt                          Δ(M ċ) = M g⃗ Δt + J
//   D = ∫ (t1 − τ) f(τ) dτ              c(t1) = c0 + ċ0 Δt + g⃗ Δt²/2 + D / M
// and, p_v and the CoM c known at the samples only, on each stretch of constant force f_k
//   A = Σ_k ∫ (p_v − c) × f_k dt        ΔL (about the CoM) = A
//   W = Σ_k f_k · Δp_v                  ΔE = W
// with p_v − c and p_v between samples the cubic through the four samples of the flight
// nearest the stretch (error O(h⁴), h the output step), ∫ by 2-point Gauss–Legendre on it
// (exact for a cubic). Without a push every load is exactly zero: the unforced laws.
#pragma once

#include <vector>

#include "model/robot.hpp"
#include "sim/simulator.hpp"

namespace biped9::sim {

// The pushes' share of a flight's change from its first sample, per unit of what it changes.
struct PushLoads {
  model::Vector2 com_velocity = model::Vector2::Zero();  // J / M, m/s
  model::Vector2 com_position = model::Vector2::Zero();  // D / M, m
  double angular_momentum = 0.0;                         // A, about the CoM, kg m²/s
  double energy = 0.0;                                   // W, J
};

// J = ∫ f dt over [t0, t1], N s.
model::Vector2 push_impulse(const std::vector<Push>& pushes, double t0, double t1);
// D = ∫ (t1 − τ) f(τ) dτ over [t0, t1], N s².
model::Vector2 push_moment_of_impulse(const std::vector<Push>& pushes, double t0, double t1);

// The loads of PUSHES from FLIGHT's first sample to each of its samples (FLIGHT: the samples of
// one flight, in order, no impact among them); the torso's CoM from each sample's q by ROBOT's
// r_c/v, p_v = (x, y) + R(ψ_v) r_c/v.
std::vector<PushLoads> push_loads(const std::vector<Push>& pushes, const model::Robot& robot,
                                  const Sample* flight, std::size_t count);

}  // namespace biped9::sim
