#include "formats/mjcf_read.hpp"

#include <cstring>

#include "formats/tree_robot.hpp"
#include "formats/xml_read.hpp"
#include "io/input_error.hpp"

namespace biped9::formats {
namespace {

using tinyxml2::XMLElement;

struct MjcfReader {
  const std::string& file;
  BodyTree tree;

  // A joint's attributes the model has no term for: each absent or zero.
  void plain_joint(const XMLElement& j) const {
    for (const char* a : {"armature", "damping", "stiffness", "frictionloss", "ref"})
      if (number(file, j, a, 0.0) != 0.0)
        fail_at(file, j, std::string(a) + ": biped9's joints have none");
    for (const char* a : {"limited", "range"})
      if (j.Attribute(a)) fail_at(file, j, std::string(a) + ": biped9's joints have no limits");
  }
  // A joint of TYPE about the unit vector AXIS ("1 0 0"), a hinge at its body's origin.
  void expect_joint(const XMLElement& j, const char* type, const char* axis) const {
    const char* t = j.Attribute("type");
    if (std::strcmp(t ? t : "hinge", type) != 0)
      fail_at(file, j, std::string("type must be ") + type + ", got " + (t ? t : "hinge"));
    const std::vector<double> a = numbers(file, j, "axis", {0.0, 0.0, 1.0});
    const model::Vector3 v(a[0], a[1], a[2]);
    const model::Vector3 want(axis[0] - '0', axis[2] - '0', axis[4] - '0');
    if (!(v.norm() > 0) || v / v.norm() != want)
      fail_at(file, j,
              std::string("axis must be ") + axis + " (the model's), got " + number_text(v.x()) +
                  " " + number_text(v.y()) + " " + number_text(v.z()));
    if (std::strcmp(type, "hinge") == 0 && plane_point(file, j, "pos") != model::Vector2::Zero())
      fail_at(file, j, "pos: the hinge must be at its body's origin");
    plain_joint(j);
  }
  void read_inertial(const XMLElement& body, TreeBody& b) const;
  void read_body(const XMLElement& e, int parent);
};

void MjcfReader::read_inertial(const XMLElement& body, TreeBody& b) const {
  const XMLElement* in = body.FirstChildElement("inertial");
  if (!in) fail_at(file, body, "has no <inertial> (biped9 reads masses from it, not from geoms)");
  for (const char* a : {"quat", "axisangle", "euler", "xyaxes", "zaxis"})
    if (in->Attribute(a)) fail_at(file, *in, std::string(a) + ": the inertia must not be rotated");
  b.com = plane_point(file, *in, "pos");
  b.mass = number(file, *in, "mass", 0.0);
  if (in->Attribute("fullinertia"))
    b.inertia = numbers(file, *in, "fullinertia", std::vector<double>(6, 0.0))[2];
  else
    b.inertia = numbers(file, *in, "diaginertia", {0.0, 0.0, 0.0})[2];
}

void MjcfReader::read_body(const XMLElement& e, int parent) {
  for (const char* a : {"quat", "axisangle", "euler", "xyaxes", "zaxis"})
    if (e.Attribute(a)) fail_at(file, e, std::string(a) + ": biped9's body frames are not rotated");
  if (e.FirstChildElement("freejoint")) fail_at(file, e, "a free joint: the root is planar");
  TreeBody b{e.Attribute("name") ? e.Attribute("name") : element_text(e),
             "",
             parent,
             plane_point(file, e, "pos"),
             model::Vector2::Zero(),
             model::Vector2::Zero(),
             0,
             0};
  std::vector<const XMLElement*> joints;
  for (const XMLElement* j = e.FirstChildElement("joint"); j; j = j->NextSiblingElement("joint"))
    joints.push_back(j);
  if (parent < 0 && joints.size() != 3)
    fail_at(file, e,
            "the torso's joints must be the slides x, y and the hinge psi, got " +
                std::to_string(joints.size()) + " joints");
  if (parent >= 0 && joints.size() != 1)
    fail_at(file, e,
            "a leg's body has one hinge, got " + std::to_string(joints.size()) + " joints");
  if (parent < 0) {
    expect_joint(*joints[0], "slide", "1 0 0");
    expect_joint(*joints[1], "slide", "0 1 0");
  }
  expect_joint(*joints.back(), "hinge", "0 0 1");
  b.joint = joints.back()->Attribute("name") ? joints.back()->Attribute("name") : "";
  read_inertial(e, b);
  tree.bodies.push_back(b);
  const int index = static_cast<int>(tree.bodies.size()) - 1;
  for (const XMLElement* s = e.FirstChildElement("site"); s; s = s->NextSiblingElement("site")) {
    const char* name = s->Attribute("name");
    if (name && (std::strcmp(name, "toe1") == 0 || std::strcmp(name, "toe2") == 0))
      tree.toes.push_back({name, index, plane_point(file, *s, "pos")});
  }
  for (const XMLElement* c = e.FirstChildElement("body"); c; c = c->NextSiblingElement("body"))
    read_body(*c, index);
}

}  // namespace

namespace {

// The settings outside <worldbody>: what would make MuJoCo read the bodies otherwise is refused;
// gravity and the torso's length.
void read_settings(const std::string& file, const XMLElement& root, BodyTree& tree) {
  if (const XMLElement* inc = root.FirstChildElement("include"))
    fail_at(file, *inc, "biped9 reads one file; put the included one in it");
  if (const XMLElement* c = root.FirstChildElement("compiler")) {
    const char* coordinate = c->Attribute("coordinate");
    if (coordinate && std::strcmp(coordinate, "local") != 0)
      fail_at(file, *c, "coordinate: biped9 reads local coordinates only");
    const char* from_geom = c->Attribute("inertiafromgeom");
    if (from_geom && std::strcmp(from_geom, "true") == 0)
      fail_at(file, *c, "inertiafromgeom: biped9 reads masses from <inertial>, not from geoms");
  }
  for (const XMLElement* d = root.FirstChildElement("default"); d;
       d = d->NextSiblingElement("default"))
    if (const XMLElement* j = d->FirstChildElement("joint"))
      fail_at(file, *j, "joint defaults: biped9 reads each joint as written");
  const XMLElement* option = root.FirstChildElement("option");
  const std::vector<double> g =
      option ? numbers(file, *option, "gravity", {0.0, 0.0, -9.81}) : std::vector{0.0, 0.0, -9.81};
  if (g[0] != 0.0 || g[2] != 0.0)
    throw InputError(file + ": <option gravity>: must point along -y (0 -g 0), got " +
                     number_text(g[0]) + " " + number_text(g[1]) + " " + number_text(g[2]));
  tree.gravity = -g[1];
  tree.torso_length = model::Robot::table2().torso.length;
  if (const XMLElement* custom = root.FirstChildElement("custom"))
    for (const XMLElement* n = custom->FirstChildElement("numeric"); n;
         n = n->NextSiblingElement("numeric"))
      if (const char* name = n->Attribute("name"); name && std::strcmp(name, "torso_length") == 0)
        tree.torso_length = number(file, *n, "data", 0.0);
}

}  // namespace

model::Robot load_mjcf(const std::string& file) {
  return mjcf_robot_text(read_text(file), file);
}

model::Robot mjcf_robot_text(const std::string& text, const std::string& file) {
  tinyxml2::XMLDocument doc;
  parse_xml(text, file, doc);
  const XMLElement* root = doc.RootElement();
  if (!root || std::strcmp(root->Name(), "mujoco") != 0)
    throw InputError(file + ": not MJCF (its root element is not <mujoco>)");
  MjcfReader reader{file, {}};
  read_settings(file, *root, reader.tree);
  const XMLElement* world = root->FirstChildElement("worldbody");
  const XMLElement* torso = world ? world->FirstChildElement("body") : nullptr;
  if (!torso) throw InputError(file + ": <worldbody> holds no body (the torso)");
  if (const XMLElement* other = torso->NextSiblingElement("body"))
    fail_at(file, *other, "a second body in <worldbody>: biped9's robot is one tree, the torso's");
  reader.read_body(*torso, -1);
  return robot_of_tree(reader.tree, file, "body");
}

}  // namespace biped9::formats
