#pragma once
// What the renderer keeps in GL (framebuffers, programs, buffers, kept regions): shared by its set-up
// (render/gl/renderer_setup.cc) and its drawing (render/gl/renderer.cc) alone.
#include <array>
#include <cstdint>
#include <vector>

#include "render/gl/gl.h"
#include "render/gl/renderer.h"
#include "render/gl/tessellator.h"

namespace aeroform::gl {

// The 2-D programs are compiled for the kinds a batch holds: bit k for kind k, all five kinds 31.
inline constexpr unsigned kAllKinds = 31;

struct Renderer::Gl {
  GLuint draw_fbo = 0, resolve_fbo = 0;
  GLuint draw_color = 0, draw_depth = 0, resolve_color = 0;
  struct Program2d {
    GLuint id = 0;
    GLint u_size = -1, u_aa = -1, u_atlas = -1, u_pass = -1, u_dash = -1;
  };
  // by the kinds they draw; linked when first needed
  std::array<Program2d, kAllKinds + 1> programs2d;
  Program2d one_colour;  // kFragmentOneColour's
  GLuint program3d = 0;
  GLuint vao2d = 0, vbo2d = 0, vao3d = 0, vbo3d = 0, ibo3d = 0;
  GLuint atlas_texture = 0;
  GLint u_vp = -1, u_color = -1;
  std::vector<internal::Vertex2d> vertices;
  // three a triangle into `vertices`, which hold a quad's four corners once each
  std::vector<uint32_t> indices;
  // a once-line's second pass, when it is not its first's again (Tessellator::set_cover)
  std::vector<uint32_t> cover_indices;
  GLuint ibo2d = 0;
  std::vector<internal::Vertex2d> scratch;  // an item's vertices, for its footprint
  std::vector<uint32_t> scratch_indices;
  // a region's pixels and the items that drew them, by the region's place in the list
  struct Kept {
    PixelRect pixels;
    GLuint texture = 0, fbo = 0;
    std::vector<draw::Item> items;
  };
  std::vector<Kept> kept;

  ~Gl() {
    glDeleteFramebuffers(1, &draw_fbo);
    glDeleteFramebuffers(1, &resolve_fbo);
    glDeleteRenderbuffers(1, &draw_color);
    glDeleteRenderbuffers(1, &draw_depth);
    glDeleteRenderbuffers(1, &resolve_color);
    for (const Program2d& p : programs2d) glDeleteProgram(p.id);
    glDeleteProgram(one_colour.id);
    glDeleteProgram(program3d);
    glDeleteVertexArrays(1, &vao2d);
    glDeleteVertexArrays(1, &vao3d);
    glDeleteBuffers(1, &vbo2d);
    glDeleteBuffers(1, &ibo2d);
    glDeleteBuffers(1, &vbo3d);
    glDeleteBuffers(1, &ibo3d);
    glDeleteTextures(1, &atlas_texture);
    for (const Kept& k : kept) {
      glDeleteFramebuffers(1, &k.fbo);
      glDeleteTextures(1, &k.texture);
    }
  }
};

}  // namespace aeroform::gl
