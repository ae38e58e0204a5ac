#pragma once
// `aeroform run SCENE` and `aeroform merge DIR... -o OUT`: the command line's words turned into a
// request of the run library (render/run/run.h), and its report into messages and an exit code.
#include <cstdint>
#include <string>
#include <vector>

namespace aeroform::cli {

/// The options of `aeroform run`, as given.
struct RunOptions {
  std::string out_dir;   // empty: out/<scene file stem>; "-": frames as PPM to standard output
  bool render = true;
  std::string frames;    // "A:B" or empty
  int jobs = 0;          // encoder threads or a study's parallel points; 0: one per core
  bool quiet = false;
  std::string shard;     // a study's "I/N"
  std::string realtime;  // SPEED (simulated seconds per wall-clock second), or empty
  std::string video;     // a video file to encode the frames into with ffmpeg, or empty
  bool resume = false;   // continue an interrupted render from its last complete frame
  bool oem = false;      // write sat1.oem and sat2.oem (also run.write_oem)
  int64_t point = -1;    // a study's point (Monte Carlo sample) to run alone, or -1
};

/// Runs a scene file (a run or a study) with `--set` overrides; SIGINT and SIGTERM stop it after
/// the current frame. Returns the exit code.
int RunScene(const std::string& scene_path, const std::vector<std::string>& overrides, const RunOptions& options);

/// Assembles a study's shards into its outputs; returns the exit code.
int MergeStudy(const std::vector<std::string>& inputs, const std::string& out_dir, bool render, bool quiet);

}  // namespace aeroform::cli
