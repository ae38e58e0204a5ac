#pragma once
// The dashboard drawn offscreen into RGB pixels: snapshot → draw list → GL → pixels.
#include <functional>
#include <memory>
#include <vector>

#include "engine/core/sim.h"
#include "engine/scene/spec.h"
#include "render/dashboard/dashboard.h"
#include "render/gl/context.h"
#include "render/gl/renderer.h"
#include "render/image/image.h"
#include "render/text/text.h"

namespace aeroform::offscreen {

/// A GL context of its own; throws std::runtime_error when there is no GL.
std::unique_ptr<gl::Context> MakeContext();

/// The frames of one view: its own GL context, fonts (from the assets folder) and dashboard.
class DashboardRenderer {
 public:
  /// Throws std::runtime_error (no GL, no fonts).
  explicit DashboardRenderer(const ViewSpec& view);

  /// Adds the snapshot to the dashboard's history (every snapshot, drawn or not).
  void Observe(const Snapshot& snapshot) { dashboard_.Observe(snapshot); }
  /// Draws `snapshot` (observed already) into `frame`, reusing its pixel buffer.
  void Draw(const Snapshot& snapshot, image::Rgb8& frame);
  /// The same as RGBA, the fastest to read back: for frames encoded on another thread.
  void Draw(const Snapshot& snapshot, image::Rgba8& frame);

  const gl::Context& context() const { return *context_; }
  text::GlyphAtlas& atlas() { return *atlas_; }

 private:
  std::unique_ptr<gl::Context> context_;
  std::unique_ptr<text::GlyphAtlas> atlas_;
  std::unique_ptr<gl::Renderer> renderer_;
  dashboard::Dashboard dashboard_;
};

/// Renders one draw list offscreen (its own GL context) and encodes it as PNG; throws
/// std::runtime_error when there is no GL.
std::vector<uint8_t> RenderPng(const std::function<draw::DrawList(text::GlyphAtlas&)>& compose, int width_px,
                               int height_px);

}  // namespace aeroform::offscreen
