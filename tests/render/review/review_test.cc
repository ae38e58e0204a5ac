// Review pages (render/review/): the data a page carries is the run's telemetry, exactly at the
// cursor's stops and as an envelope for the plots; the run writes one; folders that are not one
// run's are refused. The page's behaviour in a browser: tests/review/review_test.mjs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

#include <nlohmann/json.hpp>

#include "render/review/base64.h"
#include "render/review/run_folder.h"
#include "tests/support/scratch.h"

namespace {

namespace fs = std::filesystem;
using aeroform::review::Base64;
using aeroform::review::ParseTelemetry;
using aeroform::review::ReviewError;
using aeroform::review::Telemetry;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int Aeroform(const std::string& args) {
  const std::string cmd = "'" AEROFORM_BINARY "' " + args + " >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// RFC 4648 §4 by its alphabet, written out here rather than taken from the encoder.
std::vector<uint8_t> DecodeBase64(const std::string& text) {
  static const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<uint8_t> out;
  uint32_t bits = 0;
  int count = 0;
  for (const char c : text) {
    if (c == '=') break;
    bits = (bits << 6) | static_cast<uint32_t>(alphabet.find(c));
    count += 6;
    if (count >= 8) {
      count -= 8;
      out.push_back(static_cast<uint8_t>(bits >> count));
    }
  }
  return out;
}

template <class T>
std::vector<T> Decode(const nlohmann::json& text) {
  const std::vector<uint8_t> bytes = DecodeBase64(text.get<std::string>());
  std::vector<T> v(bytes.size() / sizeof(T));
  std::memcpy(v.data(), bytes.data(), v.size() * sizeof(T));
  return v;
}

// The JSON a page inlines, from between its script tags.
nlohmann::json PageData(const fs::path& page) {
  const std::string html = Slurp(page);
  const std::string open = "<script id=\"aeroform-data\" type=\"application/json\">";
  const size_t from = html.find(open);
  EXPECT_NE(from, std::string::npos);
  const size_t to = html.find("</script>", from);
  return nlohmann::json::parse(html.substr(from + open.size(), to - from - open.size()));
}

TEST(Base64, TheTestVectorsOfRfc4648) {
  const std::pair<const char*, const char*> vectors[] = {{"", ""},         {"f", "Zg=="},         {"fo", "Zm8="},
                                                         {"foo", "Zm9v"},  {"foob", "Zm9vYg=="}, {"fooba", "Zm9vYmE="},
                                                         {"foobar", "Zm9vYmFy"}};
  for (const auto& [plain, encoded] : vectors) {
    EXPECT_EQ(Base64(reinterpret_cast<const uint8_t*>(plain), std::strlen(plain)), encoded) << plain;
    EXPECT_EQ(DecodeBase64(encoded), std::vector<uint8_t>(plain, plain + std::strlen(plain)));
  }
  const double pi = 3.141592653589793;  // a double round-trips bit for bit
  std::vector<uint8_t> bytes(sizeof pi);
  std::memcpy(bytes.data(), &pi, sizeof pi);
  EXPECT_EQ(DecodeBase64(Base64(bytes.data(), bytes.size())), bytes);
}

TEST(Telemetry, EmptyCellsAreNanAndBadCellsAreNamed) {
  const Telemetry t = ParseTelemetry("t_s,a,b\n0,1.5,\n1,-2e-3,7\n", "x.csv");
  ASSERT_EQ(t.rows, 2);
  EXPECT_EQ(t.At(0, 1), 1.5);
  EXPECT_TRUE(std::isnan(t.At(0, 2)));
  EXPECT_EQ(t.At(1, 1), -2e-3);
  EXPECT_EQ(t.Find("b"), 2);
  EXPECT_EQ(t.Find("c"), -1);
  try {
    ParseTelemetry("t_s,a\n0,1\n1,1x\n", "x.csv");
    FAIL();
  } catch (const ReviewError& e) {
    EXPECT_STREQ(e.what(), "x.csv:3: a: not a number: '1x'");
  }
}

class RunPage : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(aeroform::test_support::ScratchDir("aeroform_review_test_", "run"));
    ASSERT_EQ(Aeroform("run " AEROFORM_SOURCE_DIR "/scenes/k1_avoid_linear.toml -q -o '" + dir_->string() +
                       "' --set view.width_px=320 --set view.height_px=180 --set time.frame_interval_steps=100"),
              0);
  }
  static void TearDownTestSuite() { delete dir_; }
  static fs::path* dir_;
};
fs::path* RunPage::dir_ = nullptr;

