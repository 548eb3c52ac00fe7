// The frame pipeline: the calling thread renders (OpenGL is bound to it) and a second thread
// encodes and writes. Images circulate through a fixed pool of three buffers: the renderer
// takes a free one (waiting while all are in use), fills it and queues it; the encoder takes
// queued images in order, writes each as a still (PNG or WebP) and/or adds it to the animated
// WebP (through WebPAnimEncoder), and returns them to the pool. An error on either side stops both;
// the files written so far, under their temporary names, are then removed.
#include "render/animation.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

#include "io/cancelled.hpp"
#include "io/input_error.hpp"
#include "io/part_file.hpp"
#include "render/figure.hpp"
#include "render/png.hpp"
#include "render/renderer.hpp"
#include "render/webp.hpp"

namespace biped9::render {
namespace {

namespace fs = std::filesystem;

// The files of one run: creates the folder if needed and checks that the WebP can be written;
// unless committed, removes what the run wrote (and the folder, if it made it).
class OutputFiles {
 public:
  explicit OutputFiles(const AnimationOutput& output) : output_(output) {
    if (!output.frames_dir.empty()) {
      std::error_code error;
      created_ = fs::create_directories(output.frames_dir, error);
      if (error || !fs::is_directory(output.frames_dir))
        throw InputError(output.frames_dir + ": cannot create the directory" +
                         (error ? ": " + error.message() : ""));
    }
    if (!output.webp.empty()) {
      if (fs::is_directory(output.webp)) io::fail_write(output.webp, "a folder is there");
      io::write_part(output.webp, "");
      webp_started_ = true;
    }
  }
  ~OutputFiles() {
    if (committed_) return;
    for (std::size_t k = 0; k < written_; ++k) io::discard_part(still_path(k));
    if (webp_started_) io::discard_part(output_.webp);
    std::error_code ignored;  // best effort: nothing more can be done about a failure here
    if (created_) fs::remove(output_.frames_dir, ignored);
  }

  bool stills() const { return !output_.frames_dir.empty(); }
  StillFormat still_format() const { return output_.stills; }
  bool webp() const { return !output_.webp.empty(); }
  std::string still_path(std::size_t k) const {
    return (fs::path(output_.frames_dir) / frame_name(k, output_.stills)).string();
  }
  const std::string& webp_path() const { return output_.webp; }
  void count(std::size_t frames) { written_ = frames; }
  void commit() {
    if (webp()) io::commit_part(output_.webp);
    try {
      if (stills())
        for (std::size_t k = 0; k < written_; ++k) io::commit_part(still_path(k));
    } catch (...) {
      if (webp()) fs::remove(output_.webp);
      throw;
    }
    committed_ = true;
  }

 private:
  AnimationOutput output_;
  bool created_ = false, webp_started_ = false, committed_ = false;
  std::size_t written_ = 0;  // frames that may have a temporary still
};

}  // namespace

struct AnimationWriter::Pipeline {
  Pipeline(const AnimationOutput& output, double fps)
      : files(output), fps(fps), thread([this] { encode_loop(); }) {}
  ~Pipeline() { stop(); }

  void stop() {
    {
      std::lock_guard lock(mutex);
      done = true;
    }
    changed.notify_all();
    if (thread.joinable()) thread.join();
  }

  void encode(const Image& image, std::size_t k, std::vector<std::uint8_t>& still) {
    const auto start = std::chrono::steady_clock::now();
    if (files.stills()) {
      if (files.still_format() == StillFormat::webp)
        encode_webp(image, still);
      else
        encode_png(image, still);
      io::write_part(files.still_path(k), still);
    }
    if (files.webp()) {
      if (!webp) webp.emplace(image.width, image.height, fps);
      webp->add(image);
    }
    times.encode_seconds += seconds_since(start);
  }

  void encode_loop() {
    std::vector<std::uint8_t> still;
    for (;;) {
      std::pair<Image*, std::size_t> job;
      {
        std::unique_lock lock(mutex);
        changed.wait(lock, [this] { return !queued.empty() || done; });
        if (queued.empty()) return;
        job = queued.front();
        queued.pop_front();
      }
      try {
        encode(*job.first, job.second, still);
      } catch (...) {
        std::lock_guard lock(mutex);
        error = std::current_exception();
        queued.clear();
      }
      {
        std::lock_guard lock(mutex);
        idle.push_back(job.first);
      }
      changed.notify_all();
      if (error) return;
    }
  }

