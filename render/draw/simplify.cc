#include "render/draw/simplify.h"

#include <algorithm>
#include <cmath>

namespace aeroform::draw {
namespace {

bool Near(const Color& a, const Color& b, float tolerance) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance && std::abs(a.b - b.b) <= tolerance &&
         std::abs(a.a - b.a) <= tolerance;
}

// The run of points from an anchor: which ends a chord from the anchor may take so that every
// point passed lies within the tolerance of it. A point passed at distance d > tolerance allows
// the directions within asin(tolerance / d) of its own (a wedge, kept as its two edges' vectors,
// not normalised: only the signs of their products are read; it is under 180°); one nearer allows
// any. An end at least as far as every point passed then keeps each of them within the tolerance
// of the chord.
struct Run {
  Eigen::Vector2d anchor, lo{0, 0}, hi{0, 0};  // the wedge's clockwise and anticlockwise edges
  double farthest2 = 0.0;  // the squared distance of the farthest point passed
  double length = 0.0;     // along the points passed, to the last (dashed lines only)
  bool aimed = false;      // whether a passed point has set the wedge
  bool empty = false;      // no direction is left

  static double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }
  // whether the chord may end at anchor + v, |v|² = d2
  bool Allows(const Eigen::Vector2d& v, double d2) const {
    if (d2 < farthest2) return false;
    if (!aimed) return true;  // every point passed is within the tolerance of the anchor
    return !empty && Cross(lo, v) >= 0.0 && Cross(v, hi) >= 0.0;
  }
  // how much longer the points passed and then `step` more are than the chord of length d
  double Slack(double step, double d) const { return length + step - d; }
  void Pass(const Eigen::Vector2d& v, double d2, double step, double tolerance) {
    length += step;
    farthest2 = std::max(farthest2, d2);
    const double t2 = tolerance * tolerance;
    if (d2 <= t2) return;
    // the point's own direction turned by ∓asin(tolerance / d), times d²: cos·d·v ∓ sin·d·v⊥
    const Eigen::Vector2d side(-v.y(), v.x());
    const double c = std::sqrt(d2 - t2);
    const Eigen::Vector2d new_lo = c * v - tolerance * side, new_hi = c * v + tolerance * side;
    if (!aimed) {
      lo = new_lo, hi = new_hi, aimed = true;
      return;
    }
    if (Cross(lo, new_lo) > 0.0) lo = new_lo;  // the tighter of each edge
    if (Cross(new_hi, hi) > 0.0) hi = new_hi;
    empty = empty || Cross(lo, hi) < 0.0 || lo.dot(hi) < 0.0;
  }
};

}  // namespace

Polyline Simplified(const Polyline& line, float tolerance_px, float color_tolerance) {
  const size_t n = line.points.size();
  const bool colors = !line.point_colors.empty();
  if (line.closed || (colors && line.point_colors.size() != n)) return line;
  for (const Vec2& p : line.points) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return line;
  }
  if (n < 3 || !(tolerance_px > 0.0f)) {
    Polyline out = line;
    out.once = true;
    return out;
  }
  Polyline out{{}, line.width_px, line.color, {}, line.dash_on_px, line.dash_off_px, false, true};
  const double tol = tolerance_px;
  auto keep = [&](size_t i) {
    out.points.push_back(line.points[i]);
    if (colors) out.point_colors.push_back(line.point_colors[i]);
  };
  auto at = [&](size_t i) { return line.points[i].cast<double>().eval(); };
  // dashes are laid along the points drawn: chords shorter than the points they stand for move
  // them on, here by at most half the tolerance over the whole line
  const bool dashed = line.dash_on_px > 0.0f;
  double phase_left = 0.5 * tol;
  size_t anchor = 0;
  Run run{at(0)};
  keep(0);
  Eigen::Vector2d last = at(0);
  for (size_t i = 1; i < n; ++i) {
    const Eigen::Vector2d p = at(i);
    const double step = dashed ? (p - last).norm() : 0.0;
    Eigen::Vector2d v = p - run.anchor;
    double d2 = v.squaredNorm();
    if (!run.Allows(v, d2) || (dashed && run.Slack(step, std::sqrt(d2)) > phase_left)) {
      // the run ends at the point before, which it allowed (the first point of a run is always allowed)
      if (dashed) phase_left -= run.Slack(0.0, (last - run.anchor).norm());
      anchor = i - 1;
      keep(anchor);
      run = Run{last};
      v = p - last, d2 = v.squaredNorm();
    }
    run.Pass(v, d2, step, tol);
    if (colors && !Near(line.point_colors[i], line.point_colors[anchor], color_tolerance) && i + 1 < n) {
      // too different a colour to be dropped: it ends the run
      if (dashed) phase_left -= run.Slack(0.0, std::sqrt(d2));
      anchor = i;
      keep(anchor);
      run = Run{p};
    }
    last = p;
  }
  if (anchor != n - 1) keep(n - 1);
  return out;
}

}  // namespace aeroform::draw
