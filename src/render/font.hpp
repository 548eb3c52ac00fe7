// Text through FreeType: glyphs are rasterized on first use, at any pixel size, into 8-bit
// coverage atlas pages that the renderer uploads as textures; a page that is full starts the
// next, so the atlas never fills. Sizes and metrics in pixels.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace biped9::render {

// One rasterized glyph: its bitmap in the atlas and its placement relative to the pen.
struct Glyph {
  int page = 0;                  // the atlas page holding its bitmap
  int atlas_x = 0, atlas_y = 0;  // top-left texel of the bitmap in the page
  int width = 0, height = 0;     // bitmap size
  int left = 0, top = 0;         // bitmap's top-left corner: `left` right of, `top` above the pen
  float advance = 0;             // pen advance
};

// The code points of a UTF-8 string; a malformed byte decodes to U+FFFD.
std::u32string decode_utf8(std::string_view text);

class Font {
 public:
  static constexpr int kAtlasSize = 1024;  // texels per side of a page

  // Loads the TrueType file; throws std::runtime_error if FreeType cannot read it.
  explicit Font(const std::string& path);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  // DejaVu Sans: $BIPED9_FONT if set, else DejaVuSans.ttf from the first of the usual font
  // directories (Debian's fonts-dejavu-core first) that has it; throws std::runtime_error
  // naming the places looked in.
  static std::string default_path();

  // The glyph of `code` at `size_px` (the em size in pixels), rasterized on first use; throws
  // std::runtime_error for a bitmap larger than a page (an em of more than about 800 pixels,
  // beyond what the renderer's sizes ask: 30 × 8192 / 720 ≈ 342).
  const Glyph& glyph(char32_t code, int size_px);
  // Extra advance between two glyphs (usually ≤ 0), pixels.
  float kerning(char32_t left, char32_t right, int size_px);
  float ascender(int size_px);   // above the baseline, pixels (> 0)
  float descender(int size_px);  // below the baseline, pixels (> 0)
  // Advance width of a one-line string.
  float width(std::string_view utf8, int size_px);

  // The pages, kAtlasSize² coverage each, and how often each has changed (a glyph added).
  std::size_t pages() const { return pages_.size(); }
  const std::vector<std::uint8_t>& atlas_page(std::size_t k) const { return pages_[k].texels; }
  std::uint64_t page_revision(std::size_t k) const { return pages_[k].revision; }

 private:
  void set_size(int size_px);

  void* library_ = nullptr;  // FT_Library
  void* face_ = nullptr;     // FT_Face
  int size_px_ = 0;
  std::unordered_map<std::uint64_t, Glyph> glyphs_;
  struct Page {
    std::vector<std::uint8_t> texels;
    std::uint64_t revision = 0;
  };
  std::vector<Page> pages_;
  int shelf_x_ = 0, shelf_y_ = 0, shelf_height_ = 0;  // shelf packing cursor on the last page
};

}  // namespace biped9::render
