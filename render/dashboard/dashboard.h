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

struct Projector;  // render/dashboard/painter.h

/// Builds frames. Feed every snapshot to Observe (in order, also those not drawn) so that trails
/// and the view extent are the same whichever frames are drawn.
class Dashboard {
 public:
  Dashboard(const ViewOptions& view, text::GlyphAtlas& atlas);

  /// Adds the snapshot to the history.
  void Observe(const Snapshot& snapshot);
  /// The frame of `snapshot` (observed already).
  draw::DrawList Compose(const Snapshot& snapshot);

  /// Pixels per metre of the formation view (after the snapshots observed so far).
  double FormationScale() const;

 private:
  // the scene name elided to the header's room, measured once per name
  const std::string& Title(const Snapshot& s, float u);
  void FormationView(const Snapshot& s, draw::DrawList& list);
  // a view's pixels of the trail, kept from frame to frame: the history only grows between its
  // thinnings (history_generation_), so while the view's projection stays the same only the
  // samples added are projected, and marked for the labels
  struct TrailView {
    draw::Vec2 origin_px{std::nanf(""), std::nanf("")};
    float px_per_m = std::nanf("");
    uint64_t generation = 0;
    std::vector<draw::Vec2> points_px;  // of history_[0, size)
    PathMarks marks;                    // of the trail's item
  };
  // the samples of the history up to the snapshot's time
  size_t TrailLength(const Snapshot& s) const;
  // view.points_px for the first n samples of the history under `to_px`
  const std::vector<draw::Vec2>& TrailPixels(TrailView& view, const Projector& to_px, size_t n) const;
  // the trajectories and plan markers, through a projector of relative positions to pixels; returns
  // the trail's item
  size_t DrawPaths(const Snapshot& s, draw::DrawList& list, const draw::Rect& clip, const Projector& to_px,
                   TrailView& trail);
  // a close-up of the zone in the corner of the formation view that hides least; returns its
  // trail's item
  size_t ZoneInset(const Snapshot& s, const draw::Rect& view, const Projector& formation_px, draw::DrawList& list);
  // what the formation view's labels name, in pixels
  struct Anchors {
    draw::Vec2 sat_px[2];
    float body_r_px, plate_half_px;
    std::optional<std::pair<draw::Vec2, const char*>> control;  // the arrow at satellite 2, its label
    std::vector<std::pair<draw::Vec2, const char*>> axes;       // the arrows at satellite 1, labels
    std::vector<std::pair<draw::Vec2, const char*>> markers;    // where, and the label
    float zone_radius_px;
    draw::Vec2 scale_label_px;
    std::string scale_label;
  };
  // the formation view's labels, placed over what list.items[first_item, end) drew
  void FormationLabels(const Snapshot& s, const Anchors& anchors, size_t first_item,
                       std::initializer_list<LabelPlacer::Kept> kept, draw::DrawList& list);
  // the key to the paths drawn, bottom right; returns the number of items it added
  size_t Legend(const Snapshot& s, const draw::Rect& view, draw::DrawList& list);
  void CloseUp(const Snapshot& s, draw::DrawList& list);
  void Numbers(const Snapshot& s, draw::DrawList& list);
  void Plots(const Snapshot& s, draw::DrawList& list);

  ViewOptions view_;
  Layout layout_;
  text::GlyphAtlas& atlas_;
  static constexpr size_t kMaxHistory = 8192;
  std::vector<Sample> history_;
  uint64_t history_generation_ = 0;  // how many times the history was thinned
  TrailView formation_trail_, inset_trail_;
  std::string title_source_, title_;  // the name last given, and its elided title
  std::map<std::string, size_t> label_spots_;  // each label's spot in the last frame (labels.h)
  // each plot slot's lines, walked on from the last frame's (chart::Draw): the plots' series grow
  // by a sample a frame, and walking every sample again was most of composing a long run's frame
  std::vector<std::vector<draw::GrowingSimplifier>> plot_lines_;
  // the formation view Observe laid out, for Compose of that snapshot (frame and time)
  std::vector<draw::Item> formation_items_;
  int64_t formation_frame_ = -1;
  double formation_t_s_ = 0.0;
  double extent_m_ = 1.0;  // largest |x| or |z| seen (trail, zone, reference), for the auto-fit
};

}  // namespace aeroform::dashboard
