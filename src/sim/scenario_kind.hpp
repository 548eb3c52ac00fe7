// The one table of scenario kinds (docs/files.md "Scenario files"): per kind its name, how it is
// simulated, its file fields, its plan, its checks, whether Box2D compares it and its report
// section; and the table of built-in scenarios, each a kind with its own settings. Every layer
// asks these tables instead of naming kinds: adding a gait touches them and its data only.
#pragma once

#include <string>
#include <vector>

#include "model/robot.hpp"

namespace biped9::io {
class JsonFields;
}
namespace biped9::control {
struct GaitSpec;
}

namespace biped9::sim {

struct Scenario;
struct ScenarioRun;
struct Check;

enum class ScenarioKind { torso, flight, step, walk, jump, run, gait };

// How a kind is simulated: the free torso of Sec. IV-A (Kirchhoff and Lagrange), the 9-DOF
// robot with zero torques and no ground, or a gait plan with its controller.
enum class Simulation { torso, flight, plan };
// The plots of a kind's section in the report.
enum class Figures { torso, flight, gait };

// A number of a gait scenario's file: positive, or (zero_ok) not negative.
struct GaitField {
  const char* key;
  double* value;
  bool zero_ok;
};
// A whole number of a gait scenario's file, from min to max.
struct CountField {
  const char* key;
  int* value;
  int min, max;
};

struct KindInfo {
  ScenarioKind kind;
  const char* name;  // the file's "kind"
  Simulation simulation;
  Figures figures;
  bool box2d;  // compared with the Box2D ragdoll in the report
  // The numeric fields of a gait (GaitField) and its whole numbers, pointing into `s`.
  std::vector<GaitField> (*fields)(Scenario& s);
  std::vector<CountField> (*counts)(Scenario& s);
  // The kind's own file fields that are neither (torso, flight); nullptr: none.
  void (*read)(const io::JsonFields& f, Scenario& s);
  // The gait's phases (gaits; nullptr for the others), which compile_gait turns into its plan;
  // WHERE names the file in messages.
  control::GaitSpec (*phases)(const Scenario& s, const model::Robot& robot,
                              const std::string& where);
  // The kind's physics checks, after "run completed" (checks.hpp).
  void (*checks)(const ScenarioRun& run, const model::Robot& robot, std::vector<Check>& out);
  bool gait() const { return simulation == Simulation::plan; }
};

const std::vector<KindInfo>& scenario_kinds();
const KindInfo& kind_info(ScenarioKind kind);
// The kind named NAME, nullptr for none.
const KindInfo* find_kind(const std::string& name);
// The kinds' names, "torso, flight, step, walk, jump, run, gait": all, those with a robot (not the
// free torso) or the gaits.
enum class Kinds { all, with_robot, gaits };
std::string kind_names(Kinds which = Kinds::all);

// A built-in scenario: its name, kind and what it sets apart from the kind's defaults, either
// in code (setup) or as its file, assets/scenarios/NAME.json compiled in (from_file).
struct BuiltinScenario {
  const char* name;
  ScenarioKind kind;
  void (*setup)(Scenario& s);  // nullptr: the kind's defaults (or the file's)
  bool from_file = false;
};
// The text of assets/scenarios/NAME.json as compiled in; nullptr for none.
const char* builtin_file_text(const std::string& name);
const std::vector<BuiltinScenario>& builtin_table();
// The built-ins' names, "torso, torso-offset, flight, step, walk, jump, run, …", or those of
// WHICH kinds.
std::string builtin_names(Kinds which = Kinds::all);

}  // namespace biped9::sim
