#include "formats/tree_robot.hpp"

#include <array>
#include <cmath>

#include "io/input_error.hpp"

namespace biped9::formats {
namespace {

struct Reader {
  const BodyTree& tree;
  const std::string& file;
  const std::string& word;

  [[noreturn]] void fail(const std::string& body, const std::string& reason) const {
    throw InputError(file + ": " + word + " '" + body + "': " + reason);
  }
  std::vector<int> children(int body) const {
    std::vector<int> out;
    for (int i = 0; i < static_cast<int>(tree.bodies.size()); ++i)
      if (tree.bodies[i].parent == body) out.push_back(i);
    return out;
  }
  void positive(const TreeBody& b) const {
    if (!(b.mass > 0)) fail(b.name, "mass must be positive, got " + number_text(b.mass));
    if (!(b.inertia > 0))
      fail(b.name, "the moment of inertia about z must be positive, got " + number_text(b.inertia));
  }
};

// "(x, y)" for messages.
std::string point_text(const model::Vector2& p) {
  std::string out = "(";
  return out.append(number_text(p.x())).append(", ").append(number_text(p.y())).append(")");
}

// The CoM's fraction of a link's length from its distance DISTANCE from the joint: of the
// doubles next to DISTANCE / LENGTH whose product with LENGTH is DISTANCE (what the model and
// the files compute, `com_fraction · length`), the one with the shortest decimal text, so that
// the fraction a robot file wrote (0.45, not 0.45000000000000001) comes back as it was, and
// whatever comes back puts the CoM at the same double. Without such a neighbour: the quotient.
double fraction_of(double distance, double length) {
  constexpr int kNeighbours =
      4;  // ulps either side; the fraction written is within 1 of the quotient
  const double quotient = distance / length;
  double best = quotient;
  std::size_t best_size = 0;
  double c = quotient;
  for (int i = 0; i < kNeighbours; ++i) c = std::nextafter(c, -1.0);
  for (int i = 0; i <= 2 * kNeighbours; ++i, c = std::nextafter(c, 2.0))
    if (c * length == distance && (best_size == 0 || number_text(c).size() < best_size)) {
      best = c;
      best_size = number_text(c).size();
    }
  return best;
}

// Link K of a chain: its length from WHERE, the next joint (or the toe) in its frame, and its CoM.
model::Link read_link(const Reader& r, const TreeBody& b, int k, const model::Vector2& next,
                      const std::string& next_name) {
  const bool foot = k == model::kNlinks - 1;
  // Along the link's axis: −y of its frame for a thigh or shank, +x for a foot.
  const auto along = [foot](const model::Vector2& p) { return foot ? p.x() : -p.y(); };
  const auto across = [foot](const model::Vector2& p) { return foot ? p.y() : p.x(); };
  const char* axis = foot ? "+x" : "-y";
  if (across(next) != 0.0 || !(along(next) > 0))
    r.fail(b.name, next_name + " at " + point_text(next) + " is not on the link's axis (" + axis +
                       " of its frame)");
  const double length = along(next);
  if (across(b.com) != 0.0 || along(b.com) < 0.0 || along(b.com) > length)
    r.fail(b.name, "the centre of mass " + point_text(b.com) +
                       " is off the link's axis (between its joint and " + next_name + ", " + axis +
                       " of its frame)");
  r.positive(b);
  return {length, b.mass, b.inertia, fraction_of(along(b.com), length)};
}

// The chain from the hip at BODY: its three links, into the leg its toe names.
void read_chain(const Reader& r, int body, model::Robot& robot) {
  if (r.tree.bodies[body].joint_at != model::Vector2::Zero())
    r.fail(r.tree.bodies[body].name, "the hip joint must be at the torso's origin, got " +
                                         point_text(r.tree.bodies[body].joint_at));
  std::array<int, model::kNlinks> chain{body, -1, -1};
  for (int k = 0; k < model::kNlinks; ++k) {
    const std::vector<int> next = r.children(chain[k]);
    const bool last = k == model::kNlinks - 1;
    if (next.size() > (last ? 0u : 1u))
      r.fail(r.tree.bodies[next.back()].name,
             "a fourth link or a branch: biped9's legs are chains of three links (thigh, shank, "
             "foot)");
    if (!last && next.empty())
      r.fail(r.tree.bodies[chain[k]].name,
             "a leg ends after " + std::to_string(k + 1) + " links: biped9's legs have three");
    if (!last) chain[k + 1] = next[0];
  }
  int leg = -1;
  const TreeSite* toe = nullptr;
  for (const TreeSite& s : r.tree.toes)
    if (s.body == chain.back()) {
      leg = s.name == "toe1" ? 0 : 1;
      toe = &s;
    }
  if (!toe) r.fail(r.tree.bodies[chain.back()].name, "the foot carries no toe (toe1 or toe2)");
  for (int k = 0; k < model::kNlinks; ++k) {
    const bool last = k == model::kNlinks - 1;
    const model::Vector2 next = last ? toe->at : r.tree.bodies[chain[k + 1]].joint_at;
    const std::string next_name =
        last ? toe->name : "the joint of '" + r.tree.bodies[chain[k + 1]].name + "'";
    robot.legs[leg][k] = read_link(r, r.tree.bodies[chain[k]], k, next, next_name);
  }
}

}  // namespace

model::Robot robot_of_tree(const BodyTree& tree, const std::string& file, const std::string& word) {
  const Reader r{tree, file, word};
  const TreeBody& torso = tree.bodies.at(0);
  const std::vector<int> legs = r.children(0);
  if (legs.size() != model::kNlegs)
    r.fail(torso.name, "carries " + std::to_string(legs.size()) +
                           " legs: biped9's torso carries two chains of three links");
  for (const char* name : {"toe1", "toe2"}) {
    int count = 0;
    for (const TreeSite& s : tree.toes) count += s.name == name;
    if (count != 1)
      throw InputError(file + ": " + (count ? "two toes named " : "no toe named ") + name);
  }
  if (torso.joint_at != model::Vector2::Zero())
    r.fail(torso.name,
           "must be at the world's origin (the planar root's slides are x_v, y_v), got " +
               point_text(torso.joint_at));
  model::Robot robot;
  if (!(tree.gravity > 0))
    throw InputError(file + ": gravity must point along -y, got " + number_text(-tree.gravity) +
                     " m/s^2 along y");
  robot.gravity = tree.gravity;
  r.positive(torso);
  if (!(tree.torso_length > 0))
    throw InputError(file + ": torso_length must be positive, got " +
                     number_text(tree.torso_length));
  robot.torso = {tree.torso_length, torso.mass, torso.inertia, torso.com};
  for (const int hip : legs) read_chain(r, hip, robot);
  return robot;
}

}  // namespace biped9::formats
