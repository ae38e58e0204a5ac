// The label placer on hand-made scenes: a label takes its first spot that covers nothing, stays
// where it was while that spot is free, crosses a path only on a halo, and what it picks is free
// by the exact geometry too (draw::FindCollisions).
#include "render/dashboard/labels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render/draw/overlap.h"

namespace aeroform::dashboard {
namespace {

struct LabelsTest : ::testing::Test {
  text::GlyphAtlas atlas{text::AssetsDir()};
  draw::DrawList list;
  std::map<std::string, size_t> memory;
  const draw::Rect region{0, 0, 400, 300};

  std::vector<draw::Collision> Collisions() {
    return draw::FindCollisions(list, [&](const draw::Text& t) {
      const text::Metrics m = atlas.Measure(t.font, static_cast<int>(std::lround(t.size_px)), t.utf8);
      return draw::TextBox(t, m.width, m.ascent, m.descent);
    });
  }
  // one frame: a body at `body` (a 20 px square), a path along y = path_y, the label "sat" about (200, 150)
  size_t Frame(draw::Vec2 body, float path_y) {
    list.items.clear();
    list.items.push_back({region, draw::RectOf({body.x() - 10, body.y() - 10, 20, 20}, {})});
    list.items.push_back({region, draw::Polyline{{{0, path_y}, {400, path_y}}, 2.0f, {}}, draw::Layer::kPath});
    LabelPlacer placer(list, region, 3.0f, atlas, memory);
    placer.MarkFrom(0);
    return placer.Place("sat", {{}, "sat", 14.0f, {}}, SpotsAround({200, 150}, 12.0f), {0, 0, 0, 0.85f});
  }
};

TEST_F(LabelsTest, SpotsPointTheirTextAwayFromTheAnchorInTheOrderAsked) {
  const std::vector<LabelSpot> spots = SpotsAround({100, 100}, 10.0f, {-1, 1});  // below left first
  ASSERT_EQ(spots.size(), 8u);
  EXPECT_NEAR(spots[0].pos.x(), 100 - 10 / std::sqrt(2.0f), 1e-4);
  EXPECT_NEAR(spots[0].pos.y(), 100 + 10 / std::sqrt(2.0f), 1e-4);
  EXPECT_EQ(spots[0].halign, draw::Align::kEnd);    // extends left
  EXPECT_EQ(spots[0].valign, draw::Align::kStart);  // and down
  EXPECT_EQ(spots[7].halign, draw::Align::kStart);  // the last, above right, the opposite
  EXPECT_EQ(spots[7].valign, draw::Align::kEnd);
  EXPECT_EQ(SpotsAround({0, 0}, {5.0f, 9.0f}).size(), 16u);
}

TEST_F(LabelsTest, ALabelAvoidsABodyAndStaysWhereItWentWhileThatIsFree) {
  EXPECT_EQ(Frame({400, 0}, 290), 0u);  // nothing near: the first spot (east)
  EXPECT_TRUE(Collisions().empty());
  const size_t moved = Frame({225, 150}, 290);  // a body on the east spot
  EXPECT_NE(moved, 0u);
  EXPECT_TRUE(Collisions().empty());
  EXPECT_EQ(Frame({400, 0}, 290), moved);  // the body gone: it stays put, no jump back
  // the body on its new spot: it moves on
  const LabelSpot s = SpotsAround({200, 150}, 12.0f)[moved];  // a copy: the list is a temporary
  EXPECT_NE(Frame({s.pos.x(), s.pos.y()}, 290), moved);
  EXPECT_TRUE(Collisions().empty());
}

TEST_F(LabelsTest, ALabelWithEverySpotOnAPathIsDrawnOnAHalo) {
  // a thick path through every spot's row cannot be avoided: around (200, 150) ± 12 px
  list.items.clear();
  for (float y = 130; y <= 170; y += 4) {
    list.items.push_back({region, draw::Polyline{{{0, y}, {400, y}}, 2.0f, {}}, draw::Layer::kPath});
  }
  LabelPlacer placer(list, region, 3.0f, atlas, memory);
  placer.MarkFrom(0);
  placer.Place("sat", {{}, "sat", 14.0f, {}}, SpotsAround({200, 150}, 12.0f), {0, 0, 0, 0.85f});
  ASSERT_GE(list.items.size(), 2u);
  EXPECT_EQ(list.items[list.items.size() - 2].layer, draw::Layer::kHalo);
  EXPECT_TRUE(Collisions().empty());
  // without the halo the label would be on the paths
  list.items.erase(list.items.end() - 2);
  EXPECT_FALSE(Collisions().empty());
}

TEST_F(LabelsTest, AGrowingPathMarksTheCellsTheWholePathMarks) {
  // a trail that loops, leaves the region and comes back, with a NaN sample, grown a few points a
  // frame under a body; marked through kept marks it must mark each frame's cells exactly
  std::vector<draw::Vec2> trail;
  for (int i = 0; i < 900; ++i) {
    const float t = 0.02f * static_cast<float>(i), r = 40.0f + 0.3f * static_cast<float>(i);
    trail.emplace_back(200.0f + r * std::cos(t), 150.0f + 0.8f * r * std::sin(3.0f * t));
  }
  trail[417] = {std::nanf(""), 3.0f};
  const draw::Rect clip{20, 10, 330, 260};
  PathMarks kept;
  const auto marks_of = [&](const draw::Polyline& line, float width, PathMarks* through) {
    list.items.clear();
    list.items.push_back({region, draw::RectOf({190, 140, 20, 20}, {})});
    draw::Polyline l = line;
    l.width_px = width;
    list.items.push_back({clip, std::move(l), draw::Layer::kPath});
    LabelPlacer placer(list, region, 3.0f, atlas, memory);
    if (through) {
      placer.MarkFrom(0, {{1, through}});
    } else {
      placer.MarkFrom(0);
    }
    return placer.marks();
  };
  draw::Polyline line{{}, 2.5f, {}};
  size_t frames = 0;
  for (size_t n = 1; n <= trail.size(); n = n < trail.size() ? std::min(trail.size(), n + 1 + n % 7) : n + 1, ++frames) {
    line.points.assign(trail.begin(), trail.begin() + static_cast<std::ptrdiff_t>(n));
    const std::vector<uint8_t> whole = marks_of(line, 2.5f, nullptr);
    ASSERT_EQ(marks_of(line, 2.5f, &kept), whole) << n << " points";
    ASSERT_GT(std::count(whole.begin(), whole.end(), 1), 0);
  }
  // each segment was marked once, not once a frame
  EXPECT_EQ(kept.segments_marked(), trail.size() - 1);
  EXPECT_GT(frames, 200u);
  // a point behind the end moved, another width, a shorter line: each marks afresh, and rightly
  line.points[300] += draw::Vec2(0, 60);
  EXPECT_EQ(marks_of(line, 2.5f, &kept), marks_of(line, 2.5f, nullptr));
  EXPECT_EQ(marks_of(line, 9.0f, &kept), marks_of(line, 9.0f, nullptr));
  line.points.resize(500);
  EXPECT_EQ(marks_of(line, 9.0f, &kept), marks_of(line, 9.0f, nullptr));
  EXPECT_EQ(kept.segments_marked(), 3 * (trail.size() - 1) + 499);
}

}  // namespace
}  // namespace aeroform::dashboard
