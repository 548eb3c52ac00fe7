// FreeType glyphs in shelf-packed atlas pages: glyphs are placed left to right on the current
// shelf, a new shelf starts below the tallest glyph of the previous one, a new page when the
// page has no room below; one texel of padding
// keeps linear filtering from bleeding between neighbours. Light hinting (vertical only) with
// integer advances, so text snapped to whole pixels stays crisp.
#include "render/font.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace biped9::render {
namespace {

constexpr int kPadding = 1;  // texels around each glyph

FT_Face face_of(void* face) {
  return static_cast<FT_Face>(face);
}

}  // namespace

std::u32string decode_utf8(std::string_view text) {
  std::u32string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto byte = static_cast<unsigned char>(text[i]);
    int length = 0;  // bytes of the sequence, 0 for a byte that cannot start one
    char32_t code = 0;
    if (byte < 0x80) {
      length = 1;
      code = byte;
    } else if ((byte & 0xe0) == 0xc0) {
      length = 2;
      code = byte & 0x1f;
    } else if ((byte & 0xf0) == 0xe0) {
      length = 3;
      code = byte & 0x0f;
    } else if ((byte & 0xf8) == 0xf0) {
      length = 4;
      code = byte & 0x07;
    }
    bool valid = length > 0 && i + length <= text.size();
    for (int k = 1; valid && k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      valid = (next >> 6) == 0x2;
      code = (code << 6) | (next & 0x3f);
    }
    out.push_back(valid ? code : U'\uFFFD');
    i += valid ? length : 1;
  }
  return out;
}

Font::Font(const std::string& path) : pages_(1) {
  pages_[0].texels.resize(static_cast<std::size_t>(kAtlasSize) * kAtlasSize);
  FT_Library library = nullptr;
  if (FT_Init_FreeType(&library) != 0) throw std::runtime_error("FreeType: cannot initialize");
  library_ = library;
  FT_Face face = nullptr;
  if (const FT_Error error = FT_New_Face(library, path.c_str(), 0, &face)) {
    FT_Done_FreeType(library);
    throw std::runtime_error("FreeType: cannot load the font " + path + " (error " +
                             std::to_string(error) + ")");
  }
  face_ = face;
}

Font::~Font() {
  FT_Done_Face(face_of(face_));
  FT_Done_FreeType(static_cast<FT_Library>(library_));
}

std::string Font::default_path() {
  if (const char* env = std::getenv("BIPED9_FONT"); env && *env) {
    if (!std::filesystem::is_regular_file(env))
      throw std::runtime_error(std::string("BIPED9_FONT=") + env + ": no such font file");
    return env;
  }
  static constexpr std::array<const char*, 6> kDirectories = {
      "/usr/share/fonts/truetype/dejavu",  // Debian, Ubuntu (fonts-dejavu-core)
      "/usr/share/fonts/TTF",              // Arch
      "/usr/share/fonts/dejavu-sans-fonts",
      "/usr/share/fonts/dejavu",  // Fedora, openSUSE
      "/usr/local/share/fonts",
      "/usr/share/fonts/truetype",
  };
  std::string looked;
  for (const char* directory : kDirectories) {
    const std::filesystem::path file = std::filesystem::path(directory) / "DejaVuSans.ttf";
    if (std::filesystem::is_regular_file(file)) return file.string();
    looked += (looked.empty() ? "" : ", ") + std::string(directory);
  }
  throw std::runtime_error("font DejaVuSans.ttf not found in " + looked +
                           " (install fonts-dejavu-core, or set BIPED9_FONT to a .ttf file)");
}

void Font::set_size(int size_px) {
  if (size_px == size_px_) return;
  if (size_px <= 0 || FT_Set_Pixel_Sizes(face_of(face_), 0, size_px) != 0)
    throw std::runtime_error("FreeType: cannot set the font size to " + std::to_string(size_px));
  size_px_ = size_px;
}

const Glyph& Font::glyph(char32_t code, int size_px) {
  const std::uint64_t key = (static_cast<std::uint64_t>(size_px) << 32) | code;
  if (const auto found = glyphs_.find(key); found != glyphs_.end()) return found->second;

  // Rasterize the glyph (the font's .notdef box when it has none for `code`).
  set_size(size_px);
  const FT_Face face = face_of(face_);
  if (FT_Load_Char(face, code, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) != 0)
    throw std::runtime_error("FreeType: cannot render U+" + std::to_string(code));
  const FT_GlyphSlot slot = face->glyph;
  const FT_Bitmap& bitmap = slot->bitmap;
  Glyph g;
  g.width = static_cast<int>(bitmap.width);
  g.height = static_cast<int>(bitmap.rows);
  g.left = slot->bitmap_left;
  g.top = slot->bitmap_top;
  g.advance = static_cast<float>(slot->advance.x) / 64.0f;

  // Place it on the current shelf, on a new one below, or on a new page.
  if (g.width + 2 * kPadding > kAtlasSize || g.height + 2 * kPadding > kAtlasSize)
    throw std::runtime_error("a glyph of " + std::to_string(g.width) + "×" +
                             std::to_string(g.height) + " pixels is larger than an atlas page (" +
                             std::to_string(kAtlasSize) + "² texels)");
  if (shelf_x_ + g.width + kPadding > kAtlasSize) {
    shelf_x_ = 0;
    shelf_y_ += shelf_height_;
    shelf_height_ = 0;
  }
  if (shelf_y_ + g.height + 2 * kPadding > kAtlasSize) {
    pages_.push_back(
        {std::vector<std::uint8_t>(static_cast<std::size_t>(kAtlasSize) * kAtlasSize), 0});
    shelf_x_ = shelf_y_ = shelf_height_ = 0;
  }
  Page& page = pages_.back();
  g.page = static_cast<int>(pages_.size() - 1);
  g.atlas_x = shelf_x_ + kPadding;
  g.atlas_y = shelf_y_ + kPadding;
  for (int row = 0; row < g.height; ++row)
    std::copy_n(bitmap.buffer + row * bitmap.pitch, g.width,
                page.texels.begin() + (g.atlas_y + row) * kAtlasSize + g.atlas_x);
  shelf_x_ += g.width + kPadding;
  shelf_height_ = std::max(shelf_height_, g.height + 2 * kPadding);
  ++page.revision;
  return glyphs_.emplace(key, g).first->second;
}

float Font::kerning(char32_t left, char32_t right, int size_px) {
  const FT_Face face = face_of(face_);
  if (!FT_HAS_KERNING(face)) return 0;
  set_size(size_px);
  FT_Vector delta{};
  FT_Get_Kerning(face, FT_Get_Char_Index(face, left), FT_Get_Char_Index(face, right),
                 FT_KERNING_DEFAULT, &delta);
  return static_cast<float>(delta.x) / 64.0f;
}

float Font::ascender(int size_px) {
  set_size(size_px);
  return static_cast<float>(face_of(face_)->size->metrics.ascender) / 64.0f;
}

float Font::descender(int size_px) {
  set_size(size_px);
  return -static_cast<float>(face_of(face_)->size->metrics.descender) / 64.0f;
}

float Font::width(std::string_view utf8, int size_px) {
  const std::u32string codes = decode_utf8(utf8);
  float w = 0;
  for (std::size_t i = 0; i < codes.size(); ++i) {
    w += glyph(codes[i], size_px).advance;
    if (i + 1 < codes.size()) w += kerning(codes[i], codes[i + 1], size_px);
  }
  return w;
}

}  // namespace biped9::render
