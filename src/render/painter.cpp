// The painter's primitives as triangles. A capsule (segment a–b of radius r) is a quad around
// the segment grown by r + 1 pixels on every side, so that the fragment shader's distance test
// sees the whole anti-aliased edge; a ring is the square around its circle, grown the same way.
// Text: the pen starts at the anchor rounded to whole pixels and advances by FreeType's
// (hinted, integer) advances plus kerning; each glyph is a quad of its bitmap, mapped along
// the baseline direction d and the downward direction n (d = (1, 0), n = (0, 1) upright;
// d = (0, −1), n = (1, 0) vertical).
// Touched regions: every triangle marks the tiles under its bounding box grown by one pixel
// (and cut to its batch's clip); runs of marked tiles in a tile row become rectangles, and a
// rectangle grows down while the next row has a run with the same columns.
#include "render/painter.hpp"

#include <algorithm>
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
  fills_.clear();
  text_boxes_.clear();
  batches_.assign(1, Batch{});
}

void Painter::fill_background(const Rect& r, Color color) {
  const int x0 = static_cast<int>(std::lround(r.x)), y0 = static_cast<int>(std::lround(r.y));
  const int x1 = static_cast<int>(std::lround(r.right()));
  const int y1 = static_cast<int>(std::lround(r.bottom()));
  if (x1 > x0 && y1 > y0) fills_.push_back({x0, y0, x1 - x0, y1 - y0, color.with_alpha(1)});
}

void Painter::set_state(std::optional<Rect> clip, bool single_coverage) {
  Batch& last = batches_.back();
  if (clip == last.clip && single_coverage == last.single_coverage) return;
  if (last.count == 0) {
    last.clip = clip;
    last.single_coverage = single_coverage;
    return;
  }
  batches_.push_back(Batch{vertices_.size(), 0, clip, single_coverage, last.atlas_page});
}

