// Frames are a function of their inputs (render/dashboard/dashboard.h, ComposeFrame): composed in
// any order with one cache, or from scratch, every frame is the draw list the run's incremental
// dashboard gave, byte for byte. What the cache keeps (trail pixels and marks, the plots' walked
// lines, the title, the observed layout) can then never show in a frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "engine/scene/scene.h"
#include "render/dashboard/dashboard.h"

namespace aeroform::dashboard {
namespace {

// What composing one frame takes, recorded while the run went: the snapshot, the history after
// observing it, the labels' spots before, and the frame with the spots after.
struct Recorded {
  Snapshot snapshot;
  FrameHistory history;
  LabelSpots spots_before, spots_after;
  draw::DrawList frame;
};

// The run's dashboard, observing and composing every frame as the program does, and recording the
// frames `wanted` picks.
class Incremental : public RunObserver {
 public:
  Incremental(const ViewOptions& view, text::GlyphAtlas& atlas, std::vector<int64_t> wanted)
      : dashboard_(view, atlas), wanted_(std::move(wanted)) {}
  bool OnFrame(const Snapshot& s) override {
    const LabelSpots before = dashboard_.label_spots();
    dashboard_.Observe(s);
    draw::DrawList frame = dashboard_.Compose(s);
    if (std::binary_search(wanted_.begin(), wanted_.end(), s.frame)) {
      recorded.push_back({s, dashboard_.history(), before, dashboard_.label_spots(), std::move(frame)});
    }
    thinned = dashboard_.history().generation;
    return true;
  }
  std::vector<Recorded> recorded;
  uint64_t thinned = 0;

 private:
  Dashboard dashboard_;
  std::vector<int64_t> wanted_;
};

// Floats compared by their bits, so that a NaN the same frame carries twice compares equal.
bool SameBits(const draw::DrawList& a, const draw::DrawList& b) {
  if (a.width_px != b.width_px || a.height_px != b.height_px || !(a.background == b.background) ||
      a.regions != b.regions) {
    return false;
  }
  if (a.items.size() != b.items.size()) return false;
  for (size_t i = 0; i < a.items.size(); ++i) {
    if (a.items[i] == b.items[i]) continue;
    const auto* la = std::get_if<draw::Polyline>(&a.items[i].shape);
    const auto* lb = std::get_if<draw::Polyline>(&b.items[i].shape);
    if (!la || !lb || la->points.size() != lb->points.size()) return false;
    if (std::memcmp(la->points.data(), lb->points.data(), la->points.size() * sizeof(draw::Vec2)) != 0) return false;
  }
  return true;
}

struct Case {
  const char* scene;
  std::vector<std::string> overrides;
};

TEST(Compose, FramesInAnyOrderAndFromScratchAreTheIncrementalRunsFrames) {
  const Case cases[] = {
      // a frame every step over 1.6 orbits: 8,760 frames, so that the history is thinned once
      {"demo", {"view.width_px=640", "view.height_px=360", "time.frame_interval_steps=1", "time.duration_orbits=1.6"}},
      {"k1_avoid_linear", {"view.width_px=640", "view.height_px=360"}},
      {"k2_lqr_reconfiguration", {"view.width_px=640", "view.height_px=360", "time.duration_orbits=3"}},
      {"c_variant3_joint", {"view.width_px=640", "view.height_px=360"}},
  };
  text::GlyphAtlas atlas(text::AssetsDir());
  std::mt19937 random(20261225);
  for (const Case& c : cases) {
    SCOPED_TRACE(c.scene);
    const auto parsed = LoadScene(std::string(AEROFORM_SOURCE_DIR "/scenes/") + c.scene + ".toml", c.overrides);
    ASSERT_TRUE(parsed.ok()) << FormatAll(parsed.diagnostics);
    const auto model = CompileScene(*parsed.value);
    ASSERT_TRUE(model.ok()) << FormatAll(model.diagnostics);
    const int64_t count = (*model.value)->FrameCount();
    // 24 frames at random and the last
    std::vector<int64_t> wanted = {count - 1};
    std::uniform_int_distribution<int64_t> any(0, count - 1);
    while (wanted.size() < 25) wanted.push_back(any(random));
    std::sort(wanted.begin(), wanted.end());
    wanted.erase(std::unique(wanted.begin(), wanted.end()), wanted.end());
    const ViewOptions view = ViewOptionsOf(parsed.value->spec.view);
    Incremental run(view, atlas, wanted);
    ASSERT_EQ(aeroform::Run(**model.value, run, true).status, RunResult::Status::kComplete);
    ASSERT_EQ(run.recorded.size(), wanted.size());
    if (std::string(c.scene) == "demo") {
      ASSERT_GE(run.thinned, 1u) << "the history was never thinned";
    }

    std::vector<size_t> order(run.recorded.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), random);
    FrameCache cache;  // one cache through frames in random order
    for (const size_t i : order) {
      const Recorded& r = run.recorded[i];
      SCOPED_TRACE("frame " + std::to_string(r.snapshot.frame));
      LabelSpots cached_spots = r.spots_before, scratch_spots = r.spots_before;
      EXPECT_TRUE(SameBits(ComposeFrame(view, atlas, r.history, r.snapshot, cached_spots, &cache), r.frame));
      EXPECT_TRUE(SameBits(ComposeFrame(view, atlas, r.history, r.snapshot, scratch_spots, nullptr), r.frame));
      EXPECT_EQ(scratch_spots, r.spots_after);
      EXPECT_EQ(cached_spots, r.spots_after);
    }
  }
}

}  // namespace
}  // namespace aeroform::dashboard
