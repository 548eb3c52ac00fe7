#include "formats/body_tree.hpp"

#include <charconv>

namespace biped9::formats {
namespace {

const char* const kLinkNames[model::kNlinks] = {"thigh", "shank", "foot"};

// The unit vector of a link in its own frame at q = 0: thigh and shank down, the foot forward.
model::Vector2 link_axis(int k) {
  return k == 2 ? model::Vector2(1.0, 0.0) : model::Vector2(0.0, -1.0);
}

// STEM followed by N: "thigh1", "q4", "toe2".
std::string numbered(const char* stem, int n) {
  return std::string(stem).append(std::to_string(n));
}

}  // namespace

BodyTree body_tree(const model::Robot& robot) {
  BodyTree tree;
  tree.gravity = robot.gravity;
  tree.torso_length = robot.torso.length;
  const model::Torso& t = robot.torso;
  tree.bodies.push_back({"torso", "psi", -1, model::Vector2::Zero(), t.r_cv,
                         model::Vector2(0.0, t.length), t.mass, t.inertia});
  for (int leg = 0; leg < model::kNlegs; ++leg) {
    int parent = 0;
    model::Vector2 joint_at = model::Vector2::Zero();  // the hip, Σ_v's origin
    for (int k = 0; k < model::kNlinks; ++k) {
      const model::Link& link = robot.legs[leg][k];
      const model::Vector2 axis = link_axis(k);
      tree.bodies.push_back({numbered(kLinkNames[k], leg + 1), numbered("q", 3 * leg + k + 1),
                             parent, joint_at, link.com_fraction * link.length * axis,
                             link.length * axis, link.mass, link.inertia});
      parent = static_cast<int>(tree.bodies.size()) - 1;
      joint_at = tree.bodies.back().tip;
    }
    tree.toes.push_back({numbered("toe", leg + 1), parent, tree.bodies.back().tip});
  }
  return tree;
}

std::string number_text(double x) {
  if (x == 0.0) return "0";  // and −0
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, x).ptr;
  return std::string(text, end);
}

std::string vector_text(const model::Vector2& v) {
  return number_text(v.x()) + " " + number_text(v.y()) + " 0";
}

}  // namespace biped9::formats
