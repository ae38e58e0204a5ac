#include "engine/scene/study.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>

#include <Eigen/Eigenvalues>
#include <random>

#include "engine/core/number_text.h"
#include "engine/core/zone.h"
#include "engine/scene/family.h"
#include "engine/scene/format.h"

namespace aeroform {
namespace {

// The swept keys' values at point j.
std::vector<Setting> SweptSettings(const StudyPlan& p, size_t j) {
  if (p.monte_carlo) return {{"initial.relative_state", p.initial_states[j]}};
  std::vector<Setting> out = {{p.parameter, p.values[j]}};
  for (const std::string& key : p.also) out.push_back({key, p.values[j]});
  if (!p.parameter2.empty()) out.push_back({p.parameter2, p.values2[j]});
  return out;
}

// A Monte Carlo study's samples: the base scene's initial relative state (with the study's
// settings) plus an error drawn from the chosen covariance.
template <class Error>
void DrawSamples(const ParsedScene& scene, StudyPlan& plan, const Error& error, Diagnostics& diagnostics) {
  const StudySpec& s = scene.spec.study;
  auto base = LoadScene(plan.base_file, plan.set);
  if (!base.ok()) {
    diagnostics.insert(diagnostics.end(), base.diagnostics.begin(), base.diagnostics.end());
    return;
  }
  if (base.value->spec.kind != "run") {
    error("study.base", "the base of a monte_carlo study is a run scene, not a study");
    return;
  }
  auto compiled = CompileScene(*base.value);
  if (!compiled.ok()) {
    diagnostics.insert(diagnostics.end(), compiled.diagnostics.begin(), compiled.diagnostics.end());
    return;
  }
  const Model& model = **compiled.value;
  const SceneSpec& b = base.value->spec;
  Matrix6d p = Matrix6d::Zero();
  if (s.covariance == "zone") {
    p = InitialErrorCovariance(b.zone.sigma_position_m, b.zone.sigma_velocity_mps);
  } else if (const ControllerFamily* family = FamilyNamed(s.covariance); family && family->study_covariance) {
    p = family->study_covariance(b, model);
  } else if (!s.sigma) {
    error("study.sigma", "covariance = \"diagonal\" needs sigma = [σx, σy, σz, σx', σy', σz'] in m and m/s");
    return;
  } else {
    for (int i = 0; i < 6; ++i) {
      const double sigma = (*s.sigma)[static_cast<size_t>(i)];
      if (!(sigma >= 0.0 && std::isfinite(sigma))) {
        error("study.sigma", "must be finite and >= 0, got " + FormatNumber(sigma));
        return;
      }
      p(i, i) = sigma * sigma;
    }
  }
  const Vector6d nominal = model.x0_O[1] - model.x0_O[0];
  plan.parameter = "sample";
  plan.monte_carlo = true;
  plan.input_columns = {"delta_x_m", "delta_y_m", "delta_z_m", "delta_vx_mps", "delta_vy_mps", "delta_vz_mps"};
  const Matrix6d factor = CovarianceFactor(p);
  for (int64_t j = 0; j < s.samples; ++j) {
    const std::array<double, 6> delta = MonteCarloError(factor, static_cast<uint64_t>(s.seed), static_cast<uint64_t>(j));
    std::array<double, 6> state{};
    for (size_t i = 0; i < 6; ++i) state[i] = nominal[static_cast<Eigen::Index>(i)] + delta[i];
    plan.values.push_back(static_cast<double>(j));
    plan.inputs.emplace_back(delta.begin(), delta.end());
    plan.initial_states.push_back(state);
  }
  plan.axis1 = plan.values;
}

}  // namespace

Matrix6d CovarianceFactor(const Matrix6d& covariance) {
  // P = V·D·Vᵀ, L = V·sqrt(D)
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(covariance);
  return eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
}

std::array<double, 6> MonteCarloError(const Matrix6d& factor, uint64_t seed, uint64_t j) {
  std::seed_seq seq{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32), static_cast<uint32_t>(j),
                    static_cast<uint32_t>(j >> 32)};
  std::mt19937_64 engine(seq);
  std::normal_distribution<double> normal;
  Vector6d xi;
  for (int i = 0; i < 6; ++i) xi[i] = normal(engine);
  const Vector6d delta = factor * xi;
  return {delta[0], delta[1], delta[2], delta[3], delta[4], delta[5]};
}

