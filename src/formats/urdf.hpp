// The robot as a URDF (docs/files.md "MJCF and URDF"). URDF has no planar joint about a moving
// axis of its own, so the planar root is a chain from the fixed link `base`: the prismatic joint
// x (along x of Σ0) to the massless link x_slider, the prismatic y to y_slider, the continuous
// joint psi (about z) to the torso; then each leg's continuous joints q1..q6 about z, in the
// order and sign of q (body_tree.hpp). Links carry their inertial (CoM, mass, the moment about
// z; the out-of-plane moments, unused by the planar motion, set equal to it) and no visual; the
// toes are the massless links toe1, toe2 on the fixed joints toe1_fixed, toe2_fixed. URDF has
// no gravity nor a torso length: biped9 writes them as the attributes of its own element
// <biped9 gravity="…" torso_length="…"/>, which URDF's readers skip. URDF requires limits on
// prismatic joints: ±1e6 m, with effort 0 (the root is not actuated) and velocity 1e6.
#pragma once

#include <string>

#include "model/robot.hpp"

namespace biped9::formats {

std::string urdf_of(const model::Robot& robot);

}  // namespace biped9::formats
