#include "engine/scene/study.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "engine/core/number_text.h"
#include "engine/scene/format.h"

namespace aeroform {
namespace {

// The swept keys' values at point j.
std::vector<std::string> SweptOverrides(const StudyPlan& p, size_t j) {
  std::vector<std::string> out = {p.parameter + "=" + FormatTomlFloat(p.values[j])};
  for (const std::string& key : p.also) out.push_back(key + "=" + FormatTomlFloat(p.values[j]));
  if (!p.parameter2.empty()) out.push_back(p.parameter2 + "=" + FormatTomlFloat(p.values2[j]));
  return out;
}

}  // namespace

std::vector<std::string> StudyPlan::OverridesOf(size_t j) const {
  std::vector<std::string> out = SweptOverrides(*this, j);
  out.insert(out.begin(), set.begin(), set.end());
  return out;
}

std::string StudyPlan::PointText(size_t j) const {
  std::string text;
  for (const std::string& one : SweptOverrides(*this, j)) text += (text.empty() ? "" : ", ") + one;
  return text;
}

Loaded<StudyPlan> CompileStudy(const ParsedScene& scene) {
  const StudySpec& s = scene.spec.study;
  Loaded<StudyPlan> out;
  auto error = [&](const std::string& key, const std::string& message) {
    out.diagnostics.push_back(DiagnosticAt(scene, key, message));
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
  plan.parameter2 = s.parameter2;
  plan.also = s.also;
  // one axis: a list, or from, to, count (linear or log), rounded to 12 significant digits so that
  // 0.01 + 5·0.01 is 0.06 and 10^12.025 prints as it parses
  auto axis = [&](const std::string& suffix, const std::vector<double>& values, const std::optional<double>& from,
                  const std::optional<double>& to, int64_t count, const std::string& spacing, bool& log) {
    std::vector<double> points;
    const std::string k = "study.";
    const bool range = from || to || count > 0;
    log = spacing == "log";
    if (!values.empty() && range) {
      error(k + "values" + suffix, "give either values" + suffix + " or from" + suffix + ", to" + suffix +
                                       " and count" + suffix + ", not both");
    } else if (range) {
      if (!from || !to || count < 2) {
        error(k + (!from ? "from" : !to ? "to" : "count") + suffix,
              "a range needs from" + suffix + ", to" + suffix + " and a count" + suffix + " of at least 2");
      } else if (log && !(*from > 0.0 && *to > 0.0)) {
        error(k + "from" + suffix, "a log range needs from" + suffix + " and to" + suffix + " > 0");
      } else {
        for (int64_t j = 0; j < count; ++j) {
          const double f = static_cast<double>(j) / static_cast<double>(count - 1);
          const double v = log ? std::pow(10.0, std::log10(*from) + (std::log10(*to) - std::log10(*from)) * f)
                               : *from + (*to - *from) * f;
          char text[32];
          std::snprintf(text, sizeof text, "%.12g", v);
          points.push_back(std::strtod(text, nullptr));
        }
      }
    } else if (values.empty()) {
      error(k + "values" + suffix, "give the points: values" + suffix + " = [...], or from" + suffix + ", to" +
                                       suffix + " and count" + suffix);
    } else {
      points = values;
    }
    return points;
  };
  plan.axis1 = axis("", s.values, s.from, s.to, s.count, s.spacing, plan.log1);
  if (!s.parameter2.empty()) {
    plan.axis2 = axis("2", s.values2, s.from2, s.to2, s.count2, s.spacing2, plan.log2);
    for (double a : plan.axis1) {
      for (double b : plan.axis2) plan.values.push_back(a), plan.values2.push_back(b);
    }
  } else {
    if (!s.values2.empty() || s.from2 || s.to2 || s.count2 > 0) error("study.parameter2", "give the second key of the grid");
    plan.values = plan.axis1;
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
  for (const std::string& text : s.set) {
    const size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
      error("study.set", "expected \"KEY=VALUE\", e.g. \"time.duration_orbits=4\", got " + FormatTomlString(text));
    } else if (text.substr(0, eq) == s.parameter || text.substr(0, eq) == s.parameter2) {
      error("study.set", FormatTomlString(text.substr(0, eq)) + " is swept; it cannot also be set");
    } else {
      plan.set.push_back(text);
    }
  }
  for (const auto& [key, name] : {std::pair{&s.select, "study.select"}, std::pair{&s.select_unless, "study.select_unless"},
                                  std::pair{&s.tie_break, "study.tie_break"}}) {
    if (!key->empty() && std::find(s.collect.begin(), s.collect.end(), *key) == s.collect.end()) {
      error(name, FormatTomlString(*key) + " is not in study.collect");
    }
  }
  plan.select = s.select;
  plan.select_unless = s.select_unless;
  plan.tie_break = s.tie_break;
  plan.tie_tolerance = s.tie_tolerance;
  if (out.diagnostics.empty()) out.value = std::move(plan);
  return out;
}

}  // namespace aeroform
