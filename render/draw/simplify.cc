#include "render/draw/simplify.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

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

// Simplified()'s walk along a line's points, kept between calls by GrowingSimplifier: the state
// after every point but the last, which alone is walked as the last (its colour ends no run).
struct GrowingSimplifier::Walk {
  // where the walk stands: the points kept and the run from the last of them
  struct Cursor {
    Polyline out;
    size_t anchor = 0;
    Run run;
    Eigen::Vector2d last{0, 0};
    double phase_left = 0.0;
  };
  // what the walk is for: the line's style, and with `keeps` every point walked (all of the
  // line's but its last), which are read from `source`: `line`, or for one call the caller's
  Polyline line;
  bool keeps;
  const Polyline* source;
  float tolerance_px = 0.0f, color_tolerance = 0.0f;
  size_t next = 1;  // the points walked
  Cursor at;

  Walk(const Walk&) = delete;  // `source` may point at its own `line`
  Walk& operator=(const Walk&) = delete;
  Walk(const Polyline& from, float tolerance, float colour_tolerance, bool keep_points)
      : line{{from.points[0]}, from.width_px, from.color, {}, from.dash_on_px, from.dash_off_px, false, false},
        keeps(keep_points),
        source(keep_points ? &line : &from),
        tolerance_px(tolerance),
        color_tolerance(colour_tolerance) {
    if (!from.point_colors.empty()) line.point_colors.push_back(from.point_colors[0]);
    at.out = {{}, from.width_px, from.color, {}, from.dash_on_px, from.dash_off_px, false, true};
    at.run = Run{from.points[0].cast<double>()};
    at.last = from.points[0].cast<double>();
    at.phase_left = 0.5 * tolerance;
    Keep(at, 0);
  }
  bool dashed() const { return line.dash_on_px > 0.0f; }
  bool colors() const { return !line.point_colors.empty(); }
  size_t walked() const { return next; }
  void Keep(Cursor& c, size_t i) const {
    c.out.points.push_back(source->points[i]);
    if (colors()) c.out.point_colors.push_back(source->point_colors[i]);
  }
  // walks point i, at `point` with `colour` (null: the line's last, whose colour ends no run)
  void Step(Cursor& c, size_t i, const Vec2& point, const Color* colour) const {
    const Eigen::Vector2d p = point.cast<double>();
    const double step = dashed() ? (p - c.last).norm() : 0.0;
    Eigen::Vector2d v = p - c.run.anchor;
    double d2 = v.squaredNorm();
    if (!c.run.Allows(v, d2) || (dashed() && c.run.Slack(step, std::sqrt(d2)) > c.phase_left)) {
      // the run ends at the point before, which it allowed (the first point of a run is always allowed)
      if (dashed()) c.phase_left -= c.run.Slack(0.0, (c.last - c.run.anchor).norm());
      c.anchor = i - 1;
      Keep(c, c.anchor);
      c.run = Run{c.last};
      v = p - c.last, d2 = v.squaredNorm();
    }
    c.run.Pass(v, d2, step, tolerance_px);
    if (colour && !Near(*colour, source->point_colors[c.anchor], color_tolerance)) {
      // too different a colour to be dropped: it ends the run
      if (dashed()) c.phase_left -= c.run.Slack(0.0, std::sqrt(d2));
      c.anchor = i;
      Keep(c, c.anchor);
      c.run = Run{p};
    }
    c.last = p;
  }
  // walks `from`'s points after those walked, all but its last
  void Extend(const Polyline& from) {
    const size_t n = from.points.size();
    for (; next + 1 < n; ++next) {
      if (keeps) {
        line.points.push_back(from.points[next]);
        if (colors()) line.point_colors.push_back(from.point_colors[next]);
      }
      Step(at, next, from.points[next], colors() ? &from.point_colors[next] : nullptr);
    }
  }
  // the result for `from`, all of whose points but the last have been walked
  Polyline Finish(const Polyline& from) const {
    const size_t n = from.points.size();
    Cursor end = at;
    Step(end, n - 1, from.points[n - 1], nullptr);
    if (end.anchor != n - 1) {
      end.out.points.push_back(from.points[n - 1]);
      if (colors()) end.out.point_colors.push_back(from.point_colors[n - 1]);
    }
    return std::move(end.out);
  }
  // whether `from` is the line walked with points added, in the same style and tolerances
  bool Continues(const Polyline& from, float tolerance, float colour_tolerance) const {
    const size_t m = walked();
    const auto begins_with = [m](const auto& longer, const auto& walked_values) {
      return longer.size() > m && std::memcmp(longer.data(), walked_values.data(), m * sizeof(walked_values[0])) == 0;
    };
    return tolerance == tolerance_px && colour_tolerance == color_tolerance && from.width_px == line.width_px &&
           from.color == line.color && from.dash_on_px == line.dash_on_px && from.dash_off_px == line.dash_off_px &&
           !from.closed && from.point_colors.empty() == !colors() && begins_with(from.points, line.points) &&
           (!colors() || begins_with(from.point_colors, line.point_colors));
  }
};

