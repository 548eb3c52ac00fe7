// The renderer's OpenGL side. The painter's vertices go to one stream buffer per frame and are
// drawn batch by batch into a multisampled framebuffer (RGBA8 + 8-bit stencil), blended with
// (src α, 1 − src α). A single-coverage batch clears the stencil, passes a sample only where
// it is still 0 and increments it, and shades per sample with hard edges, so each sample of
// the group is blended once. glBlitFramebuffer resolves the samples into a single-sample
// framebuffer, which glReadPixels copies out as RGB, row 0 first: the painter's y-down pixels
// map to framebuffer rows without a flip, so row 0 is the image's top row.
// The GL calls go through the current context's function table (render/gl.hpp).
// The resolve is llvmpipe's costliest step (about 10 ms of CPU for a whole 1280×720 frame), so
// only the tiles the triangles touched are resolved: elsewhere every sample still holds the
// clear (background and background fills, done as scissored clears), and the single-sample
// framebuffer gets the same clears, so the result is that of a full resolve.
#include "render/renderer.hpp"

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/gl.hpp"
#include "render/shader_sources.hpp"

namespace biped9::render {
namespace {

// Throws with the info log of a shader or program (`get_log` is glGetShaderInfoLog or
// glGetProgramInfoLog) when its status is not ok.
void check_status(GLuint object, GLint ok, void (*get_log)(GLuint, GLsizei, GLsizei*, GLchar*),
                  const std::string& what) {
  if (ok) return;
  char log[2048] = {};
  get_log(object, sizeof log, nullptr, log);
  throw std::runtime_error("OpenGL: cannot " + what + ": " + log);
}

GLuint compile(const GlFunctions& gl, GLenum type, const char* source, const char* name) {
  const GLuint shader = gl.glCreateShader(type);
  gl.glShaderSource(shader, 1, &source, nullptr);
  gl.glCompileShader(shader);
  GLint ok = 0;
  gl.glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  check_status(shader, ok, gl.glGetShaderInfoLog, std::string("compile ") + name);
  return shader;
}

GLuint link_painter_program(const GlFunctions& gl) {
  const GLuint vertex =
      compile(gl, GL_VERTEX_SHADER, shaders::kPainterVert, "shaders/painter.vert");
  const GLuint fragment =
      compile(gl, GL_FRAGMENT_SHADER, shaders::kPainterFrag, "shaders/painter.frag");
  const GLuint program = gl.glCreateProgram();
  gl.glAttachShader(program, vertex);
  gl.glAttachShader(program, fragment);
  gl.glLinkProgram(program);
  gl.glDeleteShader(vertex);
  gl.glDeleteShader(fragment);
  GLint ok = 0;
  gl.glGetProgramiv(program, GL_LINK_STATUS, &ok);
  check_status(program, ok, gl.glGetProgramInfoLog, "link the painter's shaders");
  return program;
}

void check_complete(const GlFunctions& gl, const char* what) {
  if (gl.glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error(std::string("OpenGL: the ") + what + " framebuffer is incomplete");
}

}  // namespace

struct Renderer::GlObjects {
  GLuint msaa_fbo = 0, resolve_fbo = 0;
  GLuint renderbuffers[3] = {};  // MSAA colour, MSAA stencil, resolved colour
  GLuint program = 0, vao = 0, vbo = 0;
  std::vector<GLuint> atlas;                  // a texture per Font atlas page
  std::vector<std::uint64_t> atlas_revision;  // Font::page_revision() of each uploaded page
  GLint viewport_uniform = -1, hard_edges_uniform = -1;
};

Renderer::Renderer(int width, int height, GlBackend backend)
    : width_(width),
      height_(height),
      context_(backend),
      font_(Font::default_path()),
      painter_(font_),
      objects_(std::make_unique<GlObjects>()) {
  if (width < 1 || height < 1 || width > kMaxSize || height > kMaxSize)
    throw std::runtime_error("Renderer: size " + std::to_string(width) + "×" +
                             std::to_string(height) + " is out of range");
  create_framebuffers();
  create_painter_program();
  gl_pixel_store();
}

// Framebuffers: the multisampled target and its resolve.
void Renderer::create_framebuffers() {
  const GlFunctions& gl = context_.functions();
  GlObjects& o = *objects_;
  gl.glGenRenderbuffers(3, o.renderbuffers);
  gl.glBindRenderbuffer(GL_RENDERBUFFER, o.renderbuffers[0]);
  gl.glRenderbufferStorageMultisample(GL_RENDERBUFFER, kSamples, GL_RGBA8, width_, height_);
  gl.glBindRenderbuffer(GL_RENDERBUFFER, o.renderbuffers[1]);
  gl.glRenderbufferStorageMultisample(GL_RENDERBUFFER, kSamples, GL_STENCIL_INDEX8, width_,
                                      height_);
  gl.glBindRenderbuffer(GL_RENDERBUFFER, o.renderbuffers[2]);
  gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
  gl.glGenFramebuffers(1, &o.msaa_fbo);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, o.msaa_fbo);
  gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                               o.renderbuffers[0]);
  gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                               o.renderbuffers[1]);
  check_complete(gl, "multisampled");
  gl.glGenFramebuffers(1, &o.resolve_fbo);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, o.resolve_fbo);
  gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                               o.renderbuffers[2]);
  check_complete(gl, "resolve");
}

