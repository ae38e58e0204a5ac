// Golden frames, checked with `aeroform compare` as a user's CI would; AEROFORM_UPDATE_GOLDEN=1
// refreshes them. Numbers are checked elsewhere: when these fail and the engine tests pass, the
// change is in render/.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

#include <unistd.h>  // getpid: concurrent test runs on one machine use their own folders

namespace {

namespace fs = std::filesystem;

const fs::path kGolden = AEROFORM_SOURCE_DIR "/tests/render/golden";

int Run(const std::string& args, std::string* output = nullptr) {
  const fs::path log = fs::temp_directory_path() / "aeroform_golden_log.txt";
  const int status = std::system(("'" AEROFORM_BINARY "' " + args + " >'" + log.string() + "' 2>&1").c_str());
  if (output) {
    std::ifstream in(log);
    std::ostringstream s;
    s << in.rdbuf();
    *output = s.str();
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Renders the golden scene at a size and compares (or refreshes) the frames of `subdir`.
void CheckGolden(const std::string& subdir, int w, int h, const std::string& frames,
                 int tolerance, double max_fraction, const std::string& extra = "",
                 const std::string& scene = "golden.toml") {
  const fs::path out = fs::temp_directory_path() / ("aeroform_golden_" + subdir + "_" + std::to_string(getpid()));
  fs::remove_all(out);
  ASSERT_EQ(Run("run '" + (kGolden / scene).string() + "' -q -o '" + out.string() +
                "' --set view.width_px=" + std::to_string(w) + " --set view.height_px=" +
                std::to_string(h) + (frames.empty() ? "" : " --frames " + frames) + extra),
            0);
  const fs::path expected = kGolden / subdir;
  if (const char* update = std::getenv("AEROFORM_UPDATE_GOLDEN"); update && std::string(update) == "1") {
    fs::remove_all(expected);
    fs::create_directories(expected);
    for (const auto& e : fs::directory_iterator(out / "frames")) {
      fs::copy_file(e.path(), expected / e.path().filename());
    }
    GTEST_SKIP() << "refreshed " << expected;
  }
  std::string report;
  const int code = Run("compare '" + expected.string() + "' '" + (out / "frames").string() +
                           "' --tolerance " + std::to_string(tolerance) + " --max-fraction " +
                           std::to_string(max_fraction) + " --diff '" + (out / "diff").string() + "'",
                       &report);
  EXPECT_EQ(code, 0) << report << "actual frames: " << out / "frames" << "\ndiff images: " << out / "diff";
}

// Tolerance: these machines render byte-identically (the determinism tests check bytes); the
// slack of 8 levels on 0.5 % of pixels absorbs llvmpipe's rounding of edge coverage across Mesa
// point releases, and is far below what a moved or missing element changes.
TEST(Golden, SmallFrames) { CheckGolden("small", 320, 180, "", 8, 0.005); }

TEST(Golden, FullSizeFrame) { CheckGolden("full", 1280, 720, "5:6", 8, 0.005); }

TEST(Golden, ThreeDViewFrame) { CheckGolden("small3d", 640, 360, "5:6", 8, 0.005, " --set view.camera=3d"); }

// collision avoidance near the tangency: zone close-up inset, plan markers, clearance plot
TEST(Golden, AvoidanceFrame) { CheckGolden("avoid", 1280, 720, "400:401", 8, 0.005, "", "avoid.toml"); }

}  // namespace
