// Text written over other things in every picture the program writes besides frames (those are
// SceneOverlap's): each shipped study's chart.png, each shipped LQR run's admissible_region.png, and
// the contact sheet of each shipped run, at the scenes' own sizes.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/core/feature.h"
#include "engine/scene/scene.h"
#include "engine/scene/study.h"
#include "engine/study/study.h"
#include "render/dashboard/family_view.h"
#include "render/dashboard/study_chart.h"
#include "render/draw/overlap.h"
#include "render/frames/contact_sheet.h"
#include "render/run/study.h"
#include "tests/render/dashboard/shipped_scenes.h"

namespace aeroform::dashboard {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> Shipped(bool studies) { return testing::ShippedScenes(studies); }

// A shipped run scene, compiled.
std::shared_ptr<const Model> Compiled(const fs::path& path, ParsedScene* parsed = nullptr) {
  const Result<ParsedScene> scene = LoadScene(path.string());
  EXPECT_TRUE(scene.ok()) << scene.Message();
  if (!scene.ok()) return nullptr;
  const auto model = CompileScene(*scene.value);
  EXPECT_TRUE(model.ok()) << model.Message();
  if (parsed) *parsed = *scene.value;
  return model.ok() ? *model.value : nullptr;
}

// Every text of `list` over another text or a shape, described.
std::vector<std::string> Collisions(const draw::DrawList& list, text::GlyphAtlas& atlas) {
  const auto box = [&](const draw::Text& t) {
    const text::Metrics m = atlas.Measure(t.font, std::max(1, static_cast<int>(std::lround(t.size_px))), t.utf8);
    return draw::TextBox(t, m.width, m.ascent, m.descent);
  };
  std::vector<std::string> out;
  for (const draw::Collision& c : draw::FindCollisions(list, box)) {
    const auto* other = std::get_if<draw::Text>(&list.items[c.other].shape);
    const char* kinds[] = {"fill", "triangles", "polyline", "disc", "text", "mesh"};
    const char* layers[] = {"solid", "path", "backdrop", "halo"};
    const draw::Item& o = list.items[c.other];
    const std::string shape = std::string(layers[static_cast<int>(o.layer)]) + " " + kinds[o.shape.index()];
    const draw::Rect b = box(std::get<draw::Text>(list.items[c.text].shape));
    out.push_back("\"" + std::get<draw::Text>(list.items[c.text].shape).utf8 + "\" at (" + std::to_string(b.x) + ", " +
                  std::to_string(b.y) + ") over " + (other ? "\"" + other->utf8 + "\"" : shape));
  }
  return out;
}

std::string Joined(const std::vector<std::string>& lines) {
  std::string s;
  for (size_t i = 0; i < std::min<size_t>(lines.size(), 12); ++i) s += "\n  " + lines[i];
  return s;
}

TEST(PictureOverlap, NoTextInAnyShippedStudysChartCoversOtherTextOrShapes) {
  text::GlyphAtlas atlas{text::AssetsDir()};
  const std::vector<fs::path> studies = Shipped(true);
  ASSERT_GE(studies.size(), 8u);
  for (const fs::path& path : studies) {
    SCOPED_TRACE(path.filename().string());
    const Result<ParsedScene> scene = LoadScene(path.string());
    ASSERT_TRUE(scene.ok()) << scene.Message();
    const Result<StudyPlan> plan = CompileStudy(*scene.value);
    ASSERT_TRUE(plan.ok()) << plan.Message();
    const Result<StudyTable> table = RunStudy(*plan.value, 2);
    ASSERT_TRUE(table.ok()) << table.Message();
    const draw::DrawList chart =
        StudyChart(*table.value, run::StudyChartOptionsOf(*plan.value, *table.value, scene.value->spec.view), atlas);
    const std::vector<std::string> found = Collisions(chart, atlas);
    EXPECT_TRUE(found.empty()) << found.size() << " collisions:" << Joined(found);
  }
}

// What a run records for its family's charts: the demanded and realised control every frame
// interval (render/run/pipeline.cc).
struct Recorder final : RunObserver {
  explicit Recorder(int64_t interval) : every(interval) {}
  bool OnStep(const StepRecord& r) override {
    if (r.tick % every == 0) demanded.push_back(r.u_dem), realised.push_back(r.u);
    return true;
  }
  int64_t every;
  std::vector<Eigen::Vector3d> demanded, realised;
};

TEST(PictureOverlap, NoTextInAnyShippedRunsFamilyChartCoversOtherTextOrShapes) {
  text::GlyphAtlas atlas{text::AssetsDir()};
  int charts = 0;
  for (const fs::path& path : Shipped(false)) {
    SCOPED_TRACE(path.filename().string());
    const auto model = Compiled(path);
    ASSERT_TRUE(model);
    const Model& m = *model;
    const FamilyView* view = FamilyViewOf(m.feature ? m.feature->Name() : "");
    if (!view || !view->run_extras) continue;
    Recorder recorded(m.frame_interval_steps);
    aeroform::Run(m, recorded, false);
    for (const RunChart& chart : view->run_extras(m, {recorded.demanded, recorded.realised}).charts) {
      ++charts;
      const std::vector<std::string> found = Collisions(chart.draw(atlas), atlas);
      EXPECT_TRUE(found.empty()) << chart.file << ": " << found.size() << " collisions:" << Joined(found);
    }
  }
  EXPECT_GE(charts, 5);  // the LQR runs' admissible regions
}

TEST(PictureOverlap, EveryContactSheetLabelStaysInItsCellApartFromTheOthers) {
  text::GlyphAtlas atlas{text::AssetsDir()};
  for (const fs::path& path : Shipped(false)) {
    SCOPED_TRACE(path.filename().string());
    ParsedScene scene;
    const auto model = Compiled(path, &scene);
    ASSERT_TRUE(model);
    const Model& m = *model;
    const int w = static_cast<int>(scene.spec.view.width_px), h = static_cast<int>(scene.spec.view.height_px);
    frames::ContactSheet sheet(m.FrameCount(), w, h);
    const image::Rgb8 blank{w, h, std::vector<uint8_t>(static_cast<size_t>(3 * w * h))};
    const std::vector<int64_t> picks = frames::ContactSheet::Picks(m.FrameCount(), 12);
    for (const int64_t f : picks) {
      const double t_s = m.TimeOf(f * m.frame_interval_steps);
      sheet.Add(f, t_s, t_s / m.orbit.period_s, blank);
    }
    const auto labels = sheet.Labels(atlas);
    ASSERT_EQ(labels.size(), picks.size());
    for (size_t k = 0; k < labels.size(); ++k) {
      const draw::Rect& b = labels[k].box;
      const draw::Rect cell = sheet.Cell(k);
      EXPECT_GE(b.x, cell.x) << labels[k].text;
      EXPECT_LE(b.x + b.w, cell.x + cell.w + 0.5f) << labels[k].text;
      EXPECT_GE(b.y, cell.y + cell.h - 24.0f) << labels[k].text;  // beneath its thumbnail
      EXPECT_LE(b.y + b.h, cell.y + cell.h) << labels[k].text;
      EXPECT_EQ(labels[k].text.find("…"), std::string::npos) << "elided at the scene's size: " << labels[k].text;
    }
  }
}

}  // namespace
}  // namespace aeroform::dashboard
