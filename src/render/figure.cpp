// The frame's geometry comes from the model alone: model::forward_kinematics gives the
// joints (hip, knee, ankle, toe of each leg, (18)–(20)), the torso's top is the hip plus
// R(ψ_v) (0, L_h), and model::compute_energetics the centre of mass. The contact wrench
// (f_x, f_y, n) of a toe acts at its centre of pressure p_x = toe_x + n / f_y on the ground
// (docs/CONVENTIONS.md "Contact") and is drawn there as an arrow of 0.55 m per body weight. A
// push f on the torso's CoM c (forward kinematics' torso_cm) is an arrow from c − (kPushScale /
// (M g)) f to c.
#include "render/figure.hpp"

#include <algorithm>
#include <array>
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
std::vector<model::Vector2> visible_profile(const Camera& cam, const model::Ground& ground) {
  return ground.profile(cam.left_x(), cam.right_x());
}

// The ground filled below its profile: a background fill below the lowest visible corner, the
// rest as the trapezoids between the profile and that row; the profile drawn as a line.
void draw_ground(Painter& p, const Camera& cam, const model::Ground& ground,
                 const FrameLayout& layout, std::vector<Rect>& taken) {
  const int height = static_cast<int>(layout.image.height);
  const float u = layout.u, ut = layout.text_u;
  const float width = static_cast<float>(cam.width);
  std::vector<Vec2> profile;
  float low = 0;
  for (const model::Vector2& q : visible_profile(cam, ground)) {
    profile.push_back(cam.to_pixels(q));
    low = std::max(low, profile.back().y());
  }
  low = std::min(low, static_cast<float>(height));
  p.fill_background({0, low, width, height - low}, kGroundFill);
  // Below the image (a flight's camera up with the robot): the fill was all there is to draw.
  if (std::all_of(profile.begin(), profile.end(),
                  [height](const Vec2& q) { return q.y() > static_cast<float>(height); }))
    return;
  const float below = low + 1;  // overlapping the fill's whole pixels
  for (std::size_t i = 1; i < profile.size(); ++i) {
    const Vec2 a = profile[i - 1], b = profile[i];
    if (a.x() == b.x() || (a.y() >= low && b.y() >= low)) continue;  // a riser, or on the fill
    p.triangle(a, b, {b.x(), below}, kGroundFill);
    p.triangle(a, {b.x(), below}, {a.x(), below}, kGroundFill);
  }

  // A tick every 0.5 m down from the surface, longer at whole metres, labelled where the label
  // fits.
  const TextStyle label{static_cast<int>(std::lround(14 * ut)), kMutedColor, HAlign::center,
                        VAlign::top};
  // Counted by an integer: far from the origin (a diverged run) k + 1 may round back to k.
  const double k0 = std::ceil(2 * cam.left_x());
  const double ticks = std::min(std::floor(2 * cam.right_x()) - k0 + 1,
                                std::ceil(2 * cam.width / cam.pixels_per_m) + 1);
  for (int i = 0; i < ticks; ++i) {
    const double k = k0 + i;
    const double x = 0.5 * k;
    const Vec2 top = cam.to_pixels({x, ground.height(x)});
    const bool metre = std::fmod(k, 2.0) == 0;
    p.rect({top.x() - 0.75f * u, top.y(), 1.5f * u, (metre ? 14 : 9) * u}, kGroundLine);
    const std::string text = format_tick(x, 0.5) + " m";
    p.text_clear_of(Vec2(top + Vec2(0, 8 * u + 10 * ut)), text, label, taken, layout.image);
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
void draw_wrench(Painter& p, const Camera& cam, const model::Ground& ground, const Pose& pose,
                 int leg, const Wrench& w, double weight, const FrameLayout& layout,
                 std::vector<Rect>& taken) {
  const float u = layout.u;
  const model::Vector2 toe = pose.legs[leg][3], f(w.fx, w.fy);
  const model::GroundSegment seg = ground.segment_under(toe.x());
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
  const TextStyle style{static_cast<int>(std::lround(15 * layout.text_u)), color, HAlign::left,
                        VAlign::middle};
  TextStyle before = style;  // the other side of the tip when the first is taken
  before.h = HAlign::right;
  if (!p.text_clear_of(Vec2(to + Vec2(10 * u, 0)), magnitude, style, taken, layout.image))
    p.text_clear_of(Vec2(to - Vec2(10 * u, 0)), magnitude, before, taken, layout.image);
}

// The push on the torso's CoM: an arrow ending there, its magnitude beside its tail.
void draw_push(Painter& p, const Camera& cam, const Pose& pose, const model::Vector2& f,
               double weight, const FrameLayout& layout, std::vector<Rect>& taken) {
  const float u = layout.u;
  if (f.x() == 0 && f.y() == 0) return;
  const Vec2 tail = cam.to_pixels(pose.torso_cm - (kPushScale / weight) * f);
  p.arrow(tail, cam.to_pixels(pose.torso_cm), 5 * u, 18 * u, kPushColor);
  const bool leftward = f.x() > 0;  // the label outside the arrow, beyond its tail
  p.text_clear_of(tail + Vec2(leftward ? -10 * u : 10 * u, 0),
                  format_fixed(f.norm(), 0) + " N push",
                  {static_cast<int>(std::lround(15 * layout.text_u)), kPushColor,
                   leftward ? HAlign::right : HAlign::left, VAlign::middle},
                  taken, layout.image);
}

// Opaque, behind the figure: where they differ the ghost shows its own colour.
void draw_ghost(Painter& p, const Camera& cam, const Pose& pose, float u) {
  p.segment(cam.to_pixels(pose.hip), cam.to_pixels(pose.torso_top), kTorsoWidth * u,
            kGhostLinkColor);
  for (int leg = 0; leg < 2; ++leg) draw_links(p, cam, pose, leg, u, kGhostLinkColor);
}

struct LegendEntry {
  std::string text;
  int kind;  // 0 link of the colour, 1 CoM, 2 force arrow
  Color color;
};

// The legend's entries in order; `reserve` (the push's when the animation has one) is the
// widest text it is laid out for.
std::vector<LegendEntry> legend_entries(const FrameInput& in, bool* pushed = nullptr) {
  std::vector<LegendEntry> entries = {
      {"leg 1", 0, kLegColors[0]}, {"leg 2", 0, kLegColors[1]}, {"centre of mass", 1, kInkColor}};
  if (in.point.wrench) entries.push_back({"contact force", 2, kInkColor});
  if (in.ghost) entries.push_back({in.ghost_label, 0, kGhostLinkColor});
  // The push's entry last: its row comes and goes with the push, the others stay.
  const bool acts = in.point.push && (in.point.push->x() != 0 || in.point.push->y() != 0);
  if (acts || in.legend_push) entries.push_back({"push on the torso", 2, kPushColor});
  if (pushed) *pushed = acts;
  return entries;
}

TextStyle time_style(float t) {
  return {static_cast<int>(std::lround(30 * t)), kInkColor, HAlign::left, VAlign::top};
}
TextStyle phase_style(float t) {
  return {static_cast<int>(std::lround(20 * t)), kMutedColor, HAlign::left, VAlign::top};
}
TextStyle legend_style(float t) {
  return {static_cast<int>(std::lround(17 * t)), kInkColor, HAlign::left, VAlign::middle};
}
Vec2 time_anchor(float t) {
  return {28 * t, 26 * t};
}
Vec2 phase_anchor(float t) {
  return {28 * t, 66 * t};
}

// The smallest rectangle holding both.
Rect bounding(const Rect& a, const Rect& b) {
  const float x = std::min(a.x, b.x), y = std::min(a.y, b.y);
  return {x, y, std::max(a.right(), b.right()) - x, std::max(a.bottom(), b.bottom()) - y};
}

// The header's box: the time and the phase, for the widest each can be (three digits of
// seconds, any phase) so that it stays put from frame to frame.
Rect header_box(Font& font, const FrameInput& in, float t) {
  Rect box = text_box(font, time_anchor(t), "t = 000.000 s", time_style(t));
  box = bounding(box, text_box(font, time_anchor(t), "t = " + format_fixed(in.point.t, 3) + " s",
                               time_style(t)));
  if (in.point.phase)
    for (const Phase phase : {Phase::flight, Phase::single1, Phase::single2, Phase::double_support})
      box = bounding(box, text_box(font, phase_anchor(t), phase_label(phase), phase_style(t)));
  return box;
}

// The legend's left edge and box: its rows 28 t apart from 40 t, right-aligned 28 t from the
// image's edge.
Rect legend_box(Font& font, const FrameInput& in, int width, float t) {
  const std::vector<LegendEntry> entries = legend_entries(in);
  float text_width = 0;
  for (const LegendEntry& e : entries)
    text_width = std::max(text_width, font.width(e.text, legend_style(t).size_px));
  const float x = width - 28 * t - text_width - 40 * t;
  return {x, 26 * t, text_width + 40 * t, 28 * t * static_cast<float>(entries.size())};
}

// The reference figure's scale in `r`: 1.0 m wide about the hip, 1.7 m tall, margins inside.
double reference_scale(const Rect& r, float margin) {
  return std::min((r.width - 2 * margin) / 1.0, (r.height - 2 * margin) / 1.7);
}

// The largest region for the reference figure clear of `header` and `legend` (either may be
// absent: an empty rectangle at the image's top left, or top right for the legend).
Rect clear_region(const FrameLayout& l, int width, int height, float margin) {
  const float w = static_cast<float>(width), h = static_cast<float>(height), gap = 8 * l.text_u;
  const float hr = l.header ? l.header_box.right() + gap : 0,
              hb = l.header ? l.header_box.bottom() + gap : 0;
  const float ll = l.legend ? l.legend_box.x - gap : w,
              lb = l.legend ? l.legend_box.bottom() + gap : 0;
  const std::array<Rect, 4> candidates = {Rect{0, std::max(hb, lb), w, h - std::max(hb, lb)},
                                          Rect{hr, 0, ll - hr, h}, Rect{0, hb, ll, h - hb},
                                          Rect{hr, lb, w - hr, h - lb}};
  Rect best = candidates[0];
  for (const Rect& r : candidates)
    if (r.width > 0 && r.height > 0 && reference_scale(r, margin) > reference_scale(best, margin))
      best = r;
  return best;
}

// The header and the legend where the layout put them.
void draw_labels(Painter& p, const FrameInput& in, const FrameLayout& layout) {
  const float t = layout.text_u, u = layout.u;
  if (layout.header) {
    p.text(time_anchor(t), "t = " + format_fixed(in.point.t, 3) + " s", time_style(t));
    if (in.point.phase) p.text(phase_anchor(t), phase_label(*in.point.phase), phase_style(t));
  }
  if (!layout.legend) return;
  bool pushed = false;
  std::vector<LegendEntry> entries = legend_entries(in, &pushed);
  if (!pushed && in.legend_push) entries.pop_back();  // laid out for, drawn while it acts
  const float x = layout.legend_box.x;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    const float y = 40 * t + 28 * t * static_cast<float>(i);
    if (e.kind == 0) p.segment({x + 4 * t, y}, {x + 26 * t, y}, 8 * t, e.color);
    if (e.kind == 1) draw_com_symbol(p, {x + 15 * t, y}, 7 * t, u);
    if (e.kind == 2) p.arrow({x, y}, {x + 30 * t, y}, 4 * t, 12 * t, e.color);
    p.text({x + 40 * t, y}, e.text, legend_style(t));
  }
}

}  // namespace

