#pragma once
// Running a study: every point of a sweep as its own run of the base scene, in parallel, with
// results independent of the number of threads.
#include <string>
#include <vector>

#include "engine/scene/study.h"

namespace aeroform {

/// One collected result: a summary.json value.
struct StudyValue {
  enum class Kind { kNull, kNumber, kBool, kText } kind = Kind::kNull;
  double number = 0.0;
  bool flag = false;
  std::string text;
  /// The value as a number (true = 1, false = 0), NaN when null or text.
  double AsNumber() const;
};

/// The study's table: one row per point, in point order.
struct StudyTable {
  std::string name;
  std::string parameter;
  std::vector<double> x;               // the swept values
  std::string parameter2;              // a grid's second key, or empty
  std::vector<double> x2;
  std::vector<std::string> columns;    // the collected keys
  std::vector<std::vector<StudyValue>> rows;
  double wall_s = 0.0;
};

/// Runs every point (`jobs` threads). `base_overrides` apply to the base scene before the swept
/// key. Bad input (a point's scene does not compile, a key that is not a result) gives diagnostics
/// and no table.
Loaded<StudyTable> RunStudy(const StudyPlan& plan, int jobs,
                            const std::vector<std::string>& base_overrides = {});

/// study.csv: the swept key, then the collected keys; numbers in shortest round-trip form,
/// true/false, empty for null.
std::string StudyCsv(const StudyTable& table);

/// The best point of a study's selection: the largest `select` among points where `select_unless`
/// is not true; of those within tie_tolerance (relative) of it, the largest `tie_break`.
struct StudySelection {
  bool found = false;
  size_t point = 0;
  double value = 0.0;
};
StudySelection SelectBest(const StudyTable& table, const StudyPlan& plan);

/// The "results" object of a study's summary.json, as JSON text: feasibility_transitions and,
/// with a selection, best_<last segment of each parameter>, best_<select> and best_point.
std::string StudyResultsJson(const StudyTable& table, const StudyPlan& plan);

/// The x intervals [x_a, x_b] between neighbouring points where column `key` (true/false) turns
/// from false to true, in point order.
std::vector<std::pair<double, double>> FeasibilityTransitions(const StudyTable& table, const std::string& key);

}  // namespace aeroform
