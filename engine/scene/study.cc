#include "engine/scene/study.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "engine/core/number_text.h"
#include "engine/scene/format.h"

namespace aeroform {

std::string StudyPlan::OverrideOf(size_t j) const { return parameter + "=" + FormatTomlFloat(values[j]); }

Loaded<StudyPlan> CompileStudy(const ParsedScene& scene) {
  const StudySpec& s = scene.spec.study;
  Loaded<StudyPlan> out;
  auto error = [&](const std::string& key, const std::string& message) {
    Diagnostic d{scene.file, 0, 0, key, message};
    std::string at = key;
    while (!at.empty() && !scene.sources.count(at)) {
      const size_t dot = at.find_last_of('.');
      at = dot == std::string::npos ? std::string() : at.substr(0, dot);
    }
    if (!at.empty()) {
      const SourcePos& p = scene.sources.at(at);
      d.file = p.file.empty() ? scene.file : p.file;
      d.line = p.line;
      d.column = p.column;
    }
    out.diagnostics.push_back(std::move(d));
  };

  // the base scene holds the model; the study only says what to vary and collect
  for (const auto& [key, pos] : scene.sources) {
    const std::string section = key.substr(0, key.find('.'));
    if (section != "name" && section != "kind" && section != "study" && section != "view" &&
        key.find('.') != std::string::npos) {
      error(key, "a study holds only name, kind, [study] and [view]; give it in the base scene (" +
                     (s.base.empty() ? std::string("study.base") : s.base) + ")");
    }
  }
  StudyPlan plan;
  plan.name = scene.spec.name;
  if (s.base.empty()) {
    error("study.base", "give the base scene file, e.g. base = \"k1_avoid_linear.toml\"");
  } else {
    const std::filesystem::path base(s.base);
    plan.base_file = base.is_absolute() ? base.string()
                                        : (std::filesystem::path(scene.file).parent_path() / base).string();
    if (!std::filesystem::is_regular_file(plan.base_file)) {
      error("study.base", "no such scene file: " + plan.base_file);
    }
  }
  if (s.parameter.empty()) error("study.parameter", "give the swept key, e.g. controller.avoid.lead_orbits");
  plan.parameter = s.parameter;
  const bool range = s.from || s.to || s.count > 0;
  if (!s.values.empty() && range) {
    error("study.values", "give either values or from, to and count, not both");
  } else if (range) {
    if (!s.from || !s.to || s.count < 2) {
      error(!s.from ? "study.from" : !s.to ? "study.to" : "study.count",
            "a range needs from, to and a count of at least 2");
    } else {
      for (int64_t j = 0; j < s.count; ++j) {
        // a fixed set of points, rounded to 12 significant digits so that 0.01 + 5·0.01 is 0.06
        const double v = *s.from + (*s.to - *s.from) * static_cast<double>(j) / static_cast<double>(s.count - 1);
        char text[32];
        std::snprintf(text, sizeof text, "%.12g", v);
        plan.values.push_back(std::strtod(text, nullptr));
      }
    }
  } else if (s.values.empty()) {
    error("study.values", "give the points: values = [...], or from, to and count");
  } else {
    plan.values = s.values;
  }
  if (s.collect.empty()) error("study.collect", "give the summary.json result keys to collect");
  plan.collect = s.collect;
  for (size_t i = 0; i < s.chart.size(); ++i) {
    if (std::find(s.collect.begin(), s.collect.end(), s.chart[i]) == s.collect.end()) {
      error("study.chart", "charts only collected keys; " + FormatTomlString(s.chart[i]) + " is not in study.collect");
    }
  }
  plan.chart = s.chart;
  if (!s.feasible.empty() && std::find(s.collect.begin(), s.collect.end(), s.feasible) == s.collect.end()) {
    error("study.feasible", FormatTomlString(s.feasible) + " is not in study.collect");
  }
  plan.feasible = s.feasible;
  for (size_t i = 0; i < s.limits.size(); ++i) {
    const std::string& text = s.limits[i];
    const size_t eq = text.find('=');
    char* end = nullptr;
    const double value = eq == std::string::npos ? 0.0 : std::strtod(text.c_str() + eq + 1, &end);
    const std::string key = text.substr(0, eq);
    if (eq == std::string::npos || end == text.c_str() + eq + 1 || *end != '\0' || !std::isfinite(value)) {
      error("study.limits", "expected \"KEY=NUMBER\", e.g. \"delta_alpha_deg=90\", got " + FormatTomlString(text));
    } else if (std::find(s.chart.begin(), s.chart.end(), key) == s.chart.end() &&
               std::find(s.collect.begin(), s.collect.end(), key) == s.collect.end()) {
      error("study.limits", FormatTomlString(key) + " is not a collected key");
    } else {
      plan.limits.emplace_back(key, value);
    }
  }
  plan.transition_label = s.transition_label;
  if (out.diagnostics.empty()) out.value = std::move(plan);
  return out;
}

}  // namespace aeroform
