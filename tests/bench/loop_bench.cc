// The fixed-step loop: one orbit of the demo scene at a 1 s step, without and with telemetry.
#include <benchmark/benchmark.h>

#include <sstream>
#include <string>
#include <vector>

#include "engine/core/sim.h"
#include "engine/output/telemetry.h"
#include "engine/scene/scene.h"

namespace {

// The demo (plates turning all orbit long), or with `controller` set (e.g. "none": plates held).
std::shared_ptr<const aeroform::Model> DemoModel(const std::string& controller = "") {
  std::vector<std::string> overrides;
  if (!controller.empty()) overrides.push_back("controller.type=" + controller);
  auto parsed = aeroform::LoadScene(AEROFORM_SOURCE_DIR "/scenes/demo.toml", overrides);
  if (!parsed.ok()) std::abort();
  auto model = aeroform::CompileScene(*parsed.value);
  if (!model.ok()) std::abort();
  return *model.value;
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

}  // namespace

BENCHMARK_MAIN();
