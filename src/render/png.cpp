// PNG encoding with libpng. The renderer's images are mostly flat colour with anti-aliased
// edges. Measured on a 1280×720 walking frame (CPU time, best of 7): zlib level 1 without row
// filters and with its default strategy takes 4.0 ms for 48 kB: on flat rows deflate's fast
// LZ77 finds long matches against the row itself and the row above. The "up" or "sub" filter
// with Z_RLE: 4.8–5.0 ms, 57 kB; Paeth: 7.4 ms; adaptive filters (PNG_ALL_FILTERS): 15.6 ms
// for 42 kB; level 6: 8.5 ms for 34 kB; Huffman only: 14 ms.
#include "render/png.hpp"

#include <png.h>
#include <zlib.h>

#include <stdexcept>

#include "io/part_file.hpp"

namespace biped9::render {
namespace {

void append_bytes(png_structp png, png_bytep data, png_size_t size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + size);
}

void no_flush(png_structp) {}

}  // namespace

void encode_png(const Image& image, std::vector<std::uint8_t>& out) {
  out.clear();
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("libpng: cannot create a PNG writer");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("libpng: encoding failed");
  }
  png_set_write_fn(png, &out, append_bytes, no_flush);
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 1);
  png_set_compression_strategy(png, Z_DEFAULT_STRATEGY);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_write_info(png, info);
  const std::size_t stride = static_cast<std::size_t>(image.width) * 3;
  for (int y = 0; y < image.height; ++y)
    png_write_row(png, const_cast<png_bytep>(image.rgb.data() + y * stride));
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
}

void write_png(const Image& image, const std::string& path) {
  std::vector<std::uint8_t> bytes;
  encode_png(image, bytes);
  io::write_file(path, bytes);
}

}  // namespace biped9::render
