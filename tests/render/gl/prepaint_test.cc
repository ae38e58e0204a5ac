// Panels painted by the clear: the uncovered rectangles against a pixel count, and when the
// planning must refuse.
#include "render/gl/prepaint.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace aeroform::gl {
namespace {

// How many of `rects` cover each pixel of a w × h frame.
std::vector<int> Coverage(const std::vector<PixelRect>& rects, int w, int h) {
  std::vector<int> n(static_cast<size_t>(w * h), 0);
  for (const PixelRect& r : rects) {
    for (int y = std::max(r.y0, 0); y < std::min(r.y1, h); ++y) {
      for (int x = std::max(r.x0, 0); x < std::min(r.x1, w); ++x) ++n[static_cast<size_t>(y * w + x)];
    }
  }
  return n;
}

TEST(Prepaint, TheUncoveredRectanglesCoverEveryOtherPixelOnce) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(-10, 90);
  for (int trial = 0; trial < 300; ++trial) {
    const int w = 80, h = 60;
    std::vector<PixelRect> covered;
    const int n = trial % 9;
    for (int k = 0; k < n; ++k) {
      const int x0 = coord(rng), y0 = coord(rng);
      covered.push_back({x0, y0, x0 + coord(rng) / 2, y0 + coord(rng) / 2});  // some empty, some overlapping
    }
    const std::vector<PixelRect> gaps = Uncovered(covered, w, h);
    const std::vector<int> c = Coverage(covered, w, h), g = Coverage(gaps, w, h);
    for (size_t i = 0; i < c.size(); ++i) {
      ASSERT_EQ(g[i], c[i] == 0 ? 1 : 0) << "trial " << trial << ", pixel " << i % w << ", " << i / w;
    }
    for (const PixelRect& r : gaps) EXPECT_FALSE(r.empty());
  }
}

TEST(Prepaint, APanelsGapsAreAFewRectangles) {
  // a dashboard's layout: a header and five panels 10 px apart, edges on thirds of a pixel
  std::vector<PixelRect> panels;
  for (const draw::Rect& r : {draw::Rect{0, 0, 1280, 40}, draw::Rect{10, 50, 810, 474}, draw::Rect{830, 50, 440, 265.44f},
                              draw::Rect{830, 325.44f, 440, 198.56f}, draw::Rect{10, 534, 413.333f, 176},
                              draw::Rect{433.333f, 534, 413.333f, 176}, draw::Rect{856.667f, 534, 413.333f, 176}}) {
    panels.push_back(FillPixels(r, {0, 0, 1280, 720}));
  }
  const std::vector<PixelRect> gaps = Uncovered(panels, 1280, 720);
  long long area = 0;
  for (const PixelRect& r : gaps) area += r.area();
  long long panel_area = 0;
  for (const PixelRect& r : panels) panel_area += r.area();
  EXPECT_EQ(area + panel_area, 1280 * 720);  // the panels do not overlap
  EXPECT_LE(gaps.size(), 20u);  // a few rectangles (13 today): gaps merge down where their columns agree
}

// The fills painted by the clear, as indices, or {} for none.
std::vector<size_t> Painted(const std::vector<Footprint>& items) {
  const std::optional<Prepaint> plan = PlanPrepaint(items, 100, 100);
  return plan ? plan->fills : std::vector<size_t>{};
}

TEST(Prepaint, AFillIsPaintedByTheClearWhenNothingBeforeItButItsColourIsUnderIt) {
  const draw::Color panel = draw::Hex(0x161b26), other = draw::Hex(0x303030);
  std::vector<Footprint> items = {
      {true, panel, {0, 0, 100, 10}},
      {false, {}, {5, 2, 50, 8}},  // a title on the header
      {true, panel, {0, 12, 100, 100}},
      {false, {}, {10, 20, 60, 60}},  // a plot inside the panel
      {true, other, {60, 70, 90, 90}},  // a legend box of its own colour, after the plot
  };
  const std::optional<Prepaint> plan = PlanPrepaint(items, 100, 100);
  ASSERT_TRUE(plan.has_value());
  EXPECT_TRUE(SameRgb(plan->color, panel));
  EXPECT_EQ(plan->fills, (std::vector<size_t>{0, 2}));
  ASSERT_EQ(plan->uncovered.size(), 1u);  // the row between the header and the panel
  EXPECT_EQ(plan->uncovered[0].y0, 10);
  EXPECT_EQ(plan->uncovered[0].y1, 12);

  // the legend box may overlap the plot before it: it is drawn in its place as before
  items[4].pixels = {50, 50, 90, 90};
  EXPECT_EQ(Painted(items), (std::vector<size_t>{0, 2}));

  // a fill of another colour under a later panel: that panel is drawn in its place, and the
  // header alone (1,000 pixels) is not worth clearing the 9,000 it leaves
  items.insert(items.begin(), Footprint{true, other, {90, 90, 95, 95}});
  EXPECT_EQ(Painted(items), std::vector<size_t>{});
  items.erase(items.begin());

  // a plot drawn before the panel under it: the same
  items.insert(items.begin() + 2, Footprint{false, {}, {40, 40, 45, 45}});
  EXPECT_EQ(Painted(items), std::vector<size_t>{});
  items.erase(items.begin() + 2);

  // of two panels, the one with a line under it is drawn in its place, the other painted
  EXPECT_EQ(Painted({{true, panel, {0, 0, 100, 80}}, {false, {}, {10, 85, 20, 95}}, {true, panel, {0, 82, 100, 100}}}),
            (std::vector<size_t>{0}));

  // the other colour fills more, but its box lies on the plot before it
  items[4].pixels = {0, 15, 100, 100};
  EXPECT_EQ(Painted(items), (std::vector<size_t>{0, 2}));

  // panels covering too little: the gaps would cost more than the panels
  EXPECT_EQ(Painted({{true, panel, {0, 0, 10, 10}}}), std::vector<size_t>{});
  EXPECT_EQ(Painted({{false, {}, {0, 0, 10, 10}}}), std::vector<size_t>{});
}

TEST(Prepaint, AFillsPixelsAreItsScissorBoxWithinTheClip) {
  const PixelRect p = FillPixels({10.2f, 5.5f, 20.0f, 4.0f}, {0, 0, 25.5f, 100});
  EXPECT_EQ(p.x0, 10);
  EXPECT_EQ(p.y0, 5);
  EXPECT_EQ(p.x1, 26);
  EXPECT_EQ(p.y1, 10);
  EXPECT_TRUE(FillPixels({10, 10, 5, 5}, {0, 0, 10, 10}).empty());  // they only touch
  // coordinates of a state gone non-finite stay ints (within ±2^30)
  const float nan = std::numeric_limits<float>::quiet_NaN(), huge = 1e30f;
  const PixelRect far = ScissorPixels({-huge, nan, 2 * huge, 1});
  EXPECT_EQ(far.x0, -(1 << 30));
  EXPECT_EQ(far.x1, 1 << 30);
  EXPECT_EQ(far.y0, -(1 << 30));
}

}  // namespace
}  // namespace aeroform::gl
