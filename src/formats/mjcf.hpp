// The robot as an MJCF model (MuJoCo's XML, docs/files.md "MJCF and URDF"): body_tree's bodies
// nested as MuJoCo bodies, the torso's joints the slides x, y and the hinge psi, each leg body's
// its hinge q1..q6 about z, so that MuJoCo's qpos and qvel are biped9's q and q̇; every body's
// inertial (CoM, mass, the moment about z; the out-of-plane moments, which the planar motion
// never uses, set equal to it); the toes as sites toe1, toe2; gravity along −y; the torso's
// length as the custom numeric torso_length. The capsules drawn along the links and the torso
// collide with nothing and weigh nothing.
#pragma once

#include <string>

#include "model/robot.hpp"

namespace biped9::formats {

std::string mjcf_of(const model::Robot& robot);

}  // namespace biped9::formats
