// biped9 render: a trajectory CSV as PNG frames DIR/frame_00000.png, … (--format png) or one
// animated WebP (--format webp; the default for an --out ending in .webp) at a fixed frame rate,
// optionally with a second trajectory (the Box2D ragdoll's, say) drawn behind it. The frames'
// folder is replaced whole (io::OutputFolder: only an empty folder or render's own). Ctrl-C and
// SIGTERM stop it, nothing written.
#include <charconv>
#include <filesystem>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/image_options.hpp"
#include "cli/interrupt.hpp"
#include "cli/output_paths.hpp"
#include "cli/robot_option.hpp"
#include "io/output_folder.hpp"
#include "render/animation.hpp"
#include "sim/run_options.hpp"

namespace biped9::cli {
namespace {

using render::kMaxFps;
using render::kMaxFrames;

po::options_description render_options() {
  po::options_description options("options");
  options.add_options()("csv", path_value()->required()->value_name("FILE"),
                        "trajectory (the simulator's CSV)")(
      "out", path_value()->required()->value_name("DIR|FILE.webp"),
      "png: the frames' folder (created if needed; replaced whole where it is empty or render's "
      "own); webp: the animation, a file ending in .webp")(
      "format", po::value<std::string>()->value_name("png|webp"),
      "png: one PNG per frame; webp: one animated lossless WebP, looping, each frame shown 1000/F "
      "ms (the frames' start times rounded to whole ms); default: webp for an --out ending in "
      ".webp, else png")(
      "fps", po::value<std::string>()->default_value("30")->value_name("F"),
      ("frames per second of trajectory time, above 0, at most " + format_number(kMaxFps) +
       ", and at most " + format_number(kMaxFrames) + " frames in all")
          .c_str())("ghost", path_value()->value_name("CSV"),
                    "second trajectory drawn behind the first, in its own colour")(
      "ghost-suffix", po::value<std::string>()->default_value("")->value_name("S"),
      "the ghost's q columns are x<S>, y<S>, …, q6<S> (_b2d: the ragdoll of biped9 compare)")(
      "scenario", po::value<std::string>()->value_name("NAME|FILE"),
      "the scenario whose ground profile the frames draw (default: the flat floor y = 0)");
  add_image_size_options(options);
  add_robot_option(options);
  return options;
}

// The frames' size and rate, and where they go: a folder of PNGs or one WebP file.
struct RenderTarget {
  render::AnimationOptions animation;
  render::AnimationOutput output;
  std::string out;
};

RenderTarget render_target(const po::variables_map& vm) {
  RenderTarget t;
  const ImageSize size = image_size_from(vm);
  t.animation.width = size.width;
  t.animation.height = size.height;
  t.animation.fps = parse_number("fps", vm["fps"].as<std::string>());
  if (!(t.animation.fps > 0 && t.animation.fps <= kMaxFps))
    throw InputError("--fps: must be above 0 and at most " + format_number(kMaxFps) + ", got " +
                     format_number(t.animation.fps));
  t.out = vm["out"].as<std::string>();
  const bool webp_name = std::filesystem::path(t.out).extension() == ".webp";
  const std::string format =
      vm.count("format") ? vm["format"].as<std::string>() : (webp_name ? "webp" : "png");
  if (format != "png" && format != "webp")
    throw InputError("--format: '" + format + "' is neither png nor webp");
  if (format == "webp") require_extension("out", t.out, ".webp", "--format webp writes one file");
  if (format == "png" && webp_name)
    throw InputError("--out: " + t.out +
                     " ends in .webp, but --format png writes a folder of PNGs: drop --format "
                     "or name a folder");
  if (!vm["ghost-suffix"].defaulted() && !vm.count("ghost"))
    throw InputError("--ghost-suffix: applies only with --ghost");
  t.output =
      format == "webp" ? render::AnimationOutput{"", t.out} : render::AnimationOutput{t.out, ""};
  return t;
}

// --ghost with its suffix, named in the legend by its file's stem and the suffix.
// Its rows around the main trajectory's frame times only (from `t_origin`).
std::optional<render::Trajectory> ghost_from(const po::variables_map& vm,
                                             render::AnimationOptions& animation, double t_origin) {
  if (!vm.count("ghost")) return std::nullopt;
  const std::string file = vm["ghost"].as<std::string>();
  const std::string suffix = vm["ghost-suffix"].as<std::string>();
  animation.ghost_label = std::filesystem::path(file).stem().string() + suffix;
  return render::Trajectory::read(file, suffix, render::FrameTimes{animation.fps, t_origin});
}

// The files render reads: --csv, --ghost, --robot and a --scenario file.
std::vector<PathOption> render_inputs(const po::variables_map& vm) {
  std::vector<PathOption> inputs = {{"--csv", vm["csv"].as<std::string>()}};
  if (vm.count("scenario")) add_scenario_input(inputs, vm["scenario"].as<std::string>());
  for (const char* option : {"ghost", "robot"})
    if (vm.count(option))
      inputs.push_back({std::string("--") + option, vm[option].as<std::string>()});
  return inputs;
}

std::vector<std::filesystem::path> input_files(const po::variables_map& vm) {
  std::vector<std::filesystem::path> files;
  for (const PathOption& in : render_inputs(vm)) files.push_back(in.path);
  return files;
}

// Refuses a frame rate that gives the CSV's time span more than kMaxFrames frames, before any
// is rendered: render::frames_in (inf for a span beyond doubles), in shortest digits.
void check_frame_count(const std::string& file, const render::Trajectory& main, double fps) {
  const double span = main.t_end() - main.t_begin();
  const double frames = render::frames_in(span, fps);
  if (frames <= kMaxFrames) return;
  char count[32];
  const std::string digits(count, std::to_chars(count, count + sizeof count, frames).ptr);
  throw InputError("--fps: " + format_number(fps) + " fps over the " + format_number(span) +
                   " s of t in " + file + " (" + format_number(main.t_begin()) + " to " +
                   format_number(main.t_end()) + " s) is " + digits + " frames, more than the " +
                   format_number(kMaxFrames) + " render writes");
}

// --out against the files render reads.
void check_outputs(const po::variables_map& vm) {
  check_output_paths({{"--out", vm["out"].as<std::string>()}}, render_inputs(vm));
}

}  // namespace

int run_render(const std::vector<std::string>& args) {
  po::variables_map vm;
  if (!parse_options("render", "--csv FILE --out DIR|FILE.webp [options]", render_options(), args,
                     vm))
    return 0;
  RenderTarget target = render_target(vm);
  check_outputs(vm);
  const model::Robot robot = robot_from(vm);
  if (vm.count("scenario")) {
    const std::string scenario = vm["scenario"].as<std::string>();
    sim::check_scenario_option(scenario);
    target.animation.ground = sim::find_scenario(scenario).ground;
  }
  const std::string file = vm["csv"].as<std::string>();
  // The rows around the frames' times only: memory by the frames, not the file's length.
  const render::Trajectory main =
      render::Trajectory::read(file, "", render::FrameTimes{target.animation.fps, std::nullopt});
  check_frame_count(file, main, target.animation.fps);
  const std::optional<render::Trajectory> ghost = ghost_from(vm, target.animation, main.t_begin());
  std::optional<io::OutputFolder> folder;
  if (!target.output.frames_dir.empty()) {
    folder.emplace(target.out, io::OutputKind::frames, "out", input_files(vm));
    target.output.frames_dir = folder->temp().string();
  }
  const Interrupt interrupt;
  target.animation.cancel = interrupt.flag();
  return guarded("render", [&] {
    const std::size_t frames = render::render_animation(robot, main, ghost ? &*ghost : nullptr,
                                                        target.animation, target.output);
    stop_if_cancelled(target.animation.cancel);
    if (folder) folder->commit();
    std::cout << "wrote " << frames << (frames == 1 ? " frame (" : " frames (")
              << target.animation.width << "x" << target.animation.height << ") to " << target.out
              << "\n";
    return 0;
  });
}

}  // namespace biped9::cli
