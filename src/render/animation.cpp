// The frame pipeline: the calling thread renders (OpenGL is bound to it) and a second thread
// encodes and writes. Images circulate through a fixed pool of three buffers: the renderer
// takes a free one (waiting while all are in use), fills it and queues it; the encoder takes
// queued images in order, writes each as a PNG and/or adds it to the WebP, and returns them to
// the pool. An error on either side stops both; the files written so far, under their temporary
// names, are then removed.
#include "render/animation.hpp"

#include <array>
#include <cerrno>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>
#include <utility>

#include "render/figure.hpp"
#include "render/png.hpp"
#include "render/renderer.hpp"
#include "render/webp.hpp"
#include "sim/input_error.hpp"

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
      if (fs::is_directory(output.webp))
        throw InputError("cannot write " + output.webp + ": it is a directory");
      std::FILE* file = std::fopen(part_path(output.webp).c_str(), "wb");
      if (!file) throw InputError("cannot write " + output.webp + ": " + std::strerror(errno));
      std::fclose(file);
      webp_started_ = true;
    }
  }
  ~OutputFiles() {
    if (committed_) return;
    std::error_code ignored;  // best effort: nothing more can be done about a failure here
    for (std::size_t k = 0; k < written_; ++k)
      if (fs::is_regular_file(png_part(k), ignored)) fs::remove(png_part(k), ignored);
    if (webp_started_) fs::remove(part_path(output_.webp), ignored);
    if (created_) fs::remove(output_.frames_dir, ignored);
  }

  bool png() const { return !output_.frames_dir.empty(); }
  bool webp() const { return !output_.webp.empty(); }
  std::string png_part(std::size_t k) const { return part_path(png_path(k)); }
  std::string webp_part() const { return part_path(output_.webp); }
  void count(std::size_t frames) { written_ = frames; }
  void commit() {
    if (webp()) commit_file(output_.webp);
    try {
      if (png())
        for (std::size_t k = 0; k < written_; ++k) commit_file(png_path(k));
    } catch (...) {
      if (webp()) fs::remove(output_.webp);
      throw;
    }
    committed_ = true;
  }

 private:
  std::string png_path(std::size_t k) const {
    return (fs::path(output_.frames_dir) / frame_name(k)).string();
  }

  AnimationOutput output_;
  bool created_ = false, webp_started_ = false, committed_ = false;
  std::size_t written_ = 0;  // frames that may have a temporary PNG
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

  void encode(const Image& image, std::size_t k, std::vector<std::uint8_t>& png) {
    if (files.png()) {
      encode_png(image, png);
      write_file(files.png_part(k), png);
    }
    if (files.webp()) {
      if (!webp) webp.emplace(image.width, image.height, fps);
      webp->add(image);
    }
  }

  void encode_loop() {
    std::vector<std::uint8_t> png;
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
        encode(*job.first, job.second, png);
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

  OutputFiles files;  // first: removes the files once the thread has stopped
  double fps;
  std::optional<WebpAnimation> webp;  // created with the first frame, on the encoder's thread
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
  std::unique_lock lock(p.mutex);
  p.changed.wait(lock, [&p] { return !p.idle.empty() || p.error; });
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
  p.stop();
  if (p.error) std::rethrow_exception(std::exchange(p.error, nullptr));
  if (p.files.webp()) {
    if (!p.webp) throw std::runtime_error("an animation needs a frame");
    write_file(p.files.webp_part(), p.webp->finish());
  }
  p.files.commit();
  return p.submitted;
}

std::size_t frame_count(double duration, double fps) {
  return static_cast<std::size_t>(std::floor(duration * fps + 1e-9)) + 1;
}

std::string frame_name(std::size_t k) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05zu.png", k);
  return name;
}

std::size_t render_animation(const model::Robot& robot, const Trajectory& main,
                             const Trajectory* ghost, const AnimationOptions& options,
                             const AnimationOutput& output) {
  AnimationWriter writer(output, options.fps);
  Renderer renderer(options.width, options.height);
  const std::vector<Footprint> prints = footprints(robot, main);
  const std::size_t n = frame_count(main.t_end() - main.t_begin(), options.fps);
  for (std::size_t k = 0; k < n; ++k) {
    Image* image = writer.acquire();
    if (!image) break;
    FrameInput input{&robot,
                     main.at(main.t_begin() + static_cast<double>(k) / options.fps),
                     &prints,
                     std::nullopt,
                     options.ghost_label,
                     &options.ground};
    if (ghost) input.ghost = ghost->at(input.sample.t);
    draw_frame(renderer.painter(), options.width, options.height, input);
    renderer.render(kFrameBackground, *image);
    writer.submit(image);
  }
  return writer.finish();
}

}  // namespace biped9::render
