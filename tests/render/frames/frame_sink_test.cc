// PNG sequences: written in order, complete, the same bytes whatever the thread count.
#include "render/frames/frame_sink.h"

#include "render/frames/contact_sheet.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "engine/io/files.h"
#include "tests/support/scratch.h"

#include <unistd.h>  // getpid: concurrent test runs on one machine use their own folders

namespace aeroform::frames {
namespace {

namespace fs = std::filesystem;

// RGBA, as frames are read back; the alpha varies too, and must not reach the file
image::Rgba8 Frame(int k) {
  image::Rgba8 img{48, 32, std::vector<uint8_t>(48 * 32 * 4)};
  for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = static_cast<uint8_t>((i + 7 * k) % 256);
  return img;
}

// What frame k's file must decode to: its red, green and blue.
std::vector<uint8_t> RgbOf(int k) {
  const image::Rgba8 f = Frame(k);
  std::vector<uint8_t> rgb;
  for (size_t i = 0; i < f.pixels.size(); ++i) {
    if (i % 4 != 3) rgb.push_back(f.pixels[i]);
  }
  return rgb;
}

std::string Bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(FrameName, TheIndexOfAFrameFileRoundTripsAndOtherNamesHaveNone) {
  for (const int64_t i : {int64_t{0}, int64_t{7}, int64_t{999999}, int64_t{1234567}}) EXPECT_EQ(FrameIndexOf(FrameFileName(i)), i);
  EXPECT_EQ(FrameIndexOf("frame_00000000000000000000042.png"), 42);  // more leading zeros
  EXPECT_EQ(FrameIndexOf("frame_99999999999999999999999.png"), INT64_MAX);  // saturates
  for (const char* other : {"frame_12345.png", "frame_00000a.png", "frame_000001.png.1234.tmp", "contact_sheet.png",
                            "frame_000001.jpg", "xframe_000001.png"}) {
    EXPECT_FALSE(FrameIndexOf(other).has_value()) << other;
  }
}

TEST(FrameSink, WritesEveryFrameAndTheSameBytesForAnyThreadCount) {
  std::vector<std::string> reference;
  for (int threads : {1, 2, 4}) {
    const fs::path dir = test_support::ScratchDir("aeroform_sink_", std::to_string(threads));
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
    for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().extension(), ".png") << e.path();
    if (reference.empty()) reference = bytes;
    EXPECT_EQ(bytes, reference) << threads << " threads";
    // and the bytes are the frames: each decodes to the pixels submitted (identical garbage would
    // pass the comparison above)
    for (int k = 5; k < 25; ++k) {
      const image::Rgb8 back = image::ReadPng((dir / FrameFileName(k)).string());
      EXPECT_EQ(back.width, 48);
      EXPECT_EQ(back.height, 32);
      EXPECT_TRUE(back.pixels == RgbOf(k)) << "frame " << k << ", " << threads << " threads";
    }
  }
}

TEST(ContactSheet, PicksEvenlySpacedFramesFromFirstToLast) {
  EXPECT_EQ(ContactSheet::Picks(548, 12).front(), 0);
  EXPECT_EQ(ContactSheet::Picks(548, 12).back(), 547);
  EXPECT_EQ(ContactSheet::Picks(548, 12).size(), 12u);
  EXPECT_EQ(ContactSheet::Picks(13, 12), (std::vector<int64_t>{0, 1, 2, 3, 4, 5, 7, 8, 9, 10, 11, 12}));
  EXPECT_EQ(ContactSheet::Picks(3, 12), (std::vector<int64_t>{0, 1, 2}));
  EXPECT_EQ(ContactSheet::Picks(1, 12), (std::vector<int64_t>{0}));
  const auto p = ContactSheet::Picks(1000, 12);
  for (size_t i = 1; i < p.size(); ++i) EXPECT_NEAR(static_cast<double>(p[i] - p[i - 1]), 999.0 / 11.0, 1.0);
}

TEST(ContactSheet, ThumbnailsAreBoxFilteredAndLaidOutOnAGrid) {
  ContactSheet sheet(5, 48, 32, 12, 4);
  text::GlyphAtlas atlas(text::AssetsDir());
  // a pattern that repeats every 4 px: red 40·(x mod 4) + 10·(y mod 4), green 255, blue k·50; the
  // box filter's mean of a 4×4 block is 40·1.5 + 10·1.5 = 75, while sampling a pixel would give 0..150
  for (int k = 0; k < 5; ++k) {
    image::Rgb8 frame{48, 32, std::vector<uint8_t>(48 * 32 * 3)};
    for (int y = 0; y < 32; ++y) {
      for (int x = 0; x < 48; ++x) {
        uint8_t* p = &frame.pixels[3 * static_cast<size_t>(y * 48 + x)];
        p[0] = static_cast<uint8_t>(40 * (x % 4) + 10 * (y % 4));
        p[1] = 255;
        p[2] = static_cast<uint8_t>(50 * k);
      }
    }
    ASSERT_TRUE(sheet.Wants(k));
    sheet.Add(k, 10.0 * k, 0.1 * k, frame);
  }
  const image::Rgb8 s = sheet.Compose(atlas);
  EXPECT_EQ(s.width, 4 * 12 + 5 * 12);  // four 12-px thumbnails and gaps
  EXPECT_EQ(s.height, 2 * (8 + 24) + 3 * 12);
  auto pixel = [&](int x, int y) { return &s.pixels[3 * static_cast<size_t>(y * s.width + x)]; };
  // thumbnail k sits at (12 + (k mod 4)·24, 12 + (k div 4)·44), 12×8 px
  for (int k = 0; k < 5; ++k) {
    const int x0 = 12 + (k % 4) * 24, y0 = 12 + (k / 4) * 44;
    for (const auto& [dx, dy] : {std::pair{0, 0}, std::pair{5, 3}, std::pair{11, 7}}) {
      const uint8_t* p = pixel(x0 + dx, y0 + dy);
      EXPECT_EQ(p[0], 75) << "thumbnail " << k << " at " << dx << ", " << dy;
      EXPECT_EQ(p[1], 255);
      EXPECT_EQ(p[2], 50 * k);
    }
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

TEST(FrameSink, AFrameThatCannotBeEncodedStopsTheSequenceBeforeIt) {
  const fs::path dir = test_support::ScratchDir("aeroform_sink_", "bad");
  FrameSink sink(dir, 2, {});
  std::string message;
  try {
    for (int k = 0; k < 12; ++k) {
      image::Rgba8 frame = Frame(k);
      if (k == 5) frame.pixels.resize(10);  // a buffer that does not match its size
      sink.Submit(k, std::move(frame));
    }
    sink.Finish();
  } catch (const IoError& e) {
    message = e.what();
  }
  // as the run does after a failed submit: wait for the frames before it, then hear the failure again
  EXPECT_THROW(sink.Finish(), IoError);
  EXPECT_EQ(message.rfind("cannot encode frame 5: a ", 0), 0u) << message;
  // the frames before it are whole, nothing after it is written
  EXPECT_EQ(sink.written(), 5);
  for (int k = 0; k < 12; ++k) EXPECT_EQ(fs::exists(dir / FrameFileName(k)), k < 5) << k;
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().extension(), ".png") << e.path();
}

}  // namespace
}  // namespace aeroform::frames