std::vector<Setting> StudyPlan::SettingsOf(size_t j) const { return SweptSettings(*this, j); }

std::string StudyPlan::PointText(size_t j) const {
  if (monte_carlo) return "sample " + std::to_string(j);
  std::string text;
  for (const Setting& one : SweptSettings(*this, j)) {
    text += (text.empty() ? "" : ", ") + one.key + "=" + FormatTomlFloat(std::get<double>(one.value));
  }
  return text;
}

namespace {

// The file a study's `base` names: as given if absolute, else beside the study file.
std::string BaseFileOf(const std::string& study_file, const std::string& base) {
  const std::filesystem::path p(base);
  return p.is_absolute() ? p.string() : (std::filesystem::path(study_file).parent_path() / p).string();
}

// A study's base may be a study, whose base may be one too: follows the chain of bases from `file`
// (whose base is `base_file`) and says what is wrong with it (a cycle, too deep), or "".
std::string StudyChainError(const std::string& file, const std::string& base_file) {
  namespace fs = std::filesystem;
  auto same_file = [](const std::string& a, const std::string& b) {
    std::error_code ec;
    return fs::equivalent(a, b, ec);
  };
  std::vector<std::string> chain = {file};
  for (std::string next = base_file; !next.empty();) {
    chain.push_back(next);
    for (size_t i = 0; i + 1 < chain.size(); ++i) {
      if (!same_file(chain[i], next)) continue;
      std::string text;
      for (size_t k = i; k < chain.size(); ++k) text += (k > i ? " → " : "") + fs::path(chain[k]).lexically_normal().string();
      return "a study cycle: " + text;
    }
    // only the kind and the base matter here; the base's own errors are reported when it runs
    const auto parsed = LoadScene(next);
    if (!parsed.ok() || parsed.value->spec.kind != "study" || parsed.value->spec.study.base.empty()) break;
    if (chain.size() - 1 > kMaxStudyDepth) {
      return "studies of studies nest at most " + std::to_string(kMaxStudyDepth) + " deep; " +
             fs::path(next).lexically_normal().string() + " is " + std::to_string(chain.size() - 1) + " deep";
    }
    next = BaseFileOf(next, parsed.value->spec.study.base);
    if (!fs::is_regular_file(next)) break;
  }
  return "";
}

// Adds a diagnostic at a key.
using Error = std::function<void(const std::string& key, const std::string& message)>;

// A study holds only name, kind, [study] and [view]: the base scene holds the model.
void CheckOnlyStudyKeys(const ParsedScene& scene, const Error& error) {
  const StudySpec& s = scene.spec.study;
  for (const auto& [key, pos] : scene.sources) {
    const std::string section = key.substr(0, key.find('.'));
    if (section != "name" && section != "kind" && section != "study" && section != "view" &&
        key.find('.') != std::string::npos) {
      error(key, "a study holds only name, kind, [study] and [view]; give it in the base scene (" +
                     (s.base.empty() ? std::string("study.base") : s.base) + ")");
    }
  }
}

// The base scene's file, which must exist and not lead back to this study.
void CompileBase(const ParsedScene& scene, StudyPlan& plan, const Error& error) {
  const StudySpec& s = scene.spec.study;
  if (s.base.empty()) {
    error("study.base", "give the base scene file, e.g. base = \"k1_avoid_linear.toml\"");
  } else {
    plan.base_file = BaseFileOf(scene.file, s.base);
    if (!std::filesystem::is_regular_file(plan.base_file)) {
      error("study.base", "no such scene file: " + plan.base_file);
    } else if (std::string chain = StudyChainError(scene.file, plan.base_file); !chain.empty()) {
      error("study.base", chain);
    }
  }
}

// A Monte Carlo study: the samples are the points; it sweeps nothing.
void CheckMonteCarlo(const StudySpec& s, const Error& error) {
  for (const auto& [key, given] : {std::pair{"parameter", !s.parameter.empty()}, std::pair{"values", !s.values.empty()},
                                   std::pair{"from", s.from.has_value()}, std::pair{"to", s.to.has_value()},
                                   std::pair{"count", s.count > 0}, std::pair{"parameter2", !s.parameter2.empty()},
                                   std::pair{"also", !s.also.empty()}}) {
    if (given) error(std::string("study.") + key, "a monte_carlo study sweeps nothing; give samples (and seed, covariance)");
  }
  if (s.samples < 1) error("study.samples", "give the number of samples, e.g. samples = 200");
}

// One axis of a sweep: a list, or from, to, count (linear or log), rounded to 12 significant digits
// so that 0.01 + 5·0.01 is 0.06 and 10^12.025 prints as it parses.
std::vector<double> AxisOf(const std::string& suffix, const std::vector<double>& values, const std::optional<double>& from,
                           const std::optional<double>& to, int64_t count, const std::string& spacing, bool& log,
                           const Error& error) {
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
}

// A sweep: its one or two keys and their points (a grid for two).
void CompileSweep(const StudySpec& s, StudyPlan& plan, const Error& error) {
  for (const auto& [key, given] : {std::pair{"samples", s.samples > 0}, std::pair{"sigma", s.sigma.has_value()}}) {
    if (given) error(std::string("study.") + key, "is for type = \"monte_carlo\"");
  }
  if (s.parameter.empty()) error("study.parameter", "give the swept key, e.g. physics.altitude_km");
  plan.parameter = s.parameter;
  plan.parameter2 = s.parameter2;
  plan.also = s.also;
  plan.axis1 = AxisOf("", s.values, s.from, s.to, s.count, s.spacing, plan.log1, error);
  if (!s.parameter2.empty()) {
    plan.axis2 = AxisOf("2", s.values2, s.from2, s.to2, s.count2, s.spacing2, plan.log2, error);
    for (double a : plan.axis1) {
      for (double b : plan.axis2) plan.values.push_back(a), plan.values2.push_back(b);
    }
  } else {
    if (!s.values2.empty() || s.from2 || s.to2 || s.count2 > 0) error("study.parameter2", "give the second key of the grid");
    plan.values = plan.axis1;
  }
}

// What is collected, charted, held feasible and drawn as limits: keys of study.collect.
void CompileCollected(const StudySpec& s, StudyPlan& plan, const Error& error) {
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
}

// The keys every point sets, and the selection of the best point.
void CompileSetAndSelect(const StudySpec& s, StudyPlan& plan, const Error& error) {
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
}

}  // namespace

Result<StudyPlan> CompileStudy(const ParsedScene& scene) {
  const StudySpec& s = scene.spec.study;
  Result<StudyPlan> out;
  const Error error = [&](const std::string& key, const std::string& message) {
    out.diagnostics.push_back(DiagnosticAt(scene, key, message));
  };
  CheckOnlyStudyKeys(scene, error);
  StudyPlan plan;
  plan.name = scene.spec.name;
  CompileBase(scene, plan, error);
  const bool monte_carlo = s.type == "monte_carlo";
  if (monte_carlo) {
    CheckMonteCarlo(s, error);
  } else {
    CompileSweep(s, plan, error);
  }
  CompileCollected(s, plan, error);
  CompileSetAndSelect(s, plan, error);
  if (monte_carlo && out.diagnostics.empty()) DrawSamples(scene, plan, error, out.diagnostics);
  if (out.diagnostics.empty()) out.value = std::move(plan);
  return out;
}

}  // namespace aeroform
