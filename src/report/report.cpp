// The report's pipeline. Inputs are validated in full before anything runs (a gait's plan is
// built once to find unreachable references). Scenarios run on two worker threads, costliest
// first (cost ≈ simulated time, times two with a Box2D comparison); each worker owns its
// OpenGL contexts (a renderer for frames and one for plots, kept from scenario to scenario). The
// outputs are then written from one ReportData, so index.html, summary.json, junit.xml and
// summary.md cannot disagree.
#include "report/report.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <optional>
#include <thread>

#include "io/cancelled.hpp"
#include "io/input_error.hpp"
#include "io/json_fields.hpp"
#include "io/output_folder.hpp"
#include "render/animation.hpp"
#include "render/plot.hpp"
#include "render/renderer.hpp"
#include "render/torso_frames.hpp"
#include "render/webp.hpp"
#include "report/baseline.hpp"
#include "report/box2d.hpp"
#include "report/figures.hpp"
#include "report/gzip.hpp"
#include "report/identities.hpp"
#include "report/outputs.hpp"
#include "report/page.hpp"
#include "report/scenario_about.hpp"
#include "report/version.hpp"
#include "report/wall_clock.hpp"
#include "sim/checks.hpp"
#include "sim/robot_file.hpp"

namespace biped9::report {
namespace {

namespace fs = std::filesystem;

constexpr int kWorkers = 2;

struct Job {
  sim::Scenario scenario;
  std::string source;
  double cost;
  nlohmann::json inputs;  // ScenarioReport::inputs
};

// Everything validated, ready to run.
struct Plan {
  model::Robot robot;
  std::string robot_source;
  std::vector<Job> jobs;
  std::optional<Baseline> baseline;
  std::string date;
};

// The files the report reads, which its folder must not hold: the scenario and robot files.
std::vector<fs::path> input_files(const ReportOptions& o) {
  std::vector<fs::path> files(o.scenarios.begin(), o.scenarios.end());
  if (!o.robot.empty()) files.push_back(o.robot);
  return files;
}

// Names become file names (sim::name_problem). A file's `name` field is checked when it is
// loaded; a name taken from the file's stem is checked here.
void check_name(const std::string& source, const std::string& name) {
  if (const std::string why = sim::name_problem(name); !why.empty())
    throw InputError(source + ": the scenario's name '" + name +
                     "' (the file's stem; set the field name) " + why);
}

// Scenario N (a built-in name or a file) with the file's fields as read: a file is read once, so
// that what runs and what the report records as its inputs are the same bytes.
Job job_of(const std::string& n) {
  const auto& builtins = sim::builtin_scenarios();
  if (std::find(builtins.begin(), builtins.end(), n) != builtins.end()) {
    const char* text = sim::builtin_file_text(n);
    return {sim::find_scenario(n), "built-in", 0.0,
            text ? io::JsonFields::parse_text(text, n) : nlohmann::json::object()};
  }
  if (fs::is_directory(n)) throw InputError(n + ": is a folder, not a file");
  std::ifstream in(n, std::ios::binary);
  if (!in) return {sim::find_scenario(n), n, 0.0, {}};  // throws, naming the built-ins
  const std::string text{std::istreambuf_iterator<char>(in), {}};
  return {sim::load_scenario_text(text, n), n, 0.0, io::JsonFields::parse_text(text, n)};
}

Plan validate(const ReportOptions& o) {
  Plan plan;
  const std::string sizes =
      std::to_string(kMinImageSize) + " to " + std::to_string(kMaxImageSize) + " pixels, got ";
  if (o.width < kMinImageSize || o.width > kMaxImageSize)
    throw InputError("frame width: must be from " + sizes + std::to_string(o.width));
  if (o.height < kMinImageSize || o.height > kMaxImageSize)
    throw InputError("frame height: must be from " + sizes + std::to_string(o.height));
  if (!(o.fps > 0 && o.fps <= kMaxFps))
    throw InputError("frame rate: must be above 0 and at most " + format_number(kMaxFps) +
                     " per second, got " + format_number(o.fps));
  plan.robot = o.robot.empty() ? model::Robot::table2() : sim::load_robot(o.robot);
  plan.robot_source = o.robot.empty() ? "Table II (built-in)" : o.robot;

  const std::vector<std::string>& names =
      o.scenarios.empty() ? sim::builtin_scenarios() : o.scenarios;
  for (const std::string& n : names) {
    Job job = job_of(n);
    check_name(n, job.scenario.name);
    for (const Job& other : plan.jobs)
      if (other.scenario.name == job.scenario.name)
        throw InputError(
            n + ": two scenarios are named '" + job.scenario.name + "' (" +
            (other.scenario.source.empty() ? other.scenario.name : other.scenario.source) +
            " and this one): the report's files need distinct names");
    double duration = job.scenario.duration;
    if (sim::kind_info(job.scenario.kind).gait()) {
      const control::GaitPlan gait =
          sim::plan_of(job.scenario, plan.robot);  // throws if unreachable
      if (duration == 0) duration = control::plan_length(gait);
    }
    job.cost = duration * (compared_with_box2d(job.scenario) ? 2.0 : 1.0);
    plan.jobs.push_back(std::move(job));
  }
  if (!o.baseline.empty()) plan.baseline = load_baseline(o.baseline);
  plan.date = report_date();
  return plan;
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out.flush()) throw std::runtime_error(path.string() + ": cannot be written");
}

// A file's bytes (a gzipped CSV, a plot's WebP).
void write_bytes(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  if (!out.flush()) throw std::runtime_error(path.string() + ": cannot be written");
}

// The workers' status line on stderr.
class Progress {
 public:
  Progress(bool on, std::size_t jobs) : on_(on), jobs_(jobs), status_(kWorkers) {}
  void set(int worker, const std::string& status) {
    if (!on_) return;
    std::lock_guard lock(mutex_);
    status_[worker] = status;
    print();
  }
  void done(int worker) {
    if (!on_) return;
    std::lock_guard lock(mutex_);
    ++done_;
    status_[worker].clear();
    print();
  }
  void finish() {
    if (on_) std::fprintf(stderr, "\r%-100s\r", "");
  }

