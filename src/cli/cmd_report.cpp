// biped9 report: the main job. Every scenario (or those given) simulated, checked, compared with
// the Box2D ragdoll and drawn, into a self-contained folder (src/report/report.hpp). Exit 0 when
// every check passes, 1 when one fails (the report is written), 2 for bad input and 3 when the
// report could not be made (nothing written either way), 130 when interrupted.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/image_options.hpp"
#include "cli/interrupt.hpp"
#include "cli/output_paths.hpp"
#include "cli/robot_option.hpp"
#include "report/report.hpp"
#include "sim/run_options.hpp"

namespace biped9::cli {
namespace {

// --verbose: a table of wall seconds, a row per scenario and their sum, a column per stage
// (report::kStageNames); then the rest of the run and the whole.
std::string stage_times_text(const report::ReportOutcome& r) {
  std::size_t width = std::string("sum over scenarios").size();
  for (const report::StageTimes& t : r.times) width = std::max(width, t.scenario.size());
  const auto cell = [](const std::string& text, std::size_t w) {
    return std::string(w > text.size() ? w - text.size() : 0, ' ') + text;
  };
  const auto seconds = [](double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f", x);
    return std::string(buf);
  };
  const auto column = [](std::size_t k) {
    return std::max<std::size_t>(std::string(report::kStageNames[k]).size(), 8);
  };
  std::string out =
      "stage times, wall seconds (scenarios run two at a time, each encoding its frames on a "
      "second thread while it renders them):\n" +
      std::string("scenario") + std::string(width - 8, ' ');
  for (std::size_t k = 0; k < report::kStages; ++k)
    out += "  " + cell(report::kStageNames[k], column(k));
  out += "\n";
  report::StageTimes sum{"sum over scenarios", {}};
  for (const report::StageTimes& t : r.times)
    for (std::size_t k = 0; k < report::kStages; ++k) sum.seconds[k] += t.seconds[k];
  std::vector<report::StageTimes> rows = r.times;
  rows.push_back(sum);
  for (const report::StageTimes& t : rows) {
    out += t.scenario + std::string(width - t.scenario.size(), ' ');
    for (std::size_t k = 0; k < report::kStages; ++k)
      out += "  " + cell(seconds(t.seconds[k]), column(k));
    out += "\n";
  }
  out += "baseline comparison: " + seconds(r.baseline_seconds) + "\n";
  out += "summary.json, junit.xml, summary.md, index.html and the rename: " +
         seconds(r.outputs_seconds) + "\n";
  out += "whole report: " + seconds(r.total_seconds) + "\n";
  return out;
}

po::options_description report_options(const ImageSizeLimits& limits) {
  const report::ReportOptions defaults;
  po::options_description options("options");
  options.add_options()(
      "scenario",
      po::value<std::vector<std::string>>()->multitoken()->composing()->value_name("NAME|FILE ..."),
      ("built-in scenarios (" + sim::builtin_names() +
       ") or scenario files; default: every built-in one")
          .c_str())("out", path_value()->default_value(defaults.out)->value_name("DIR"),
                    "the report's folder (replaced whole once the new report is complete)")(
      "baseline", path_value()->value_name("DIR"),
      "an earlier report to compare with: check deltas, changed frames and plots")(
      "fps", po::value<std::string>()->default_value(format_number(defaults.fps))->value_name("F"),
      ("frames per second of simulated time, above 0, at most " + format_number(report::kMaxFps))
          .c_str())(
      "quiet", po::bool_switch(),
      "print nothing but errors (the FAILED lines and a failure to write the report)")(
      "verbose", po::bool_switch(),
      "after the run, print the wall seconds of each stage, per scenario and summed");
  add_image_size_options(options, {defaults.width, defaults.height}, limits, "frame");
  add_robot_option(options);
  return options;
}

// The report's inputs from the options, each checked.
report::ReportOptions report_options_from(const po::variables_map& vm,
                                          const ImageSizeLimits& limits) {
  report::ReportOptions o;
  if (vm.count("scenario")) o.scenarios = vm["scenario"].as<std::vector<std::string>>();
  for (const std::string& n : o.scenarios) sim::check_scenario_option(n);
  if (vm.count("robot")) o.robot = vm["robot"].as<std::string>();
  o.out = vm["out"].as<std::string>();
  if (vm.count("baseline")) o.baseline = vm["baseline"].as<std::string>();
  const ImageSize size = image_size_from(vm, limits);
  o.width = size.width;
  o.height = size.height;
  std::vector<PathOption> inputs;
  for (const std::string& n : o.scenarios) add_scenario_input(inputs, n);
  if (!o.robot.empty()) inputs.push_back({"--robot", o.robot});
  if (!o.baseline.empty()) inputs.push_back({"--baseline", o.baseline});
  check_output_paths({{"--out", o.out}}, inputs);
  o.fps = parse_number("fps", vm["fps"].as<std::string>());
  if (!(o.fps > 0 && o.fps <= report::kMaxFps))
    throw InputError("--fps: must be above 0 and at most " + format_number(report::kMaxFps) +
                     ", got " + format_number(o.fps));
  return o;
}

// The report, Ctrl-C and SIGTERM cancelling it while it is made.
report::ReportOutcome write_interruptible(report::ReportOptions o) {
  const Interrupt interrupt;
  o.cancel = interrupt.flag();
  return report::write_report(o);
}

// The FAILED lines, the verdict line (unless quiet) and the stage times (verbose).
int print_report(const report::ReportOutcome& r, bool quiet, bool verbose) {
  for (const std::string& f : r.failures) std::cerr << "FAILED " << f << "\n";
  if (!quiet)
    std::cout << "report: " << (r.checks.failed ? "FAIL" : "PASS") << ", "
              << report::counts_text(r.checks) << ": " << r.index << "\n";
  if (verbose) std::cout << stage_times_text(r);
  return r.exit_status;
}

}  // namespace

int run_report(const std::vector<std::string>& args) {
  const ImageSizeLimits limits{report::kMinImageSize, report::kMaxImageSize};
  po::variables_map vm;
  if (!parse_options("report",
                     "[--scenario NAME|FILE ...] [--robot FILE] [--out DIR] "
                     "[--baseline DIR] [--width W --height H --fps F] [--quiet | --verbose]",
                     report_options(limits), args, vm))
    return 0;
  report::ReportOptions o = report_options_from(vm, limits);
  const bool quiet = vm["quiet"].as<bool>(), verbose = vm["verbose"].as<bool>();
  if (quiet && verbose) throw InputError("--quiet and --verbose: one or the other, not both");
  o.progress = !quiet && isatty(STDERR_FILENO);
  return guarded("report", [&] { return print_report(write_interruptible(o), quiet, verbose); });
}

}  // namespace biped9::cli
