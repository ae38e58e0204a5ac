#include "engine/study/study.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "engine/core/number_text.h"
#include "engine/core/units.h"
#include "engine/output/summary.h"
#include "engine/output/telemetry.h"

namespace aeroform {
namespace {

StudyValue ValueOf(const nlohmann::json& j) {
  StudyValue v;
  if (j.is_number() && std::isfinite(j.get<double>())) {  // summary.json writes ±inf and NaN as null
    v.kind = StudyValue::Kind::kNumber;
    v.number = j.get<double>();
  } else if (j.is_boolean()) {
    v.kind = StudyValue::Kind::kBool;
    v.flag = j.get<bool>();
  } else if (j.is_string()) {
    v.kind = StudyValue::Kind::kText;
    v.text = j.get<std::string>();
  } else if (!j.is_null() && !j.is_number()) {
    v.kind = StudyValue::Kind::kText;  // arrays and objects, as JSON
    v.text = j.dump();
  }
  return v;
}

// One point: its results object from summary.json, or diagnostics.
struct PointOutcome {
  nlohmann::json results;
  Diagnostics diagnostics;
};

// A point of a study whose base is itself a study: that study, with the point's settings on its
// own base.
PointOutcome RunInnerStudy(const StudyPlan& inner, const OuterSettings& settings, int inner_jobs) {
  PointOutcome out;
  const auto table = RunStudy(inner, inner_jobs, settings);
  if (!table.ok()) {
    out.diagnostics = table.diagnostics;
    return out;
  }
  out.results = nlohmann::json(StudyResults(*table.value, inner));
  return out;
}

// A point: the base scene read with its values, compiled and run without rendering.
PointOutcome RunPoint(const SceneDocument& base, const StudyPlan& plan, const std::vector<Setting>& settings) {
  PointOutcome out;
  const auto parsed = ReadScene(base, settings);
  if (!parsed.ok()) {
    out.diagnostics = parsed.diagnostics;
    return out;
  }
  const auto compiled = CompileScene(*parsed.value);
  if (!compiled.ok()) {
    out.diagnostics = compiled.diagnostics;
    return out;
  }
  const Model& model = **compiled.value;
  TelemetryRecorder recorder(model, nullptr);
  const RunResult run = Run(model, recorder, false);
  SummaryInfo info;
  info.scene_file = plan.base_file;
  AddRunStatistics(recorder, info);
  info.valid_until_s = model.TimeOf(run.ticks_done);
  if (run.status != RunResult::Status::kComplete) info.status = "failed";
  out.results = nlohmann::json(SummaryValue(model, run, info)["results"]);
  out.results["status"] = info.status;
  return out;
}

// The table of `points` (in order) with their collected rows.
StudyTable TableOf(const StudyPlan& plan, const std::vector<size_t>& points, std::vector<std::vector<StudyValue>> rows) {
  StudyTable table;
  table.name = plan.name;
  table.parameter = plan.parameter;
  table.parameter2 = plan.parameter2;
  table.input_columns = plan.input_columns;
  table.columns = plan.collect;
  table.points = points;
  for (size_t j : points) {
    table.x.push_back(plan.values[j]);
    if (!plan.parameter2.empty()) table.x2.push_back(plan.values2[j]);
    if (!plan.inputs.empty()) table.inputs.push_back(plan.inputs[j]);
  }
  table.rows = std::move(rows);
  return table;
}

// The first failing point's diagnostics, and how many more points failed (often all, alike).
Diagnostics PointFailures(const StudyPlan& plan, const std::vector<size_t>& points,
                          const std::vector<PointOutcome>& outcomes) {
  Diagnostics out;
  const size_t n = points.size();
  size_t failed = 0;
  for (size_t i = 0; i < n; ++i) {
    if (outcomes[i].diagnostics.empty()) continue;
    if (failed++ > 0) continue;
    for (Diagnostic d : outcomes[i].diagnostics) {
      d.message += " (study point " + std::to_string(points[i]) + ": " + plan.PointText(points[i]) + ")";
      out.push_back(std::move(d));
    }
  }
  if (failed > 1) {
    out.push_back({plan.name, 0, 0, "study",
                   std::to_string(failed - 1) + " more of the " + std::to_string(n) + " points failed too"});
  }
  if (n == 0) out.push_back({plan.name, 0, 0, "study", "the shard holds no points"});
  return out;
}

// The collected keys that are not among a point's results.
Diagnostics MissingCollectedKeys(const StudyPlan& plan, const nlohmann::json& results) {
  Diagnostics out;
  for (size_t i = 0; i < plan.collect.size(); ++i) {
    if (!results.contains(plan.collect[i])) {
      std::string known;
      for (const auto& [key, value] : results.items()) known += (known.empty() ? "" : ", ") + key;
      out.push_back({plan.name, 0, 0, "study.collect[" + std::to_string(i) + "]",
                     "\"" + plan.collect[i] + "\" is not a result of the base scene; its results are " + known});
    }
  }
  return out;
}

}  // namespace

double StudyValue::AsNumber() const {
  switch (kind) {
    case Kind::kNumber: return number;
    case Kind::kBool: return flag ? 1.0 : 0.0;
    default: return kNaN;
  }
}

Result<StudyTable> RunStudy(const StudyPlan& plan, int jobs, const OuterSettings& outer,
                            StudyShard shard) {
  Result<StudyTable> out;
  const auto start = std::chrono::steady_clock::now();
  std::ifstream in(plan.base_file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) {
    out.diagnostics.push_back({plan.base_file, 0, 0, "", "cannot read the base scene"});
    return out;
  }
  const std::string base_text = text.str();
  // a study as the base: compiled once here, each point runs it with its overrides
  std::optional<StudyPlan> inner;
  if (const auto as_study = ParseScene(base_text, plan.base_file); as_study.ok() && as_study.value->spec.kind == "study") {
    auto compiled = CompileStudy(*as_study.value);
    if (!compiled.ok()) {
      out.diagnostics = compiled.diagnostics;
      return out;
    }
    inner = std::move(*compiled.value);
  }
  // the base scene parsed once, with the enclosing study's settings and this one's
  std::vector<std::string> set = outer.set;
  set.insert(set.end(), plan.set.begin(), plan.set.end());
  std::optional<SceneDocument> base;
  if (!inner) {
    auto document = ParseSceneDocument(base_text, plan.base_file, set);
    if (!document.ok()) {
      out.diagnostics = document.diagnostics;
      return out;
    }
    base = std::move(*document.value);
  }

  // points are independent: any thread may take any point, each writes only its own slot
  std::vector<size_t> points;
  for (size_t j = 0; j < plan.values.size(); ++j) {
    if (shard.Holds(j)) points.push_back(j);
  }
  const size_t n = points.size();
  std::vector<PointOutcome> outcomes(n);
  // threads the points leave idle go to the points' own studies (a study as the base)
  const int threads_used = std::min<int>(std::max(1, jobs), static_cast<int>(std::max<size_t>(n, 1)));
  const int inner_jobs = std::max(1, std::max(1, jobs) / threads_used);
  // The collected keys are checked against the first point's results as soon as it is done, so
  // that a misspelt key stops the study there rather than after all its points.
  auto lacks_a_key = [&](const nlohmann::json& results) {
    return std::any_of(plan.collect.begin(), plan.collect.end(), [&](const std::string& k) { return !results.contains(k); });
  };
  std::atomic<size_t> next{0};
  std::atomic<bool> stop{false};
  auto work = [&] {
    for (size_t i = next++; i < n && !stop; i = next++) {
      std::vector<Setting> values = outer.values;
      for (Setting& v : plan.SettingsOf(points[i])) values.push_back(std::move(v));
      outcomes[i] = inner ? RunInnerStudy(*inner, {set, std::move(values)}, inner_jobs) : RunPoint(*base, plan, values);
      if (i == 0 && outcomes[0].diagnostics.empty() && lacks_a_key(outcomes[0].results)) stop = true;
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < std::min<int>(std::max(1, jobs), static_cast<int>(n)); ++t) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();

  out.diagnostics = PointFailures(plan, points, outcomes);
  if (out.diagnostics.empty()) out.diagnostics = MissingCollectedKeys(plan, outcomes.front().results);
  if (!out.diagnostics.empty()) return out;

  std::vector<std::vector<StudyValue>> rows;
  for (const PointOutcome& o : outcomes) {
    std::vector<StudyValue> row;
    for (const std::string& key : plan.collect) row.push_back(ValueOf(o.results.value(key, nlohmann::json())));
    rows.push_back(std::move(row));
  }
  StudyTable table = TableOf(plan, points, std::move(rows));
  table.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.value = std::move(table);
  return out;
}

std::string ShardJson(const StudyTable& t, const StudyShard& shard, size_t total_points, const std::string& scene_file,
                      const std::string& scene_file_absolute, const std::string& scene_toml) {
  nlohmann::ordered_json j;
  j["aeroform_shard"] = 1;
  j["study"] = t.name;
  j["scene_file"] = scene_file;
  j["scene_file_absolute"] = scene_file_absolute;
  j["scene"] = scene_toml;
  j["shard"] = shard.index;
  j["shards"] = shard.count;
  j["total_points"] = total_points;
  j["columns"] = t.columns;
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (size_t i = 0; i < t.rows.size(); ++i) {
    nlohmann::ordered_json values = nlohmann::ordered_json::array();
    for (const StudyValue& v : t.rows[i]) {
      switch (v.kind) {
        case StudyValue::Kind::kNumber: values.push_back(v.number); break;  // 17 digits: exact
        case StudyValue::Kind::kBool: values.push_back(v.flag); break;
        case StudyValue::Kind::kText: values.push_back(v.text); break;
        case StudyValue::Kind::kNull: values.push_back(nullptr); break;
      }
    }
    rows.push_back({{"point", t.points[i]}, {"values", values}});
  }
  j["rows"] = rows;
  return j.dump(1) + "\n";
}

Result<ShardFile> ParseShard(const std::string& text, const std::string& file) {
  Result<ShardFile> out;
  auto fail = [&](const std::string& message) {
    out.diagnostics.push_back({file, 0, 0, "", message});
    return out;
  };
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("aeroform_shard")) {
    return fail("not a shard of an aeroform study (shard.json written by run --shard I/N)");
  }
  try {
    ShardFile s;
    s.scene_file = j.at("scene_file").get<std::string>();
    s.scene_file_absolute = j.at("scene_file_absolute").get<std::string>();
    s.scene_toml = j.at("scene").get<std::string>();
    s.shard = {j.at("shard").get<size_t>(), j.at("shards").get<size_t>()};
    s.total_points = j.at("total_points").get<size_t>();
    const size_t columns = j.at("columns").size();
    for (const auto& row : j.at("rows")) {
      s.points.push_back(row.at("point").get<size_t>());
      std::vector<StudyValue> values;
      for (const auto& v : row.at("values")) values.push_back(ValueOf(v));
      if (values.size() != columns) return fail("a row has " + std::to_string(values.size()) + " values for " +
                                                std::to_string(columns) + " columns");
      s.rows.push_back(std::move(values));
    }
    if (s.shard.count == 0 || s.shard.index >= s.shard.count) return fail("shard index out of range");
    out.value = std::move(s);
  } catch (const nlohmann::json::exception& e) {
    return fail(std::string("a damaged shard file: ") + e.what());
  }
  return out;
}

Result<StudyTable> MergeShards(const StudyPlan& plan, const std::vector<ShardFile>& shards) {
  Result<StudyTable> out;
  auto fail = [&](const std::string& message) {
    out.diagnostics.push_back({plan.name, 0, 0, "", message});
    return out;
  };
  if (shards.empty()) return fail("no shards to merge");
  const size_t count = shards.front().shard.count;
  std::vector<int> seen_shard(count, 0);
  std::vector<std::optional<std::vector<StudyValue>>> rows(plan.values.size());
  for (const ShardFile& s : shards) {
    if (s.scene_toml != shards.front().scene_toml) return fail("the shards come from different study scenes");
    if (s.shard.count != count) {
      return fail("the shards split the study differently (" + std::to_string(s.shard.count) + " and " +
                  std::to_string(count) + " shards)");
    }
    if (s.total_points != plan.values.size()) return fail("a shard's study has a different number of points");
    if (seen_shard[s.shard.index]++ > 0) return fail("shard " + std::to_string(s.shard.index) + " of " +
                                                     std::to_string(count) + " is given twice");
    for (size_t i = 0; i < s.points.size(); ++i) {
      const size_t j = s.points[i];
      if (j >= rows.size() || !s.shard.Holds(j) || rows[j]) return fail("a shard holds a point it should not");
      rows[j] = s.rows[i];
    }
  }
  std::string missing;
  for (size_t i = 0; i < count; ++i) {
    if (seen_shard[i] == 0) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
  }
  if (!missing.empty()) return fail("missing shard(s) " + missing + " of " + std::to_string(count));
  std::vector<size_t> points;
  std::vector<std::vector<StudyValue>> all;
  for (size_t j = 0; j < rows.size(); ++j) {
    if (!rows[j]) return fail("point " + std::to_string(j) + " is in no shard");
    points.push_back(j);
    all.push_back(std::move(*rows[j]));
  }
  out.value = TableOf(plan, points, std::move(all));
  return out;
}

std::string StudyCsv(const StudyTable& t) {
  std::string csv = t.parameter + (t.parameter2.empty() ? "" : "," + t.parameter2);
  for (const std::string& c : t.input_columns) csv += "," + c;
  for (const std::string& c : t.columns) csv += "," + c;
  csv += "\n";
  for (size_t j = 0; j < t.rows.size(); ++j) {
    csv += FormatNumber(t.x[j]);
    if (!t.parameter2.empty()) csv += "," + FormatNumber(t.x2[j]);
    if (!t.inputs.empty()) {
      for (double v : t.inputs[j]) csv += "," + FormatNumber(v);
    }
    for (const StudyValue& v : t.rows[j]) {
      csv += ",";
      switch (v.kind) {
        case StudyValue::Kind::kNumber: csv += FormatNumber(v.number); break;
        case StudyValue::Kind::kBool: csv += v.flag ? "true" : "false"; break;
        case StudyValue::Kind::kText: csv += "\"" + v.text + "\""; break;
        case StudyValue::Kind::kNull: break;
      }
    }
    csv += "\n";
  }
  return csv;
}

StudySelection SelectBest(const StudyTable& t, const StudyPlan& plan) {
  StudySelection best;
  auto column = [&](const std::string& key) -> int {
    const auto it = std::find(t.columns.begin(), t.columns.end(), key);
    return key.empty() || it == t.columns.end() ? -1 : static_cast<int>(it - t.columns.begin());
  };
  const int sel = column(plan.select), unless = column(plan.select_unless), tie = column(plan.tie_break);
  if (sel < 0) return best;
  auto allowed = [&](size_t j) {
    if (unless >= 0) {
      const StudyValue& u = t.rows[j][static_cast<size_t>(unless)];
      if (u.kind != StudyValue::Kind::kBool || u.flag) return false;
    }
    return std::isfinite(t.rows[j][static_cast<size_t>(sel)].AsNumber());
  };
  double top = -std::numeric_limits<double>::infinity();
  for (size_t j = 0; j < t.rows.size(); ++j) {
    if (allowed(j)) top = std::max(top, t.rows[j][static_cast<size_t>(sel)].AsNumber());
  }
  if (!std::isfinite(top)) return best;
  double best_tie = -std::numeric_limits<double>::infinity();
  for (size_t j = 0; j < t.rows.size(); ++j) {
    if (!allowed(j)) continue;
    const double v = t.rows[j][static_cast<size_t>(sel)].AsNumber();
    if (v < top - plan.tie_tolerance * std::abs(top)) continue;
    const double tv = tie >= 0 ? t.rows[j][static_cast<size_t>(tie)].AsNumber() : v;
    if (!best.found || tv > best_tie) best = {true, j, v}, best_tie = tv;  // first of equals wins
  }
  return best;
}

double Quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return kNaN;
  const double at = q * static_cast<double>(sorted.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(at));
  if (i + 1 >= sorted.size()) return sorted.back();
  return sorted[i] + (at - static_cast<double>(i)) * (sorted[i + 1] - sorted[i]);
}

