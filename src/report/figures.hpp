// The plots of a report, as render::PlotSpec: per scenario the paper's figures where they apply
// (Fig. 3–5 for a torso, Fig. 6–8 for a gait) with energy, momenta and the quantities the checks
// measure, and the Box2D comparison's differences. SI units; angles in rad.
#pragma once

#include <string>
#include <vector>

#include "model/robot.hpp"
#include "ragdoll/compare.hpp"
#include "render/plot.hpp"
#include "sim/run.hpp"

namespace biped9::report {

struct FigureSpec {
  std::string slug;     // file name part: plots/<scenario>_<slug>.png
  std::string caption;  // one sentence under the image
  render::PlotSpec plot;
};

// torso: Fig. 3 (Kirchhoff x_v, y_v), Fig. 4 (Lagrange), ψ_v by both, Fig. 5 (e_p and both
// against the closed form, log scale). flight: the torso's pose, joints, energy, momenta and the
// drift of the conserved quantities (log). gaits: Fig. 6 (hip and ankle paths, x–y), Fig. 7
// (joints), Fig. 8 (toe forces with the weight, toe moments), torques, energy, momenta,
// tracking error and toe drift (log). A plot with nothing to draw is left out.
std::vector<FigureSpec> scenario_figures(const sim::ScenarioRun& run, const model::Robot& robot);

// The model against the ragdoll: CoM and angle differences (log) and, with contacts, the normal
// forces of both.
std::vector<FigureSpec> box2d_figures(const ragdoll::Comparison& c);

}  // namespace biped9::report
