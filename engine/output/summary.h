#pragma once
// summary.json: status, scene, settings, results, timings, versions (docs/manual.md, "Commands").
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "engine/core/model.h"
#include "engine/core/sim.h"
#include "engine/output/telemetry.h"

namespace aeroform {

/// What the program knows about a run beyond the model and the engine's result.
struct SummaryInfo {
  std::string scene_file;
  std::string kind = "run";
  std::string status = "complete";  // complete | interrupted | failed
  std::string message;              // why, when not complete
  int64_t valid_frames = 0;
  double valid_until_s = 0.0;
  double min_distance_m = 0.0;
  double min_distance_time_s = 0.0;
  bool zone_violated = false;
  double unrealised_fraction = 0.0;               // share of steps saturated or unrealisable
  double j_mps2 = 0.0;                            // ∫|f2 − f1|² dt
  std::vector<Vector6d> orbit_error_constants;    // after each whole orbit (reference orbit)
  double controller_cost = 0.0, controller_cost_linear = 0.0;   // Feature::StepCost summed, truth and linear twin
  TruthStatistics truth;                          // the perturbed model
  PlateMotion plates;                             // how much the plates turned
  double simulation_s = 0.0;        // the loop with telemetry, rendering excluded
  double rendering_s = 0.0;
  double encoding_s = 0.0;        // CPU time of the encoder threads (beside the loop)
  double wall_s = 0.0;            // the whole run
  std::string version;
  std::string gl_backend;         // when rendering: the GL back end, e.g. "egl"
  std::string gl_renderer;        // and its renderer and version strings
};

/// Copies the run statistics the telemetry recorder kept (distance, zone, control) into `info`.
void AddRunStatistics(const TelemetryRecorder& recorder, SummaryInfo& info);

/// The summary as a JSON value, its keys in the documented order.
nlohmann::ordered_json SummaryValue(const Model& model, const RunResult& run, const SummaryInfo& info);

/// The same, pretty-printed (with a trailing newline), as summary.json holds it.
std::string SummaryJson(const Model& model, const RunResult& run, const SummaryInfo& info);

}  // namespace aeroform
