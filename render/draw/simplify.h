#pragma once
// A line reduced to the points a pixel grid can tell apart, before it is drawn.
#include <memory>

#include "render/draw/draw_list.h"

namespace aeroform::draw {

/// The points of an open line that matter at `tolerance_px`: every point of the result lies within
/// `tolerance_px` of the line and every point of the line within `tolerance_px` of the result
/// (their Hausdorff distance), and every dropped point's colour within `color_tolerance` per
/// channel of the kept point before it. The points kept are the line's own, and appending points
/// to the line changes only the result's last point and what follows it. A dashed line's dashes
/// lie along the points: its chords are at most half `tolerance_px` shorter, over the whole line,
/// than the points they stand for (a straight run of samples goes; a curve keeps most of its
/// points). Open lines come back drawn once a pixel (Polyline::once), with every point when the
/// tolerance is 0; closed lines, and lines with a point that is not finite, come back as they are.
Polyline Simplified(const Polyline& line, float tolerance_px, float color_tolerance = 1.0f / 255.0f);
/// The same, taking the line's points when it comes back as it is or with every point.
Polyline Simplified(Polyline&& line, float tolerance_px, float color_tolerance = 1.0f / 255.0f);

/// Simplified() of a line drawn again with points added at its end (a plot's series as the run
/// goes on): when the line begins with the points of the last call, it goes on from where that
/// call stopped instead of walking them again; otherwise it starts over. The result is
/// Simplified()'s, to the bit.
class GrowingSimplifier {
 public:
  GrowingSimplifier();
  ~GrowingSimplifier();
  GrowingSimplifier(GrowingSimplifier&&) noexcept;
  GrowingSimplifier& operator=(GrowingSimplifier&&) noexcept;

  Polyline Simplified(const Polyline& line, float tolerance_px, float color_tolerance = 1.0f / 255.0f);
  /// Points walked again since construction (a test's and a benchmark's count).
  size_t points_walked() const { return points_walked_; }

 private:
  friend Polyline draw::Simplified(const Polyline&, float, float);
  friend Polyline draw::Simplified(Polyline&&, float, float);
  struct Walk;  // Simplified()'s state between two points
  // Simplified()'s walk of a line that needs one, from its first point to its last
  static Polyline WalkedOnce(const Polyline& line, float tolerance_px, float color_tolerance);
  std::unique_ptr<Walk> walk_;
  size_t points_walked_ = 0;
};

/// The tolerance frames are reduced with: a line's coverage moves by at most this at any pixel
/// when the renderer draws it once a pixel (render/gl/renderer.h), under the snapshot comparison's
/// slack for edges (docs/snapshots.md).
inline constexpr float kSimplifyTolerancePx = 1.0f / 32.0f;

}  // namespace aeroform::draw
