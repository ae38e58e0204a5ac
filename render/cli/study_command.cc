#include "render/cli/study_command.h"

#include <algorithm>
#include <iostream>
#include <nlohmann/json.hpp>

#include "engine/core/version.h"
#include "engine/io/files.h"
#include "engine/scene/study.h"
#include "engine/study/study.h"
#include "render/cli/common.h"
#include "render/cli/pipeline.h"
#include "render/dashboard/study_chart.h"

namespace aeroform::cli {
namespace {

namespace fs = std::filesystem;

// "I/N" with 0 <= I < N; false with a message if not.
bool ParseShardOption(const std::string& text, StudyShard& shard, std::string& error) {
  const auto pair = ParseWholePair(text, '/', 9);
  if (!pair || pair->second == 0 || pair->first >= pair->second) {
    error = "--shard " + text + ": expected I/N with 0 <= I < N, e.g. --shard 0/4";
    return false;
  }
  shard = {static_cast<size_t>(pair->first), static_cast<size_t>(pair->second)};
  return true;
}

std::string ShardFolder(const StudyShard& s) {
  return "shard-" + std::to_string(s.index) + "-of-" + std::to_string(s.count);
}

// The outputs of a whole study, from its table: what `run` and `merge` both write.
int WriteStudyOutputs(const fs::path& dir, const StudyPlan& plan, const StudyTable& t, const SceneSpec& spec,
                      const std::string& scene_path, bool render, const nlohmann::ordered_json& timings) {
  const ViewSpec& view = spec.view;
  PrepareOutputDir(dir);
  WriteFileAtomic(dir / "scene.resolved.toml", ResolvedToml(spec));
  WriteFileAtomic(dir / "study.csv", StudyCsv(t));
  if (render) {
    dashboard::StudyChartOptions chart{static_cast<int>(view.width_px), static_cast<int>(view.height_px),
                                       plan.chart, plan.feasible, plan.transition_label, plan.limits,
                                       plan.axis1, plan.axis2, plan.log1, plan.log2, std::nullopt,
                                       plan.monte_carlo};
    const StudySelection best = SelectBest(t, plan);
    if (best.found) chart.best = best.point;
    try {
      WriteFileAtomic(dir / "chart.png",
                      offscreen::RenderPng([&](text::GlyphAtlas& atlas) { return dashboard::StudyChart(t, chart, atlas); },
                                chart.width_px, chart.height_px));
    } catch (const IoError&) {
      throw;
    } catch (const std::runtime_error& e) {
      std::cerr << "aeroform: cannot render: " << e.what() << "\n";
      return kExitRunFailed;
    }
  }
  nlohmann::ordered_json j;
  j["status"] = "complete";
  j["scene"] = {{"name", plan.name}, {"kind", "study"}, {"file", scene_path}};
  // the base as the study names it, so that a merge elsewhere writes the same summary
  j["settings"] = {{"base", spec.study.base}, {"type", plan.monte_carlo ? "monte_carlo" : "sweep"},
                   {"parameter", t.parameter}, {"points", t.x.size()}, {"collect", t.columns}};
  j["results"] = StudyResults(t, plan);
  j["timings"] = timings;
  j["versions"] = {{"aeroform", Version()}};
  WriteFileAtomic(dir / "summary.json", j.dump(2) + "\n");
  return kExitOk;
}

}  // namespace

int RunStudyScene(const ParsedScene& scene, const std::string& scene_path, StudyRunOptions options) {
  const auto plan = CompileStudy(scene);
  if (!plan.ok()) {
    std::cerr << FormatAll(plan.diagnostics);
    return kExitBadInput;
  }
  StudyShard shard;
  std::string shard_error;
  if (!options.shard.empty() && !ParseShardOption(options.shard, shard, shard_error)) {
    std::cerr << "aeroform: " << shard_error << "\n";
    return kExitBadInput;
  }
  const int jobs = JobsOrCores(options.jobs);
  const auto table = RunStudy(*plan.value, jobs, {}, shard);
  if (!table.ok()) {
    std::cerr << FormatAll(table.diagnostics);
    return kExitBadInput;
  }
  fs::path dir = options.out_dir.empty() ? DefaultOutputDir(scene_path) : fs::path(options.out_dir);
  const StudyTable& t = *table.value;
  const std::string resolved = ResolvedToml(scene.spec);
  const nlohmann::ordered_json timings = {{"wall_s", t.wall_s}, {"jobs", jobs}};
  try {
    if (options.shard.empty()) {
      const int code = WriteStudyOutputs(dir, *plan.value, t, scene.spec, scene_path, options.render, timings);
      if (code != kExitOk) return code;
    } else {
      dir /= ShardFolder(shard);
      PrepareOutputDir(dir);
      WriteFileAtomic(dir / "scene.resolved.toml", resolved);
      WriteFileAtomic(dir / "shard.json", ShardJson(t, shard, plan.value->values.size(), scene_path,
                                                    fs::absolute(scene_path).lexically_normal().string(), resolved));
      nlohmann::ordered_json j;
      j["status"] = "complete";
      j["scene"] = {{"name", plan.value->name}, {"kind", "study"}, {"file", scene_path}};
      j["shard"] = {{"index", shard.index}, {"count", shard.count}, {"points", t.points}};
      j["timings"] = timings;
      j["versions"] = {{"aeroform", Version()}};
      WriteFileAtomic(dir / "summary.json", j.dump(2) + "\n");
    }
  } catch (const IoError& e) {
    std::cerr << "aeroform: " << e.what() << "\n";
    return kExitIo;
  }
  if (!options.quiet) {
    std::cout << "aeroform: " << scene.spec.name << ": " << t.x.size() << " points of " << t.parameter
              << (options.shard.empty() ? "" : " (shard " + options.shard + ")") << " in " << t.wall_s << " s ("
              << jobs << " jobs)\n"
              << "results in " << dir.string() << "/: "
              << (options.shard.empty() ? std::string("study.csv ") + (options.render ? "chart.png " : "")
                                        : std::string("shard.json "))
              << "summary.json scene.resolved.toml\n";
  }
  return kExitOk;
}

int MergeStudy(const std::vector<std::string>& inputs, const std::string& out_dir, bool render, bool quiet) {
  // each input is a shard folder, or a folder of shard-I-of-N/ folders
  std::vector<fs::path> files;
  for (const std::string& input : inputs) {
    const fs::path in(input);
    if (fs::is_regular_file(in / "shard.json")) {
      files.push_back(in / "shard.json");
      continue;
    }
    std::vector<fs::path> found;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(in, ec)) {
      const std::string name = e.path().filename().string();
      if (e.is_directory() && name.rfind("shard-", 0) == 0 && fs::is_regular_file(e.path() / "shard.json")) {
        found.push_back(e.path() / "shard.json");
      }
    }
    if (found.empty() && !fs::exists(in)) {
      std::cerr << "aeroform merge: " << input << ": no such folder\n";
      return kExitBadInput;
    }
    if (found.empty()) {
      std::cerr << "aeroform merge: " << input << ": neither a shard folder (shard.json) nor a folder of shard-I-of-N/ folders\n";
      return kExitBadInput;
    }
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
  }
  std::vector<ShardFile> shards;
  for (const fs::path& f : files) {
    const std::optional<std::string> text = ReadText(f);
    if (!text) {
      std::cerr << "aeroform merge: cannot read '" << f.string() << "'\n";
      return kExitBadInput;
    }
    auto shard = ParseShard(*text, f.string());
    if (!shard.ok()) {
      std::cerr << FormatAll(shard.diagnostics);
      return kExitBadInput;
    }
    shards.push_back(std::move(*shard.value));
  }
  // the study as the shards ran it: its resolved scene, read where its file was
  const ShardFile& first = shards.front();
  auto scene = ParseScene(first.scene_toml, first.scene_file_absolute);
  if (!scene.ok()) {
    std::cerr << FormatAll(scene.diagnostics);
    return kExitBadInput;
  }
  const auto plan = CompileStudy(*scene.value);
  if (!plan.ok()) {
    std::cerr << FormatAll(plan.diagnostics);
    return kExitBadInput;
  }
  const auto table = MergeShards(*plan.value, shards);
  if (!table.ok()) {
    std::cerr << "aeroform merge: " << table.diagnostics.front().message << "\n";
    return kExitBadInput;
  }
  const fs::path dir(out_dir);
  try {
    const int code = WriteStudyOutputs(dir, *plan.value, *table.value, scene.value->spec, first.scene_file, render,
                                       {{"merged_shards", shards.size()}});
    if (code != kExitOk) return code;
  } catch (const IoError& e) {
    std::cerr << "aeroform: " << e.what() << "\n";
    return kExitIo;
  }
  if (!quiet) {
    std::cout << "aeroform: merged " << shards.size() << " shards, " << table.value->x.size() << " points of "
              << plan.value->name << "\nresults in " << dir.string() << "/: study.csv "
              << (render ? "chart.png " : "") << "summary.json scene.resolved.toml\n";
  }
  return kExitOk;
}

}  // namespace aeroform::cli
