// Studies: point generation, bad input, and results that do not depend on the thread count and
// equal single runs of the base scene.
#include "engine/study/study.h"

#include <gtest/gtest.h>

#include <thread>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "engine/avoidance/feature.h"
#include "engine/core/zone.h"
#include "engine/lqr/lqr_controller.h"
#include "engine/lqr/spec.h"
#include "engine/scene/format.h"
#include "engine/scene/scene.h"

namespace aeroform {
namespace {

namespace fs = std::filesystem;

// A study file beside the repository's scenes (so that base = "k1_avoid_linear.toml" resolves).
Result<StudyPlan> PlanOf(const std::string& study_text) {
  const auto parsed = ParseScene(study_text, AEROFORM_SOURCE_DIR "/scenes/s.toml");
  EXPECT_TRUE(parsed.ok()) << FormatAll(parsed.diagnostics);
  return CompileStudy(*parsed.value);
}

const char* kStudy = R"(kind = "study"
[study]
base = "k1_avoid_linear.toml"
parameter = "controller.avoid.lead_orbits"
from = 0.2
to = 0.5
count = 7
collect = ["realisable", "u0", "Q_linear", "solver"]
feasible = "realisable"
)";

TEST(Study, RangePointsAreEvenAndRoundDecimal) {
  const auto plan = PlanOf(kStudy);
  ASSERT_TRUE(plan.ok()) << FormatAll(plan.diagnostics);
  const std::vector<double> expect = {0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5};
  EXPECT_EQ(plan.value->values, expect);
  const std::vector<Setting> point = plan.value->SettingsOf(2);
  ASSERT_EQ(point.size(), 1u);
  EXPECT_EQ(point[0].key, "controller.avoid.lead_orbits");
  EXPECT_EQ(std::get<double>(point[0].value), 0.3);
}

TEST(Study, BadStudiesSayWhatIsWrong) {
  const std::string file = AEROFORM_SOURCE_DIR "/scenes/s.toml";
  auto errors = [&](const std::string& text) {
    const auto parsed = ParseScene(text, file);
    if (!parsed.ok()) return FormatAll(parsed.diagnostics);
    return FormatAll(CompileStudy(*parsed.value).diagnostics);
  };
  EXPECT_EQ(errors("kind = \"study\"\n[study]\nbase = \"nope.toml\"\nparameter = \"a.b\"\nvalues = [1]\n"
                   "collect = [\"u0\"]\n"),
            file + ":3:8: study.base: no such scene file: " + AEROFORM_SOURCE_DIR "/scenes/nope.toml\n");
  EXPECT_EQ(errors("kind = \"study\"\n[physics]\naltitude_km = 300\n[study]\nbase = \"demo.toml\"\n"
                   "parameter = \"a.b\"\nvalues = [1]\ncollect = [\"u0\"]\n"),
            file + ":3:15: physics.altitude_km: a study holds only name, kind, [study] and [view]; give it "
                   "in the base scene (demo.toml)\n");
  EXPECT_EQ(errors("kind = \"study\"\n[study]\nbase = \"demo.toml\"\nparameter = \"a.b\"\nvalues = [1]\nfrom = 0\n"
                   "collect = [\"u0\"]\n"),
            file + ":5:10: study.values: give either values or from, to and count, not both\n");
  EXPECT_EQ(errors("kind = \"study\"\n[study]\nbase = \"demo.toml\"\nparameter = \"a.b\"\nvalues = [1]\n"
                   "collect = [\"u0\"]\nlimits = [\"u0>1\"]\n"),
            file + ":7:10: study.limits: expected \"KEY=NUMBER\", e.g. \"delta_alpha_deg=90\", got \"u0>1\"\n");
  EXPECT_EQ(errors("kind = \"study\"\n[study]\nbase = \"demo.toml\"\nparameter = \"a.b\"\nvalues = [1]\n"
                   "collect = [\"u0\"]\nset = [\"a.b=2\", \"time.step_s\"]\n"),
            file + ":7:7: study.set: \"a.b\" is swept; it cannot also be set\n" + file +
                ":7:7: study.set: expected \"KEY=VALUE\", e.g. \"time.duration_orbits=4\", got \"time.step_s\"\n");
}

TEST(Study, SettingsApplyToEveryPointBeforeTheSweptValue) {
  std::string text = kStudy;
  text += "set = [\"time.step_s=2\"]\n";
  const auto plan = PlanOf(text);
  ASSERT_TRUE(plan.ok()) << FormatAll(plan.diagnostics);
  EXPECT_EQ(plan.value->set, std::vector<std::string>{"time.step_s=2"});
  EXPECT_EQ(plan.value->SettingsOf(1).size(), 1u);
  EXPECT_EQ(plan.value->PointText(1), "controller.avoid.lead_orbits=0.25");
  // the study's settings are the base's, under every point's value
  const auto table = RunStudy(*plan.value, 2);
  ASSERT_TRUE(table.ok()) << FormatAll(table.diagnostics);
  const std::vector<std::string> given = {"time.step_s=2", "controller.avoid.lead_orbits=0.25"};
  const auto alone = LoadScene(plan.value->base_file, given);
  const auto model = CompileScene(*alone.value);
  ASSERT_TRUE(model.ok());
  EXPECT_EQ(table.value->rows[1][1].number, AvoidanceOf(**model.value)->linear->u0);
}

TEST(Study, ResultsDoNotDependOnTheThreadCount) {
  const auto plan = PlanOf(kStudy);
  ASSERT_TRUE(plan.ok());
  const auto one = RunStudy(*plan.value, 1);
  const auto three = RunStudy(*plan.value, 3);
  ASSERT_TRUE(one.ok() && three.ok()) << FormatAll(one.diagnostics);
  EXPECT_EQ(StudyCsv(*one.value), StudyCsv(*three.value));
  EXPECT_EQ(one.value->rows.size(), 7u);
}

TEST(Study, EachRowIsTheRunOfTheBaseSceneAtThatPoint) {
  const auto plan = PlanOf(kStudy);
  const auto table = RunStudy(*plan.value, 2);
  ASSERT_TRUE(table.ok());
  for (size_t j = 0; j < plan.value->values.size(); ++j) {
    // the point as text (what a user would give with --set), against the study's typed values
    std::vector<std::string> overrides;
    for (const Setting& v : plan.value->SettingsOf(j)) overrides.push_back(v.key + "=" + FormatTomlFloat(std::get<double>(v.value)));
    const auto parsed = LoadScene(plan.value->base_file, overrides);
    const auto model = CompileScene(*parsed.value);
    ASSERT_TRUE(model.ok());
    const AvoidanceReport& a = *AvoidanceOf(**model.value);
    const std::vector<StudyValue>& row = table.value->rows[j];
    ASSERT_EQ(row[0].kind, StudyValue::Kind::kBool);
    EXPECT_EQ(row[0].flag, a.flies()) << j;
    if (a.flies()) {
      EXPECT_EQ(row[1].number, a.linear->u0) << j;
      EXPECT_EQ(row[2].number, a.linear->q) << j;
    } else {
      EXPECT_EQ(row[1].kind, StudyValue::Kind::kNull) << j;
    }
    EXPECT_EQ(row[3].text, a.linear->solver) << j;
  }
  // the late leads are infeasible, the early ones feasible: one transition
  EXPECT_EQ(FeasibilityTransitions(*table.value, "realisable").size(), 1u);
}

TEST(Study, AnUnknownResultKeyIsBadInput) {
  std::string text = kStudy;
  text.replace(text.find("\"solver\""), 8, "\"Qlin\"");
  const auto plan = PlanOf(text);
  ASSERT_TRUE(plan.ok());
  const auto table = RunStudy(*plan.value, 2);
  ASSERT_FALSE(table.ok());
  EXPECT_NE(FormatAll(table.diagnostics).find("study.collect[3]: \"Qlin\" is not a result of the base scene"),
            std::string::npos)
      << FormatAll(table.diagnostics);
}

TEST(Study, AnUnknownResultKeyStopsTheStudyAfterItsFirstPoint) {
  // the later points would fail on their own (a negative lead): on one thread none of them runs
  std::string text = kStudy;
  text.replace(text.find("\"solver\""), 8, "\"Qlin\"");
  const std::string range = "from = 0.2\nto = 0.5\ncount = 7";
  text.replace(text.find(range), range.size(), "values = [0.3, -1.0, -1.0]");
  const auto plan = PlanOf(text);
  ASSERT_TRUE(plan.ok()) << FormatAll(plan.diagnostics);
  const auto table = RunStudy(*plan.value, 1);
  ASSERT_FALSE(table.ok());
  const std::string said = FormatAll(table.diagnostics);
  EXPECT_NE(said.find("\"Qlin\" is not a result of the base scene"), std::string::npos) << said;
  EXPECT_EQ(said.find("study point"), std::string::npos) << said;
  // and with the key right, those points do fail
  std::string right = text;
  right.replace(right.find("\"Qlin\""), 6, "\"solver\"");
  const std::string failing = FormatAll(RunStudy(*PlanOf(right).value, 1).diagnostics);
  EXPECT_NE(failing.find("study point 1"), std::string::npos) << failing;
}

}  // namespace
}  // namespace aeroform

