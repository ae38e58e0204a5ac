#pragma once
// The drawing helpers of the frame's panels, shared by the dashboard and the families' own parts
// (render/dashboard/family_view.h): a camera on frame O and a painter of one region.
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/core/units.h"
#include "render/dashboard/dashboard.h"
#include "render/dashboard/theme.h"
#include "render/draw/draw_list.h"

namespace aeroform::dashboard {

/// printf of one number, for labels. A negative number that shows as zero is shown as 0, not -0.0.
inline std::string Format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  if (std::signbit(v)) {  // only a negative can show as "-0"
    char zero[64], magnitude[64];
    std::snprintf(zero, sizeof zero, fmt, 0.0);
    std::snprintf(magnitude, sizeof magnitude, fmt, -v);
    if (std::string_view(magnitude) == std::string_view(zero)) return zero;
  }
  return buf;
}

inline draw::Vec2 OxzOf(const Eigen::Vector3d& v) { return {static_cast<float>(v.x()), static_cast<float>(-v.z())}; }

// An orthographic camera on frame O: screen right and up, and the direction toward the camera.
// The Oxz preset is the camera on +y (right = x, up = z); the 3-D preset turns it.
struct Camera {
  Eigen::Vector3d right, up, toward;
  static Camera Of(const ViewOptions& v) {
    const double az = v.camera_3d ? DegToRad(v.camera_azimuth_deg) : 0.0;
    const double el = v.camera_3d ? DegToRad(v.camera_elevation_deg) : 0.0;
    Camera c;
    c.toward = {-std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), std::sin(el)};
    c.right = c.toward.cross(Eigen::Vector3d::UnitZ()).normalized();
    c.up = c.right.cross(c.toward);
    return c;
  }
  // screen offset (px per metre 1, y down) of a vector
  draw::Vec2 Dir(const Eigen::Vector3d& v) const {
    return {static_cast<float>(v.dot(right)), static_cast<float>(-v.dot(up))};
  }
};

// Relative positions (m, frame O) to a view's pixels: where satellite 1 sits, the scale and the
// camera. The dashboard's trails are kept per projector (Dashboard::TrailView).
struct Projector {
  draw::Vec2 origin_px;
  float px_per_m;
  Camera cam;
  draw::Vec2 operator()(const Eigen::Vector3d& rel_O_m) const { return origin_px + cam.Dir(rel_O_m) * px_per_m; }
};

// Items of one region of the frame.
struct Painter {
  draw::DrawList& list;
  draw::Rect clip;
  float u;  // layout unit: 1 px at 720p

  template <class Shape>
  void Add(Shape shape, draw::Layer layer = draw::Layer::kSolid) {
    list.items.push_back({clip, std::move(shape), layer});
  }
  void Line(std::vector<draw::Vec2> pts, float w, draw::Color c, float dash_on = 0, float dash_off = 0,
            draw::Layer layer = draw::Layer::kSolid) {
    draw::Polyline l{std::move(pts), w * u, c};
    l.dash_on_px = dash_on * u;
    l.dash_off_px = dash_off * u;
    Add(std::move(l), layer);
  }
  void Grid(std::vector<draw::Vec2> pts) { Line(std::move(pts), 1.0f, theme::kGrid, 0, 0, draw::Layer::kBackdrop); }
  void Label(draw::Vec2 at, std::string s, float size, draw::Color c, draw::Align h = draw::Align::kStart, draw::Align v = draw::Align::kStart,
             draw::Font f = draw::Font::kSans) {
    Add(draw::Text{at, std::move(s), size * u, c, f, h, v});
  }
  // an arrow from `from` along `d` (pixels) with a head
  void Arrow(draw::Vec2 from, draw::Vec2 d, float w, draw::Color c) {
    const float len = d.norm();
    if (len < 1.0f) return;
    const draw::Vec2 e = d / len, n(-e.y(), e.x());
    const float head = std::min(len * 0.45f, 9.0f * u);
    Line({from, from + d - e * head * 0.6f}, w, c);
    Add(draw::FanOf({from + d, from + d - e * head + n * head * 0.5f, from + d - e * head - n * head * 0.5f}, c));
  }
  // the plate as a square of half size h (px) with normal n, seen in the Oxz plane
  std::vector<draw::Vec2> Plate(draw::Vec2 at, const Eigen::Vector3d& n, float h, const Camera& cam) const {
    Eigen::Vector3d e1 = n.cross(Eigen::Vector3d::UnitY());
    if (e1.norm() < 1e-9) e1 = n.cross(Eigen::Vector3d::UnitX());
    e1.normalize();
    const Eigen::Vector3d e2 = n.cross(e1);
    std::vector<draw::Vec2> corners;
    for (const auto& [a, b] : {std::pair{1, 1}, std::pair{1, -1}, std::pair{-1, -1}, std::pair{-1, 1}}) {
      corners.push_back(at + cam.Dir(a * e1 + b * e2) * h);
    }
    return corners;
  }
  void Body(draw::Vec2 at, float r, draw::Color c) {
    std::vector<draw::Vec2> octagon;
    for (int k = 0; k < 8; ++k) {
      const float a = static_cast<float>(kPi / 8 + k * kPi / 4);
      octagon.push_back(at + r * draw::Vec2(std::cos(a), std::sin(a)));
    }
    Add(draw::FanOf(octagon, c));
  }
};

}  // namespace aeroform::dashboard
