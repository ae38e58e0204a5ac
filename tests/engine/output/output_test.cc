// Output files: atomic writes, unwritable folders, telemetry columns.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/avoidance/avoidance.h"
#include "engine/avoidance/controller.h"
#include "engine/avoidance/feature.h"
#include "engine/core/hcw.h"
#include "engine/core/number_text.h"
#include "engine/io/files.h"
#include "engine/output/telemetry.h"
#include "engine/scene/scene.h"
#include "tests/support/scratch.h"

#include <unistd.h>  // getpid: concurrent test runs on one machine use their own folders

namespace aeroform {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) { return test_support::ScratchDir("aeroform_output_test_", name); }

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

// Collects the rows as text, one by one, on the run's own thread: what the recorder's writer
// thread must reproduce.
struct RowByRow final : RunObserver {
  const Model& model;
  std::string text;
  explicit RowByRow(const Model& m) : model(m), text(TelemetryHeader(m)) {}
  bool OnStep(const StepRecord& r) override {
    text += TelemetryRow(r, ZoneOf(model, r.x_O[1] - r.x_O[0], r.t_s));
    return true;
  }
};

TEST(Telemetry, TheWriterThreadWritesEveryRowInOrder) {
  // 5000 steps: several of the writer's blocks and a part-filled last one
  ASSERT_LT(4 * RowWriter::kRowsPerBlock, 5000u);
  const auto parsed = ParseScene("[time]\nduration_s = 5000\n", "t.toml");
  ASSERT_TRUE(parsed.ok());
  const auto model = CompileScene(*parsed.value);
  ASSERT_TRUE(model.ok());
  std::ostringstream out;
  TelemetryRecorder recorder(**model.value, &out);
  RowByRow direct(**model.value);
  ObserverList both({&recorder, &direct});
  aeroform::Run(**model.value, both, false);
  EXPECT_FALSE(recorder.write_failed());
  EXPECT_EQ(std::count(direct.text.begin(), direct.text.end(), '\n'), 5001);
  EXPECT_TRUE(out.str() == direct.text) << out.str().size() << " against " << direct.text.size() << " bytes";
}

TEST(Telemetry, ACellCopiedFromAnEarlierCellIsTheTextOfItsOwnValue) {
  // the text as defined, a cell at a time: what TelemetryText's copies must reproduce
  const std::vector<std::string>& names = TelemetryColumns();
  const auto plain = [&](const std::vector<double>& v) {
    std::string row;
    for (size_t i = 0; i < v.size(); ++i) {
      if (i > 0) row += ',';
      if (TelemetryColumnIsFlag(i)) row += v[i] != 0.0 ? '1' : '0';
      else if (!std::isnan(v[i])) row += FormatNumber(v[i]);
    }
    return row + "\n";
  };
  const auto column = [&](const std::string& name) {
    return static_cast<size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  TelemetryText text;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> any(-1e3, 1e3);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> v(names.size());
    for (double& x : v) x = any(rng);
    // commands equal to what was realised, demands equal to either, or to neither; signed zeros,
    // short and long texts, and NaN on both sides
    const double cases[] = {0.0, -0.0, 1.0, 0.1, 1e-300, -123456.789012345678, kNaN};
    for (const auto& [r, c, d] : {std::array<const char*, 3>{"u1", "u1_cmd", "u1_dem"}, {"u3", "u3_cmd", "u3_dem"},
                                  {"du_y_mps2", "du_y_cmd_mps2", "du_y_dem_mps2"}, {"theta1_deg", "theta1_cmd_deg", ""},
                                  {"phi2_deg", "phi2_cmd_deg", ""}}) {
      const std::string name = r;
      const size_t realised = column(r), cmd = column(c), dem = column(d);
      ASSERT_LT(realised, names.size()) << name;
      ASSERT_LT(cmd, names.size()) << name;
      v[realised] = cases[rng() % std::size(cases)];
      v[cmd] = rng() % 3 == 0 ? -v[realised] : rng() % 2 ? v[realised] : cases[rng() % std::size(cases)];
      if (dem < names.size()) v[dem] = rng() % 3 == 0 ? v[cmd] : rng() % 2 ? v[realised] : -v[realised];
    }
    std::string row(text.RowChars(), '\0');
    row.resize(text.Write(v.data(), row.data()) - row.data());
    ASSERT_EQ(row, plain(v)) << "trial " << trial;
  }
}

// A stream that takes `room` bytes and then fails, as a full disk does.
struct FullAfter final : std::streambuf {
  std::streamsize room;
  explicit FullAfter(std::streamsize bytes) : room(bytes) {}
  std::streamsize xsputn(const char*, std::streamsize n) override {
    if (n > room) return room = 0;
    room -= n;
    return n;
  }
  int overflow(int c) override { return xsputn(nullptr, 1) == 1 ? c : traits_type::eof(); }
};

