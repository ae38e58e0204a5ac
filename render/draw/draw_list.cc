#include "render/draw/draw_list.h"

#include <cmath>

namespace aeroform::draw {

Triangles FanOf(const std::vector<Vec2>& polygon, Color color) {
  Triangles t;
  t.color = color;
  for (size_t i = 1; i + 1 < polygon.size(); ++i) {
    t.corners.insert(t.corners.end(), {polygon[0], polygon[i], polygon[i + 1]});
  }
  return t;
}

Mesh SphereMesh(const Eigen::Vector3f& center, float radius, Color color,
                const Eigen::Matrix4f& view_projection, int segments) {
  Mesh m;
  m.color = color;
  m.view_projection = view_projection;
  const int rings = segments / 2;
  for (int i = 0; i <= rings; ++i) {
    const float lat = static_cast<float>(M_PI) * (static_cast<float>(i) / static_cast<float>(rings) - 0.5f);
    for (int j = 0; j <= segments; ++j) {
      const float lon = 2.0f * static_cast<float>(M_PI) * static_cast<float>(j) / static_cast<float>(segments);
      const Eigen::Vector3f n(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
      m.positions.push_back(center + radius * n);
      m.normals.push_back(n);
    }
  }
  const auto at = [&](int i, int j) { return static_cast<uint32_t>(i * (segments + 1) + j); };
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      // counter-clockwise seen from outside
      m.indices.insert(m.indices.end(), {at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  }
  return m;
}

Triangles RectOf(const Rect& r, Color color) {
  return FanOf({{r.x, r.y}, {r.x + r.w, r.y}, {r.x + r.w, r.y + r.h}, {r.x, r.y + r.h}}, color);
}

}  // namespace aeroform::draw
