// Frames per stage at 1280×720 and 1920×1080, with and without anti-aliasing: compose (snapshot →
// draw list), draw (GL, until finished), read back, encode (PNG level 1, no filter). A frame is
// drawn after the one before it, as in a run, so that the renderer's kept regions redraw what a
// frame changes (kept:1), or with regions redrawn whole (kept:0).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <optional>
#include <stdexcept>

#include "render/gl/gl.h"
#include "engine/core/sim.h"
#include "engine/scene/scene.h"
#include "render/dashboard/dashboard.h"
#include "render/gl/context.h"
#include "render/gl/renderer.h"
#include "render/image/image.h"

namespace {

using namespace aeroform;

// A scene run up to a frame, with every frame observed (a realistic trail): the demo up to
// mid-orbit, or AEROFORM_BENCH_SCENE (a path) up to AEROFORM_BENCH_FRACTION of its frames (0.5).
struct Fixture {
  std::shared_ptr<const Model> model;
  dashboard::ViewOptions view;  // the scene's, drawn at each benchmark's size
  std::unique_ptr<gl::Context> context;
  std::unique_ptr<text::GlyphAtlas> atlas;
  std::vector<Snapshot> snapshots;

  Fixture() {
    const char* scene = std::getenv("AEROFORM_BENCH_SCENE");
    const char* fraction = std::getenv("AEROFORM_BENCH_FRACTION");
    auto parsed = LoadScene(scene ? scene : AEROFORM_SOURCE_DIR "/scenes/demo.toml");
    if (!parsed.value) throw std::runtime_error(FormatAll(parsed.diagnostics));
    model = *CompileScene(*parsed.value).value;
    view = dashboard::ViewOptionsOf(parsed.value->spec.view);
    context = std::move(gl::CreateContext().value.value());
    atlas = std::make_unique<text::GlyphAtlas>(text::AssetsDir());
    State s = InitialState(*model);
    const double upto = fraction ? std::strtod(fraction, nullptr) : 0.5;
    if (!(upto > 0 && upto <= 1)) throw std::runtime_error("AEROFORM_BENCH_FRACTION must be in (0, 1]");
    const auto frames = static_cast<int64_t>(upto * static_cast<double>(model->FrameCount()));
    for (int64_t f = 0; f < frames; ++f) {
      snapshots.push_back(MakeSnapshot(*model, s, f));
      for (int k = 0; k < model->frame_interval_steps && s.tick < model->n_ticks; ++k) {
        Step(*model, s);
      }
    }
  }

