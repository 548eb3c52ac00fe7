// Animated WebP with libwebp. Settings measured on the walk's 160 frames at 640×360 (one thread,
// import, encode and assembly per frame, after a warm-up, on a busy 2-core machine): the lossless
// preset level 1 takes 3.6–4.0 ms for 7.1 kB a frame; level 0 4.3 ms for 33 kB, level 2 7.3 ms for
// 6.5 kB, level 3 18 ms for 5.9 kB, level 5 29 ms for 5.9 kB (PNG at zlib level 1: 19 kB).
// Key frames cost more: every frame a key frame (kmax 1) took 12 ms for 39 kB at level 0, so the
// encoder's default for lossless (no key frames inserted, frames as changed rectangles) stays.
#include "render/webp.hpp"

#include <webp/encode.h>
#include <webp/mux.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace biped9::render {
namespace {

constexpr int kLosslessLevel = 1;  // WebPConfigLosslessPreset: 0 fastest … 9 smallest

// The lossless settings of both stills and animations; false on a libwebp version mismatch.
bool lossless_config(WebPConfig& config) {
  if (!WebPConfigInit(&config) || !WebPConfigLosslessPreset(&config, kLosslessLevel)) return false;
  config.exact = 1;  // keep the colour of transparent pixels too: the pixels as given
  return true;
}

// `picture` (initialised, use_argb) holding `image`'s pixels at its size.
bool import_image(WebPPicture& picture, const Image& image) {
  picture.use_argb = 1;
  picture.width = image.width;
  picture.height = image.height;
  return WebPPictureImportRGB(&picture, image.rgb.data(), image.width * 3) != 0;
}

}  // namespace

void encode_webp(const Image& image, std::vector<std::uint8_t>& out) {
  WebPConfig config;
  WebPPicture picture;
  if (!WebPPictureInit(&picture) || !lossless_config(config))
    throw std::runtime_error("libwebp: version mismatch");
  WebPMemoryWriter writer;
  WebPMemoryWriterInit(&writer);
  picture.writer = WebPMemoryWrite;
  picture.custom_ptr = &writer;
  const bool ok = import_image(picture, image) && WebPEncode(&config, &picture);
  const int error = picture.error_code;
  WebPPictureFree(&picture);
  if (ok) out.assign(writer.mem, writer.mem + writer.size);
  WebPMemoryWriterClear(&writer);
  if (!ok)
    throw std::runtime_error("libwebp: cannot encode an image (error " + std::to_string(error) +
                             ")");
}

long long frame_timestamp_ms(std::size_t k, double fps) {
  return std::llround(1000.0 * static_cast<double>(k) / fps);
}

struct WebpAnimation::State {
  WebPAnimEncoder* encoder = nullptr;
  WebPConfig config;
  WebPPicture picture;
  double fps = 0;
  std::size_t frames = 0;

  ~State() {
    WebPPictureFree(&picture);
    WebPAnimEncoderDelete(encoder);
  }
  [[noreturn]] void fail(const std::string& what) const {
    const char* error = encoder ? WebPAnimEncoderGetError(encoder) : nullptr;
    throw std::runtime_error("libwebp: " + what +
                             (error && *error ? ": " + std::string(error) : ""));
  }
};

WebpAnimation::WebpAnimation(int width, int height, double fps) : state_(new State) {
  State& s = *state_;
  s.fps = fps;
  if (!WebPPictureInit(&s.picture) || !lossless_config(s.config)) s.fail("version mismatch");
  WebPAnimEncoderOptions options;
  if (!WebPAnimEncoderOptionsInit(&options)) s.fail("version mismatch");
  options.anim_params.loop_count = 0;  // forever
  s.encoder = WebPAnimEncoderNew(width, height, &options);
  if (!s.encoder) s.fail("cannot create an animation encoder");
}

WebpAnimation::~WebpAnimation() = default;

void WebpAnimation::add(const Image& frame) {
  State& s = *state_;
  if (!import_image(s.picture, frame)) s.fail("cannot import a frame");
  if (!WebPAnimEncoderAdd(s.encoder, &s.picture,
                          static_cast<int>(frame_timestamp_ms(s.frames, s.fps)), &s.config))
    s.fail("cannot encode frame " + std::to_string(s.frames));
  ++s.frames;
}

std::vector<std::uint8_t> WebpAnimation::finish() {
  State& s = *state_;
  WebPData data;
  WebPDataInit(&data);
  if (!WebPAnimEncoderAdd(s.encoder, nullptr, static_cast<int>(frame_timestamp_ms(s.frames, s.fps)),
                          nullptr) ||
      !WebPAnimEncoderAssemble(s.encoder, &data))
    s.fail("cannot assemble the animation");
  std::vector<std::uint8_t> out(data.bytes, data.bytes + data.size);
  WebPDataClear(&data);
  return out;
}

}  // namespace biped9::render
