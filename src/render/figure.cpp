// The frame's geometry comes from the model alone: model::forward_kinematics gives the
// joints (hip, knee, ankle, toe of each leg, (18)–(20)), the torso's top is the hip plus
// R(ψ_v) (0, L_h), and model::compute_energetics the centre of mass. The contact wrench
// (f_x, f_y, n) of a toe acts at its centre of pressure p_x = toe_x + n / f_y on the ground
// (docs/CONVENTIONS.md "Contact") and is drawn there as an arrow of 0.55 m per body weight. A
// push f on the torso's CoM c (forward kinematics' torso_cm) is an arrow from c − (kPushScale /
// (M g)) f to c.
#include "render/figure.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "model/energy.hpp"
#include "model/kinematics.hpp"
#include "render/ticks.hpp"

namespace biped9::render {
namespace {

constexpr double kForceScale = 0.55;  // arrow length per body weight, m

// The figure in Σ0, m.
struct Pose {
  model::Vector2 hip, torso_top, com, torso_cm;
  std::array<std::array<model::Vector2, 4>, 2> legs;  // hip, knee, ankle, toe of each leg
};

Pose pose_of(const model::Robot& robot, const model::VectorQ& q) {
  model::Data data;
  data.q = q;
  model::forward_kinematics(robot, data);
  Pose pose;
  pose.hip = data.leg[0].r_joint[0];
  pose.torso_top = pose.hip + data.R0v * model::Vector2(0, robot.torso.length);
  pose.com = model::compute_energetics(robot, data).com;
  pose.torso_cm = data.torso_cm;
  for (int leg = 0; leg < 2; ++leg) pose.legs[leg] = data.leg[leg].r_joint;
  return pose;
}

// The unit of text sizes and of the labels' layout: height / 720 pixels (u), but not below 3/4,
// so that small images keep legible text.
float text_scale(float u) {
  return std::max(u, 0.75f);
}

// Line widths of the links, in units of height / 720 pixels.
constexpr float kTorsoWidth = 24, kLegWidth = 15, kFootWidth = 11;

void draw_links(Painter& p, const Camera& cam, const Pose& pose, int leg, float u, Color color) {
  const auto& j = pose.legs[leg];
  p.segment(cam.to_pixels(j[0]), cam.to_pixels(j[1]), kLegWidth * u, color);
  p.segment(cam.to_pixels(j[1]), cam.to_pixels(j[2]), kLegWidth * u, color);
  p.segment(cam.to_pixels(j[2]), cam.to_pixels(j[3]), kFootWidth * u, color);
}

void draw_joint(Painter& p, Vec2 at, float radius, float u, Color outline) {
  p.disc(at, radius, kJointColor);
  p.ring(at, radius, 2 * u, outline);
}

void draw_leg(Painter& p, const Camera& cam, const Pose& pose, int leg, float u) {
  const Color color = kLegColors[leg];
  draw_links(p, cam, pose, leg, u, color);
  for (int k = 1; k <= 2; ++k)
    draw_joint(p, cam.to_pixels(pose.legs[leg][k]), 4.5f * u, u, color.darker(0.35f));
  p.disc(cam.to_pixels(pose.legs[leg][3]), 3.5f * u, color.darker(0.45f));
}

// The centre-of-mass symbol: a disc with two opposite black quarters.
void draw_com_symbol(Painter& p, Vec2 at, float radius, float u) {
  p.disc(at, radius, kJointColor);
  constexpr int kSteps = 8;  // triangles per quarter
  for (const double start : {0.0, std::numbers::pi}) {
    for (int k = 0; k < kSteps; ++k) {
      const double a0 = start + 0.5 * std::numbers::pi * k / kSteps;
      const double a1 = start + 0.5 * std::numbers::pi * (k + 1) / kSteps;
      p.triangle(at, at + radius * Vec2(std::cos(a0), std::sin(a0)),
                 at + radius * Vec2(std::cos(a1), std::sin(a1)), kInkColor);
    }
  }
  p.ring(at, radius, 2 * u, kInkColor);
}

// The profile's corners from the image's left edge to its right, Σ0.
std::vector<model::Vector2> visible_profile(const Camera& cam, const sim::Ground& ground) {
  const double half_span = 0.5 * cam.width / cam.pixels_per_m;
  return ground.profile(cam.center_x - half_span, cam.center_x + half_span);
}

// The ground filled below its profile: a background fill below the lowest visible corner, the
// rest as the trapezoids between the profile and that row; the profile drawn as a line.
void draw_ground(Painter& p, const Camera& cam, const sim::Ground& ground, int height, float u) {
  const float width = static_cast<float>(cam.width);
  std::vector<Vec2> profile;
  float low = 0;
  for (const model::Vector2& q : visible_profile(cam, ground)) {
    profile.push_back(cam.to_pixels(q));
    low = std::max(low, profile.back().y());
  }
  low = std::min(low, static_cast<float>(height));
  p.fill_background({0, low, width, height - low}, kGroundFill);
  const float below = low + 1;  // overlapping the fill's whole pixels
  for (std::size_t i = 1; i < profile.size(); ++i) {
    const Vec2 a = profile[i - 1], b = profile[i];
    if (a.x() == b.x() || (a.y() >= low && b.y() >= low)) continue;  // a riser, or on the fill
    p.triangle(a, b, {b.x(), below}, kGroundFill);
    p.triangle(a, {b.x(), below}, {a.x(), below}, kGroundFill);
  }

  // A tick every 0.5 m down from the surface, longer at whole metres, labelled where the label
  // fits.
  const double half_span = 0.5 * cam.width / cam.pixels_per_m;
  const float ut = text_scale(u);
  const TextStyle label{static_cast<int>(std::lround(14 * ut)), kMutedColor, HAlign::center,
                        VAlign::top};
  // Counted by an integer: far from the origin (a diverged run) k + 1 may round back to k.
  const double k0 = std::ceil(2 * (cam.center_x - half_span));
  const double ticks =
      std::min(std::floor(2 * (cam.center_x + half_span)) - k0 + 1, std::ceil(4 * half_span) + 1);
  for (int i = 0; i < ticks; ++i) {
    const double k = k0 + i;
    const double x = 0.5 * k;
    const Vec2 top = cam.to_pixels({x, ground.height(x)});
    const bool metre = std::fmod(k, 2.0) == 0;
    p.rect({top.x() - 0.75f * u, top.y(), 1.5f * u, (metre ? 14 : 9) * u}, kGroundLine);
    const std::string text = format_tick(x, 0.5) + " m";
    const float half_text = 0.5f * p.font().width(text, label.size_px);
    if (top.x() - half_text >= 0 && top.x() + half_text <= width)  // whole labels only
      p.text(top + Vec2(0, 8 * u + 10 * ut), text, label);
  }
  for (std::size_t i = 1; i < profile.size(); ++i) {
    const Vec2 a = profile[i - 1], b = profile[i];
    if (a.y() == b.y())
      p.rect({a.x(), a.y() - 1.25f * u, b.x() - a.x(), 2.5f * u}, kGroundLine);
    else
      p.segment(a, b, 2.5f * u, kGroundLine);
  }
}

// The toe wrench at its centre of pressure toe + (n / f_n) t on the ground under the toe.
void draw_wrench(Painter& p, const Camera& cam, const sim::Ground& ground, const Pose& pose,
                 int leg, const Wrench& w, double weight, float u) {
  const model::Vector2 toe = pose.legs[leg][3], f(w.fx, w.fy);
  const sim::GroundSegment seg = ground.segment_under(toe.x());
  const double fn = seg.normal().dot(f);
  if (!(fn > 0)) return;  // no centre of pressure without a normal force
  const model::Vector2 cop(toe.x() + (w.n / fn) * seg.tangent().x(),
                           ground.height(toe.x()) + (w.n / fn) * seg.tangent().y());
  const double k = kForceScale / weight;  // m per N
  const Vec2 from = cam.to_pixels(cop);
  const Vec2 to = cam.to_pixels(cop + k * f);
  const Color color = kLegColors[leg].darker(0.3f);
  p.arrow(from, to, 5 * u, 18 * u, color);
  p.disc(from, 4.5f * u, color);
  const std::string magnitude = format_fixed(std::hypot(w.fx, w.fy), 0) + " N";
  p.text(to + Vec2(10 * u, 0), magnitude,
         {static_cast<int>(std::lround(15 * text_scale(u))), color, HAlign::left, VAlign::middle});
}

// The push on the torso's CoM: an arrow ending there, its magnitude beside its tail.
void draw_push(Painter& p, const Camera& cam, const Pose& pose, const model::Vector2& f,
               double weight, float u) {
  if (f.x() == 0 && f.y() == 0) return;
  const Vec2 tail = cam.to_pixels(pose.torso_cm - (kPushScale / weight) * f);
  p.arrow(tail, cam.to_pixels(pose.torso_cm), 5 * u, 18 * u, kPushColor);
  const bool leftward = f.x() > 0;  // the label outside the arrow, beyond its tail
  p.text(tail + Vec2(leftward ? -10 * u : 10 * u, 0), format_fixed(f.norm(), 0) + " N push",
         {static_cast<int>(std::lround(15 * text_scale(u))), kPushColor,
          leftward ? HAlign::right : HAlign::left, VAlign::middle});
}

void draw_ghost(Painter& p, const Camera& cam, const Pose& pose, float u) {
  p.begin_single_coverage();
  p.segment(cam.to_pixels(pose.hip), cam.to_pixels(pose.torso_top), kTorsoWidth * u, kGhostColor);
  for (int leg = 0; leg < 2; ++leg) draw_links(p, cam, pose, leg, u, kGhostColor);
  p.end_single_coverage();
}

// Time and phase at the top left, the legend at the top right; sized by text_scale.
void draw_labels(Painter& p, const FrameInput& in, int width, float u_image) {
  const float u = text_scale(u_image);
  const auto px = [u](float size) { return static_cast<int>(std::lround(size * u)); };
  p.text({28 * u, 26 * u}, "t = " + format_fixed(in.point.t, 3) + " s",
         {px(30), kInkColor, HAlign::left, VAlign::top});
  if (in.point.phase)
    p.text({28 * u, 66 * u}, phase_label(*in.point.phase),
           {px(20), kMutedColor, HAlign::left, VAlign::top});

  struct Entry {
    std::string text;
    int kind;  // 0 link of the colour, 1 CoM, 2 force arrow
    Color color;
  };
  std::vector<Entry> entries = {
      {"leg 1", 0, kLegColors[0]}, {"leg 2", 0, kLegColors[1]}, {"centre of mass", 1, kInkColor}};
  if (in.point.wrench) entries.push_back({"contact force", 2, kInkColor});
  if (in.ghost) entries.push_back({in.ghost_label, 0, kGhostColor});
  // The push's entry last: its row comes and goes with the push, the others stay.
  const Entry push_entry{"push on the torso", 2, kPushColor};
  const bool pushed = in.point.push && (in.point.push->x() != 0 || in.point.push->y() != 0);
  const TextStyle style{px(17), kInkColor, HAlign::left, VAlign::middle};
  // Sized for every entry the animation shows, the push's included.
  float text_width = in.legend_push || pushed ? p.font().width(push_entry.text, style.size_px) : 0;
  for (const Entry& e : entries)
    text_width = std::max(text_width, p.font().width(e.text, style.size_px));
  if (pushed) entries.push_back(push_entry);
  const float x = width - 28 * u - text_width - 40 * u;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Entry& e = entries[i];
    const float y = 40 * u + 28 * u * static_cast<float>(i);
    if (e.kind == 0) p.segment({x + 4 * u, y}, {x + 26 * u, y}, 8 * u, e.color);
    if (e.kind == 1) draw_com_symbol(p, {x + 15 * u, y}, 7 * u, u);
    if (e.kind == 2) p.arrow({x, y}, {x + 30 * u, y}, 4 * u, 12 * u, e.color);
    p.text({x + 40 * u, y}, e.text, style);
  }
}

}  // namespace

