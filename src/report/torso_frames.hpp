// Frames of a torso scenario (Sec. IV-A): the free torso by Kirchhoff, drawn solid, and by
// Lagrange, drawn as a translucent ghost over it, in a camera that follows the Kirchhoff CoM,
// with the path flown so far and, in a corner, the whole parabola with the current position.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "model/robot.hpp"
#include "render/animation.hpp"
#include "sim/torso_sim.hpp"

namespace biped9::report {

// Frames at t_0 + k / fps (render::frame_count of them) into `output` through the render
// layer's pipeline (render::AnimationWriter); returns their number. `torso` gives the drawing's
// length and r_c/v. The pipeline's times are added to `times`.
std::size_t render_torso_frames(const model::Torso& torso,
                                const std::vector<sim::TorsoSample>& samples,
                                const render::AnimationOptions& options,
                                const render::AnimationOutput& output,
                                render::AnimationTimes& times);

}  // namespace biped9::report
