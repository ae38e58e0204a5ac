// The chart module: ticks, the plot area, contour lines.
#include "render/chart/chart.h"

#include <gtest/gtest.h>

#include <cmath>

namespace aeroform::chart {
namespace {

bool Inside(const draw::Rect& r, const draw::Vec2& p) {
  constexpr float e = 1e-3f;
  return p.x() >= r.x - e && p.x() <= r.x + r.w + e && p.y() >= r.y - e && p.y() <= r.y + r.h + e;
}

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

TEST(Chart, ALineBeyondAChosenRangeIsCutAtTheEdgeAndMarkedWhereItLeft) {
  text::GlyphAtlas atlas(text::AssetsDir());
  Chart c;
  c.area = {10, 20, 400, 200};
  c.title = "clearance";
  c.x_min = 0;
  c.x_max = 6;
  c.y_min = 0.0;
  c.y_max = 10.0;
  const draw::Color white = draw::Hex(0xffffff);
  c.series.push_back({"a", white, {{0, 5}, {1, 15}, {2, 20}, {3, 5}, {4, -3}, {5, 5}, {6, 12}}});
  const std::vector<OffRange> off = OffRangeOf(c);
  ASSERT_EQ(off.size(), 3u);  // above at x = 2 (20), below at 4 (−3), above again at the end
  EXPECT_TRUE(off[0].above);
  EXPECT_EQ(off[0].extreme, Eigen::Vector2d(2, 20));
  EXPECT_FALSE(off[1].above);
  EXPECT_EQ(off[1].extreme, Eigen::Vector2d(4, -3));
  EXPECT_EQ(off[2].extreme, Eigen::Vector2d(6, 12));

  draw::DrawList list;
  Draw(c, atlas, list);
  const draw::Rect plot = PlotArea(c, atlas);
  const auto x_px = [&](double x) { return plot.x + static_cast<float>(x / 6.0) * plot.w; };
  std::vector<std::vector<draw::Vec2>> lines;
  std::vector<float> marks_x;
  std::vector<std::string> texts;
  for (const draw::Item& item : list.items) {
    if (const auto* l = std::get_if<draw::Polyline>(&item.shape); l && l->width_px == 1.5f && l->color == white) {
      lines.push_back(l->points);
    } else if (const auto* t = std::get_if<draw::Triangles>(&item.shape); t && t->color == white) {
      marks_x.push_back(t->corners[0].x());
      // the arrowhead's tip on the edge it left by, the rest inside
      EXPECT_TRUE(t->corners[0].y() == plot.y || t->corners[0].y() == plot.y + plot.h);
      for (const draw::Vec2& corner : t->corners) EXPECT_TRUE(Inside(plot, corner)) << corner.transpose();
    } else if (const auto* text = std::get_if<draw::Text>(&item.shape)) {
      texts.push_back(text->utf8);
    }
  }
  // every line's points inside the plot, the cuts on its edges where the data crosses them
  ASSERT_EQ(lines.size(), 3u);  // 0 → 0.5; 2.667 → 3.625 (the dip below cut out); 4.375 → 5.714
  for (const auto& line : lines) {
    for (const draw::Vec2& p : line) EXPECT_TRUE(Inside(plot, p)) << p.transpose();
  }
  EXPECT_NEAR(lines[0].back().x(), x_px(0.5), 1e-3);
  EXPECT_FLOAT_EQ(lines[0].back().y(), plot.y);
  EXPECT_NEAR(lines[1].front().x(), x_px(2 + 2.0 / 3.0), 1e-3);
  EXPECT_NEAR(lines[1].back().x(), x_px(3.625), 1e-3);
  EXPECT_NEAR(lines[2].back().x(), x_px(5 + 5.0 / 7.0), 1e-3);
  ASSERT_EQ(marks_x.size(), 3u);
  EXPECT_NEAR(marks_x[0], x_px(2), 1e-3);
  EXPECT_NEAR(marks_x[1], x_px(4), 1e-3);
  // the value furthest out beside the furthest stretch of each edge
  EXPECT_NE(std::find(texts.begin(), texts.end(), "↑ 20"), texts.end());
  EXPECT_NE(std::find(texts.begin(), texts.end(), "↓ -3"), texts.end());
  EXPECT_EQ(std::find(texts.begin(), texts.end(), "↑ 12"), texts.end());

  // the data's own range leaves nothing out
  c.y_min.reset();
  c.y_max.reset();
  EXPECT_TRUE(OffRangeOf(c).empty());
}

}  // namespace
}  // namespace aeroform::chart
