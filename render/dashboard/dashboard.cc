#include "render/dashboard/dashboard.h"

#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>

#include "engine/core/units.h"

namespace aeroform::dashboard {
namespace {

using draw::Color;
using draw::Hex;
using draw::Vec2;

// a dark theme
const Color kPanel = Hex(0x161b26);
const Color kGrid = Hex(0x2a3242);
const Color kAxis = Hex(0x5b6780);
const Color kText = Hex(0xe6e9ef);
const Color kMuted = Hex(0x9aa3b5);
const Color kSat1 = Hex(0x4fc3f7);
const Color kSat2 = Hex(0xffb74d);
const Color kPlate = Hex(0xc5cae9);
const Color kFlow = Hex(0x5c7da8);

// 1, 2, 5 × 10^k not below x
double NiceStep(double x) {
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= x) return m * p;
  }
  return 10.0 * p;
}

std::string Format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// Maps frame O's x (along-track, right) and z (radial, up) to pixels.
struct PlaneMap {
  Vec2 center_px;
  double px_per_m;
  Vec2 operator()(double x_m, double z_m) const {
    return {center_px.x() + static_cast<float>(x_m * px_per_m),
            center_px.y() - static_cast<float>(z_m * px_per_m)};
  }
};

}  // namespace

Dashboard::Dashboard(const ViewOptions& view, text::GlyphAtlas& atlas) : view_(view), atlas_(atlas) {}

void Dashboard::Observe(const Snapshot& s) {
  history_.push_back({s.t_s, s.rel_O.head<3>()});
  extent_m_ = std::max({extent_m_, std::abs(s.rel_O.x()), std::abs(s.rel_O.z())});
}

