#pragma once
// telemetry.csv: one row per control step, column names carry their units (product.md).
#include <ostream>
#include <string>
#include <vector>

#include "engine/core/model.h"
#include "engine/core/sim.h"

namespace aeroform {

/// The column names, in order.
const std::vector<std::string>& TelemetryColumns();

/// The header line (with newline).
std::string TelemetryHeader();

/// One row (with newline) for a step record and the zone status at its state (ZoneOf); NaN
/// values are written as empty cells.
std::string TelemetryRow(const StepRecord& record, const ZoneStatus& zone);

}  // namespace aeroform

namespace aeroform {

/// Streams telemetry rows into an open stream and keeps simple run statistics.
class TelemetryRecorder final : public RunObserver {
 public:
  /// `out` may be null (statistics only).
  TelemetryRecorder(const Model& model, std::ostream* out);
  bool OnStep(const StepRecord& record) override;
  void OnEnd(const State& state) override;

  double min_distance_m() const { return min_distance_m_; }
  double min_distance_time_s() const { return min_distance_time_s_; }
  int64_t rows() const { return rows_; }
  bool zone_violated() const { return zone_violated_; }
  /// Share of steps flagged saturated or unrealisable.
  double unrealised_fraction() const { return rows_ > 0 ? static_cast<double>(unrealised_) / static_cast<double>(rows_) : 0.0; }
  /// ∫|f2 − f1|² dt of the realised control, (m/s²)² s.
  double j_mps2() const { return j_mps2_; }
  /// HCW constants of the error r − r_ref after each whole orbit (with a reference orbit).
  const std::vector<Vector6d>& orbit_error_constants() const { return orbit_error_constants_; }

 private:
  const Model& model_;
  std::ostream* out_;
  double min_distance_m_;
  double min_distance_time_s_ = 0.0;
  int64_t rows_ = 0;
  bool zone_violated_ = false;
  int64_t unrealised_ = 0;
  double j_mps2_ = 0.0;
  std::vector<Vector6d> orbit_error_constants_;
  // the error constants at the first state at or after each whole orbit
  void SampleOrbitError(double t_s, const Vector6d& rel_O);
};

}  // namespace aeroform
