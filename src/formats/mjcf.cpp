#include "formats/mjcf.hpp"

#include "formats/body_tree.hpp"

namespace biped9::formats {
namespace {

// BODY and the bodies under it, indented by DEPTH levels.
void append_body(std::string& out, const BodyTree& tree, int body, int depth) {
  const TreeBody& b = tree.bodies[body];
  const std::string in(2 * depth, ' ');
  const std::string inertia = number_text(b.inertia);
  out += in + "<body name=\"" + b.name + "\" pos=\"" + vector_text(b.joint_at) + "\">\n";
  if (b.parent < 0)
    out += in + "  <joint name=\"x\" type=\"slide\" axis=\"1 0 0\"/>\n" + in +
           "  <joint name=\"y\" type=\"slide\" axis=\"0 1 0\"/>\n";
  out += in + "  <joint name=\"" + b.joint + "\" type=\"hinge\" axis=\"0 0 1\"/>\n";
  out += in + "  <inertial pos=\"" + vector_text(b.com) + "\" mass=\"" + number_text(b.mass) +
         "\" diaginertia=\"" + inertia + " " + inertia + " " + inertia + "\"/>\n";
  out += in + "  <geom name=\"" + b.name + "\" fromto=\"0 0 0 " + vector_text(b.tip) + "\"/>\n";
  for (const TreeSite& toe : tree.toes)
    if (toe.body == body)
      out += in + "  <site name=\"" + toe.name + "\" pos=\"" + vector_text(toe.at) + "\"/>\n";
  for (int child = 0; child < static_cast<int>(tree.bodies.size()); ++child)
    if (tree.bodies[child].parent == body) append_body(out, tree, child, depth + 1);
  out += in + "</body>\n";
}

}  // namespace

std::string mjcf_of(const model::Robot& robot) {
  const BodyTree tree = body_tree(robot);
  std::string out =
      "<!-- biped9's robot as MJCF (docs/files.md \"MJCF and URDF\"): qpos = q = (x, y, psi, "
      "q1..q6), SI units -->\n"
      "<mujoco model=\"biped9\">\n"
      "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
      "  <option gravity=\"0 " +
      number_text(-tree.gravity) +
      " 0\"/>\n"
      "  <custom>\n"
      "    <numeric name=\"torso_length\" data=\"" +
      number_text(tree.torso_length) +
      "\"/>\n"
      "  </custom>\n"
      "  <default>\n"
      "    <geom type=\"capsule\" size=\"0.02\" contype=\"0\" conaffinity=\"0\"/>\n"
      "  </default>\n"
      "  <worldbody>\n";
  append_body(out, tree, 0, 2);
  out += "  </worldbody>\n</mujoco>\n";
  return out;
}

}  // namespace biped9::formats
