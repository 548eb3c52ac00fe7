// The largest horizontal push a gait recovers from (push_recovery.cpp). A push of force F along
// ±x on the torso's CoM for `duration` from `t` is recovered when the run reaches its plan's end
// with every physics check passing (checks.hpp); the largest recovered F is found by bisection
// on [0, F_max], taking the recovered forces to be those below one threshold. Reported as the
// impulse J = F d (N s), the CoM's change of speed Δv = J / M (m/s), and the shift of the capture
// point Δξ = Δv / ω (ω = √(g / z), z the CoM's height above the ground at the push's start) over
// the foot's length.
#pragma once

#include <string>
#include <vector>

#include "sim/run.hpp"

namespace biped9::sim {

enum class PushDirection { forward, backward };

// When in the cycle a push is tried, and for how long.
struct PushMoment {
  std::string name;  // "single support, start", …
  double t, duration;
};

struct PushRecovery {
  PushMoment moment;
  PushDirection direction;
  double impulse, delta_v, capture_shift_over_foot;  // N s, m/s, 1
  double failed_at;   // the smallest impulse found to fail, N s (infinite: none up to the max)
  std::string limit;  // its first failed check's id (the unpushed run's, if that fails)
};

// The moments of SCENARIO's plan at which pushes of DURATION are tried: the start, middle and
// end of the first single support after the plan's first phase and the start and middle of the
// double support after it (the end: the push's last instant at the phase's end). A plan with no
// single support: the start and middle of each of its first double support and first flight.
std::vector<PushMoment> push_moments(const control::GaitPlan& plan, double duration);

// The largest push of MOMENT in DIRECTION that the scenario of UNPUSHED (its run on ROBOT, shared
// by every moment and direction) recovers from, to RESOLUTION (N s) on [0, impulse_max] N s.
PushRecovery largest_push(const ScenarioRun& unpushed, const model::Robot& robot,
                          const PushMoment& moment, PushDirection direction, double impulse_max,
                          double resolution);

}  // namespace biped9::sim