std::vector<model::Vector2> figure_points(const model::Robot& robot, const model::VectorQ& q) {
  const Pose pose = pose_of(robot, q);
  std::vector<model::Vector2> points = {pose.hip, pose.torso_top, pose.com};
  for (const auto& leg : pose.legs) points.insert(points.end(), leg.begin() + 1, leg.end());
  return points;
}

FrameLayout frame_layout(Font& font, int width, int height, const FrameInput& in) {
  FrameLayout l;
  l.image = {0, 0, static_cast<float>(width), static_cast<float>(height)};
  l.u = static_cast<float>(height) / 720.0f;
  l.text_u = std::max(std::min(l.u, static_cast<float>(width) / 1280.0f), 0.6f);
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  const float margin = std::min(kFrameMargin * l.u, 0.25f * std::min(w, h));
  const double cap = h / 2.2;
  const double whole = std::min(cap, reference_scale({0, 0, w, h}, margin));
  const Rect header = header_box(font, in, l.text_u),
             legend = legend_box(font, in, width, l.text_u);
  l.header = header.right() <= w && header.bottom() <= h;
  l.legend = legend.x >= (l.header ? header.right() + 8 * l.text_u : 0) && legend.bottom() <= h;
  // Dropped, the legend first, until the figure has at least half the whole image's scale.
  for (;;) {
    l.header_box = l.header ? header : Rect{};
    l.legend_box = l.legend ? legend : Rect{};
    l.viewport = clear_region(l, width, height, margin);
    l.pixels_per_m = std::min(cap, reference_scale(l.viewport, margin));
    if (l.pixels_per_m >= 0.5 * whole || !(l.header || l.legend)) break;
    (l.legend ? l.legend : l.header) = false;
  }
  if (!(l.header || l.legend)) l.pixels_per_m = whole;
  return l;
}

