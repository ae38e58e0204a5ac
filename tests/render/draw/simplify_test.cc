// A simplified line against the line: within the tolerance both ways (Hausdorff), by brute force
// over points sampled densely along both, on curves, chatter, walks that double back and spirals.
#include "render/draw/simplify.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace aeroform::draw {
namespace {

double DistanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Eigen::Vector2d ab = (b - a).cast<double>(), ap = (p - a).cast<double>();
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp(ap.dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (ap - t * ab).norm();
}

// The largest distance beyond `tol` from a point of `from` (its vertices and 8 points along each
// segment) to the path `to`; 0 when every point is within `tol`. The search starts at the segment
// the last point was near, and goes over every segment when it must.
double Beyond(const std::vector<Vec2>& from, const std::vector<Vec2>& to, double tol) {
  double worst = 0;
  size_t near = 0;
  auto check = [&](const Vec2& p) {
    const size_t m = to.size() - 1;
    double best = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < m; ++k) {
      const size_t j = (near + k) % m;
      const double d = DistanceToSegment(p, to[j], to[j + 1]);
      best = std::min(best, d);
      if (d <= tol) {
        near = j;
        return;
      }
    }
    worst = std::max(worst, best);
  };
  for (size_t i = 0; i + 1 < from.size(); ++i) {
    for (int k = 0; k < 8; ++k) check(from[i] + (from[i + 1] - from[i]) * (static_cast<float>(k) / 8.0f));
  }
  check(from.back());
  return worst;
}

std::vector<std::vector<Vec2>> Curves() {
  std::vector<std::vector<Vec2>> curves(5);
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.0f, 1.0f);
  Vec2 walk{100, 100};
  for (int i = 0; i < 3000; ++i) {
    const float t = 0.002f * static_cast<float>(i);
    curves[0].emplace_back(200 + 150 * std::cos(6 * t), 150 + 90 * std::sin(6 * t));  // an ellipse three times over
    curves[1].emplace_back(10 + 0.13f * static_cast<float>(i), 80 + (i % 2 ? 30.0f : -30.0f) * std::sin(t));  // chatter
    walk += 0.005f * Vec2(noise(rng), noise(rng));
    curves[2].push_back(walk);                                                      // sub-pixel random walk
    curves[3].emplace_back(300 + t * 40 * std::cos(40 * t), 300 + t * 40 * std::sin(40 * t));  // a spiral
    curves[4].emplace_back(10 + 0.1f * static_cast<float>(i), 50.0f + 0.001f * static_cast<float>(i % 7));  // nearly flat
  }
  return curves;
}

TEST(Simplify, StaysWithinTheToleranceOfTheLineBothWays) {
  for (const float tol : {kSimplifyTolerancePx, 0.25f}) {
    int c = 0;
    for (const std::vector<Vec2>& points : Curves()) {
      const Polyline line{points, 2.0f, Hex(0xffffff)};
      const Polyline s = Simplified(line, tol);
      ASSERT_GE(s.points.size(), 2u);
      EXPECT_TRUE(s.once);
      EXPECT_EQ(s.points.front(), points.front());
      EXPECT_EQ(s.points.back(), points.back());
      // a float's rounding of coordinates near 300 px is 3e-5 px
      EXPECT_EQ(Beyond(points, s.points, tol + 1e-4), 0.0) << "curve " << c << ", tolerance " << tol;
      EXPECT_EQ(Beyond(s.points, points, tol + 1e-4), 0.0) << "curve " << c << ", tolerance " << tol;
      ++c;
    }
  }
}

TEST(Simplify, DropsWhatThePixelsCannotShow) {
  const std::vector<std::vector<Vec2>> curves = Curves();
  const auto kept = [&](size_t c) { return Simplified({curves[c], 2.0f, Hex(0xffffff)}, kSimplifyTolerancePx).points.size(); };
  EXPECT_LT(kept(0), 3000u / 3);  // the ellipse, 0.76 px a step: a chord every 2.6 px
  EXPECT_LT(kept(2), 3000u / 2);  // the walk: its steps are a two-hundredth of a pixel
  EXPECT_LT(kept(4), 20u);        // nearly flat
  EXPECT_GT(kept(1), 3000u * 9 / 10);  // chatter of 60 px a sample: every turn shows
}

