#include "render/image/compare.h"

#include <algorithm>
#include <cstdlib>

namespace aeroform::image {
namespace {

int Channel(const Rgb8& img, int x, int y, int c) {
  return img.pixels[3 * (static_cast<size_t>(y) * static_cast<size_t>(img.width) + static_cast<size_t>(x)) +
                    static_cast<size_t>(c)];
}

// The largest 8-connected group of counted pixels, and its bounding box.
void FindLargestCluster(Comparison& cmp) {
  const int w = cmp.width, h = cmp.height;
  std::vector<uint8_t> seen(cmp.verdicts.size(), 0);
  std::vector<int64_t> stack;
  for (size_t start = 0; start < cmp.verdicts.size(); ++start) {
    if (cmp.verdicts[start] != PixelVerdict::kCounted || seen[start]) continue;
    int64_t size = 0;
    int x0 = w, y0 = h, x1 = -1, y1 = -1;
    seen[start] = 1;
    stack.assign(1, static_cast<int64_t>(start));
    while (!stack.empty()) {
      const int64_t i = stack.back();
      stack.pop_back();
      ++size;
      const int x = static_cast<int>(i % w), y = static_cast<int>(i / w);
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      for (int ny = std::max(y - 1, 0); ny <= std::min(y + 1, h - 1); ++ny) {
        for (int nx = std::max(x - 1, 0); nx <= std::min(x + 1, w - 1); ++nx) {
          const int64_t j = static_cast<int64_t>(ny) * w + nx;
          if (seen[j] || cmp.verdicts[j] != PixelVerdict::kCounted) continue;
          seen[j] = 1;
          stack.push_back(j);
        }
      }
    }
    if (size > cmp.largest_cluster_px) {
      cmp.largest_cluster_px = size;
      cmp.cluster_x = x0, cmp.cluster_y = y0, cmp.cluster_w = x1 - x0 + 1, cmp.cluster_h = y1 - y0 + 1;
    }
  }
}

}  // namespace

std::pair<int, int> BlockRange(const Rgb8& img, int x, int y, int c) {
  int lo = 255, hi = 0;
  for (int ny = std::max(y - 1, 0); ny <= std::min(y + 1, img.height - 1); ++ny) {
    for (int nx = std::max(x - 1, 0); nx <= std::min(x + 1, img.width - 1); ++nx) {
      const int v = Channel(img, nx, ny, c);
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
  }
  return {lo, hi};
}

bool IsNearEdge(const Rgb8& img, int x, int y, int contrast) {
  for (int c = 0; c < 3; ++c) {
    const auto [lo, hi] = BlockRange(img, x, y, c);
    if (hi - lo > contrast) return true;
  }
  return false;
}

Comparison CompareImages(const Rgb8& a, const Rgb8& b, const CompareOptions& options) {
  Comparison cmp;
  cmp.same_size = a.width == b.width && a.height == b.height && a.pixels.size() == b.pixels.size();
  if (!cmp.same_size) return cmp;
  cmp.width = a.width;
  cmp.height = a.height;
  const size_t n = static_cast<size_t>(a.width) * static_cast<size_t>(a.height);
  cmp.verdicts.assign(n, PixelVerdict::kSame);
  double sum = 0.0;
  for (size_t i = 0; i < n; ++i) {
    int worst = 0;
    for (size_t c = 0; c < 3; ++c) {
      const int delta = std::abs(int(a.pixels[3 * i + c]) - int(b.pixels[3 * i + c]));
      worst = std::max(worst, delta);
      sum += delta;
    }
    cmp.max_channel = std::max(cmp.max_channel, worst);
    if (worst <= options.tolerance) continue;
    PixelVerdict verdict = PixelVerdict::kCounted;
    if (worst <= options.edge_slack) {
      // a small change beside an edge is a blend rounded differently; in a flat area, or larger
      // than the slack anywhere, it is drawn content that changed
      const int x = static_cast<int>(i % static_cast<size_t>(a.width)), y = static_cast<int>(i / static_cast<size_t>(a.width));
      if (IsNearEdge(a, x, y, options.edge_contrast) || IsNearEdge(b, x, y, options.edge_contrast)) {
        verdict = PixelVerdict::kEdge;
      }
    }
    cmp.verdicts[i] = verdict;
    ++(verdict == PixelVerdict::kCounted ? cmp.counted_px : cmp.edge_px);
  }
  cmp.mean_channel = n ? sum / static_cast<double>(3 * n) : 0.0;
  FindLargestCluster(cmp);
  cmp.agree = cmp.largest_cluster_px <= options.max_cluster_px && cmp.counted_fraction() <= options.max_fraction;
  return cmp;
}

Rgb8 DiffImage(const Rgb8& a, const Comparison& cmp) {
  Rgb8 out{cmp.width, cmp.height, std::vector<uint8_t>(3 * cmp.verdicts.size())};
  for (size_t i = 0; i < cmp.verdicts.size(); ++i) {
    uint8_t* p = &out.pixels[3 * i];
    switch (cmp.verdicts[i]) {
      case PixelVerdict::kCounted:
        p[0] = 255, p[1] = 40, p[2] = 40;
        break;
      case PixelVerdict::kEdge:
        p[0] = 255, p[1] = 190, p[2] = 0;
        break;
      case PixelVerdict::kSame:
        p[0] = p[1] = p[2] = static_cast<uint8_t>((a.pixels[3 * i] + a.pixels[3 * i + 1] + a.pixels[3 * i + 2]) / 9);
        break;
    }
  }
  return out;
}

}  // namespace aeroform::image
