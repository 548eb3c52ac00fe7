// The renderer's OpenGL side. The painter's vertices go to one stream buffer per frame and are
// drawn batch by batch into a multisampled framebuffer (RGBA8 + 8-bit stencil), blended with
// (src α, 1 − src α). A single-coverage batch clears the stencil, passes a sample only where
// it is still 0 and increments it, and shades per sample with hard edges, so each sample of
// the group is blended once. glBlitFramebuffer resolves the samples into a single-sample
// framebuffer, which glReadPixels copies out as RGB, row 0 first: the painter's y-down pixels
// map to framebuffer rows without a flip, so row 0 is the image's top row.
// The resolve is llvmpipe's costliest step (about 10 ms of CPU for a whole 1280×720 frame), so
// only the tiles the triangles touched are resolved: elsewhere every sample still holds the
// clear (background and background fills, done as scissored clears), and the single-sample
// framebuffer gets the same clears, so the result is that of a full resolve.
#include "render/renderer.hpp"

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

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

GLuint compile(GLenum type, const char* source, const char* name) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  check_status(shader, ok, glGetShaderInfoLog, std::string("compile ") + name);
  return shader;
}

GLuint link_painter_program() {
  const GLuint vertex = compile(GL_VERTEX_SHADER, shaders::kPainterVert, "shaders/painter.vert");
  const GLuint fragment =
      compile(GL_FRAGMENT_SHADER, shaders::kPainterFrag, "shaders/painter.frag");
  const GLuint program = glCreateProgram();
  glAttachShader(program, vertex);
  glAttachShader(program, fragment);
  glLinkProgram(program);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  check_status(program, ok, glGetProgramInfoLog, "link the painter's shaders");
  return program;
}

void check_complete(const char* what) {
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error(std::string("OpenGL: the ") + what + " framebuffer is incomplete");
}

}  // namespace

struct Renderer::Gl {
  GLuint msaa_fbo = 0, resolve_fbo = 0;
  GLuint renderbuffers[3] = {};  // MSAA colour, MSAA stencil, resolved colour
  GLuint program = 0, vao = 0, vbo = 0, atlas = 0;
  GLint viewport_uniform = -1, hard_edges_uniform = -1;
  std::uint64_t atlas_revision = 0;  // Font::revision() of the uploaded atlas
};

Renderer::Renderer(int width, int height)
    : width_(width),
      height_(height),
      font_(Font::default_path()),
      painter_(font_),
      gl_(std::make_unique<Gl>()) {
  if (width < 1 || height < 1 || width > kMaxSize || height > kMaxSize)
    throw std::runtime_error("Renderer: size " + std::to_string(width) + "×" +
                             std::to_string(height) + " is out of range");
  Gl& gl = *gl_;

  // Framebuffers: multisampled target and its resolve.
  glGenRenderbuffers(3, gl.renderbuffers);
  glBindRenderbuffer(GL_RENDERBUFFER, gl.renderbuffers[0]);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, kSamples, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, gl.renderbuffers[1]);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, kSamples, GL_STENCIL_INDEX8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, gl.renderbuffers[2]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glGenFramebuffers(1, &gl.msaa_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, gl.msaa_fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                            gl.renderbuffers[0]);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            gl.renderbuffers[1]);
  check_complete("multisampled");
  glGenFramebuffers(1, &gl.resolve_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, gl.resolve_fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                            gl.renderbuffers[2]);
  check_complete("resolve");

  // The painter's program and vertex layout (Vertex, shaders/painter.vert).
  gl.program = link_painter_program();
  gl.viewport_uniform = glGetUniformLocation(gl.program, "u_viewport");
  gl.hard_edges_uniform = glGetUniformLocation(gl.program, "u_hard_edges");
  glGenVertexArrays(1, &gl.vao);
  glBindVertexArray(gl.vao);
  glGenBuffers(1, &gl.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, gl.vbo);
  const struct {
    GLint size;
    std::size_t offset;
  } attributes[] = {{2, offsetof(Vertex, x)},     {4, offsetof(Vertex, r)},
                    {4, offsetof(Vertex, shape)}, {2, offsetof(Vertex, size)},
                    {2, offsetof(Vertex, u)},     {1, offsetof(Vertex, kind)}};
  for (GLuint i = 0; i < std::size(attributes); ++i) {
    glEnableVertexAttribArray(i);
    glVertexAttribPointer(i, attributes[i].size, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(attributes[i].offset));
  }

  // The glyph atlas: one 8-bit channel, uploaded when the font has added glyphs.
  glGenTextures(1, &gl.atlas);
  glBindTexture(GL_TEXTURE_2D, gl.atlas);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, Font::kAtlasSize, Font::kAtlasSize, 0, GL_RED,
               GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
}

