// admissible_region.png's draw list: the bounds are the data through one linear map (y up), the
// demanded controls are clamped into the plot, and non-finite realised ones are left out.
#include "render/lqr/region_chart.h"

#include <gtest/gtest.h>

#include <cmath>

#include "render/dashboard/theme.h"

namespace aeroform::dashboard {
namespace {

bool SameRgb(const draw::Color& a, const draw::Color& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

TEST(RegionChart, DrawsTheBoundsAndTheControlsWhereTheDataSays) {
  text::GlyphAtlas atlas(text::AssetsDir());
  RegionChartInput in;
  in.title = "test";
  for (int i = 0; i <= 40; ++i) {
    const double u1 = -1.0 + i / 20.0;
    in.region.u1.push_back(u1);
    in.region.lateral_max.push_back(0.5 * (1.0 - u1 * u1));
    in.region.lateral_min.push_back(0.1 * (1.0 - u1 * u1));
  }
  in.limit_u1 = 1.0;
  in.limit_lateral = 0.5;
  in.demanded = {{0.5, 0.3, 0.4}, {5.0, 0.0, 0.0}};  // the second far right of the plot
  in.realised = {{0.2, 0.0, 0.1}, {std::nan(""), 0.0, 0.0}};
  const draw::DrawList list = RegionChart(in, 960, 540, atlas);

  // the upper bound: the polyline of 41 points in the region's colour, at full alpha
  const draw::Polyline* upper = nullptr;
  std::vector<const draw::Disc*> demanded, realised;
  for (const draw::Item& item : list.items) {
    if (const auto* p = std::get_if<draw::Polyline>(&item.shape)) {
      if (p->points.size() == 41 && SameRgb(p->color, theme::kZone) && p->color.a == 1.0f && upper == nullptr) upper = p;
    }
    if (const auto* d = std::get_if<draw::Disc>(&item.shape)) {
      if (SameRgb(d->color, theme::kSat2)) demanded.push_back(d);
      if (SameRgb(d->color, theme::kSat1)) realised.push_back(d);
    }
  }
  ASSERT_NE(upper, nullptr);
  // pixels = offset + scale·data, the scale and offset from the first and last points
  const draw::Vec2 p0 = upper->points.front(), p1 = upper->points.back();
  const double sx = (p1.x() - p0.x()) / 2.0;
  EXPECT_GT(sx, 0.0);
  const draw::Vec2 top = upper->points[20];  // u1 = 0: the largest lateral control, 0.5
  const double sy = (p0.y() - top.y()) / 0.5;
  EXPECT_GT(sy, 0.0);  // larger values higher up
  for (size_t i = 0; i < upper->points.size(); ++i) {
    EXPECT_NEAR(upper->points[i].x(), p0.x() + sx * (in.region.u1[i] + 1.0), 1e-3) << i;
    EXPECT_NEAR(upper->points[i].y(), p0.y() - sy * in.region.lateral_max[i], 1e-3) << i;
  }
  // the x range is ±1.08 of the limit: the clamped demand sits at +1.08, the other at its |ũ⊥| = 0.5
  ASSERT_EQ(demanded.size(), 2u);
  EXPECT_NEAR(demanded[0]->center.x(), p0.x() + sx * 1.5, 1e-3);
  EXPECT_NEAR(demanded[0]->center.y(), p0.y() - sy * 0.5, 1e-3);
  EXPECT_NEAR(demanded[1]->center.x(), p0.x() + sx * (1.08 + 1.0), 1e-3);
  // one finite realised control
  ASSERT_EQ(realised.size(), 1u);
  EXPECT_NEAR(realised[0]->center.x(), p0.x() + sx * 1.2, 1e-3);
  EXPECT_NEAR(realised[0]->center.y(), p0.y() - sy * 0.1, 1e-3);
}

}  // namespace
}  // namespace aeroform::dashboard
