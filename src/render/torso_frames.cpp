// World to pixels: the frames' Camera, p_px = (W/2 + (x − c_x) s, H/2 − (y − c_y) s) with c the
// Kirchhoff CoM and s = H / 3 pixels per metre (3 m of height in view). The torso is the rectangle
// of length L_h and width L_h / 2 centred on its CoM, r_c/v + R(ψ_v) (±w/2, ±L_h/2) in Σ0; Σ_v's
// origin and its x_v, y_v axes are drawn at (x_v, y_v). The inset maps the whole path's bounding
// box into a corner at one scale for both axes.
#include "render/torso_frames.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "render/figure.hpp"
#include "render/renderer.hpp"
#include "render/ticks.hpp"

namespace biped9::render {
namespace {

using model::Vector2;
using model::Vector3;
constexpr Color kGrid = Color::rgb8(0xe6, 0xe4, 0xdc);
constexpr Color kPath = Color::rgb8(0x2f, 0x6d, 0xb5);
constexpr std::size_t kInsetPoints = 400;  // the whole path in the corner, decimated

// The camera centred on the CoM c: the gait frames' Camera with c at the image's centre.
Camera centred_camera(const Vector2& c, int width, int height) {
  return {c.x(), 0.5 * height, height / 3.0, width, c.y(), 0.5 * width};
}

Vector2 com_of(const model::Torso& torso, const Vector3& q) {
  return q.head<2>() + Eigen::Rotation2Dd(q(2)) * torso.r_cv;
}

void draw_torso(Painter& p, const Camera& v, const model::Torso& torso, const Vector3& q,
                Color body, float u, bool axes) {
  const Eigen::Rotation2Dd R(q(2));
  const Vector2 c = com_of(torso, q);
  const double hl = 0.5 * torso.length, hw = 0.25 * torso.length;
  const Vec2 a = v.to_pixels(c + R * Vector2(-hw, -hl)), b = v.to_pixels(c + R * Vector2(hw, -hl)),
             d = v.to_pixels(c + R * Vector2(hw, hl)), e = v.to_pixels(c + R * Vector2(-hw, hl));
  p.triangle(a, b, d, body);
  p.triangle(a, d, e, body);
  if (!axes) return;
  const Vec2 o = v.to_pixels(q.head<2>());
  const double axis = 0.6 * torso.length;
  p.arrow(o, v.to_pixels(q.head<2>() + R * Vector2(axis, 0)), 3 * u, 12 * u, kLegColors[1]);
  p.arrow(o, v.to_pixels(q.head<2>() + R * Vector2(0, axis)), 3 * u, 12 * u, kLegColors[0]);
  p.ring(o, 6 * u, 2 * u, kInkColor);
  p.disc(v.to_pixels(c), 5 * u, kJointColor);
  p.ring(v.to_pixels(c), 6 * u, 2 * u, kInkColor);
}

// Grid lines every metre, labelled with their height every 5 m.
void draw_grid(Painter& p, const Camera& v, int height, float u) {
  const double half_w = 0.5 * v.width / v.pixels_per_m, half_h = 0.5 * height / v.pixels_per_m;
  for (double x = std::floor(v.center_x - half_w); x <= v.center_x + half_w; x += 1)
    p.rect({v.to_pixels({x, 0}).x(), 0, 1.5f * u, static_cast<float>(height)}, kGrid);
  const TextStyle label{static_cast<int>(std::lround(14 * u)), kMutedColor, HAlign::left,
                        VAlign::bottom};
  for (double y = std::floor(v.base_y - half_h); y <= v.base_y + half_h; y += 1) {
    const float row = v.to_pixels({0, y}).y();
    p.rect({0, row, static_cast<float>(v.width), 1.5f * u}, kGrid);
    if (std::fmod(std::abs(y), 5.0) == 0)
      p.text({8 * u, row - 3 * u}, "y = " + format_fixed(y, 0) + " m", label);
  }
}

// The path flown up to sample i, as polylines through the points in view (and their
// neighbours, so that lines run to the edges).
void draw_trail(Painter& p, const Camera& v, int height, const std::vector<Vector2>& path,
                std::size_t i, float u) {
  const auto in_view = [&](std::size_t j) {
    const Vec2 q = v.to_pixels(path[j]);
    return q.x() >= 0 && q.x() <= v.width && q.y() >= 0 && q.y() <= height;
  };
  std::vector<Vec2> run;
  for (std::size_t j = 0; j <= i; ++j) {
    const bool near = in_view(j) || (j > 0 && in_view(j - 1)) || (j < i && in_view(j + 1));
    if (near) run.push_back(v.to_pixels(path[j]));
    if ((!near || j == i) && run.size() > 1) p.polyline(run, 3 * u, kPath.with_alpha(0.6f));
    if (!near) run.clear();
  }
}

struct Inset {
  Rect box;
  Vector2 lo;
  double scale;
  Vec2 to_pixels(const Vector2& p) const {
    return Vec2(static_cast<float>(box.x + (p.x() - lo.x()) * scale),
                static_cast<float>(box.bottom() - (p.y() - lo.y()) * scale));
  }
};

Inset make_inset(const std::vector<Vector2>& path, int width, int height, float u) {
  Vector2 lo = path.front(), hi = path.front();
  for (const Vector2& p : path) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Vector2 span = (hi - lo).cwiseMax(1e-9);
  const float max_w = 0.22f * width, max_h = 0.4f * height, pad = 10 * u;
  const double scale = std::min(max_w / span.x(), max_h / span.y());
  const float w = static_cast<float>(span.x() * scale), h = static_cast<float>(span.y() * scale);
  return {{width - w - 2 * pad - 20 * u, height - h - 2 * pad - 20 * u, w + 2 * pad, h + 2 * pad},
          lo - Vector2(pad / scale, pad / scale),
          scale};
}

// What every frame of the torso's animation shares: the CoM's path and its inset.
struct TorsoScene {
  const model::Torso& torso;
  const AnimationOptions& options;
  float u;                       // one reference pixel (720 high)
  std::vector<Vector2> path;     // the CoM at each sample, m
  Inset inset;                   // the whole path, small, in a corner
  std::vector<Vec2> inset_path;  // the path in the inset's pixels, at most ~kInsetPoints
};

TorsoScene torso_scene(const model::Torso& torso, const std::vector<sim::TorsoSample>& samples,
                       const AnimationOptions& options) {
  const float u = static_cast<float>(options.height) / 720.0f;
  std::vector<Vector2> path;
  for (const sim::TorsoSample& s : samples) path.push_back(com_of(torso, s.q_k));
  const Inset inset = make_inset(path, options.width, options.height, u);
  std::vector<Vec2> inset_path;
  const std::size_t stride = std::max<std::size_t>(1, path.size() / kInsetPoints);
  for (std::size_t j = 0; j < path.size(); j += stride)
    inset_path.push_back(inset.to_pixels(path[j]));
  inset_path.push_back(inset.to_pixels(path.back()));
  return {torso, options, u, std::move(path), inset, std::move(inset_path)};
}

// Sample i: the grid, the trail, both torsos (Kirchhoff's solid, Lagrange's over it), and the
// inset with the CoM's place on its path.
void draw_torso_sample(Painter& p, const TorsoScene& scene, const sim::TorsoSample& s,
                       std::size_t i) {
  const float u = scene.u;
  const int height = scene.options.height;
  const Camera view = centred_camera(scene.path[i], scene.options.width, height);
  draw_grid(p, view, height, u);
  draw_trail(p, view, height, scene.path, i, u);
  draw_torso(p, view, scene.torso, s.q_k, kTorsoColor, u, true);
  p.begin_single_coverage();
  draw_torso(p, view, scene.torso, s.q_l, kGhostColor, u, false);
  p.end_single_coverage();
  p.rect(scene.inset.box, Color::rgb8(0xff, 0xff, 0xff, 0.85f));
  p.polyline(scene.inset_path, 2 * u, kMutedColor.with_alpha(0.5f));
  p.disc(scene.inset.to_pixels(scene.path[i]), 5 * u, kPath);
}

// The time, the state and e_p, and the legend of the two formulations.
void draw_torso_text(Painter& p, const TorsoScene& scene, const sim::TorsoSample& s) {
  const float u = scene.u;
  const auto px = [u](float size) { return static_cast<int>(std::lround(size * u)); };
  p.text({28 * u, 26 * u}, "t = " + format_fixed(s.t, 3) + " s",
         {px(30), kInkColor, HAlign::left, VAlign::top});
  char line[96];
  std::snprintf(line, sizeof line, "x_v = %.3f m, y_v = %.3f m, psi_v = %.4f rad, e_p = %.1e m",
                s.q_k(0), s.q_k(1), s.q_k(2), s.e_p);
  p.text({28 * u, 66 * u}, line, {px(18), kMutedColor, HAlign::left, VAlign::top});
  const TextStyle legend{px(17), kInkColor, HAlign::left, VAlign::middle};
  const float lx = scene.options.width - 250 * u;
  p.segment({lx, 40 * u}, {lx + 26 * u, 40 * u}, 10 * u, kTorsoColor);
  p.text({lx + 40 * u, 40 * u}, "Kirchhoff (13)-(14)", legend);
  p.segment({lx, 68 * u}, {lx + 26 * u, 68 * u}, 10 * u, kGhostColor);
  p.text({lx + 40 * u, 68 * u}, "Lagrange (16)", legend);
}

}  // namespace

std::size_t render_torso_frames(Renderer& renderer, const model::Torso& torso,
                                const std::vector<sim::TorsoSample>& samples,
                                const AnimationOptions& options, const AnimationOutput& output,
                                AnimationTimes& times) {
  require_frame_size(renderer, options);
  AnimationWriter writer(output, options.fps);
  const TorsoScene scene = torso_scene(torso, samples, options);
  const double t0 = samples.front().t;
  const std::size_t n = frame_count(samples.back().t - t0, options.fps);
  std::size_t i = 0;  // the sample at or before frame k's time
  for (std::size_t k = 0; k < n; ++k) {
    Image* image = writer.acquire();
    if (!image) break;
    const double t = t0 + static_cast<double>(k) / options.fps;
    while (i + 1 < samples.size() && samples[i + 1].t <= t + 1e-12) ++i;
    draw_torso_sample(renderer.painter(), scene, samples[i], i);
    draw_torso_text(renderer.painter(), scene, samples[i]);
    renderer.render(kFrameBackground, *image);
    writer.submit(image);
  }
  const std::size_t frames = writer.finish();
  times.render_seconds += writer.times().render_seconds;
  times.encode_seconds += writer.times().encode_seconds;
  return frames;
}

}  // namespace biped9::render
