// PNG encoding round trip.
#include "render/image/image.h"

#include <gtest/gtest.h>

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

TEST(Png, RoundTripsExactlyAtEveryLevel) {
  const Rgb8 img = Pattern(37, 23);
  // per process: ctest -j runs tests side by side, and two test runs may share a machine
  const auto path = std::filesystem::temp_directory_path() / ("aeroform_png_test_" + std::to_string(getpid()) + ".png");
  for (const PngOptions o : {PngOptions{1, false}, PngOptions{6, true}, PngOptions{0, false}}) {
    const std::vector<uint8_t> bytes = EncodePng(img, o);
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                                static_cast<std::streamsize>(bytes.size()));
    const Rgb8 back = ReadPng(path.string());
    EXPECT_EQ(back.width, 37);
    EXPECT_EQ(back.height, 23);
    EXPECT_EQ(back.pixels, img.pixels);
  }
  EXPECT_THROW(ReadPng("/nonexistent.png"), std::runtime_error);
}

}  // namespace
}  // namespace aeroform::image
