#include "render/image/image.h"

#include <libdeflate.h>
#include <png.h>

#include <algorithm>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace aeroform::image {
namespace {

void AppendBytes(png_structp png, png_bytep data, png_size_t size) {
  auto* out = static_cast<std::vector<uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + size);
}

void NoFlush(png_structp) {}

void Warn(png_structp, png_const_charp) {}

// libpng writes the chunks around the image data (signature, IHDR, IEND and every CRC). The image
// data, one zlib stream, is `idat` when given, else libpng filters and deflates the RGB `rows` itself.
std::vector<uint8_t> WritePng(int width, int height, const uint8_t* rows, const PngOptions& options,
                              const std::vector<uint8_t>* idat) {
  std::vector<uint8_t> out;
  out.reserve(idat != nullptr ? idat->size() + 128 : 3 * static_cast<size_t>(width) * static_cast<size_t>(height) / 2);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, Warn);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("libpng: out of memory");
  }
  // libpng reports errors by longjmp; nothing with a destructor lives between here and there
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("libpng could not encode a frame");
  }
  png_set_write_fn(png, &out, AppendBytes, NoFlush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, options.compression_level);
  png_set_filter(png, 0, options.filter ? PNG_ALL_FILTERS : PNG_FILTER_NONE);
  png_write_info(png, info);
  if (idat != nullptr) {
    png_write_chunk(png, reinterpret_cast<png_const_bytep>("IDAT"), idat->data(), idat->size());
    png_write_chunk(png, reinterpret_cast<png_const_bytep>("IEND"), nullptr, 0);
  } else {
    const size_t stride = 3 * static_cast<size_t>(width);
    for (int y = 0; y < height; ++y) png_write_row(png, const_cast<png_bytep>(rows + static_cast<size_t>(y) * stride));
    png_write_end(png, nullptr);
  }
  png_destroy_write_struct(&png, &info);
  return out;
}

// `n` pixels of `channels` bytes (3 or 4) as RGB: for RGBA, four bytes a pixel, each alpha
// overwritten by the next pixel (one load and store a pixel), the last pixel three.
void CopyRgb(const uint8_t* from, int channels, size_t n, uint8_t* to) {
  if (channels == 3) {
    std::memcpy(to, from, 3 * n);
    return;
  }
  if (n == 0) return;
  for (size_t x = 0; x + 1 < n; ++x) std::memcpy(to + 3 * x, from + 4 * x, 4);
  std::memcpy(to + 3 * (n - 1), from + 4 * (n - 1), 3);
}

// A thread's libdeflate compressor and buffers, kept between frames: allocating them costs more
// than a small frame's compression.
struct Deflater {
  int level = -1;
  libdeflate_compressor* compressor = nullptr;
  std::vector<uint8_t> rows, compressed;
  ~Deflater() { libdeflate_free_compressor(compressor); }
};

// The rows of `channels`-byte pixels as RGB, PNG's filter byte (0, none) before each, as one zlib
// stream. libdeflate's level 1 takes 0.6-0.8x zlib's time for 10 % smaller frames
// (docs/performance.md, "Encoding and reading back").
const std::vector<uint8_t>* DeflateUnfiltered(int width, int height, int channels, const uint8_t* pixels,
                                              int level) {
  thread_local Deflater d;
  if (d.level != level) {
    libdeflate_free_compressor(d.compressor);
    d.compressor = libdeflate_alloc_compressor(level);
    d.level = d.compressor != nullptr ? level : -1;
    if (d.compressor == nullptr) throw std::runtime_error("libdeflate: out of memory");
  }
  const size_t w = static_cast<size_t>(width), stride = 3 * w;
  d.rows.resize((stride + 1) * static_cast<size_t>(height));
  for (size_t y = 0; y < static_cast<size_t>(height); ++y) {
    uint8_t* row = &d.rows[y * (stride + 1)];
    row[0] = 0;
    CopyRgb(pixels + y * w * static_cast<size_t>(channels), channels, w, row + 1);
  }
  d.compressed.resize(libdeflate_zlib_compress_bound(d.compressor, d.rows.size()));
  const size_t n = libdeflate_zlib_compress(d.compressor, d.rows.data(), d.rows.size(), d.compressed.data(),
                                            d.compressed.size());
  if (n == 0) throw std::runtime_error("libdeflate could not compress a frame");
  d.compressed.resize(n);
  return &d.compressed;
}

