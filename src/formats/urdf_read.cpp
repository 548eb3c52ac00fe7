#include "formats/urdf_read.hpp"

#include <map>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "formats/tree_robot.hpp"
#include "formats/xml_read.hpp"
#include "io/input_error.hpp"

namespace biped9::formats {
namespace {

struct UrdfReader {
  const std::string& file;
  BodyTree tree;

  [[noreturn]] void fail(const char* what, const std::string& name,
                         const std::string& reason) const {
    throw InputError(file + ": " + what + " '" + name + "': " + reason);
  }
  // POSE's position in the plane, POSE unrotated; NAME the element it belongs to.
  model::Vector2 plane(const urdf::Pose& pose, const char* what, const std::string& name) const {
    const urdf::Rotation& r = pose.rotation;
    if (r.x != 0.0 || r.y != 0.0 || r.z != 0.0 || r.w != 1.0)
      fail(what, name, "origin rpy must be 0 0 0 (biped9's frames are not rotated)");
    if (pose.position.z != 0.0)
      fail(what, name,
           "origin must lie in the plane z = 0, got z = " + number_text(pose.position.z));
    return {pose.position.x, pose.position.y};
  }
  void expect_joint(const urdf::Joint& j, int type, double ax, double ay, double az) const {
    const char* names[] = {"unknown",  "revolute", "continuous", "prismatic",
                           "floating", "planar",   "fixed"};
    if (j.type != type)
      fail("joint", j.name,
           std::string("must be ") + names[type] + ", got " + names[j.type] +
               (j.type == urdf::Joint::REVOLUTE ? " (biped9's joints have no limits)" : ""));
    if (type != urdf::Joint::FIXED && (j.axis.x != ax || j.axis.y != ay || j.axis.z != az))
      fail("joint", j.name,
           "axis must be " + number_text(ax) + " " + number_text(ay) + " " + number_text(az) +
               " (the model's)");
    if (j.mimic) fail("joint", j.name, "a mimic joint: biped9's joints are independent");
    if (j.dynamics && (j.dynamics->damping != 0.0 || j.dynamics->friction != 0.0))
      fail("joint", j.name, "damping and friction: biped9's joints have none");
  }
  // The one joint under LINK (a link of the planar root).
  const urdf::Joint& only_joint(const urdf::Link& link) const {
    if (link.inertial && link.inertial->mass != 0.0)
      fail("link", link.name, "a link of the planar root must be massless");
    if (link.child_joints.size() != 1)
      fail("link", link.name,
           "a link of the planar root carries one joint, got " +
               std::to_string(link.child_joints.size()));
    return *link.child_joints[0];
  }
  void read_link(const urdf::Link& link, const urdf::Joint& joint, int parent);
};

void UrdfReader::read_link(const urdf::Link& link, const urdf::Joint& joint, int parent) {
  if (!link.inertial) fail("link", link.name, "has no <inertial>");
  const urdf::Inertial& in = *link.inertial;
  TreeBody b{link.name,
             joint.name,
             parent,
             parent < 0 ? model::Vector2::Zero()
                        : plane(joint.parent_to_joint_origin_transform, "joint", joint.name),
             plane(in.origin, "link", link.name),
             model::Vector2::Zero(),
             in.mass,
             in.izz};
  tree.bodies.push_back(b);
  const int index = static_cast<int>(tree.bodies.size()) - 1;
  for (const urdf::JointSharedPtr& j : link.child_joints) {
    const urdf::LinkSharedPtr child = link.child_links.at(&j - link.child_joints.data());
    if (j->type == urdf::Joint::FIXED) {
      const bool toe = child->name == "toe1" || child->name == "toe2";
      if (!toe || (child->inertial && child->inertial->mass != 0.0) || !child->child_joints.empty())
        fail("link", child->name,
             "on a fixed joint: biped9 reads only the massless toes toe1, toe2 so");
      expect_joint(*j, urdf::Joint::FIXED, 0, 0, 0);
      tree.toes.push_back(
          {child->name, index, plane(j->parent_to_joint_origin_transform, "joint", j->name)});
      continue;
    }
    expect_joint(*j, urdf::Joint::CONTINUOUS, 0, 0, 1);
    read_link(*child, *j, index);
  }
}

// The joints' parent → child graph must be a forest before urdfdom links it: urdfdom holds a
// link's children by shared_ptr, so a link its own ancestor (its own child, or any cycle) is
// never freed, on its error paths too, where no model is left to release it.
void refuse_cycles(const tinyxml2::XMLElement& robot, const UrdfReader& reader) {
  std::map<std::string, std::string> parent_of;  // child link → parent link
  for (const tinyxml2::XMLElement* j = robot.FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    const tinyxml2::XMLElement* p = j->FirstChildElement("parent");
    const tinyxml2::XMLElement* c = j->FirstChildElement("child");
    const char* parent = p ? p->Attribute("link") : nullptr;
    const char* child = c ? c->Attribute("link") : nullptr;
    if (!parent || !child) continue;  // urdfdom's to refuse
    const char* name = j->Attribute("name") ? j->Attribute("name") : "";
    if (!parent_of.emplace(child, parent).second)
      reader.fail("link", child, "is the child of more than one joint");
    // The joints before it form a forest, so a cycle through it meets the child above its parent.
    for (std::string up = parent;; up = parent_of.at(up)) {
      if (up == child)
        reader.fail("joint", name, "makes link '" + std::string(child) + "' its own ancestor");
      if (!parent_of.contains(up)) break;
    }
  }
}

// Gravity and the torso's length from <biped9>, else Table II's; the joints' graph a forest.
void read_biped9_element(const std::string& text, const std::string& file, UrdfReader& reader) {
  BodyTree& tree = reader.tree;
  tinyxml2::XMLDocument doc;
  parse_xml(text, file, doc);
  tree.gravity = model::Robot::table2().gravity;
  tree.torso_length = model::Robot::table2().torso.length;
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (const tinyxml2::XMLElement* e = root ? root->FirstChildElement("biped9") : nullptr) {
    tree.gravity = number(file, *e, "gravity", model::Robot::table2().gravity);
    tree.torso_length = number(file, *e, "torso_length", model::Robot::table2().torso.length);
  }
  if (root) refuse_cycles(*root, reader);
}

// urdfdom links its links to their children by shared_ptr, so a link given as its own child, or
// any cycle, is never freed: the links' pointers are dropped when the reader is done with them.
struct LinksReleased {
  const urdf::ModelInterfaceSharedPtr& model;
  ~LinksReleased() {
    if (!model) return;
    for (const auto& [name, link] : model->links_) {
      link->child_links.clear();
      link->child_joints.clear();
      link->parent_joint.reset();
    }
  }
};

}  // namespace

model::Robot load_urdf(const std::string& file) {
  return urdf_robot_text(read_text(file), file);
}

model::Robot urdf_robot_text(const std::string& text, const std::string& file) {
  UrdfReader reader{file, {}};
  read_biped9_element(text, file, reader);
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);  // errors: ours, one line
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text);
  const LinksReleased released{model};
  if (!model || !model->getRoot())
    throw InputError(file + ": urdfdom refuses it as a URDF (check_urdf " + file + " says why)");
  const urdf::Link& root = *model->getRoot();
  const urdf::Joint& x = reader.only_joint(root);
  reader.expect_joint(x, urdf::Joint::PRISMATIC, 1, 0, 0);
  const urdf::Link& x_link = *root.child_links.at(0);
  const urdf::Joint& y = reader.only_joint(x_link);
  reader.expect_joint(y, urdf::Joint::PRISMATIC, 0, 1, 0);
  const urdf::Link& y_link = *x_link.child_links.at(0);
  const urdf::Joint& psi = reader.only_joint(y_link);
  reader.expect_joint(psi, urdf::Joint::CONTINUOUS, 0, 0, 1);
  for (const urdf::Joint* j : {&x, &y, &psi})
    if (reader.plane(j->parent_to_joint_origin_transform, "joint", j->name) !=
        model::Vector2::Zero())
      reader.fail("joint", j->name, "a joint of the planar root must be at the origin");
  reader.read_link(*y_link.child_links.at(0), psi, -1);
  return robot_of_tree(reader.tree, file, "link");
}

}  // namespace biped9::formats