// The painter's program and vertex layout (Vertex, shaders/painter.vert).
void Renderer::create_painter_program() {
  const GlFunctions& gl = context_.functions();
  GlObjects& o = *objects_;
  o.program = link_painter_program(gl);
  o.viewport_uniform = gl.glGetUniformLocation(o.program, "u_viewport");
  o.hard_edges_uniform = gl.glGetUniformLocation(o.program, "u_hard_edges");
  gl.glGenVertexArrays(1, &o.vao);
  gl.glBindVertexArray(o.vao);
  gl.glGenBuffers(1, &o.vbo);
  gl.glBindBuffer(GL_ARRAY_BUFFER, o.vbo);
  const struct {
    GLint size;
    std::size_t offset;
  } attributes[] = {{2, offsetof(Vertex, x)},     {4, offsetof(Vertex, r)},
                    {4, offsetof(Vertex, shape)}, {2, offsetof(Vertex, size)},
                    {2, offsetof(Vertex, u)},     {1, offsetof(Vertex, kind)}};
  for (GLuint i = 0; i < std::size(attributes); ++i) {
    gl.glEnableVertexAttribArray(i);
    gl.glVertexAttribPointer(i, attributes[i].size, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                             reinterpret_cast<const void*>(attributes[i].offset));
  }
}

// Rows of bytes, unpadded, in and out.
void Renderer::gl_pixel_store() {
  const GlFunctions& gl = context_.functions();
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.glPixelStorei(GL_PACK_ALIGNMENT, 1);
}

// A glyph atlas page's texture: one 8-bit channel, uploaded when the font has added glyphs.
void Renderer::create_atlas_page() {
  const GlFunctions& gl = context_.functions();
  GlObjects& o = *objects_;
  o.atlas.push_back(0);
  o.atlas_revision.push_back(0);
  gl.glGenTextures(1, &o.atlas.back());
  gl.glBindTexture(GL_TEXTURE_2D, o.atlas.back());
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, Font::kAtlasSize, Font::kAtlasSize, 0, GL_RED,
                  GL_UNSIGNED_BYTE, nullptr);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

Renderer::~Renderer() {
  context_.make_current();
  const GlFunctions& gl = context_.functions();
  GlObjects& o = *objects_;
  gl.glDeleteTextures(static_cast<GLsizei>(o.atlas.size()), o.atlas.data());
  gl.glDeleteBuffers(1, &o.vbo);
  gl.glDeleteVertexArrays(1, &o.vao);
  gl.glDeleteProgram(o.program);
  gl.glDeleteFramebuffers(1, &o.msaa_fbo);
  gl.glDeleteFramebuffers(1, &o.resolve_fbo);
  gl.glDeleteRenderbuffers(3, o.renderbuffers);
}

void Renderer::render(Color background, Image& out) {
  context_.make_current();
  const GlFunctions& gl = context_.functions();
  gl.glBindFramebuffer(GL_FRAMEBUFFER, objects_->msaa_fbo);
  gl.glViewport(0, 0, width_, height_);
  clear_background(background);
  // The stencil too, whole: cleared only inside each single-coverage batch's scissor, samples at
  // the edge of a clip kept what an earlier drawing left (llvmpipe), and a renderer used again
  // drew otherwise than a new one.
  gl.glClearStencil(0);
  gl.glClear(GL_STENCIL_BUFFER_BIT);
  upload_recording();
  draw_batches();
  resolve_touched(background);
  read_back(out);
  painter_.clear();
  if (gl.glGetError() != GL_NO_ERROR) throw std::runtime_error("OpenGL: rendering failed");
}

