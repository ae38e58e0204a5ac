#include "render/gl/renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <utility>
#include <variant>

#include <Eigen/Geometry>

#include "render/gl/gl.h"
#include "render/gl/prepaint.h"
#include "render/gl/retained.h"
#include "render/gl/renderer_gl.h"

namespace aeroform::gl {
namespace {

using internal::DrawnOnce;
using internal::Tessellator;
using internal::Vertex2d;

// Whether every point of a line has the same colour but for alpha.
bool OneColour(const draw::Polyline& l) {
  return std::all_of(l.point_colors.begin(), l.point_colors.end(), [&](const draw::Color& c) {
    return c.r == l.point_colors[0].r && c.g == l.point_colors[0].g && c.b == l.point_colors[0].b;
  });
}

}  // namespace

namespace {

// GL's scissor box of a rectangle, widened to whole pixels (rows are flipped: GL's y is the image's y).
void Scissor(const PixelRect& p) { glScissor(p.x0, p.y0, p.x1 - p.x0, p.y1 - p.y0); }
void Scissor(const draw::Rect& r) { Scissor(ScissorPixels(r)); }

// A fill as a scissored clear: half the cost in llvmpipe of shading the same pixels as a quad.
void ClearPixels(const PixelRect& p, const draw::Color& color) {
  if (p.empty()) return;
  Scissor(p);
  glClearColor(color.r, color.g, color.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

// A texture of width × height and a framebuffer drawing into it, for a region's pixels.
void MakeKept(GLuint& texture, GLuint& fbo, int width, int height, GLuint draw_fbo) {
  glDeleteFramebuffers(1, &fbo);
  glDeleteTextures(1, &texture);
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo);
}

// Pixels `from` of one framebuffer copied as they are to (to_x, to_y) of another; `draw_fbo`
// is bound again after.
void CopyPixels(GLuint from_fbo, GLuint to_fbo, const PixelRect& from, int to_x, int to_y, GLuint draw_fbo) {
  glDisable(GL_SCISSOR_TEST);  // it would clip the copy
  glBindFramebuffer(GL_READ_FRAMEBUFFER, from_fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to_fbo);
  glBlitFramebuffer(from.x0, from.y0, from.x1, from.y1, to_x, to_y, to_x + from.x1 - from.x0,
                    to_y + from.y1 - from.y0, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo);
  glEnable(GL_SCISSOR_TEST);
}

}  // namespace


void Renderer::Flush2d(const PixelRect& scissor, unsigned kinds, const draw::Polyline* once, bool one_colour) {
  Gl& g = *gl_;
  if (g.vertices.empty()) return;
  if (atlas_.TakeDirty()) {
    glBindTexture(GL_TEXTURE_2D, g.atlas_texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, atlas_.size_px(), atlas_.size_px(), GL_RED,
                    GL_UNSIGNED_BYTE, atlas_.pixels().data());
  }
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  // the program of every kind, linked at Init, stands in should one for fewer fail
  if (!shader_per_batch_ || (g.programs2d[kinds].id == 0 && !LinkProgram2d(kinds).ok())) {
    kinds = kAllKinds;
  }
  const Gl::Program2d& p = g.programs2d[kinds];
  glUseProgram(p.id);
  glUniform2f(p.u_size, static_cast<float>(width_), static_cast<float>(height_));
  glUniform1i(p.u_aa, aa_.analytic ? 1 : 0);
  glUniform1i(p.u_atlas, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, g.atlas_texture);
  glBindVertexArray(g.vao2d);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo2d);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.vertices.size() * sizeof(Vertex2d)),
               g.vertices.data(), GL_STREAM_DRAW);
  // a once-line's second pass after its first, in the same buffer
  const auto count = static_cast<GLsizei>(g.indices.size());
  const auto cover_count = static_cast<GLsizei>(g.cover_indices.size());
  g.indices.insert(g.indices.end(), g.cover_indices.begin(), g.cover_indices.end());
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo2d);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(g.indices.size() * sizeof(uint32_t)), g.indices.data(),
               GL_STREAM_DRAW);
  Scissor(scissor);
  if (once) {
    // the framebuffer's alpha is 1 everywhere (opaque clears, and blending keeps it so): pass 1
    // leaves 1 − (largest α·cover) there, pass 2 blends the colour by it and puts 1 back, so a
    // pixel covered again keeps what it has
    glUniform2f(p.u_dash, once->dash_on_px, once->dash_off_px);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    glBlendEquationSeparate(GL_FUNC_ADD, GL_MIN);
    glUniform1i(p.u_pass, 1);
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_ONE_MINUS_DST_ALPHA, GL_DST_ALPHA, GL_ONE, GL_ZERO);
    if (one_colour) {
      glUseProgram(g.one_colour.id);
      glUniform2f(g.one_colour.u_size, static_cast<float>(width_), static_cast<float>(height_));
    } else {
      glUniform1i(p.u_pass, 2);
    }
    if (cover_count > 0) {
      glDrawElements(GL_TRIANGLES, cover_count, GL_UNSIGNED_INT,
                     reinterpret_cast<const void*>(static_cast<uintptr_t>(count) * sizeof(uint32_t)));
    } else {
      glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
    }
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  } else {
    glUniform1i(p.u_pass, 0);
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
  }
  g.vertices.clear();
  g.indices.clear();
  g.cover_indices.clear();
}

