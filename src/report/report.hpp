// biped9 report: every scenario simulated, checked, compared with the Box2D ragdoll, drawn and
// plotted, written as a self-contained folder (docs/report.md): index.html,
// summary.json, junit.xml, summary.md, data/*.csv.gz, frames/<scenario>/*.webp, plots/*.webp.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <string>
#include <vector>

#include "report/results.hpp"

namespace biped9::report {

struct ReportOptions {
  std::vector<std::string> scenarios;  // built-in names or files; empty: every built-in one
  std::string robot;                   // robot file; empty: Table II
  std::string out = "reports/default";
  std::string baseline;           // an earlier report's folder; empty: none
  int width = 640, height = 360;  // frames, pixels
  // Frames per second of simulated time: at 20, each frame is a sample of the report's runs
  // (1 ms apart), none interpolated.
  double fps = 20;
  bool progress = false;                      // a status line on stderr while it runs
  const std::atomic<bool>* cancel = nullptr;  // set (by a signal handler, say) to stop early
};

inline constexpr int kMinImageSize = 64, kMaxImageSize = 4096;  // pixels, frame width, height
inline constexpr double kMaxFps = 240;
inline constexpr int kPlotWidth = 960, kPlotHeight = 540;  // pixels
inline constexpr int kPixelTolerance = 8;  // --baseline: channel differences up to this are equal

// Where a scenario's wall time went (steady_clock seconds), stage by stage: the simulation
// (with its physics checks), the Box2D ragdoll (with its metrics), the model identities, the
// frames (drawn, rendered and read back on the rendering thread of the render layer's pipeline,
// render::AnimationTimes), the plots (drawn, rendered and read back), and the encoding and
// writing of every file: the frames' stills and animated WebPs (on the pipeline's encoding
// thread, overlapping the frames), the plots' PNGs and the CSV files.
inline constexpr std::size_t kStages = 7;
inline constexpr const char* kStageNames[kStages] = {
    "simulation", "Box2D", "MuJoCo", "model identities", "frames", "plots", "encoding"};
struct StageTimes {
  std::string scenario;
  std::array<double, kStages> seconds{};  // in the order of kStageNames
};

// The date the outputs carry, "2026-12-15 03:33:46 UTC": from SOURCE_DATE_EPOCH (reproducible
// builds) when set, else the clock; a SOURCE_DATE_EPOCH that is not a whole number of seconds
// throws InputError naming it.
std::string report_date();

struct ReportOutcome {
  int exit_status = 0;  // 0: every check passed, 1: a check failed
  CheckCounts checks;
  std::string index;                  // DIR/index.html
  std::vector<std::string> failures;  // "scenario: check: measured > threshold (where)"
  std::vector<StageTimes> times;      // per scenario, in the order given
  // The rest, after the scenarios: the baseline comparison (when there is one), summary.json,
  // junit.xml, summary.md and index.html, the rename into place; and the whole call.
  double baseline_seconds = 0, outputs_seconds = 0, total_seconds = 0;
};

// Validates every input first (scenarios, robot, sizes, frame rate, baseline, DIR): a bad one
// throws InputError and nothing is written. Then runs the scenarios (two at a time) in a
// temporary folder beside DIR and renames it into place.
ReportOutcome write_report(const ReportOptions& options);

}  // namespace biped9::report
