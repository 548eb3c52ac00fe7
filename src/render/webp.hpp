// Lossless WebP through libwebp: stills (WebPEncode) and looping animations through
// WebPAnimEncoder (libwebpmux), whose frames are encoded as they are added (only the encoded
// bytes are kept). Both at the same lossless settings, the pixels exactly as given.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "render/image.hpp"

namespace biped9::render {

// The time frame k starts at, in whole milliseconds: 1000 k / fps rounded to the nearest (halves
// up). Rounding the accumulated time, not each frame's duration, keeps the error under 0.5 ms
// however many frames: at 30 fps the frames last 33, 34, 33, 33, 34, 33, … ms and n frames last
// round(1000 n / fps) ms.
long long frame_timestamp_ms(std::size_t k, double fps);

// Encodes `image` as a lossless WebP still into `out` (replaced). Throws std::runtime_error
// naming libwebp's error.
void encode_webp(const Image& image, std::vector<std::uint8_t>& out);

// Encodes each frame as the rectangle that changed since the one before: the smaller file.
class WebpAnimation {
 public:
  // width × height pixels, `fps` frames per second (above 0, at most 1000: every frame then
  // lasts at least 1 ms). Throws std::runtime_error if libwebp cannot start.
  WebpAnimation(int width, int height, double fps);
  ~WebpAnimation();
  WebpAnimation(const WebpAnimation&) = delete;
  WebpAnimation& operator=(const WebpAnimation&) = delete;

  // Encodes `frame` (of the animation's size) as the next frame, losslessly. A frame equal to
  // the one before it is merged into it by libwebp (one frame, shown for both durations).
  // Throws std::runtime_error naming libwebp's error.
  void add(const Image& frame);
  // The file: every frame added, then the last one's duration; call once, after the last add.
  std::vector<std::uint8_t> finish();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace biped9::render
