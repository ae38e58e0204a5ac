// The renderer's set-up: its shaders compiled and linked (the GLSL of render/gl/shaders/), its
// framebuffers, vertex layouts and glyph texture.
#include <string>
#include <utility>

#include "render/gl/renderer_gl.h"
#include "render/gl/shaders.h"

namespace aeroform::gl {
namespace {

using internal::Vertex2d;

// The shaders are render/gl/shaders/, embedded at build time (gl/shaders.h). 2-D: one vertex
// format for every shape; `kind` picks the coverage rule in the fragment shader: 0 fill; 1 line
// (local = across, along; param = half width, dash on, dash off); 2 disc (local = offset from
// centre; param = radius, inner radius); 3 text (local = atlas uv); 4 a segment of a line drawn
// once a pixel (local = across, along from its start; param = half width, length, the line's length
// before it), covered by its distance to the segment: round joins and ends; its dashes are the
// batch's (u_dash: one such line a batch), smoothed at their ends. The fragment shader is compiled
// for the kinds a batch holds (KINDS, bit k for kind k): llvmpipe runs every branch of a varying
// condition with a mask, so a line's pixels would otherwise pay for the disc's square root and the
// text's texture fetch too. The one-colour shader is a once-line's second pass when its colour is
// one: every pixel of its quads takes it, blended by what the first pass left in alpha.
using shaders::kFragment2d;
using shaders::kFragment3d;
using shaders::kFragmentOneColour;
using shaders::kVertex2d;
using shaders::kVertex3d;

// The 2-D fragment shader for a set of kinds.
std::string Fragment2d(unsigned kinds) {
  return "#version 330 core\n#define KINDS " + std::to_string(kinds) + "\n\n" + kFragment2d;
}


Result<GLuint> Compile(GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    return Result<GLuint>::Fail(std::string("shader: ") + log);
  }
  return Result<GLuint>::Of(s);
}

Result<GLuint> Link(const char* vs, const char* fs) {
  const Result<GLuint> vertex = Compile(GL_VERTEX_SHADER, vs);
  if (!vertex.ok()) return vertex;
  const Result<GLuint> fragment = Compile(GL_FRAGMENT_SHADER, fs);
  if (!fragment.ok()) {
    glDeleteShader(*vertex.value);
    return fragment;
  }
  const GLuint v = *vertex.value, f = *fragment.value;
  const GLuint p = glCreateProgram();
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) return Result<GLuint>::Fail("shader program did not link");
  return Result<GLuint>::Of(p);
}

}  // namespace

// The framebuffer drawn into (multisampled with anti-aliasing) and the one read back.
Status Renderer::InitFramebuffers() {
  Gl& g = *gl_;
  const GLsizei samples = aa_.msaa_samples, width = width_, height = height_;
  glGenRenderbuffers(1, &g.draw_color);
  glBindRenderbuffer(GL_RENDERBUFFER, g.draw_color);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  glGenRenderbuffers(1, &g.draw_depth);
  glBindRenderbuffer(GL_RENDERBUFFER, g.draw_depth);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
  glGenFramebuffers(1, &g.draw_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, g.draw_fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g.draw_color);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, g.draw_depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    return Status::Fail("the drawing framebuffer is incomplete");
  }
  if (samples > 0) {
    glGenRenderbuffers(1, &g.resolve_color);
    glBindRenderbuffer(GL_RENDERBUFFER, g.resolve_color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glGenFramebuffers(1, &g.resolve_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, g.resolve_fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g.resolve_color);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      return Status::Fail("the resolve framebuffer is incomplete");
    }
  }
  return {};
}

// The vertex layouts of 2-D batches (position, colour, texture or shape coordinates, kind data) and 3-D meshes.
void Renderer::InitVertexArrays() {
  Gl& g = *gl_;
  glGenVertexArrays(1, &g.vao2d);
  glBindVertexArray(g.vao2d);
  glGenBuffers(1, &g.vbo2d);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo2d);
  glGenBuffers(1, &g.ibo2d);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo2d);
  const GLsizei stride = sizeof(Vertex2d);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(0));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(2 * sizeof(float)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(6 * sizeof(float)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(8 * sizeof(float)));

  glGenVertexArrays(1, &g.vao3d);
  glBindVertexArray(g.vao3d);
  glGenBuffers(1, &g.vbo3d);
  glGenBuffers(1, &g.ibo3d);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo3d);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo3d);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(0));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<void*>(3 * sizeof(float)));
  glBindVertexArray(0);
}

Renderer::Renderer(int w, int h, Antialiasing aa, text::GlyphAtlas& atlas)
    : gl_(std::make_unique<Gl>()), width_(w), height_(h), aa_(aa), atlas_(atlas) {}

Renderer::~Renderer() = default;

Result<std::unique_ptr<Renderer>> Renderer::Create(int w, int h, Antialiasing aa, text::GlyphAtlas& atlas) {
  std::unique_ptr<Renderer> r(new Renderer(w, h, aa, atlas));
  if (const Status init = r->Init(); !init.ok()) return {std::nullopt, init.diagnostics};
  return Result<std::unique_ptr<Renderer>>::Of(std::move(r));
}

Status Renderer::Init() {
  Gl& g = *gl_;
  if (Status made = InitFramebuffers(); !made.ok()) return made;
  const Result<GLuint> one_colour = Link(kVertex2d, kFragmentOneColour);
  if (!one_colour.ok()) return {one_colour.diagnostics};
  g.one_colour.id = *one_colour.value;
  g.one_colour.u_size = glGetUniformLocation(g.one_colour.id, "u_size");
  if (Status linked = LinkProgram2d(kAllKinds); !linked.ok()) return linked;
  const Result<GLuint> program3d = Link(kVertex3d, kFragment3d);
  if (!program3d.ok()) return {program3d.diagnostics};
  g.program3d = *program3d.value;
  g.u_vp = glGetUniformLocation(g.program3d, "u_vp");
  g.u_color = glGetUniformLocation(g.program3d, "u_color");

  InitVertexArrays();

  glGenTextures(1, &g.atlas_texture);
  glBindTexture(GL_TEXTURE_2D, g.atlas_texture);
  // nearest: glyphs are placed on whole pixels and sampled 1:1
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlas_.size_px(), atlas_.size_px(), 0, GL_RED,
               GL_UNSIGNED_BYTE, atlas_.pixels().data());
  if (glGetError() != GL_NO_ERROR) return Status::Fail("GL error during set-up");
  return {};
}

Status Renderer::LinkProgram2d(unsigned kinds) {
  Gl::Program2d& p = gl_->programs2d[kinds];
  const Result<GLuint> linked = Link(kVertex2d, Fragment2d(kinds).c_str());
  if (!linked.ok()) return {linked.diagnostics};
  p.id = *linked.value;
  p.u_size = glGetUniformLocation(p.id, "u_size");
  p.u_aa = glGetUniformLocation(p.id, "u_aa");
  p.u_atlas = glGetUniformLocation(p.id, "u_atlas");
  p.u_pass = glGetUniformLocation(p.id, "u_pass");
  p.u_dash = glGetUniformLocation(p.id, "u_dash");
  return {};
}

}  // namespace aeroform::gl