void Painter::use_atlas_page(int page) {
  Batch& last = batches_.back();
  if (last.atlas_page == page) return;
  if (last.count == 0)
    last.atlas_page = page;
  else
    batches_.push_back(Batch{vertices_.size(), 0, last.clip, last.single_coverage, page});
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
    batches_.push_back(Batch{vertices_.size(), 0, last.clip, true, last.atlas_page});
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

namespace {

// The pen's start on the baseline for text of `width` aligned as `style` says, before rounding.
Vec2 pen_start(Font& font, Vec2 anchor, float width, const TextStyle& style, Vec2 d, Vec2 n) {
  const int size = style.size_px;
  float along = 0, across = 0;
  if (style.h == HAlign::center) along = -0.5f * width;
  if (style.h == HAlign::right) along = -width;
  if (style.v == VAlign::top) across = font.ascender(size);
  if (style.v == VAlign::middle) across = 0.5f * (font.ascender(size) - font.descender(size));
  if (style.v == VAlign::bottom) across = -font.descender(size);
  const Vec2 start = anchor + std::round(along) * d + std::round(across) * n;
  return Vec2(std::round(start.x()), std::round(start.y()));
}

Vec2 baseline_direction(const TextStyle& style) {
  return style.vertical ? Vec2(0, -1) : Vec2(1, 0);
}

}  // namespace

Rect text_box(Font& font, Vec2 anchor, std::string_view utf8, const TextStyle& style) {
  const float width = font.width(utf8, style.size_px);
  const Vec2 d = baseline_direction(style), n(-d.y(), d.x());
  const Vec2 pen = pen_start(font, anchor, width, style, d, n);
  const Vec2 a = pen - font.ascender(style.size_px) * n;
  const Vec2 b = pen + width * d + font.descender(style.size_px) * n;
  return {std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::fabs(b.x() - a.x()),
          std::fabs(b.y() - a.y())};
}

bool overlap(const Rect& a, const Rect& b) {
  return a.x < b.right() && b.x < a.right() && a.y < b.bottom() && b.y < a.bottom();
}

bool Painter::text_clear_of(Vec2 anchor, std::string_view utf8, const TextStyle& style,
                            std::vector<Rect>& taken, const std::optional<Rect>& bounds) {
  const Rect box = text_box(anchor, utf8, style);
  if (bounds && (box.x < bounds->x || box.right() > bounds->right() || box.y < bounds->y ||
                 box.bottom() > bounds->bottom()))
    return false;
  for (const Rect& r : taken)
    if (overlap(box, r)) return false;
  text(anchor, utf8, style);
  taken.push_back(box);
  return true;
}

float Painter::text(Vec2 anchor, std::string_view utf8, const TextStyle& style) {
  const int size = style.size_px;
  const std::u32string codes = decode_utf8(utf8);
  const float width = font_.width(utf8, size);
  const Vec2 d = baseline_direction(style), n(-d.y(), d.x());
  Vec2 pen = pen_start(font_, anchor, width, style, d, n);
  text_boxes_.push_back(text_box(anchor, utf8, style));

  const float texel = 1.0f / Font::kAtlasSize;
  const Vertex v = vertex_of(style.color, kGlyph);
  for (std::size_t i = 0; i < codes.size(); ++i) {
    const Glyph& g = font_.glyph(codes[i], size);
    if (g.width > 0 && g.height > 0) {
      use_atlas_page(g.page);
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

namespace {

// A pixel bound in [0, limit]: clamped as a float first, since the vertices of a far-away pose
// (a diverged run) lie beyond the range of int.
int pixel_floor(float v, int limit) {
  return static_cast<int>(std::floor(std::clamp(v, 0.0f, float(limit))));
}
int pixel_ceil(float v, int limit) {
  return static_cast<int>(std::ceil(std::clamp(v, 0.0f, float(limit))));
}

// Which tiles of a columns × rows grid the triangles may touch: each one's bounding box, a pixel
// wider for the antialiased edge, cut to its batch's clip.
struct TileMarks {
  int columns, rows;
  std::vector<std::uint8_t> marked;  // row by row
  bool at(int tx, int ty) const { return marked[static_cast<std::size_t>(ty) * columns + tx]; }
};

TileMarks touched_tiles(const Painter& painter, int width, int height) {
  TileMarks t{(width + kTileSize - 1) / kTileSize, (height + kTileSize - 1) / kTileSize, {}};
  t.marked.assign(static_cast<std::size_t>(t.columns) * t.rows, 0);
  const std::vector<Vertex>& v = painter.vertices();
  for (const Batch& batch : painter.batches())
    for (std::size_t i = batch.first; i + 3 <= batch.first + batch.count; i += 3) {
      float lo_x = std::min({v[i].x, v[i + 1].x, v[i + 2].x}) - 1;
      float hi_x = std::max({v[i].x, v[i + 1].x, v[i + 2].x}) + 1;
      float lo_y = std::min({v[i].y, v[i + 1].y, v[i + 2].y}) - 1;
      float hi_y = std::max({v[i].y, v[i + 1].y, v[i + 2].y}) + 1;
      if (batch.clip) {
        lo_x = std::max(lo_x, batch.clip->x);
        hi_x = std::min(hi_x, batch.clip->right());
        lo_y = std::max(lo_y, batch.clip->y);
        hi_y = std::min(hi_y, batch.clip->bottom());
      }
      if (!(lo_x <= hi_x && lo_y <= hi_y)) continue;  // empty, or not a number
      const int x0 = pixel_floor(lo_x, width), x1 = pixel_ceil(hi_x, width);
      const int y0 = pixel_floor(lo_y, height), y1 = pixel_ceil(hi_y, height);
      if (x1 <= x0 || y1 <= y0) continue;
      for (int ty = y0 / kTileSize; ty <= (y1 - 1) / kTileSize; ++ty)
        for (int tx = x0 / kTileSize; tx <= (x1 - 1) / kTileSize; ++tx)
          t.marked[static_cast<std::size_t>(ty) * t.columns + tx] = 1;
    }
  return t;
}

// The marked tiles as rectangles, in tiles: each row's runs, a run joined to the rectangle
// above it when that has the same columns.
std::vector<PixelRect> tile_rectangles(const TileMarks& t) {
  std::vector<PixelRect> out;
  std::vector<std::size_t> open;  // rectangles that reach the previous row
  for (int ty = 0; ty < t.rows; ++ty) {
    std::vector<std::size_t> next;
    for (int tx = 0; tx < t.columns; ++tx) {
      if (!t.at(tx, ty)) continue;
      int end = tx;
      while (end < t.columns && t.at(end, ty)) ++end;
      const auto same = std::find_if(open.begin(), open.end(), [&](std::size_t k) {
        return out[k].x0 == tx && out[k].x1 == end;
      });
      if (same != open.end()) {
        out[*same].y1 = ty + 1;
        next.push_back(*same);
      } else {
        out.push_back({tx, ty, end, ty + 1});
        next.push_back(out.size() - 1);
      }
      tx = end;
    }
    open = std::move(next);
  }
  return out;
}

}  // namespace

std::vector<PixelRect> touched_regions(const Painter& painter, int width, int height) {
  std::vector<PixelRect> out = tile_rectangles(touched_tiles(painter, width, height));
  for (PixelRect& r : out)
    r = {r.x0 * kTileSize, r.y0 * kTileSize, std::min(width, r.x1 * kTileSize),
         std::min(height, r.y1 * kTileSize)};
  return out;
}

}  // namespace biped9::render