namespace aeroform {
namespace {

TEST(Study, GridPointsRunTheSecondParameterFastestOnLogAxes) {
  const auto plan = PlanOf(R"(kind = "study"
[study]
base = "k2_lqr_selection_base.toml"
parameter = "controller.lqr.r_x"
from = 1e12
to = 1e16
count = 161
spacing = "log"
parameter2 = "controller.lqr.r_yz"
values2 = [1e13, 1e14]
collect = ["stability_degree"]
)");
  ASSERT_TRUE(plan.ok()) << FormatAll(plan.diagnostics);
  const StudyPlan& p = *plan.value;
  ASSERT_EQ(p.values.size(), 322u);
  EXPECT_EQ(p.values[0], 1e12);
  EXPECT_EQ(p.values[1], 1e12);
  EXPECT_EQ(p.values2[1], 1e14);
  EXPECT_EQ(p.values[2], 1.05925372518e12);  // 10^12.025 to 12 digits
  EXPECT_EQ(p.values.back(), 1e16);
  EXPECT_EQ(p.PointText(3), "controller.lqr.r_x=1059253725180.0, controller.lqr.r_yz=1e+14");
  EXPECT_EQ(std::get<double>(p.SettingsOf(3)[0].value), 1.05925372518e12);
}

TEST(Study, SelectionTakesTheBestAllowedPointAndBreaksTiesBySecondKey) {
  StudyTable t;
  t.parameter = "a";
  t.x = {1, 2, 3, 4, 5};
  t.columns = {"score", "bad", "tie"};
  auto num = [](double v) { StudyValue s; s.kind = StudyValue::Kind::kNumber; s.number = v; return s; };
  auto flag = [](bool b) { StudyValue s; s.kind = StudyValue::Kind::kBool; s.flag = b; return s; };
  t.rows = {{num(1.0), flag(false), num(0.0)},
            {num(9.0), flag(true), num(9.0)},     // best score, but excluded
            {num(2.0), flag(false), num(1.0)},
            {num(2.001), flag(false), num(0.5)},  // the top allowed score
            {num(1.9995), flag(false), num(3.0)}};  // within 0.1 % of it, larger tie-break
  StudyPlan plan;
  plan.select = "score";
  plan.select_unless = "bad";
  plan.tie_break = "tie";
  plan.tie_tolerance = 1e-3;
  const StudySelection s = SelectBest(t, plan);
  ASSERT_TRUE(s.found);
  EXPECT_EQ(s.point, 4u);
  plan.tie_tolerance = 1e-5;
  EXPECT_EQ(SelectBest(t, plan).point, 3u);
}

}  // namespace
}  // namespace aeroform

