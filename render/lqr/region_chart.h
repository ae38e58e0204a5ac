#pragma once
// admissible_region.png: the exact admissible region of the control ũ (models.md §5.1, thesis
// Fig. 11–13), the no-saturation cylinder, and a run's demanded and realised controls.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/lqr/allocation.h"
#include "render/draw/draw_list.h"
#include "render/text/text.h"

namespace aeroform::dashboard {

struct RegionChartInput {
  std::string title;
  RegionTable region;
  double limit_u1 = 0.0, limit_lateral = 0.0;
  std::vector<Eigen::Vector3d> demanded, realised;  // ũ samples of a run (may be empty)
};

draw::DrawList RegionChart(const RegionChartInput& input, int width_px, int height_px, text::GlyphAtlas& atlas);

}  // namespace aeroform::dashboard
