#include "render/lqr/view.h"

#include <utility>

#include "engine/lqr/allocation.h"
#include "engine/lqr/feature.h"
#include "render/lqr/region_chart.h"

namespace aeroform::dashboard {
namespace {

constexpr int kChartWidthPx = 1280, kChartHeightPx = 720;

// admissible_region.csv, and its chart when the run renders (models.md §5.1)
RunExtras AdmissibleRegion(const Model& model, const RunRecordings& recorded) {
  const LqrReport* lqr = LqrOf(model);
  if (!lqr) return {};
  const Allocator allocator(model.surface);
  RegionChartInput region{model.name + ": admissible region of the control", TabulateRegion(allocator),
                          lqr->limit_u1, lqr->limit_lateral, recorded.demanded, recorded.realised};
  RunExtras extras;
  extras.files.emplace_back("admissible_region.csv", RegionCsv(region.region));
  extras.charts.push_back({"admissible_region.png", kChartWidthPx, kChartHeightPx,
                           [region = std::move(region)](text::GlyphAtlas& atlas) {
                             return RegionChart(region, kChartWidthPx, kChartHeightPx, atlas);
                           }});
  return extras;
}

}  // namespace

const FamilyView kLqrView{.family = "lqr", .run_extras = AdmissibleRegion};

}  // namespace aeroform::dashboard