Camera frame_camera(const FrameLayout& layout, int width, const std::vector<model::Vector2>& points,
                    double hip_x, const model::Ground& ground) {
  const Rect& vp = layout.viewport;
  const double margin = std::min(kFrameMargin * layout.u, 0.25f * std::min(vp.width, vp.height));
  double x_reach = 0, y_min = points.front().y(), y_max = y_min;  // m
  for (const model::Vector2& q : points) {
    x_reach = std::max(x_reach, std::fabs(q.x() - hip_x));
    y_min = std::min(y_min, q.y());
    y_max = std::max(y_max, q.y());
  }
  // The reference scale, or less where the box needs it.
  double s = layout.pixels_per_m;
  if (x_reach * s > 0.5 * vp.width - margin) s = (0.5 * vp.width - margin) / x_reach;
  if ((y_max - y_min) * s > vp.height - 2 * margin) s = (vp.height - 2 * margin) / (y_max - y_min);
  // The box's bottom row: the ground at 82 % of the viewport, moved to keep the box inside.
  const double ground_y = ground.mean_height(hip_x - 1.0, hip_x + 1.0);
  const double preferred = vp.y + 0.82 * vp.height - (y_min - ground_y) * s;
  const double bottom_row = std::clamp(preferred, vp.y + margin + (y_max - y_min) * s,
                                       static_cast<double>(vp.bottom()) - margin);
  return Camera{hip_x, bottom_row, s, width, y_min, vp.x + 0.5 * vp.width};
}

