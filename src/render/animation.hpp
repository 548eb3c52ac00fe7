// A trajectory as a numbered sequence of still frames (PNG or lossless WebP) and/or one animated
// WebP, rendered and encoded in a pipeline.
#pragma once

#include <atomic>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "model/ground.hpp"
#include "model/robot.hpp"
#include "render/figure.hpp"
#include "render/image.hpp"
#include "render/renderer.hpp"
#include "render/trajectory.hpp"

namespace biped9::render {

// More frames than the simulator's 1 ms rows would repeat them.
inline constexpr double kMaxFps = 1000;
// Five-digit frame names (frame_99999.png) and about 2 GB of 1280×720 PNGs.
inline constexpr double kMaxFrames = 100000;

struct AnimationOptions {
  int width = 1280, height = 720;  // pixels
  double fps = 30;                 // frames per second of trajectory time
  std::string ghost_label = "ghost";
  model::Ground ground;  // what the robot walks on (the scenario's), drawn in every frame
  const std::atomic<bool>* cancel = nullptr;  // set (by a signal handler, say) to stop early
};

// The still frames' file format: PNG (render/png.hpp) or lossless WebP (render/webp.hpp), the
// same pixels either way.
enum class StillFormat { png, webp };

// Where the frames go: still files in a folder, one animated WebP file, or both (the same
// frames, rendered once).
struct AnimationOutput {
  std::string frames_dir;  // frames_dir/frame_00000.png …, created if needed; "": no stills
  std::string webp;        // an animated lossless WebP, looping (render/webp.hpp); "": none
  StillFormat stills = StillFormat::png;  // the files in frames_dir
};

// Where a run's time went, wall seconds (std::chrono::steady_clock): the rendering thread's
// (from the writer's construction to finish(), less the waits for a free image: setting up the
// renderer, drawing, rendering and reading back) and the encoding thread's (encoding and
// writing the stills, adding the frames to the WebP, assembling and writing it). Waiting for
// each other is in neither; the two threads overlap.
struct AnimationTimes {
  double render_seconds = 0, encode_seconds = 0;
};

// Frames at t_begin + k / fps for k = 0 … n − 1, the last at or before t_end; frames_in is n as
// a double, for a count beyond what can be rendered (inf for a duration beyond doubles).
double frames_in(double duration, double fps);
std::size_t frame_count(double duration, double fps);
// "frame_00000.png" (or .webp), …
std::string frame_name(std::size_t k, StillFormat format = StillFormat::png);

// The writing end of the frame pipeline. The caller (the thread its OpenGL context is bound to)
// renders each frame into an image from acquire() and hands it to submit(); a second thread
// encodes and writes the frame before it meanwhile. Images circulate through a pool of three,
// however many frames, and the WebP encoder keeps only encoded bytes. Every file is written
// under a temporary name (io::part_path) and renamed into place by finish(): a run that fails (an
// error, or the writer destroyed without finish()) leaves none of its files.
class AnimationWriter {
 public:
  // Throws InputError when the folder cannot be created or the WebP file cannot be written.
  AnimationWriter(const AnimationOutput& output, double fps);
  ~AnimationWriter();
  AnimationWriter(const AnimationWriter&) = delete;
  AnimationWriter& operator=(const AnimationWriter&) = delete;

  // A free image to render into; nullptr once the encoder has failed (finish() then throws).
  Image* acquire();
  // Queues `image` (from acquire()) as the next frame.
  void submit(Image* image);
  // Waits for the last frame, writes the WebP and renames every file into place; returns the
  // number of frames. Rethrows the encoder's error (InputError when a file cannot be written).
  std::size_t finish();
  // Where the time went; call after finish().
  AnimationTimes times() const;

 private:
  struct Pipeline;
  std::unique_ptr<Pipeline> pipeline_;
};

// Renders `main` (and `ghost` over it when not null, at the same times) into `output` and
// returns the number of frames, its times added to `times` when not null. Throws InputError when
// an output cannot be created or written, and Cancelled once options.cancel is set (checked
// before each frame and before the files are renamed into place); either way no file is left.
std::size_t render_animation(const model::Robot& robot, const Trajectory& main,
                             const Trajectory* ghost, const AnimationOptions& options,
                             const AnimationOutput& output, AnimationTimes* times = nullptr);
// The frame of `main` (and `ghost`) at time T (s) into IMAGE, as render_animation draws it on
// `renderer` (options.width × options.height, require_frame_size), PRINTS being
// footprints(robot, main).
void render_frame(Renderer& renderer, const model::Robot& robot, const Trajectory& main,
                  const Trajectory* ghost, const std::vector<Footprint>& prints,
                  const AnimationOptions& options, double t, Image& image);
// The same on `renderer`, which must be options.width × options.height (else
// std::invalid_argument, require_frame_size), so that a caller drawing several animations makes
// one renderer.
void require_frame_size(const Renderer& renderer, const AnimationOptions& options);
std::size_t render_animation(Renderer& renderer, const model::Robot& robot, const Trajectory& main,
                             const Trajectory* ghost, const AnimationOptions& options,
                             const AnimationOutput& output, AnimationTimes* times = nullptr);

}  // namespace biped9::render
