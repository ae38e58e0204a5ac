// The toy family flown as a user would fly a family of their own: registered by this program, read
// from its own section, compiled, flown into a folder, drawn with its own panel and plot, and
// written with its own telemetry column.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/core/sim.h"
#include "engine/scene/families.h"
#include "engine/scene/scene.h"
#include "render/dashboard/dashboard.h"
#include "render/run/run.h"
#include "tests/family/drift/family.h"

namespace aeroform::drift {
namespace {

namespace fs = std::filesystem;

// the registration lines of a program's own family (docs/development.md, "Adding a controller")
class Registered : public ::testing::Environment {
 public:
  void SetUp() override {
    ASSERT_TRUE(RegisterFamily(kFamily).ok());
    ASSERT_TRUE(dashboard::RegisterFamilyView(kView).ok());
  }
};
const auto* const kRegistered = ::testing::AddGlobalTestEnvironment(new Registered);

// Two orbits of 400 km on the linear model; satellite 2 face-on for the first 900 s.
constexpr const char* kScene = R"(name = "drift_demo"
[physics]
altitude_km = 400.0
[aero]
force_model = "drag_only"
[initial]
relative_state = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
[time]
step_s = 5.0
frame_interval_steps = 60
duration_orbits = 2.0
[controller]
type = "drift"
[controller.drift]
start_s = 0.0
burn_s = 900.0
)";

fs::path Folder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("aeroform_drift_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path WriteScene(const fs::path& dir, const std::string& text) {
  const fs::path file = dir / "drift.toml";
  std::ofstream(file) << text;
  return file;
}

std::string Read(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(DriftFamily, DeclaresItsTypeSectionAndPlotInTheSchema) {
  const auto types = ControllerTypes();
  EXPECT_NE(std::find(types.begin(), types.end(), "drift"), types.end());
  EXPECT_EQ(types.back(), "external");  // a program's family comes before the Python one
  EXPECT_NE(std::string(ControllerTypesDoc()).find("drift (a test's own family), external"), std::string::npos);
  const auto plots = PlotNames();
  EXPECT_EQ(plots.back(), "drift");
  const std::string schema = SchemaMarkdown();
  EXPECT_NE(schema.find("| `controller.drift.burn_s` | number | s | `600.0` | > 0 |"), std::string::npos);
  EXPECT_NE(schema.find("| `controller.drift.start_s` | number | s | `0.0` | >= 0 |"), std::string::npos);
  // the resolved scene writes the section after the built-in families' sections
  const Result<ParsedScene> parsed = ParseScene(kScene, "drift.toml");
  ASSERT_TRUE(parsed.ok()) << parsed.Message();
  const std::string resolved = ResolvedToml(parsed.value->spec);
  EXPECT_LT(resolved.find("[controller.thrust]"), resolved.find("[controller.drift]\nstart_s = 0.0\nburn_s = 900.0\n"));
  EXPECT_EQ(parsed.value->spec.view.plots, (std::vector<std::string>{"drift", "distance"}));
}

TEST(DriftFamily, RegisteringANameOrTypeTwiceFails) {
  EXPECT_FALSE(RegisterFamily(kFamily).ok());
  ControllerFamily lqr_again = kFamily;
  lqr_again.name = "drift2";
  lqr_again.section = "drift2";
  lqr_again.plots = {};
  const Status taken = RegisterFamily(lqr_again);
  EXPECT_EQ(taken.Message(), "the family \"drift2\": its controller.type \"drift\" is taken");
  EXPECT_FALSE(dashboard::RegisterFamilyView(kView).ok());
}

TEST(DriftFamily, BadValuesInItsSectionAreLocatedAndNothingIsWritten) {
  const fs::path dir = Folder("bad");
  std::string text = kScene;
  text.replace(text.find("burn_s = 900.0"), 14, "burn_s = -5.0");
  text.replace(text.find("start_s = 0.0"), 13, "strat_s = 0.0");
  const fs::path file = WriteScene(dir, text);
  run::RunRequest request;
  request.out_dir = dir / "out";
  const run::Report report = run::RunFile(file.string(), {}, request);
  EXPECT_EQ(report.outcome, run::Outcome::kBadInput);
  const std::string f = file.string();
  EXPECT_EQ(MessageOf(report.diagnostics),
            f + ":16:10: controller.drift.burn_s: must be > 0, got -5\n" +
            f + ":15:1: controller.drift.strat_s: unknown key; did you mean 'start_s'?");
  EXPECT_FALSE(fs::exists(dir / "out"));
  // the family's own compile check, at the key
  text = kScene;
  text.replace(text.find("start_s = 0.0"), 13, "start_s = 1e6");
  const run::Report late = run::RunFile(WriteScene(dir, text).string(), {}, request);
  ASSERT_EQ(late.diagnostics.size(), 1u);
  EXPECT_EQ(late.diagnostics[0].key, "controller.drift.start_s");
  EXPECT_EQ(late.diagnostics[0].line, 15);
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

// telemetry.csv as columns of numbers
std::map<std::string, std::vector<double>> Columns(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (size_t i = 0; i < names.size(); ++i) {
      std::getline(row, cell, ',');
      columns[names[i]].push_back(cell.empty() ? NAN : std::stod(cell));
    }
  }
  return columns;
}

TEST(DriftFamily, FliesIntoAFolderWithItsOwnColumnResultAndReviewPlot) {
  const fs::path dir = Folder("fly");
  run::RunRequest request;
  request.out_dir = dir / "out";
  request.render = true;
  const run::Report report = run::RunFile(WriteScene(dir, kScene).string(), {}, request);
  ASSERT_TRUE(report.ok()) << report.Message();
  const std::string csv = Read(dir / "out" / "telemetry.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_TRUE(header.ends_with(",linear_rel_z_m,drift_rate_mps")) << header;  // after every run's columns

  // the column against a second method: over a whole orbit of free motion (after the burn) the
  // mean along-track velocity x' is the secular drift rate, whatever the oscillation's phase
  const auto c = Columns(csv);
  const std::vector<double>& t = c.at("t_s");
  const std::vector<double>& vx = c.at("rel_vx_mps");
  const std::vector<double>& drift = c.at("drift_rate_mps");
  // (a window of whole 5-s steps is within 2.5 s of the 5,554-s period: 5e-4 of the oscillation)
  const double period_s = 2.0 * std::numbers::pi * std::sqrt(std::pow(6771e3, 3) / 3.986004418e14);
  const size_t first = 200, count = static_cast<size_t>(std::lround(period_s / 5.0));  // from t = 1000 s
  ASSERT_EQ(t[first], 1000.0);
  double sum = 0.0;
  for (size_t i = first; i < first + count; ++i) sum += vx[i];
  const double mean_vx = sum / static_cast<double>(count);
  EXPECT_GT(std::abs(drift.back()), 1e-3);  // the burn left a drift
  EXPECT_NEAR(drift.back(), mean_vx, 2e-3 * std::abs(mean_vx));
  EXPECT_EQ(drift.front(), 0.0);  // from rest: no drift before the burn acts
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] >= 1000.0) {  // the plate is back edge-on (its slew takes ~20 s)
      ASSERT_NEAR(drift[i], drift.back(), 1e-9 * std::abs(drift.back())) << t[i];  // free motion: constant
    }
  }
  const auto summary = nlohmann::json::parse(Read(dir / "out" / "summary.json"));
  EXPECT_NEAR(summary["results"]["drift_rate_final_mps"].get<double>(), drift.back(), 1e-9 * std::abs(drift.back()));
  EXPECT_TRUE(fs::exists(dir / "out" / "frames" / "frame_000000.png"));
  const std::string review = Read(dir / "out" / "review.html");
  EXPECT_NE(review.find("along-track drift rate [m/s]"), std::string::npos);
  fs::remove_all(dir);
}