namespace aeroform {
namespace {

TEST(Study, AStudyAsBaseRunsThatStudyPerPoint) {
  // σ = 100 m is the selection study's own setting: the nested point finds its weights, which
  // k2_lqr_reconfiguration_selected.toml carries
  const auto plan = PlanOf(R"(kind = "study"
[study]
base = "k2_lqr_selection.toml"
parameter = "controller.lqr.sigma_x_m"
also = ["controller.lqr.sigma_z_m"]
values = [100.0]
collect = ["best_r_x", "best_r_yz", "best_stability_degree"]
)");
  ASSERT_TRUE(plan.ok()) << FormatAll(plan.diagnostics);
  EXPECT_EQ(plan.value->PointText(0), "controller.lqr.sigma_x_m=100.0, controller.lqr.sigma_z_m=100.0");
  const auto table = RunStudy(*plan.value, 2);
  ASSERT_TRUE(table.ok()) << FormatAll(table.diagnostics);
  const auto selected = LoadScene(AEROFORM_SOURCE_DIR "/scenes/k2_lqr_reconfiguration_selected.toml");
  ASSERT_TRUE(selected.ok());
  EXPECT_EQ(table.value->rows[0][0].number, selected.value->spec.controller.Family<LqrControllerSpec>().r_x);
  EXPECT_EQ(table.value->rows[0][1].number, selected.value->spec.controller.Family<LqrControllerSpec>().r_yz);
  EXPECT_GT(table.value->rows[0][2].number, 0.0);
}

}  // namespace
}  // namespace aeroform

