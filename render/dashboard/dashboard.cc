#include "render/dashboard/dashboard.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <tuple>

#include "engine/core/units.h"
#include "render/chart/chart.h"
#include "render/dashboard/family_view.h"
#include "render/dashboard/labels.h"
#include "render/dashboard/painter.h"
#include "render/dashboard/plots.h"
#include "render/dashboard/theme.h"

namespace aeroform::dashboard {
namespace {

using draw::Align;
using draw::Color;
using draw::Vec2;

using namespace theme;  // NOLINT: the palette

// One frame's composing: the view, the history up to the frame, the labels' spots and the cache,
// each named as the parts below read them. It lives for one call of ComposeFrame or Observe.
class Composer {
 public:
  Composer(const ViewOptions& view, const Layout& layout, text::GlyphAtlas& atlas, const FrameHistory& history,
           LabelSpots& labels, FrameCache& cache)
      : view_(view), layout_(layout), atlas_(atlas), frame_history_(history), history_(history.samples),
        history_generation_(history.generation), extent_m_(history.extent_m), label_spots_(labels),
        formation_trail_(cache.formation_trail), inset_trail_(cache.inset_trail), plot_lines_(cache.plot_lines),
        title_source_(cache.title_source), title_(cache.title), formation_items_(cache.formation_items),
        formation_frame_(cache.formation_frame), formation_t_s_(cache.formation_t_s) {}

  draw::DrawList Compose(const Snapshot& snapshot);
  void FormationView(const Snapshot& s, draw::DrawList& list);

 private:
  // the scene name elided to the header's room, measured once per name
  const std::string& Title(const Snapshot& s, float u);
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
    std::string whole_label;  // the whole path's reach, where the view shows less of it
    std::optional<std::pair<draw::Vec2, std::string>> sat1_away;  // satellite 1 out of the view: the edge's mark, its label
  };
  // the formation view's labels, placed over what list.items[first_item, end) drew
  void FormationLabels(const Snapshot& s, const Anchors& anchors, size_t first_item,
                       std::initializer_list<LabelPlacer::Kept> kept, draw::DrawList& list);
  // the key to the paths drawn, bottom right; returns the number of items it added
  size_t Legend(const Snapshot& s, const draw::Rect& view, draw::DrawList& list);
  void CloseUp(const Snapshot& s, draw::DrawList& list);
  void Numbers(const Snapshot& s, draw::DrawList& list);
  void Plots(const Snapshot& s, draw::DrawList& list);

  const ViewOptions& view_;
  const Layout& layout_;
  text::GlyphAtlas& atlas_;
  const FrameHistory& frame_history_;
  const std::vector<Sample>& history_;
  const uint64_t history_generation_;
  const double extent_m_;
  LabelSpots& label_spots_;
  TrailView& formation_trail_;
  TrailView& inset_trail_;
  std::vector<std::vector<draw::GrowingSimplifier>>& plot_lines_;
  std::string& title_source_;
  std::string& title_;
  std::vector<draw::Item>& formation_items_;
  int64_t& formation_frame_;
  double& formation_t_s_;
};

}  // namespace

ViewOptions ViewOptionsOf(const ViewSpec& view) {
  return {static_cast<int>(view.width_px), static_cast<int>(view.height_px), view.camera == "3d",
          view.camera_azimuth_deg, view.camera_elevation_deg, view.plots};
}

Layout LayoutOf(const ViewOptions& view) {
  const float w = static_cast<float>(view.width_px), h = static_cast<float>(view.height_px);
  const float u = h / 720.0f, m = 10 * u;
  Layout l;
  l.header = {0, 0, w, 40 * u};
  const float top = l.header.h + m, plots_h = 176 * u;
  const float right_w = std::min(440 * u, 0.36f * w);
  l.plots = {m, h - plots_h - m, w - 2 * m, plots_h};
  l.formation = {m, top, w - right_w - 3 * m, l.plots.y - top - m};
  l.close_up = {l.formation.x + l.formation.w + m, top, right_w, 0.56f * l.formation.h};
  l.numbers = {l.close_up.x, l.close_up.y + l.close_up.h + m, right_w, l.formation.h - l.close_up.h - m};
  return l;
}

Dashboard::Dashboard(const ViewOptions& view, text::GlyphAtlas& atlas)
    : view_(view), layout_(LayoutOf(view)), atlas_(atlas) {}

void Dashboard::Observe(const Snapshot& s) {
  Sample k;
  k.t_s = s.t_s;
  k.rel_O_m = s.rel_O.head<3>();
  k.u = s.u;
  k.u_cmd = s.u_cmd;
  k.u_dem = s.u_dem;
  k.theta1_deg = RadToDeg(s.sat[0].angles.theta_rad);
  k.theta2_deg = RadToDeg(s.sat[1].angles.theta_rad);
  k.theta1_cmd_deg = RadToDeg(s.sat[0].angles_cmd.theta_rad);
  k.theta2_cmd_deg = RadToDeg(s.sat[1].angles_cmd.theta_rad);
  k.phi1_deg = RadToDeg(s.sat[0].angles.phi_rad);
  k.phi2_deg = RadToDeg(s.sat[1].angles.phi_rad);
  k.rate1_deg_s = RadToDeg(s.sat[0].slew_rate_rad_s);
  k.rate2_deg_s = RadToDeg(s.sat[1].slew_rate_rad_s);
  k.distance_m = s.zone.distance_m;
  k.error_m = s.reference_now ? (s.rel_O.head<3>() - *s.reference_now).norm()
                              : kNaN;
  k.zone_radius_m = s.zone.radius_m;
  k.zone_radius_t_m = s.zone.radius_t_m;
  k.n1_O = s.sat[0].n_O;
  k.n2_O = s.sat[1].n_O;
  k.density1_kg_m3 = s.density_kg_m3[0];
  k.height1_m = s.height_m[0];
  k.linear_difference_m = s.linear_rel_O ? (s.rel_O - *s.linear_rel_O).head<3>().norm()
                                         : kNaN;
  if (const FamilyView* family = FamilyViewOf(s.family); family && family->sample) {
    k.family.assign(family->sampled.size(), kNaN);
    family->sample(s, k.family);
  }
  // bounded: at FrameHistory::kMaxSamples samples the older three quarters keep every other sample, so that the
  // memory and the cost of a frame stay flat over long runs while the recent quarter (over an orbit
  // of frames, for the trail and the hodograph) stays whole; it depends on the snapshots alone
  std::vector<Sample>& history = history_.samples;
  if (history.size() >= FrameHistory::kMaxSamples) {
    const size_t old = FrameHistory::kMaxSamples / 4 * 3;
    size_t w = 0;
    for (size_t i = 0; i < old; i += 2) history[w++] = history[i];
    for (size_t i = old; i < history.size(); ++i) history[w++] = history[i];
    history.resize(w);
    ++history_.generation;
  }
  history.push_back(k);
  // the view's half size must hold the trail, the zone and the reference orbit
  const auto reach = [&](const Eigen::Vector3d& r) {
    return view_.camera_3d ? r.norm() : std::max(std::abs(r.x()), std::abs(r.z()));
  };
  double& whole = history_.whole_extent_m;
  whole = std::max({whole, reach(s.rel_O.head<3>()), s.zone.radius_m});
  double reference = 0.0;
  for (const auto& q : s.reference_path) reference = std::max(reference, reach(q));
  whole = std::max(whole, reference);
  if (view_.camera_3d) {
    FitLastOrbit(s, reference);
  } else {
    history_.extent_m = whole;
  }
  // the labels' spots follow every snapshot, drawn or not, so that a frame is the same whichever
  // frames were drawn before it (--frames, --resume): the formation view is laid out and dropped
  // (kept for Compose of the same snapshot, which then need not lay it out again)
  draw::DrawList scratch;
  scratch.width_px = view_.width_px;
  scratch.height_px = view_.height_px;
  Composer(view_, layout_, atlas_, history_, label_spots_, cache_).FormationView(s, scratch);
  cache_.formation_items = std::move(scratch.items);
  cache_.formation_frame = s.frame;
  cache_.formation_t_s = s.t_s;
}