namespace {

// The lines Simplified() returns without walking them: closed, of mismatched colours, with a
// point not finite (as they are), or too short or at tolerance 0 (drawn once a pixel).
enum class Unwalked { kNo, kAsIs, kOnce };
Unwalked UnwalkedOf(const Polyline& line, float tolerance_px, size_t from) {
  const size_t n = line.points.size();
  if (line.closed || (!line.point_colors.empty() && line.point_colors.size() != n)) return Unwalked::kAsIs;
  for (size_t i = from; i < n; ++i) {
    if (!std::isfinite(line.points[i].x()) || !std::isfinite(line.points[i].y())) return Unwalked::kAsIs;
  }
  if (n < 3 || !(tolerance_px > 0.0f)) return Unwalked::kOnce;
  return Unwalked::kNo;
}

// A line Simplified() does not walk, as it comes back
Polyline AsIs(Polyline line, Unwalked how) {
  line.once = line.once || how == Unwalked::kOnce;
  return line;
}

}  // namespace

Polyline GrowingSimplifier::WalkedOnce(const Polyline& line, float tolerance_px, float color_tolerance) {
  Walk walk(line, tolerance_px, color_tolerance, false);
  walk.Extend(line);
  return walk.Finish(line);
}

Polyline Simplified(const Polyline& line, float tolerance_px, float color_tolerance) {
  const Unwalked how = UnwalkedOf(line, tolerance_px, 0);
  if (how != Unwalked::kNo) return AsIs(line, how);
  return GrowingSimplifier::WalkedOnce(line, tolerance_px, color_tolerance);
}

Polyline Simplified(Polyline&& line, float tolerance_px, float color_tolerance) {
  const Unwalked how = UnwalkedOf(line, tolerance_px, 0);
  if (how != Unwalked::kNo) return AsIs(std::move(line), how);
  return GrowingSimplifier::WalkedOnce(line, tolerance_px, color_tolerance);
}

GrowingSimplifier::GrowingSimplifier() = default;
GrowingSimplifier::~GrowingSimplifier() = default;
GrowingSimplifier::GrowingSimplifier(GrowingSimplifier&&) noexcept = default;
GrowingSimplifier& GrowingSimplifier::operator=(GrowingSimplifier&&) noexcept = default;

Polyline GrowingSimplifier::Simplified(const Polyline& line, float tolerance_px, float color_tolerance) {
  const bool goes_on = walk_ && walk_->Continues(line, tolerance_px, color_tolerance);
  // the points walked before are finite (or there would be no walk)
  if (const Unwalked how = UnwalkedOf(line, tolerance_px, goes_on ? walk_->walked() : 0); how != Unwalked::kNo) {
    walk_.reset();
    return AsIs(line, how);
  }
  if (!goes_on) walk_ = std::make_unique<Walk>(line, tolerance_px, color_tolerance, true);
  points_walked_ += line.points.size() - walk_->walked();
  walk_->Extend(line);
  return walk_->Finish(line);
}

}  // namespace aeroform::draw
