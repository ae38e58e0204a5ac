// PNG sequences: written in order, complete, the same bytes whatever the thread count.
#include "render/frames/frame_sink.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/output/files.h"

namespace aeroform::frames {
namespace {

namespace fs = std::filesystem;

image::Rgb8 Frame(int k) {
  image::Rgb8 img{48, 32, std::vector<uint8_t>(48 * 32 * 3)};
  for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = static_cast<uint8_t>((i + 7 * k) % 256);
  return img;
}

std::string Bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(FrameSink, WritesEveryFrameAndTheSameBytesForAnyThreadCount) {
  std::vector<std::string> reference;
  for (int threads : {1, 2, 4}) {
    const fs::path dir = fs::temp_directory_path() / ("aeroform_sink_" + std::to_string(threads));
    fs::remove_all(dir);
    fs::create_directories(dir);
    {
      FrameSink sink(dir, threads, {});
      for (int k = 5; k < 25; ++k) sink.Submit(k, Frame(k));
      sink.Finish();
      EXPECT_EQ(sink.written(), 20);
    }
    EXPECT_EQ(FrameFileName(5), "frame_000005.png");
    std::vector<std::string> bytes;
    for (int k = 5; k < 25; ++k) bytes.push_back(Bytes(dir / FrameFileName(k)));
    EXPECT_FALSE(fs::exists(dir / FrameFileName(4)));
    EXPECT_FALSE(fs::exists(dir / (FrameFileName(5) + ".tmp")));
    if (reference.empty()) reference = bytes;
    EXPECT_EQ(bytes, reference) << threads << " threads";
  }
}

TEST(FrameSink, AnUnwritableFolderIsAnIoErrorAndStopsTheRun) {
  FrameSink sink("/proc/aeroform-frames", 2, {});
  EXPECT_THROW(
      {
        for (int k = 0; k < 50; ++k) sink.Submit(k, Frame(k));
        sink.Finish();
      },
      IoError);
}

}  // namespace
}  // namespace aeroform::frames