namespace {

// An axis-aligned box of 2-D points, empty until the first.
struct Box2 {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(kInf), hi = Eigen::Vector2d::Constant(-kInf);
  void Add(const Eigen::Vector2d& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); }
  Eigen::Vector2d Size() const { return hi - lo; }
};

// Pixels per metre at which `box` (screen-plane metres) fills the view, a 15 % margin around it
// and at least 1 m either side of its centre.
double FitScale(const draw::Rect& view, const Box2& box) {
  constexpr double kMinHalfM = 1.0;
  const Eigen::Vector2d size = box.Size().cwiseMax(2.0 * kMinHalfM);
  return std::min(view.w / (1.15 * size.x()), view.h / (1.15 * size.y()));
}

// Pixels per metre of the formation view that holds `extent_m` either side of satellite 1.
double ScaleOf(const Layout& layout, double extent_m) {
  const draw::Rect& v = layout.formation;
  return 0.5 * std::min(v.w, v.h) / (1.12 * extent_m);
}

// The part of the 3-D formation view a fitted box goes in: clear of its title row and of the scale
// bar and legend at its foot.
draw::Rect FitArea(const Layout& layout, const ViewOptions& view) {
  const float u = static_cast<float>(view.height_px) / 720.0f;
  const draw::Rect& v = layout.formation;
  return {v.x + 48 * u, v.y + 44 * u, v.w - 96 * u, v.h - 44 * u - 72 * u};
}

}  // namespace

FormationFit FitOf(const Layout& layout, const ViewOptions& view, const FrameHistory& history) {
  const draw::Rect& full = layout.formation;
  if (!view.camera_3d) return {ScaleOf(layout, history.extent_m), {full.x + 0.5f * full.w, full.y + 0.5f * full.h}};
  const draw::Rect v = FitArea(layout, view);
  const draw::Vec2 centre{v.x + 0.5f * v.w, v.y + 0.5f * v.h};
  Box2 box;
  box.Add(history.fit_lo_m);
  box.Add(history.fit_hi_m);
  const double px_per_m = FitScale(v, box);
  const Eigen::Vector2d mid = 0.5 * (box.lo + box.hi);
  // screen y runs down, the camera's up up
  return {px_per_m, centre + draw::Vec2(static_cast<float>(-mid.x() * px_per_m), static_cast<float>(mid.y() * px_per_m))};
}

void Dashboard::FitLastOrbit(const Snapshot& s, double reference_m) {
  // the last orbit's trail (the recent quarter of the history is whole), the reference orbit and
  // the zone, in the screen's plane and in the grid's x-y plane
  const Camera cam = Camera::Of(view_);
  const auto screen = [&](const Eigen::Vector3d& r) { return Eigen::Vector2d(r.dot(cam.right), r.dot(cam.up)); };
  Box2 path, grid;
  double reach = std::max({1.0, s.zone.radius_m, reference_m});
  const auto add = [&](const Eigen::Vector3d& r) {
    path.Add(screen(r));
    grid.Add(r.head<2>());
    reach = std::max(reach, r.norm());
  };
  const std::vector<Sample>& samples = history_.samples;
  for (auto it = samples.rbegin(); it != samples.rend() && it->t_s >= s.t_s - s.period_s; ++it) add(it->rel_O_m);
  for (const Eigen::Vector3d& q : s.reference_path) add(q);
  // before a whole orbit has passed, the orbit of free motion ahead stands for the rest of it
  if (s.t_s < s.period_s) {
    for (const Eigen::Vector3d& q : s.predicted_free_path) add(q);
  }
  const double zone = s.zone.radius_m;
  if (zone > 0.0) {
    for (const double sign : {-1.0, 1.0}) add({sign * zone, sign * zone, 0.0});
  }
  // satellite 1 in the view as well, where the trail still fills half of it so
  Box2 with_1 = path;
  with_1.Add(Eigen::Vector2d::Zero());
  const draw::Rect v = FitArea(layout_, view_);
  const double trail_px = path.Size().maxCoeff() * FitScale(v, with_1);
  const Box2& fitted = trail_px >= 0.5 * std::min(layout_.formation.w, layout_.formation.h) ? with_1 : path;
  if (&fitted == &with_1) grid.Add(Eigen::Vector2d::Zero());
  history_.fit_lo_m = fitted.lo;
  history_.fit_hi_m = fitted.hi;
  // the grid reaches past the fitted box by the view's own size, so that it fills the view
  const double margin_m = std::max(layout_.formation.w, layout_.formation.h) / FitScale(v, fitted);
  history_.grid_lo_m = grid.lo - Eigen::Vector2d::Constant(margin_m);
  history_.grid_hi_m = grid.hi + Eigen::Vector2d::Constant(margin_m);
  history_.extent_m = reach;
}

