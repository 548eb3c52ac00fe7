// The backends of GlContext, each an OpenGL 4.0 core profile (per-sample shading for
// single-coverage groups) rendered by llvmpipe, with LP_NUM_THREADS rasterizer threads
// (default: one per core; the environment variable is left to the user):
// - OSMesa (its library opened by the first context): OSMesaCreateContextAttribs, current on
//   a 1×1 RGBA buffer that is never drawn to;
// - EGL: the surfaceless platform (EGL_MESA_platform_surfaceless), a context without config
//   (EGL_KHR_no_config_context) current without surface (EGL_KHR_surfaceless_context). Mesa
//   picks a GPU's render node when /dev/dri has one, unless LIBGL_ALWAYS_SOFTWARE=1.
// Either backend's GetProcAddress fills the function table of render/gl.hpp.
// BIPED9_HAVE_OSMESA and BIPED9_HAVE_EGL (src/render/CMakeLists.txt) say which are built in.
#include "render/gl_context.hpp"

#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "io/input_error.hpp"

#if BIPED9_HAVE_OSMESA
#include <GL/osmesa.h>
#include <dlfcn.h>
#endif
#if BIPED9_HAVE_EGL
#include <EGL/egl.h>
#include <EGL/eglext.h>
#endif

namespace biped9::render {

// A backend's context: current on demand, and its functions by name.
struct GlContext::Backend {
  using Proc = void (*)();
  virtual ~Backend() = default;
  virtual void make_current() = 0;
  virtual Proc proc(const char* name) const = 0;
};

namespace {

#if BIPED9_HAVE_OSMESA
// libOSMesa's entry points, the library opened (by its SONAME, src/render/CMakeLists.txt) on
// the first OSMesa context rather than linked, and never closed: it brings LLVM, which would
// otherwise load into every process, rendering or not.
struct OsmesaLibrary {
  decltype(&OSMesaCreateContextAttribs) create_context_attribs;
  decltype(&OSMesaDestroyContext) destroy_context;
  decltype(&OSMesaMakeCurrent) make_current;
  decltype(&OSMesaGetProcAddress) get_proc_address;
};

template <typename F>
void find_symbol(void* library, const char* name, F& f) {
  f = reinterpret_cast<F>(dlsym(library, name));
  if (!f) throw std::runtime_error(std::string("OSMesa: " BIPED9_OSMESA_SONAME " has no ") + name);
}

const OsmesaLibrary& osmesa_library() {
  static const OsmesaLibrary library = [] {
    void* handle = dlopen(BIPED9_OSMESA_SONAME, RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw std::runtime_error(std::string("OSMesa: cannot load ") + dlerror());
    OsmesaLibrary l;
    find_symbol(handle, "OSMesaCreateContextAttribs", l.create_context_attribs);
    find_symbol(handle, "OSMesaDestroyContext", l.destroy_context);
    find_symbol(handle, "OSMesaMakeCurrent", l.make_current);
    find_symbol(handle, "OSMesaGetProcAddress", l.get_proc_address);
    return l;
  }();
  return library;
}

struct OsmesaBackend final : GlContext::Backend {
  const OsmesaLibrary& osmesa = osmesa_library();
  OSMesaContext context = nullptr;
  unsigned char buffer[4] = {};  // the unused default framebuffer, 1×1 RGBA

  OsmesaBackend() {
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
    context = osmesa.create_context_attribs(attributes, nullptr);
    if (!context)
      throw std::runtime_error("OSMesa: cannot create an OpenGL 4.0 core-profile context");
  }
  ~OsmesaBackend() override { osmesa.destroy_context(context); }

  void make_current() override {
    if (!osmesa.make_current(context, buffer, GL_UNSIGNED_BYTE, 1, 1))
      throw std::runtime_error("OSMesa: cannot make the OpenGL context current");
  }
  Proc proc(const char* name) const override { return osmesa.get_proc_address(name); }
};
#endif

#if BIPED9_HAVE_EGL
// Whether the space-separated list `extensions` holds `name`.
bool has_extension(const char* extensions, const char* name) {
  const std::size_t n = std::strlen(name);
  for (const char* p = extensions; p && (p = std::strstr(p, name)); p += n)
    if ((p == extensions || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

// The surfaceless display, initialized once for the process: the contexts of all threads
// share it, and an eglTerminate would end every one of them (Mesa terminates it at exit).
EGLDisplay surfaceless_display() {
  static const EGLDisplay display = [] {
    if (!has_extension(eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS),
                       "EGL_MESA_platform_surfaceless"))
      throw std::runtime_error(
          "EGL: no EGL_MESA_platform_surfaceless (Mesa's libEGL_mesa is not installed)");
    const EGLDisplay d =
        eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d == EGL_NO_DISPLAY || !eglInitialize(d, nullptr, nullptr))
      throw std::runtime_error("EGL: cannot initialize the surfaceless display");
    return d;
  }();
  return display;
}

struct EglBackend final : GlContext::Backend {
  EGLDisplay display = surfaceless_display();
  EGLContext context = EGL_NO_CONTEXT;

  EglBackend() {
    const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
    for (const char* needed : {"EGL_KHR_no_config_context", "EGL_KHR_surfaceless_context"})
      if (!has_extension(extensions, needed))
        throw std::runtime_error(std::string("EGL: the surfaceless display lacks ") + needed);
    const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                 4,
                                 EGL_CONTEXT_MINOR_VERSION,
                                 0,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                 EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                 EGL_NONE};
    if (eglBindAPI(EGL_OPENGL_API))  // per thread
      context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
    if (context == EGL_NO_CONTEXT)
      throw std::runtime_error("EGL: cannot create an OpenGL 4.0 core-profile context");
  }
  ~EglBackend() override {
    if (eglGetCurrentContext() == context)
      eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display, context);
  }

  void make_current() override {
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
      throw std::runtime_error("EGL: cannot make the OpenGL context current");
  }
  Proc proc(const char* name) const override { return eglGetProcAddress(name); }
};
#endif

std::unique_ptr<GlContext::Backend> create_backend(GlBackend backend) {
  switch (backend) {
#if BIPED9_HAVE_OSMESA
    case GlBackend::osmesa:
      return std::make_unique<OsmesaBackend>();
#endif
#if BIPED9_HAVE_EGL
    case GlBackend::egl:
      return std::make_unique<EglBackend>();
#endif
    default:
      throw std::runtime_error(std::string("OpenGL: this build has no ") +
                               gl_backend_name(backend) + " backend");
  }
}

}  // namespace

const char* gl_backend_name(GlBackend backend) {
  return backend == GlBackend::osmesa ? "osmesa" : "egl";
}

const std::vector<GlBackend>& built_gl_backends() {
  static const std::vector<GlBackend> backends = {
#if BIPED9_HAVE_OSMESA
    GlBackend::osmesa,
#endif
#if BIPED9_HAVE_EGL
    GlBackend::egl,
#endif
  };
  return backends;
}

GlBackend gl_backend_from_environment() {
  const char* value = std::getenv("BIPED9_GL");
  if (!value || !*value) return built_gl_backends().front();
  std::string allowed;
  for (GlBackend b : built_gl_backends()) {
    if (std::strcmp(value, gl_backend_name(b)) == 0) return b;
    allowed += (allowed.empty() ? "" : ", ") + std::string(gl_backend_name(b));
  }
  throw InputError(std::string("BIPED9_GL = '") + value + "': not an OpenGL backend of this " +
                   "build, one of " + allowed +
                   " (or unset: " + gl_backend_name(built_gl_backends().front()) + ")");
}

GlContext::GlContext(GlBackend backend) : backend_(backend), context_(create_backend(backend)) {
  make_current();
  const char* where = backend == GlBackend::osmesa ? "OSMesa" : "EGL";
#define BIPED9_GL_LOAD(type, name)                                 \
  functions_.name = reinterpret_cast<type>(context_->proc(#name)); \
  if (!functions_.name)                                            \
    throw std::runtime_error(std::string(where) + ": no OpenGL function " #name);
  BIPED9_GL_FUNCTIONS(BIPED9_GL_LOAD)
#undef BIPED9_GL_LOAD
}

GlContext::~GlContext() = default;

void GlContext::make_current() {
  context_->make_current();
}

std::string GlContext::renderer_name() const {
  const GLubyte* name = functions_.glGetString(GL_RENDERER);
  return name ? reinterpret_cast<const char*>(name) : "";
}

}  // namespace biped9::render

// OSMesa keeps the buffer of every OSMesaMakeCurrent in a global list that it never frees.
// LeakSanitizer (the asan preset) reads these hooks: that leak is suppressed, silently, so that
// commands keep their stderr to themselves. And Mesa, opened at run time, keeps its thread-local
// state in dynamic TLS, whose __tls_get_addr interceptor (compiler-rt before LLVM 17) takes a
// block that happens to start 16 bytes past a page boundary for one with a glibc 2.19 header and
// reads the words before it: LeakSanitizer's tracer then faults at exit now and then ("Tracer
// caught signal 11"). intercept_tls_get_addr=0 leaves that interceptor out. Unused without
// LeakSanitizer.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}
extern "C" const char* __lsan_default_options() {
  return "print_suppressions=0:intercept_tls_get_addr=0";
}
