#pragma once
// The run service: a scene (a run or a study) flown into its output folder, with its frames,
// telemetry, summary, review page, contact sheet and video; split renders, resumed renders, a
// frame stream, pacing to the wall clock, a study's point flown alone. The program
// (render/cli/) and the Python module (python/src/) are adapters over it: it prints nothing and
// returns a Report (render/run/report.h).
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/sim.h"
#include "engine/external/external_controller.h"
#include "engine/scene/scene.h"
#include "engine/study/study.h"
#include "render/run/report.h"

namespace aeroform::run {

/// What to run and how. Option names in messages are the program's (--frames, --resume, ...).
struct RunRequest {
  std::filesystem::path out_dir;  // empty: out/<scene file stem>
  std::FILE* frame_stream = nullptr;  // frames as binary PPM (P6) here instead of PNG files (-o -)
  bool render = true;             // frames (a run) or chart.png (a study)
  std::optional<std::pair<int64_t, int64_t>> frames;  // draw frames [A, B) only; the run is whole
  int jobs = 0;                   // encoder threads or a study's parallel points; 0: one per core
  std::optional<StudyShard> shard;  // a study's points j with j mod N = I, into DIR/shard-I-of-N/
  double realtime_speed = 0.0;    // > 0: simulated seconds per wall-clock second
  std::filesystem::path video;    // encode the frames into this file with ffmpeg, or empty
  bool resume = false;            // continue an interrupted render from its last complete frame
  bool oem = false;               // write sat1.oem and sat2.oem (also run.write_oem)
  std::optional<int64_t> point;   // a study's point flown alone as a run of its base
  /// The law of controller.type = "external" (the Python module's).
  ExternalLaw external_law;
  /// Sees every step and frame beside the outputs; returning false stops the run.
  RunObserver* tee = nullptr;
  /// A signal's number, set by the caller's handler: the run stops after the current frame (or
  /// step, unrendered) and reports it.
  const std::atomic<int>* stop_signal = nullptr;
  /// Called as frames are drawn (at most four times a second, and at the last).
  std::function<void(const FrameProgress&)> progress;
};

/// `out/<scene file stem>`, the default output folder.
std::filesystem::path DefaultOutputDir(const std::string& scene_path);

/// Threads to use: `jobs`, or one per core when 0.
int JobsOrCores(int jobs);

/// Reads, parses and runs the scene file (a run, a study, or a study's point) with `--set`
/// overrides.
Report RunFile(const std::string& scene_path, const std::vector<std::string>& overrides, const RunRequest& request);

/// The same for a scene already parsed.
Report RunParsed(const ParsedScene& parsed, const std::string& scene_path, const RunRequest& request);

/// A run scene already compiled (the Python module's, which compiled it to check it, with its
/// external law bound in `compiled`).
Report RunCompiled(const ParsedScene& parsed, const Model& compiled, const std::string& scene_path,
                   const RunRequest& request);

/// A run scene already compiled, flown in memory: nothing written, no frames; the report's
/// summary_json is what summary.json would say, and `tee` sees every step.
Report RunInMemory(const ParsedScene& parsed, const Model& compiled, const std::string& scene_path,
                   RunObserver* tee = nullptr);

}  // namespace aeroform::run
