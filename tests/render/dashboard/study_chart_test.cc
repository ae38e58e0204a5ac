// chart.png of a sweep: markers where the table says, none for a missing value, the infeasible
// point's half-intervals shaded and both feasibility transitions marked at the midpoints.
#include "render/dashboard/study_chart.h"

#include <gtest/gtest.h>

#include <cmath>

#include "render/dashboard/theme.h"
#include "render/draw/overlap.h"

namespace aeroform::dashboard {
namespace {

bool SameRgb(const draw::Color& a, const draw::Color& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

StudyValue Number(double v) { return {StudyValue::Kind::kNumber, v, false, ""}; }
StudyValue Flag(bool f) { return {StudyValue::Kind::kBool, 0.0, f, ""}; }

TEST(StudyChart, ASweepDrawsItsPointsBandsAndTransitionsWhereTheTableSays) {
  text::GlyphAtlas atlas(text::AssetsDir());
  StudyTable t;
  t.name = "sweep";
  t.parameter = "time.lead_orbits";
  t.x = {1, 2, 3, 4, 5};
  t.points = {0, 1, 2, 3, 4};
  t.columns = {"d_m", "ok"};
  const double d[] = {10, 20, 15, std::nan(""), 30};
  const bool ok[] = {true, true, false, true, true};
  for (int j = 0; j < 5; ++j) t.rows.push_back({Number(d[j]), Flag(ok[j])});
  StudyChartOptions o;
  o.width_px = 960;
  o.height_px = 540;
  o.keys = {"d_m"};
  o.feasible = "ok";
  o.transition_label = "lead";
  const draw::DrawList list = StudyChart(t, o, atlas);

  std::vector<draw::Vec2> markers;
  std::vector<const draw::Triangles*> bands;
  std::vector<std::string> texts;
  for (const draw::Item& item : list.items) {
    if (const auto* disc = std::get_if<draw::Disc>(&item.shape); disc && SameRgb(disc->color, theme::kSat1)) {
      markers.push_back(disc->center);
    }
    if (const auto* tri = std::get_if<draw::Triangles>(&item.shape);
        tri && SameRgb(tri->color, theme::kViolated) && tri->color.a < 0.5f) {
      bands.push_back(tri);
    }
    if (const auto* text = std::get_if<draw::Text>(&item.shape)) texts.push_back(text->utf8);
  }
  // the four finite values, through one linear map with larger values higher up
  ASSERT_EQ(markers.size(), 4u);
  const double sx = (markers[1].x() - markers[0].x()) / 1.0, sy = (markers[0].y() - markers[1].y()) / 10.0;
  EXPECT_GT(sx, 0.0);
  EXPECT_GT(sy, 0.0);
  const double xs[] = {1, 2, 3, 5}, ys[] = {10, 20, 15, 30};
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(markers[k].x(), markers[0].x() + sx * (xs[k] - 1), 1e-3) << k;
    EXPECT_NEAR(markers[k].y(), markers[0].y() - sy * (ys[k] - 10), 1e-3) << k;
  }
  // the infeasible point at x = 3 owns [2.5, 3.5]
  ASSERT_EQ(bands.size(), 1u);
  float lo = 1e9f, hi = -1e9f;
  for (const draw::Vec2& p : bands[0]->corners) lo = std::min(lo, p.x()), hi = std::max(hi, p.x());
  EXPECT_NEAR(lo, markers[0].x() + sx * 1.5, 1e-3);
  EXPECT_NEAR(hi, markers[0].x() + sx * 2.5, 1e-3);
  auto has = [&](const std::string& s) { return std::find(texts.begin(), texts.end(), s) != texts.end(); };
  EXPECT_TRUE(has("lead ≈ 2.5"));
  EXPECT_TRUE(has("lead ≈ 3.5"));
  EXPECT_TRUE(has("shaded: ok = false"));
  EXPECT_TRUE(has("sweep: study of time.lead_orbits"));
}

TEST(StudyChart, PercentileLabelsOfATightDistributionDoNotCoverEachOther) {
  // most samples at one value and a few far out (a re-planned avoidance's closest distances):
  // p5 and p50 fall on one pixel and p95 a few pixels on, so their labels go up a row each
  text::GlyphAtlas atlas(text::AssetsDir());
  StudyTable t;
  t.name = "mc";
  t.columns = {"d_m"};
  for (int j = 0; j < 100; ++j) {
    t.points.push_back(static_cast<size_t>(j));
    t.rows.push_back({Number(j < 94 ? 10.737 + 1e-6 * j : 12.0 + 0.1 * j)});
  }
  StudyChartOptions o;
  o.width_px = 1280;
  o.height_px = 720;
  o.keys = {"d_m"};
  o.monte_carlo = true;
  const draw::DrawList list = StudyChart(t, o, atlas);
  std::vector<draw::Rect> boxes;
  for (const draw::Item& item : list.items) {
    const auto* text = std::get_if<draw::Text>(&item.shape);
    if (!text || text->utf8.rfind("p", 0) != 0 || text->utf8.find(' ') == std::string::npos) continue;
    const text::Metrics m = atlas.Measure(text->font, static_cast<int>(std::lround(text->size_px)), text->utf8);
    boxes.push_back(draw::TextBox(*text, m.width, m.ascent, m.descent));
  }
  ASSERT_EQ(boxes.size(), 3u);
  for (size_t a = 0; a < boxes.size(); ++a) {
    for (size_t b = a + 1; b < boxes.size(); ++b) {
      const draw::Rect &p = boxes[a], &q = boxes[b];
      const bool apart = p.x + p.w <= q.x || q.x + q.w <= p.x || p.y + p.h <= q.y || q.y + q.h <= p.y;
      EXPECT_TRUE(apart) << a << " and " << b << ": " << p.x << "," << p.y << " " << p.w << "x" << p.h << " / " << q.x << "," << q.y << " " << q.w << "x" << q.h;
    }
  }
}

}  // namespace
}  // namespace aeroform::dashboard