void Renderer::DrawMesh(const draw::Mesh& mesh, const draw::Rect& r) {
  Gl& g = *gl_;
  std::vector<float> data;
  data.reserve(mesh.positions.size() * 6);
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    data.insert(data.end(), {mesh.positions[i].x(), mesh.positions[i].y(), mesh.positions[i].z(),
                             mesh.normals[i].x(), mesh.normals[i].y(), mesh.normals[i].z()});
  }
  glViewport(static_cast<GLint>(r.x), static_cast<GLint>(r.y), static_cast<GLsizei>(r.w),
             static_cast<GLsizei>(r.h));
  Scissor(r);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(mesh.color.a < 1.0f ? GL_FALSE : GL_TRUE);  // translucent: test, don't occlude
  if (mesh.cull_back_faces) glEnable(GL_CULL_FACE); else glDisable(GL_CULL_FACE);
  glFrontFace(GL_CW);  // the flip mirrors the winding
  glUseProgram(g.program3d);
  glUniformMatrix4fv(g.u_vp, 1, GL_FALSE, mesh.view_projection.data());
  glUniform4f(g.u_color, mesh.color.r, mesh.color.g, mesh.color.b, mesh.color.a);
  glBindVertexArray(g.vao3d);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo3d);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(),
               GL_STREAM_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo3d);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(uint32_t)),
               mesh.indices.data(), GL_STREAM_DRAW);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(mesh.indices.size()), GL_UNSIGNED_INT, nullptr);
  glDepthMask(GL_TRUE);
  glViewport(0, 0, width_, height_);
}

PixelRect Renderer::Touched(const draw::Item& item) {
  Gl& g = *gl_;
  if (const auto* fill = std::get_if<draw::Fill>(&item.shape)) return FillPixels(fill->rect, item.clip);
  if (std::holds_alternative<draw::Mesh>(item.shape)) return ScissorPixels(item.clip);
  // every pixel a triangle touches lies within its corners' box; a corner that is not finite (a
  // state gone non-finite) may touch the whole clip
  g.scratch.clear();
  g.scratch_indices.clear();
  Tessellator tess(atlas_, g.scratch, g.scratch_indices, aa_.analytic);
  std::visit(tess, item.shape);
  if (g.scratch.empty()) return {};
  float x0 = g.scratch[0].x, y0 = g.scratch[0].y, x1 = x0, y1 = y0;
  bool finite = true;
  for (const Vertex2d& v : g.scratch) {
    finite = finite && std::isfinite(v.x) && std::isfinite(v.y);
    x0 = std::min(x0, v.x), y0 = std::min(y0, v.y), x1 = std::max(x1, v.x), y1 = std::max(y1, v.y);
  }
  return finite ? Intersection(ScissorPixels({x0, y0, x1 - x0, y1 - y0}), ScissorPixels(item.clip))
                : ScissorPixels(item.clip);
}