 private:
  void print() {
    std::string line = "report: " + std::to_string(done_) + "/" + std::to_string(jobs_) + " done";
    for (const std::string& s : status_)
      if (!s.empty()) line += " · " + s;
    if (line.size() > 100) line.resize(100);
    std::fprintf(stderr, "\r%-100s", line.c_str());
  }

  bool on_;
  std::size_t jobs_, done_ = 0;
  std::vector<std::string> status_;
  std::mutex mutex_;
};

// One worker's stage clocks for a scenario, by name (StageTimes' seconds in kStageNames' order).
struct Clocks {
  double &simulation, &box2d, &mujoco, &identities, &frames, &plots, &encoding;
  explicit Clocks(StageTimes& t)
      : simulation(t.seconds[0]),
        box2d(t.seconds[1]),
        mujoco(t.seconds[2]),
        identities(t.seconds[3]),
        frames(t.seconds[4]),
        plots(t.seconds[5]),
        encoding(t.seconds[6]) {}
};

struct Worker {
  const Plan& plan;
  const ReportOptions& options;
  const fs::path& root;
  Progress& progress;
  int id;
  // Made on first use and kept for every scenario of this worker: a new renderer costs about
  // 90 ms of CPU (an OpenGL context, shaders compiled by LLVM), a frame about 3.5 ms; a renderer
  // used again draws what a new one draws (tests/report/test_shared_renderer.cpp).
  std::optional<render::Renderer> frames_, plots_;