TEST(Telemetry, AFailedWriteStopsTheRunWithinThreeBlocks) {
  const auto parsed = ParseScene("[time]\nduration_s = 50000\n", "t.toml");
  ASSERT_TRUE(parsed.ok());
  const auto model = CompileScene(*parsed.value);
  ASSERT_TRUE(model.ok());
  FullAfter full(100000);  // the header and a few hundred rows
  std::ostream out(&full);
  TelemetryRecorder recorder(**model.value, &out);
  const RunResult r = aeroform::Run(**model.value, recorder, false);
  EXPECT_TRUE(recorder.write_failed());
  EXPECT_EQ(r.status, RunResult::Status::kStopped);
  // the thread writes a block while the next two fill (one handed over, one filling): the run
  // stops by the end of the third block at the latest
  EXPECT_LE(r.ticks_done, static_cast<int64_t>(3 * RowWriter::kRowsPerBlock));
  // and without the failure the recorder lets it run to its end
  std::ostringstream fine;
  TelemetryRecorder whole(**model.value, &fine);
  EXPECT_EQ(aeroform::Run(**model.value, whole, false).ticks_done, 50000);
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
  ASSERT_TRUE(AvoidanceOf(*model) && AvoidanceOf(*model)->flies());
  TelemetryRecorder recorder(*model, nullptr);
  const RunResult run = aeroform::Run(*model, recorder, false);
  const AvoidanceReport& plan = *AvoidanceOf(*model);
  EXPECT_NEAR(recorder.min_distance_m(), plan.planned_min_distance_m, 1e-4);
  EXPECT_NEAR(run.final_state.control_effort_s, -plan.linear->q, 1e-3 * -plan.linear->q);
}

TEST(AvoidanceRun, SlewLimitsMakeTheRealisedControlDifferFromThePlan) {
  const auto model = RepositoryScene("k1_avoid_linear");
  TelemetryRecorder recorder(*model, nullptr);
  const RunResult run = aeroform::Run(*model, recorder, false);
  const AvoidanceReport& plan = *AvoidanceOf(*model);
  // the plate needs seconds to reach α0 at t0: part of the first, strongest push is lost
  EXPECT_LT(run.final_state.control_effort_s, -plan.linear->q);
  EXPECT_LT(recorder.min_distance_m(), plan.planned_min_distance_m);
}

// Re-planning in flight (docs/methods.md, "Re-planning in flight").
const AvoidanceController& ControllerOf(const Model& model) {
  return dynamic_cast<const AvoidanceController&>(*model.controller);
}

TEST(AvoidanceReplan, FromAStateOnThePlanItFindsThePlanAgain) {
  // the rest of a ramp from any point of its own path is a ramp that ends in the same tangency:
  // re-planning from the state the plan predicts must give that ramp back
  const auto model = RepositoryScene("k1_avoid_replan");
  const AvoidanceReport& plan = *AvoidanceOf(*model);
  ASSERT_TRUE(plan.flies());
  const double w = model->orbit.omega_rad_s, b_x = model->b_x_mps2;
  const double t0 = plan.start_time_s, t_T = plan.linear->tangency_time_s;
  const Vector6d rel0 = model->x0_O[1] - model->x0_O[0];
  AvoidanceProblem p;
  p.omega_rad_s = w;
  p.b_x_mps2 = b_x;
  const Vector4d s_t0 = InPlaneOf(HcwTransition(w, t0) * rel0);
  for (const double t : {t0 + 60.0, 0.5 * (t0 + t_T), t_T - 200.0}) {
    const Vector4d s = LinearLawState(p, s_t0, plan.linear->u0, t_T - t0, t - t0);
    const Vector6d free = HcwTransition(w, t) * rel0;  // y is not controlled
    const Vector6d rel = (Vector6d() << s(0), free(1), s(2), s(1), free(4), s(3)).finished();
    const auto memory = ControllerOf(*model).Replan(*model, nullptr, t, rel);
    ASSERT_TRUE(memory);
    EXPECT_EQ(memory->replans, 1) << t;
    EXPECT_EQ(memory->failures, 0) << t;
    EXPECT_NEAR(memory->law.u0, plan.PlannedU(w, b_x, t), 1e-9) << t;
    EXPECT_NEAR(memory->law.end_s, t_T, 1e-6) << t;
    EXPECT_LT(memory->max_correction_u, 1e-9) << t;
    // the new plan's path starts where the satellite is and ends on the zone
    ASSERT_FALSE(memory->path_O->empty());
    EXPECT_LT((memory->path_O->front() - rel.head<3>()).norm(), 1e-9) << t;
    EXPECT_NEAR(std::hypot(memory->tangency_point_O->x(), memory->tangency_point_O->z()), plan.zone_radius_m, 1e-6);
  }
}

