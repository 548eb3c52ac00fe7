// Robot parameter files (assets/robots/*.json), the format of docs/files.md "Robot files", and
// robots in MJCF or URDF (src/formats).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/robot.hpp"

namespace biped9::sim {

// Loads and validates FILE, by its extension a URDF (.urdf), an MJCF (.xml, .mjcf: MuJoCo's)
// or else a JSON robot file (src/formats; docs/files.md); throws InputError naming the file,
// the field or element and the reason.
model::Robot load_robot(const std::string& file);
// The same for the text of a robot file; NAME stands for the file in messages.
model::Robot load_robot_text(const std::string& text, const std::string& name);
// Every number of a robot by its path in a robot file ("gravity", "torso.com[1]",
// "leg2.shank.mass", …), in the file's order.
std::vector<std::pair<std::string, double*>> robot_fields(model::Robot& robot);
// The robot's parameters as the same JSON a file holds.
nlohmann::json robot_to_json(const model::Robot& robot);

}  // namespace biped9::sim
