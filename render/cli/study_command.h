#pragma once
// `aeroform run STUDY` (whole, or one shard of it) and `aeroform merge`.
#include <string>
#include <vector>

#include "engine/scene/scene.h"

namespace aeroform::cli {

struct StudyRunOptions {
  std::string out_dir;  // empty: out/<scene file stem>
  int jobs = 0;         // parallel points; 0: one per core
  bool render = true;   // chart.png
  bool quiet = false;
  std::string shard;    // "I/N", or empty for the whole study
};

/// Runs a study scene: study.csv, chart.png, summary.json and scene.resolved.toml in the folder,
/// or with a shard its slice into DIR/shard-I-of-N/ (shard.json, summary.json, scene.resolved.toml).
int RunStudyScene(const ParsedScene& scene, const std::string& scene_path, StudyRunOptions options);

/// Assembles shard folders (or folders holding shard-I-of-N/ folders) into the outputs of a whole
/// run of the study, byte for byte but for summary.json's timings.
int MergeStudy(const std::vector<std::string>& inputs, const std::string& out_dir, bool render, bool quiet);

}  // namespace aeroform::cli
