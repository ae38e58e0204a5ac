#pragma once
// 8-bit RGB images and their PNG encoding and decoding (libpng); comparison is in compare.h.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace aeroform::image {

/// An 8-bit RGB image, top row first.
struct Rgb8 {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;  // 3·width·height
};

/// An 8-bit RGBA image, top row first, as GL reads a frame back fastest; the alpha is not written.
struct Rgba8 {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;  // 4·width·height
};

/// The image without its alpha.
Rgb8 DropAlpha(const Rgba8& image);

/// PNG encoding settings; level 1 with no filter is several times faster than libpng's defaults.
struct PngOptions {
  int compression_level = 1;  // deflate 0..9 (libdeflate for unfiltered frames, else zlib)
  bool filter = false;        // false: PNG_FILTER_NONE; true: libpng's adaptive filters
};

/// The image as PNG bytes; throws std::runtime_error if libpng fails.
std::vector<uint8_t> EncodePng(const Rgb8& image, const PngOptions& options = {});
/// The same for RGBA pixels, written as RGB: unfiltered, the alpha is dropped while deflating, which
/// costs nothing extra, so frames are read back as RGBA and converted on the encoder's thread.
std::vector<uint8_t> EncodePng(const Rgba8& image, const PngOptions& options = {});

/// Reads a PNG file (any bit depth and colour type, converted to RGB8); throws std::runtime_error
/// naming the file when it cannot be read or is not a PNG.
Rgb8 ReadPng(const std::string& path);

/// A PNG file's width and height from its header alone; throws std::runtime_error as ReadPng.
std::pair<int, int> ReadPngSize(const std::string& path);

}  // namespace aeroform::image
