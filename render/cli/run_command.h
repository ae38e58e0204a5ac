#pragma once
// `aeroform run SCENE`: the loop with its outputs (frames, telemetry, summary), split renders,
// a live PPM stream, wall-clock pacing and a video.
#include <string>
#include <vector>

#include "engine/core/sim.h"
#include "engine/external/external_controller.h"
#include "engine/scene/scene.h"

namespace aeroform::cli {

struct RunOptions {
  std::string out_dir;      // empty: out/<scene file stem>; "-": frames as PPM to standard output
  bool render = true;
  std::string frames;       // "A:B" or empty
  int jobs = 0;             // encoder threads or a study's parallel points; 0: one per core
  bool quiet = false;
  std::string shard;        // a study's "I/N"
  std::string realtime;     // SPEED (simulated seconds per wall-clock second), or empty
  std::string video;        // a video file to encode the frames into with ffmpeg, or empty
  bool resume = false;      // continue an interrupted render from its last complete frame
  bool oem = false;         // write sat1.oem and sat2.oem (also run.write_oem)
  int64_t point = -1;       // a study's point (Monte Carlo sample) to run alone, or -1
  // from the Python module: the law of controller.type = "external", and an observer that sees
  // every step and frame beside the outputs (runs only)
  ExternalLaw external_law;
  RunObserver* tee = nullptr;
  bool handle_signals = true;  // SIGINT and SIGTERM stop after the current frame
};

/// Runs a scene file (a run or a study) with `--set` overrides; returns the exit code.
int RunScene(const std::string& scene_path, const std::vector<std::string>& overrides, RunOptions options);

/// The same for a run scene already parsed and compiled (the Python module's, which compiled it
/// to check it): its external law, if any, is bound in `compiled`, not in options.
int RunCompiledScene(const ParsedScene& parsed, const Model& compiled, const std::string& scene_path,
                     const RunOptions& options);

}  // namespace aeroform::cli
