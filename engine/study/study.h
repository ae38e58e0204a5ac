#pragma once
// Running a study: every point of a sweep as its own run of the base scene, in parallel, with
// results independent of the number of threads.
#include <nlohmann/json_fwd.hpp>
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
  std::vector<size_t> points;          // the plan's point index of each row
  std::vector<double> x;               // the swept values
  std::string parameter2;              // a grid's second key, or empty
  std::vector<double> x2;
  std::vector<std::string> input_columns;    // further inputs of a point (a Monte Carlo sample's error)
  std::vector<std::vector<double>> inputs;
  std::vector<std::string> columns;    // the collected keys
  std::vector<std::vector<StudyValue>> rows;
  double wall_s = 0.0;
};

/// A slice of a study's points: those j with j mod count = index.
struct StudyShard {
  size_t index = 0;
  size_t count = 1;
  bool Holds(size_t j) const { return j % count == index; }
};

/// What a study whose base is this study sets on this study's base scene, for one of its points:
/// its `set` text (before this study's own) and its point's values (before this study's swept ones).
struct OuterSettings {
  std::vector<std::string> set;
  std::vector<Setting> values;
};

/// Runs the shard's points (`jobs` threads): each is the base scene, parsed once, read with the
/// point's typed values set. Bad input (a point's scene does not compile, a key that is not a
/// result) gives diagnostics and no table.
Result<StudyTable> RunStudy(const StudyPlan& plan, int jobs, const OuterSettings& outer = {}, StudyShard shard = {});

/// A shard's results as a file (shard.json): the study scene it ran, which slice, and the rows.
struct ShardFile {
  std::string scene_file;  // the study file, as given to `run`
  std::string scene_file_absolute;  // and where it is
  std::string scene_toml;  // the resolved study scene
  StudyShard shard;
  size_t total_points = 0;
  std::vector<size_t> points;
  std::vector<std::vector<StudyValue>> rows;
};
std::string ShardJson(const StudyTable& table, const StudyShard& shard, size_t total_points,
                      const std::string& scene_file, const std::string& scene_file_absolute,
                      const std::string& scene_toml);
/// Reads shard.json text; diagnostics name `file` when it is not one.
Result<ShardFile> ParseShard(const std::string& text, const std::string& file);

/// The whole table from the shards of one study: the same shard count, every index once, every
/// point once, all of the same scene. The plan is that scene compiled.
Result<StudyTable> MergeShards(const StudyPlan& plan, const std::vector<ShardFile>& shards);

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

/// Statistics of one column over the points (finite values only; booleans count as 0 and 1).
struct ColumnStatistics {
  size_t n = 0;
  double mean = 0.0, std = 0.0, min = 0.0, max = 0.0;
  double p05 = 0.0, p50 = 0.0, p95 = 0.0;  // percentiles, linear between order statistics
};
ColumnStatistics StatisticsOf(const StudyTable& table, size_t column);

/// The q-quantile (0..1) of sorted values: linear interpolation at position q·(n − 1).
double Quantile(const std::vector<double>& sorted, double q);

/// The "results" object of a study's summary.json. A sweep: feasibility_transitions
/// and, with a selection, best_<last segment of each parameter>, best_<select> and best_point. A
/// Monte Carlo study: samples, then per collected key KEY_rate (true/false keys) or KEY_mean,
/// KEY_std, KEY_min, KEY_p05, KEY_p50, KEY_p95, KEY_max (numbers).
nlohmann::ordered_json StudyResults(const StudyTable& table, const StudyPlan& plan);

/// The x intervals [x_a, x_b] between neighbouring points where column `key` (true/false) turns
/// from false to true, in point order.
std::vector<std::pair<double, double>> FeasibilityTransitions(const StudyTable& table, const std::string& key);

}  // namespace aeroform