namespace aeroform {
namespace {

TEST(Study, ABadSweptKeyIsReportedOnceWithTheCountOfFailingPoints) {
  std::string text = kStudy;
  text.replace(text.find("lead_orbits"), 11, "lead");
  const auto plan = PlanOf(text);
  ASSERT_TRUE(plan.ok());
  const auto table = RunStudy(*plan.value, 2);
  ASSERT_FALSE(table.ok());
  ASSERT_EQ(table.diagnostics.size(), 2u) << FormatAll(table.diagnostics);
  EXPECT_NE(table.diagnostics[0].message.find("(study point 0: controller.avoid.lead=0.2)"), std::string::npos);
  EXPECT_EQ(table.diagnostics[1].message, "6 more of the 7 points failed too");
}


const char* kMonteCarlo = R"(kind = "study"
[study]
type = "monte_carlo"
base = "k1_avoid_linear.toml"
samples = 12
seed = 7
collect = ["zone_violated", "min_distance_m", "entered"]
)";

TEST(MonteCarlo, ErrorsFollowTheCovarianceAndDependOnSeedAndIndexOnly) {
  Matrix6d p = Matrix6d::Zero();
  const double sigma[6] = {2.0, 0.5, 1.0, 1e-3, 2e-3, 5e-4};
  for (int i = 0; i < 6; ++i) p(i, i) = sigma[i] * sigma[i];
  p(2, 3) = p(3, 2) = 0.6 * sigma[2] * sigma[3];  // a correlation, to check the factor's rotation
  const int n = 40000;
  const Matrix6d l = CovarianceFactor(p);
  EXPECT_LT((l * l.transpose() - p).norm(), 1e-12 * p.norm());
  const auto first = MonteCarloError(l, 11, 5);  // before any other draw
  Matrix6d sum = Matrix6d::Zero();
  for (int j = 0; j < n; ++j) {
    const auto d = MonteCarloError(l, 11, static_cast<uint64_t>(j));
    const Eigen::Map<const Vector6d> v(d.data());
    sum += v * v.transpose();
  }
  const Matrix6d sample = sum / n;
  for (int i = 0; i < 6; ++i) {
    // the variance of a variance estimate is 2σ⁴/n: 5 standard errors
    EXPECT_NEAR(sample(i, i) / p(i, i), 1.0, 5.0 * std::sqrt(2.0 / n)) << i;
  }
  EXPECT_NEAR(sample(2, 3) / (sigma[2] * sigma[3]), 0.6, 5.0 * std::sqrt(1.0 / n) * 1.2);
  EXPECT_NEAR(sample(0, 1) / (sigma[0] * sigma[1]), 0.0, 5.0 / std::sqrt(n));
  // the same (seed, j) gives the same draw after 40 000 others and on another thread (it compared
  // one call with itself); other seeds or indices do not
  std::array<double, 6> on_thread{};
  std::thread([&] { on_thread = MonteCarloError(l, 11, 5); }).join();
  EXPECT_EQ(on_thread, first);
  EXPECT_EQ(MonteCarloError(l, 11, 5), first);
  EXPECT_NE(MonteCarloError(l, 11, 5), MonteCarloError(l, 12, 5));
  EXPECT_NE(MonteCarloError(l, 11, 5), MonteCarloError(l, 11, 6));
}

TEST(MonteCarlo, TheLqrCovarianceKeepsItsCorrelation) {
  // σ_x'0 = −2ω σ_z0 exactly (models.md §5.3): a semidefinite covariance
  const double w = 1.1e-3;
  SelectionSettings sel;
  const Matrix6d l = CovarianceFactor(SelectionCovariance(w, sel));
  for (uint64_t j = 0; j < 20; ++j) {
    const auto d = MonteCarloError(l, 3, j);
    EXPECT_NEAR(d[3], -2.0 * w * d[2], 1e-9 * sel.sigma_z_m);
  }
}

TEST(MonteCarlo, EachSampleIsTheBaseSceneFromItsDrawnState) {
  const auto plan = PlanOf(kMonteCarlo);
  ASSERT_TRUE(plan.ok()) << FormatAll(plan.diagnostics);
  ASSERT_EQ(plan.value->values.size(), 12u);
  EXPECT_EQ(plan.value->parameter, "sample");
  // the base's state plus the zone covariance's draw
  const auto base = LoadScene(AEROFORM_SOURCE_DIR "/scenes/k1_avoid_linear.toml");
  const auto model = CompileScene(*base.value);
  const Vector6d nominal = (*model.value)->x0_O[1] - (*model.value)->x0_O[0];
  const auto delta = MonteCarloError(CovarianceFactor(InitialErrorCovariance(
                                         base.value->spec.zone.sigma_position_m, base.value->spec.zone.sigma_velocity_mps)),
                                     7, 4);
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(plan.value->inputs[4][i], delta[i]);
    EXPECT_EQ(plan.value->initial_states[4][i], nominal[static_cast<Eigen::Index>(i)] + delta[i]);
  }
  const std::vector<Setting> sample = plan.value->SettingsOf(4);
  ASSERT_EQ(sample.size(), 1u);
  EXPECT_EQ(sample[0].key, "initial.relative_state");
  EXPECT_EQ(std::get<Vec6>(sample[0].value), plan.value->initial_states[4]);

