// The draw list's shape builders against geometry known in closed form: polygon areas by the
// shoelace formula, the sphere's radius, normals, winding and surface area.
#include "render/draw/draw_list.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>  // cross products
#include <cmath>

namespace aeroform::draw {
namespace {

// Summed signed area of a triangle list (positive: counter-clockwise with y up).
double TriangleArea(const Triangles& t) {
  double area = 0;
  for (size_t i = 0; i + 2 < t.corners.size(); i += 3) {
    const Vec2 a = t.corners[i + 1] - t.corners[i], b = t.corners[i + 2] - t.corners[i];
    area += 0.5 * (a.x() * b.y() - a.y() * b.x());
  }
  return area;
}

TEST(FanOf, CoversAConvexPolygonWithItsShoelaceArea) {
  std::vector<Vec2> hexagon;
  for (int k = 0; k < 6; ++k) hexagon.emplace_back(10 + 5 * std::cos(k * M_PI / 3), 20 + 5 * std::sin(k * M_PI / 3));
  const Triangles t = FanOf(hexagon, Hex(0x123456));
  EXPECT_EQ(t.corners.size(), 4u * 3u);  // n − 2 triangles
  EXPECT_NEAR(TriangleArea(t), 1.5 * std::sqrt(3.0) * 25.0, 1e-4);  // (3√3/2)·s²
  EXPECT_FLOAT_EQ(t.color.b, 0x56 / 255.0f);
  for (size_t i = 0; i < t.corners.size(); i += 3) EXPECT_EQ(t.corners[i], hexagon[0]);
  EXPECT_TRUE(FanOf({{0, 0}, {1, 0}}, Color{}).corners.empty());  // fewer than 3 corners: nothing
}

TEST(RectOf, IsTwoTrianglesOfTheRectanglesArea) {
  const Triangles t = RectOf({3, 4, 20, 10}, Color{});
  ASSERT_EQ(t.corners.size(), 6u);
  EXPECT_NEAR(std::abs(TriangleArea(t)), 200.0, 1e-4);
  for (const Vec2& p : t.corners) {
    EXPECT_TRUE((p.x() == 3 || p.x() == 23) && (p.y() == 4 || p.y() == 14)) << p.transpose();
  }
}

TEST(SphereMesh, IsAClosedOutwardSphereOfItsRadius) {
  const Eigen::Vector3f centre(1, -2, 3);
  const float r = 2.5f;
  const int segments = 24;
  const Mesh m = SphereMesh(centre, r, Hex(0x26a69a, 0.3f), Eigen::Matrix4f::Identity(), segments);
  ASSERT_EQ(m.positions.size(), m.normals.size());
  for (size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_NEAR((m.positions[i] - centre).norm(), r, 1e-5);
    EXPECT_NEAR(m.normals[i].norm(), 1.0, 1e-6);
    EXPECT_LT((m.normals[i] - (m.positions[i] - centre) / r).norm(), 1e-5);
  }
  ASSERT_EQ(m.indices.size() % 3, 0u);
  double area = 0, volume = 0;
  size_t faced = 0;
  for (size_t i = 0; i < m.indices.size(); i += 3) {
    for (int k = 0; k < 3; ++k) ASSERT_LT(m.indices[i + k], m.positions.size());
    const Eigen::Vector3d a = (m.positions[m.indices[i]] - centre).cast<double>();
    const Eigen::Vector3d b = (m.positions[m.indices[i + 1]] - centre).cast<double>();
    const Eigen::Vector3d c = (m.positions[m.indices[i + 2]] - centre).cast<double>();
    const Eigen::Vector3d n = (b - a).cross(c - a);
    area += 0.5 * n.norm();
    volume += a.dot(b.cross(c)) / 6.0;  // divergence theorem: positive for outward winding
    if (n.norm() > 1e-4 * r * r) {  // the pole rows hold zero-area triangles: no facing
      EXPECT_GT(n.dot(a + b + c), 0.0) << "triangle " << i / 3 << " faces inward";
      ++faced;
    }
  }
  EXPECT_EQ(faced, m.indices.size() / 3 - 2 * segments);  // all but one row of triangles at each pole
  // an inscribed polyhedron: a little less than the sphere, by the chord error of 24 segments
  const double sphere_area = 4 * M_PI * r * r, sphere_volume = 4.0 / 3.0 * M_PI * r * r * r;
  EXPECT_LT(area, sphere_area);
  EXPECT_GT(area, 0.98 * sphere_area);
  EXPECT_LT(volume, sphere_volume);
  EXPECT_GT(volume, 0.97 * sphere_volume);
}

}  // namespace
}  // namespace aeroform::draw