// The recording's vertices and any new glyphs.
void Renderer::upload_recording() {
  const GlFunctions& gl = context_.functions();
  GlObjects& o = *objects_;
  const std::vector<Vertex>& vertices = painter_.vertices();
  gl.glBindVertexArray(o.vao);
  gl.glBindBuffer(GL_ARRAY_BUFFER, o.vbo);
  gl.glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
                  vertices.data(), GL_STREAM_DRAW);
  gl.glActiveTexture(GL_TEXTURE0);
  while (o.atlas.size() < font_.pages()) create_atlas_page();
  for (std::size_t k = 0; k < font_.pages(); ++k) {
    if (o.atlas_revision[k] == font_.page_revision(k)) continue;
    gl.glBindTexture(GL_TEXTURE_2D, o.atlas[k]);
    gl.glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, Font::kAtlasSize, Font::kAtlasSize, GL_RED,
                       GL_UNSIGNED_BYTE, font_.atlas_page(k).data());
    o.atlas_revision[k] = font_.page_revision(k);
  }
}

// Batch by batch into the multisampled framebuffer, blended.
void Renderer::draw_batches() {
  const GlFunctions& gl = context_.functions();
  GlObjects& o = *objects_;
  gl.glUseProgram(o.program);
  gl.glUniform2f(o.viewport_uniform, static_cast<float>(width_), static_cast<float>(height_));
  gl.glEnable(GL_BLEND);
  gl.glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl.glMinSampleShading(1.0f);
  for (const Batch& batch : painter_.batches()) {
    if (batch.count == 0) continue;
    set_batch_state(batch);
    gl.glBindTexture(GL_TEXTURE_2D, o.atlas[static_cast<std::size_t>(batch.atlas_page)]);
    gl.glUniform1i(o.hard_edges_uniform, batch.single_coverage ? 1 : 0);
    gl.glDrawArrays(GL_TRIANGLES, static_cast<GLint>(batch.first),
                    static_cast<GLsizei>(batch.count));
  }
  gl.glDisable(GL_STENCIL_TEST);
  gl.glDisable(GL_SAMPLE_SHADING);
  gl.glDisable(GL_BLEND);
}

// A batch's scissor (its clip, if any) and, for a single-coverage batch, the stencil that lets
// each sample be blended once, shaded per sample.
void Renderer::set_batch_state(const Batch& batch) {
  const GlFunctions& gl = context_.functions();
  if (batch.clip) {
    const GLint x0 = static_cast<GLint>(std::floor(batch.clip->x));
    const GLint y0 = static_cast<GLint>(std::floor(batch.clip->y));
    gl.glEnable(GL_SCISSOR_TEST);
    gl.glScissor(x0, y0, static_cast<GLint>(std::ceil(batch.clip->right())) - x0,
                 static_cast<GLint>(std::ceil(batch.clip->bottom())) - y0);
  } else {
    gl.glDisable(GL_SCISSOR_TEST);
  }
  if (batch.single_coverage) {
    gl.glClearStencil(0);
    gl.glClear(GL_STENCIL_BUFFER_BIT);
    gl.glEnable(GL_STENCIL_TEST);
    gl.glStencilFunc(GL_EQUAL, 0, 0xff);
    gl.glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    gl.glEnable(GL_SAMPLE_SHADING);
  } else {
    gl.glDisable(GL_STENCIL_TEST);
    gl.glDisable(GL_SAMPLE_SHADING);
  }
}

// Resolves what the triangles touched; the rest is background in both framebuffers.
void Renderer::resolve_touched(Color background) {
  const GlFunctions& gl = context_.functions();
  gl.glBindFramebuffer(GL_FRAMEBUFFER, objects_->resolve_fbo);
  clear_background(background);
  gl.glBindFramebuffer(GL_READ_FRAMEBUFFER, objects_->msaa_fbo);
  for (const PixelRect& r : touched_regions(painter_, width_, height_))
    gl.glBlitFramebuffer(r.x0, r.y0, r.x1, r.y1, r.x0, r.y0, r.x1, r.y1, GL_COLOR_BUFFER_BIT,
                         GL_NEAREST);
}

// The resolved pixels as RGB, row 0 first.
void Renderer::read_back(Image& out) {
  const GlFunctions& gl = context_.functions();
  gl.glBindFramebuffer(GL_READ_FRAMEBUFFER, objects_->resolve_fbo);
  out.resize(width_, height_);
  gl.glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, out.rgb.data());
}

void Renderer::clear_background(Color background) {
  const GlFunctions& gl = context_.functions();
  gl.glDisable(GL_SCISSOR_TEST);
  gl.glClearColor(background.r, background.g, background.b, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  gl.glEnable(GL_SCISSOR_TEST);
  for (const BackgroundFill& f : painter_.background_fills()) {
    gl.glScissor(f.x, f.y, f.width, f.height);
    gl.glClearColor(f.color.r, f.color.g, f.color.b, 1);
    gl.glClear(GL_COLOR_BUFFER_BIT);
  }
  gl.glDisable(GL_SCISSOR_TEST);
}

}  // namespace biped9::render
