// The robot a tree of bodies read from an MJCF or a URDF describes (body_tree.hpp), or the
// refusal of what biped9's model cannot represent. The readers (mjcf_read, urdf_read) check
// what is their format's own (the planar root, hinges about +z, unrotated frames in the plane)
// and give the bodies in any order with the toes by name; here: the torso has exactly two
// children, each the first of a chain of three bodies, the last carrying a toe; leg j is the
// chain of the toe named toej. The torso is at the world's origin, each hip at the torso's; a
// thigh's and a shank's next joint, and its CoM, on −y of its frame, a foot's toe and CoM on +x (a
// link's axis, as body_tree writes them): a length is the distance to the next joint, com_fraction
// the CoM's along it. Masses, moments of inertia, lengths and gravity are positive.
#pragma once

#include <string>

#include "formats/body_tree.hpp"
#include "model/robot.hpp"

namespace biped9::formats {

// Throws InputError "FILE: WORD 'NAME': reason" (WORD: "body" in MJCF, "link" in URDF) or
// "FILE: site 'NAME': …" for a toe.
model::Robot robot_of_tree(const BodyTree& tree, const std::string& file, const std::string& word);

}  // namespace biped9::formats
