// Gait files (docs/files.md "Gait files"): the "phases" of a scenario of kind gait read into a
// GaitSpec (gait_phases.hpp), and any gait scenario written as such a file.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "model/robot.hpp"

namespace biped9::io {
class JsonFields;
}

namespace biped9::sim {

struct Scenario;

// At most this many phases in a file (a 1000-step walk has 2000).
constexpr std::size_t kMaxPhases = 10000;
// Positions (toes, hip and CoM targets) within ± kMaxCoordinate m, speeds within ± kMaxSpeed
// m/s, the torso angle within ± kMaxTorsoAngle rad.
constexpr double kMaxCoordinate = 1000.0, kMaxSpeed = 100.0, kMaxTorsoAngle = 1.0;

// The file's "phases" into s.gait; InputError("FILE: phases[i].field: reason") for a bad one.
void read_gait_phases(const io::JsonFields& f, Scenario& s);

// The gait scenario S as a gait file (kind gait, its phases from its kind's generator, its
// settings, ground and pushes), which runs to the same bytes as S; InputError for a scenario
// that is not a gait.
nlohmann::ordered_json gait_file_json(const Scenario& s, const model::Robot& robot);

}  // namespace biped9::sim