double Dashboard::FormationScale() const { return FitOf(layout_, view_, history_).px_per_m; }

draw::DrawList Dashboard::Compose(const Snapshot& s) {
  return Composer(view_, layout_, atlas_, history_, label_spots_, cache_).Compose(s);
}

draw::DrawList ComposeFrame(const ViewOptions& view, text::GlyphAtlas& atlas, const FrameHistory& history,
                            const Snapshot& snapshot, LabelSpots& labels, FrameCache* cache) {
  FrameCache none;
  const Layout layout = LayoutOf(view);
  return Composer(view, layout, atlas, history, labels, cache ? *cache : none).Compose(snapshot);
}

draw::DrawList Composer::Compose(const Snapshot& s) {
  draw::DrawList list;
  list.width_px = view_.width_px;
  list.height_px = view_.height_px;
  const float u = static_cast<float>(view_.height_px) / 720.0f;
  Painter p{list, list.Full(), u};

  // header: scene, time, controller
  const draw::Rect& h = layout_.header;
  p.Add(draw::Fill{h, kPanel});
  p.Label({16 * u, 0.5f * h.h}, Title(s, u), 18, kText, Align::kStart, Align::kCenter, draw::Font::kSansBold);
  p.Label({h.w - 16 * u, 0.5f * h.h},
          Format("t = %.0f s", s.t_s) + Format("  (%.3f orbits)", s.t_orbits) + "    controller: " +
              std::string(s.controller_name),
          15, kText, Align::kEnd, Align::kCenter);

  if (formation_frame_ == s.frame && formation_t_s_ == s.t_s && !formation_items_.empty()) {
    list.items.insert(list.items.end(), std::make_move_iterator(formation_items_.begin()),
                      std::make_move_iterator(formation_items_.end()));
    formation_items_.clear();
  } else {
    FormationView(s, list);
  }
  CloseUp(s, list);
  Numbers(s, list);
  Plots(s, list);
  return list;
}

const std::string& Composer::Title(const Snapshot& s, float u) {
  // (an empty name's title is the empty title_ it starts with)
  if (title_source_ == s.scene_name) return title_;
  // the name, elided to what the header leaves beside the widest time and controller line
  const draw::Rect& h = layout_.header;
  const float right = atlas_.Measure(draw::Font::kSans, static_cast<int>(std::lround(15 * u)),
                                     "t = 8888888 s  (8888.888 orbits)    controller: " + std::string(s.controller_name))
                          .width;
  const float room = h.w - 16 * u - 16 * u - 24 * u - right;
  title_source_ = std::string(s.scene_name);
  title_ = text::Elide(atlas_, draw::Font::kSansBold, static_cast<int>(std::lround(18 * u)), s.scene_name,
                       std::max(0.0f, room));
  return title_;
}