  static double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  OutputFiles files;  // first: removes the files once the thread has stopped
  double fps;
  AnimationTimes times;  // render_seconds on the caller's thread, encode_seconds on the encoder's
  std::chrono::steady_clock::time_point created = std::chrono::steady_clock::now();
  double waited_seconds = 0;  // the caller's, in acquire() for a free image
  // The animation, created with the first frame on the encoder's thread.
  std::optional<WebpAnimation> webp;
  std::size_t submitted = 0;
  std::array<Image, 3> pool;  // one rendering, one queued, one encoding
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<Image*> idle = {&pool[0], &pool[1], &pool[2]};
  std::deque<std::pair<Image*, std::size_t>> queued;
  bool done = false;
  std::exception_ptr error;
  std::thread thread;  // last: starts once the members it uses exist
};

AnimationWriter::AnimationWriter(const AnimationOutput& output, double fps)
    : pipeline_(std::make_unique<Pipeline>(output, fps)) {}

AnimationWriter::~AnimationWriter() = default;

Image* AnimationWriter::acquire() {
  Pipeline& p = *pipeline_;
  const auto start = std::chrono::steady_clock::now();
  std::unique_lock lock(p.mutex);
  p.changed.wait(lock, [&p] { return !p.idle.empty() || p.error; });
  p.waited_seconds += Pipeline::seconds_since(start);
  if (p.error) return nullptr;
  Image* image = p.idle.front();
  p.idle.pop_front();
  return image;
}

void AnimationWriter::submit(Image* image) {
  Pipeline& p = *pipeline_;
  p.files.count(++p.submitted);
  {
    std::lock_guard lock(p.mutex);
    p.queued.push_back({image, p.submitted - 1});
  }
  p.changed.notify_all();
}

std::size_t AnimationWriter::finish() {
  Pipeline& p = *pipeline_;
  p.times.render_seconds = Pipeline::seconds_since(p.created) - p.waited_seconds;
  p.stop();
  if (p.error) std::rethrow_exception(std::exchange(p.error, nullptr));
  if (p.files.webp()) {
    if (!p.webp) throw std::runtime_error("an animation needs a frame");
    const auto start = std::chrono::steady_clock::now();
    io::write_part(p.files.webp_path(), p.webp->finish());
    p.times.encode_seconds += Pipeline::seconds_since(start);
  }
  p.files.commit();
  return p.submitted;
}

AnimationTimes AnimationWriter::times() const {
  return pipeline_->times;
}

double frames_in(double duration, double fps) {
  return std::floor(duration * fps + 1e-9) + 1;
}

std::size_t frame_count(double duration, double fps) {
  return static_cast<std::size_t>(frames_in(duration, fps));
}

std::string frame_name(std::size_t k, StillFormat format) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05zu.%s", k,
                format == StillFormat::webp ? "webp" : "png");
  return name;
}

void require_frame_size(const Renderer& renderer, const AnimationOptions& options) {
  if (renderer.width() != options.width || renderer.height() != options.height)
    throw std::invalid_argument("the renderer is " + std::to_string(renderer.width()) + "×" +
                                std::to_string(renderer.height()) + ", the frames " +
                                std::to_string(options.width) + "×" +
                                std::to_string(options.height));
}

void render_frame(Renderer& renderer, const model::Robot& robot, const Trajectory& main,
                  const Trajectory* ghost, const std::vector<Footprint>& prints,
                  const AnimationOptions& options, double t, Image& image) {
  require_frame_size(renderer, options);
  FrameInput input{&robot, main.at(t), &prints, std::nullopt, options.ghost_label, &options.ground};
  input.legend_push = main.has_push();
  if (ghost) input.ghost = ghost->at(input.point.t);
  draw_frame(renderer.painter(), options.width, options.height, input);
  renderer.render(kFrameBackground, image);
}

std::size_t render_animation(const model::Robot& robot, const Trajectory& main,
                             const Trajectory* ghost, const AnimationOptions& options,
                             const AnimationOutput& output, AnimationTimes* times) {
  Renderer renderer(options.width, options.height);
  return render_animation(renderer, robot, main, ghost, options, output, times);
}

std::size_t render_animation(Renderer& renderer, const model::Robot& robot, const Trajectory& main,
                             const Trajectory* ghost, const AnimationOptions& options,
                             const AnimationOutput& output, AnimationTimes* times) {
  require_frame_size(renderer, options);
  AnimationWriter writer(output, options.fps);
  const std::vector<Footprint> prints = footprints(robot, main);
  const std::size_t n = frame_count(main.t_end() - main.t_begin(), options.fps);
  for (std::size_t k = 0; k < n; ++k) {
    stop_if_cancelled(options.cancel);
    Image* image = writer.acquire();
    if (!image) break;
    render_frame(renderer, robot, main, ghost, prints, options,
                 main.t_begin() + static_cast<double>(k) / options.fps, *image);
    writer.submit(image);
  }
  stop_if_cancelled(options.cancel);
  const std::size_t frames = writer.finish();
  if (times) {
    times->render_seconds += writer.times().render_seconds;
    times->encode_seconds += writer.times().encode_seconds;
  }
  return frames;
}

}  // namespace biped9::render