Renderer::~Renderer() {
  context_.make_current();
  Gl& gl = *gl_;
  glDeleteTextures(1, &gl.atlas);
  glDeleteBuffers(1, &gl.vbo);
  glDeleteVertexArrays(1, &gl.vao);
  glDeleteProgram(gl.program);
  glDeleteFramebuffers(1, &gl.msaa_fbo);
  glDeleteFramebuffers(1, &gl.resolve_fbo);
  glDeleteRenderbuffers(3, gl.renderbuffers);
}

void Renderer::render(Color background, Image& out) {
  context_.make_current();
  Gl& gl = *gl_;
  glBindFramebuffer(GL_FRAMEBUFFER, gl.msaa_fbo);
  glViewport(0, 0, width_, height_);
  clear_background(background);

  // Upload the recording and any new glyphs.
  const std::vector<Vertex>& vertices = painter_.vertices();
  glBindVertexArray(gl.vao);
  glBindBuffer(GL_ARRAY_BUFFER, gl.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
               vertices.data(), GL_STREAM_DRAW);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, gl.atlas);
  if (gl.atlas_revision != font_.revision()) {
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, Font::kAtlasSize, Font::kAtlasSize, GL_RED,
                    GL_UNSIGNED_BYTE, font_.atlas().data());
    gl.atlas_revision = font_.revision();
  }

  // Draw batch by batch.
  glUseProgram(gl.program);
  glUniform2f(gl.viewport_uniform, static_cast<float>(width_), static_cast<float>(height_));
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glMinSampleShading(1.0f);
  for (const Batch& batch : painter_.batches()) {
    if (batch.count == 0) continue;
    if (batch.clip) {
      const GLint x0 = static_cast<GLint>(std::floor(batch.clip->x));
      const GLint y0 = static_cast<GLint>(std::floor(batch.clip->y));
      glEnable(GL_SCISSOR_TEST);
      glScissor(x0, y0, static_cast<GLint>(std::ceil(batch.clip->right())) - x0,
                static_cast<GLint>(std::ceil(batch.clip->bottom())) - y0);
    } else {
      glDisable(GL_SCISSOR_TEST);
    }
    if (batch.single_coverage) {
      glClearStencil(0);
      glClear(GL_STENCIL_BUFFER_BIT);
      glEnable(GL_STENCIL_TEST);
      glStencilFunc(GL_EQUAL, 0, 0xff);
      glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
      glEnable(GL_SAMPLE_SHADING);
    } else {
      glDisable(GL_STENCIL_TEST);
      glDisable(GL_SAMPLE_SHADING);
    }
    glUniform1i(gl.hard_edges_uniform, batch.single_coverage ? 1 : 0);
    glDrawArrays(GL_TRIANGLES, static_cast<GLint>(batch.first), static_cast<GLsizei>(batch.count));
  }
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_SAMPLE_SHADING);
  glDisable(GL_BLEND);

  // Resolve what the triangles touched; the rest is background in both framebuffers.
  glBindFramebuffer(GL_FRAMEBUFFER, gl.resolve_fbo);
  clear_background(background);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, gl.msaa_fbo);
  for (const PixelRect& r : touched_regions(painter_, width_, height_))
    glBlitFramebuffer(r.x0, r.y0, r.x1, r.y1, r.x0, r.y0, r.x1, r.y1, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);

  // Read back.
  glBindFramebuffer(GL_READ_FRAMEBUFFER, gl.resolve_fbo);
  out.resize(width_, height_);
  glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, out.rgb.data());
  painter_.clear();
  if (glGetError() != GL_NO_ERROR) throw std::runtime_error("OpenGL: rendering failed");
}

void Renderer::clear_background(Color background) {
  glDisable(GL_SCISSOR_TEST);
  glClearColor(background.r, background.g, background.b, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  for (const BackgroundFill& f : painter_.background_fills()) {
    glScissor(f.x, f.y, f.width, f.height);
    glClearColor(f.color.r, f.color.g, f.color.b, 1);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace biped9::render