namespace {

using RelPx = std::function<Vec2(const Eigen::Vector3d&)>;

// The metric grid through satellite 1 (the Oxz plane; in 3-D the x-y plane over the history's grid
// range) and the scale bar.
void MetricGrid(Painter& p, const draw::Rect& view, Vec2 sat1_px, const FrameHistory* grid_3d, double step_m,
                float step_px, Vec2 bar0, const RelPx& rel_px) {
  if (!grid_3d) {
    for (float x = sat1_px.x() - std::floor((sat1_px.x() - view.x) / step_px) * step_px; x <= view.x + view.w;
         x += step_px) {
      p.Grid({{x, view.y}, {x, view.y + view.h}});
    }
    for (float y = sat1_px.y() - std::floor((sat1_px.y() - view.y) / step_px) * step_px; y <= view.y + view.h;
         y += step_px) {
      p.Grid({{view.x, y}, {view.x + view.w, y}});
    }
  } else {
    const Eigen::Vector2d& lo = grid_3d->grid_lo_m;
    const Eigen::Vector2d& hi = grid_3d->grid_hi_m;
    const double x0 = std::floor(lo.x() / step_m) * step_m, x1 = std::ceil(hi.x() / step_m) * step_m;
    const double y0 = std::floor(lo.y() / step_m) * step_m, y1 = std::ceil(hi.y() / step_m) * step_m;
    constexpr int kMaxLines = 400;  // a grid range of many steps (never at a fitted scale)
    for (int k = 0; k <= kMaxLines && x0 + k * step_m <= x1; ++k) p.Grid({rel_px({x0 + k * step_m, y0, 0}), rel_px({x0 + k * step_m, y1, 0})});
    for (int k = 0; k <= kMaxLines && y0 + k * step_m <= y1; ++k) p.Grid({rel_px({x0, y0 + k * step_m, 0}), rel_px({x1, y0 + k * step_m, 0})});
  }
  p.Line({bar0, bar0 + Vec2(step_px, 0)}, 3.0f, kText);
}

// The oncoming air: streaks moving in −x (none where the air is switched off).
void FlowStreaks(Painter& p, const draw::Rect& view, const Snapshot& s) {
  const float u = p.u;
  const float spacing = 96 * u, phase = std::fmod(static_cast<float>(s.t_s) * 8.0f * u, spacing);
  int row = 0;
  for (float y = view.y + 40 * u; s.air && y < view.y + view.h - 36 * u; y += 64 * u, ++row) {
    for (float x = view.x + view.w + static_cast<float>(row % 2) * 0.5f * spacing - phase; x > view.x; x -= spacing) {
      p.Line({{std::max(view.x, x - 24 * u), y}, {x, y}}, 1.5f, kFlow.WithAlpha(0.5f), 0, 0, draw::Layer::kBackdrop);
    }
  }
}

// The forbidden zone around satellite 1, red when violated: a circle in Oxz, a sphere in 3-D.
void ZoneShape(Painter& p, const draw::Rect& view, Vec2 sat1_px, const Snapshot& s, const Camera& cam, bool camera_3d,
               double px_per_m, double extent_m) {
  if (s.zone.radius_m <= 0.0) return;
  const float u = p.u;
  const float r = static_cast<float>(s.zone.radius_m * px_per_m);
  const Color c = s.zone.violated ? kViolated : kZone;
  if (camera_3d) {
    // the same orthographic camera as a matrix: metres → clip coordinates of the view
    Eigen::Matrix4f vp = Eigen::Matrix4f::Zero();
    const float sx = static_cast<float>(px_per_m) / (0.5f * view.w);
    const float sy = static_cast<float>(px_per_m) / (0.5f * view.h);
    const float sz = static_cast<float>(1.0 / (4.0 * std::max(extent_m, s.zone.radius_m)));
    vp.row(0).head<3>() = sx * cam.right.cast<float>().transpose();
    vp.row(1).head<3>() = sy * cam.up.cast<float>().transpose();
    vp.row(2).head<3>() = -sz * cam.toward.cast<float>().transpose();
    // satellite 1 where the view puts it (clip y up)
    vp(0, 3) = (sat1_px.x() - (view.x + 0.5f * view.w)) / (0.5f * view.w);
    vp(1, 3) = -(sat1_px.y() - (view.y + 0.5f * view.h)) / (0.5f * view.h);
    vp(3, 3) = 1.0f;
    p.Add(draw::SphereMesh(Eigen::Vector3f::Zero(), static_cast<float>(s.zone.radius_m), c.WithAlpha(0.3f), vp),
          draw::Layer::kBackdrop);
  } else {
    p.Add(draw::Disc{sat1_px, r, 0.0f, c.WithAlpha(0.14f)}, draw::Layer::kBackdrop);
  }
  p.Add(draw::Disc{sat1_px, r, r - 2.0f * u, c.WithAlpha(0.85f)}, draw::Layer::kPath);
}

// The axes through satellite 1, in the frame's orientation.
struct AxisArrow {
  Eigen::Vector3d e;
  const char* label;
};
constexpr int kAxisCount = 3;
const AxisArrow kAxes[kAxisCount] = {{Eigen::Vector3d::UnitX(), "x along-track"},
                                     {Eigen::Vector3d::UnitY(), "y normal"},
                                     {Eigen::Vector3d::UnitZ(), "z radial"}};

void AxisArrows(Painter& p, Vec2 sat1_px, const Camera& cam) {
  const float u = p.u;
  for (const auto& a : kAxes) {
    const Vec2 d = cam.Dir(a.e) * 64.0f * u;
    if (d.norm() < 8.0f * u) {
      p.Add(draw::Disc{sat1_px, 4 * u, 2 * u, kAxis});  // pointing at the viewer
      continue;
    }
    p.Arrow(sat1_px, d, 2.0f, kAxis);
  }
}

// Both satellites (octagonal body, plate glyph at the actual attitude) and the control at
// satellite 2: the family's arrow (family_view.h), or f2 − f1 (60 px for k); returns the control's
// arrow and label.
std::optional<std::pair<Vec2, const char*>> Satellites(Painter& p, const Snapshot& s, const Vec2 (&at)[2],
                                                       float body_r, float plate_half, const Camera& cam) {
  const float u = p.u;
  const Color colors[2] = {kSat1, kSat2};
  for (size_t i = 0; i < 2; ++i) {
    const std::vector<Vec2> plate = p.Plate(at[i], s.sat[i].n_O, plate_half, cam);
    p.Add(draw::FanOf(plate, kPlate.WithAlpha(0.3f)));
    draw::Polyline outline{plate, 2.0f * u, kPlate};
    outline.closed = true;
    p.Add(std::move(outline));
    p.Body(at[i], body_r, colors[i]);
  }
  std::optional<std::pair<Vec2, const char*>> control;
  const FamilyView* family = FamilyViewOf(s.family);
  if (const auto arrow = family && family->control_arrow ? family->control_arrow(s) : std::nullopt) {
    control = {cam.Dir(arrow->dir_O) * arrow->length_px * u, arrow->label};
    p.Arrow(at[1], control->first, arrow->width_px, arrow->color);
  } else if (s.k_mps2 > 0.0) {
    // drawn and named only where it reaches out of the body: a label beside an arrow hidden under
    // it names nothing (the Numbers panel gives |f2 − f1| still)
    const Vec2 d = cam.Dir(s.du_mps2 / s.k_mps2) * 60.0f * u;
    if (d.norm() >= body_r + 4.0f * u) {
      control = {d, "f₂ − f₁"};
      p.Arrow(at[1], d, 2.5f, kText);
    }
  }
  return control;
}

// Satellite 1 outside the view (a 3-D view following the last orbit far from it): an arrowhead on
// the view's edge toward it, and where its label goes; nothing while it is in the view.
std::optional<std::pair<Vec2, std::string>> MarkOutOfView(Painter& p, const draw::Rect& view, Vec2 sat1_px,
                                                           double distance_m) {
  const float u = p.u, inset = 16 * u;
  const Vec2 centre{view.x + 0.5f * view.w, view.y + 0.5f * view.h};
  const Vec2 d = sat1_px - centre;
  const float half_w = 0.5f * view.w - inset, half_h = 0.5f * view.h - inset;
  if (std::abs(d.x()) <= half_w && std::abs(d.y()) <= half_h) return std::nullopt;
  constexpr float kFar = std::numeric_limits<float>::infinity();
  const float t = std::min(std::abs(d.x()) > 0 ? half_w / std::abs(d.x()) : kFar,
                           std::abs(d.y()) > 0 ? half_h / std::abs(d.y()) : kFar);
  const Vec2 e = centre + t * d, dir = d.normalized(), side(-dir.y(), dir.x());
  p.Add(draw::Triangles{{e + 7 * u * dir, e - 5 * u * dir + 6 * u * side, e - 5 * u * dir - 6 * u * side}, kSat1});
  const std::string label = distance_m >= 1e3 ? Format("1 at %.1f km", distance_m / 1e3) : Format("1 at %.0f m", distance_m);
  return std::pair{e - 12 * u * dir, label};
}

// "whole path: to 342 km" where the view, following the last orbit, shows much less (`shown_m` from
// its middle) than the whole path's reach; empty otherwise.
std::string WholePathLabel(double shown_m, double whole_extent_m) {
  if (whole_extent_m < 1.5 * shown_m) return "";
  const char* fmt = whole_extent_m >= 1e4 ? "whole path: to %.0f km" : whole_extent_m >= 1e3 ? "whole path: to %.1f km"
                                                                                            : "whole path: to %.0f m";
  return Format(fmt, whole_extent_m >= 1e3 ? whole_extent_m / 1e3 : whole_extent_m);
}

}  // namespace

