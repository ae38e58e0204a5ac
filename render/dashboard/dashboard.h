#pragma once
// Snapshots → a draw list: the frame a user sees. Draws from snapshots only, plus its own history.
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <map>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "engine/core/sim.h"
#include "engine/scene/spec.h"
#include "render/dashboard/labels.h"
#include "render/dashboard/plots.h"
#include "render/draw/draw_list.h"
#include "render/draw/simplify.h"
#include "render/text/text.h"

namespace aeroform::dashboard {

/// Frame size and look; the defaults are [view]'s (engine/scene/spec.h).
struct ViewOptions {
  int width_px = static_cast<int>(ViewSpec{}.width_px);
  int height_px = static_cast<int>(ViewSpec{}.height_px);
  bool camera_3d = ViewSpec{}.camera == "3d";  // false: the Oxz plane, x right and z up
  double camera_azimuth_deg = ViewSpec{}.camera_azimuth_deg;  // 3-D: turned about z from the +y side
  double camera_elevation_deg = ViewSpec{}.camera_elevation_deg;
  std::vector<std::string> plots = ViewSpec{}.plots;  // the strip, left to right
  // trails and solid series are drawn simplified to within this (render/draw/simplify.h); 0:
  // every sample, for comparing
  float simplify_px = draw::kSimplifyTolerancePx;
};

/// The frame options of a scene's [view].
ViewOptions ViewOptionsOf(const ViewSpec& view);

/// Where the parts of a frame go, in pixels (for tests and for the parts themselves).
struct Layout {
  draw::Rect header, formation, close_up, numbers, plots;
};
Layout LayoutOf(const ViewOptions& view);
/// The plot strip's slots, one a plot of view.plots, left to right.
std::vector<draw::Rect> PlotSlots(const Layout& layout, const ViewOptions& view);

struct Projector;  // render/dashboard/painter.h

/// What a frame is composed from besides its snapshot and view: the history of the snapshots
/// observed up to it.
struct FrameHistory {
  static constexpr size_t kMaxSamples = 8192;
  std::vector<Sample> samples;  // in time order; at kMaxSamples the older three quarters thinned
  uint64_t generation = 0;      // how many times the samples were thinned
  // the formation view's half size: the largest |x| or |z| seen (trail, zone, reference) in Oxz; in
  // 3-D the largest |r| of the last orbit's trail (and the zone, the reference), so that the view
  // follows the formation, with the whole path's largest |r| beside the scale bar
  double extent_m = 1.0;
  double whole_extent_m = 1.0;
  // 3-D: the box the view fits, in the screen's plane (camera right, up; m from satellite 1): the last
  // orbit's trail, with satellite 1 where the trail still fills half the view with it; and the x-y
  // range the grid covers
  Eigen::Vector2d fit_lo_m{-1.0, -1.0}, fit_hi_m{1.0, 1.0};
  Eigen::Vector2d grid_lo_m{-1.0, -1.0}, grid_hi_m{1.0, 1.0};
};

/// Where the formation view puts satellite 1 and at what scale: centred on it, holding the whole
/// trail, in Oxz; fitting the last orbit's trail in 3-D (FrameHistory's box).
struct FormationFit {
  double px_per_m;
  draw::Vec2 sat1_px;
};
FormationFit FitOf(const Layout& layout, const ViewOptions& view, const FrameHistory& history);

/// Each label's spot in the last frame laid out (render/dashboard/labels.h): what keeps a label
/// where it was while its spot stays free.
using LabelSpots = std::map<std::string, size_t>;

/// A view's pixels of the trail, kept from frame to frame: the history only grows between its
/// thinnings (FrameHistory::generation), so while the view's projection stays the same only the
/// samples added are projected, and marked for the labels.
struct TrailView {
  draw::Vec2 origin_px{std::nanf(""), std::nanf("")};
  float px_per_m = std::nanf("");
  uint64_t generation = 0;
  std::vector<draw::Vec2> points_px;  // of the history's first samples
  PathMarks marks;                    // of the trail's item
};

/// Everything composing keeps from one frame to the next so that the next costs less: each part
/// checks that what it kept still holds (the same projection, a line that begins with the points
/// walked) and starts afresh where not, so a frame composed with any cache, or none, is the same.
struct FrameCache {
  TrailView formation_trail, inset_trail;
  // each plot slot's lines, walked on from the last frame's (chart::Draw)
  std::vector<std::vector<draw::GrowingSimplifier>> plot_lines;
  std::string title_source, title;  // the scene name last given, and its elided title
  // the formation view laid out for the labels' spots (Dashboard::Observe), for composing that
  // snapshot (frame and time) without laying it out again
  std::vector<draw::Item> formation_items;
  int64_t formation_frame = -1;
  double formation_t_s = 0.0;
};

/// The frame of `snapshot`: a function of the view, the history up to it and the labels' spots
/// before it, which become the frame's. `cache` may be null: the frame is then composed from
/// scratch, and is the same.
draw::DrawList ComposeFrame(const ViewOptions& view, text::GlyphAtlas& atlas, const FrameHistory& history,
                            const Snapshot& snapshot, LabelSpots& labels, FrameCache* cache = nullptr);

/// Builds frames. Feed every snapshot to Observe (in order, also those not drawn) so that trails,
/// the view extent and the labels' spots are the same whichever frames are drawn.
class Dashboard {
 public:
  Dashboard(const ViewOptions& view, text::GlyphAtlas& atlas);

  /// Adds the snapshot to the history, and moves the labels' spots to its frame's.
  void Observe(const Snapshot& snapshot);
  /// The frame of `snapshot` (observed already): ComposeFrame with the history, the spots and the
  /// cache kept here.
  draw::DrawList Compose(const Snapshot& snapshot);
  /// Pixels per metre of the formation view (after the snapshots observed so far).
  double FormationScale() const;

  /// The history observed so far and the labels' spots of the last frame laid out: with them,
  /// ComposeFrame gives the frame Compose gives.
  const FrameHistory& history() const { return history_; }
  const LabelSpots& label_spots() const { return label_spots_; }

 private:
  // FrameHistory's 3-D box and extent for the snapshot just added
  void FitLastOrbit(const Snapshot& s, double reference_m);

  ViewOptions view_;
  Layout layout_;
  text::GlyphAtlas& atlas_;
  FrameHistory history_;
  LabelSpots label_spots_;
  FrameCache cache_;
};

}  // namespace aeroform::dashboard
