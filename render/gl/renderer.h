#pragma once
// Draw list → pixels in an offscreen framebuffer. Assumes a current GL 3.3 core context.
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/io/result.h"
#include "render/draw/draw_list.h"
#include "render/gl/prepaint.h"
#include "render/text/text.h"

namespace aeroform::gl {

/// How edges are smoothed.
struct Antialiasing {
  bool analytic = true;  // coverage from the distance to the edge: lines, discs, text, polygons
  int msaa_samples = 0;  // 0, or a multisampled framebuffer resolved by a blit (4 here)
};

/// Renders draw lists of one size into an offscreen framebuffer.
class Renderer {
 public:
  /// Fails when the framebuffers or shaders cannot be made.
  static Result<std::unique_ptr<Renderer>> Create(int width_px, int height_px, Antialiasing aa,
                                                  text::GlyphAtlas& atlas);
  ~Renderer();

  /// Draws `list` (its size must be the renderer's) into the framebuffer.
  void Draw(const draw::DrawList& list);
  /// The last frame as 8-bit RGB rows, top row first (3·width·height bytes).
  void ReadRgb(std::vector<uint8_t>& rgb);
  /// The same as RGBA (4·width·height bytes; alpha is the framebuffer's): llvmpipe copies its
  /// framebuffer out as it is, 0.35 ms at 1280×720 against 1.1 ms converting to RGB.
  void ReadRgba(std::vector<uint8_t>& rgba);

  /// Whether panels may be painted by the clear (render/gl/prepaint.h; on by default). The
  /// pixels are the same either way: off is for comparing them.
  void set_prepaint(bool on) { prepaint_ = on; }
  /// Whether the last frame's panels were painted by the clear.
  bool prepainted() const { return prepainted_; }

  /// Whether each batch is drawn by a fragment shader compiled for the kinds of shape it holds
  /// (on by default). The pixels are the same either way: off, every batch takes the shader of
  /// every kind, for comparing them.
  void set_shader_per_batch(bool on) { shader_per_batch_ = on; }

  /// Whether a once-line of one colour (draw::Polyline::once) takes its colour, the second pass,
  /// from boxes around runs of its segments where they are smaller than the segments' quads (on by
  /// default): a line that chatters within a few pixels then blends them from a few rectangles.
  /// The pixels are the same either way: off is for comparing them.
  void set_cover_rects(bool on) { cover_rects_ = on; }
  /// The boxes the last frame's once-lines took their colour from.
  long long cover_rects_drawn() const { return cover_rects_drawn_; }

  /// Whether the draw list's regions keep their pixels from frame to frame, redrawn only where
  /// their items changed (render/gl/retained.h; on by default). The pixels are the same either
  /// way: off is for comparing them.
  void set_retained(bool on) { retain_ = on; }
  /// Of the last frame's regions, the pixels drawn afresh and all their pixels.
  std::pair<long long, long long> region_pixels_drawn() const { return {region_drawn_px_, region_px_}; }

  int width_px() const { return width_; }
  int height_px() const { return height_; }

 private:
  Renderer(int width_px, int height_px, Antialiasing aa, text::GlyphAtlas& atlas);
  Status Init();
  Status InitFramebuffers();
  void InitVertexArrays();
  // the batched 2-D vertices, of the `kinds` the tessellator reports, drawn clipped to `clip`;
  // `once`: they are that once-line's (draw::Polyline::once), drawn in two passes: the largest
  // coverage of each pixel into the framebuffer's alpha, then the colour blended by it (by the
  // shader that only writes the colour when `one_colour`: the line has one but for alpha)
  void Flush2d(const PixelRect& scissor, unsigned kinds, const draw::Polyline* once = nullptr,
               bool one_colour = false);
  // items [first, end) of `list`, but those `skip` marks, within the pixels `within`
  void DrawRange(const draw::DrawList& list, size_t first, size_t end, const std::vector<bool>* skip,
                 const PixelRect& within);
  // the items of region `r`, kept from the last frame where they did not change
  void DrawRegion(const draw::DrawList& list, size_t r, const std::vector<bool>& skip);
  // every pixel an item may touch
  PixelRect Touched(const draw::Item& item);
  // the 2-D program for a set of kinds (bit k for the fragment shader's kind k)
  Status LinkProgram2d(unsigned kinds);
  // a 3-D mesh in its clip's viewport, depth-tested
  void DrawMesh(const draw::Mesh& mesh, const draw::Rect& clip);
  // the last frame into `out` as `format` (GL_RGB or GL_RGBA) bytes
  void Read(unsigned format, int channels, std::vector<uint8_t>& out);
  // each item up to the last fill as the prepaint planning sees it
  std::vector<Footprint> Footprints(const draw::DrawList& list);
  struct Gl;
  std::unique_ptr<Gl> gl_;
  int width_, height_;
  Antialiasing aa_;
  text::GlyphAtlas& atlas_;
  bool prepaint_ = true, prepainted_ = false, shader_per_batch_ = true, retain_ = true,
       cover_rects_ = true;
  long long region_drawn_px_ = 0, region_px_ = 0, cover_rects_drawn_ = 0;
};

}  // namespace aeroform::gl