void Composer::FormationView(const Snapshot& s, draw::DrawList& list) {
  const float u = static_cast<float>(view_.height_px) / 720.0f;
  const draw::Rect& view = layout_.formation;
  Painter full{list, list.Full(), u};
  Painter p{list, view, u};
  full.Add(draw::Fill{view, kPanel});
  const size_t first_item = list.items.size();
  const FormationFit fit = FitOf(layout_, view_, frame_history_);
  const double px_per_m = fit.px_per_m;
  const Camera cam = Camera::Of(view_);
  const Vec2 sat1_px = fit.sat1_px;
  const Projector rel_px{sat1_px, static_cast<float>(px_per_m), cam};
  const double step_m = chart::NiceStep(55.0 * u / px_per_m);
  const float step_px = static_cast<float>(step_m * px_per_m);
  const Vec2 bar0{view.x + 18 * u, view.y + view.h - 18 * u};
  MetricGrid(p, view, sat1_px, view_.camera_3d ? &frame_history_ : nullptr, step_m, step_px, bar0, rel_px);
  FlowStreaks(p, view, s);
  ZoneShape(p, view, sat1_px, s, cam, view_.camera_3d, px_per_m, extent_m_);
  const size_t trail = DrawPaths(s, list, view, rel_px, formation_trail_);
  AxisArrows(p, sat1_px, cam);
  const float body_r = 8 * u, plate_half = 24 * u;
  const Vec2 at[2] = {sat1_px, rel_px(s.rel_O.head<3>())};
  const auto control = Satellites(p, s, at, body_r, plate_half, cam);
  const auto sat1_away = MarkOutOfView(p, view, sat1_px, s.rel_O.head<3>().norm());
  const size_t inset_trail =
      s.zone.radius_m > 0.0 && s.zone.radius_m * px_per_m < 0.08 * std::min(view.w, view.h)
          ? ZoneInset(s, view, rel_px, list)
          : SIZE_MAX;

  // the labels, last: placed where they hide the least of what is drawn
  // what the view shows from its middle: the fitted box's half (3-D), the extent (Oxz: the whole path)
  const double shown_m =
      view_.camera_3d ? 0.5 * (frame_history_.fit_hi_m - frame_history_.fit_lo_m).maxCoeff() : extent_m_;
  Anchors anchors{{at[0], at[1]}, body_r, plate_half, control, {}, {}, 0.0f,
                  bar0 + Vec2(0.5f * step_px, -7 * u), Format("%g m", step_m),
                  WholePathLabel(shown_m, frame_history_.whole_extent_m), sat1_away};
  for (const auto& a : kAxes) {
    const Vec2 d = cam.Dir(a.e) * 64.0f * u;
    if (d.norm() >= 8.0f * u) anchors.axes.emplace_back(d, a.label);
  }
  for (const Snapshot::Marker& m : s.markers) anchors.markers.emplace_back(rel_px(m.r_O_m), m.label);
  anchors.zone_radius_px = static_cast<float>(s.zone.radius_m * px_per_m);
  FormationLabels(s, anchors, first_item, {{trail, &formation_trail_.marks}, {inset_trail, &inset_trail_.marks}},
                  list);
  // the paths, up to FrameHistory::kMaxSamples points and often many to a pixel, reduced to what the pixels
  // show; after the labels, which then sit where every point would have put them
  for (size_t i = first_item; i < list.items.size(); ++i) {
    if (auto* line = std::get_if<draw::Polyline>(&list.items[i].shape); line && line->once) {
      *line = draw::Simplified(std::move(*line), view_.simplify_px);
    }
  }
}

void Composer::FormationLabels(const Snapshot& s, const Anchors& a, size_t first_item,
                                std::initializer_list<LabelPlacer::Kept> kept, draw::DrawList& list) {
  // render/dashboard/labels.h: each label among candidate spots around what it names
  const float u = static_cast<float>(view_.height_px) / 720.0f;
  const draw::Rect& view = layout_.formation;
  LabelPlacer labels(list, view, 3.0f * u, atlas_, label_spots_);
  labels.MarkFrom(first_item, kept);
  // opaque: a path seen faintly through a halo would be edges of too little contrast for the
  // snapshot comparison to tell from noise (docs/snapshots.md)
  const Color halo = kPanel;
  auto fixed = [&](const std::string& key, draw::Text t) {
    labels.Place(key, t, {{t.pos, t.halign, t.valign}}, halo);
  };
  fixed("title", {{view.x + 12 * u, view.y + 10 * u},
                  view_.camera_3d ? "formation, 3-D view (grid in the x-y plane)"
                                  : "formation, Oxz plane (y normal, out of the page)",
                  13 * u, kMuted});
  fixed("air", {{view.x + view.w - 12 * u, view.y + 10 * u}, s.air ? "← oncoming air" : "air off (gravity alone)",
                13 * u, s.air ? kFlow.WithAlpha(1.0f) : kMuted, draw::Font::kSans, Align::kEnd});
  fixed("scale", {a.scale_label_px, a.scale_label, 13 * u, kText, draw::Font::kSans, Align::kCenter, Align::kEnd});
  if (a.sat1_away) {
    // inside the view, beside the arrowhead, on the side away from the edge
    const Vec2 at = a.sat1_away->first;
    const Vec2 in = Vec2(view.x + 0.5f * view.w, view.y + 0.5f * view.h) - at;
    labels.Place("sat1_away", {{}, a.sat1_away->second, 12 * u, kSat1}, SpotsAround(at, {4 * u, 16 * u, 32 * u}, in), halo);
  }
  if (!a.whole_label.empty()) {
    fixed("whole", {{view.x + 18 * u, view.y + view.h - 42 * u}, a.whole_label, 12 * u, kMuted, draw::Font::kSans,
                    Align::kStart, Align::kEnd});
  }
  labels.MarkFrom(list.items.size() - Legend(s, view, list));
  const Color colors[2] = {kSat1, kSat2};
  for (size_t i = 0; i < 2; ++i) {
    // below left first; then around the body, then around the plate
    const float b = a.body_r_px, h = a.plate_half_px;
    labels.Place(i == 0 ? "sat1" : "sat2", {{}, i == 0 ? "1" : "2", 14 * u, colors[i], draw::Font::kSansBold},
                 SpotsAround(a.sat_px[i], {b + 3 * u, h + 4 * u, h + 20 * u, h + 48 * u}, {-1, 1}), halo);
  }
  if (a.control) {
    const auto& [d, label] = *a.control;
    labels.Place("control", {{}, label, 12 * u, label[0] == 't' ? kDrag : kText},
                 SpotsAround(a.sat_px[1] + d, {4 * u, 20 * u, 44 * u, 70 * u}, d), halo);
  }
  for (const auto& [d, label] : a.axes) {
    // past the arrow's tip first, then beside it, then further out
    const Vec2 tip = a.sat_px[0] + d, side(-d.y() / d.norm(), d.x() / d.norm());
    std::vector<LabelSpot> spots = SpotsAround(tip, 5 * u, d);
    spots.push_back(SpotToward(a.sat_px[0] + 0.6f * d, side, 6 * u));
    spots.push_back(SpotToward(a.sat_px[0] + 0.6f * d, -side, 6 * u));
    for (const LabelSpot& k : SpotsAround(tip, {24 * u, 48 * u, 80 * u}, d)) spots.push_back(k);
    labels.Place(label, {{}, label, 13 * u, kMuted}, spots, halo);
  }
  for (const auto& [at, label] : a.markers) {
    // away from satellite 1 first, clear of the zone
    const Vec2 out = (at - a.sat_px[0]).norm() > 1.0f ? Vec2((at - a.sat_px[0]).normalized()) : Vec2(1.0f, 0.0f);
    labels.Place(label, {{}, label, 12 * u, kPlanned}, SpotsAround(at, {8 * u, 24 * u, 48 * u}, out), halo);
  }
  if (s.zone.radius_m > 0.0) {
    // outside the circle, below right first: the plan's markers sit on its upper side in the thesis' case
    std::vector<LabelSpot> spots;
    for (const float gap : {4 * u, 20 * u}) {
      for (const double deg : {45.0, 135.0, -45.0, -135.0, 90.0, -90.0, 0.0, 180.0}) {
        const Vec2 e(static_cast<float>(std::cos(DegToRad(deg))), static_cast<float>(std::sin(DegToRad(deg))));
        spots.push_back(SpotToward(a.sat_px[0], e, a.zone_radius_px + gap));
      }
    }
    labels.Place("zone", {{}, Format("zone R = %.1f m", s.zone.radius_m) + (s.zone.violated ? "  VIOLATED" : ""),
                          13 * u, s.zone.violated ? kViolated : kZone},
                 spots, halo);
  }
}

