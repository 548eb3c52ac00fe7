// --baseline DIR: an earlier report to review a change against. Its summary.json gives each
// check's earlier value and verdict; its frames/ and plots/ the earlier images.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "report/results.hpp"

namespace biped9::report {

struct Baseline {
  std::string dir;
  nlohmann::json summary;
};

// DIR/summary.json; throws InputError naming DIR or the file when DIR is not a folder or its
// summary.json is missing, malformed or not a biped9 report's.
Baseline load_baseline(const std::string& dir);

// Every check of `scenarios` with its baseline value; every PNG under frames/ and plots/ of
// `report_dir` against the baseline's file of the same path (pixels differing by more than
// `tolerance` in a channel). For each changed image the baseline's copy goes to
// report_dir/baseline/<file> and the diff image (image_diff.hpp) to report_dir/diff/<file>.
BaselineComparison compare_with_baseline(const Baseline& baseline,
                                         const std::vector<ScenarioReport>& scenarios,
                                         const std::filesystem::path& report_dir, int tolerance);

}  // namespace biped9::report
