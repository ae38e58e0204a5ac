// The fixed-step loop: one orbit of the demo scene at a 1 s step, without and with telemetry;
// one orbit of the avoidance and LQR scenes; compiling (planning, designing) them.
#include <benchmark/benchmark.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "engine/core/sim.h"
#include "engine/lqr/allocation.h"
#include "engine/output/telemetry.h"
#include "engine/scene/scene.h"
#include "engine/scene/study.h"
#include "engine/study/study.h"

namespace {

// A repository scene compiled with overrides.
std::shared_ptr<const aeroform::Model> SceneModel(const std::string& stem, const std::vector<std::string>& overrides = {}) {
  auto parsed = aeroform::LoadScene(AEROFORM_SOURCE_DIR "/scenes/" + stem + ".toml", overrides);
  if (!parsed.ok()) std::abort();
  auto model = aeroform::CompileScene(*parsed.value);
  if (!model.ok()) std::abort();
  return *model.value;
}

// The demo (plates turning all orbit long), or with `controller` set (e.g. "none": plates held).
std::shared_ptr<const aeroform::Model> DemoModel(const std::string& controller = "") {
  if (controller.empty()) return SceneModel("demo");
  return SceneModel("demo", {"controller.type=" + controller});
}

// One orbit without I/O; `controller` empty: the demo's script (plates turning all orbit).
void OrbitNoIo(benchmark::State& st, const std::string& controller) {
  const auto model = DemoModel(controller);
  aeroform::RunObserver none;
  for (auto _ : st) {
    const aeroform::RunResult r = aeroform::Run(*model, none, false);
    benchmark::DoNotOptimize(r.final_state.sat[1].x_O.data());
  }
  st.counters["sim_s_per_wall_s"] = benchmark::Counter(
      model->TimeOf(model->n_ticks) * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["steps"] = static_cast<double>(model->n_ticks);
}
BENCHMARK_CAPTURE(OrbitNoIo, turning_plates, std::string())->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(OrbitNoIo, held_plates, std::string("none"))->Unit(benchmark::kMicrosecond);

void BM_OrbitWithTelemetry(benchmark::State& st) {
  const auto model = DemoModel();
  for (auto _ : st) {
    std::ostringstream out;
    aeroform::TelemetryRecorder recorder(*model, &out);
    aeroform::Run(*model, recorder, false);
    benchmark::DoNotOptimize(out.str().size());
  }
  st.counters["sim_s_per_wall_s"] = benchmark::Counter(
      model->TimeOf(model->n_ticks) * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OrbitWithTelemetry)->Unit(benchmark::kMicrosecond);

// One orbit of a repository scene without I/O (the avoidance plan and the LQR allocation per step).
void SceneOrbit(benchmark::State& st, const std::string& stem) {
  const auto model = SceneModel(stem, {"time.duration_orbits=1"});
  aeroform::RunObserver none;
  for (auto _ : st) {
    const aeroform::RunResult r = aeroform::Run(*model, none, false);
    benchmark::DoNotOptimize(r.final_state.sat[1].x_O.data());
  }
  st.counters["steps"] = static_cast<double>(model->n_ticks);
}
BENCHMARK_CAPTURE(SceneOrbit, avoid_linear, std::string("k1_avoid_linear"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(SceneOrbit, lqr, std::string("k2_lqr_reconfiguration"))->Unit(benchmark::kMillisecond);

// One allocation (docs/models.md §5.1) over a grid of demands: inside the region, in the gap and
// beyond it, in both modes; and building an allocator's tables, once per controller.
void BM_Allocate(benchmark::State& st) {
  const aeroform::Allocator a(aeroform::PlateSurface{});
  std::vector<Eigen::Vector3d> demands;
  for (int i = 0; i <= 20; ++i) {
    for (int j = 0; j <= 20; ++j) {
      const double l = 1.2 * a.LimitLateral() * j / 20, dir = 0.9 * j;
      demands.emplace_back(a.LimitU1() * (-1.0 + 2.0 * i / 20), l * std::cos(dir), l * std::sin(dir));
    }
  }
  size_t k = 0;
  for (auto _ : st) {
    const auto mode = k % 2 ? aeroform::AllocationMode::kNearest : aeroform::AllocationMode::kThesis;
    const aeroform::Allocation al = a.Allocate(demands[k++ % demands.size()], mode);
    benchmark::DoNotOptimize(al.sat1.theta_rad);
  }
}
BENCHMARK(BM_Allocate)->Unit(benchmark::kMicrosecond);

// (a new surface every time: the process keeps the tables of the last few it built)
void BM_AllocatorTables(benchmark::State& st) {
  double eta = 0.1;
  for (auto _ : st) {
    const aeroform::Allocator a(aeroform::PlateSurface{0.1, eta += 1e-9});
    benchmark::DoNotOptimize(a.LimitU1());
  }
}
BENCHMARK(BM_AllocatorTables)->Unit(benchmark::kMillisecond);

// Another controller of a surface already built: what a study pays per point.
void BM_AllocatorOfAKnownSurface(benchmark::State& st) {
  for (auto _ : st) {
    const aeroform::Allocator a(aeroform::PlateSurface{});
    benchmark::DoNotOptimize(a.LimitU1());
  }
}
BENCHMARK(BM_AllocatorOfAKnownSurface)->Unit(benchmark::kMicrosecond);

// Simulated orbits per CPU second of the perturbed truth (CVODE, J2, GOST) with the LQR, no frames:
// with and without the linear twin beside it, and the propagation alone (gravity, 10 s steps).
void PerturbedOrbit(benchmark::State& st, const std::string& stem, const std::vector<std::string>& overrides) {
  std::vector<std::string> all = overrides;
  all.push_back("time.duration_orbits=1");
  const auto model = SceneModel(stem, all);
  aeroform::RunObserver none;
  for (auto _ : st) {
    const aeroform::RunResult r = aeroform::Run(*model, none, false);
    if (r.status != aeroform::RunResult::Status::kComplete) std::abort();
    benchmark::DoNotOptimize(r.final_state.sat[1].x_O.data());
  }
  st.counters["orbits_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(PerturbedOrbit, lqr_with_twin, std::string("k2_perturbed_reconfiguration"), {})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(PerturbedOrbit, lqr, std::string("k2_perturbed_reconfiguration"), {"run.linear_twin=false"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(PerturbedOrbit, free_flight, std::string("j2_free_flight"), {"run.linear_twin=false"})
    ->Unit(benchmark::kMillisecond);

// Compiling a scene: for avoidance the whole plan (prediction, Newton, root search, optimum),
// for LQR the Riccati solution and the covariance check of one selection-study point.
void SceneCompile(benchmark::State& st, const std::string& stem) {
  auto parsed = aeroform::LoadScene(AEROFORM_SOURCE_DIR "/scenes/" + stem + ".toml");
  if (!parsed.ok()) std::abort();
  for (auto _ : st) {
    auto model = aeroform::CompileScene(*parsed.value);
    benchmark::DoNotOptimize(model.value.has_value());
  }
}
BENCHMARK_CAPTURE(SceneCompile, avoid_linear, std::string("k1_avoid_linear"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(SceneCompile, lqr_design, std::string("k2_lqr_selection_base"))->Unit(benchmark::kMillisecond);
// the time-optimal problems of [C]: joint and both sequential stages, solved and verified
BENCHMARK_CAPTURE(SceneCompile, thrust_variant1, std::string("c_variant1_joint"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(SceneCompile, thrust_variant3, std::string("c_variant3_joint"))->Unit(benchmark::kMillisecond);

// Study points per second on 1 and 2 threads: the 200-sample Monte Carlo avoidance study cut to 40.
void StudyPoints(benchmark::State& st) {
  const std::vector<std::string> forty = {"study.samples=40"};
  auto parsed = aeroform::LoadScene(AEROFORM_SOURCE_DIR "/scenes/k1_avoid_monte_carlo.toml", forty);
  const auto plan = aeroform::CompileStudy(*parsed.value);
  if (!plan.ok()) std::abort();
  for (auto _ : st) {
    const auto table = aeroform::RunStudy(*plan.value, static_cast<int>(st.range(0)));
    benchmark::DoNotOptimize(table.value->rows.size());
  }
  st.counters["points_per_s"] =
      benchmark::Counter(static_cast<double>(plan.value->values.size() * st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(StudyPoints)->ArgName("jobs")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