struct Flight {
  double min_distance_m, effort_s;
  bool violated;
  int replans;
};
Flight Fly(const std::shared_ptr<const Model>& model) {
  TelemetryRecorder recorder(*model, nullptr);
  const RunResult run = aeroform::Run(*model, recorder, false);
  const auto* memory = dynamic_cast<const AvoidanceMemory*>(run.final_state.controller_memory.get());
  return {recorder.min_distance_m(), run.final_state.control_effort_s, recorder.zone_violated(),
          memory ? memory->replans : 0};
}

TEST(AvoidanceReplan, KeepsTheSlewLimitedFlightOutOfTheZone) {
  for (const char* type : {"avoid_linear", "avoid_optimal"}) {
    const std::string set_type = std::string("controller.type=\"") + type + "\"";
    const auto closed = RepositoryScene("k1_avoid_replan", {set_type});
    const auto open = RepositoryScene("k1_avoid_replan", {set_type, "controller.avoid.replan_interval_s=0"});
    const Flight c = Fly(closed), o = Fly(open);
    const double radius = closed->zone_radius_m;
    // the same plan flown open loop enters: the slew-limited plate loses part of the first push
    EXPECT_TRUE(o.violated) << type;
    EXPECT_LT(o.min_distance_m, radius - 0.01) << type;
    // re-planned every 60 s it stays out, for about as much effort as the plan's own
    EXPECT_FALSE(c.violated) << type;
    EXPECT_GE(c.min_distance_m, radius - closed->zone_tolerance_m) << type;
    EXPECT_GT(c.replans, 20) << type;
    const double q_plan = type == std::string("avoid_linear") ? -AvoidanceOf(*closed)->linear->q
                                                              : AvoidanceOf(*closed)->optimal_free_t->control.cost_s;
    EXPECT_LT(c.effort_s, 1.1 * q_plan) << type;
  }
}

TEST(AvoidanceReplan, WithInstantSlewsThereIsNothingToCorrect) {
  const auto model = RepositoryScene("k1_avoid_replan", {"satellites.sat1.max_angular_accel_deg_s2=1e9",
                                                         "satellites.sat2.max_angular_accel_deg_s2=1e9"});
  TelemetryRecorder recorder(*model, nullptr);
  const RunResult run = aeroform::Run(*model, recorder, false);
  const auto* memory = dynamic_cast<const AvoidanceMemory*>(run.final_state.controller_memory.get());
  ASSERT_NE(memory, nullptr);
  EXPECT_GT(memory->replans, 20);
  // only the step's held mean differs from the ramp: corrections of order u0·(step/τ)² at most
  EXPECT_LT(memory->max_correction_u, 1e-5);
  EXPECT_NEAR(recorder.min_distance_m(), AvoidanceOf(*model)->planned_min_distance_m, 1e-4);
}

TEST(AvoidanceReplan, TheStateCarriesThePlanSoAStateGivesOneCommand) {
  // two copies of a state part-way through the manoeuvre step alike, re-plans included
  const auto model = RepositoryScene("k1_avoid_replan");
  State a = InitialState(*model);
  while (model->TimeOf(a.tick) < AvoidanceOf(*model)->start_time_s + 130.0) Step(*model, a);
  ASSERT_NE(a.controller_memory, nullptr);
  State b = a;
  for (int i = 0; i < 200; ++i) {
    const StepRecord ra = Step(*model, a), rb = Step(*model, b);
    ASSERT_EQ(ra.x_O[1], rb.x_O[1]);
    ASSERT_EQ(ra.u_dem(0), rb.u_dem(0));
  }
  EXPECT_EQ(a.sat[1].x_O, b.sat[1].x_O);
}

TEST(AvoidanceRun, NoEntryNoManoeuvre) {
  const auto model = RepositoryScene("k1_avoid_linear_340km");
  ASSERT_TRUE(AvoidanceOf(*model));
  EXPECT_FALSE(AvoidanceOf(*model)->prediction.entered);
  EXPECT_FALSE(AvoidanceOf(*model)->flies());
  TelemetryRecorder recorder(*model, nullptr);
  const RunResult run = aeroform::Run(*model, recorder, false);
  EXPECT_EQ(run.final_state.control_effort_s, 0.0);
  EXPECT_NEAR(recorder.min_distance_m(), AvoidanceOf(*model)->prediction.closest_approach_m, 1e-3);
}

}  // namespace
}  // namespace aeroform