Camera follow_camera(int width, int height, double hip_x, const sim::Ground& ground) {
  return Camera{hip_x, 0.82 * height, height / 2.2, width,
                ground.mean_height(hip_x - 1.0, hip_x + 1.0)};
}

std::vector<Footprint> footprints(const model::Robot& robot, const Trajectory& trajectory) {
  std::vector<Footprint> out;
  for (const Stance& s : trajectory.stances()) {
    const Pose pose = pose_of(robot, s.q_begin);
    out.push_back({s.leg, s.t_begin, pose.legs[s.leg][2], pose.legs[s.leg][3]});
  }
  return out;
}

void draw_frame(Painter& p, int width, int height, const FrameInput& in) {
  const float u = static_cast<float>(height) / 720.0f;
  static const sim::Ground flat;
  const sim::Ground& ground = in.ground ? *in.ground : flat;
  const Pose pose = pose_of(*in.robot, in.point.q);
  const Camera cam = follow_camera(width, height, pose.hip.x(), ground);

  draw_ground(p, cam, ground, height, u);
  if (in.footprints)
    for (const Footprint& f : *in.footprints)
      if (f.t <= in.point.t) {
        const Vec2 down(0, 6 * u);  // just under the surface
        p.segment(cam.to_pixels({f.heel.x(), ground.height(f.heel.x())}) + down,
                  cam.to_pixels({f.toe.x(), ground.height(f.toe.x())}) + down, 7 * u,
                  kLegColors[f.leg].with_alpha(0.4f));
      }

  // The centre of mass's ground projection, a dashed plumb line, behind the figure.
  const Vec2 com = cam.to_pixels(pose.com),
             foot = cam.to_pixels({pose.com.x(), ground.height(pose.com.x())});
  // From the image's top at most: a CoM far above it (a diverged run) would take forever.
  for (float y = std::max(com.y(), -14 * u); y < foot.y(); y += 14 * u)
    p.segment({com.x(), y}, {com.x(), std::min(y + 7 * u, foot.y())}, 2 * u, kMutedColor);
  p.triangle(foot, foot + Vec2(-7 * u, 11 * u), foot + Vec2(7 * u, 11 * u), kInkColor);

  draw_leg(p, cam, pose, 1, u);
  p.segment(cam.to_pixels(pose.hip), cam.to_pixels(pose.torso_top), kTorsoWidth * u, kTorsoColor);
  draw_leg(p, cam, pose, 0, u);
  draw_joint(p, cam.to_pixels(pose.hip), 6 * u, u, kTorsoColor);

  if (in.point.wrench)
    for (int leg = 0; leg < 2; ++leg)
      if (!in.point.phase || in_contact(*in.point.phase, leg))
        draw_wrench(p, cam, ground, pose, leg, (*in.point.wrench)[leg], in.robot->weight(), u);
  draw_com_symbol(p, com, 9 * u, u);
  if (in.point.push) draw_push(p, cam, pose, *in.point.push, in.robot->weight(), u);

  if (in.ghost) draw_ghost(p, cam, pose_of(*in.robot, in.ghost->q), u);
  draw_labels(p, in, width, u);
}

}  // namespace biped9::render
