// A headless OpenGL context, the render layer's only contact with the windowing backend, and
// the table of OpenGL functions loaded for it (render/gl.hpp). Two backends, both software
// rendering by Mesa's llvmpipe (no display, no GPU needed), each built in when CMake finds it:
// OSMesa, and EGL on the surfaceless platform (EGL_MESA_platform_surfaceless). The
// environment variable BIPED9_GL (osmesa or egl, after MUJOCO_GL) chooses one at run time.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "render/gl.hpp"

namespace biped9::render {

enum class GlBackend { osmesa, egl };

// "osmesa" or "egl", as BIPED9_GL spells it.
const char* gl_backend_name(GlBackend backend);
// The backends of this build, the default first (OSMesa where it is built in); never empty.
const std::vector<GlBackend>& built_gl_backends();
// The backend BIPED9_GL names, or the default when it is unset or empty. Throws InputError
// ("BIPED9_GL = 'x': …, one of osmesa, egl") for any other value.
GlBackend gl_backend_from_environment();

// An OpenGL 4.0 (or later) core-profile context. The renderer draws into its own framebuffer
// objects, so the context has no usable default framebuffer of its own.
class GlContext {
 public:
  // Creates the context and makes it current on the calling thread; throws InputError for a
  // bad BIPED9_GL (default argument), std::runtime_error if the backend cannot provide a
  // context or one of the functions of render/gl.hpp.
  explicit GlContext(GlBackend backend = gl_backend_from_environment());
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes this context current on the calling thread.
  void make_current();
  // The functions, to call while this context is current.
  const GlFunctions& functions() const { return functions_; }
  GlBackend backend() const { return backend_; }
  // GL_RENDERER while this context is current: "llvmpipe (LLVM 15.0.6, 256 bits)", say.
  std::string renderer_name() const;

  struct Backend;  // a backend's context (gl_context.cpp)

 private:
  GlBackend backend_;
  std::unique_ptr<Backend> context_;
  GlFunctions functions_;
};

}  // namespace biped9::render