  // The scenario's section of the report; its stages' wall time into `times`.
  ScenarioReport run(const Job& job, StageTimes& times) {
    const sim::Scenario& s = job.scenario;
    Clocks clocks(times);
    times.scenario = s.name;
    ScenarioReport r;
    r.name = s.name;
    r.kind = sim::kind_info(s.kind).name;
    r.source = job.source;
    r.inputs = job.inputs;
    r.about = scenario_about(s);
    stage(s.name + ": simulating" + (compared_with_box2d(s) ? ", Box2D" : ""));
    const ScenarioRuns runs = run_with_box2d(s, plan.robot);
    clocks.simulation += runs.simulation_seconds;
    clocks.box2d += runs.box2d_seconds;
    stage(s.name + ": checks");
    check(s, runs.run, r, clocks);
    r.csv = "data/" + s.name + ".csv.gz";
    const std::string csv = write_csv(r.csv, sim::csv_text(runs.run), clocks);

    std::optional<std::string> ghost_csv;  // the ragdoll's CSV text, when it was compared
    if (runs.box2d) {
      r.box2d = box2d_section(s.name, *runs.box2d, clocks);
      ghost_csv = write_csv(r.box2d->csv, ragdoll_csv_text(runs.box2d->comparison), clocks);
      if (!runs.box2d->not_applicable.empty()) ghost_csv.reset();  // no rows to draw
      r.checks.insert(r.checks.end(), r.box2d->checks.begin(), r.box2d->checks.end());
    }
    if (checked_by_mujoco(s)) {
      stage(s.name + ": MuJoCo");
      r.mujoco = timed(clocks.mujoco, [&] { return mujoco_section(runs.run, plan.robot); });
      r.checks.insert(r.checks.end(), r.mujoco->checks.begin(), r.mujoco->checks.end());
    }

    stage(s.name + ": frames");
    render::AnimationOptions animation{options.width, options.height, options.fps, "", s.ground};
    render::AnimationTimes pipeline;  // into clocks.frames and clocks.encoding at the end
    if (sim::kind_info(s.kind).simulation == sim::Simulation::torso)
      r.player = torso_player(s, runs.run, animation, pipeline);
    else if (!runs.run.sim.samples.empty())
      r.player = gait_player(s.name, csv, r, ghost_csv, animation, pipeline, clocks);
    stage(s.name + ": plots");
    r.figures = plots(s.name, scenario_figures(runs.run, plan.robot), clocks);
    if (ghost_csv) r.box2d->figures = plots(s.name, box2d_figures(runs.box2d->comparison), clocks);
    clocks.frames += pipeline.render_seconds;
    clocks.encoding += pipeline.encode_seconds;
    return r;
  }

 private:
  render::Renderer& frame_renderer() {
    if (!frames_) frames_.emplace(options.width, options.height);
    return *frames_;
  }

  void stage(const std::string& status) {
    stop_if_cancelled(options.cancel);
    progress.set(id, status);
  }

  // The physics checks, and the model's identities along a multibody run; the run's duration,
  // failure and transitions.
  void check(const sim::Scenario& s, const sim::ScenarioRun& run, ScenarioReport& r,
             Clocks& clocks) {
    const bool torso = sim::kind_info(s.kind).simulation == sim::Simulation::torso;
    r.duration = run.sim.end_time;
    r.failure = run.sim.failure;
    r.transitions = sim::transition_log(run.sim);
    r.checks = timed(clocks.simulation,
                     [&] { return in_group(kPhysicsGroup, sim::physics_checks(run, plan.robot)); });
    if (torso) return;
    const auto ids = timed(clocks.identities, [&] {
      return in_group(kIdentityGroup, model_identity_checks(plan.robot, run.sim.samples));
    });
    r.checks.insert(r.checks.end(), ids.begin(), ids.end());
  }

  // TEXT gzipped into FILE (relative to the report); TEXT is returned.
  std::string write_csv(const std::string& file, std::string text, Clocks& clocks) {
    timed(clocks.encoding, [&] { write_bytes(root / file, gzip(text)); });
    return text;
  }