size_t Composer::Legend(const Snapshot& s, const draw::Rect& view, draw::DrawList& list) {
  // the paths drawn, bottom right on a backing of their own: right-aligned by the widest label
  const float u = static_cast<float>(view_.height_px) / 720.0f;
  Painter p{list, view, u};
  const size_t before = list.items.size();
  struct Row {
    const char* label;
    Color color;
    float on, off;
  };
  std::vector<Row> rows = {{"travelled", kSat2, 0, 0}};
  if (!s.predicted_free_path.empty()) rows.push_back({"free motion, 1 orbit", kPredicted, 3, 4});
  if (!s.reference_path.empty()) rows.push_back({"reference orbit", kReference, 8, 5});
  if (!s.planned_path.empty()) rows.push_back({"planned", kPlanned, 10, 4});
  if (!s.earlier_plans.empty()) rows.push_back({"earlier plans", kPlanned.WithAlpha(0.35f), 10, 4});
  const int legend_px = std::max(1, static_cast<int>(std::lround(12 * u)));
  float widest = 0;
  for (const Row& r : rows) widest = std::max(widest, atlas_.Measure(draw::Font::kSans, legend_px, r.label).width);
  const float lx = view.x + view.w - widest - 44 * u;
  const float bottom = view.y + view.h - 16 * u;
  const float top = bottom - 18 * u * static_cast<float>(rows.size() - 1);
  p.Add(draw::RectOf({lx - 6 * u, top - 10 * u, widest + 44 * u, bottom - top + 20 * u}, kPanel),
        draw::Layer::kHalo);
  float ly = bottom;
  for (const Row& r : rows) {
    p.Line({{lx, ly}, {lx + 26 * u, ly}}, 2.0f, r.color, r.on, r.off);
    p.Label({lx + 32 * u, ly}, r.label, 12, kMuted, Align::kStart, Align::kCenter);
    ly -= 18 * u;
  }
  return list.items.size() - before;
}

size_t Composer::TrailLength(const Snapshot& s) const {
  // the history is in time order (Observe): a frame drawn again after later ones were observed
  // has the shorter trail of its own time
  size_t n = history_.size();
  while (n > 0 && history_[n - 1].t_s > s.t_s) --n;
  return n;
}

const std::vector<Vec2>& Composer::TrailPixels(TrailView& view, const Projector& to_px, size_t n) const {
  if (!(view.origin_px == to_px.origin_px) || !(view.px_per_m == to_px.px_per_m) ||
      view.generation != history_generation_) {
    view.points_px.clear();
    view.origin_px = to_px.origin_px, view.px_per_m = to_px.px_per_m, view.generation = history_generation_;
  }
  for (size_t i = view.points_px.size(); i < n; ++i) view.points_px.push_back(to_px(history_[i].rel_O_m));
  return view.points_px;
}

size_t Composer::DrawPaths(const Snapshot& s, draw::DrawList& list, const draw::Rect& clip, const Projector& to_px,
                            TrailView& trail_view) {
  const float u = static_cast<float>(view_.height_px) / 720.0f;
  Painter p{list, clip, u};
  // paths: reference orbit, predicted free motion, plan, the travelled trail (fading)
  auto path = [&](const std::vector<Eigen::Vector3d>& pts, Color c, float w, float on, float off) {
    draw::Polyline line{{}, w * u, c, {}, on * u, off * u};
    for (const auto& q : pts) line.points.push_back(to_px(q));
    // every point, drawn once a pixel: simplified after the labels are placed (FormationView)
    if (line.points.size() >= 2) p.Add(draw::Simplified(std::move(line), 0.0f), draw::Layer::kPath);
  };
  path(s.reference_path, kReference.WithAlpha(0.8f), 1.5f, 8, 5);
  path(s.predicted_free_path, kPredicted.WithAlpha(0.7f), 1.5f, 3, 4);
  // plans a re-planning controller replaced: thinner, fading with the time since (a few minutes)
  for (const Snapshot::EarlierPlan& e : s.earlier_plans) {
    const double fade = std::exp(-e.age_s / (0.05 * s.period_s));
    path(e.path, kPlanned.WithAlpha(static_cast<float>(0.08 + 0.4 * fade)), 1.25f, 10, 4);
  }
  path(s.planned_path, kPlanned, 2.0f, 10, 4);
  draw::Polyline trail;
  trail.width_px = 2.5f * u;
  const size_t n = history_.size(), drawn = TrailLength(s);
  const std::vector<Vec2>& points_px = TrailPixels(trail_view, to_px, drawn);
  trail.points.assign(points_px.begin(), points_px.begin() + static_cast<std::ptrdiff_t>(drawn));
  trail.point_colors.resize(drawn);
  for (size_t i = 0; i < drawn; ++i) {
    const float age = static_cast<float>(i + 1) / static_cast<float>(n);
    trail.point_colors[i] = kSat2.WithAlpha(0.12f + 0.8f * age);
  }
  const size_t trail_item = list.items.size();
  p.Add(draw::Simplified(std::move(trail), 0.0f), draw::Layer::kPath);
  if (s.reference_now) {
    p.Add(draw::Disc{to_px(*s.reference_now), 4.5f * u, 2.5f * u, kReference});
  }
  for (const Snapshot::Marker& m : s.markers) p.Add(draw::Disc{to_px(m.r_O_m), 5 * u, 0, kPlanned});
  return trail_item;
}

