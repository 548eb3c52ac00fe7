// Frames of a torso scenario (Sec. IV-A): the free torso by Kirchhoff, drawn solid, and by
// Lagrange, drawn as a translucent ghost over it, in a camera that follows the Kirchhoff CoM,
// with the path flown so far and, in a corner, the whole parabola with the current position;
// the camera and the colours are the gait frames' (render/figure.hpp).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "model/robot.hpp"
#include "render/animation.hpp"
#include "sim/torso_sim.hpp"

namespace biped9::render {

// Frames at t_0 + k / fps (frame_count of them) into `output` through the frame pipeline
// (AnimationWriter); returns their number. `torso` gives the drawing's
// length and r_c/v. The pipeline's times are added to `times`. `renderer` must be
// options.width × options.height (require_frame_size).
std::size_t render_torso_frames(Renderer& renderer, const model::Torso& torso,
                                const std::vector<sim::TorsoSample>& samples,
                                const AnimationOptions& options, const AnimationOutput& output,
                                AnimationTimes& times);

}  // namespace biped9::render
