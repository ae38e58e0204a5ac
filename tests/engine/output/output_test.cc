// Output files: atomic writes, unwritable folders, telemetry columns.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/avoidance/avoidance.h"
#include "engine/io/files.h"
#include "engine/output/telemetry.h"
#include "engine/scene/scene.h"

#include <unistd.h>  // getpid: concurrent test runs on one machine use their own folders

namespace aeroform {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("aeroform_output_test_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The telemetry.csv text of a scene run.
// The telemetry of a scene; "" and a failure (not a crash) when the scene does not compile.
std::string TelemetryOf(const std::string& scene_text) {
  const auto parsed = ParseScene(scene_text, "t.toml");
  EXPECT_TRUE(parsed.ok()) << FormatAll(parsed.diagnostics);
  if (!parsed.ok()) return "";
  const auto model = CompileScene(*parsed.value);
  EXPECT_TRUE(model.ok()) << FormatAll(model.diagnostics);
  if (!model.ok()) return "";
  std::ostringstream out;
  TelemetryRecorder recorder(**model.value, &out);
  aeroform::Run(**model.value, recorder, false);
  return out.str();
}

TEST(Files, UncommittedFileLeavesNothing) {
  const fs::path dir = TempDir("atomic");
  {
    AtomicFile f(dir / "a.txt");
    f.stream() << "half";
  }
  EXPECT_TRUE(fs::is_empty(dir));
  {
    AtomicFile f(dir / "a.txt");
    f.stream() << "whole";
    f.Commit();
  }
  std::ifstream in(dir / "a.txt");
  std::string text;
  in >> text;
  EXPECT_EQ(text, "whole");
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename(), "a.txt");
}

TEST(Files, UnwritableOutputFolderIsAnIoError) {
  const fs::path dir = TempDir("unwritable");
  std::ofstream(dir / "file") << "x";
  EXPECT_THROW(PrepareOutputDir(dir / "file" / "sub"), IoError);  // a path through a file
  EXPECT_THROW(PrepareOutputDir("/proc/aeroform"), IoError);       // a read-only file system
  EXPECT_NO_THROW(PrepareOutputDir(dir / "new" / "deeper"));
}

TEST(Telemetry, CoreColumnsArePresentAndRowsMatchTheHeader) {
  const auto& cols = TelemetryColumns();
  for (const char* name :
       {"t_s", "rel_x_m", "rel_y_m", "rel_z_m", "rel_vx_mps", "rel_vy_mps", "rel_vz_mps",
        "theta1_deg", "phi1_deg", "theta2_deg", "phi2_deg", "theta1_cmd_deg", "phi1_cmd_deg",
        "theta2_cmd_deg", "phi2_cmd_deg", "u1", "u2", "u3", "u1_cmd", "u2_cmd", "u3_cmd", "u1_dem",
        "u2_dem", "u3_dem", "du_x_mps2", "du_y_mps2", "du_z_mps2", "du_x_cmd_mps2",
        "du_x_dem_mps2", "zone_radius_m", "zone_radius_t_m", "distance_m", "clearance_m",
        "saturated", "unrealisable", "zone_violated"}) {
    EXPECT_NE(std::find(cols.begin(), cols.end(), name), cols.end()) << name;
  }
  std::istringstream lines(TelemetryOf("[aero]\nforce_model = \"drag_only\"\n[time]\nduration_s = 3\n"));
  std::string line;
  int count = 0;
  while (std::getline(lines, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), static_cast<long>(cols.size() - 1));
    if (count == 1) {
      // drag-only: u2, u3 and the demand are empty cells
      EXPECT_NE(line.find(",,,,"), std::string::npos) << line;
    }
    ++count;
  }
  EXPECT_EQ(count, 1 + 3);  // header and one row per step
}

TEST(Telemetry, ZoneColumnsMeasureTheOxzDistanceAgainstTheRadius) {
  // satellite 2 at 100 m radial, 30 m out of plane: 100 m in Oxz; a 150 m zone is violated
  std::istringstream lines(TelemetryOf(
      "[initial]\nrelative_state = [0, 30, 100, 0, 0, 0]\n[zone]\nradius_m = 150\n[time]\nduration_s = 2\n"));
  std::string header, row;
  std::getline(lines, header);
  std::getline(lines, row);
  auto cell = [&](const std::string& name) {
    std::istringstream h(header), r(row);
    std::string hc, rc;
    while (std::getline(h, hc, ',') && std::getline(r, rc, ',')) {
      if (hc == name) return rc;
    }
    return std::string("?");
  };
  EXPECT_EQ(cell("zone_radius_m"), "150");
  EXPECT_EQ(cell("distance_m"), "100");
  EXPECT_EQ(cell("clearance_m"), "-50");
  EXPECT_EQ(cell("zone_violated"), "1");
}

}  // namespace
}  // namespace aeroform

namespace aeroform {
namespace {

// A scene file of the repository, compiled with overrides.
std::shared_ptr<const Model> RepositoryScene(const std::string& stem, std::vector<std::string> overrides = {}) {
  const auto parsed = LoadScene(AEROFORM_SOURCE_DIR "/scenes/" + stem + ".toml", overrides);
  EXPECT_TRUE(parsed.ok()) << FormatAll(parsed.diagnostics);
  const auto model = CompileScene(*parsed.value);
  EXPECT_TRUE(model.ok()) << FormatAll(model.diagnostics);
  return *model.value;
}

TEST(AvoidanceRun, WithInstantSlewsTheSimulationFliesThePlan) {
  // with plates that turn at once, the realised control is the plan's mean over each step, so
  // the simulated closest approach and ∫u² dt are the plan's (up to the held-step discretisation)
  const auto model = RepositoryScene("k1_avoid_linear", {"satellites.sat1.max_angular_accel_deg_s2=1e9",
                                                         "satellites.sat2.max_angular_accel_deg_s2=1e9"});
  ASSERT_TRUE(model->avoidance && model->avoidance->flies());
  TelemetryRecorder recorder(*model, nullptr);
  const RunResult run = aeroform::Run(*model, recorder, false);
  const AvoidanceReport& plan = *model->avoidance;
  EXPECT_NEAR(recorder.min_distance_m(), plan.planned_min_distance_m, 1e-4);
  EXPECT_NEAR(run.final_state.control_effort_s, -plan.linear->q, 1e-3 * -plan.linear->q);
}

TEST(AvoidanceRun, SlewLimitsMakeTheRealisedControlDifferFromThePlan) {
  const auto model = RepositoryScene("k1_avoid_linear");
  TelemetryRecorder recorder(*model, nullptr);
  const RunResult run = aeroform::Run(*model, recorder, false);
  const AvoidanceReport& plan = *model->avoidance;
  // the plate needs seconds to reach α0 at t0: part of the first, strongest push is lost
  EXPECT_LT(run.final_state.control_effort_s, -plan.linear->q);
  EXPECT_LT(recorder.min_distance_m(), plan.planned_min_distance_m);
}

TEST(AvoidanceRun, NoEntryNoManoeuvre) {
  const auto model = RepositoryScene("k1_avoid_linear_340km");
  ASSERT_TRUE(model->avoidance);
  EXPECT_FALSE(model->avoidance->prediction.entered);
  EXPECT_FALSE(model->avoidance->flies());
  TelemetryRecorder recorder(*model, nullptr);
  const RunResult run = aeroform::Run(*model, recorder, false);
  EXPECT_EQ(run.final_state.control_effort_s, 0.0);
  EXPECT_NEAR(recorder.min_distance_m(), model->avoidance->prediction.closest_approach_m, 1e-3);
}

}  // namespace
}  // namespace aeroform