size_t Composer::ZoneInset(const Snapshot& s, const draw::Rect& view, const Projector& formation_px,
                            draw::DrawList& list) {
  // a close-up of the zone when the formation view draws it small: the skim is centimetres
  const float u = static_cast<float>(view_.height_px) / 720.0f;
  // in the corner of the view that hides the fewest of the trajectories' points (top right on a tie)
  const float bw = 250 * u, bh = 196 * u;
  const draw::Rect corners[4] = {{view.x + view.w - bw - 12 * u, view.y + 32 * u, bw, bh},
                                 {view.x + 12 * u, view.y + 32 * u, bw, bh},
                                 {view.x + view.w - bw - 12 * u, view.y + view.h - bh - 72 * u, bw, bh},
                                 {view.x + 12 * u, view.y + view.h - bh - 40 * u, bw, bh}};
  int hidden[4] = {0, 0, 0, 0};
  auto count_px = [&](const Vec2& at) {
    for (int i = 0; i < 4; ++i) {
      const draw::Rect& r = corners[i];
      hidden[i] += at.x() >= r.x && at.x() <= r.x + r.w && at.y() >= r.y && at.y() <= r.y + r.h;
    }
  };
  auto count = [&](const Eigen::Vector3d& q) { count_px(formation_px(q)); };
  for (const auto& q : s.planned_path) count(q);
  for (const auto& q : s.predicted_free_path) count(q);
  for (const auto& q : s.reference_path) count(q);
  // the trail's points as the formation view drew them (DrawPaths, before this)
  const size_t drawn = TrailLength(s);
  const std::vector<Vec2>& trail_px = TrailPixels(formation_trail_, formation_px, drawn);
  for (size_t i = 0; i < drawn; ++i) count_px(trail_px[i]);
  for (int i = 0; i < 20; ++i) count(s.rel_O.head<3>());  // satellite 2 and its labels weigh most
  draw::Rect box = corners[0];
  for (int i = 1, fewest = hidden[0]; i < 4; ++i) {
    if (hidden[i] < fewest) fewest = hidden[i], box = corners[i];
  }
  Painter frame{list, view, u};
  frame.Add(draw::Fill{box, kPanel});
  Painter p{list, box, u};
  const Color c = s.zone.violated ? kViolated : kZone;
  const Vec2 centre{box.x + 0.5f * box.w, box.y + 0.55f * box.h};
  const double px_per_m = 0.36 * std::min(box.w, box.h) / s.zone.radius_m;
  const Projector rel_px{centre, static_cast<float>(px_per_m), formation_px.cam};
  const float r = static_cast<float>(s.zone.radius_m * px_per_m);
  p.Add(draw::Disc{centre, r, 0.0f, c.WithAlpha(0.14f)}, draw::Layer::kBackdrop);
  p.Add(draw::Disc{centre, r, r - 2.0f * u, c.WithAlpha(0.85f)}, draw::Layer::kPath);
  const size_t trail = DrawPaths(s, list, box, rel_px, inset_trail_);
  p.Body(centre, 5 * u, kSat1);
  p.Body(rel_px(s.rel_O.head<3>()), 5 * u, kSat2);
  p.Add(draw::Fill{{box.x, box.y, box.w, 22 * u}, kPanel});  // a header strip under the labels
  draw::Polyline border{{{box.x, box.y}, {box.x + box.w, box.y}, {box.x + box.w, box.y + box.h}, {box.x, box.y + box.h}},
                        1.5f * u, kAxis};
  border.closed = true;
  p.Add(std::move(border), draw::Layer::kBackdrop);
  p.Label({box.x + 8 * u, box.y + 6 * u}, "zone close-up", 12, kMuted);
  // kilometres past 10 km, so that the header still holds its title once the deputy is far away
  const double clearance_m = s.zone.clearance_m;
  p.Label({box.x + box.w - 8 * u, box.y + 6 * u},
          std::abs(clearance_m) < 1e4 ? Format("clearance %+.2f m", clearance_m)
                                      : Format("clearance %+.2f km", clearance_m / 1000.0),
          12, c, Align::kEnd);
  return trail;
}

