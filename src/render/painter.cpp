// The painter's primitives as triangles. A capsule (segment a–b of radius r) is a quad around
// the segment grown by r + 1 pixels on every side, so that the fragment shader's distance test
// sees the whole anti-aliased edge; a ring is the square around its circle, grown the same way.
// Text: the pen starts at the anchor rounded to whole pixels and advances by FreeType's
// (hinted, integer) advances plus kerning; each glyph is a quad of its bitmap, mapped along
// the baseline direction d and the downward direction n (d = (1, 0), n = (0, 1) upright;
// d = (0, −1), n = (1, 0) vertical).
#include "render/painter.hpp"

#include <cmath>

namespace biped9::render {
namespace {

constexpr float kEdge = 1.0f;  // pixels of anti-aliased edge around distance shapes

Vertex vertex_of(Color color, VertexKind kind) {
  Vertex v{};
  v.r = color.r;
  v.g = color.g;
  v.b = color.b;
  v.a = color.a;
  v.kind = static_cast<float>(kind);
  return v;
}

}  // namespace

void Painter::clear() {
  vertices_.clear();
  batches_.assign(1, Batch{});
}

void Painter::set_state(std::optional<Rect> clip, bool single_coverage) {
  Batch& last = batches_.back();
  if (clip == last.clip && single_coverage == last.single_coverage) return;
  if (last.count == 0) {
    last.clip = clip;
    last.single_coverage = single_coverage;
    return;
  }
  batches_.push_back(Batch{vertices_.size(), 0, clip, single_coverage});
}

void Painter::set_clip(std::optional<Rect> clip) {
  set_state(clip, batches_.back().single_coverage);
}

void Painter::begin_single_coverage() {
  // A group starts a batch of its own even after another group, so its stencil starts clear.
  Batch& last = batches_.back();
  if (last.count == 0)
    last.single_coverage = true;
  else
    batches_.push_back(Batch{vertices_.size(), 0, last.clip, true});
}

void Painter::end_single_coverage() {
  set_state(batches_.back().clip, false);
}

void Painter::emit(const Vertex& vertex) {
  vertices_.push_back(vertex);
  ++batches_.back().count;
}

void Painter::quad(const Vec2 (&corners)[4], Vertex v, const Vec2 (&uv)[4]) {
  for (const int i : {0, 1, 2, 0, 2, 3}) {
    v.x = corners[i].x();
    v.y = corners[i].y();
    v.u = uv[i].x();
    v.v = uv[i].y();
    emit(v);
  }
}

void Painter::segment(Vec2 a, Vec2 b, float width, Color color) {
  const float radius = 0.5f * width;
  const float length = (b - a).norm();
  const Vec2 d = length > 0 ? Vec2((b - a) / length) : Vec2(1, 0);
  const Vec2 n(-d.y(), d.x());
  const float e = radius + kEdge;
  Vertex v = vertex_of(color, kCapsule);
  v.shape[0] = a.x();
  v.shape[1] = a.y();
  v.shape[2] = b.x();
  v.shape[3] = b.y();
  v.size[0] = radius;
  const Vec2 corners[4] = {a - e * d - e * n, b + e * d - e * n, b + e * d + e * n,
                           a - e * d + e * n};
  quad(corners, v, {Vec2::Zero(), Vec2::Zero(), Vec2::Zero(), Vec2::Zero()});
}

void Painter::polyline(const std::vector<Vec2>& points, float width, Color color) {
  for (std::size_t i = 1; i < points.size(); ++i) segment(points[i - 1], points[i], width, color);
}

void Painter::disc(Vec2 centre, float radius, Color color) {
  segment(centre, centre, 2 * radius, color);
}

void Painter::ring(Vec2 centre, float radius, float line_width, Color color) {
  const float e = radius + 0.5f * line_width + kEdge;
  Vertex v = vertex_of(color, kRing);
  v.shape[0] = centre.x();
  v.shape[1] = centre.y();
  v.size[0] = radius;
  v.size[1] = 0.5f * line_width;
  const Vec2 corners[4] = {centre + Vec2(-e, -e), centre + Vec2(e, -e), centre + Vec2(e, e),
                           centre + Vec2(-e, e)};
  quad(corners, v, {Vec2::Zero(), Vec2::Zero(), Vec2::Zero(), Vec2::Zero()});
}

void Painter::triangle(Vec2 a, Vec2 b, Vec2 c, Color color) {
  Vertex v = vertex_of(color, kFlat);
  for (const Vec2& p : {a, b, c}) {
    v.x = p.x();
    v.y = p.y();
    emit(v);
  }
}

void Painter::rect(const Rect& r, Color color) {
  const Vec2 corners[4] = {
      {r.x, r.y}, {r.right(), r.y}, {r.right(), r.bottom()}, {r.x, r.bottom()}};
  quad(corners, vertex_of(color, kFlat), {Vec2::Zero(), Vec2::Zero(), Vec2::Zero(), Vec2::Zero()});
}

void Painter::arrow(Vec2 from, Vec2 to, float width, float head_length, Color color) {
  const float length = (to - from).norm();
  if (length <= 0) return;
  const Vec2 d = (to - from) / length;
  const Vec2 n(-d.y(), d.x());
  const float head = std::min(head_length, length);
  const Vec2 base = to - head * d;
  segment(from, base, width, color);
  triangle(to, base + 0.45f * head * n, base - 0.45f * head * n, color);
}

float Painter::text(Vec2 anchor, std::string_view utf8, const TextStyle& style) {
  const int size = style.size_px;
  const std::u32string codes = decode_utf8(utf8);
  const float width = font_.width(utf8, size);
  const Vec2 d = style.vertical ? Vec2(0, -1) : Vec2(1, 0);
  const Vec2 n = style.vertical ? Vec2(1, 0) : Vec2(0, 1);

  // Pen position on the baseline from the alignment.
  float along = 0, across = 0;
  if (style.h == HAlign::center) along = -0.5f * width;
  if (style.h == HAlign::right) along = -width;
  if (style.v == VAlign::top) across = font_.ascender(size);
  if (style.v == VAlign::middle) across = 0.5f * (font_.ascender(size) - font_.descender(size));
  if (style.v == VAlign::bottom) across = -font_.descender(size);
  const Vec2 start = anchor + std::round(along) * d + std::round(across) * n;
  Vec2 pen(std::round(start.x()), std::round(start.y()));

  const float texel = 1.0f / Font::kAtlasSize;
  const Vertex v = vertex_of(style.color, kGlyph);
  for (std::size_t i = 0; i < codes.size(); ++i) {
    const Glyph& g = font_.glyph(codes[i], size);
    if (g.width > 0 && g.height > 0) {
      const Vec2 top_left = pen + static_cast<float>(g.left) * d - static_cast<float>(g.top) * n;
      const Vec2 w = static_cast<float>(g.width) * d, h = static_cast<float>(g.height) * n;
      const Vec2 corners[4] = {top_left, top_left + w, top_left + w + h, top_left + h};
      const float u0 = g.atlas_x * texel, v0 = g.atlas_y * texel;
      const float u1 = (g.atlas_x + g.width) * texel, v1 = (g.atlas_y + g.height) * texel;
      quad(corners, v, {{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}});
    }
    pen += g.advance * d;
    if (i + 1 < codes.size()) pen += font_.kerning(codes[i], codes[i + 1], size) * d;
  }
  return width;
}

}  // namespace biped9::render
