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
#include "render/chart/chart.h"
#include "render/dashboard/dashboard.h"
#include "render/dashboard/painter.h"
#include "render/dashboard/plots.h"
#include "render/draw/overlap.h"
#include "tests/render/dashboard/shipped_scenes.h"

namespace aeroform::dashboard {
namespace {

namespace fs = std::filesystem;

// Scene files that run (study files run other scenes).
std::vector<fs::path> ShippedRunScenes() { return testing::ShippedScenes(false); }

std::string Describe(const draw::Item& item) {
  if (const auto* t = std::get_if<draw::Text>(&item.shape)) return "text \"" + t->utf8 + "\"";
  const char* kinds[] = {"fill", "triangles", "polyline", "disc", "text", "mesh"};
  const char* layers[] = {"solid", "path", "backdrop", "halo"};
  std::ostringstream s;
  s << layers[static_cast<int>(item.layer)] << " " << kinds[item.shape.index()];
  return s.str();
}

bool Inside(const draw::Rect& r, const draw::Vec2& p) {
  constexpr float e = 0.01f;
  return p.x() >= r.x - e && p.x() <= r.x + r.w + e && p.y() >= r.y - e && p.y() <= r.y + r.h + e;
}

// The points of an item that must lie in its clip (a line's centre line, a disc's centre).
std::vector<draw::Vec2> PointsOf(const draw::Item& item) {
  if (const auto* l = std::get_if<draw::Polyline>(&item.shape)) return l->points;
  if (const auto* t = std::get_if<draw::Triangles>(&item.shape)) return t->corners;
  if (const auto* d = std::get_if<draw::Disc>(&item.shape)) return {d->center};
  return {};
}

// Composes `frames_wanted` frames spread over the run (and the last) and reports every collision,
// every item of a plot that reaches outside it, every stretch of a series beyond a plot's range
// that is not marked (in the frames composed), and every 3-D frame whose last orbit's path spans
// less than half the formation view's shorter side (all frames after the first orbit).
class Collect : public RunObserver {
 public:
  Collect(const ViewOptions& view, int64_t frame_count, int frames_wanted, text::GlyphAtlas& atlas)
      : atlas_(atlas), view_(view), dashboard_(view, atlas), every_(std::max<int64_t>(1, frame_count / frames_wanted)),
        last_(frame_count - 1) {}
  bool OnFrame(const Snapshot& s) override {
    dashboard_.Observe(s);
    if (view_.camera_3d && s.t_s >= s.period_s) CheckFollows(s);  // every frame: it composes nothing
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
    CheckPlots(s, list);
    return true;
  }
  std::vector<std::string> reports;  // collisions
  std::vector<std::string> hidden;   // data a plot or view leaves out without saying so
  int composed = 0;

 private:
  void CheckPlots(const Snapshot& s, const draw::DrawList& list) {
    const float u = static_cast<float>(view_.height_px) / 720.0f;
    const std::vector<draw::Rect> slots = PlotSlots(LayoutOf(view_), view_);
    for (size_t i = 0; i < slots.size(); ++i) {
      const chart::Chart c = FindPlot(view_.plots[i])(PlotInput{s, dashboard_.history().samples, slots[i], u});
      const draw::Rect plot = chart::PlotArea(c, atlas_);
      const std::string where = "frame " + std::to_string(s.frame) + ", plot " + view_.plots[i] + ": ";
      size_t marks = 0;
      for (const draw::Item& item : list.items) {
        if (!(item.clip == plot)) continue;
        for (const draw::Vec2& p : PointsOf(item)) {
          if (!Inside(plot, p)) hidden.push_back(where + Describe(item) + " reaches outside the plot");
        }
        const auto* t = std::get_if<draw::Triangles>(&item.shape);
        const bool series_colour = t && std::any_of(c.series.begin(), c.series.end(),
                                                    [&](const chart::Series& k) { return k.color == t->color; });
        marks += series_colour && t->corners.size() == 3 &&
                 (t->corners[0].y() == plot.y || t->corners[0].y() == plot.y + plot.h);
      }
      const size_t off = chart::OffRangeOf(c).size();
      if (marks != off) {
        hidden.push_back(where + std::to_string(off) + " stretches beyond the range, " + std::to_string(marks) + " marked");
      }
    }
  }

  void CheckFollows(const Snapshot& s) {
    const Layout layout = LayoutOf(view_);
    const FormationFit fit = FitOf(layout, view_, dashboard_.history());
    const Projector to_px{fit.sat1_px, static_cast<float>(fit.px_per_m), Camera::Of(view_)};
    draw::Vec2 lo(1e30f, 1e30f), hi(-1e30f, -1e30f);
    const auto& samples = dashboard_.history().samples;
    for (auto it = samples.rbegin(); it != samples.rend() && it->t_s >= s.t_s - s.period_s; ++it) {
      const draw::Vec2 p = to_px(it->rel_O_m);
      lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    }
    const float span = (hi - lo).maxCoeff(), need = 0.5f * std::min(layout.formation.w, layout.formation.h);
    // the view holds at least 1 m either side of its middle: a path within 2 m on the screen (the
    // satellites met, their icons larger than their motion) is shown whole, not magnified
    if (span / fit.px_per_m < 2.0) return;
    if (span < need) {
      hidden.push_back("frame " + std::to_string(s.frame) + ": the last orbit's path spans " + std::to_string(span) +
                       " px of the formation view, less than " + std::to_string(need));
    }
  }

  text::GlyphAtlas& atlas_;
  ViewOptions view_;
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
    std::string hidden;
    for (size_t i = 0; i < std::min<size_t>(collect.hidden.size(), 12); ++i) hidden += "\n  " + collect.hidden[i];
    EXPECT_TRUE(collect.hidden.empty()) << collect.hidden.size() << " hidden:" << hidden;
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
