// The robot as the tree of rigid bodies that MJCF and URDF describe (docs/files.md "MJCF and
// URDF"): the torso on a planar root (slides along x and y of Σ0, then the hinge ψ_v about z, at
// the hip), and per leg the chain thigh → shank → foot, each body hinged about z at its proximal
// joint, the joint angle relative to the body before (q1..q6 in their order and sign, as q).
// Every body's frame turns with its joint, and at q = 0 it is Σ_v's: a thigh or shank points
// along −y of its frame, a foot along +x (docs/CONVENTIONS.md "Leg geometry", φ_foot = … + π/2).
#pragma once

#include <string>
#include <vector>

#include "model/robot.hpp"

namespace biped9::formats {

struct TreeBody {
  std::string name;         // torso, thigh1, shank1, foot1, thigh2, shank2, foot2
  std::string joint;        // its hinge: psi (the torso's, after the slides x, y), q1..q6
  int parent;               // index in BodyTree::bodies; −1 for the torso (the planar root)
  model::Vector2 joint_at;  // the joint (the body's origin) in the parent's frame, m
  model::Vector2 com;       // the CoM in the body's frame, m
  model::Vector2 tip;       // the distal end in its frame (torso: its top; foot: the toe), m; drawn
  double mass;              // kg
  double inertia;           // about the CoM, around z, kg·m²
};

struct TreeSite {
  std::string name;   // toe1, toe2
  int body;           // index in BodyTree::bodies
  model::Vector2 at;  // in the body's frame, m
};

struct BodyTree {
  std::vector<TreeBody> bodies;  // the torso first, every body after its parent
  std::vector<TreeSite> toes;
  double gravity;       // m/s², along −y of Σ0
  double torso_length;  // L_h, m (it only sets the torso drawn)
};

// The robot's tree: the torso, then leg 1's chain, then leg 2's (the order of q).
BodyTree body_tree(const model::Robot& robot);

// The shortest decimal text that reads back as X exactly (std::to_chars), for the files' numbers.
std::string number_text(double x);
// "X Y 0": a plane vector as the files' 3-vector.
std::string vector_text(const model::Vector2& v);

}  // namespace biped9::formats