  dashboard::ViewOptions View(int width_px, int height_px) const {
    dashboard::ViewOptions v = view;
    v.width_px = width_px;
    v.height_px = height_px;
    return v;
  }
};

// One frame drawn until finished: a function of its own, so that callgrind can count the
// instructions of the drawing alone (docs/performance.md).
[[gnu::noinline]] void DrawUntilFinished(gl::Renderer& renderer, const draw::DrawList& list) {
  renderer.Draw(list);
  glFinish();
}

Fixture& Shared() {
  static Fixture f;
  return f;
}

// The frame before, drawn untimed (and uncounted by callgrind) before each timed frame.
void DrawBefore(benchmark::State& st, gl::Renderer& renderer, const draw::DrawList& before) {
  st.PauseTiming();
  renderer.Draw(before);
  glFinish();
  st.ResumeTiming();
}

void BM_Frame(benchmark::State& st) {
  Fixture& fx = Shared();
  const int w = static_cast<int>(st.range(0)), h = static_cast<int>(st.range(1));
  // aa: 0 none, 1 analytic, 2 analytic and 4× multisampling
  const gl::Antialiasing aa{st.range(2) >= 1, st.range(2) == 2 ? 4 : 0};
  auto renderer = std::move(gl::Renderer::Create(w, h, aa, *fx.atlas).value.value());
  renderer->set_retained(st.range(4) != 0);
  dashboard::Dashboard dash(fx.View(w, h), *fx.atlas);
  for (const Snapshot& s : fx.snapshots) dash.Observe(s);
  const draw::DrawList before = dash.Compose(fx.snapshots[fx.snapshots.size() > 1 ? fx.snapshots.size() - 2 : 0]);
  image::Rgba8 frame{w, h, {}};  // as the run's frame pipeline reads back and encodes
  // llvmpipe compiles its shader variants on first use; drawn outside DrawUntilFinished, which
  // callgrind counts
  renderer->Draw(dash.Compose(fx.snapshots.back()));
  glFinish();
  double compose_s = 0, draw_s = 0, read_s = 0, encode_s = 0;
  using clock = std::chrono::steady_clock;
  for (auto _ : st) {
    DrawBefore(st, *renderer, before);
    const auto t0 = clock::now();
    draw::DrawList list = dash.Compose(fx.snapshots.back());
    if (st.range(3) != 0) list.items.clear();  // the floor: clear, read back, encode
    const auto t1 = clock::now();
    DrawUntilFinished(*renderer, list);
    const auto t2 = clock::now();
    renderer->ReadRgba(frame.pixels);
    const auto t3 = clock::now();
    benchmark::DoNotOptimize(image::EncodePng(frame).size());
    const auto t4 = clock::now();
    compose_s += std::chrono::duration<double>(t1 - t0).count();
    draw_s += std::chrono::duration<double>(t2 - t1).count();
    read_s += std::chrono::duration<double>(t3 - t2).count();
    encode_s += std::chrono::duration<double>(t4 - t3).count();
  }
  const double n = static_cast<double>(st.iterations());
  st.counters["compose_ms"] = 1e3 * compose_s / n;
  st.counters["draw_ms"] = 1e3 * draw_s / n;
  st.counters["read_ms"] = 1e3 * read_s / n;
  st.counters["encode_ms"] = 1e3 * encode_s / n;
}
BENCHMARK(BM_Frame)
    ->ArgNames({"w", "h", "aa", "empty", "kept"})
    ->Args({1280, 720, 0, 1, 1})
    ->Args({1280, 720, 0, 0, 1})
    ->Args({1280, 720, 1, 0, 0})
    ->Args({1280, 720, 1, 0, 1})
    ->Args({1280, 720, 2, 0, 0})
    ->Args({1920, 1080, 0, 0, 1})
    ->Args({1920, 1080, 1, 0, 1})
    ->Args({1920, 1080, 2, 0, 0})
    ->Unit(benchmark::kMillisecond);

// A 1280×720 frame's compose and draw after a history of 1, 10 and 50 orbits of the demo (every
// frame observed), drawn after the frame before it: issue 21 asks for a cost that does not grow
// with the history.
void BM_FrameAtHistory(benchmark::State& st) {
  Fixture& fx = Shared();
  const std::vector<std::string> overrides = {"time.duration_orbits=" + std::to_string(st.range(0))};
  auto parsed = LoadScene(AEROFORM_SOURCE_DIR "/scenes/demo.toml", overrides);
  const std::shared_ptr<const Model> model = *CompileScene(*parsed.value).value;
  dashboard::Dashboard dash(dashboard::ViewOptionsOf(parsed.value->spec.view), *fx.atlas);
  State s = InitialState(*model);
  Snapshot before, last;
  for (int64_t f = 0; f < model->FrameCount(); ++f) {
    before = last;
    last = MakeSnapshot(*model, s, f);
    dash.Observe(last);
    for (int k = 0; k < model->frame_interval_steps && s.tick < model->n_ticks; ++k) Step(*model, s);
  }
  auto renderer = std::move(gl::Renderer::Create(1280, 720, {true, 0}, *fx.atlas).value.value());
  renderer->set_retained(st.range(1) != 0);
  const draw::DrawList before_list = dash.Compose(before);
  double compose_s = 0, draw_s = 0;
  using clock = std::chrono::steady_clock;
  for (auto _ : st) {
    DrawBefore(st, *renderer, before_list);
    const auto t0 = clock::now();
    const draw::DrawList list = dash.Compose(last);
    const auto t1 = clock::now();
    DrawUntilFinished(*renderer, list);
    const auto t2 = clock::now();
    compose_s += std::chrono::duration<double>(t1 - t0).count();
    draw_s += std::chrono::duration<double>(t2 - t1).count();
  }
  const double n = static_cast<double>(st.iterations());
  st.counters["compose_ms"] = 1e3 * compose_s / n;
  st.counters["draw_ms"] = 1e3 * draw_s / n;
  st.counters["frames_observed"] = static_cast<double>(model->FrameCount());
  size_t points = 0;
  for (const draw::Item& item : dash.Compose(last).items) {
    if (const auto* line = std::get_if<draw::Polyline>(&item.shape)) points += line->points.size();
  }
  st.counters["polyline_points"] = static_cast<double>(points);
}
BENCHMARK(BM_FrameAtHistory)
    ->ArgNames({"orbits", "kept"})
    ->ArgsProduct({{1, 10, 50}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

// What each new frame costs to lay out as a run goes on (Observe, which lays out the formation view,
// then Compose), over the last frames of a 1-, 10- and 50-orbit run: BM_FrameAtHistory composes one
// frame again, whose trail and plots were all kept, while here each frame adds a sample, and a
// view whose scale follows a drifting deputy projects its trail anew (scene 0 the demo, which
// drifts, 1 k2_lqr_reconfiguration, which settles).
void BM_LayoutAsTheRunGoes(benchmark::State& st) {
  Fixture& fx = Shared();
  const char* scenes[] = {"demo", "k2_lqr_reconfiguration"};
  const std::vector<std::string> overrides = {"time.duration_orbits=" + std::to_string(st.range(1))};
  auto parsed = LoadScene(std::string(AEROFORM_SOURCE_DIR "/scenes/") + scenes[st.range(0)] + ".toml", overrides);
  const std::shared_ptr<const Model> model = *CompileScene(*parsed.value).value;
  dashboard::Dashboard dash(dashboard::ViewOptionsOf(parsed.value->spec.view), *fx.atlas);
  State s = InitialState(*model);
  const int64_t timed = st.max_iterations, first = model->FrameCount() - timed;
  int64_t f = 0;
  auto next = [&] {
    const Snapshot snapshot = MakeSnapshot(*model, s, f++);
    for (int k = 0; k < model->frame_interval_steps && s.tick < model->n_ticks; ++k) Step(*model, s);
    return snapshot;
  };
  while (f < first) dash.Observe(next());
  double layout_s = 0;
  for (auto _ : st) {
    const Snapshot snapshot = next();
    const auto t0 = std::chrono::steady_clock::now();
    dash.Observe(snapshot);
    benchmark::DoNotOptimize(dash.Compose(snapshot).items.size());
    layout_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  st.counters["layout_ms"] = 1e3 * layout_s / static_cast<double>(st.iterations());
}
BENCHMARK(BM_LayoutAsTheRunGoes)
    ->ArgNames({"scene", "orbits"})
    ->ArgsProduct({{0, 1}, {1, 10, 50}})
    ->Iterations(100)
    ->Unit(benchmark::kMillisecond);

// Where a 1280×720 demo frame's drawing goes: the frame's items of one kind alone, drawn until
// finished (the kind is draw::Item::shape's index: 0 fills, 1 triangles, 2 polylines, 3 discs,
// 4 text, 5 meshes; 6 none, the clear alone).
void BM_DrawOneKind(benchmark::State& st) {
  Fixture& fx = Shared();
  auto renderer = std::move(gl::Renderer::Create(1280, 720, {true, 0}, *fx.atlas).value.value());
  dashboard::Dashboard dash(fx.View(1280, 720), *fx.atlas);
  for (const Snapshot& s : fx.snapshots) dash.Observe(s);
  draw::DrawList list = dash.Compose(fx.snapshots.back());
  const size_t kind = static_cast<size_t>(st.range(0));
  std::erase_if(list.items, [&](const draw::Item& item) { return item.shape.index() != kind; });
  list.regions.clear();  // their items are gone: the kind is drawn whole
  renderer->Draw(list);  // the warm-up, as in BM_Frame
  glFinish();
  for (auto _ : st) DrawUntilFinished(*renderer, list);
  st.counters["items"] = static_cast<double>(list.items.size());
  size_t points = 0;
  for (const draw::Item& item : list.items) {
    if (const auto* line = std::get_if<draw::Polyline>(&item.shape)) points += line->points.size();
  }
  if (points > 0) st.counters["polyline_points"] = static_cast<double>(points);
}
BENCHMARK(BM_DrawOneKind)->ArgName("kind")->DenseRange(0, 6)->Unit(benchmark::kMillisecond);

// A frame outside a process's --frames range: its steps, its snapshot and the dashboard's history,
// but no drawing. A split render into N ranges repeats this for the other ranges' frames.
void BM_SkippedFrame(benchmark::State& st) {
  Fixture& fx = Shared();
  std::optional<dashboard::Dashboard> dash;
  dash.emplace(dashboard::ViewOptions{1280, 720}, *fx.atlas);
  State s = InitialState(*fx.model);
  int64_t frame = 0;
  for (auto _ : st) {
    if (s.tick + fx.model->frame_interval_steps > fx.model->n_ticks) {  // start over at the end
      s = InitialState(*fx.model);
      dash.emplace(dashboard::ViewOptions{1280, 720}, *fx.atlas);
      frame = 0;
    }
    for (int k = 0; k < fx.model->frame_interval_steps; ++k) Step(*fx.model, s);
    dash->Observe(MakeSnapshot(*fx.model, s, ++frame));
  }
}
BENCHMARK(BM_SkippedFrame)->Unit(benchmark::kMicrosecond);

// The GL part of a 720p demo frame (draw and read back) on each back end, with a context of its
// own. Registered last: it leaves no context current for the benchmarks above.
void BM_BackendFrame(benchmark::State& st) {
  Fixture& fx = Shared();
  const auto all = {gl::Backend::kEgl, gl::Backend::kEglDevice, gl::Backend::kOsMesa};
  const gl::Backend backend = *(all.begin() + st.range(0));
  auto context = gl::CreateContext(gl::BackendName(backend));
  if (!context.ok()) {
    st.SkipWithError(context.Message().c_str());
    return;
  }
  st.SetLabel(std::string(gl::BackendName(backend)));
  auto renderer = std::move(gl::Renderer::Create(1280, 720, {true, 0}, *fx.atlas).value.value());
  renderer->set_retained(false);  // the same frame again: kept, it would change nothing
  dashboard::Dashboard dash(fx.View(1280, 720), *fx.atlas);
  for (const Snapshot& s : fx.snapshots) dash.Observe(s);
  const draw::DrawList list = dash.Compose(fx.snapshots.back());
  std::vector<uint8_t> rgb;
  for (auto _ : st) {
    renderer->Draw(list);
    renderer->ReadRgb(rgb);
    benchmark::DoNotOptimize(rgb.data());
  }
  st.counters["fps"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BackendFrame)->ArgName("backend")->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
