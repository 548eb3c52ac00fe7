// A trajectory as a numbered sequence of PNG frames, rendered and encoded in a pipeline.
#pragma once

#include <cstddef>
#include <string>

#include "model/robot.hpp"
#include "render/trajectory.hpp"

namespace biped9::render {

struct AnimationOptions {
  int width = 1280, height = 720;  // pixels
  double fps = 30;                 // frames per second of trajectory time
  std::string ghost_label = "ghost";
};

// Frames at t_begin + k / fps for k = 0 … n − 1, the last at or before t_end.
std::size_t frame_count(double duration, double fps);
// "frame_00000.png", …
std::string frame_name(std::size_t k);

// Renders `main` (and `ghost` over it when not null, at the same times) into
// out_dir/frame_00000.png … and returns the number of frames. out_dir is created if needed.
// Frames are written under temporary names and renamed into place once all are written, so a
// run that fails leaves none of its frames. Frame k is rendered while frame k − 1 is being
// PNG-encoded on a second thread; at most three images exist at a time, however many frames.
// Throws InputError when out_dir cannot be created or written.
std::size_t render_animation(const model::Robot& robot, const Trajectory& main,
                             const Trajectory* ghost, const AnimationOptions& options,
                             const std::string& out_dir);

}  // namespace biped9::render
