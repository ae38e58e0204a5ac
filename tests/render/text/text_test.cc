// Text measuring and eliding, against widths summed glyph by glyph.
#include "render/text/text.h"

#include <gtest/gtest.h>

namespace aeroform::text {
namespace {

struct TextTest : ::testing::Test {
  GlyphAtlas atlas{AssetsDir()};
  float Width(std::string_view s) { return atlas.Measure(draw::Font::kSans, 16, s).width; }
};

TEST_F(TextTest, MeasureSumsTheGlyphAdvances) {
  const float a = Width("a"), b = Width("b");
  EXPECT_GT(a, 0.0f);
  EXPECT_EQ(Width("ab"), a + b);
  EXPECT_EQ(Width("abab"), 2 * (a + b));
  EXPECT_EQ(Width(""), 0.0f);
}

TEST_F(TextTest, DecodeUtf8TurnsInvalidBytesIntoReplacementCharacters) {
  EXPECT_EQ(DecodeUtf8("a\xce\xb8"), std::u32string(U"a\u03b8"));
  EXPECT_EQ(DecodeUtf8("\xff" "b"), std::u32string(U"\ufffdb"));
  EXPECT_EQ(DecodeUtf8("\xe2\x80"), std::u32string(U"\ufffd\ufffd"));  // cut short
}

TEST_F(TextTest, ElideKeepsWhatFitsAndCutsTheRestAtACodePointWithAnEllipsis) {
  const std::string text = "formation θ flight";
  const float full = Width(text);
  EXPECT_EQ(Elide(atlas, draw::Font::kSans, 16, text, full), text);  // fits exactly
  EXPECT_EQ(Elide(atlas, draw::Font::kSans, 16, text, 1e6f), text);
  for (float room = 0.0f; room < full; room += 3.0f) {
    const std::string e = Elide(atlas, draw::Font::kSans, 16, text, room);
    if (e.empty()) {
      EXPECT_LT(room, Width("\u2026"));
      continue;
    }
    ASSERT_GE(e.size(), 3u);
    EXPECT_EQ(e.substr(e.size() - 3), "\u2026");
    const std::string kept = e.substr(0, e.size() - 3);
    EXPECT_EQ(text.compare(0, kept.size(), kept), 0) << e;
    EXPECT_LE(Width(e), room);
    // the longest such prefix: one more code point would not fit
    const std::u32string cps = DecodeUtf8(text);
    const size_t n = DecodeUtf8(kept).size();
    ASSERT_LT(n, cps.size());
    const float next = Width(kept) + static_cast<float>(atlas.Get(draw::Font::kSans, 16, cps[n]).advance) + Width("\u2026");
    EXPECT_GT(next, room) << e;
  }
}

}  // namespace
}  // namespace aeroform::text
