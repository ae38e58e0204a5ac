#pragma once
// Snapshots → a draw list: the frame a user sees. Draws from snapshots only, plus its own history.
#include <vector>

#include "engine/core/sim.h"
#include "render/draw/draw_list.h"
#include "render/text/text.h"

namespace aeroform::dashboard {

/// Frame size and look.
struct ViewOptions {
  int width_px = 1280;
  int height_px = 720;
};

/// Builds frames. Feed every snapshot to Observe (in order, also those not drawn) so that trails
/// and the view extent are the same whichever frames are drawn.
class Dashboard {
 public:
  Dashboard(const ViewOptions& view, text::GlyphAtlas& atlas);

  /// Adds the snapshot to the history.
  void Observe(const Snapshot& snapshot);
  /// The frame of `snapshot` (observed already).
  draw::DrawList Compose(const Snapshot& snapshot);

 private:
  struct Sample {
    double t_s;
    Eigen::Vector3d rel_O_m;
  };
  ViewOptions view_;
  text::GlyphAtlas& atlas_;
  std::vector<Sample> history_;
  double extent_m_ = 1.0;  // largest |x| or |z| seen, for the auto-fit
};

}  // namespace aeroform::dashboard