  const auto table = RunStudy(*plan.value, 2);
  ASSERT_TRUE(table.ok()) << FormatAll(table.diagnostics);
  EXPECT_EQ(StudyCsv(*table.value).rfind("sample,delta_x_m,delta_y_m,delta_z_m,delta_vx_mps,delta_vy_mps,delta_vz_mps,"
                                         "zone_violated,min_distance_m,entered\n0,", 0), 0u);
  // statistics: the rate is the share of true, percentiles those of the column
  const nlohmann::json results = nlohmann::json(StudyResults(*table.value, *plan.value));
  EXPECT_EQ(results["samples"], 12);
  int violated = 0;
  std::vector<double> d;
  for (const auto& row : table.value->rows) {
    violated += row[0].flag ? 1 : 0;
    d.push_back(row[1].number);
  }
  EXPECT_DOUBLE_EQ(results["zone_violated_rate"].get<double>(), violated / 12.0);
  std::sort(d.begin(), d.end());
  // p50 of 12 values: halfway between the 6th and 7th; p95: at 10.45 of 0..11
  EXPECT_DOUBLE_EQ(results["min_distance_m_p50"].get<double>(), 0.5 * (d[5] + d[6]));
  EXPECT_DOUBLE_EQ(results["min_distance_m_p95"].get<double>(), d[10] + 0.45 * (d[11] - d[10]));
  EXPECT_DOUBLE_EQ(results["min_distance_m_max"].get<double>(), d[11]);
  EXPECT_TRUE(results.contains("entered_rate"));
}

