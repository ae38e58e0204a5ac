// FormatNumber, on which the telemetry's byte identity rests: the text reads back to the same
// double, bit for bit, and no shorter text does.
#include "engine/core/number_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>

namespace aeroform {
namespace {

uint64_t Bits(double v) {
  uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// The shortest "%.Ne" text that reads back to `v` (scientific, printf's style, as to_chars writes it).
std::string ShortestScientific(double v) {
  char text[64];
  for (int p = 0; p < 17; ++p) {
    std::snprintf(text, sizeof text, "%.*e", p, v);
    if (Bits(std::strtod(text, nullptr)) == Bits(v)) return text;
  }
  std::snprintf(text, sizeof text, "%.16e", v);
  return text;
}

// Reads back bit for bit (−0 too), and is no longer than the shortest scientific text that does:
// std::to_chars picks the fewest characters, fixed where that is as short (an integer-valued double
// below 1e21 may print all its digits, "1294536631580698607616", which reads back exactly).
void ExpectShortestRoundTrip(double v) {
  const std::string text = FormatNumber(v);
  SCOPED_TRACE(text);
  EXPECT_EQ(Bits(std::strtod(text.c_str(), nullptr)), Bits(v));
  const std::string scientific = ShortestScientific(v);
  EXPECT_LE(text.size(), scientific.size()) << scientific;
  if (text.find('e') != std::string::npos) {
    EXPECT_EQ(text, scientific);  // in scientific form, the same digits
  }
}

TEST(FormatNumber, KnownValuesReadAsAPersonWritesThem) {
  EXPECT_EQ(FormatNumber(26.0), "26");
  EXPECT_EQ(FormatNumber(0.1), "0.1");
  EXPECT_EQ(FormatNumber(1e-11), "1e-11");
  EXPECT_EQ(FormatNumber(-0.0), "-0");
  EXPECT_EQ(FormatNumber(0.0), "0");
  EXPECT_EQ(FormatNumber(9007199254740992.0), "9007199254740992");  // 2^53
  EXPECT_EQ(FormatNumber(std::numeric_limits<double>::denorm_min()), "5e-324");
  EXPECT_EQ(FormatNumber(std::numeric_limits<double>::max()), "1.7976931348623157e+308");
  EXPECT_EQ(FormatNumber(std::nan("")), "nan");
  EXPECT_EQ(FormatNumber(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(FormatNumber, EdgeValuesRoundTripInTheFewestCharacters) {
  const double edges[] = {0.0,
                          -0.0,
                          std::numeric_limits<double>::denorm_min(),
                          -std::numeric_limits<double>::denorm_min(),
                          2.2250738585072009e-308,  // the largest subnormal
                          std::numeric_limits<double>::min(),
                          1e-308,
                          1e308,
                          -1e308,
                          std::numeric_limits<double>::max(),
                          9007199254740992.0,  // 2^53
                          9007199254740994.0,  // 2^53 + 2: 2^53 + 1 is not a double
                          18014398509481988.0,
                          1e16,
                          1e21,
                          123456789012345678.0,
                          1.0 / 3.0,
                          0.1 + 0.2,
                          5472.0,
                          -45.0};
  for (const double v : edges) ExpectShortestRoundTrip(v);
}

TEST(FormatNumber, RandomDoublesOfEveryExponentRoundTripInTheFewestCharacters) {
  std::mt19937_64 bits(20261216);
  for (int i = 0; i < 20000; ++i) {
    uint64_t b = bits();
    double v = 0;
    std::memcpy(&v, &b, sizeof v);
    if (!std::isfinite(v)) continue;
    ExpectShortestRoundTrip(v);
  }
}

}  // namespace
}  // namespace aeroform
