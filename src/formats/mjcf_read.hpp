// An MJCF file (MuJoCo's XML) read as biped9's robot: the subset `biped9 export` writes and
// docs/files.md "MJCF and URDF" describes, anything else refused naming the element. In
// <worldbody> one body, the torso, whose joints are the slides along x and y and the hinge
// about z at its origin; below it the bodies of two legs, each with one hinge about +z at its
// origin, no body rotated (quat, euler, axisangle, xyaxes, zaxis), every position in z = 0;
// each body's <inertial> (pos, mass, diaginertia or fullinertia: the moment about z); the sites
// toe1, toe2; <option gravity="0 -g 0"/>; the custom numeric torso_length (else 0.42 m, Table
// II's). Joints with what the model does not have (limits, range, armature, damping,
// stiffness, friction loss, a reference angle) are refused, and so are <include>, joint
// defaults, global coordinates and inertias from geoms.
#pragma once

#include <string>

#include "model/robot.hpp"

namespace biped9::formats {

// Throws InputError naming FILE and the element.
model::Robot load_mjcf(const std::string& file);
// The same from the MJCF's TEXT, FILE naming it in messages (the fuzzers').
model::Robot mjcf_robot_text(const std::string& text, const std::string& file);

}  // namespace biped9::formats
