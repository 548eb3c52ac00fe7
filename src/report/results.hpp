// What a report holds once its scenarios have run: per scenario the checks, the files written
// (paths relative to the report folder, '/'-separated) and the logs; the header's facts; the
// comparison with a baseline report. index.html, summary.json and junit.xml are written from
// this one structure.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "model/robot.hpp"
#include "render/animation.hpp"
#include "report/check_format.hpp"

namespace biped9::report {

struct Figure {
  std::string file;  // plots/<scenario>_<slug>.png
  std::string title, caption;
};

// The players' frames: lossless WebP stills, the same pixels as PNGs at about half their size,
// each also a frame of the scenario's animated WebP, so encoded once (README "biped9 report",
// Speed).
inline constexpr render::StillFormat kFrameFormat = render::StillFormat::webp;

struct Player {
  std::string dir;        // frames/<scenario>: frame_00000.webp …
  std::string animation;  // animations/<scenario>.webp: the same frames, one animated WebP
  std::size_t frames = 0;
  double fps = 0;
  int width = 0, height = 0;  // pixels
};

struct Box2dSection {
  std::vector<std::string> settings;  // lines
  std::vector<ReportCheck> checks;    // also in the scenario's checks
  std::optional<Player> player;       // the ragdoll as a ghost over the model
  std::vector<Figure> figures;
  std::string csv;  // data/<scenario>_box2d.csv
};

struct ScenarioReport {
  std::string name;     // also the file name part
  std::string kind;     // torso, flight, step, walk, jump
  std::string source;   // "built-in" or the scenario file
  std::string about;    // what the scenario is, from its values (scenario_about.hpp)
  double duration = 0;  // s, simulated
  std::vector<ReportCheck> checks;
  std::string failure;      // the simulator's, empty when the run completed
  std::string transitions;  // one line per phase transition
  std::optional<Player> player;
  std::vector<Figure> figures;
  std::string csv;  // data/<scenario>.csv
  std::optional<Box2dSection> box2d;
};

struct CheckCounts {
  std::size_t total = 0, passed = 0, failed = 0, not_applicable = 0;
};
CheckCounts count_checks(const std::vector<ReportCheck>& checks);
CheckCounts count_checks(const std::vector<ScenarioReport>& scenarios);
// "P of A checks passed[, F failed][ (N not applicable)]", A the applicable ones: a check that
// does not apply is never counted as passed.
std::string counts_text(const CheckCounts& c);

// --baseline: a check's value now and then, and an image whose pixels changed.
struct CheckDelta {
  std::string scenario, group, name, unit;
  double value = 0;
  std::optional<double> baseline;  // absent: the baseline has no such check
  std::string verdict, baseline_verdict;
};
struct ImageChange {
  std::string file;      // in this report
  std::string baseline;  // the baseline's image, copied into baseline/
  std::string diff;      // diff/<file>, empty when the sizes differ
  std::size_t differing = 0;
  int max_difference = 0;
  std::string note;  // "size 640x360 -> 800x450", ""
};
struct BaselineComparison {
  std::string dir;                    // as given
  std::string version, commit, date;  // the baseline's
  int tolerance = 0;                  // channel difference counted as equal, 0..255
  std::vector<CheckDelta> deltas;     // every check of this report
  std::vector<std::string> removed;   // "scenario: check" in the baseline only
  std::size_t images_compared = 0;
  std::vector<ImageChange> changed;
  std::vector<std::string> new_images, removed_images;
};

struct ReportData {
  std::string version, commit, date;
  model::Robot robot;
  std::string robot_source;   // "Table II (built-in)" or the file
  int width = 0, height = 0;  // frames, pixels
  double fps = 0;
  std::vector<ScenarioReport> scenarios;
  std::optional<BaselineComparison> baseline;
};

}  // namespace biped9::report
