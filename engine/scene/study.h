#pragma once
// Study scenes (kind = "study"): the points of a sweep over one key of a base scene.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/hcw.h"
#include "engine/scene/scene.h"

namespace aeroform {

/// A checked study: where the base scene is, which key takes which values, what to collect.
struct StudyPlan {
  std::string name;
  std::string base_file;                // resolved against the study file's folder
  std::vector<std::string> set;         // "key=value" settings of the base for every point
  std::string parameter;                // key path in the base scene
  std::vector<std::string> also;        // keys set to the same value
  std::vector<double> values;           // one per point, in point order
  std::string parameter2;               // a second key (a grid), or empty
  std::vector<double> values2;          // its value per point
  std::vector<double> axis1, axis2;     // the grid's axes (axis1 = values for a sweep)
  bool log1 = false, log2 = false;      // log-spaced axes (charts in log10)
  std::vector<std::string> collect;     // summary.json result keys
  std::vector<std::string> chart;       // panels of chart.png (empty: the numeric collected keys)
  std::string feasible;                 // a collected true/false key, or empty
  std::string transition_label;
  std::vector<std::pair<std::string, double>> limits;  // a horizontal line at value on key's panel
  std::string select, select_unless, tie_break;
  double tie_tolerance = 1e-3;
  // a Monte Carlo study: parameter "sample", values 0..N-1, and each sample's initial relative state
  bool monte_carlo = false;
  std::vector<std::string> input_columns;            // study.csv columns after the parameters
  std::vector<std::vector<double>> inputs;           // their values, one row per point
  std::vector<std::array<double, 6>> initial_states;  // monte_carlo: r2 − r1 at t = 0 of each sample

  /// The values point j sets on the base scene (after the study's `set`): the swept keys', typed.
  std::vector<Setting> SettingsOf(size_t j) const;
  /// "key=value[, key2=value2]" of point j, for messages.
  std::string PointText(size_t j) const;
};

/// How deep studies of studies may nest (a study whose base is a study ... whose base is a run).
inline constexpr size_t kMaxStudyDepth = 8;

/// Validates a kind = "study" scene: only name, kind, [study] and [view] (for the chart) may be
/// given; a sweep's points come from `values` or `from`, `to`, `count`; a Monte Carlo study's
/// samples are drawn here, from the base scene's initial state and covariance. A chain of studies
/// as bases that comes back to a study it passed, or nests deeper than kMaxStudyDepth, is an error.
Result<StudyPlan> CompileStudy(const ParsedScene& scene);

/// L with P = L·Lᵀ, from the eigendecomposition, so that a semidefinite P (the LQR covariance's x'
/// follows z) has one too.
Matrix6d CovarianceFactor(const Matrix6d& covariance);

/// The error of Monte Carlo sample `j`: L·ξ with ξ ~ N(0, I) from a generator seeded by (seed, j)
/// alone, so a sample does not depend on which process or thread draws it.
std::array<double, 6> MonteCarloError(const Matrix6d& factor, uint64_t seed, uint64_t j);

}  // namespace aeroform
