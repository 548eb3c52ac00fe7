// A URDF file read as biped9's robot, by urdfdom (the subset `biped9 export` writes,
// docs/files.md "MJCF and URDF"); anything else refused naming the link or joint. The root, a
// massless fixed link, carries the planar root: the prismatic joint along x to a massless link,
// the prismatic along y to another, the continuous joint about z to the torso (each at the
// origin, unrotated; the prismatic joints' limits, which URDF requires, are not read); below the
// torso the continuous joints of two legs about +z, every origin unrotated and in z = 0; each
// moving link's inertial (its origin unrotated, the moment izz about z); the toes as massless
// links toe1, toe2 on fixed joints. Gravity and the torso's length from biped9's element
// <biped9 gravity="…" torso_length="…"/>, else 9.81 m/s² and 0.42 m (Table II's). Revolute
// joints (limits), mimic joints, damping and friction are refused.
#pragma once

#include <string>

#include "model/robot.hpp"

namespace biped9::formats {

// Throws InputError naming FILE and the link or joint.
model::Robot load_urdf(const std::string& file);
// The same from the URDF's TEXT, FILE naming it in messages (the fuzzers').
model::Robot urdf_robot_text(const std::string& text, const std::string& file);

}  // namespace biped9::formats
