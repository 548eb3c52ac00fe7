#include "report/png_read.hpp"

#include <png.h>
#include <webp/decode.h>

#include <fstream>
#include <iterator>
#include <vector>

#include "io/input_error.hpp"

namespace biped9::report {
namespace {

std::vector<std::uint8_t> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot be read");
  return {std::istreambuf_iterator<char>(in), {}};
}

render::Image decode_png(const std::vector<std::uint8_t>& bytes, const std::string& name) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size()))
    throw InputError(name + ": cannot read the PNG: " + png.message);
  png.format = PNG_FORMAT_RGB;
  render::Image out;
  out.resize(static_cast<int>(png.width), static_cast<int>(png.height));
  const png_color white{255, 255, 255};
  if (!png_image_finish_read(&png, &white, out.rgb.data(), 0, nullptr)) {
    const std::string message = png.message;
    png_image_free(&png);
    throw InputError(name + ": cannot read the PNG: " + message);
  }
  return out;
}

render::Image decode_webp(const std::vector<std::uint8_t>& bytes, const std::string& name) {
  int width = 0, height = 0;
  if (!WebPGetInfo(bytes.data(), bytes.size(), &width, &height))
    throw InputError(name + ": cannot read the WebP: not a WebP still");
  render::Image out;
  out.resize(width, height);
  if (!WebPDecodeRGBInto(bytes.data(), bytes.size(), out.rgb.data(), out.rgb.size(), width * 3))
    throw InputError(name + ": cannot read the WebP: libwebp cannot decode it");
  return out;
}

}  // namespace

render::Image read_png(const std::string& path) {
  return decode_png(file_bytes(path), path);
}

render::Image read_webp(const std::string& path) {
  return decode_webp(file_bytes(path), path);
}

render::Image read_image(const std::string& path) {
  return decode_image(file_bytes(path), path);
}

render::Image decode_image(const std::vector<std::uint8_t>& bytes, const std::string& name) {
  const bool webp = name.size() >= 5 && name.compare(name.size() - 5, 5, ".webp") == 0;
  return webp ? decode_webp(bytes, name) : decode_png(bytes, name);
}

}  // namespace biped9::report