std::vector<Footprint> footprints(const model::Robot& robot, const Trajectory& trajectory) {
  std::vector<Footprint> out;
  for (const Stance& s : trajectory.stances()) {
    const Pose pose = pose_of(robot, s.q_begin);
    out.push_back({s.leg, s.t_begin, pose.legs[s.leg][2], pose.legs[s.leg][3]});
  }
  return out;
}

Camera frame_camera(const FrameLayout& layout, const FrameInput& in) {
  static const model::Ground flat;
  return frame_camera(layout, static_cast<int>(layout.image.width),
                      figure_points(*in.robot, in.point.q), pose_of(*in.robot, in.point.q).hip.x(),
                      in.ground ? *in.ground : flat);
}

void draw_frame(Painter& p, int width, int height, const FrameInput& in) {
  const FrameLayout layout = frame_layout(p.font(), width, height, in);
  const float u = layout.u;
  static const model::Ground flat;
  const model::Ground& ground = in.ground ? *in.ground : flat;
  const Pose pose = pose_of(*in.robot, in.point.q);
  const Camera cam = frame_camera(layout, in);
  std::vector<Rect> taken = {layout.header_box, layout.legend_box};  // text goes around these

  draw_ground(p, cam, ground, layout, taken);
  if (in.footprints)
    for (const Footprint& f : *in.footprints)
      if (f.t <= in.point.t) {
        const Vec2 down(0, 6 * u);  // just under the surface
        p.segment(cam.to_pixels({f.heel.x(), ground.height(f.heel.x())}) + down,
                  cam.to_pixels({f.toe.x(), ground.height(f.toe.x())}) + down, 7 * u,
                  kLegColors[f.leg].with_alpha(0.4f));
      }
  if (in.ghost) draw_ghost(p, cam, pose_of(*in.robot, in.ghost->q), u);

  // The centre of mass's ground projection, a dashed plumb line, behind the figure.
  const Vec2 com = cam.to_pixels(pose.com),
             foot = cam.to_pixels({pose.com.x(), ground.height(pose.com.x())});
  // Inside the image at most: a ground far below or a CoM far above would take forever.
  const float plumb_end = std::min(foot.y(), static_cast<float>(height));
  for (float y = std::max(com.y(), -14 * u); y < plumb_end; y += 14 * u)
    p.segment({com.x(), y}, {com.x(), std::min(y + 7 * u, foot.y())}, 2 * u, kMutedColor);
  if (foot.y() <= static_cast<float>(height))
    p.triangle(foot, foot + Vec2(-7 * u, 11 * u), foot + Vec2(7 * u, 11 * u), kInkColor);

  draw_leg(p, cam, pose, 1, u);
  p.segment(cam.to_pixels(pose.hip), cam.to_pixels(pose.torso_top), kTorsoWidth * u, kTorsoColor);
  draw_leg(p, cam, pose, 0, u);
  draw_joint(p, cam.to_pixels(pose.hip), 6 * u, u, kTorsoColor);

  if (in.point.wrench)
    for (int leg = 0; leg < 2; ++leg)
      if (!in.point.phase || in_contact(*in.point.phase, leg))
        draw_wrench(p, cam, ground, pose, leg, (*in.point.wrench)[leg], in.robot->weight(), layout,
                    taken);
  draw_com_symbol(p, com, 9 * u, u);
  if (in.point.push) draw_push(p, cam, pose, *in.point.push, in.robot->weight(), layout, taken);
  draw_labels(p, in, layout);
}

}  // namespace biped9::render
