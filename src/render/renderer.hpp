// A headless drawing surface of fixed size: an OpenGL context, a 4× MSAA framebuffer, the
// painter's shader and a texture per glyph atlas page. Record with painter(), then render() draws
// the recording, resolves the samples and reads the image back, top row first.
#pragma once

#include <memory>

#include "render/color.hpp"
#include "render/font.hpp"
#include "render/gl_context.hpp"
#include "render/image.hpp"
#include "render/painter.hpp"

namespace biped9::render {

class Renderer {
 public:
  static constexpr int kSamples = 4;  // MSAA samples per pixel

  // width × height pixels (1 to kMaxSize each), drawn by `backend` (BIPED9_GL's by default);
  // the font is Font::default_path(). Throws InputError for a bad BIPED9_GL,
  // std::runtime_error if OpenGL, the shaders or the font fail.
  Renderer(int width, int height, GlBackend backend = gl_backend_from_environment());
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  static constexpr int kMaxSize = 8192;

  int width() const { return width_; }
  int height() const { return height_; }
  Painter& painter() { return painter_; }
  Font& font() { return font_; }
  const GlContext& context() const { return context_; }

  // Clears to `background` (opaque), draws the painter's recording, resolves and reads the
  // pixels into `out` (resized to width × height); the painter is cleared afterwards.
  void render(Color background, Image& out);

 private:
  // The constructor's steps and render()'s (renderer.cpp).
  void create_framebuffers();
  void create_painter_program();
  void gl_pixel_store();
  void create_atlas_page();
  void upload_recording();
  void draw_batches();
  void set_batch_state(const Batch& batch);
  void resolve_touched(Color background);
  void read_back(Image& out);
  // Clears the bound framebuffer to `background` and the painter's background fills.
  void clear_background(Color background);

  int width_, height_;
  GlContext context_;
  Font font_;
  Painter painter_;
  struct GlObjects;  // the names of the framebuffers, buffers, program and texture
  std::unique_ptr<GlObjects> objects_;
};

}  // namespace biped9::render
