// OSMesa backend of GlContext: OSMesaCreateContextAttribs with a core profile of version 4.0
// (per-sample shading for single-coverage groups), current on a 1×1 RGBA buffer that is never
// drawn to. llvmpipe rasterizes with LP_NUM_THREADS threads (default: one per core); the
// environment variable is left to the user.
#include "render/gl_context.hpp"

#include <GL/osmesa.h>

#include <array>
#include <stdexcept>

namespace biped9::render {

struct GlContext::Backend {
  OSMesaContext context = nullptr;
  std::array<unsigned char, 4> buffer{};  // the unused default framebuffer, 1×1 RGBA
};

GlContext::GlContext() : backend_(std::make_unique<Backend>()) {
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            4,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            0,
                            0};
  backend_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!backend_->context)
    throw std::runtime_error("OSMesa: cannot create an OpenGL 4.0 core-profile context");
  make_current();
}

GlContext::~GlContext() {
  OSMesaDestroyContext(backend_->context);
}

void GlContext::make_current() {
  if (!OSMesaMakeCurrent(backend_->context, backend_->buffer.data(), GL_UNSIGNED_BYTE, 1, 1))
    throw std::runtime_error("OSMesa: cannot make the OpenGL context current");
}

}  // namespace biped9::render

// OSMesa keeps the buffer of every OSMesaMakeCurrent in a global list that it never frees.
// LeakSanitizer (the asan preset) reads these hooks: that leak is suppressed, silently, so that
// commands keep their stderr to themselves. Unused without LeakSanitizer.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}
extern "C" const char* __lsan_default_options() {
  return "print_suppressions=0";
}
