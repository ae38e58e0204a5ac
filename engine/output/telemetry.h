#pragma once
// telemetry.csv: one row per control step, column names carry their units (docs/manual.md, "Commands").
#include <array>
#include <limits>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "engine/core/model.h"
#include "engine/core/sim.h"
#include "engine/output/row_writer.h"

namespace aeroform {

/// The column names every run has, in order.
const std::vector<std::string>& TelemetryColumns();

/// The column names of a run of `model`: every run's, then its controller family's own
/// (Feature::TelemetryColumns).
std::vector<std::string> TelemetryColumnsOf(const Model& model);

/// The header line of TelemetryColumnsOf(model) (with newline).
std::string TelemetryHeader(const Model& model);

/// Whether column `index` is a flag (0 or 1) rather than a number.
bool TelemetryColumnIsFlag(size_t index);

/// One row's values, a number per column in TelemetryColumns() order, for a step record and the
/// zone status at its state (ZoneOf); flags are 0 or 1, a quantity the run lacks is NaN.
/// Appends to `out`, so that a caller can keep whole columns without text (the Python module).
void AppendTelemetryValues(const StepRecord& record, const ZoneStatus& zone, std::vector<double>& out);

/// Appends the values of the model's family's own columns for a step record (none without).
void AppendFamilyTelemetry(const Model& model, const StepRecord& record, std::vector<double>& out);

/// One row (with newline) of every run's values; NaN values are written as empty cells.
std::string TelemetryRow(const StepRecord& record, const ZoneStatus& zone);

/// Writes rows of telemetry values (AppendTelemetryValues' order) as text: numbers as their
/// shortest round-trip text, NaN as an empty cell, flags as 0 or 1. A command and a demand equal
/// what was realised on most steps, so such a cell copies the earlier cell's text when the two
/// values are the same, rather than making it again (docs/performance.md, "Telemetry's text").
class TelemetryText {
 public:
  /// Rows of `columns` values: every run's columns, then plain numbers (a family's own).
  explicit TelemetryText(size_t columns = TelemetryColumns().size());
  /// The most characters a row takes, with its newline.
  size_t RowChars() const { return cells_.size() * kCellChars + 1; }
  /// Writes one row at `out`, which has room for RowChars(); returns its end.
  char* Write(const double* values, char* out);

 private:
  // the shortest round-trip text of a double is 24 characters at most ("-2.2250738585072014e-308")
  static constexpr size_t kCellChars = 25;  // with its comma
  struct Cell {
    bool flag = false;
    int same_as[2] = {-1, -1};  // earlier columns that often hold the same value (-1: none)
  };
  std::vector<Cell> cells_;
  std::vector<const char*> start_;  // where each cell's text starts in this row
};

}  // namespace aeroform

namespace aeroform {

/// What the perturbed model's run saw (satellite 1's height and density; the linear twin).
struct TruthStatistics {
  double height1_min_m = kInfinity, height1_max_m = -kInfinity;
  double density1_min_kg_m3 = kInfinity, density1_max_kg_m3 = -kInfinity, density1_mean_kg_m3 = 0.0;
  double linear_difference_max_m = 0.0;  // max |r − r_linear| over the run
  double linear_difference_max_time_s = 0.0;
  double linear_difference_final_m = 0.0;
};

/// How much each plate turned: the sum of the angles between successive actual normals (the plate
/// two-sided, so a normal and its opposite are the same attitude), and how often it turned back
/// (the axis of a step's turn against the last turn's); over the run, and after a chosen time.
struct PlateMotion {
  std::array<double, 2> travel_rad{}, travel_after_rad{};
  std::array<int64_t, 2> reversals{}, reversals_after{};
};

/// Streams telemetry rows into an open stream and keeps simple run statistics.
class TelemetryRecorder final : public RunObserver {
 public:
  /// `out` may be null (statistics only). The rows' text is written from a thread of its own
  /// (RowWriter); `out` is complete once OnEnd returns.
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
  /// The controller's own cost summed over the run (Feature::StepCost; the LQR's ∫(eᵀQe + uᵀRu) dt),
  /// and its linear twin's.
  double controller_cost() const { return controller_cost_; }
  double controller_cost_linear() const { return controller_cost_linear_; }
  const TruthStatistics& truth() const { return truth_; }
  const PlateMotion& plate_motion() const { return plates_; }
  /// Whether a write to `out` failed, and its errno (0: not known).
  bool write_failed() const { return writer_ && writer_->failed(); }
  int write_errno() const { return writer_ ? writer_->error_number() : 0; }
  /// HCW constants of the error r − r_ref after each whole orbit (with a reference orbit).
  const std::vector<Vector6d>& orbit_error_constants() const { return orbit_error_constants_; }

 private:
  const Model& model_;
  std::unique_ptr<RowWriter> writer_;  // null without a stream
  double min_distance_m_;
  double min_distance_time_s_ = 0.0;
  int64_t rows_ = 0;
  std::vector<double> row_values_;  // scratch for a row's values
  bool zone_violated_ = false;
  int64_t unrealised_ = 0;
  double j_mps2_ = 0.0;
  double controller_cost_ = 0.0, controller_cost_linear_ = 0.0;
  TruthStatistics truth_;
  PlateMotion plates_;
  std::array<Eigen::Vector3d, 2> last_n_O_;
  std::array<Eigen::Vector3d, 2> last_axis_O_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::vector<Vector6d> orbit_error_constants_;
  // the error constants at the first state at or after each whole orbit
  void SampleOrbitError(double t_s, const Vector6d& rel_O);
};

}  // namespace aeroform
