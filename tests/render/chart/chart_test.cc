// The chart module: ticks, the plot area, contour lines.
#include "render/chart/chart.h"

#include <gtest/gtest.h>

#include <cmath>

namespace aeroform::chart {
namespace {

TEST(Chart, NiceTicksAreOneTwoFiveSteps) {
  EXPECT_EQ(NiceTicks(0, 5472, 5), (std::vector<double>{0, 2000, 4000}));
  // the raw step (hi − lo)/max_ticks rounds up to 1, 2 or 5 × 10^k
  EXPECT_EQ(NiceTicks(-0.5, 0.8, 6), (std::vector<double>{-0.5, 0.0, 0.5}));  // 0.217 → 0.5
  EXPECT_EQ(NiceTicks(0, 90, 4), (std::vector<double>{0, 50}));                // 22.5 → 50
  EXPECT_EQ(NiceTicks(0, 90, 5), (std::vector<double>{0, 20, 40, 60, 80}));    // 18 → 20
  EXPECT_TRUE(NiceTicks(1, 1, 5).empty());
}

TEST(Chart, ContoursOfAParaboloidAreCircles) {
  Contour c;
  for (int i = 0; i <= 60; ++i) c.xs.push_back(-1.5 + 3.0 * i / 60), c.ys.push_back(-1.5 + 3.0 * i / 60);
  for (double y : c.ys) {
    for (double x : c.xs) c.values.push_back(x * x + y * y);
  }
  const auto segments = ContourSegments(c, 1.0);
  ASSERT_GT(segments.size(), 40u);
  double length = 0;
  for (const auto& [a, b] : segments) {
    EXPECT_NEAR(a.norm(), 1.0, 2e-3);  // linear interpolation across a 0.05 cell
    EXPECT_NEAR(b.norm(), 1.0, 2e-3);
    length += (b - a).norm();
  }
  EXPECT_NEAR(length, 2 * M_PI, 0.01);
  EXPECT_TRUE(ContourSegments(c, 10.0).empty());  // above the whole grid
}

// Wide y labels (4.0e+05) widen the left margin instead of reaching out of the chart's area, which
// is a region the renderer keeps and clips to (draw::Region); narrow ones keep the usual margin.
TEST(Chart, YLabelsStayInsideTheChartsArea) {
  text::GlyphAtlas atlas(text::AssetsDir());
  for (const double scale : {1.0, 4e5}) {
    Chart c;
    c.area = {10, 20, 240, 120};
    c.series.push_back({"d", draw::Hex(0xffffff), {{0, 0}, {1, 4.3 * scale}}});
    draw::DrawList list;
    Draw(c, atlas, list);
    ASSERT_EQ(list.regions.size(), 1u);
    EXPECT_EQ(list.regions[0].rect, c.area);
    int labels = 0;
    for (const draw::Item& item : list.items) {
      const auto* t = std::get_if<draw::Text>(&item.shape);
      if (t == nullptr || t->halign != draw::Align::kEnd) continue;  // the y labels
      const float width = atlas.Measure(t->font, static_cast<int>(std::lround(t->size_px)), t->utf8).width;
      EXPECT_GE(t->pos.x() - width, c.area.x) << t->utf8;
      ++labels;
    }
    EXPECT_GE(labels, 2);
    const float left = PlotArea(c, atlas).x - c.area.x;
    if (scale == 1.0) {
      EXPECT_FLOAT_EQ(left, 4.6f * c.font_px);
    } else {
      EXPECT_GT(left, 4.6f * c.font_px);
    }
  }
}

TEST(Chart, DrawPutsSeriesInsideThePlotArea) {
  text::GlyphAtlas atlas(text::AssetsDir());
  Chart c;
  c.area = {10, 20, 400, 200};
  c.title = "u1";
  c.x_label = "t [s]";
  c.x_min = 0;
  c.x_max = 10;
  c.series.push_back({"a", draw::Hex(0xffffff), {{0, 0}, {5, 1}, {std::nan(""), 2}, {10, 3}}});
  draw::DrawList list;
  Draw(c, atlas, list);
  const draw::Rect plot = PlotArea(c, atlas);
  int series_lines = 0;
  for (const draw::Item& item : list.items) {
    const auto* l = std::get_if<draw::Polyline>(&item.shape);
    if (l == nullptr || l->points.size() < 2 || l->width_px != 1.5f) continue;
    ++series_lines;
    for (const auto& p : l->points) {
      EXPECT_GE(p.x(), plot.x - 1e-3f);
      EXPECT_LE(p.x(), plot.x + plot.w + 1e-3f);
      EXPECT_GE(p.y(), plot.y - 1e-3f);
      EXPECT_LE(p.y(), plot.y + plot.h + 1e-3f);
    }
  }
  EXPECT_EQ(series_lines, 1);  // the NaN point broke the line; the lone last point draws nothing
}

}  // namespace
}  // namespace aeroform::chart
