// Golden frames, checked with `aeroform compare` as a user's CI would; AEROFORM_UPDATE_GOLDEN=1
// refreshes them. Numbers are checked elsewhere: when these fail and the engine tests pass, the
// change is in render/.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>
#include <sys/wait.h>

#include <unistd.h>  // getpid: concurrent test runs on one machine use their own folders

namespace {

namespace fs = std::filesystem;

const fs::path kGolden = AEROFORM_SOURCE_DIR "/tests/render/golden";

// Runs the program with `args`, or with `command` set the whole shell command `args`.
int RunProgram(const std::string& args, std::string* output = nullptr, bool command = false) {
  const fs::path log = fs::temp_directory_path() / ("aeroform_golden_log_" + std::to_string(getpid()) + ".txt");
  const std::string line = command ? args : "'" AEROFORM_BINARY "' " + args;
  const int status = std::system((line + " >'" + log.string() + "' 2>&1").c_str());
  if (output) {
    std::ifstream in(log);
    std::ostringstream s;
    s << in.rdbuf();
    *output = s.str();
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Compared with `aeroform compare`'s defaults, the snapshot setting: anti-aliased edges may
// shift their blend (across Mesa releases, back ends, thread counts) and no group of more than 4
// touching pixels may change otherwise. tests/render/golden/mutation_test.cc shows what that
// catches; docs/snapshots.md says why.

// AEROFORM_UPDATE_GOLDEN=1 asks the golden tests to rewrite what they compare against.
bool Refreshing() {
  const char* update = std::getenv("AEROFORM_UPDATE_GOLDEN");
  return update != nullptr && std::string(update) == "1";
}

// Replaces golden/<subdir>/ with copies of `files` under their file names.
void Refresh(const fs::path& expected, const std::vector<fs::path>& files) {
  fs::remove_all(expected);
  fs::create_directories(expected);
  for (const fs::path& f : files) fs::copy_file(f, expected / f.filename());
}

// The GL back ends this binary has, from `aeroform --version` ("GL back ends: egl egl-device osmesa").
std::vector<std::string> CompiledBackends() {
  std::string version;
  EXPECT_EQ(RunProgram("--version", &version), 0);
  std::istringstream lines(version);
  std::vector<std::string> names;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("GL back ends:", 0) != 0) continue;
    std::istringstream words(line.substr(13));
    for (std::string w; words >> w;) names.push_back(w);
  }
  return names;
}

// Runs golden/<scene> into `out` at a size, with `env` (e.g. "LP_NUM_THREADS=4") set; the exit code.
int RenderGoldenScene(const std::string& scene, int w, int h, const std::string& frames, const std::string& extra,
                      const std::string& env, const fs::path& out) {
  fs::remove_all(out);
  return RunProgram(env + " '" AEROFORM_BINARY "' run '" + (kGolden / scene).string() + "' -q -o '" + out.string() +
                        "' --set view.width_px=" + std::to_string(w) + " --set view.height_px=" + std::to_string(h) +
                        (frames.empty() ? "" : " --frames " + frames) + extra,
                    nullptr, /*command=*/true);
}

// Renders the golden scene at a size and compares (or refreshes) the frames of `subdir`; `env`
// renders under other settings, and never refreshes.
void CheckGolden(const std::string& subdir, int w, int h, const std::string& frames, const std::string& extra = "",
                 const std::string& scene = "golden.toml", const std::string& env = "") {
  const fs::path out = fs::temp_directory_path() / ("aeroform_golden_" + subdir + "_" + std::to_string(getpid()));
  ASSERT_EQ(RenderGoldenScene(scene, w, h, frames, extra, env, out), 0);
  const fs::path expected = kGolden / subdir;
  if (Refreshing() && env.empty()) {
    std::vector<fs::path> written;
    for (const auto& e : fs::directory_iterator(out / "frames")) written.push_back(e.path());
    Refresh(expected, written);
    GTEST_SKIP() << "refreshed " << expected;
  }
  std::string report;
  const int code = RunProgram("compare '" + expected.string() + "' '" + (out / "frames").string() + "' --diff '" + (out / "diff").string() + "'",
                              &report);
  EXPECT_EQ(code, 0) << report << "actual frames: " << out / "frames" << "\ndiff images: " << out / "diff";
  if (code == 0) fs::remove_all(out);  // kept when it fails, to look at
}

TEST(Golden, SmallFrames) { CheckGolden("small", 320, 180, ""); }

TEST(Golden, FullSizeFrame) { CheckGolden("full", 1280, 720, "5:6"); }

TEST(Golden, ThreeDViewFrame) { CheckGolden("small3d", 640, 360, "5:6", " --set view.camera=3d"); }

// collision avoidance near the tangency: zone close-up inset, plan markers, clearance plot
TEST(Golden, AvoidanceFrame) { CheckGolden("avoid", 1280, 720, "400:401", "", "avoid.toml"); }

// Re-rendered with other rasteriser thread counts and through every GL back end, the frame agrees
// with the golden under the snapshot setting (on these machines its bytes are the same, too).
TEST(Golden, AvoidanceFrameAgreesAcrossThreadCountsAndBackEnds) {
  std::vector<std::string> settings = {"LP_NUM_THREADS=1", "LP_NUM_THREADS=4"};
  for (const std::string& backend : CompiledBackends()) settings.push_back("AEROFORM_GL=" + backend);
  for (const std::string& env : settings) {
    SCOPED_TRACE(env);
    CheckGolden("avoid", 1280, 720, "400:401", "", "avoid.toml", env);
  }
}

// Runs `aeroform run SCENE ARGS` and compares (or refreshes) the pictures it wrote, given by their
// paths in the output folder, with the goldens in golden/<subdir>/ named by their file names.
void CheckGoldenPictures(const std::string& subdir, const std::string& scene, const std::string& args,
                         const std::vector<std::string>& pictures) {
  const fs::path out = fs::temp_directory_path() / ("aeroform_golden_" + subdir + "_" + std::to_string(getpid()));
  fs::remove_all(out);
  ASSERT_EQ(RunProgram("run '" AEROFORM_SOURCE_DIR "/" + scene + "' -q -o '" + out.string() + "' " + args), 0);
  const fs::path expected = kGolden / subdir;
  if (Refreshing()) {
    std::vector<fs::path> written;
    for (const std::string& p : pictures) written.push_back(out / p);
    Refresh(expected, written);
    GTEST_SKIP() << "refreshed " << expected;
  }
  for (const std::string& p : pictures) {
    std::string report;
    const int code = RunProgram("compare '" + (expected / fs::path(p).filename()).string() + "' '" + (out / p).string() +
                                    "' --diff '" + (out / "diff.png").string() + "'",
                                &report);
    EXPECT_EQ(code, 0) << p << ": " << report << "diff image: " << out / "diff.png";
    if (code != 0) return;  // kept, to look at
  }
  fs::remove_all(out);
}

// Every kind of picture the product writes has a golden, small in pixels.
TEST(Golden, SweepStudyChart) {
  CheckGoldenPictures("sweep_chart", "scenes/k1_start_time_study.toml",
                      "--set study.count=12 --set view.width_px=480 --set view.height_px=270", {"chart.png"});
}

TEST(Golden, GridStudyChart) {
  CheckGoldenPictures("grid_chart", "scenes/k2_lqr_selection.toml",
                      "--set study.count=9 --set study.count2=9 --set view.width_px=480 --set view.height_px=270",
                      {"chart.png"});
}

TEST(Golden, AdmissibleRegionAndLqrThreeDFrame) {
  CheckGoldenPictures("lqr", "scenes/k2_admissible_region.toml",
                      "--frames 60:61 --set time.duration_orbits=1 --set view.width_px=320 --set view.height_px=180",
                      {"admissible_region.png", "frames/frame_000060.png"});
}

TEST(Golden, ContactSheet) {
  CheckGoldenPictures("contact_sheet", "tests/render/golden/golden.toml",
                      "--set view.width_px=320 --set view.height_px=180", {"contact_sheet.png"});
}

TEST(Golden, ThrustFrame) {
  CheckGoldenPictures("thrust", "scenes/c_variant1_joint.toml",
                      "--frames 150:151 --set view.width_px=320 --set view.height_px=180", {"frames/frame_000150.png"});
}

TEST(Golden, PerturbedFrame) {
  CheckGoldenPictures("perturbed", "scenes/k2_perturbed_reconfiguration.toml",
                      "--frames 100:101 --set time.duration_orbits=0.5 --set view.width_px=320 --set view.height_px=180",
                      {"frames/frame_000100.png"});
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Determinism pinned to a constant, as Box2D's cross-platform test pins a hash: the SHA-256 of the
// full-precision telemetry of a linear, a perturbed and a thrust run, against the values committed
// in telemetry.sha256 (AEROFORM_UPDATE_GOLDEN=1 rewrites them, on purpose only). A change of any
// number in any row, in any build, fails here.
TEST(Determinism, TelemetryHashesAreTheCommittedOnes) {
  struct Run {
    std::string name, scene, args;
  };
  const Run runs[] = {
      {"demo", "scenes/demo.toml", ""},
      {"demo_perturbed_gost", "scenes/demo.toml",
       " --set physics.model=perturbed --set atmosphere.model=gost2004 --set time.duration_orbits=0.25"},
      {"c_variant1_joint", "scenes/c_variant1_joint.toml", ""}};
  const fs::path out = fs::temp_directory_path() / ("aeroform_determinism_" + std::to_string(getpid()));
  fs::remove_all(out);
  std::string hashes;
  for (const Run& r : runs) {
    SCOPED_TRACE(r.name);
    const fs::path dir = out / r.name;
    ASSERT_EQ(RunProgram("run '" AEROFORM_SOURCE_DIR "/" + r.scene + "' --no-render -q -o '" + dir.string() + "'" + r.args), 0);
    std::string sum;
    ASSERT_EQ(RunProgram("sha256sum < '" + (dir / "telemetry.csv").string() + "'", &sum, /*command=*/true), 0);
    hashes += sum.substr(0, 64) + "  " + r.name + "\n";
  }
  const fs::path committed = kGolden / "telemetry.sha256";
  if (Refreshing()) {
    std::ofstream(committed) << hashes;
    GTEST_SKIP() << "refreshed " << committed;
  }
  EXPECT_EQ(hashes, ReadFile(committed)) << "the telemetry changed; if on purpose, refresh with AEROFORM_UPDATE_GOLDEN=1";
  fs::remove_all(out);
}

// Every software back end drives the same llvmpipe, so the golden scenes' frames are the same
// bytes whichever back end drew them; the summary names the back end that did.
TEST(GlBackends, GoldenScenesRenderByteIdenticallyOnEveryBackEnd) {
  const std::vector<std::string> backends = CompiledBackends();
  ASSERT_FALSE(backends.empty());
  if (backends.size() < 2) GTEST_SKIP() << "one GL back end in this build: " << backends.front();
  struct Case {
    std::string scene, size, frames, extra;
  };
  const Case cases[] = {{"golden.toml", "320 180", "", ""},
                        {"golden.toml", "1280 720", "5:6", ""},
                        {"golden.toml", "640 360", "5:6", " --set view.camera=3d"},
                        {"avoid.toml", "1280 720", "400:401", ""}};
  for (const Case& c : cases) {
    std::istringstream size(c.size);
    int w = 0, h = 0;
    size >> w >> h;
    std::map<std::string, std::string> first;  // frame file -> bytes, of the first back end
    for (const std::string& backend : backends) {
      SCOPED_TRACE(c.scene + " at " + c.size + " through " + backend);
      const fs::path out = fs::temp_directory_path() / ("aeroform_backend_" + backend + "_" + std::to_string(getpid()));
      ASSERT_EQ(RenderGoldenScene(c.scene, w, h, c.frames, c.extra, "AEROFORM_GL=" + backend, out), 0);
      EXPECT_NE(ReadFile(out / "summary.json").find("\"gl_backend\": \"" + backend + "\""), std::string::npos);
      std::map<std::string, std::string> frames;
      for (const auto& e : fs::directory_iterator(out / "frames")) frames[e.path().filename()] = ReadFile(e.path());
      ASSERT_FALSE(frames.empty());
      if (first.empty()) {
        first = frames;
      } else {
        EXPECT_TRUE(frames == first) << "frames differ from " << backends.front() << "'s";
      }
      fs::remove_all(out);
    }
  }
}

}  // namespace
