#pragma once
// What a run, a study or a merge reports to its caller (the program, the Python module): how it
// ended, what went wrong, and what it wrote. Nothing here prints; the program turns a report into
// its messages and exit code (render/cli/), the Python module into a result or an exception.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/io/result.h"

namespace aeroform::run {

/// How a run, study or merge ended.
enum class Outcome {
  kComplete,     // every output written
  kFailed,       // valid input on which the run failed: a solver, a non-finite state, a required zone
  kBadInput,     // a scene or request that cannot be flown: nothing written
  kIo,           // an output could not be written; what was written stays valid
  kInterrupted,  // stopped early by a signal (`signal`) or by the caller's observer (`signal` 0)
};

/// How far a rendered run is, each time the caller may want to say so.
struct FrameProgress {
  int64_t frame = 0;       // frames drawn up to and including this one (1-based)
  int64_t last_frame = 0;  // the range's end
  double frames_per_s = 0.0;
  double eta_s = 0.0;
  bool done = false;       // the range's last frame, or the run stops after this one
};

/// The report of one call of the run library.
struct Report {
  Outcome outcome = Outcome::kComplete;
  int signal = 0;  // SIGINT or SIGTERM, when one stopped the run
  /// What went wrong, in order: located diagnostics for bad input, messages with no file otherwise.
  Diagnostics diagnostics;

  /// The output folder, and what it holds as the program lists it ("frames/", "telemetry.csv", ...).
  std::filesystem::path dir;
  std::vector<std::string> written;
  std::string summary_json;  // summary.json as written, or empty when none was
  std::string video;         // the video file encoded, or empty

  /// What flew: a run's steps, simulated seconds and frames, or a study's points; the wall time.
  bool flew = false;
  bool study = false;  // a study's points (or a shard's, or merged shards'), not a run's steps
  std::string name;
  int64_t steps = 0;
  double simulated_s = 0.0;
  int64_t frames = 0;
  int64_t points = 0;
  std::string parameter;  // a study's swept parameter
  int jobs = 0;           // a study's parallel points
  int64_t merged_shards = 0;
  double wall_s = 0.0;

  bool ok() const { return outcome == Outcome::kComplete; }
  /// Every diagnostic's text, one a line (a message with no file is its message alone).
  std::string Message() const;
  /// Sets the outcome and adds a message of no file.
  Report& Fail(Outcome outcome, std::string message);
  /// Sets the outcome to bad input and adds located diagnostics.
  Report& Reject(Diagnostics diagnostics);
};

}  // namespace aeroform::run
