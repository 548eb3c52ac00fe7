// Decoding the render and report layers' files in the tests, with the libraries' own decoders:
// PNG through libpng's simplified API, WebP stills through libwebp's WebPDecodeRGBA, animated
// WebP through its WebPAnimDecoder (libwebpdemux), gzip through zlib.
#pragma once

#include <png.h>
#include <webp/decode.h>
#include <webp/demux.h>
#include <zlib.h>

#include <cstdint>
#include <string>
#include <vector>

#include "render/image.hpp"

namespace biped9::test {

// A PNG file as 8-bit RGB, rows top to bottom; an empty image if libpng cannot read it.
inline render::Image read_png(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) return {};
  png.format = PNG_FORMAT_RGB;
  render::Image image;
  image.resize(static_cast<int>(png.width), static_cast<int>(png.height));
  if (!png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr)) return {};
  return image;
}

// `image` as 8-bit RGBA, opaque: what a decoder gives back for it.
inline std::vector<std::uint8_t> opaque_rgba(const render::Image& image) {
  std::vector<std::uint8_t> out;
  out.reserve(image.rgb.size() / 3 * 4);
  for (std::size_t i = 0; i < image.rgb.size(); i += 3)
    out.insert(out.end(), {image.rgb[i], image.rgb[i + 1], image.rgb[i + 2], 255});
  return out;
}

// A WebP still as 8-bit RGBA, rows top to bottom; empty if libwebp cannot decode it.
inline std::vector<std::uint8_t> read_webp_still(const std::string& bytes) {
  int width = 0, height = 0;
  const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
  std::uint8_t* rgba = WebPDecodeRGBA(data, bytes.size(), &width, &height);
  if (!rgba) return {};
  std::vector<std::uint8_t> out(rgba, rgba + std::size_t{4} * width * height);
  WebPFree(rgba);
  return out;
}

// A gzip file's content; "" if zlib cannot inflate it whole.
inline std::string gunzip(const std::string& bytes) {
  z_stream z{};
  if (inflateInit2(&z, 15 + 16) != Z_OK) return "";
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  z.avail_in = static_cast<uInt>(bytes.size());
  std::string out;
  char buffer[1 << 16];
  int status = Z_OK;
  while (status == Z_OK) {
    z.next_out = reinterpret_cast<Bytef*>(buffer);
    z.avail_out = sizeof buffer;
    status = inflate(&z, Z_NO_FLUSH);
    out.append(buffer, sizeof buffer - z.avail_out);
  }
  inflateEnd(&z);
  return status == Z_STREAM_END && z.avail_in == 0 ? out : "";
}

// An animated WebP decoded frame by frame: each frame the whole canvas in RGBA, with the time
// it ends at (WebPAnimDecoder's timestamp: the sum of the durations up to it), ms.
struct WebpAnimation {
  bool ok = false;  // false: libwebp could not decode it
  int width = 0, height = 0;
  std::uint32_t loop_count = 0, frame_count = 0;
  std::vector<std::vector<std::uint8_t>> frames;
  std::vector<int> end_ms;
};

inline WebpAnimation read_webp(const std::string& bytes) {
  WebpAnimation out;
  const WebPData data{reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()};
  WebPAnimDecoderOptions options;
  if (!WebPAnimDecoderOptionsInit(&options)) return out;
  options.color_mode = MODE_RGBA;
  options.use_threads = 0;
  WebPAnimDecoder* decoder = WebPAnimDecoderNew(&data, &options);
  if (!decoder) return out;
  WebPAnimInfo info;
  if (WebPAnimDecoderGetInfo(decoder, &info)) {
    out.width = static_cast<int>(info.canvas_width);
    out.height = static_cast<int>(info.canvas_height);
    out.loop_count = info.loop_count;
    out.frame_count = info.frame_count;
    out.ok = true;
    const std::size_t size = std::size_t{info.canvas_width} * info.canvas_height * 4;
    while (WebPAnimDecoderHasMoreFrames(decoder)) {
      std::uint8_t* rgba = nullptr;
      int timestamp = 0;
      if (!WebPAnimDecoderGetNext(decoder, &rgba, &timestamp)) {
        out.ok = false;
        break;
      }
      out.frames.emplace_back(rgba, rgba + size);
      out.end_ms.push_back(timestamp);
    }
  }
  WebPAnimDecoderDelete(decoder);
  return out;
}

}  // namespace biped9::test
