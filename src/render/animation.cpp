// The frame pipeline: the calling thread renders (OpenGL is bound to it) and a second thread
// encodes and writes. Images circulate through a fixed pool of three buffers: the renderer
// takes a free one (waiting while all are in use), fills it and queues it; the encoder takes
// queued images in order, writes them and returns them to the pool. An error on either side
// stops both; the frames written so far, under their temporary names, are then removed.
#include "render/animation.hpp"

#include <array>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>
#include <utility>

#include "render/figure.hpp"
#include "render/png.hpp"
#include "render/renderer.hpp"
#include "sim/input_error.hpp"

namespace biped9::render {
namespace {

// Creates `dir` if needed; on failure removes what this run wrote (and `dir`, if it made it).
class OutputDirectory {
 public:
  explicit OutputDirectory(const std::filesystem::path& dir) : dir_(dir) {
    std::error_code error;
    created_ = std::filesystem::create_directories(dir, error);
    if (error || !std::filesystem::is_directory(dir))
      throw InputError(dir.string() + ": cannot create the directory" +
                       (error ? ": " + error.message() : ""));
  }
  ~OutputDirectory() {
    if (committed_) return;
    std::error_code ignored;  // best effort: nothing more can be done about a failure here
    for (std::size_t k = 0; k < written_; ++k)
      if (std::filesystem::is_regular_file(part(k), ignored))
        std::filesystem::remove(part(k), ignored);
    if (created_) std::filesystem::remove(dir_, ignored);
  }

  std::string part(std::size_t k) const { return part_path((dir_ / frame_name(k)).string()); }
  void count(std::size_t frames) { written_ = frames; }
  void commit() {
    for (std::size_t k = 0; k < written_; ++k) commit_file((dir_ / frame_name(k)).string());
    committed_ = true;
  }

 private:
  std::filesystem::path dir_;
  bool created_ = false, committed_ = false;
  std::size_t written_ = 0;  // frames that may have a temporary file
};

class FrameWriter {
 public:
  explicit FrameWriter(const OutputDirectory& output)
      : output_(output), thread_([this] { encode_loop(); }) {}
  ~FrameWriter() { stop(); }

  // A free image to render into; nullptr once the encoder has failed.
  Image* acquire() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return !free_.empty() || error_; });
    if (error_) return nullptr;
    Image* image = free_.front();
    free_.pop_front();
    return image;
  }
  // Queues `image` as frame k.
  void submit(Image* image, std::size_t k) {
    {
      std::lock_guard lock(mutex_);
      queued_.push_back({image, k});
    }
    changed_.notify_all();
  }
  // Waits for the queue to drain; rethrows the encoder's error.
  void finish() {
    stop();
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  }

 private:
  void stop() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
    }
    changed_.notify_all();
    if (thread_.joinable()) thread_.join();
  }

  void encode_loop() {
    std::vector<std::uint8_t> png;
    for (;;) {
      std::pair<Image*, std::size_t> job;
      {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [this] { return !queued_.empty() || done_; });
        if (queued_.empty()) return;
        job = queued_.front();
        queued_.pop_front();
      }
      try {
        encode_png(*job.first, png);
        write_file(output_.part(job.second), png);
      } catch (...) {
        std::lock_guard lock(mutex_);
        error_ = std::current_exception();
        queued_.clear();
      }
      {
        std::lock_guard lock(mutex_);
        free_.push_back(job.first);
      }
      changed_.notify_all();
      if (error_) return;
    }
  }

  const OutputDirectory& output_;
  std::array<Image, 3> pool_;  // one rendering, one queued, one encoding
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Image*> free_ = {&pool_[0], &pool_[1], &pool_[2]};
  std::deque<std::pair<Image*, std::size_t>> queued_;
  bool done_ = false;
  std::exception_ptr error_;
  std::thread thread_;  // last: starts once the members it uses exist
};

}  // namespace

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
                             const std::string& out_dir) {
  OutputDirectory output(out_dir);
  Renderer renderer(options.width, options.height);
  const std::vector<Footprint> prints = footprints(robot, main);
  const std::size_t n = frame_count(main.t_end() - main.t_begin(), options.fps);

  FrameWriter writer(output);
  for (std::size_t k = 0; k < n; ++k) {
    Image* image = writer.acquire();
    if (!image) break;
    output.count(k + 1);
    FrameInput input{&robot, main.at(main.t_begin() + static_cast<double>(k) / options.fps),
                     &prints, std::nullopt, options.ghost_label};
    if (ghost) input.ghost = ghost->at(input.sample.t);
    draw_frame(renderer.painter(), options.width, options.height, input);
    renderer.render(kFrameBackground, *image);
    writer.submit(image, k);
  }
  writer.finish();
  output.commit();
  return n;
}

}  // namespace biped9::render
