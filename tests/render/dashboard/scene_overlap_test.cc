// Text written over other things, in frames of every shipped scene at 1280×720: each text box
// against every other text box and every satellite, plate, arrow, marker and path of the frame
// (draw::FindCollisions says what hides what). A reviewer reads these frames at a glance.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "engine/scene/scene.h"
#include "render/dashboard/dashboard.h"
#include "render/draw/overlap.h"

namespace aeroform::dashboard {
namespace {

namespace fs = std::filesystem;

// Scene files that run (study files run other scenes).
std::vector<fs::path> ShippedRunScenes() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(AEROFORM_SOURCE_DIR "/scenes")) {
    if (e.path().extension() != ".toml") continue;
    std::ifstream in(e.path());
    std::stringstream text;
    text << in.rdbuf();
    if (text.str().find("\n[study]") == std::string::npos && text.str().rfind("[study]", 0) != 0) {
      out.push_back(e.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string Describe(const draw::Item& item) {
  if (const auto* t = std::get_if<draw::Text>(&item.shape)) return "text \"" + t->utf8 + "\"";
  const char* kinds[] = {"fill", "triangles", "polyline", "disc", "text", "mesh"};
  const char* layers[] = {"solid", "path", "backdrop", "halo"};
  std::ostringstream s;
  s << layers[static_cast<int>(item.layer)] << " " << kinds[item.shape.index()];
  return s.str();
}

// Composes `frames_wanted` frames spread over the run (and the last) and reports every collision.
class Collect : public RunObserver {
 public:
  Collect(const ViewOptions& view, int64_t frame_count, int frames_wanted, text::GlyphAtlas& atlas)
      : atlas_(atlas), dashboard_(view, atlas), every_(std::max<int64_t>(1, frame_count / frames_wanted)),
        last_(frame_count - 1) {}
  bool OnFrame(const Snapshot& s) override {
    dashboard_.Observe(s);
    if (s.frame % every_ != 0 && s.frame != last_) return true;
    const draw::DrawList list = dashboard_.Compose(s);
    ++composed;
    const auto box = [&](const draw::Text& t) {
      const text::Metrics m = atlas_.Measure(t.font, std::max(1, static_cast<int>(std::lround(t.size_px))), t.utf8);
      return draw::TextBox(t, m.width, m.ascent, m.descent);
    };
    for (const draw::Collision& c : draw::FindCollisions(list, box)) {
      const draw::Rect b = box(std::get<draw::Text>(list.items[c.text].shape));
      std::ostringstream at;
      at << " at (" << b.x << ", " << b.y << ") px";
      reports.push_back("frame " + std::to_string(s.frame) + ": " + Describe(list.items[c.text]) + at.str() + " over " +
                        Describe(list.items[c.other]));
    }
    return true;
  }
  std::vector<std::string> reports;
  int composed = 0;

 private:
  text::GlyphAtlas& atlas_;
  Dashboard dashboard_;
  int64_t every_, last_;
};

TEST(SceneOverlap, NoTextInAnyShippedSceneCoversOtherTextOrShapes) {
  text::GlyphAtlas atlas{text::AssetsDir()};
  const std::vector<fs::path> scenes = ShippedRunScenes();
  ASSERT_GE(scenes.size(), 15u);
  for (const fs::path& path : scenes) {
    SCOPED_TRACE(path.filename().string());
    Result<ParsedScene> scene = LoadScene(path.string(), std::vector<std::string>{"view.width_px=1280", "view.height_px=720"});
    ASSERT_TRUE(scene.ok()) << scene.diagnostics.front().message;
    Result<std::shared_ptr<const Model>> model = CompileScene(*scene.value);
    ASSERT_TRUE(model.ok()) << model.diagnostics.front().message;
    const Model& m = **model.value;
    Collect collect(ViewOptionsOf(scene.value->spec.view), m.FrameCount(), 24, atlas);
    aeroform::Run(m, collect, true);
    EXPECT_GE(collect.composed, std::min<int64_t>(24, m.FrameCount()));
    // at most a few lines per scene in the log
    std::string first;
    for (size_t i = 0; i < std::min<size_t>(collect.reports.size(), 12); ++i) first += "\n  " + collect.reports[i];
    EXPECT_TRUE(collect.reports.empty()) << collect.reports.size() << " collisions:" << first;
  }
}

TEST(SceneOverlap, AFarDeputyLeavesTheZoneCloseUpsHeaderLegible) {
  // 480 km away (the demo drifts 250 km in 50 orbits): the clearance in metres ran over the title
  text::GlyphAtlas atlas{text::AssetsDir()};
  Result<ParsedScene> scene = LoadScene(
      AEROFORM_SOURCE_DIR "/scenes/demo.toml",
      std::vector<std::string>{"view.width_px=1280", "view.height_px=720", "time.duration_orbits=0.05",
                               "initial.relative_hcw_constants_m=[0, -250000, 100, 0, 10, 0]"});
  ASSERT_TRUE(scene.ok());
  Result<std::shared_ptr<const Model>> model = CompileScene(*scene.value);
  ASSERT_TRUE(model.ok());
  Collect collect(ViewOptionsOf(scene.value->spec.view), (*model.value)->FrameCount(), 4, atlas);
  aeroform::Run(**model.value, collect, true);
  EXPECT_GE(collect.composed, 4);
  std::string first;
  for (size_t i = 0; i < std::min<size_t>(collect.reports.size(), 12); ++i) first += "\n  " + collect.reports[i];
  EXPECT_TRUE(collect.reports.empty()) << collect.reports.size() << " collisions:" << first;
}

// Two dashboards see every snapshot; one composes every frame, the other only some. Where labels
// went must not depend on which frames were drawn before (--frames ranges, --resume).
class EveryOrSome : public RunObserver {
 public:
  EveryOrSome(const ViewOptions& view, text::GlyphAtlas& atlas, std::set<int64_t> some)
      : every_(view, atlas), some_(view, atlas), wanted_(std::move(some)) {}
  bool OnFrame(const Snapshot& s) override {
    every_.Observe(s);
    some_.Observe(s);
    const draw::DrawList a = every_.Compose(s);
    if (!wanted_.count(s.frame)) return true;
    const draw::DrawList b = some_.Compose(s);
    ++compared;
    EXPECT_EQ(Texts(a), Texts(b)) << "frame " << s.frame;
    return true;
  }
  int compared = 0;

 private:
  static std::vector<std::string> Texts(const draw::DrawList& list) {
    std::vector<std::string> out;
    for (const draw::Item& item : list.items) {
      if (const auto* t = std::get_if<draw::Text>(&item.shape)) {
        std::ostringstream line;
        line << t->utf8 << " @ " << t->pos.x() << ", " << t->pos.y() << " " << static_cast<int>(t->halign)
             << static_cast<int>(t->valign);
        out.push_back(line.str());
      }
    }
    return out;
  }
  Dashboard every_, some_;
  std::set<int64_t> wanted_;
};

TEST(SceneOverlap, LabelsGoWhereTheyGoWhicheverFramesWereDrawnBefore) {
  text::GlyphAtlas atlas{text::AssetsDir()};
  for (const char* name : {"k1_avoid_linear", "j2_free_flight", "c_variant1_joint"}) {
    SCOPED_TRACE(name);
    Result<ParsedScene> scene = LoadScene(std::string(AEROFORM_SOURCE_DIR "/scenes/") + name + ".toml");
    ASSERT_TRUE(scene.ok());
    Result<std::shared_ptr<const Model>> model = CompileScene(*scene.value);
    ASSERT_TRUE(model.ok());
    EveryOrSome run(ViewOptionsOf(scene.value->spec.view), atlas, {150, 200, 201, 280});
    aeroform::Run(**model.value, run, true);
    EXPECT_EQ(run.compared, 4);
  }
}

}  // namespace
}  // namespace aeroform::dashboard
