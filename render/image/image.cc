#include "render/image/image.h"

#include <png.h>

#include <algorithm>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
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

}  // namespace

std::vector<uint8_t> EncodePng(const Rgb8& img, const PngOptions& options) {
  const size_t bytes = 3 * static_cast<size_t>(std::max(img.width, 0)) * static_cast<size_t>(std::max(img.height, 0));
  if (img.width <= 0 || img.height <= 0 || img.pixels.size() != bytes) {
    throw std::runtime_error("a " + std::to_string(img.width) + "x" + std::to_string(img.height) + " frame needs " +
                             std::to_string(bytes) + " bytes of RGB, got " + std::to_string(img.pixels.size()));
  }
  std::vector<uint8_t> out;
  out.reserve(img.pixels.size() / 2);  // dark dashboards compress to well under half at level 1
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
  png_set_IHDR(png, info, static_cast<png_uint_32>(img.width), static_cast<png_uint_32>(img.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, options.compression_level);
  png_set_filter(png, 0, options.filter ? PNG_ALL_FILTERS : PNG_FILTER_NONE);
  png_write_info(png, info);
  const size_t stride = 3 * static_cast<size_t>(img.width);
  for (int y = 0; y < img.height; ++y) {
    png_write_row(png, const_cast<png_bytep>(img.pixels.data() + static_cast<size_t>(y) * stride));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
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
