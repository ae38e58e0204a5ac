// Scene files: exact diagnostics, defaults round trip, --set overrides, the documented schema.
#include "engine/scene/scene.h"

#include "engine/core/controller.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

namespace aeroform {
namespace {

// Every diagnostic of parsing and compiling `text` as "s.toml", as users see it.
std::string Errors(const std::string& text, std::vector<std::string> overrides = {}) {
  auto parsed = ParseScene(text, "s.toml", overrides);
  if (!parsed.ok()) return FormatAll(parsed.diagnostics);
  auto compiled = CompileScene(*parsed.value);
  return FormatAll(compiled.diagnostics);
}

struct BadInput {
  const char* what;
  std::string text;
  std::vector<std::string> overrides;
  std::string expected;
};

void PrintTo(const BadInput& b, std::ostream* os) { *os << b.what; }

// A test name from the case's words: "negative mass" → negative_mass.
std::string CaseName(const ::testing::TestParamInfo<BadInput>& info) {
  std::string name;
  for (const char c : std::string(info.param.what)) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}

class SceneErrors : public ::testing::TestWithParam<BadInput> {};

TEST_P(SceneErrors, HaveExactMessages) {
  EXPECT_EQ(Errors(GetParam().text, GetParam().overrides), GetParam().expected) << GetParam().what;
}

INSTANTIATE_TEST_SUITE_P(
    Scene, SceneErrors,
    ::testing::Values(
        BadInput{"toml syntax", "name = \n", {},
                 "s.toml:1:8: Error while parsing key-value pair: expected value, saw '\\n'\n"},
        BadInput{"unknown key, hint", "nmae = \"x\"\n", {},
                 "s.toml:1:1: nmae: unknown key; did you mean 'name'?\n"},
        BadInput{"unknown key in a section", "[satellites.sat1]\nmas_kg = 3\n", {},
                 "s.toml:2:1: satellites.sat1.mas_kg: unknown key; did you mean 'mass_kg'?\n"},
        BadInput{"unknown section", "[weather]\nwind = 1\n", {},
                 "s.toml:1:2: weather: unknown key; expected one of name, kind, physics, aero, "
                 "atmosphere, satellites, initial, zone, reference, time, controller, view, run, study\n"},
        BadInput{"bad epoch", "[atmosphere]\nepoch = \"2012-02-30\"\n", {},
                 "s.toml:2:9: atmosphere.epoch: expected an ISO 8601 UTC date, e.g. "
                 "\"2012-01-01T00:00:00Z\" (years 1900-2100), got \"2012-02-30\"\n"},
        BadInput{"density model for the linear model", "[atmosphere]\nmodel = \"gost2004\"\n", {},
                 "s.toml:2:9: atmosphere.model: the linear model flies in the constant "
                 "aero.density_kg_m3; \"gost2004\" needs the perturbed model\n"},
        BadInput{"unknown plot", "[view]\nplots = [\"control\", \"wind\"]\n", {},
                 "s.toml:2:21: view.plots[1]: must be one of \"control\", \"angles\", \"phi\", \"rates\", "
                 "\"distance\", \"clearance\", \"zone\", \"lateral\", \"error\", \"hodograph\", \"density\", "
                 "\"altitude\", \"linear_difference\", \"secular\", \"amplitudes\", \"thrust_angles\"; got \"wind\"\n"},
        BadInput{"no plots", "[view]\nplots = []\n", {},
                 "s.toml:2:9: view.plots: give 1 to 4 plots, got 0\n"},
        BadInput{"msaa samples", "[view]\nmsaa_samples = 2\n", {},
                 "s.toml:2:16: view.msaa_samples: must be 0 or 4, got 2\n"},
        BadInput{"boolean expected", "[view]\nantialias = 1\n", {},
                 "s.toml:2:13: view.antialias: expected true or false, got an integer\n"},
        BadInput{"wrong type", "[physics]\naltitude_km = \"340\"\n", {},
                 "s.toml:2:15: physics.altitude_km: expected a number, got a string\n"},
        BadInput{"section given as a value", "physics = 3\n", {},
                 "s.toml:1:11: physics: expected a table, got an integer\n"},
        BadInput{"negative mass", "[satellites.sat2]\nmass_kg = -26\n", {},
                 "s.toml:2:11: satellites.sat2.mass_kg: must be > 0, got -26\n"},
        BadInput{"theta outside [0, 90]", "[satellites.sat1]\ntheta0_deg = 120.5\n", {},
                 "s.toml:2:14: satellites.sat1.theta0_deg: must be in [0, 90], got 120.5\n"},
        BadInput{"phi of 360", "[controller.fixed]\nphi2_deg = 360\n", {},
                 "s.toml:2:12: controller.fixed.phi2_deg: must be in [0, 360), got 360\n"},
        BadInput{"frame interval not whole", "[time]\nframe_interval_steps = 2.5\n", {},
                 "s.toml:2:24: time.frame_interval_steps: must be a whole number, got 2.5\n"},
        BadInput{"frame interval zero", "[time]\nframe_interval_steps = 0\n", {},
                 "s.toml:2:24: time.frame_interval_steps: must be >= 1, got 0\n"},
        BadInput{"not finite", "[physics]\naltitude_km = nan\n", {},
                 "s.toml:2:15: physics.altitude_km: must be a finite number, got nan\n"},
        BadInput{"unknown controller", "[controller]\ntype = \"pid\"\n", {},
                 "s.toml:2:8: controller.type: must be one of \"none\", \"fixed\", \"scripted\", "
                 "\"avoid_linear\", \"avoid_optimal\", \"lqr\", \"thrust_joint\", \"thrust_sequential\", \"external\"; got \"pid\"\n"},
        BadInput{"avoidance with lift", "[controller]\ntype = \"avoid_linear\"\n[zone]\nmodel = \"covariance\"\n", {},
                 "s.toml:2:8: controller.type: \"avoid_linear\" plans with the drag-only model of "
                 "§3.1; set aero.force_model = \"drag_only\"\n"},
        BadInput{"avoidance without a zone",
                 "[aero]\nforce_model = \"drag_only\"\n[controller]\ntype = \"avoid_optimal\"\n", {},
                 "s.toml:4:8: controller.type: \"avoid_optimal\" needs a forbidden zone: zone.model = "
                 "\"covariance\", or \"fixed\" with zone.radius_m\n"},
        BadInput{"covariance zone with a radius", "[zone]\nmodel = \"covariance\"\nradius_m = 5\n", {},
                 "s.toml:3:12: zone.radius_m: a covariance zone computes its radius; give zone.radius_m "
                 "only with zone.model = \"fixed\"\n"},
        BadInput{"lqr without a reference", "[controller]\ntype = \"lqr\"\n", {},
                 "s.toml:2:8: controller.type: \"lqr\" tracks a reference relative orbit: give "
                 "reference.hcw_constants_m\n"},
        BadInput{"lead out of range", "[controller.avoid]\nlead_orbits = 0\n", {},
                 "s.toml:2:15: controller.avoid.lead_orbits: must be in (0, 1], got 0\n"},
        BadInput{"unknown kind", "kind = \"race\"\n", {},
                 "s.toml:1:8: kind: must be one of \"run\", \"study\"; got \"race\"\n"},
        BadInput{"short state", "[initial]\nrelative_state = [1, 2, 3]\n", {},
                 "s.toml:2:18: initial.relative_state: expected an array of 6 numbers, got 3\n"},
        BadInput{"state element type", "[initial]\nrelative_state = [1, 2, \"x\", 4, 5, 6]\n", {},
                 "s.toml:2:25: initial.relative_state[2]: expected a number, got a string\n"},
        BadInput{"two durations", "[time]\nduration_s = 10\nduration_orbits = 1\n", {},
                 "s.toml:3:19: time.duration_orbits: conflicts with time.duration_s; give only "
                 "one of them\n"},
        BadInput{"two initial conditions",
                 "[initial]\nrelative_state = [0, 0, 0, 0, 0, 0]\n"
                 "relative_hcw_constants_m = [0, 0, 1, 0, 0, 0]\n",
                 {},
                 "s.toml:3:28: initial.relative_hcw_constants_m: conflicts with "
                 "initial.relative_state; give only one of them\n"},
        BadInput{"orbit inside the Earth", "[physics]\norbit_radius_km = 6000\n", {},
                 "s.toml:2:19: physics.orbit_radius_km: gives an orbit radius of 6000 km, inside "
                 "the Earth (earth_radius_km = 6371)\n"},
        BadInput{"altitude and radius", "[physics]\naltitude_km = 300\norbit_radius_km = 6700\n",
                 {},
                 "s.toml:3:19: physics.orbit_radius_km: conflicts with physics.altitude_km; give "
                 "only one of them\n"},
        BadInput{"run too long", "[time]\nduration_s = 1e9\n", {},
                 "s.toml:2:14: time.duration_s: the run would take 1000000000 steps of 1 s; at "
                 "most 100000000\n"},
        BadInput{"keyframe arity", "[controller.scripted]\nsat1 = [[0, 1]]\n", {},
                 "s.toml:2:9: controller.scripted.sat1[0]: expected an array of 3 numbers, got "
                 "2\n"},
        BadInput{"keyframes out of order",
                 "[controller]\ntype = \"scripted\"\n[controller.scripted]\n"
                 "sat2 = [[0, 0, 90], [50, 10, 90], [40, 20, 90]]\n",
                 {},
                 "s.toml:4:35: controller.scripted.sat2[2]: times must increase, got 40 after "
                 "50\n"},
        BadInput{"keyframe theta", "[controller.scripted]\nsat1 = [[0, 95, 90]]\n", {},
                 "s.toml:2:9: controller.scripted.sat1[0]: theta must be in [0, 90] deg, got "
                 "95\n"},
        BadInput{"--set unknown key", "", {"physics.altitud_km=3"},
                 "--set physics.altitud_km=3: physics.altitud_km: unknown key; did you mean "
                 "'altitude_km'?\n"},
        BadInput{"--set out of range", "", {"satellites.sat2.mass_kg=-1"},
                 "--set satellites.sat2.mass_kg=-1: satellites.sat2.mass_kg: must be > 0, got "
                 "-1\n"},
        BadInput{"--set without =", "", {"oops"},
                 "--set oops: expected KEY=VALUE, e.g. physics.altitude_km=355\n"},
        BadInput{"--set through a value", "kind = \"run\"\n", {"kind.x=1"},
                 "--set kind.x=1: kind: expected a string, got a table\n"},
        BadInput{"--set bad key path", "", {"physics..x=1"},
                 "--set physics..x=1: physics..x: not a key path: Error while parsing key: "
                 "expected bare key starting character or string delimiter, saw '.'\n"},
        BadInput{"non-ASCII outside a string (toml++ 3.3.0 UB)", "name = \"x\" \u0394\n", {},
                 "s.toml:1:12: a non-ASCII character outside a string or comment; TOML allows them only in "
                 "quoted strings and comments\n"},
        BadInput{"non-ASCII bare key", "[view]\nwidth_p\u00e5 = 3\n", {},
                 "s.toml:2:8: a non-ASCII character outside a string or comment; TOML allows them only in "
                 "quoted strings and comments\n"},
        BadInput{"Greek in a literal string (toml++ 3.3.0 UB)", "name = 'x\u0394'\n", {},
                 "s.toml:1:10: toml++ 3.3.0 cannot read U+0394 safely in a 'literal' string; write it in a "
                 "\"basic\" string\n"},
        BadInput{"U+FE7F in a literal string (toml++ 3.3.0 UB)", "name = 'x\ufe7f'\n", {},
                 "s.toml:1:10: toml++ 3.3.0 cannot read U+FE7F safely in a 'literal' string; write it in a "
                 "\"basic\" string\n"},
        BadInput{"not UTF-8", "name = \"\xff\"\n", {}, "s.toml:1:9: not valid UTF-8\n"},
        BadInput{"several errors at once", "[satellites.sat1]\nmass_kg = 0\nplate_area_m2 = -1\n",
                 {},
                 "s.toml:2:11: satellites.sat1.mass_kg: must be > 0, got 0\n"
                 "s.toml:3:17: satellites.sat1.plate_area_m2: must be > 0, got -1\n"}),
    CaseName);

TEST(Scene, NonAsciiTextInStringsAndCommentsReadsAsWritten) {
  // toml++ gets such characters escaped (see reader.cc); the scene sees them as written
  for (const auto& [text, name] : {std::pair{"name = \"\u0394v \u00a7\" # \u03c3 = 1 cm\n", "\u0394v \u00a7"},
                                   std::pair{"name = \"\"\"\\\n  \u00a7 x\"\"\"\n", "\u00a7 x"},
                                   std::pair{"name = '\u4e2d'\n", "\u4e2d"},
                                   std::pair{"name = \"\\\"\u0394\"\n", "\"\u0394"}}) {
    const auto parsed = ParseScene(text, "s.toml");
    ASSERT_TRUE(parsed.ok()) << text << FormatAll(parsed.diagnostics);
    EXPECT_EQ(parsed.value->spec.name, name);
  }
  const auto set = ParseScene("", "s.toml", std::vector<std::string>{"name=\u0394x"});
  ASSERT_TRUE(set.ok()) << FormatAll(set.diagnostics);
  EXPECT_EQ(set.value->spec.name, "\u0394x");
}

TEST(Scene, MissingFileIsAClearError) {
  const auto r = LoadScene("/nonexistent/scene.toml");
  EXPECT_EQ(FormatAll(r.diagnostics), "/nonexistent/scene.toml: cannot open the scene file\n");
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The numbers of two models that must agree when their scenes do.
void ExpectSameModel(const Model& a, const Model& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.orbit.r0_m, b.orbit.r0_m);
  EXPECT_EQ(a.orbit.flow_speed_mps, b.orbit.flow_speed_mps);
  EXPECT_EQ(a.density_kg_m3, b.density_kg_m3);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(a.sat[i].k_mps2, b.sat[i].k_mps2);
    EXPECT_EQ(a.sat[i].slew.max_accel_rad_s2, b.sat[i].slew.max_accel_rad_s2);
    EXPECT_EQ(a.x0_O[i], b.x0_O[i]);
  }
  EXPECT_EQ(a.n_ticks, b.n_ticks);
  EXPECT_EQ(a.frame_interval_steps, b.frame_interval_steps);
  EXPECT_EQ(a.phi_step, b.phi_step);
  EXPECT_EQ(a.controller->Name(), b.controller->Name());
}

TEST(Scene, ResolvedSceneParsesBackToTheSameModel) {
  for (const std::string& text : {std::string(), ReadText(AEROFORM_SOURCE_DIR "/scenes/demo.toml"),
                                 std::string("[physics]\nflow_speed_mps = 7690\n[aero]\n"
                                             "density_kg_m3 = 3.3e-12\n[time]\nstep_s = 0.1\n"
                                             "duration_s = 12.34\n")}) {
    const auto first = ParseScene(text, "a.toml");
    ASSERT_TRUE(first.ok()) << FormatAll(first.diagnostics);
    const std::string resolved = ResolvedToml(first.value->spec);
    const auto second = ParseScene(resolved, "b.toml");
    ASSERT_TRUE(second.ok()) << FormatAll(second.diagnostics) << resolved;
    EXPECT_EQ(ResolvedToml(second.value->spec), resolved);
    const auto ma = CompileScene(*first.value), mb = CompileScene(*second.value);
    ASSERT_TRUE(ma.ok() && mb.ok());
    ExpectSameModel(**ma.value, **mb.value);
  }
}

TEST(Scene, DefaultsAreThoseOfTheModelsSpec) {
  const auto parsed = ParseScene("", "defaults.toml");
  ASSERT_TRUE(parsed.ok());
  EXPECT_EQ(parsed.value->spec.name, "defaults");  // the file's stem
  const auto m = CompileScene(*parsed.value);
  ASSERT_TRUE(m.ok());
  const Model& model = **m.value;
  EXPECT_DOUBLE_EQ(model.orbit.r0_m, 6711e3);  // R_E + h = 6371 + 340 km
  EXPECT_NEAR(model.orbit.period_s, 2 * M_PI * std::sqrt(std::pow(6711e3, 3) / 3.986004418e14),
              1e-9);
  EXPECT_DOUBLE_EQ(model.sat[0].k_mps2, 1e-11 * std::pow(model.orbit.flow_speed_mps, 2) * 0.6 / 26);
  EXPECT_EQ(model.n_ticks, static_cast<int64_t>(std::ceil(model.orbit.period_s)));
  EXPECT_EQ(model.frame_interval_steps, 10);
  EXPECT_EQ(model.controller->Name(), "none");
}

TEST(Scene, OverridesApplyAndAreValidated) {
  const std::vector<std::string> overrides = {
      "physics.altitude_km=355", "controller.type=fixed", "time.duration_orbits=2",
      "controller.fixed.theta1_deg=30", "initial.relative_state=[0, 0, 50, 0, 0, 0]"};
  const auto parsed = ParseScene("[physics]\naltitude_km = 300\n", "s.toml", overrides);
  ASSERT_TRUE(parsed.ok()) << FormatAll(parsed.diagnostics);
  const auto m = CompileScene(*parsed.value);
  ASSERT_TRUE(m.ok()) << FormatAll(m.diagnostics);
  EXPECT_DOUBLE_EQ((*m.value)->orbit.r0_m, 6726e3);
  EXPECT_EQ((*m.value)->controller->Name(), "fixed");
  EXPECT_EQ((*m.value)->n_ticks, static_cast<int64_t>(std::ceil(2 * (*m.value)->orbit.period_s)));
  EXPECT_DOUBLE_EQ((*m.value)->x0_O[1](2), 50.0);
  EXPECT_EQ(parsed.value->spec.controller.fixed.theta1_deg, 30.0);
  // the resolved scene records the overridden values
  EXPECT_NE(ResolvedToml(parsed.value->spec).find("altitude_km = 355.0\n"), std::string::npos);
}

TEST(Scene, ThePlotStripDefaultsToTheControllersAndStaysWhereGiven) {
  using Plots = std::vector<std::string>;
  auto plots = [](const std::string& text, std::vector<std::string> overrides = {}) {
    const auto parsed = ParseScene(text, "s.toml", overrides);
    EXPECT_TRUE(parsed.ok()) << FormatAll(parsed.diagnostics);
    return parsed.ok() ? parsed.value->spec.view.plots : Plots{};
  };
  EXPECT_EQ(plots(""), (Plots{"control", "angles", "distance"}));
  EXPECT_EQ(plots("[controller]\ntype = \"avoid_linear\"\n"), (Plots{"control", "angles", "clearance"}));
  EXPECT_EQ(plots("[controller]\ntype = \"lqr\"\n"), (Plots{"control", "lateral", "hodograph", "error"}));
  EXPECT_EQ(plots("[controller]\ntype = \"thrust_joint\"\n"),
            (Plots{"secular", "amplitudes", "thrust_angles", "distance"}));
  EXPECT_EQ(plots("[physics]\nmodel = \"perturbed\"\n[controller]\ntype = \"lqr\"\n"),
            (Plots{"density", "altitude", "linear_difference", "error"}));
  EXPECT_EQ(plots("[physics]\nmodel = \"perturbed\"\n[controller]\ntype = \"lqr\"\n", {"run.linear_twin=false"}),
            (Plots{"density", "altitude", "error"}));  // no twin to differ from
  EXPECT_EQ(plots("[physics]\nmodel = \"perturbed\"\n[aero]\nenabled = false\n"), (Plots{"distance", "altitude"}));
  // an override of the controller takes its strip; a strip given stays
  EXPECT_EQ(plots("", {"controller.type=lqr"}), (Plots{"control", "lateral", "hodograph", "error"}));
  EXPECT_EQ(plots("[view]\nplots = [\"phi\"]\n[controller]\ntype = \"lqr\"\n"), (Plots{"phi"}));
  EXPECT_EQ(plots("[controller]\ntype = \"lqr\"\n", {"view.plots=[\"zone\"]"}), (Plots{"zone"}));
}

TEST(Scene, AnOverrideReplacesTheAlternativesItContradicts) {
  const auto parsed = ParseScene("[time]\nduration_orbits = 3\n[physics]\naltitude_km = 300\n",
                                 "s.toml", std::vector<std::string>{"time.duration_s=100",
                                                                    "physics.orbit_radius_km=6800"});
  ASSERT_TRUE(parsed.ok()) << FormatAll(parsed.diagnostics);
  const auto m = CompileScene(*parsed.value);
  ASSERT_TRUE(m.ok()) << FormatAll(m.diagnostics);
  EXPECT_EQ((*m.value)->n_ticks, 100);
  EXPECT_EQ((*m.value)->orbit.r0_m, 6800e3);
  EXPECT_FALSE(parsed.value->spec.time.duration_orbits.has_value());
  EXPECT_FALSE(parsed.value->spec.physics.altitude_km.has_value());
}

// An orbit inside the Earth is reported against the key that put it there (it named
// physics.flow_speed_mps, which the scene never gave, on the altitude path).
TEST(Scene, AnOrbitInsideTheEarthNamesTheKeyThatSetIt) {
  const auto parsed = ParseScene("[physics]\nmodel = \"perturbed\"\nearth_radius_j2_km = 1000\n", "s.toml");
  ASSERT_TRUE(parsed.ok());
  const auto m = CompileScene(*parsed.value);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(FormatAll(m.diagnostics),
            "s.toml:3:22: physics.earth_radius_j2_km: gives an orbit radius of 1340 km, inside the Earth "
            "(earth_radius_km = 6371)\n");
}

// run.simulate = false makes a thrust scene the solution alone, as for every controller (the
// thrust branch set the manoeuvre's duration after the check).
TEST(Scene, AThrustSceneThatDoesNotSimulateHasNoSteps) {
  const auto parsed = LoadScene(AEROFORM_SOURCE_DIR "/scenes/c_variant1_joint.toml", std::vector<std::string>{"run.simulate=false"});
  ASSERT_TRUE(parsed.ok()) << FormatAll(parsed.diagnostics);
  const auto m = CompileScene(*parsed.value);
  ASSERT_TRUE(m.ok()) << FormatAll(m.diagnostics);
  EXPECT_EQ((*m.value)->n_ticks, 0);
  const auto flown = LoadScene(AEROFORM_SOURCE_DIR "/scenes/c_variant1_joint.toml");
  ASSERT_TRUE(flown.ok());
  EXPECT_GT((*CompileScene(*flown.value).value)->n_ticks, 1000);
}

TEST(Scene, FlowSpeedSetsTheOrbitRadius) {
  const auto parsed = ParseScene("[physics]\nflow_speed_mps = 7690\n", "s.toml");
  ASSERT_TRUE(parsed.ok());
  const auto m = CompileScene(*parsed.value);
  ASSERT_TRUE(m.ok());
  EXPECT_NEAR((*m.value)->orbit.r0_m, 3.986004418e14 / (7690.0 * 7690.0), 1e-6);
  EXPECT_EQ((*m.value)->orbit.flow_speed_mps, 7690.0);
}

TEST(Scene, TheSceneReferenceDocumentsTheSchema) {
  // docs/scenes.md's key table is the schema the code parses (regenerate: .ci/update-schema-table)
  const std::string doc = ReadText(AEROFORM_SOURCE_DIR "/docs/scenes.md");
  EXPECT_NE(doc.find(SchemaMarkdown()), std::string::npos) << SchemaMarkdown();
}

}  // namespace
}  // namespace aeroform
