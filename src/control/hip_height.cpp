// The chosen hip height (hip_height.hpp): the reachable heights are scanned down from 1.5 ℓ in
// steps of 0.05 ℓ for a first reachable one, then the edge above it bisected to
// kHipHeightResolution ℓ; the chosen height lies kKneeBendMargin ℓ below the edge. When none
// reaches, the lowest height's reason is the refusal's (a foothold under the ground: at every).
#include "control/hip_height.hpp"

#include <algorithm>

#include "control/gait.hpp"
#include "control/gait_build.hpp"

namespace biped9::control {

double leg_reach(const model::Robot& robot) {
  double reach = 0.0;
  for (int j = 0; j < model::kNlegs; ++j) {
    const double leg = robot.legs[j][0].length + robot.legs[j][1].length;
    reach = j == 0 ? leg : std::min(reach, leg);
  }
  return reach;
}

double reach_edge(const model::Robot& robot, const std::function<GaitSpec(double)>& spec_at,
                  const model::Ground& ground, const std::string& where) {
  const double leg = leg_reach(robot);
  UnreachablePlan last("");
  const auto reachable = [&](double h) {
    try {
      compile_gait(robot, spec_at(h), ground, where);
      return true;
    } catch (const UnreachablePlan& e) {
      last = e;
      return false;
    }
  };
  double hi = 1.5 * leg, lo = hi;
  while (!reachable(lo)) {
    hi = lo;
    lo -= 0.05 * leg;
    if (lo < 0.05 * leg - 1e-12) throw last;  // at the lowest height tried: what no height fixes
  }
  while (hi - lo > kHipHeightResolution * leg) {
    const double mid = 0.5 * (lo + hi);
    (reachable(mid) ? lo : hi) = mid;
  }
  return lo;
}

double choose_hip_height(const model::Robot& robot, const std::function<GaitSpec(double)>& spec_at,
                         const model::Ground& ground, const std::string& where) {
  return reach_edge(robot, spec_at, ground, where) - kKneeBendMargin * leg_reach(robot);
}

}  // namespace biped9::control
