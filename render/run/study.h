#pragma once
// A study run whole or one shard of it, and shards merged into the whole study's outputs.
#include <string>
#include <vector>

#include "engine/scene/scene.h"
#include "engine/scene/study.h"
#include "engine/study/study.h"
#include "render/dashboard/study_chart.h"
#include "render/run/report.h"

namespace aeroform::run {

struct RunRequest;

/// Runs a study scene: study.csv, chart.png (when the request renders), summary.json and
/// scene.resolved.toml in the folder, or with a shard its slice into DIR/shard-I-of-N/
/// (shard.json, summary.json, scene.resolved.toml). Uses the request's folder, jobs, render and shard.
Report RunStudyScene(const ParsedScene& scene, const std::string& scene_path, const RunRequest& request);

/// What chart.png of a study draws: its view's size, its plan's keys, limits and axes, and the
/// selected point.
dashboard::StudyChartOptions StudyChartOptionsOf(const StudyPlan& plan, const StudyTable& table, const ViewSpec& view);

/// Assembles shard folders (or folders holding shard-I-of-N/ folders) into the outputs of a whole
/// run of the study, byte for byte but for summary.json's timings.
Report MergeStudy(const std::vector<std::string>& inputs, const std::string& out_dir, bool render);

}  // namespace aeroform::run