  // The rows the frames (from `t_origin`, else its first row) fall between.
  render::Trajectory read_trajectory(const std::string& csv, const std::string& file,
                                     Clocks& clocks, std::optional<double> t_origin = {}) {
    return timed(clocks.frames, [&] {
      return render::Trajectory::parse(csv, file, "", render::FrameTimes{options.fps, t_origin});
    });
  }

  // The frames of `name`: frames/NAME/, drawn and stored once.
  Player player(const std::string& name) const {
    return {"frames/" + name, "", 0, options.fps, options.width, options.height};
  }
  render::AnimationOutput output_of(const Player& p) const {
    return {(root / p.dir).string(), "", kFrameFormat};
  }

  Player torso_player(const sim::Scenario& s, const sim::ScenarioRun& run,
                      const render::AnimationOptions& animation, render::AnimationTimes& pipeline) {
    Player p = player(s.name);
    p.frames = render::render_torso_frames(frame_renderer(), s.torso, run.torso, animation,
                                           output_of(p), pipeline);
    return p;
  }

  // The robot's frames from its CSV text `csv` (the report's file r.csv), with the ragdoll's
  // (`ghost_csv`, when given) drawn behind it at the same times, on the worker's frame renderer.
  Player gait_player(const std::string& name, const std::string& csv, const ScenarioReport& r,
                     const std::optional<std::string>& ghost_csv,
                     render::AnimationOptions animation, render::AnimationTimes& pipeline,
                     Clocks& clocks) {
    const render::Trajectory main = read_trajectory(csv, r.csv, clocks);
    std::optional<render::Trajectory> ghost;
    Player p = player(name);
    if (ghost_csv) {
      ghost = read_trajectory(*ghost_csv, r.box2d->csv, clocks, main.t_begin());
      p.ghost = animation.ghost_label = "Box2D ragdoll";
    }
    p.frames =
        render::render_animation(frame_renderer(), plan.robot, main, ghost ? &*ghost : nullptr,
                                 animation, output_of(p), &pipeline);
    return p;
  }

  // Each plot rendered on the worker's plot renderer and written as a lossless WebP (the same
  // pixels as a PNG, a quarter of its bytes: docs/report.md, Speed).
  std::vector<Figure> plots(const std::string& name, const std::vector<FigureSpec>& specs,
                            Clocks& clocks) {
    if (!plots_) timed(clocks.plots, [&] { plots_.emplace(kPlotWidth, kPlotHeight); });
    std::vector<Figure> out;
    render::Image image;
    std::vector<std::uint8_t> webp;
    for (const FigureSpec& f : specs) {
      const std::string file = "plots/" + name + "_" + f.slug + ".webp";
      timed(clocks.plots, [&] { render::render_plot(*plots_, f.plot, image); });
      timed(clocks.encoding, [&] {
        render::encode_webp(image, webp);
        write_bytes(root / file, webp);
      });
      out.push_back({file, f.plot.title, f.caption});
    }
    return out;
  }

  // The Box2D side's settings and checks, and its CSV's name (written by run()).
  Box2dSection box2d_section(const std::string& name, const Box2dRun& run, Clocks& clocks) {
    Box2dSection b;
    b.settings = run.settings;
    b.checks = timed(clocks.box2d, [&] { return box2d_checks(run); });
    b.csv = "data/" + name + "_box2d.csv.gz";
    return b;
  }
};

// Runs the jobs on the workers, costliest first; the results in the jobs' order.
std::vector<ScenarioReport> run_jobs(const Plan& plan, const ReportOptions& options,
                                     const fs::path& root, std::vector<StageTimes>& times) {
  std::vector<std::size_t> order(plan.jobs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return plan.jobs[a].cost > plan.jobs[b].cost;
  });
  std::vector<std::optional<ScenarioReport>> results(plan.jobs.size());
  std::vector<std::exception_ptr> errors(plan.jobs.size());
  times.assign(plan.jobs.size(), StageTimes{});
  std::atomic<std::size_t> next = 0;
  std::atomic<bool> failed = false;
  Progress progress(options.progress, plan.jobs.size());
  const auto work = [&](int id) {
    Worker worker{plan, options, root, progress, id, std::nullopt, std::nullopt};
    for (std::size_t k; !failed && (k = next++) < order.size();) {
      const std::size_t i = order[k];
      try {
        results[i] = worker.run(plan.jobs[i], times[i]);
      } catch (...) {
        errors[i] = std::current_exception();
        failed = true;
      }
      progress.done(id);
    }
  };
  std::vector<std::thread> threads;
  const int n = static_cast<int>(std::min<std::size_t>(kWorkers, plan.jobs.size()));
  for (int id = 1; id < n; ++id) threads.emplace_back(work, id);
  work(0);
  for (std::thread& t : threads) t.join();
  progress.finish();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  std::vector<ScenarioReport> out;
  for (auto& r : results) out.push_back(std::move(*r));
  return out;
}

}  // namespace