TEST_F(RunPage, TheRunWritesAPageWhoseStopsAreTheFramesAndTheirTelemetryExactly) {
  ASSERT_TRUE(fs::exists(*dir_ / "review.html"));
  const nlohmann::json data = PageData(*dir_ / "review.html");
  const nlohmann::json summary = nlohmann::json::parse(Slurp(*dir_ / "summary.json"));
  const Telemetry t = ParseTelemetry(Slurp(*dir_ / "telemetry.csv"), "telemetry.csv");
  ASSERT_EQ(data["runs"].size(), 1u);
  const nlohmann::json& run = data["runs"][0];
  EXPECT_EQ(run["dir"], ".");
  EXPECT_EQ(run["name"], "k1_avoid_linear");
  const int64_t frames = summary["valid_frames"].get<int64_t>(), every = summary["settings"]["frame_interval_steps"];
  EXPECT_EQ(run["frames"]["count"], frames);
  EXPECT_EQ(run["frames"]["missing"].size(), 0u);
  const std::vector<double> stops = Decode<double>(run["cursor"]["t_s"]);
  ASSERT_EQ(static_cast<int64_t>(stops.size()), frames);
  for (const char* column : {"distance_m", "u1", "theta1_deg", "rel_z_m", "clearance_m"}) {
    const std::vector<double> v = Decode<double>(run["cursor"]["columns"][column]);
    ASSERT_EQ(v.size(), stops.size());
    for (int64_t i = 0; i < frames; ++i) {
      EXPECT_EQ(stops[i], t.At(i * every, t.Find("t_s")));
      EXPECT_EQ(v[i], t.At(i * every, t.Find(column))) << column << " at frame " << i;
    }
  }
  // columns without a number anywhere (the perturbed model's density here) are left out
  EXPECT_FALSE(run["cursor"]["columns"].contains("rho1_kg_m3"));
  // the events: the plan's start and tangency, as the summary gives them
  std::vector<std::string> kinds;
  for (const auto& e : run["events"]) {
    kinds.push_back(e["kind"]);
    if (e["kind"] == "start") {
      EXPECT_EQ(e["t_s"], summary["results"]["start_time_s"]);
    }
    if (e["kind"] == "tangency") {
      EXPECT_EQ(e["t_s"], summary["results"]["tangency_time_s"]);
    }
  }
  EXPECT_NE(std::find(kinds.begin(), kinds.end(), "start"), kinds.end());
  EXPECT_NE(std::find(kinds.begin(), kinds.end(), "tangency"), kinds.end());
}

TEST_F(RunPage, ThePlotsEnvelopeHoldsEveryRowsExtremes) {
  // 5508 rows > 2 × 2048: the display keeps each bucket's lowest and highest, so the drawn range of
  // any span of buckets is the data's (in float)
  const nlohmann::json run = PageData(*dir_ / "review.html")["runs"][0];
  const Telemetry t = ParseTelemetry(Slurp(*dir_ / "telemetry.csv"), "telemetry.csv");
  const std::vector<double> x = Decode<double>(run["display"]["t_s"]);
  ASSERT_EQ(x.size(), 2u * 2048 + 1);
  for (size_t i = 1; i < x.size(); ++i) EXPECT_LE(x[i - 1], x[i]);
  for (const char* column : {"u1", "theta1_deg", "clearance_m"}) {
    const std::vector<float> y = Decode<float>(run["display"]["columns"][column]);
    ASSERT_EQ(y.size(), x.size());
    const int c = t.Find(column);
    for (int b = 0; b < 2048; ++b) {  // bucket b: rows [b·n/2048, (b+1)·n/2048)
      const int64_t from = b * t.rows / 2048, to = (b + 1) * t.rows / 2048;
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (int64_t r = from; r < to; ++r) {
        lo = std::min(lo, t.At(r, c));
        hi = std::max(hi, t.At(r, c));
      }
      EXPECT_EQ(std::min(y[2 * b], y[2 * b + 1]), static_cast<float>(lo)) << column << " bucket " << b;
      EXPECT_EQ(std::max(y[2 * b], y[2 * b + 1]), static_cast<float>(hi)) << column << " bucket " << b;
    }
    EXPECT_EQ(y.back(), static_cast<float>(t.At(t.rows - 1, c)));
  }
}

