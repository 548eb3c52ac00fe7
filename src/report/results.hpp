// What a report holds once its scenarios have run: per scenario the checks, the files written
// (paths relative to the report folder, '/'-separated) and the logs; the header's facts; the
// comparison with a baseline report. index.html, summary.json and junit.xml are written from
// this one structure.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/robot.hpp"
#include "render/animation.hpp"
#include "report/check_format.hpp"
#include "report/mujoco.hpp"

namespace biped9::report {

struct Figure {
  std::string file;  // plots/<scenario>_<slug>.webp
  std::string title, caption;
};

// The players' frames: lossless WebP stills, the same pixels as PNGs at about half their size,
// each drawn and encoded once (docs/report.md, Speed).
inline constexpr render::StillFormat kFrameFormat = render::StillFormat::webp;

struct Player {
  std::string dir;    // frames/<scenario>: frame_00000.webp …
  std::string ghost;  // what the frames draw behind the model ("Box2D ragdoll"); "": nothing
  std::size_t frames = 0;
  double fps = 0;
  int width = 0, height = 0;  // pixels
};

struct Box2dSection {
  std::vector<std::string> settings;  // lines
  std::vector<ReportCheck> checks;    // also in the scenario's checks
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
  std::string failure;           // the simulator's, empty when the run completed
  std::string transitions;       // one line per phase transition
  std::optional<Player> player;  // with the Box2D ragdoll's ghost where it was compared
  std::vector<Figure> figures;
  std::string csv;  // data/<scenario>.csv
  std::optional<Box2dSection> box2d;
  std::optional<MujocoSection> mujoco;  // a scenario with legs: its run checked by MuJoCo
  // The scenario's file as read (a built-in's compiled-in file; {} for one set up in code).
  nlohmann::json inputs = nlohmann::json::object();
};

struct CheckCounts {
  std::size_t total = 0, passed = 0, failed = 0, not_applicable = 0;
};
CheckCounts count_checks(const std::vector<ReportCheck>& checks);
CheckCounts count_checks(const std::vector<ScenarioReport>& scenarios);
// "P of A checks passed[, F failed][ (N not applicable)]", A the applicable ones: a check that
// does not apply is never counted as passed.
std::string counts_text(const CheckCounts& c);

// --baseline: a check's value now and then, an input field that differs, and an image whose
// pixels changed. A check's value is absent where the check does not apply (null in JSON, "n/a"
// in text).
using CheckValue = std::optional<double>;
struct EarlierCheck {
  CheckValue value;
  std::string verdict;
};
// How a check's value differs from the baseline's: within the value tolerance (or n/a on both
// sides), beyond it (a NaN on one side, too), or n/a on one side only.
enum class ValueChange { same, moved, became_applicable, became_not_applicable };
// A value change is listed when it exceeds this share of the check's threshold: the margin the
// verdict turns on moves by a hundredth of it (a threshold of 0: any change).
inline constexpr double kValueChangeShare = 0.01;
struct CheckDelta {
  std::string scenario, group, name, unit;
  CheckValue value;
  double threshold = 0;
  std::string verdict;
  std::optional<EarlierCheck> baseline;  // absent: the baseline has no such check
  ValueChange value_change = ValueChange::same;
  bool verdict_changed() const { return !baseline || baseline->verdict != verdict; }
};
// The value now minus the baseline's, when both are numbers.
CheckValue value_delta(const CheckDelta& d);
// "0.0123 m", "n/a".
std::string measured_text(const CheckValue& v, const std::string& unit);
// The delta with its unit, or "now applicable", "no longer applicable".
std::string delta_text(const CheckDelta& d);
// "same", "moved", "became applicable", "became not applicable" (summary.json's value_change).
const char* value_change_text(ValueChange c);

// A field of the robot or of a scenario's file whose value differs from the baseline's (absent
// on one side: the field is not in that file).
struct InputChange {
  std::string scenario;  // empty: the robot
  std::string field;     // "torso.mass", "pushes[0].force[1]"
  std::optional<nlohmann::json> baseline, now;
};
// "robot" or "scenario NAME".
std::string input_name(const InputChange& c);
struct ImageChange {
  std::string file;      // in this report
  std::string baseline;  // the baseline's image, copied into baseline/
  std::string diff;      // diff/<file>, empty when the sizes differ
  std::size_t differing = 0;
  int max_difference = 0;
  std::string note;  // "size 640x360 -> 800x450", ""
};
struct BaselineComparison {
  std::string dir;                             // as given
  std::string version, commit, date;           // the baseline's
  int tolerance = 0;                           // channel difference counted as equal, 0..255
  std::vector<CheckDelta> deltas;              // every check of this report
  std::vector<InputChange> inputs;             // the robot's fields, then each scenario's in order
  std::vector<std::string> inputs_unrecorded;  // scenarios whose inputs the baseline lacks
  std::vector<std::string> removed;            // "scenario: check" in the baseline only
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