std::vector<Footprint> Renderer::Footprints(const draw::DrawList& list) {
  size_t end = 0;  // past the last fill: what comes after does not decide anything
  for (size_t i = 0; i < list.items.size(); ++i) {
    if (std::holds_alternative<draw::Fill>(list.items[i].shape)) end = i + 1;
  }
  std::vector<Footprint> out;
  out.reserve(end);
  for (size_t i = 0; i < end; ++i) {
    const draw::Item& item = list.items[i];
    const auto* fill = std::get_if<draw::Fill>(&item.shape);
    out.push_back({fill != nullptr, fill ? fill->color : draw::Color{}, Touched(item)});
  }
  return out;
}

void Renderer::Draw(const draw::DrawList& list) {
  Gl& g = *gl_;
  const std::vector<Footprint> footprints = Footprints(list);
  const std::optional<Prepaint> painted = prepaint_ ? PlanPrepaint(footprints, width_, height_) : std::nullopt;
  const draw::Color clear = painted ? painted->color : list.background;
  prepainted_ = painted.has_value();
  glBindFramebuffer(GL_FRAMEBUFFER, g.draw_fbo);
  glViewport(0, 0, width_, height_);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(clear.r, clear.g, clear.b, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_SCISSOR_TEST);
  std::vector<bool> skip(list.items.size(), false);  // fills the clear painted
  if (painted) {
    for (const PixelRect& p : painted->uncovered) ClearPixels(p, list.background);
    for (const size_t i : painted->fills) skip[i] = true;
  }
  const PixelRect frame{0, 0, width_, height_};
  region_drawn_px_ = region_px_ = cover_rects_drawn_ = 0;
  size_t next = 0;  // the first item not drawn yet
  for (size_t r = 0; r < list.regions.size(); ++r) {
    const draw::Region& region = list.regions[r];
    // a region out of order, or empty, is no region: its items are drawn as any others
    if (region.first_item < next || region.end_item <= region.first_item || region.end_item > list.items.size()) {
      continue;
    }
    DrawRange(list, next, region.first_item, &skip, frame);
    DrawRegion(list, r, skip);
    next = region.end_item;
  }
  DrawRange(list, next, list.items.size(), &skip, frame);
  glBindVertexArray(0);
}

void Renderer::DrawRange(const draw::DrawList& list, size_t first, size_t end, const std::vector<bool>* skip,
                         const PixelRect& within) {
  Gl& g = *gl_;
  // 2-D shapes are batched until the scissor changes or a mesh or fill comes
  PixelRect batch{};
  Tessellator tess(atlas_, g.vertices, g.indices, aa_.analytic);
  g.vertices.clear();
  g.indices.clear();
  for (size_t i = first; i < end; ++i) {
    const draw::Item& item = list.items[i];
    if (skip && (*skip)[i]) continue;
    const PixelRect scissor = Intersection(ScissorPixels(item.clip), within);
    if (scissor.empty()) continue;  // nothing of it can show
    if (const auto* mesh = std::get_if<draw::Mesh>(&item.shape)) {
      Flush2d(batch, tess.TakeKinds());
      DrawMesh(*mesh, item.clip);
    } else if (const auto* fill = std::get_if<draw::Fill>(&item.shape)) {
      Flush2d(batch, tess.TakeKinds());
      ClearPixels(Intersection(FillPixels(fill->rect, item.clip), within), fill->color);
    } else {
      const auto* line = std::get_if<draw::Polyline>(&item.shape);
      const bool once = line && DrawnOnce(*line);
      if (scissor != batch || once) {
        Flush2d(batch, tess.TakeKinds());
        batch = scissor;
        tess.set_cull(scissor);
      }
      // its second pass by the shader that only writes its colour, from boxes where they are smaller
      const bool one_colour = once && shader_per_batch_ && OneColour(*line);
      tess.set_cover(one_colour && cover_rects_ ? &g.cover_indices : nullptr);
      std::visit(tess, item.shape);
      if (once) Flush2d(batch, tess.TakeKinds(), line, one_colour);  // a batch of its own: others blend over it
    }
  }
  Flush2d(batch, tess.TakeKinds());
  cover_rects_drawn_ += tess.TakeBoxes();
}

