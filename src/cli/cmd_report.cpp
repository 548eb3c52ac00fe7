// biped9 report: the main job. Every scenario (or those given) simulated, checked, compared with
// the Box2D ragdoll and drawn, into a self-contained folder (src/report/report.hpp). Exit 0 when
// every check passes, 1 when one fails (the report is written), 2 for bad input and 3 when the
// report could not be made (nothing written either way), 130 when interrupted.
#include <unistd.h>

#include <csignal>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/image_options.hpp"
#include "cli/robot_option.hpp"
#include "cli/scenario_option.hpp"
#include "report/report.hpp"

namespace biped9::cli {
namespace {

std::atomic<bool> g_cancel = false;

extern "C" void on_signal(int) {
  g_cancel = true;
}

}  // namespace

int run_report(const std::vector<std::string>& args) {
  const report::ReportOptions defaults;
  po::options_description options("options");
  options.add_options()(
      "scenario",
      po::value<std::vector<std::string>>()->multitoken()->composing()->value_name("NAME|FILE ..."),
      "built-in scenarios (torso, torso-offset, flight, step, walk, jump) or scenario files; "
      "default: every built-in one")(
      "out", po::value<std::string>()->default_value(defaults.out)->value_name("DIR"),
      "the report's folder (replaced whole once the new report is complete)")(
      "baseline", po::value<std::string>()->value_name("DIR"),
      "an earlier report to compare with: check deltas, changed frames and plots")(
      "fps", po::value<std::string>()->default_value("30")->value_name("F"),
      ("frames per second of simulated time, above 0, at most " + format_number(report::kMaxFps))
          .c_str());
  const ImageSizeLimits limits{report::kMinImageSize, report::kMaxImageSize};
  add_image_size_options(options, {defaults.width, defaults.height}, limits, "frame");
  add_robot_option(options);
  po::variables_map vm;
  if (!parse_options("report",
                     "[--scenario NAME|FILE ...] [--robot FILE] [--out DIR] "
                     "[--baseline DIR] [--width W --height H --fps F]",
                     options, args, vm))
    return 0;

  report::ReportOptions o;
  if (vm.count("scenario")) o.scenarios = vm["scenario"].as<std::vector<std::string>>();
  for (const std::string& n : o.scenarios) check_scenario_option(n);
  if (vm.count("robot")) o.robot = vm["robot"].as<std::string>();
  o.out = vm["out"].as<std::string>();
  if (vm.count("baseline")) o.baseline = vm["baseline"].as<std::string>();
  const ImageSize size = image_size_from(vm, limits);
  o.width = size.width;
  o.height = size.height;
  o.fps = parse_number("fps", vm["fps"].as<std::string>());
  if (!(o.fps > 0 && o.fps <= report::kMaxFps))
    throw InputError("--fps: must be above 0 and at most " + format_number(report::kMaxFps) +
                     ", got " + format_number(o.fps));
  o.progress = isatty(STDERR_FILENO);
  o.cancel = &g_cancel;

  const auto previous_int = std::signal(SIGINT, on_signal);
  const auto previous_term = std::signal(SIGTERM, on_signal);
  const auto restore = [&] {
    std::signal(SIGINT, previous_int);
    std::signal(SIGTERM, previous_term);
  };
  try {
    const report::ReportOutcome r = report::write_report(o);
    restore();
    for (const std::string& f : r.failures) std::cerr << "FAILED " << f << "\n";
    std::cout << "report: " << (r.checks.failed ? "FAIL" : "PASS") << ", "
              << report::counts_text(r.checks) << ": " << r.index << "\n";
    return r.exit_status;
  } catch (const InputError&) {
    restore();
    throw;
  } catch (const report::Cancelled&) {
    restore();
    std::cerr << "biped9: report: interrupted; nothing written\n";
    return 130;
  } catch (const std::exception& e) {
    restore();
    std::cerr << "biped9: report: " << e.what() << "; nothing written\n";
    return 3;
  }
}

}  // namespace biped9::cli
