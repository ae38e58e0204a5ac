#pragma once
// 8-bit RGB images: PNG encoding and decoding (libpng), and comparison for snapshot tests.
#include <cstdint>
#include <string>
#include <vector>

namespace aeroform::image {

/// An 8-bit RGB image, top row first.
struct Rgb8 {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;  // 3·width·height
};

/// PNG encoding settings; level 1 with no filter is several times faster than libpng's defaults.
struct PngOptions {
  int compression_level = 1;  // zlib 0..9
  bool filter = false;        // false: PNG_FILTER_NONE; true: libpng's adaptive filters
};

/// The image as PNG bytes; throws std::runtime_error if libpng fails.
std::vector<uint8_t> EncodePng(const Rgb8& image, const PngOptions& options = {});

/// Reads a PNG file (any bit depth and colour type, converted to RGB8); throws std::runtime_error
/// naming the file when it cannot be read or is not a PNG.
Rgb8 ReadPng(const std::string& path);

/// How two images differ.
struct Difference {
  bool same_size = false;
  int max_channel = 0;           // largest per-channel difference, 0..255
  double mean_channel = 0.0;     // mean over all channels
  double differing_fraction = 0; // share of pixels with any channel differing by more than the tolerance
  Rgb8 diff;                     // differing pixels in red over a dimmed grey copy of `a`
};

/// Compares two images; a pixel differs when any channel differs by more than `tolerance`.
Difference Compare(const Rgb8& a, const Rgb8& b, int tolerance);

}  // namespace aeroform::image