TEST(Simplify, AddingPointsChangesOnlyTheLastPointOn) {
  for (const std::vector<Vec2>& points : Curves()) {
    Polyline before{{points.begin(), points.begin() + 1700}, 2.0f, Hex(0xffffff)};
    const Polyline a = Simplified(before, kSimplifyTolerancePx);
    const Polyline b = Simplified({points, 2.0f, Hex(0xffffff)}, kSimplifyTolerancePx);
    ASSERT_LE(a.points.size(), b.points.size());
    EXPECT_TRUE(std::equal(a.points.begin(), a.points.end() - 1, b.points.begin()));
  }
}

TEST(Simplify, ADroppedPointsColourIsNearTheKeptOneBeforeIt) {
  Polyline line{{}, 2.0f, Hex(0xffb040)};
  for (int i = 0; i < 2000; ++i) {
    line.points.emplace_back(10 + 0.05f * static_cast<float>(i), 40);  // straight: the colour decides
    line.point_colors.push_back(Hex(0xffb040, 0.12f + 0.8f * static_cast<float>(i) / 2000));
  }
  const Polyline s = Simplified(line, kSimplifyTolerancePx);
  ASSERT_EQ(s.point_colors.size(), s.points.size());
  EXPECT_GT(s.points.size(), 100u);  // 0.8 of alpha in steps of 1/255 at most
  EXPECT_LT(s.points.size(), 400u);
  size_t k = 0;  // the kept point at or before i
  for (size_t i = 0; i < line.points.size(); ++i) {
    if (k + 1 < s.points.size() && s.points[k + 1] == line.points[i]) ++k;
    EXPECT_LE(std::abs(line.point_colors[i].a - s.point_colors[k].a), 1.0f / 255.0f + 1e-6f) << i;
  }
}

double Length(const std::vector<Vec2>& points) {
  double sum = 0;
  for (size_t i = 0; i + 1 < points.size(); ++i) sum += (points[i + 1] - points[i]).cast<double>().norm();
  return sum;
}

// Dashes are laid along the length of the points drawn: a dashed line keeps its length to within
// the tolerance, so that its dashes stay where they were.
TEST(Simplify, ADashedLineKeepsItsLength) {
  for (const std::vector<Vec2>& points : Curves()) {
    Polyline dashed{points, 2.0f, Hex(0xffffff)};
    dashed.dash_on_px = 4, dashed.dash_off_px = 3;
    const Polyline s = Simplified(dashed, kSimplifyTolerancePx);
    EXPECT_TRUE(s.once);
    EXPECT_LE(Length(points) - Length(s.points), 0.5 * kSimplifyTolerancePx + 1e-3);
    EXPECT_EQ(Beyond(points, s.points, kSimplifyTolerancePx + 1e-4), 0.0);
  }
  // a commanded value held, in steps: every sample in a straight run goes
  Polyline held{{}, 2.0f, Hex(0xffffff)};
  held.dash_on_px = 4, held.dash_off_px = 3;
  for (int i = 0; i < 3000; ++i) held.points.emplace_back(10 + 0.1f * static_cast<float>(i), i < 1500 ? 40.0f : 60.0f);
  EXPECT_EQ(Simplified(held, kSimplifyTolerancePx).points.size(), 4u);
}