template <typename Image>
void CheckForPng(const Image& img, int channels, const PngOptions& options) {
  const size_t bytes = static_cast<size_t>(channels) * static_cast<size_t>(std::max(img.width, 0)) *
                       static_cast<size_t>(std::max(img.height, 0));
  if (img.width <= 0 || img.height <= 0 || img.pixels.size() != bytes) {
    throw std::runtime_error("a " + std::to_string(img.width) + "x" + std::to_string(img.height) + " frame needs " +
                             std::to_string(bytes) + (channels == 3 ? " bytes of RGB, got " : " bytes of RGBA, got ") +
                             std::to_string(img.pixels.size()));
  }
  if (options.compression_level < 0 || options.compression_level > 9) {
    throw std::runtime_error("a PNG's compression level is 0..9, got " + std::to_string(options.compression_level));
  }
}

}  // namespace

Rgb8 DropAlpha(const Rgba8& img) {
  Rgb8 out{img.width, img.height, std::vector<uint8_t>(img.pixels.size() / 4 * 3)};
  CopyRgb(img.pixels.data(), 4, img.pixels.size() / 4, out.pixels.data());
  return out;
}

std::vector<uint8_t> EncodePng(const Rgb8& img, const PngOptions& options) {
  CheckForPng(img, 3, options);
  if (options.filter) return WritePng(img.width, img.height, img.pixels.data(), options, nullptr);
  return WritePng(img.width, img.height, nullptr, options,
                  DeflateUnfiltered(img.width, img.height, 3, img.pixels.data(), options.compression_level));
}

std::vector<uint8_t> EncodePng(const Rgba8& img, const PngOptions& options) {
  CheckForPng(img, 4, options);
  if (options.filter) return EncodePng(DropAlpha(img), options);
  return WritePng(img.width, img.height, nullptr, options,
                  DeflateUnfiltered(img.width, img.height, 4, img.pixels.data(), options.compression_level));
}

Rgb8 ReadPng(const std::string& path) {
  png_image reader{};
  reader.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&reader, path.c_str())) {
    throw std::runtime_error("cannot read the PNG '" + path + "': " + reader.message);
  }
  reader.format = PNG_FORMAT_RGB;
  // no larger than the largest frame a scene may ask for (8K), so a damaged header cannot exhaust memory
  if (static_cast<uint64_t>(reader.width) * reader.height > uint64_t{7680} * 4320) {
    png_image_free(&reader);
    throw std::runtime_error("the PNG '" + path + "' is " + std::to_string(reader.width) + "x" +
                             std::to_string(reader.height) + " pixels, larger than 7680x4320");
  }
  Rgb8 img;
  img.width = static_cast<int>(reader.width);
  img.height = static_cast<int>(reader.height);
  img.pixels.resize(PNG_IMAGE_SIZE(reader));
  if (!png_image_finish_read(&reader, nullptr, img.pixels.data(), 0, nullptr)) {
    const std::string message = reader.message;
    png_image_free(&reader);
    throw std::runtime_error("cannot decode the PNG '" + path + "': " + message);
  }
  return img;
}

std::pair<int, int> ReadPngSize(const std::string& path) {
  png_image reader{};
  reader.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&reader, path.c_str())) {
    throw std::runtime_error("cannot read the PNG '" + path + "': " + reader.message);
  }
  const std::pair<int, int> size{static_cast<int>(reader.width), static_cast<int>(reader.height)};
  png_image_free(&reader);
  return size;
}

}  // namespace aeroform::image
