// The snapshot comparison on images whose answer is known by construction: which pixels count,
// which are edges, how clusters are measured, and when frames agree.
#include "render/image/compare.h"

#include <gtest/gtest.h>

namespace aeroform::image {
namespace {

Rgb8 Flat(int w, int h, uint8_t level) { return {w, h, std::vector<uint8_t>(static_cast<size_t>(3 * w * h), level)}; }

void Set(Rgb8& img, int x, int y, uint8_t level) {
  for (int c = 0; c < 3; ++c) img.pixels[3 * (static_cast<size_t>(y) * img.width + x) + c] = level;
}

// A dark field with a bright block (x ≥ 24) and a one-pixel anti-aliased column at x = 23
// between them, and a bright one-pixel horizontal line at y = 8 from x = 2 to 21.
Rgb8 Scene() {
  Rgb8 img = Flat(40, 20, 20);
  for (int y = 0; y < 20; ++y) {
    Set(img, 23, y, 120);
    for (int x = 24; x < 40; ++x) Set(img, x, y, 220);
  }
  for (int x = 2; x < 22; ++x) Set(img, x, 8, 200);
  return img;
}

TEST(CompareImages, IdenticalImagesAgreeEvenExactly) {
  const Rgb8 a = Scene();
  for (const CompareOptions& o : {CompareOptions{}, CompareOptions::Exact()}) {
    const Comparison c = CompareImages(a, a, o);
    EXPECT_TRUE(c.agree);
    EXPECT_EQ(c.counted_px, 0);
    EXPECT_EQ(c.max_channel, 0);
  }
}

TEST(CompareImages, ExactCountsOneLevelOnOneChannel) {
  const Rgb8 a = Scene();
  Rgb8 b = a;
  b.pixels[3 * 45 + 1] += 1;
  const Comparison c = CompareImages(a, b, CompareOptions::Exact());
  EXPECT_FALSE(c.agree);
  EXPECT_EQ(c.counted_px, 1);
  EXPECT_EQ(c.largest_cluster_px, 1);
  EXPECT_EQ(c.max_channel, 1);
  EXPECT_TRUE(CompareImages(a, b).agree);  // within the default tolerance
}

TEST(CompareImages, NoiseWithinTheToleranceIsTheSameAndBeyondItCounts) {
  const Rgb8 a = Flat(30, 30, 100);
  Rgb8 within = a, beyond = a;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    const int sign = (i * 7919) % 3 == 0 ? -1 : 1;
    within.pixels[i] = static_cast<uint8_t>(100 + 2 * sign);
    beyond.pixels[i] = static_cast<uint8_t>(100 + 3 * sign);
  }
  EXPECT_EQ(CompareImages(a, within).counted_px, 0);
  const Comparison c = CompareImages(a, beyond);
  EXPECT_EQ(c.counted_px, 900);  // flat: no pixel is an edge
  EXPECT_EQ(c.largest_cluster_px, 900);
  EXPECT_FALSE(c.agree);
}

TEST(CompareImages, NearAnEdgeMeansContrastInTheThreeByThreeBlock) {
  const Rgb8 a = Scene();
  EXPECT_TRUE(IsNearEdge(a, 23, 5, 8));   // the blend, 120 between 20 and 220
  EXPECT_TRUE(IsNearEdge(a, 22, 5, 8));   // the dark side beside it
  EXPECT_TRUE(IsNearEdge(a, 10, 7, 8));   // the row above the thin line
  EXPECT_TRUE(IsNearEdge(a, 10, 8, 8));   // the line itself
  EXPECT_FALSE(IsNearEdge(a, 10, 3, 8));  // flat field
  EXPECT_FALSE(IsNearEdge(a, 30, 5, 8));  // inside the bright block
  Rgb8 faint = Flat(5, 5, 50);
  Set(faint, 2, 2, 58);
  EXPECT_FALSE(IsNearEdge(faint, 2, 2, 8));  // 8 levels are not more than 8
  Set(faint, 2, 2, 59);
  EXPECT_TRUE(IsNearEdge(faint, 1, 1, 8));
}

TEST(CompareImages, AnEdgeThatShiftsItsBlendBySixteenLevelsIsIgnored) {
  const Rgb8 a = Scene();
  Rgb8 b = a;
  for (int y = 0; y < 20; ++y) Set(b, 23, y, y % 2 ? 136 : 104);  // ±16 along the whole edge
  const Comparison c = CompareImages(a, b);
  EXPECT_EQ(c.counted_px, 0);
  EXPECT_EQ(c.edge_px, 20);
  EXPECT_TRUE(c.agree);
  EXPECT_FALSE(CompareImages(a, b, CompareOptions::Exact()).agree);
  for (int y = 0; y < 20; ++y) Set(b, 23, y, 137);  // 17 levels: beyond the slack
  EXPECT_EQ(CompareImages(a, b).counted_px, 20);
}

TEST(CompareImages, ASmallChangeInAFlatAreaCounts) {
  const Rgb8 a = Scene();
  Rgb8 b = a;
  for (int y = 12; y < 15; ++y) {
    for (int x = 5; x < 8; ++x) Set(b, x, y, 25);  // 5 levels on a 3x3 patch of the dark field
  }
  const Comparison c = CompareImages(a, b);
  EXPECT_EQ(c.counted_px, 9);
  EXPECT_EQ(c.largest_cluster_px, 9);
  EXPECT_FALSE(c.agree);
}

TEST(CompareImages, ABlendThatBecomesASideCountsBeyondTheSlack) {
  const Rgb8 a = Scene();
  Rgb8 small = a, large = a;
  for (int y = 0; y < 20; ++y) {
    Set(small, 23, y, 104);  // 16 levels beside an edge: rounding
    Set(large, 23, y, 20);   // the edge moved a pixel: the column is the dark side now
  }
  EXPECT_TRUE(CompareImages(a, small).agree);
  const Comparison c = CompareImages(a, large);
  EXPECT_EQ(c.counted_px, 20);
  EXPECT_EQ(c.largest_cluster_px, 20);
  EXPECT_EQ(c.cluster_x, 23);
  EXPECT_EQ(c.cluster_w, 1);
  EXPECT_EQ(c.cluster_h, 20);
  EXPECT_FALSE(c.agree);
}

TEST(CompareImages, AnErasedPieceOfThinLineCounts) {
  const Rgb8 a = Scene();
  Rgb8 b = a;
  for (int x = 8; x < 13; ++x) Set(b, x, 8, 20);
  const Comparison c = CompareImages(a, b);
  EXPECT_EQ(c.counted_px, 5);
  EXPECT_EQ(c.largest_cluster_px, 5);
  EXPECT_FALSE(c.agree);  // more than 4 touching pixels
}

TEST(CompareImages, ClustersAreEightConnectedAndTheLargestDecides) {
  const Rgb8 a = Flat(40, 40, 50);
  Rgb8 b = a;
  // a diagonal of 4 (touching at corners), and 3 pixels elsewhere, each alone
  for (int i = 0; i < 4; ++i) Set(b, 5 + i, 5 + i, 150);
  Set(b, 30, 30, 150), Set(b, 30, 2, 150), Set(b, 2, 30, 150);
  CompareOptions loose;
  loose.max_fraction = 1.0;
  Comparison c = CompareImages(a, b, loose);
  EXPECT_EQ(c.counted_px, 7);
  EXPECT_EQ(c.largest_cluster_px, 4);
  EXPECT_EQ(c.cluster_x, 5);
  EXPECT_EQ(c.cluster_w, 4);
  EXPECT_EQ(c.cluster_h, 4);
  EXPECT_TRUE(c.agree);
  Set(b, 9, 9, 150);  // the diagonal grows to 5
  c = CompareImages(a, b, loose);
  EXPECT_EQ(c.largest_cluster_px, 5);
  EXPECT_FALSE(c.agree);
}

TEST(CompareImages, ManyScatteredPixelsFailOnTheirShare) {
  const Rgb8 a = Flat(100, 100, 50);
  Rgb8 b = a;
  for (int y = 0; y < 100; y += 10) Set(b, 3, y, 150), Set(b, 60, y, 150);  // 20 of 10,000 pixels, each alone
  const Comparison c = CompareImages(a, b);
  EXPECT_EQ(c.largest_cluster_px, 1);
  EXPECT_DOUBLE_EQ(c.counted_fraction(), 0.002);
  EXPECT_FALSE(c.agree);  // above 0.1 %
  CompareOptions half = {};
  half.max_fraction = 0.002;
  EXPECT_TRUE(CompareImages(a, b, half).agree);
}

TEST(CompareImages, DifferentSizesNeverAgree) {
  const Comparison c = CompareImages(Flat(10, 10, 0), Flat(10, 11, 0));
  EXPECT_FALSE(c.same_size);
  EXPECT_FALSE(c.agree);
}

TEST(DiffImage, MarksCountedPixelsRedAndIgnoredEdgesAmber) {
  const Rgb8 a = Scene();
  Rgb8 b = a;
  Set(b, 23, 4, 130);  // an edge pixel 10 levels brighter, ignored
  Set(b, 10, 8, 20);   // a line pixel erased, counted
  const Rgb8 d = DiffImage(a, CompareImages(a, b));
  auto pixel = [&](int x, int y) {
    const size_t i = 3 * (static_cast<size_t>(y) * d.width + x);
    return std::array<int, 3>{d.pixels[i], d.pixels[i + 1], d.pixels[i + 2]};
  };
  EXPECT_EQ(pixel(10, 8), (std::array<int, 3>{255, 40, 40}));
  EXPECT_EQ(pixel(23, 4), (std::array<int, 3>{255, 190, 0}));
  EXPECT_EQ(pixel(30, 4), (std::array<int, 3>{73, 73, 73}));  // 3·220/9: dimmed grey
  EXPECT_EQ(pixel(0, 0), (std::array<int, 3>{6, 6, 6}));
}

}  // namespace
}  // namespace aeroform::image
