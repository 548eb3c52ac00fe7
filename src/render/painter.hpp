// Records 2-D drawing commands as triangles for the Renderer, in pixel coordinates (x right,
// y down, color.hpp). Later commands draw over earlier ones. Recording needs no OpenGL.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "render/color.hpp"
#include "render/font.hpp"

namespace biped9::render {

// One vertex of the painter's shader (shaders/painter.vert), 15 floats.
struct Vertex {
  float x, y;        // pixels
  float r, g, b, a;  // straight RGBA
  float shape[4];    // capsule: endpoints (ax, ay, bx, by); ring: centre (x, y)
  float size[2];     // capsule: radius; ring: radius, half line width
  float u, v;        // glyph: atlas coordinates in [0, 1]
  float kind;        // VertexKind
};
enum VertexKind { kFlat = 0, kCapsule = 1, kRing = 2, kGlyph = 3 };

// A run of vertices drawn with the same state.
struct Batch {
  std::size_t first = 0, count = 0;  // vertices
  std::optional<Rect> clip;          // scissor rectangle, pixels
  bool single_coverage = false;      // each sample blended at most once (group opacity)
  int atlas_page = 0;                // the glyphs' Font atlas page
};

// A rectangle of the background in another opaque colour, on whole pixels.
struct BackgroundFill {
  int x = 0, y = 0, width = 0, height = 0;  // pixels
  Color color;
};

enum class HAlign { left, center, right };
enum class VAlign {
  baseline,
  top,
  middle,
  bottom
};  // middle: halfway between ascender and
    // descender
struct TextStyle {
  int size_px = 16;  // em size
  Color color;
  HAlign h = HAlign::left;
  VAlign v = VAlign::baseline;
  bool vertical = false;  // rotated a quarter turn counter-clockwise (reads bottom to top)
};

// The box that Painter::text at `anchor` covers: its advance width by ascender + descender
// (turned for vertical text), pixels; for layout.
Rect text_box(Font& font, Vec2 anchor, std::string_view utf8, const TextStyle& style);

class Painter {
 public:
  explicit Painter(Font& font) : font_(font) { clear(); }

  void clear();  // drops every command and resets the state

  // Paints `r` (rounded to whole pixels) in the opaque `color` before every other command,
  // wherever it is recorded: the renderer clears it rather than draws it, which is cheap.
  void fill_background(const Rect& r, Color color);

  // A segment of the given width with round caps (a disc when a == b).
  void segment(Vec2 a, Vec2 b, float width, Color color);
  void polyline(const std::vector<Vec2>& points, float width, Color color);
  void disc(Vec2 centre, float radius, Color color);
  void ring(Vec2 centre, float radius, float line_width, Color color);  // circle outline
  void triangle(Vec2 a, Vec2 b, Vec2 c, Color color);
  void rect(const Rect& r, Color color);
  // Shaft from `from` to the head, and a triangular head of the given length ending at `to`.
  void arrow(Vec2 from, Vec2 to, float width, float head_length, Color color);
  // One line of UTF-8 text at `anchor` (aligned as the style says); returns its advance width.
  // Glyphs are snapped to whole pixels.
  float text(Vec2 anchor, std::string_view utf8, const TextStyle& style);
  // text() unless its box overlaps one of `taken` or leaves `bounds` (when given); the box is
  // then added to `taken`. Whether it drew.
  bool text_clear_of(Vec2 anchor, std::string_view utf8, const TextStyle& style,
                     std::vector<Rect>& taken, const std::optional<Rect>& bounds = std::nullopt);
  // render::text_box with this painter's font.
  Rect text_box(Vec2 anchor, std::string_view utf8, const TextStyle& style) {
    return render::text_box(font_, anchor, utf8, style);
  }

  // Clips later commands to `clip` (none: the whole image).
  void set_clip(std::optional<Rect> clip);
  // Between begin and end, overlapping shapes cover each sample once: a translucent group
  // reads as one translucent object. Edges are then anti-aliased by MSAA alone.
  void begin_single_coverage();
  void end_single_coverage();

  Font& font() { return font_; }
  const std::vector<Vertex>& vertices() const { return vertices_; }
  const std::vector<Batch>& batches() const { return batches_; }
  const std::vector<BackgroundFill>& background_fills() const { return fills_; }
  // The text_box of every text() recorded, in order: what the layout tests check for overlap.
  const std::vector<Rect>& text_boxes() const { return text_boxes_; }

 private:
  void set_state(std::optional<Rect> clip, bool single_coverage);
  void use_atlas_page(int page);  // a batch of its own when the page changes
  void emit(const Vertex& vertex);
  // Two triangles over the corners p0..p3 (in order around the quad), shared attributes in v.
  void quad(const Vec2 (&corners)[4], Vertex v, const Vec2 (&uv)[4]);

  Font& font_;
  std::vector<Vertex> vertices_;
  std::vector<Batch> batches_;
  std::vector<BackgroundFill> fills_;
  std::vector<Rect> text_boxes_;
};

// Whether two rectangles share interior points (touching edges do not).
bool overlap(const Rect& a, const Rect& b);

// A rectangle of whole pixels, [x0, x1) × [y0, y1).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool operator==(const PixelRect&) const = default;
};

// Rectangles of whole kTileSize² tiles (cut to the image) that cover every pixel the
// painter's triangles can touch in a width × height image; the renderer resolves only these.
inline constexpr int kTileSize = 64;
std::vector<PixelRect> touched_regions(const Painter& painter, int width, int height);

}  // namespace biped9::render
