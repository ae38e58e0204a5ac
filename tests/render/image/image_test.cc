// PNG encoding round trip.
#include "render/image/image.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace aeroform::image {
namespace {

Rgb8 Pattern(int w, int h) {
  Rgb8 img{w, h, std::vector<uint8_t>(static_cast<size_t>(3 * w * h))};
  for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = static_cast<uint8_t>((i * 37) % 251);
  return img;
}

// A frame-like image: flat panels, a gradient, and noise where text and lines would be.
Rgb8 Dashboard(int w, int h) {
  Rgb8 img{w, h, std::vector<uint8_t>(static_cast<size_t>(3 * w * h), 20)};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uint8_t* p = &img.pixels[3 * (static_cast<size_t>(y) * w + x)];
      if (x > w / 2) p[0] = static_cast<uint8_t>(255 * y / h);
      if ((x * 7 + y * 13) % 17 == 0) p[1] = static_cast<uint8_t>((x * y) % 256);
    }
  }
  return img;
}

// The image with an alpha that varies (frames are read back as RGBA; the alpha is not written).
Rgba8 WithAlpha(const Rgb8& img) {
  Rgba8 out{img.width, img.height, {}};
  for (size_t i = 0; i < img.pixels.size(); i += 3) {
    out.pixels.insert(out.pixels.end(), {img.pixels[i], img.pixels[i + 1], img.pixels[i + 2], static_cast<uint8_t>(i % 253)});
  }
  return out;
}

uint32_t BigEndian(const uint8_t* p) { return uint32_t{p[0]} << 24 | uint32_t{p[1]} << 16 | uint32_t{p[2]} << 8 | p[3]; }

TEST(Png, RoundTripsExactlyAtEveryLevel) {
  // per process: ctest -j runs tests side by side, and two test runs may share a machine
  const auto path = std::filesystem::temp_directory_path() / ("aeroform_png_test_" + std::to_string(getpid()) + ".png");
  for (const Rgb8& img : {Pattern(37, 23), Pattern(1, 1), Dashboard(640, 360)}) {
    const Rgba8 rgba = WithAlpha(img);
    EXPECT_EQ(DropAlpha(rgba).pixels, img.pixels);
    for (int level = 0; level <= 9; ++level) {
      for (const bool filter : {false, true}) {
        for (const bool from_rgba : {false, true}) {
          const std::vector<uint8_t> bytes =
              from_rgba ? EncodePng(rgba, PngOptions{level, filter}) : EncodePng(img, PngOptions{level, filter});
          std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                                      static_cast<std::streamsize>(bytes.size()));
          const Rgb8 back = ReadPng(path.string());
          EXPECT_EQ(back.width, img.width);
          EXPECT_EQ(back.height, img.height);
          EXPECT_EQ(back.pixels, img.pixels)
              << "level " << level << (filter ? ", filtered" : "") << (from_rgba ? ", from RGBA" : "");
        }
      }
    }
  }
  std::filesystem::remove(path);
  EXPECT_THROW(ReadPng("/nonexistent.png"), std::runtime_error);
  EXPECT_THROW(EncodePng(Pattern(2, 2), PngOptions{10, false}), std::runtime_error);
  EXPECT_THROW(EncodePng(Pattern(2, 2), PngOptions{-1, false}), std::runtime_error);
  EXPECT_THROW(EncodePng(Rgba8{2, 2, std::vector<uint8_t>(12)}, PngOptions{}), std::runtime_error);  // RGB bytes
}

// The unfiltered frames' data is deflated by libdeflate and framed by libpng: checked here with
// zlib, which libpng's reader also uses, so by a second inflater as well: the chunks are IHDR, one
// IDAT and IEND, and the IDAT inflates to the rows, each after a 0 (no filter).
TEST(Png, AnUnfilteredFrameIsOneIdatOfTheRowsAfterFilterByteZero) {
  const Rgb8 img = Dashboard(320, 180);
  const std::vector<uint8_t> png = EncodePng(WithAlpha(img), PngOptions{1, false});
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(std::vector<uint8_t>(png.begin(), png.begin() + 8),
            (std::vector<uint8_t>{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'}));
  std::vector<std::string> names;
  std::vector<uint8_t> idat;
  for (size_t at = 8; at + 12 <= png.size();) {
    const uint32_t length = BigEndian(&png[at]);
    ASSERT_LE(at + 12 + length, png.size());
    const std::string name(reinterpret_cast<const char*>(&png[at + 4]), 4);
    names.push_back(name);
    const uLong crc = crc32(crc32(0, &png[at + 4], 4), &png[at + 8], length);
    EXPECT_EQ(BigEndian(&png[at + 8 + length]), crc) << name;
    if (name == "IDAT") idat.insert(idat.end(), &png[at + 8], &png[at + 8] + length);
    at += 12 + length;
  }
  EXPECT_EQ(names, (std::vector<std::string>{"IHDR", "IDAT", "IEND"}));
  const size_t stride = 3 * static_cast<size_t>(img.width);
  std::vector<uint8_t> rows((stride + 1) * static_cast<size_t>(img.height) + 1);
  uLongf size = rows.size();
  ASSERT_EQ(uncompress(rows.data(), &size, idat.data(), idat.size()), Z_OK);
  ASSERT_EQ(size, rows.size() - 1);
  for (size_t y = 0; y < static_cast<size_t>(img.height); ++y) {
    EXPECT_EQ(rows[y * (stride + 1)], 0) << "row " << y;
    EXPECT_TRUE(std::equal(img.pixels.begin() + static_cast<std::ptrdiff_t>(y * stride),
                           img.pixels.begin() + static_cast<std::ptrdiff_t>((y + 1) * stride),
                           rows.begin() + static_cast<std::ptrdiff_t>(y * (stride + 1) + 1)))
        << "row " << y;
  }
}

}  // namespace
}  // namespace aeroform::image