TEST(Simplify, ClosedAndUnfiniteLinesComeBackAsTheyAre) {
  const std::vector<Vec2> points = Curves()[0];
  Polyline closed{points, 2.0f, Hex(0xffffff)};
  closed.closed = true;
  EXPECT_EQ(Simplified(closed, 0.5f), closed);
  Polyline lost{points, 2.0f, Hex(0xffffff)};
  lost.points[10].x() = std::nanf("");
  const Polyline back = Simplified(lost, 0.5f);
  EXPECT_EQ(back.points.size(), lost.points.size());  // (NaN is no point equal to itself)
  EXPECT_FALSE(back.once);
  Polyline all{points, 2.0f, Hex(0xffffff)};
  EXPECT_EQ(Simplified(all, 0.0f).points, points);  // tolerance 0: every point, drawn once a pixel
  EXPECT_TRUE(Simplified(all, 0.0f).once);
  // a line given up to Simplified() comes back the same in each case, walked or not
  for (const Polyline& line : {closed, all, Polyline{Curves()[3], 1.5f, Hex(0xff8800)}}) {
    for (const float tolerance : {0.0f, 0.5f}) {
      EXPECT_EQ(Simplified(Polyline(line), tolerance), Simplified(line, tolerance)) << tolerance;
    }
  }
  Polyline given = lost;
  const Polyline given_back = Simplified(std::move(given), 0.5f);
  EXPECT_EQ(given_back.points.size(), lost.points.size());
  EXPECT_TRUE(std::isnan(given_back.points[10].x()));
  EXPECT_FALSE(given_back.once);
}

// A plot's series drawn frame after frame: the walker that goes on from the last frame's points
// gives Simplified()'s line to the bit, whether the line grew, changed behind its end, changed
// style, or lost a point to NaN, and it walks each point once while the line only grows.
TEST(Simplify, AGrowingLineGoesOnToSimplifiedsLine) {
  std::mt19937 rng(11);
  for (const std::vector<Vec2>& points : Curves()) {
    for (const int style : {0, 1, 2}) {  // solid, dashed, fading in alpha
      Polyline line{{}, 2.0f, Hex(0x40b0ff)};
      if (style == 1) line.dash_on_px = 4, line.dash_off_px = 3;
      GrowingSimplifier growing;
      size_t n = 0, calls = 0;
      while (n < points.size()) {
        n = std::min(points.size(), n + 1 + rng() % 40);
        line.points.assign(points.begin(), points.begin() + static_cast<ptrdiff_t>(n));
        line.point_colors.clear();
        if (style == 2) {
          for (size_t i = 0; i < n; ++i) line.point_colors.push_back(Hex(0x40b0ff, 0.12f + 0.8f * float(i % 500) / 500));
        }
        ASSERT_EQ(growing.Simplified(line, kSimplifyTolerancePx), Simplified(line, kSimplifyTolerancePx))
            << "style " << style << ", " << n << " points";
        ++calls;
      }
      // each point walked once, but the first of each call's (walked again from the state before it)
      EXPECT_LE(growing.points_walked(), points.size() + calls) << "style " << style;
      // a point moved behind the end, a style changed, a NaN point: the same line as Simplified's
      line.points[n / 2].y() += 0.5f;
      EXPECT_EQ(growing.Simplified(line, kSimplifyTolerancePx), Simplified(line, kSimplifyTolerancePx));
      line.width_px = 3.0f;
      EXPECT_EQ(growing.Simplified(line, kSimplifyTolerancePx), Simplified(line, kSimplifyTolerancePx));
      EXPECT_EQ(growing.Simplified(line, 0.5f), Simplified(line, 0.5f));
      line.points.emplace_back(std::nanf(""), 1.0f);
      if (style == 2) line.point_colors.push_back(Hex(0x40b0ff));
      const Polyline lost = growing.Simplified(line, kSimplifyTolerancePx);
      EXPECT_EQ(lost.points.size(), line.points.size());
      EXPECT_FALSE(lost.once);
      line.points.back() = {1.0f, 1.0f};
      line.points.emplace_back(2.0f, 2.0f);
      if (style == 2) line.point_colors.push_back(Hex(0x40b0ff));
      EXPECT_EQ(growing.Simplified(line, kSimplifyTolerancePx), Simplified(line, kSimplifyTolerancePx));
    }
  }
}

}  // namespace
}  // namespace aeroform::draw
