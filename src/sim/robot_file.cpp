#include "sim/robot_file.hpp"

#include <filesystem>

#include "formats/mjcf_read.hpp"
#include "formats/urdf_read.hpp"
#include "io/json_fields.hpp"

namespace biped9::sim {
namespace {

const char* const kLinkNames[model::kNlinks] = {"thigh", "shank", "foot"};

model::Link read_link(const io::JsonFields& f) {
  model::Link link{f.positive("length"), f.positive("mass"), f.positive("inertia"),
                   f.number("com_fraction")};
  if (link.com_fraction < 0.0 || link.com_fraction > 1.0)
    f.fail("com_fraction", "must lie in [0, 1]");
  f.reject_unknown();
  return link;
}

model::Robot robot_of(const nlohmann::json& j, const std::string& file) {
  const io::JsonFields f(j, file, "");
  model::Robot robot;
  robot.gravity = f.positive("gravity");
  const io::JsonFields torso = f.child("torso");
  robot.torso.length = torso.positive("length");
  robot.torso.mass = torso.positive("mass");
  robot.torso.inertia = torso.positive("inertia");
  robot.torso.r_cv = torso.vector("com", 2);
  torso.reject_unknown();
  for (int leg = 0; leg < model::kNlegs; ++leg) {
    const io::JsonFields l = f.child(leg == 0 ? "leg1" : "leg2");
    for (int k = 0; k < model::kNlinks; ++k) robot.legs[leg][k] = read_link(l.child(kLinkNames[k]));
    l.reject_unknown();
  }
  f.reject_unknown();
  return robot;
}

}  // namespace

model::Robot load_robot(const std::string& file) {
  const std::string extension = std::filesystem::path(file).extension().string();
  if (extension == ".urdf") return formats::load_urdf(file);
  if (extension == ".xml" || extension == ".mjcf") return formats::load_mjcf(file);
  return robot_of(io::JsonFields::parse_file(file), file);
}

model::Robot load_robot_text(const std::string& text, const std::string& name) {
  return robot_of(io::JsonFields::parse_text(text, name), name);
}

std::vector<std::pair<std::string, double*>> robot_fields(model::Robot& robot) {
  std::vector<std::pair<std::string, double*>> out = {{"gravity", &robot.gravity},
                                                      {"torso.length", &robot.torso.length},
                                                      {"torso.mass", &robot.torso.mass},
                                                      {"torso.inertia", &robot.torso.inertia},
                                                      {"torso.com[0]", &robot.torso.r_cv.x()},
                                                      {"torso.com[1]", &robot.torso.r_cv.y()}};
  for (int leg = 0; leg < model::kNlegs; ++leg)
    for (int k = 0; k < model::kNlinks; ++k) {
      model::Link& link = robot.legs[leg][k];
      const std::string path = std::string(leg == 0 ? "leg1." : "leg2.") + kLinkNames[k] + ".";
      out.insert(out.end(), {{path + "length", &link.length},
                             {path + "mass", &link.mass},
                             {path + "inertia", &link.inertia},
                             {path + "com_fraction", &link.com_fraction}});
    }
  return out;
}

nlohmann::json robot_to_json(const model::Robot& robot) {
  nlohmann::json j;
  j["gravity"] = robot.gravity;
  j["torso"] = {{"length", robot.torso.length},
                {"mass", robot.torso.mass},
                {"inertia", robot.torso.inertia},
                {"com", {robot.torso.r_cv.x(), robot.torso.r_cv.y()}}};
  for (int leg = 0; leg < model::kNlegs; ++leg)
    for (int k = 0; k < model::kNlinks; ++k) {
      const model::Link& link = robot.legs[leg][k];
      j[leg == 0 ? "leg1" : "leg2"][kLinkNames[k]] = {{"length", link.length},
                                                      {"mass", link.mass},
                                                      {"inertia", link.inertia},
                                                      {"com_fraction", link.com_fraction}};
    }
  return j;
}

}  // namespace biped9::sim
