// --baseline DIR: an earlier report to review a change against. Its summary.json gives each
// check's earlier value and verdict and the inputs it ran (the robot, each scenario's file); its
// frames/ and plots/ the earlier images. All of it is read once, up front, so that the
// comparison is against one baseline even when DIR is replaced while the report runs.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "report/results.hpp"

namespace biped9::report {

struct Baseline {
  std::string dir;
  nlohmann::json summary;
  // The PNG and WebP files under frames/ and plots/ by '/'-separated path relative to dir, with
  // their bytes.
  std::map<std::string, std::vector<std::uint8_t>> images;
};

// DIR/summary.json and DIR's images; throws InputError naming DIR or the file when DIR is not a
// folder, its summary.json is missing, malformed or not a biped9 report's, a file cannot be
// read, or DIR is replaced while it is read.
Baseline load_baseline(const std::string& dir);

// Every check of `report` with its baseline value; the robot's fields and each scenario's that
// differ; every PNG under frames/ and plots/ of `report_dir` against the baseline's of the same
// path (pixels differing by more than `tolerance` in a channel). For each changed image the
// baseline's copy goes to report_dir/baseline/<file> and the diff image (image_diff.hpp) to
// report_dir/diff/<file>.
BaselineComparison compare_with_baseline(const Baseline& baseline, const ReportData& report,
                                         const std::filesystem::path& report_dir, int tolerance);

}  // namespace biped9::report