std::string report_date() {
  std::time_t t = std::time(nullptr);
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH")) {
    char* end = nullptr;
    const long long v = std::strtoll(epoch, &end, 10);
    if (*epoch == '\0' || *end != '\0' || v < 0)
      throw InputError(std::string("SOURCE_DATE_EPOCH: '") + epoch +
                       "' is not a whole number of seconds");
    t = static_cast<std::time_t>(v);
  }
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[64];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", &utc);
  return text;
}

namespace {

// What the pages say of the run besides the scenarios: the build, the date, the robot, the sizes.
ReportData report_header(const Plan& plan, const ReportOptions& options) {
  ReportData data;
  data.version = kVersion;
  data.commit = kGitCommit;
  data.date = plan.date;
  data.robot = plan.robot;
  data.robot_source = plan.robot_source;
  data.width = options.width;
  data.height = options.height;
  data.fps = options.fps;
  return data;
}

// summary.json, junit.xml, summary.md and index.html, then the folder renamed into place.
void write_pages(const ReportData& data, io::OutputFolder& dir) {
  const fs::path& root = dir.temp();
  write_text(root / "summary.json", summary_json(data).dump(2) + "\n");
  write_text(root / "junit.xml", junit_xml(data));
  write_text(root / "summary.md", summary_markdown(data));
  write_text(root / "index.html", index_html(data));
  dir.commit();
}

// The exit status, the counts and a line per failed check.
ReportOutcome outcome_of(const ReportData& data, const io::OutputFolder& dir) {
  const CheckCounts counts = count_checks(data.scenarios);
  ReportOutcome out;
  out.exit_status = counts.failed ? 1 : 0;
  out.checks = counts;
  out.index = (dir.dir() / "index.html").string();
  for (const ScenarioReport& s : data.scenarios)
    for (const ReportCheck& c : s.checks)
      if (!c.pass())
        out.failures.push_back(s.name + ": " + c.check.name + ": " + failure_message(c));
  return out;
}

}  // namespace

ReportOutcome write_report(const ReportOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const Plan plan = validate(options);
  io::OutputFolder dir(options.out, io::OutputKind::report, "out", input_files(options));
  const fs::path& root = dir.temp();
  for (const char* sub : {"data", "frames", "plots"}) fs::create_directory(root / sub);

  ReportData data = report_header(plan, options);
  std::vector<StageTimes> times;
  data.scenarios = run_jobs(plan, options, root, times);
  double baseline_seconds = 0, outputs_seconds = 0;
  if (plan.baseline)
    data.baseline = timed(baseline_seconds, [&] {
      return compare_with_baseline(*plan.baseline, data, root, kPixelTolerance);
    });
  stop_if_cancelled(options.cancel);
  timed(outputs_seconds, [&] { write_pages(data, dir); });

  ReportOutcome out = outcome_of(data, dir);
  out.times = std::move(times);
  out.baseline_seconds = baseline_seconds;
  out.outputs_seconds = outputs_seconds;
  out.total_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace biped9::report