TEST(MonteCarlo, BadMonteCarloStudiesSayWhatIsWrong) {
  std::string text = kMonteCarlo;
  const auto with = [&](const std::string& extra) {
    const auto parsed = ParseScene(text + extra, AEROFORM_SOURCE_DIR "/scenes/s.toml");
    return FormatAll(CompileStudy(*parsed.value).diagnostics);
  };
  EXPECT_NE(with("parameter = \"aero.epsilon\"\n").find("study.parameter: a monte_carlo study sweeps nothing"),
            std::string::npos);
  EXPECT_NE(with("covariance = \"diagonal\"\n").find("study.sigma: covariance = \"diagonal\" needs sigma"),
            std::string::npos);
  text = "kind = \"study\"\n[study]\ntype = \"monte_carlo\"\nbase = \"k1_avoid_linear.toml\"\ncollect = [\"J\"]\n";
  EXPECT_NE(with("").find("study.samples: give the number of samples"), std::string::npos);
}

TEST(Shards, MergedShardsGiveTheWholeTable) {
  const auto plan = PlanOf(kStudy);
  ASSERT_TRUE(plan.ok());
  const auto whole = RunStudy(*plan.value, 2);
  ASSERT_TRUE(whole.ok());
  std::vector<ShardFile> shards;
  for (size_t i : {2u, 0u, 1u}) {  // any order
    const auto part = RunStudy(*plan.value, 1, {}, {i, 3});
    ASSERT_TRUE(part.ok());
    for (size_t j : part.value->points) EXPECT_EQ(j % 3, i);
    const auto file = ParseShard(ShardJson(*part.value, {i, 3}, 7, "s.toml", "/x/s.toml", "scene"), "f");
    ASSERT_TRUE(file.ok()) << FormatAll(file.diagnostics);
    shards.push_back(*file.value);
  }
  const auto merged = MergeShards(*plan.value, shards);
  ASSERT_TRUE(merged.ok()) << FormatAll(merged.diagnostics);
  EXPECT_EQ(StudyCsv(*merged.value), StudyCsv(*whole.value));
  EXPECT_EQ(StudyResults(*merged.value, *plan.value), StudyResults(*whole.value, *plan.value));

  // a missing, doubled or foreign shard is refused
  auto message = [&](std::vector<ShardFile> s) { return FormatAll(MergeShards(*plan.value, s).diagnostics); };
  EXPECT_NE(message({shards[1], shards[2]}).find("missing shard(s) 2 of 3"), std::string::npos);  // 0 and 1
  EXPECT_NE(message({shards[1], shards[1], shards[2]}).find("shard 0 of 3 is given twice"), std::string::npos);
  std::vector<ShardFile> foreign = shards;
  foreign[1].scene_toml = "other";
  EXPECT_NE(message(foreign).find("different study scenes"), std::string::npos);
  EXPECT_NE(FormatAll(ParseShard("{}", "f.json").diagnostics).find("f.json: not a shard"), std::string::npos);
}

}  // namespace
}  // namespace aeroform
