#include "formats/urdf.hpp"

#include "formats/body_tree.hpp"

namespace biped9::formats {
namespace {

const char* const kUnbounded = "lower=\"-1e6\" upper=\"1e6\" effort=\"0\" velocity=\"1e6\"";

void append_link(std::string& out, const std::string& name) {
  out += "  <link name=\"" + name + "\"/>\n";
}

void append_link(std::string& out, const TreeBody& b) {
  const std::string i = number_text(b.inertia);
  out += "  <link name=\"" + b.name + "\">\n    <inertial>\n      <origin xyz=\"" +
         vector_text(b.com) + "\" rpy=\"0 0 0\"/>\n      <mass value=\"" + number_text(b.mass) +
         "\"/>\n      <inertia ixx=\"" + i + "\" ixy=\"0\" ixz=\"0\" iyy=\"" + i +
         "\" iyz=\"0\" izz=\"" + i + "\"/>\n    </inertial>\n  </link>\n";
}

// A joint; TYPE's attributes after the name, EXTRA its elements after the axis.
void append_joint(std::string& out, const std::string& name, const std::string& type,
                  const std::string& parent, const std::string& child, const std::string& xyz,
                  const std::string& axis, const std::string& extra) {
  out += "  <joint name=\"" + name + "\" type=\"" + type + "\">\n    <parent link=\"" + parent +
         "\"/>\n    <child link=\"" + child + "\"/>\n    <origin xyz=\"" + xyz +
         "\" rpy=\"0 0 0\"/>\n";
  if (!axis.empty()) out += "    <axis xyz=\"" + axis + "\"/>\n";
  out += extra + "  </joint>\n";
}

}  // namespace

std::string urdf_of(const model::Robot& robot) {
  const BodyTree tree = body_tree(robot);
  std::string out =
      "<?xml version=\"1.0\"?>\n"
      "<!-- biped9's robot as URDF (docs/files.md \"MJCF and URDF\"): joints x, y, psi, q1..q6 in "
      "the order of q, SI units -->\n"
      "<robot name=\"biped9\">\n  <biped9 gravity=\"" +
      number_text(tree.gravity) + "\" torso_length=\"" + number_text(tree.torso_length) + "\"/>\n";
  const std::string limit = std::string("    <limit ") + kUnbounded + "/>\n";
  append_link(out, "base");
  append_link(out, "x_slider");
  append_link(out, "y_slider");
  append_joint(out, "x", "prismatic", "base", "x_slider", "0 0 0", "1 0 0", limit);
  append_joint(out, "y", "prismatic", "x_slider", "y_slider", "0 0 0", "0 1 0", limit);
  for (const TreeBody& b : tree.bodies) {
    append_link(out, b);
    const std::string parent = b.parent < 0 ? "y_slider" : tree.bodies[b.parent].name;
    append_joint(out, b.joint, "continuous", parent, b.name, vector_text(b.joint_at), "0 0 1", "");
  }
  for (const TreeSite& toe : tree.toes) {
    append_link(out, toe.name);
    append_joint(out, toe.name + "_fixed", "fixed", tree.bodies[toe.body].name, toe.name,
                 vector_text(toe.at), "", "");
  }
  out += "</robot>\n";
  return out;
}

}  // namespace biped9::formats
