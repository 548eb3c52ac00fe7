#include "report/png_read.hpp"

#include <png.h>
#include <webp/decode.h>

#include <fstream>
#include <iterator>
#include <vector>

#include "io/input_error.hpp"

namespace biped9::report {

render::Image read_png(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str()))
    throw InputError(path + ": cannot read the PNG: " + png.message);
  png.format = PNG_FORMAT_RGB;
  render::Image out;
  out.resize(static_cast<int>(png.width), static_cast<int>(png.height));
  const png_color white{255, 255, 255};
  if (!png_image_finish_read(&png, &white, out.rgb.data(), 0, nullptr)) {
    const std::string message = png.message;
    png_image_free(&png);
    throw InputError(path + ": cannot read the PNG: " + message);
  }
  return out;
}

render::Image read_webp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot be read");
  const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), {}};
  int width = 0, height = 0;
  if (!WebPGetInfo(bytes.data(), bytes.size(), &width, &height))
    throw InputError(path + ": cannot read the WebP: not a WebP still");
  render::Image out;
  out.resize(width, height);
  if (!WebPDecodeRGBInto(bytes.data(), bytes.size(), out.rgb.data(), out.rgb.size(), width * 3))
    throw InputError(path + ": cannot read the WebP: libwebp cannot decode it");
  return out;
}

render::Image read_image(const std::string& path) {
  const bool webp = path.size() >= 5 && path.compare(path.size() - 5, 5, ".webp") == 0;
  return webp ? read_webp(path) : read_png(path);
}

}  // namespace biped9::report
