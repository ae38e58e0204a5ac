#include "engine/study/study.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "engine/core/number_text.h"
#include "engine/output/summary.h"
#include "engine/output/telemetry.h"

namespace aeroform {
namespace {

StudyValue ValueOf(const nlohmann::json& j) {
  StudyValue v;
  if (j.is_number()) {
    v.kind = StudyValue::Kind::kNumber;
    v.number = j.get<double>();
  } else if (j.is_boolean()) {
    v.kind = StudyValue::Kind::kBool;
    v.flag = j.get<bool>();
  } else if (j.is_string()) {
    v.kind = StudyValue::Kind::kText;
    v.text = j.get<std::string>();
  } else if (!j.is_null()) {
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

PointOutcome RunPoint(const std::string& base_text, const StudyPlan& plan, size_t j,
                      const std::vector<std::string>& base_overrides) {
  PointOutcome out;
  std::vector<std::string> overrides = base_overrides;
  for (const std::string& o : plan.OverridesOf(j)) overrides.push_back(o);
  {
    // a study as the base: the point is that study, with the overrides on its own base
    const auto as_study = ParseScene(base_text, plan.base_file);
    if (as_study.ok() && as_study.value->spec.kind == "study") {
      const auto inner = CompileStudy(*as_study.value);
      if (!inner.ok()) {
        out.diagnostics = inner.diagnostics;
        return out;
      }
      const auto table = RunStudy(*inner.value, 1, overrides);
      if (!table.ok()) {
        out.diagnostics = table.diagnostics;
        return out;
      }
      out.results = nlohmann::json::parse(StudyResultsJson(*table.value, *inner.value));
      return out;
    }
  }
  const auto parsed = ParseScene(base_text, plan.base_file, overrides);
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
  out.results = nlohmann::json::parse(SummaryJson(model, run, info))["results"];
  out.results["status"] = info.status;
  return out;
}

}  // namespace

double StudyValue::AsNumber() const {
  switch (kind) {
    case Kind::kNumber: return number;
    case Kind::kBool: return flag ? 1.0 : 0.0;
    default: return std::numeric_limits<double>::quiet_NaN();
  }
}

Loaded<StudyTable> RunStudy(const StudyPlan& plan, int jobs, const std::vector<std::string>& base_overrides) {
  Loaded<StudyTable> out;
  const auto start = std::chrono::steady_clock::now();
  std::ifstream in(plan.base_file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) {
    out.diagnostics.push_back({plan.base_file, 0, 0, "", "cannot read the base scene"});
    return out;
  }
  const std::string base_text = text.str();

  // points are independent: any thread may take any point, each writes only its own slot
  const size_t n = plan.values.size();
  std::vector<PointOutcome> outcomes(n);
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t j = next++; j < n; j = next++) outcomes[j] = RunPoint(base_text, plan, j, base_overrides);
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < std::min<int>(std::max(1, jobs), static_cast<int>(n)); ++t) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();

  // the first failing point's diagnostics, and how many more points failed (often all, alike)
  size_t failed = 0;
  for (size_t j = 0; j < n; ++j) {
    if (outcomes[j].diagnostics.empty()) continue;
    if (failed++ > 0) continue;
    for (Diagnostic d : outcomes[j].diagnostics) {
      d.message += " (study point " + std::to_string(j) + ": " + plan.PointText(j) + ")";
      out.diagnostics.push_back(std::move(d));
    }
  }
  if (failed > 1) {
    out.diagnostics.push_back({plan.name, 0, 0, "study",
                               std::to_string(failed - 1) + " more of the " + std::to_string(n) +
                                   " points failed too"});
  }
  if (!out.diagnostics.empty()) return out;
  for (size_t i = 0; i < plan.collect.size(); ++i) {
    if (!outcomes.front().results.contains(plan.collect[i])) {
      std::string known;
      for (const auto& [key, value] : outcomes.front().results.items()) known += (known.empty() ? "" : ", ") + key;
      out.diagnostics.push_back({plan.name, 0, 0, "study.collect[" + std::to_string(i) + "]",
                                 "\"" + plan.collect[i] + "\" is not a result of the base scene; its results are " + known});
    }
  }
  if (!out.diagnostics.empty()) return out;

  StudyTable table;
  table.name = plan.name;
  table.parameter = plan.parameter;
  table.x = plan.values;
  table.parameter2 = plan.parameter2;
  table.x2 = plan.values2;
  table.columns = plan.collect;
  for (const PointOutcome& o : outcomes) {
    std::vector<StudyValue> row;
    for (const std::string& key : plan.collect) row.push_back(ValueOf(o.results.value(key, nlohmann::json())));
    table.rows.push_back(std::move(row));
  }
  table.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.value = std::move(table);
  return out;
}

std::string StudyCsv(const StudyTable& t) {
  std::string csv = t.parameter + (t.parameter2.empty() ? "" : "," + t.parameter2);
  for (const std::string& c : t.columns) csv += "," + c;
  csv += "\n";
  for (size_t j = 0; j < t.rows.size(); ++j) {
    csv += FormatNumber(t.x[j]);
    if (!t.parameter2.empty()) csv += "," + FormatNumber(t.x2[j]);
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

std::string StudyResultsJson(const StudyTable& t, const StudyPlan& plan) {
  nlohmann::ordered_json results;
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
  return results.dump();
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