void Renderer::DrawRegion(const draw::DrawList& list, size_t r, const std::vector<bool>& skip) {
  Gl& g = *gl_;
  const draw::Region& region = list.regions[r];
  const PixelRect pixels = Intersection(ScissorPixels(region.rect), {0, 0, width_, height_});
  region_px_ += pixels.area();
  if (!retain_ || aa_.msaa_samples > 0 || !Retainable(list, region, pixels)) {
    DrawRange(list, region.first_item, region.end_item, &skip, pixels);
    region_drawn_px_ += pixels.area();
    return;
  }
  if (g.kept.size() <= r) g.kept.resize(r + 1);
  Gl::Kept& kept = g.kept[r];
  const std::span<const draw::Item> items(list.items.data() + region.first_item, region.end_item - region.first_item);
  std::optional<std::vector<PixelRect>> damage;
  if (kept.fbo != 0 && kept.pixels == pixels) {
    damage = Damage(kept.items, items, pixels, [this](const draw::Item& item) { return Touched(item); });
  }
  if (damage) {
    // the last frame's pixels, then what changed drawn afresh from the region's fill up
    CopyPixels(kept.fbo, g.draw_fbo, {0, 0, pixels.x1 - pixels.x0, pixels.y1 - pixels.y0}, pixels.x0, pixels.y0,
               g.draw_fbo);
    for (const PixelRect& d : *damage) DrawRange(list, region.first_item, region.end_item, nullptr, d);
  } else {
    DrawRange(list, region.first_item, region.end_item, &skip, pixels);
    damage = {{pixels}};
    if (kept.fbo == 0 || kept.pixels.x1 - kept.pixels.x0 != pixels.x1 - pixels.x0 ||
        kept.pixels.y1 - kept.pixels.y0 != pixels.y1 - pixels.y0) {
      MakeKept(kept.texture, kept.fbo, pixels.x1 - pixels.x0, pixels.y1 - pixels.y0, g.draw_fbo);
    }
  }
  for (const PixelRect& d : *damage) {
    CopyPixels(g.draw_fbo, kept.fbo, d, d.x0 - pixels.x0, d.y0 - pixels.y0, g.draw_fbo);
    region_drawn_px_ += d.area();
  }
  kept.pixels = pixels;
  kept.items.assign(items.begin(), items.end());
}

void Renderer::ReadRgb(std::vector<uint8_t>& rgb) { Read(GL_RGB, 3, rgb); }

void Renderer::ReadRgba(std::vector<uint8_t>& rgba) { Read(GL_RGBA, 4, rgba); }

void Renderer::Read(unsigned format, int channels, std::vector<uint8_t>& out) {
  Gl& g = *gl_;
  glDisable(GL_SCISSOR_TEST);
  if (aa_.msaa_samples > 0) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, g.draw_fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, g.resolve_fbo);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, g.resolve_fbo);
  } else {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, g.draw_fbo);
  }
  // rendered with the top row first, so the rows come straight out (no flip)
  out.resize(static_cast<size_t>(width_) * static_cast<size_t>(height_) * static_cast<size_t>(channels));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, format, GL_UNSIGNED_BYTE, out.data());
}

}  // namespace aeroform::gl