TEST_F(RunPage, AMissingFrameIsListedAndARunWithoutFramesGetsPlotsAlone) {
  const fs::path gap = aeroform::test_support::ScratchDir("aeroform_review_test_", "gap");
  fs::copy(*dir_, gap, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  fs::remove(gap / "frames" / "frame_000003.png");
  ASSERT_EQ(Aeroform("review -q '" + gap.string() + "'"), 0);
  EXPECT_EQ(PageData(gap / "review.html")["runs"][0]["frames"]["missing"], nlohmann::json::array({3}));

  const fs::path bare = aeroform::test_support::ScratchDir("aeroform_review_test_", "bare");
  ASSERT_EQ(Aeroform("run " AEROFORM_SOURCE_DIR "/scenes/k1_avoid_linear.toml -q --no-render -o '" + bare.string() + "'"), 0);
  EXPECT_FALSE(fs::exists(bare / "review.html"));  // the run draws no frames, so it writes no page
  ASSERT_EQ(Aeroform("review -q '" + bare.string() + "'"), 0);
  const nlohmann::json run = PageData(bare / "review.html")["runs"][0];
  EXPECT_EQ(run["frames"]["count"], 0);
  EXPECT_GE(run["plots"].size(), 2u);
  // at most 2000 stops: 5508 rows, every 3rd, and the last
  const Telemetry t = ParseTelemetry(Slurp(bare / "telemetry.csv"), "telemetry.csv");
  ASSERT_EQ(t.rows, 5508);
  const std::vector<double> stops = Decode<double>(run["cursor"]["t_s"]);
  ASSERT_EQ(stops.size(), 1836u + 1);
  for (size_t i = 0; i < stops.size(); ++i) EXPECT_EQ(stops[i], t.At(std::min<int64_t>(3 * i, t.rows - 1), 0));
}

TEST_F(RunPage, FramesOrTelemetryOfAnotherRunAreRefusedAndNothingIsWritten) {
  const fs::path other = aeroform::test_support::ScratchDir("aeroform_review_test_", "other");
  ASSERT_EQ(Aeroform("run " AEROFORM_SOURCE_DIR "/scenes/k1_avoid_linear.toml -q -o '" + other.string() +
                     "' --set view.width_px=256 --set view.height_px=144 --set time.frame_interval_steps=100"
                     " --set time.duration_orbits=0.5"),
            0);
  for (const char* file : {"telemetry.csv", "frames/frame_000001.png"}) {
    const fs::path mixed = aeroform::test_support::ScratchDir("aeroform_review_test_", std::string("mixed_") + file[0]);
    fs::copy(*dir_, mixed, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    fs::remove(mixed / "review.html");
    fs::copy_file(other / file, mixed / file, fs::copy_options::overwrite_existing);
    EXPECT_EQ(Aeroform("review -q '" + mixed.string() + "'"), 2) << file;
    EXPECT_FALSE(fs::exists(mixed / "review.html")) << file;
  }
  // and a run asked not to write one
  const fs::path off = aeroform::test_support::ScratchDir("aeroform_review_test_", "off");
  ASSERT_EQ(Aeroform("run " AEROFORM_SOURCE_DIR "/scenes/k1_avoid_linear.toml -q -o '" + off.string() +
                     "' --set view.width_px=256 --set view.height_px=144 --set time.frame_interval_steps=500"
                     " --set run.review_page=false"),
            0);
  EXPECT_TRUE(fs::exists(off / "frames" / "frame_000000.png"));
  EXPECT_FALSE(fs::exists(off / "review.html"));
}

}  // namespace
