#pragma once
// Snapshot comparison: tells a renderer's rounding at anti-aliased edges from a change a person
// would see. What is ignored, what is caught and the measurements behind the defaults:
// docs/snapshots.md.
#include <cstdint>
#include <utility>
#include <vector>

#include "render/image/image.h"

namespace aeroform::image {

/// When two frames agree. The defaults are the snapshot-test setting (`aeroform compare`'s).
struct CompareOptions {
  int tolerance = 2;            // levels per channel within which a pixel matches (noise, dither)
  int edge_slack = 16;          // levels a pixel next to an edge may differ by (coverage rounding)
  int edge_contrast = 8;        // an edge: more than this many levels across a pixel's 3x3 block
  int64_t max_cluster_px = 4;   // largest 8-connected group of counted pixels that still agrees
  double max_fraction = 0.001;  // share of counted pixels, over the whole frame, that still agrees

  /// Byte for byte: any difference counts.
  static CompareOptions Exact() { return {0, 0, 0, 0, 0.0}; }
};

/// What the comparison made of one pixel.
enum class PixelVerdict : uint8_t {
  kSame,     // every channel within `tolerance`
  kEdge,     // next to an edge in either image and within `edge_slack`: anti-aliasing, ignored
  kCounted,  // a difference that counts
};

/// How two images differ.
struct Comparison {
  bool same_size = false;
  int width = 0, height = 0;
  int max_channel = 0;           // largest per-channel difference, 0..255
  double mean_channel = 0.0;     // mean over every channel of every pixel
  int64_t counted_px = 0;
  int64_t edge_px = 0;           // differing pixels ignored as anti-aliased edges
  int64_t largest_cluster_px = 0;
  int cluster_x = 0, cluster_y = 0, cluster_w = 0, cluster_h = 0;  // the largest cluster's box
  bool agree = false;
  std::vector<PixelVerdict> verdicts;  // width·height, top row first

  double counted_fraction() const {
    return verdicts.empty() ? 0.0 : static_cast<double>(counted_px) / static_cast<double>(verdicts.size());
  }
};

/// Compares `actual` with `expected` under `options`.
Comparison CompareImages(const Rgb8& expected, const Rgb8& actual, const CompareOptions& options = {});

/// `expected` dimmed to grey, with counted pixels in red and ignored edge pixels in amber.
Rgb8 DiffImage(const Rgb8& expected, const Comparison& comparison);

/// The darkest and brightest level of channel `c` in the 3x3 block around (x, y), clipped to the image.
std::pair<int, int> BlockRange(const Rgb8& image, int x, int y, int c);

/// Whether pixel (x, y) of `image` is next to an edge: in some channel its 3x3 block spans more
/// than `contrast` levels. Anti-aliasing blends only such pixels; flat areas it leaves alone.
bool IsNearEdge(const Rgb8& image, int x, int y, int contrast);

}  // namespace aeroform::image
