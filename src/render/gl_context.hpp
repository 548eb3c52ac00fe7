// A headless OpenGL context, the render layer's only contact with the windowing backend
// (OSMesa: software rendering by llvmpipe, no display, no GPU). Replacing OSMesa with another
// headless backend (EGL with a surfaceless platform, say) means replacing gl_context.cpp.
#pragma once

#include <memory>

namespace biped9::render {

// An OpenGL 4.0 (or later) core-profile context. The renderer draws into its own framebuffer
// objects, so the context has no usable default framebuffer of its own.
class GlContext {
 public:
  // Creates the context and makes it current on the calling thread; throws std::runtime_error
  // if the backend cannot provide one.
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes this context current on the calling thread.
  void make_current();

 private:
  struct Backend;
  std::unique_ptr<Backend> backend_;
};

}  // namespace biped9::render
