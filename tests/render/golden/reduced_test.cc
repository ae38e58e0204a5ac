// Frames drawn from the simplified trails and series (render/draw/simplify.h) against frames drawn
// from every sample: they agree under the snapshot comparison (docs/snapshots.md), on the scenes
// whose lines are densest (a long demo's trail, the LQR's chattering controls, the thrust scene's
// trail of 1,700 points in 180 px).
//
// AEROFORM_REDUCED_DUMP=DIR writes both frames and their diff image there, to look at.
// AEROFORM_REDUCED_EVERY=N compares every Nth frame of every shipped scene instead (minutes), or
// of the one AEROFORM_REDUCED_SCENE names (a file in scenes/).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "engine/scene/scene.h"
#include "render/dashboard/dashboard.h"
#include "render/gl/context.h"
#include "render/gl/renderer.h"
#include "render/image/compare.h"
#include "render/image/image.h"

namespace aeroform {
namespace {

struct Case {
  const char* scene;
  std::vector<std::string> overrides;
  std::set<int64_t> frames;  // negative: counted from the end
  std::string file = {};     // the scene's file (`scene`'s when given)
};

// Both dashboards see every snapshot; at the frames asked for, each composes its frame and `check`
// compares them.
struct Both final : RunObserver {
  using Check = std::function<void(const draw::DrawList&, const draw::DrawList&, int64_t)>;
  Both(dashboard::Dashboard& every_sample, dashboard::Dashboard& simplified, std::set<int64_t> frames, Check c)
      : full(every_sample), reduced(simplified), at(std::move(frames)), check(std::move(c)) {}
  bool OnFrame(const Snapshot& s) override {
    full.Observe(s);
    reduced.Observe(s);
    if (at.contains(s.frame)) check(full.Compose(s), reduced.Compose(s), s.frame), ++checked;
    return true;
  }
  dashboard::Dashboard &full, &reduced;
  std::set<int64_t> at;
  Check check;
  size_t checked = 0;
};

size_t Points(const draw::DrawList& list) {
  size_t n = 0;
  for (const draw::Item& item : list.items) {
    if (const auto* line = std::get_if<draw::Polyline>(&item.shape)) n += line->points.size();
  }
  return n;
}

void Dump(const std::string& stem, const image::Rgb8& full, const image::Rgb8& reduced, const image::Comparison& cmp) {
  for (const auto& [suffix, img] : {std::pair{"_full.png", full}, {"_reduced.png", reduced}, {"_diff.png", image::DiffImage(full, cmp)}}) {
    const std::vector<uint8_t> png = image::EncodePng(img);
    std::ofstream(stem + suffix, std::ios::binary).write(reinterpret_cast<const char*>(png.data()),
                                                         static_cast<std::streamsize>(png.size()));
  }
}

TEST(Reduced, FramesOfSimplifiedLinesAgreeWithFramesOfEverySample) {
  auto context_made = gl::CreateContext();
  ASSERT_TRUE(context_made.ok()) << context_made.Message();
  const auto context = std::move(*context_made.value);
  text::GlyphAtlas atlas(text::AssetsDir());
  auto renderer_made = gl::Renderer::Create(1280, 720, {true, 0}, atlas);
  ASSERT_TRUE(renderer_made.ok()) << renderer_made.Message();
  auto renderer = std::move(*renderer_made.value);
  renderer->set_retained(false);  // each frame on its own
  std::vector<Case> cases = {
      {"demo.toml", {"time.duration_orbits=4"}, {900, 1600, -1}},
      {"k2_lqr_reconfiguration.toml", {}, {1000, 2000}},
      {"c_variant3_joint.toml", {}, {1700}},
  };
  const char* every_env = std::getenv("AEROFORM_REDUCED_EVERY");
  const int64_t every = every_env ? std::max(1, std::atoi(every_env)) : 0;
  if (every > 0) {
    cases.clear();
    for (const auto& entry : std::filesystem::directory_iterator(AEROFORM_SOURCE_DIR "/scenes")) {
      const std::string file = entry.path().filename().string();
      const char* only = std::getenv("AEROFORM_REDUCED_SCENE");
      if (entry.path().extension() == ".toml" && (!only || file == only)) cases.push_back({nullptr, {}, {}, file});
    }
    std::sort(cases.begin(), cases.end(), [](const Case& a, const Case& b) { return a.file < b.file; });
  }
  const char* dump = std::getenv("AEROFORM_REDUCED_DUMP");
  int worst = 0;
  size_t frames = 0;
  for (Case& c : cases) {
    if (c.scene) c.file = c.scene;
    const auto parsed = LoadScene(std::string(AEROFORM_SOURCE_DIR "/scenes/") + c.file, c.overrides);
    ASSERT_TRUE(parsed.ok()) << FormatAll(parsed.diagnostics);
    const auto model = CompileScene(*parsed.value);
    ASSERT_TRUE(model.ok()) << FormatAll(model.diagnostics);
    std::set<int64_t> at;
    for (const int64_t f : c.frames) at.insert(f >= 0 ? f : (*model.value)->FrameCount() + f);
    for (int64_t f = 0; every > 0 && f < (*model.value)->FrameCount(); f += every) at.insert(f);
    dashboard::ViewOptions view = dashboard::ViewOptionsOf(parsed.value->spec.view);
    view.width_px = 1280, view.height_px = 720;
    dashboard::ViewOptions all = view;
    all.simplify_px = 0.0f;
    dashboard::Dashboard full(all, atlas), reduced(view, atlas);
    size_t points_full = 0, points_reduced = 0;
    int scene_worst = 0;
    Both both(full, reduced, at, [&](const draw::DrawList& a, const draw::DrawList& b, int64_t frame) {
      const std::string name = c.file + " frame " + std::to_string(frame);
      image::Rgb8 ia{1280, 720, {}}, ib{1280, 720, {}};
      renderer->Draw(a);
      renderer->ReadRgb(ia.pixels);
      renderer->Draw(b);
      renderer->ReadRgb(ib.pixels);
      const image::Comparison cmp = image::CompareImages(ia, ib);
      if (dump) Dump(std::string(dump) + "/" + c.file.substr(0, c.file.find('.')) + "_" + std::to_string(frame), ia, ib, cmp);
      EXPECT_TRUE(cmp.agree) << name << ": counted " << cmp.counted_px << " px, largest cluster " << cmp.largest_cluster_px;
      EXPECT_LE(Points(b), Points(a)) << name;
      points_full += Points(a), points_reduced += Points(b);
      scene_worst = std::max(scene_worst, cmp.max_channel);
    });
    aeroform::Run(**model.value, both, /*frames=*/true);
    ASSERT_EQ(both.checked, at.size()) << c.file;
    if (every == 0) {
      EXPECT_LT(points_reduced, points_full * 2 / 3) << c.file;  // the dense scenes
    }
    std::printf("%s: %zu frames, polyline points %zu -> %zu, largest difference %d levels\n", c.file.c_str(),
                both.checked, points_full, points_reduced, scene_worst);
    worst = std::max(worst, scene_worst);
    frames += both.checked;
  }
  std::printf("%zu frames compared, largest difference %d levels\n", frames, worst);
}

}  // namespace
}  // namespace aeroform
