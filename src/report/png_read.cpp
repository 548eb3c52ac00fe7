#include "report/png_read.hpp"

#include <png.h>

#include "sim/input_error.hpp"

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

}  // namespace biped9::report