draw::DrawList Dashboard::Compose(const Snapshot& s) {
  draw::DrawList list;
  list.width_px = view_.width_px;
  list.height_px = view_.height_px;
  const float u = static_cast<float>(view_.height_px) / 720.0f;  // layout unit: 1 px at 720p
  const draw::Rect full = list.Full();
  auto add = [&](const draw::Rect& clip, auto shape) { list.items.push_back({clip, std::move(shape)}); };
  auto text = [&](const draw::Rect& clip, Vec2 pos, std::string str, float size, Color c,
                  draw::Align h = draw::Align::kStart, draw::Align v = draw::Align::kStart,
                  draw::Font f = draw::Font::kSans) {
    add(clip, draw::Text{pos, std::move(str), size * u, c, f, h, v});
  };

  // header: scene, time, controller
  const float header_h = 40 * u;
  add(full, draw::Fill{{0, 0, full.w, header_h}, kPanel});
  text(full, {16 * u, 20 * u}, std::string(s.scene_name), 18, kText, draw::Align::kStart,
       draw::Align::kCenter, draw::Font::kSansBold);
  text(full, {full.w - 16 * u, 20 * u},
       Format("t = %.0f s", s.t_s) + Format("   (%.3f orbits)", s.t_orbits) + "   controller: " +
           std::string(s.controller_name),
       14, kMuted, draw::Align::kEnd, draw::Align::kCenter);

  // the formation view in the Oxz plane, centred on satellite 1
  const float margin = 12 * u;
  const draw::Rect view{margin, header_h + margin, full.w * 0.68f - 1.5f * margin,
                        full.h - header_h - 2 * margin};
  add(full, draw::Fill{view, kPanel});
  const double half_span_m = 1.15 * extent_m_;
  const double px_per_m = 0.5 * std::min(view.w, view.h) / half_span_m;
  const Vec2 sat1_px{view.x + 0.5f * view.w, view.y + 0.5f * view.h};
  const Eigen::Vector3d r1 = s.sat[0].r_O_m;
  const PlaneMap map{sat1_px - Vec2(static_cast<float>(r1.x() * px_per_m),
                                    static_cast<float>(-r1.z() * px_per_m)),
                     px_per_m};
  const auto rel_px = [&](const Eigen::Vector3d& rel) {
    return map(r1.x() + rel.x(), r1.z() + rel.z());
  };

  // grid with a scale bar
  const double step_m = NiceStep(60.0 * u / px_per_m);
  const float step_px = static_cast<float>(step_m * px_per_m);
  for (float x = sat1_px.x() - std::floor((sat1_px.x() - view.x) / step_px) * step_px;
       x <= view.x + view.w; x += step_px) {
    add(view, draw::Polyline{{{x, view.y}, {x, view.y + view.h}}, 1.0f, kGrid});
  }
  for (float y = sat1_px.y() - std::floor((sat1_px.y() - view.y) / step_px) * step_px;
       y <= view.y + view.h; y += step_px) {
    add(view, draw::Polyline{{{view.x, y}, {view.x + view.w, y}}, 1.0f, kGrid});
  }
  const Vec2 bar0{view.x + 20 * u, view.y + view.h - 24 * u};
  add(view, draw::Polyline{{bar0, bar0 + Vec2(step_px, 0)}, 3.0f * u, kText});
  text(view, bar0 + Vec2(0.5f * step_px, -8 * u), Format("%g m", step_m), 13, kText,
       draw::Align::kCenter, draw::Align::kEnd);

  // flow streaks: the oncoming air moves in −x
  const float spacing = 90 * u;
  const float phase = std::fmod(static_cast<float>(s.t_s) * 6.0f * u, spacing);
  for (float y = view.y + 30 * u; y < view.y + view.h - 40 * u; y += 70 * u) {
    for (float x = view.x + view.w - phase; x > view.x; x -= spacing) {
      const float x0 = std::max(view.x, x - 26 * u);
      add(view, draw::Polyline{{{x0, y}, {x, y}}, 1.5f * u, kFlow.WithAlpha(0.55f)});
    }
  }

  // axes through satellite 1
  add(view, draw::Polyline{{sat1_px - Vec2(0, 0), sat1_px + Vec2(70 * u, 0)}, 2.0f * u, kAxis});
  add(view, draw::Polyline{{sat1_px, sat1_px - Vec2(0, 70 * u)}, 2.0f * u, kAxis});
  text(view, sat1_px + Vec2(76 * u, 0), "x along-track", 13, kMuted, draw::Align::kStart,
       draw::Align::kCenter);
  text(view, sat1_px - Vec2(0, 78 * u), "z radial", 13, kMuted, draw::Align::kCenter,
       draw::Align::kEnd);
  text(view, {view.x + 12 * u, view.y + 10 * u}, "Oxz plane, y (orbit normal) out of the page",
       13, kMuted);
  text(view, {view.x + view.w - 12 * u, view.y + 10 * u}, "flow ←", 13, kFlow.WithAlpha(1.0f),
       draw::Align::kEnd);

  // travelled trail of satellite 2 relative to satellite 1, fading into the past
  draw::Polyline trail;
  trail.width_px = 2.0f * u;
  const size_t n = history_.size();
  for (size_t i = 0; i < n && history_[i].t_s <= s.t_s; ++i) {
    trail.points.push_back(rel_px(history_[i].rel_O_m));
    const float age = static_cast<float>(i + 1) / static_cast<float>(n);
    trail.point_colors.push_back(kSat2.WithAlpha(0.15f + 0.75f * age));
  }
  add(view, std::move(trail));

  // both satellites: an octagonal body and the plate as a square seen in the Oxz plane
  const float body_r = 9 * u, plate_half = 26 * u;
  const Vec2 at[2] = {sat1_px, rel_px(s.rel_O.head<3>())};
  const Color colors[2] = {kSat1, kSat2};
  for (size_t i = 0; i < 2; ++i) {
    const Eigen::Vector3d n_O = s.sat[i].n_O;
    Eigen::Vector3d e1 = n_O.cross(Eigen::Vector3d::UnitY());
    if (e1.norm() < 1e-9) e1 = n_O.cross(Eigen::Vector3d::UnitX());
    e1.normalize();
    const Eigen::Vector3d e2 = n_O.cross(e1);
    std::vector<Vec2> plate;
    for (const auto& [a, b] : {std::pair{1, 1}, std::pair{1, -1}, std::pair{-1, -1}, std::pair{-1, 1}}) {
      const Eigen::Vector3d c = a * e1 + b * e2;
      plate.push_back(at[i] + Vec2(static_cast<float>(c.x()), static_cast<float>(-c.z())) * plate_half);
    }
    add(view, draw::FanOf(plate, kPlate.WithAlpha(0.35f)));
    draw::Polyline outline{plate, 2.0f * u, kPlate};
    outline.closed = true;
    add(view, std::move(outline));
    std::vector<Vec2> octagon;
    for (int k = 0; k < 8; ++k) {
      const float a = static_cast<float>(kPi / 8 + k * kPi / 4);
      octagon.push_back(at[i] + body_r * Vec2(std::cos(a), std::sin(a)));
    }
    add(view, draw::FanOf(octagon, colors[i]));
    text(view, at[i] + Vec2(body_r + 6 * u, body_r + 4 * u), i == 0 ? "1" : "2", 14, colors[i],
         draw::Align::kStart, draw::Align::kStart, draw::Font::kSansBold);
  }

  // the numbers panel
  const draw::Rect side{view.x + view.w + margin, view.y, full.w - view.x - view.w - 2 * margin, view.h};
  add(full, draw::Fill{side, kPanel});
  float y = side.y + 16 * u;
  auto line = [&](const std::string& label, const std::string& value, Color c) {
    text(side, {side.x + 16 * u, y}, label, 14, kMuted);
    text(side, {side.x + side.w - 16 * u, y}, value, 14, c, draw::Align::kEnd, draw::Align::kStart,
         draw::Font::kMono);
    y += 24 * u;
  };
  for (size_t i = 0; i < 2; ++i) {
    const std::string k = std::to_string(i + 1);
    line("θ" + k + " actual / cmd", Format("%5.1f", RadToDeg(s.sat[i].angles.theta_rad)) + " / " +
                                        Format("%5.1f°", RadToDeg(s.sat[i].angles_cmd.theta_rad)),
         colors[i]);
    line("φ" + k + " actual / cmd", Format("%5.1f", RadToDeg(s.sat[i].angles.phi_rad)) + " / " +
                                        Format("%5.1f°", RadToDeg(s.sat[i].angles_cmd.phi_rad)),
         colors[i]);
  }
  line("distance |r|", Format("%.2f m", s.rel_O.head<3>().norm()), kText);
  line("x, z of r", Format("%.1f, ", s.rel_O.x()) + Format("%.1f m", s.rel_O.z()), kText);
  line("|f2 − f1|", Format("%.3g m/s²", s.du_mps2.norm()), kText);
  return list;
}

}  // namespace aeroform::dashboard