// The texts of a draw list.
std::vector<std::string> Texts(const draw::DrawList& list) {
  std::vector<std::string> texts;
  for (const draw::Item& item : list.items) {
    if (const auto* t = std::get_if<draw::Text>(&item.shape)) texts.push_back(t->utf8);
  }
  return texts;
}

TEST(DriftFamily, DrawsItsOwnPanelNumbersAndPlot) {
  const Result<ParsedScene> parsed = ParseScene(kScene, "drift.toml");
  ASSERT_TRUE(parsed.ok()) << parsed.Message();
  const auto model = CompileScene(*parsed.value);
  ASSERT_TRUE(model.ok()) << model.Message();
  text::GlyphAtlas atlas{text::AssetsDir()};
  dashboard::Dashboard d(dashboard::ViewOptionsOf(parsed.value->spec.view), atlas);
  State state = InitialState(**model.value);
  for (int i = 0; i < 100; ++i) Step(**model.value, state);  // 500 s: burning
  const Snapshot burning = MakeSnapshot(**model.value, state, 1);
  d.Observe(burning);
  const std::vector<std::string> on = Texts(d.Compose(burning));
  const auto has = [](const std::vector<std::string>& texts, const std::string& s) {
    return std::find(texts.begin(), texts.end(), s) != texts.end();
  };
  EXPECT_TRUE(has(on, "drift burn: on"));
  EXPECT_TRUE(has(on, "drift rate"));
  EXPECT_TRUE(has(on, "along-track drift rate [m/s]"));
  for (int i = 0; i < 100; ++i) Step(**model.value, state);  // 1000 s: coasting
  const Snapshot coasting = MakeSnapshot(**model.value, state, 2);
  d.Observe(coasting);
  EXPECT_TRUE(has(Texts(d.Compose(coasting)), "drift burn: off"));
}

}  // namespace
}  // namespace aeroform::drift