void Composer::CloseUp(const Snapshot& s, draw::DrawList& list) {
  const float u = static_cast<float>(view_.height_px) / 720.0f;
  const draw::Rect& box = layout_.close_up;
  Painter p{list, box, u};
  Painter{list, list.Full(), u}.Add(draw::Fill{box, kPanel});
  if (const FamilyView* family = FamilyViewOf(s.family); family && family->close_up) {
    return family->close_up(s, box, u, list);
  }
  p.Label({box.x + 12 * u, box.y + 10 * u}, "attitude close-up (Oxz)", 13, kMuted);
  p.Label({box.x + box.w - 12 * u, box.y + 10 * u}, s.air ? "← air" : "air off: no plate forces", 13,
          s.air ? kFlow.WithAlpha(1.0f) : kMuted, Align::kEnd);
  const Color colors[2] = {kSat1, kSat2};
  const Camera oxz = Camera::Of({});
  // a plate seen face on may turn its corners out to √2 of its half size: clear of the key
  const float centre_y = box.y + 0.47f * box.h, key_bottom = box.y + 46 * u;
  const float plate_half = std::min({0.16f * box.w, 0.26f * box.h, (centre_y - key_bottom) / std::sqrt(2.0f)});
  for (size_t i = 0; i < 2; ++i) {
    const Vec2 c{box.x + box.w * (i == 0 ? 0.27f : 0.73f), centre_y};
    const Snapshot::Satellite& sat = s.sat[i];
    // the flow arriving
    for (float dy : {-0.55f, 0.0f, 0.55f}) {
      if (!s.air) break;
      const Vec2 from = c + Vec2(1.45f * plate_half, dy * plate_half);
      p.Arrow(from, {-0.45f * plate_half, 0}, 1.5f, kFlow.WithAlpha(0.8f));
    }
    // commanded plate (dashed outline) and actual plate (filled), its normal
    const std::vector<Vec2> cmd = p.Plate(c, sat.n_cmd_O, plate_half, oxz);
    draw::Polyline cmd_outline{cmd, 1.5f * u, kMuted};
    cmd_outline.closed = true;
    cmd_outline.dash_on_px = 6 * u;
    cmd_outline.dash_off_px = 4 * u;
    p.Add(std::move(cmd_outline));
    const std::vector<Vec2> act = p.Plate(c, sat.n_O, plate_half, oxz);
    p.Add(draw::FanOf(act, kPlate.WithAlpha(0.35f)));
    draw::Polyline act_outline{act, 2.5f * u, kPlate};
    act_outline.closed = true;
    p.Add(std::move(act_outline));
    p.Body(c, 13 * u, colors[i]);
    p.Arrow(c, OxzOf(sat.n_O) * 0.8f * plate_half, 2.0f, kPlate);
    // the plate's force: drag along the flow, lift across it (in Oxz), 0.8·plate for a force of k
    if (s.air && s.k_mps2 > 0.0) {
      const double scale = 0.8 * plate_half / s.k_mps2;
      const Vec2 drag{static_cast<float>(sat.f_O_mps2.x() * scale), 0};
      const Vec2 lift{0, static_cast<float>(-sat.f_O_mps2.z() * scale)};
      p.Arrow(c, drag, 2.5f, kDrag);
      p.Arrow(c, lift, 2.5f, kLift);
    }
    p.Label({c.x(), box.y + box.h - 30 * u}, "satellite " + std::to_string(i + 1), 13, colors[i], Align::kCenter,
            Align::kEnd, draw::Font::kSansBold);
    p.Label({c.x(), box.y + box.h - 12 * u},
            Format("θ %.1f°", RadToDeg(sat.angles.theta_rad)) + Format(" (cmd %.1f°)", RadToDeg(sat.angles_cmd.theta_rad)) +
                Format("  φ %.1f°", RadToDeg(sat.angles.phi_rad)),
            12, kText, Align::kCenter, Align::kEnd);
  }
  // key to the arrows: only those drawn
  const float ky = box.y + 38 * u;
  float kx = box.x + 12 * u;
  if (s.air) {
    p.Line({{kx, ky}, {kx + 18 * u, ky}}, 2.5f, kDrag);
    p.Label({kx + 22 * u, ky}, "drag", 12, kMuted, Align::kStart, Align::kCenter);
    p.Line({{kx + 64 * u, ky}, {kx + 82 * u, ky}}, 2.5f, kLift);
    p.Label({kx + 86 * u, ky}, "lift", 12, kMuted, Align::kStart, Align::kCenter);
    kx += 120 * u;
  }
  p.Line({{kx, ky}, {kx + 18 * u, ky}}, 1.5f, kMuted, 6, 4);
  p.Label({kx + 22 * u, ky}, "commanded", 12, kMuted, Align::kStart, Align::kCenter);
}

void Composer::Numbers(const Snapshot& s, draw::DrawList& list) {
  const float u = static_cast<float>(view_.height_px) / 720.0f;
  const draw::Rect& box = layout_.numbers;
  Painter p{list, box, u};
  Painter{list, list.Full(), u}.Add(draw::Fill{box, kPanel});
  float y = box.y + 12 * u;
  auto line = [&](const std::string& label, const std::string& value, Color c) {
    p.Label({box.x + 14 * u, y}, label, 14, kMuted);
    p.Label({box.x + box.w - 14 * u, y}, value, 14, c, Align::kEnd, Align::kStart, draw::Font::kMono);
    y += 22 * u;
  };
  if (const FamilyView* family = FamilyViewOf(s.family); family && family->numbers) return family->numbers(s, line);
  const double dalpha = RadToDeg(s.sat[0].angles.theta_rad - s.sat[1].angles.theta_rad);
  line("Δα = θ1 − θ2", Format("%+.1f°", dalpha), kText);
  line("distance |r|", Format("%.2f m", s.rel_O.head<3>().norm()), kText);
  if (s.zone.radius_m > 0.0) {
    line("clearance to the zone", Format("%+.2f m", s.zone.clearance_m), s.zone.violated ? kViolated : kZone);
  }
  line("r (x, z)", Format("%.1f, ", s.rel_O.x()) + Format("%.1f m", s.rel_O.z()), kText);
  if (!s.air) return;  // no plate forces, hence no control of them
  line("|f2 − f1|", Format("%.3g m/s²", s.du_mps2.norm()), kText);
  if (std::isfinite(s.u.x())) line("u realised", Format("%+.3f", s.u.x()), kText);
  line("J = ∫|u|² dt", Format("%.1f s", s.control_effort_s), kText);
}

std::vector<draw::Rect> PlotSlots(const Layout& layout, const ViewOptions& view) {
  const float u = static_cast<float>(view.height_px) / 720.0f;
  const draw::Rect& box = layout.plots;
  const int count = std::max<int>(1, static_cast<int>(view.plots.size()));
  const float gap = 10 * u, w = (box.w - static_cast<float>(count - 1) * gap) / static_cast<float>(count);
  std::vector<draw::Rect> slots;
  for (size_t slot = 0; slot < view.plots.size(); ++slot) {
    slots.push_back({box.x + static_cast<float>(slot) * (w + gap), box.y, w, box.h});
  }
  return slots;
}

void Composer::Plots(const Snapshot& s, draw::DrawList& list) {
  const float u = static_cast<float>(view_.height_px) / 720.0f;
  const std::vector<draw::Rect> slots = PlotSlots(layout_, view_);
  for (size_t slot = 0; slot < view_.plots.size(); ++slot) {
    const std::string& name = view_.plots[slot];
    const PlotFunction plot = FindPlot(name);
    // the scene reader accepts only the names of PlotNames() (engine/scene/families.h)
    if (!plot) throw std::invalid_argument("the dashboard has no plot named \"" + name + "\"");
    const PlotInput in{s, history_, slots[slot], u};
    chart::Chart chart = plot(in);
    chart.simplify_px = view_.simplify_px;
    if (plot_lines_.size() <= slot) plot_lines_.resize(slot + 1);
    chart::Draw(chart, atlas_, list, &plot_lines_[slot]);
  }
}

}  // namespace aeroform::dashboard
