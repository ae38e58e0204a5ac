#include "render/lqr/region_chart.h"

#include <cmath>

#include "render/chart/chart.h"
#include "render/dashboard/page.h"
#include "render/dashboard/theme.h"

namespace aeroform::dashboard {
namespace {

using theme::kText;
constexpr draw::Color kRegion = theme::kZone;
constexpr draw::Color kLimit = theme::kViolated;
constexpr draw::Color kDemanded = theme::kSat2;
constexpr draw::Color kRealised = theme::kSat1;

}  // namespace

draw::DrawList RegionChart(const RegionChartInput& in, int width_px, int height_px, text::GlyphAtlas& atlas) {
  draw::DrawList list = ChartPage(width_px, height_px, in.title);
  const float u = static_cast<float>(height_px) / 720.0f;

  chart::Chart c;
  c.area = {12 * u, 48 * u, static_cast<float>(width_px) - 24 * u, static_cast<float>(height_px) - 60 * u};
  c.title = "admissible lateral control |ũ⊥| against ũ1 (between the bounds)";
  c.x_label = "ũ1 = p(θ2) − p(θ1)";
  c.x_min = -1.08 * in.limit_u1;
  c.x_max = 1.08 * in.limit_u1;
  c.y_min = 0.0;
  c.y_max = 1.15 * in.limit_lateral;
  c.font_px = 13.0f * u;
  chart::Series hi{"upper bound", kRegion, {}, 2.5f * u}, lo{"lower bound (the gap)", kRegion.WithAlpha(0.8f), {}, 2.0f * u, 6 * u, 4 * u};
  for (size_t i = 0; i < in.region.u1.size(); ++i) {
    hi.points.emplace_back(in.region.u1[i], in.region.lateral_max[i]);
    lo.points.emplace_back(in.region.u1[i], in.region.lateral_min[i]);
  }
  chart::Series cylinder{"no-saturation cylinder", kLimit, {{-in.limit_u1, 0.0}, {-in.limit_u1, in.limit_lateral},
                                                           {in.limit_u1, in.limit_lateral}, {in.limit_u1, 0.0}},
                         1.5f * u, 5 * u, 4 * u};
  chart::Series demanded{"demanded", kDemanded, {}, 0.0f}, realised{"realised", kRealised, {}, 0.0f};
  for (const Eigen::Vector3d& d : in.demanded) {
    const Eigen::Vector2d at(std::clamp(d(0), c.x_min, c.x_max), std::min(std::hypot(d(1), d(2)), *c.y_max));
    c.markers.push_back({at, kDemanded.WithAlpha(0.55f), 2.0f * u});
  }
  for (const Eigen::Vector3d& r : in.realised) {
    if (!r.allFinite()) continue;
    c.markers.push_back({{r(0), std::hypot(r(1), r(2))}, kRealised.WithAlpha(0.7f), 1.6f * u});
  }
  // legend swatches for the marker sets: zero-width series carry only the label
  demanded.points = {{std::nan(""), 0.0}};
  realised.points = {{std::nan(""), 0.0}};
  c.series = {hi, lo, cylinder};
  if (!in.demanded.empty()) c.series.push_back(demanded);
  if (!in.realised.empty()) c.series.push_back(realised);
  chart::Draw(c, atlas, list);
  return list;
}

}  // namespace aeroform::dashboard
