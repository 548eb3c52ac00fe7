// What a new weld does in its first Box2D steps. The sequential-impulse solver (Gauss–Seidel
// over the joints, warm started from the last step) cannot stop the chain foot → shank → thigh →
// torso in one step, so the touchdown's impact impulse is spread over a few steps, overshooting
// and settling (docs/box2d.md). Watched over kWeldWindow after the weld is made, cut
// short by the next switch or the end of the run. Normal force f_y only, SI units.
#pragma once

#include <vector>

#include "model/dynamics.hpp"

namespace biped9::ragdoll {

inline constexpr double kWeldWindow = 2e-3;  // s

struct WeldTransient {
  double t;              // the weld was made, s
  int foot;              // 0: foot 1, 1: foot 2
  double first_step_fy;  // the weld's normal force over its first step, N
  // From t to the end of the last step whose normal force differs from the step before by more
  // than 1 % of the weight, s (0: none did).
  double settle_time;
  // Σ_k (f_y,k − f̄(t_k)) h_k over the window, N·s: the impulse beyond the regular force f̄, the
  // straight line fitted to the window's second half.
  double impulse;
  double model_impulse;  // the model's plastic-impact normal impulse Λ_y on that foot, N·s
  int steps;             // Box2D steps watched
};

class WeldWatch {
 public:
  WeldWatch(double t, int foot, double model_impulse, double weight)
      : t_(t), foot_(foot), model_impulse_(model_impulse), band_(0.01 * weight) {}

  // One Box2D step [t0, t0 + h] and the toe wrenches over it.
  void add(double t0, double h, const model::VectorC& F_c);
  bool full(double t) const { return t >= t_ + kWeldWindow; }
  WeldTransient result() const;

 private:
  struct Step {
    double t_mid, h, fy;  // t_mid from t_
  };
  double t_;
  int foot_;
  double model_impulse_, band_;
  std::vector<Step> steps_;
};

}  // namespace biped9::ragdoll
