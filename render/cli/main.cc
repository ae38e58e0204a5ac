// aeroform: the command-line program, the one place where engine and render meet.
#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/sim.h"
#include "engine/output/files.h"
#include "engine/output/summary.h"
#include "engine/output/telemetry.h"
#include "engine/scene/scene.h"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitRunFailed = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitIo = 3;

// Loads and compiles a scene; prints the diagnostics and returns nothing when it is bad.
std::optional<std::pair<aeroform::ParsedScene, std::shared_ptr<const aeroform::Model>>> Load(
    const std::string& path, const std::vector<std::string>& overrides) {
  auto parsed = aeroform::LoadScene(path, overrides);
  if (!parsed.ok()) {
    std::cerr << aeroform::FormatAll(parsed.diagnostics);
    return std::nullopt;
  }
  auto compiled = aeroform::CompileScene(*parsed.value);
  if (!compiled.ok()) {
    std::cerr << aeroform::FormatAll(compiled.diagnostics);
    return std::nullopt;
  }
  return std::make_pair(std::move(*parsed.value), std::move(*compiled.value));
}

int Check(const std::string& scene_path, const std::vector<std::string>& overrides) {
  const auto loaded = Load(scene_path, overrides);
  if (!loaded) return kExitBadInput;
  std::cout << aeroform::ResolvedToml(loaded->first.spec);
  return kExitOk;
}

int RunScene(const std::string& scene_path, const std::vector<std::string>& overrides,
             std::string out_dir, bool quiet) {
  const auto loaded = Load(scene_path, overrides);
  if (!loaded) return kExitBadInput;
  const aeroform::ParsedScene& scene = loaded->first;
  const aeroform::Model& model = *loaded->second;
  if (out_dir.empty()) {
    out_dir = (std::filesystem::path("out") / std::filesystem::path(scene_path).stem()).string();
  }
  const std::filesystem::path dir(out_dir);
  try {
    aeroform::PrepareOutputDir(dir);
    aeroform::WriteFileAtomic(dir / "scene.resolved.toml", aeroform::ResolvedToml(scene.spec));

    // the loop, with telemetry streamed into a file that appears only when complete
    aeroform::AtomicFile telemetry(dir / "telemetry.csv");
    aeroform::TelemetryRecorder recorder(model, &telemetry.stream());
    const auto start = std::chrono::steady_clock::now();
    const aeroform::RunResult run = aeroform::Run(model, recorder, /*frames=*/false);
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    aeroform::SummaryInfo info;
    info.scene_file = scene_path;
    info.kind = scene.spec.kind;
    info.version = AEROFORM_VERSION;
    info.simulation_s = wall_s;
    info.min_distance_m = recorder.min_distance_m();
    info.min_distance_time_s = recorder.min_distance_time_s();
    info.valid_until_s = model.TimeOf(run.ticks_done);
    int code = kExitOk;
    switch (run.status) {
      case aeroform::RunResult::Status::kComplete:
        telemetry.Commit();
        break;
      case aeroform::RunResult::Status::kStopped:
        throw aeroform::IoError("cannot write '" + (dir / "telemetry.csv").string() + "'");
      case aeroform::RunResult::Status::kNonFinite:
        telemetry.Commit();  // every row written is valid
        info.status = "failed";
        info.message = "the state stopped being finite at t = " +
                       std::to_string(info.valid_until_s) + " s";
        code = kExitRunFailed;
        break;
    }
    aeroform::WriteFileAtomic(dir / "summary.json", aeroform::SummaryJson(model, run, info));
    if (!quiet) {
      std::cout << "aeroform: " << model.name << ": " << run.ticks_done << " steps ("
                << model.TimeOf(run.ticks_done) << " s) in " << wall_s << " s\n"
                << "results in " << dir.string() << "/: scene.resolved.toml telemetry.csv "
                << "summary.json\n";
    }
    if (code != kExitOk) std::cerr << "aeroform: " << info.message << "\n";
    return code;
  } catch (const aeroform::IoError& e) {
    std::cerr << "aeroform: " << e.what() << "\n";
    return kExitIo;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"aeroform: formation flying by aerodynamic forces, simulated and drawn"};
  app.set_version_flag("--version", std::string("aeroform ") + AEROFORM_VERSION);
  app.require_subcommand(1);

  std::string scene_path, out_dir;
  std::vector<std::string> overrides;
  bool no_render = false, quiet = false;

  CLI::App* run = app.add_subcommand("run", "run a scene into an output folder");
  run->add_option("SCENE", scene_path, "scene file (TOML)")->required();
  run->add_option("-o,--output", out_dir, "output folder (default out/<scene file stem>/)");
  run->add_option("--set", overrides, "override a scene key: KEY.PATH=VALUE (repeatable)");
  run->add_flag("--no-render", no_render, "skip frames (telemetry and summary only)");
  run->add_flag("-q,--quiet", quiet, "print nothing but errors");

  CLI::App* check = app.add_subcommand("check", "parse and validate a scene, print it resolved");
  check->add_option("SCENE", scene_path, "scene file (TOML)")->required();
  check->add_option("--set", overrides, "override a scene key: KEY.PATH=VALUE (repeatable)");

  CLI::App* schema = app.add_subcommand("schema", "print the scene keys as a Markdown table");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  if (run->parsed()) return RunScene(scene_path, overrides, out_dir, quiet);
  if (check->parsed()) return Check(scene_path, overrides);
  if (schema->parsed()) {
    std::cout << aeroform::SchemaMarkdown();
    return kExitOk;
  }
  return kExitBadInput;
}
