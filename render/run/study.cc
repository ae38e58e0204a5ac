#include "render/run/study.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "engine/core/version.h"
#include "engine/io/files.h"
#include "engine/scene/study.h"
#include "engine/study/study.h"
#include "render/dashboard/study_chart.h"
#include "render/offscreen/offscreen.h"
#include "render/run/run.h"

namespace aeroform::run {
namespace {

namespace fs = std::filesystem;

std::string ShardFolder(const StudyShard& s) {
  return "shard-" + std::to_string(s.index) + "-of-" + std::to_string(s.count);
}

// summary.json of a study or shard, and the report of what its folder holds (`written` and the
// summary and resolved scene); throws IoError.
Report WriteStudySummary(const fs::path& dir, const nlohmann::ordered_json& summary, const StudyPlan& plan,
                         const StudyTable& t, std::vector<std::string> written) {
  Report report;
  report.dir = dir;
  report.summary_json = summary.dump(2) + "\n";
  WriteFileAtomic(dir / "summary.json", report.summary_json);
  report.written = std::move(written);
  report.written.insert(report.written.end(), {"summary.json", "scene.resolved.toml"});
  report.flew = true;
  report.study = true;
  report.name = plan.name;
  report.points = static_cast<int64_t>(t.x.size());
  report.parameter = t.parameter;
  return report;
}

}  // namespace

dashboard::StudyChartOptions StudyChartOptionsOf(const StudyPlan& plan, const StudyTable& t, const ViewSpec& view) {
  dashboard::StudyChartOptions chart{static_cast<int>(view.width_px), static_cast<int>(view.height_px),
                                     plan.chart, plan.feasible, plan.transition_label, plan.limits,
                                     plan.axis1, plan.axis2, plan.log1, plan.log2, std::nullopt,
                                     plan.monte_carlo};
  const StudySelection best = SelectBest(t, plan);
  if (best.found) chart.best = best.point;
  return chart;
}

namespace {

// The outputs of a whole study, from its table: what `run` and `merge` both write; throws IoError.
Report WriteStudyOutputs(const fs::path& dir, const StudyPlan& plan, const StudyTable& t, const SceneSpec& spec,
                      const std::string& scene_path, bool render, const nlohmann::ordered_json& timings) {
  const ViewSpec& view = spec.view;
  PrepareOutputDir(dir);
  WriteFileAtomic(dir / "scene.resolved.toml", ResolvedToml(spec));
  WriteFileAtomic(dir / "study.csv", StudyCsv(t));
  if (render) {
    const dashboard::StudyChartOptions chart = StudyChartOptionsOf(plan, t, view);
    try {
      WriteFileAtomic(dir / "chart.png",
                      offscreen::RenderPng([&](text::GlyphAtlas& atlas) { return dashboard::StudyChart(t, chart, atlas); },
                                chart.width_px, chart.height_px));
    } catch (const IoError&) {
      throw;
    } catch (const std::runtime_error& e) {
      return Report().Fail(Outcome::kFailed, std::string("cannot render: ") + e.what());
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
  std::vector<std::string> written = {"study.csv"};
  if (render) written.push_back("chart.png");
  return WriteStudySummary(dir, j, plan, t, std::move(written));
}

// One shard's slice of a study; throws IoError.
Report WriteShard(const fs::path& dir, const StudyPlan& plan, const StudyTable& t, const StudyShard& shard,
                  const ParsedScene& scene, const std::string& scene_path, const nlohmann::ordered_json& timings) {
  const std::string resolved = ResolvedToml(scene.spec);
  PrepareOutputDir(dir);
  WriteFileAtomic(dir / "scene.resolved.toml", resolved);
  WriteFileAtomic(dir / "shard.json", ShardJson(t, shard, plan.values.size(), scene_path,
                                                fs::absolute(scene_path).lexically_normal().string(), resolved));
  nlohmann::ordered_json j;
  j["status"] = "complete";
  j["scene"] = {{"name", plan.name}, {"kind", "study"}, {"file", scene_path}};
  j["shard"] = {{"index", shard.index}, {"count", shard.count}, {"points", t.points}};
  j["timings"] = timings;
  j["versions"] = {{"aeroform", Version()}};
  return WriteStudySummary(dir, j, plan, t, {"shard.json"});
}

}  // namespace

Report RunStudyScene(const ParsedScene& scene, const std::string& scene_path, const RunRequest& request) {
  const auto plan = CompileStudy(scene);
  if (!plan.ok()) return Report().Reject(plan.diagnostics);
  const std::optional<StudyShard> shard = request.shard;
  if (shard && !(shard->count > 0 && shard->index < shard->count)) {
    return Report().Fail(Outcome::kBadInput, "--shard " + std::to_string(shard->index) + "/" + std::to_string(shard->count) +
                                                 ": expected I/N with 0 <= I < N, e.g. --shard 0/4");
  }
  const int jobs = JobsOrCores(request.jobs);
  const auto table = RunStudy(*plan.value, jobs, {}, shard.value_or(StudyShard{}));
  if (!table.ok()) return Report().Reject(table.diagnostics);
  fs::path dir = request.out_dir.empty() ? DefaultOutputDir(scene_path) : request.out_dir;
  const StudyTable& t = *table.value;
  const nlohmann::ordered_json timings = {{"wall_s", t.wall_s}, {"jobs", jobs}};
  Report report;
  try {
    report = shard ? WriteShard(dir / ShardFolder(*shard), *plan.value, t, *shard, scene, scene_path, timings)
                   : WriteStudyOutputs(dir, *plan.value, t, scene.spec, scene_path, request.render, timings);
  } catch (const IoError& e) {
    return Report().Fail(Outcome::kIo, e.what());
  }
  report.jobs = jobs;
  report.wall_s = t.wall_s;
  return report;
}

namespace {

// The shard.json files of the inputs: each a shard folder, or a folder of shard-I-of-N/ folders.
Result<std::vector<fs::path>> ShardFiles(const std::vector<std::string>& inputs) {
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
    if (found.empty()) {
      return Result<std::vector<fs::path>>::Fail(
          input + (fs::exists(in) ? ": neither a shard folder (shard.json) nor a folder of shard-I-of-N/ folders"
                                  : ": no such folder"));
    }
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
  }
  return Result<std::vector<fs::path>>::Of(std::move(files));
}

}  // namespace

Report MergeStudy(const std::vector<std::string>& inputs, const std::string& out_dir, bool render) {
  const auto files = ShardFiles(inputs);
  if (!files.ok()) return Report().Reject(files.diagnostics);
  std::vector<ShardFile> shards;
  for (const fs::path& f : *files.value) {
    const std::optional<std::string> text = ReadFileText(f);
    if (!text) return Report().Fail(Outcome::kBadInput, "cannot read '" + f.string() + "'");
    auto shard = ParseShard(*text, f.string());
    if (!shard.ok()) return Report().Reject(shard.diagnostics);
    shards.push_back(std::move(*shard.value));
  }
  // the study as the shards ran it: its resolved scene, read where its file was
  const ShardFile& first = shards.front();
  auto scene = ParseScene(first.scene_toml, first.scene_file_absolute);
  if (!scene.ok()) return Report().Reject(scene.diagnostics);
  const auto plan = CompileStudy(*scene.value);
  if (!plan.ok()) return Report().Reject(plan.diagnostics);
  const auto table = MergeShards(*plan.value, shards);
  if (!table.ok()) return Report().Fail(Outcome::kBadInput, table.diagnostics.front().message);
  Report report;
  try {
    report = WriteStudyOutputs(fs::path(out_dir), *plan.value, *table.value, scene.value->spec, first.scene_file, render,
                               {{"merged_shards", shards.size()}});
  } catch (const IoError& e) {
    return Report().Fail(Outcome::kIo, e.what());
  }
  report.merged_shards = static_cast<int64_t>(shards.size());
  return report;
}

}  // namespace aeroform::run