ColumnStatistics StatisticsOf(const StudyTable& t, size_t column) {
  std::vector<double> v;
  for (const auto& row : t.rows) {
    const double x = row[column].AsNumber();
    if (std::isfinite(x)) v.push_back(x);
  }
  ColumnStatistics s;
  s.n = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  double squares = 0.0;
  for (double x : v) squares += (x - s.mean) * (x - s.mean);
  s.std = v.size() > 1 ? std::sqrt(squares / static_cast<double>(v.size() - 1)) : 0.0;
  s.min = v.front();
  s.max = v.back();
  s.p05 = Quantile(v, 0.05);
  s.p50 = Quantile(v, 0.50);
  s.p95 = Quantile(v, 0.95);
  return s;
}

nlohmann::ordered_json StudyResults(const StudyTable& t, const StudyPlan& plan) {
  nlohmann::ordered_json results;
  if (plan.monte_carlo) {
    results["samples"] = t.rows.size();
    for (size_t c = 0; c < t.columns.size(); ++c) {
      const std::string& key = t.columns[c];
      const bool flags = std::any_of(t.rows.begin(), t.rows.end(),
                                     [&](const auto& row) { return row[c].kind == StudyValue::Kind::kBool; });
      const bool numbers = std::any_of(t.rows.begin(), t.rows.end(),
                                       [&](const auto& row) { return row[c].kind == StudyValue::Kind::kNumber; });
      if (!flags && !numbers) continue;  // text and null: nothing to count
      const ColumnStatistics s = StatisticsOf(t, c);
      auto value = [&](double v) { return s.n > 0 ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); };
      if (flags && !numbers) {
        results[key + "_rate"] = value(s.mean);
        continue;
      }
      for (const auto& [suffix, v] : {std::pair{"_mean", s.mean}, std::pair{"_std", s.std}, std::pair{"_min", s.min},
                                      std::pair{"_p05", s.p05}, std::pair{"_p50", s.p50}, std::pair{"_p95", s.p95},
                                      std::pair{"_max", s.max}}) {
        results[key + suffix] = value(v);
      }
    }
    return results;
  }
  nlohmann::ordered_json transitions = nlohmann::ordered_json::array();
  if (!plan.feasible.empty()) {
    for (const auto& [a, b] : FeasibilityTransitions(t, plan.feasible)) transitions.push_back({a, b});
  }
  results["feasibility_transitions"] = transitions;
  if (!plan.select.empty()) {
    // null when no point qualifies
    const StudySelection best = SelectBest(t, plan);
    auto last = [](const std::string& key) { return key.substr(key.find_last_of('.') + 1); };
    auto value = [&](double v) { return best.found ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); };
    results["best_" + last(t.parameter)] = value(best.found ? t.x[best.point] : 0.0);
    if (!t.parameter2.empty()) results["best_" + last(t.parameter2)] = value(best.found ? t.x2[best.point] : 0.0);
    results["best_" + plan.select] = value(best.value);
    results["best_point"] = best.found ? nlohmann::ordered_json(best.point) : nlohmann::ordered_json();
  }
  return results;
}

std::vector<std::pair<double, double>> FeasibilityTransitions(const StudyTable& t, const std::string& key) {
  std::vector<std::pair<double, double>> out;
  const auto col = std::find(t.columns.begin(), t.columns.end(), key);
  if (col == t.columns.end()) return out;
  const size_t c = static_cast<size_t>(col - t.columns.begin());
  for (size_t j = 1; j < t.rows.size(); ++j) {
    const StudyValue &a = t.rows[j - 1][c], &b = t.rows[j][c];
    if (a.kind == StudyValue::Kind::kBool && b.kind == StudyValue::Kind::kBool && a.flag != b.flag) {
      out.emplace_back(t.x[j - 1], t.x[j]);
    }
  }
  return out;
}

}  // namespace aeroform
