#include "render/offscreen/offscreen.h"

#include <stdexcept>
#include <string>

#include "engine/io/assets.h"

namespace aeroform::offscreen {

std::unique_ptr<gl::Context> MakeContext() {
  auto made = gl::CreateContext();
  if (!made.ok()) throw std::runtime_error(made.Message());
  return std::move(*made.value);
}

namespace {

std::unique_ptr<gl::Renderer> MakeRenderer(int width_px, int height_px, gl::Antialiasing aa, text::GlyphAtlas& atlas) {
  auto made = gl::Renderer::Create(width_px, height_px, aa, atlas);
  if (!made.ok()) throw std::runtime_error(made.Message());
  return std::move(*made.value);
}

}  // namespace

DashboardRenderer::DashboardRenderer(const ViewSpec& view)
    : context_(MakeContext()),
      atlas_(std::make_unique<text::GlyphAtlas>(text::AssetsDir())),
      renderer_(MakeRenderer(static_cast<int>(view.width_px), static_cast<int>(view.height_px),
                             gl::Antialiasing{view.antialias, static_cast<int>(view.msaa_samples)}, *atlas_)),
      dashboard_(dashboard::ViewOptionsOf(view), *atlas_) {}

void DashboardRenderer::Draw(const Snapshot& snapshot, image::Rgb8& frame) {
  renderer_->Draw(dashboard_.Compose(snapshot));
  frame.width = renderer_->width_px();
  frame.height = renderer_->height_px();
  renderer_->ReadRgb(frame.pixels);
}

void DashboardRenderer::Draw(const Snapshot& snapshot, image::Rgba8& frame) {
  renderer_->Draw(dashboard_.Compose(snapshot));
  frame.width = renderer_->width_px();
  frame.height = renderer_->height_px();
  renderer_->ReadRgba(frame.pixels);
}

std::vector<uint8_t> RenderPng(const std::function<draw::DrawList(text::GlyphAtlas&)>& compose, int width_px,
                               int height_px) {
  const auto context = MakeContext();
  text::GlyphAtlas atlas(text::AssetsDir());
  const auto renderer = MakeRenderer(width_px, height_px, gl::Antialiasing{true, 0}, atlas);
  renderer->Draw(compose(atlas));
  image::Rgb8 frame;
  frame.width = width_px;
  frame.height = height_px;
  renderer->ReadRgb(frame.pixels);
  return image::EncodePng(frame, image::PngOptions{6, false});
}

}  // namespace aeroform::offscreen
