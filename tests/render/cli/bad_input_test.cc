// Bad command lines and bad scene files, as a table: each case's files, its command line, the exit
// code and the exact message on standard error, and that nothing was written (the folder holds
// exactly the case's own files afterwards, standard output is empty).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <utility>
#include <vector>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;

struct Case {
  std::string name;
  std::vector<std::pair<std::string, std::string>> files;  // path in the case's folder, text
  std::string args;
  int code;
  std::string err;
};

const std::string kRun = "[time]\nduration_s = 10\n";

// A one-point sweep of the avoidance lead over `base`.
std::string Study(const std::string& base) {
  return "kind = \"study\"\n[study]\nbase = \"" + base +
         "\"\nparameter = \"controller.avoid.lead_orbits\"\nvalues = [0.3]\ncollect = [\"realisable\"]\n";
}

// s0.toml → s1.toml → ... → s<n>.toml, each a study of the next, the last a run.
std::vector<std::pair<std::string, std::string>> StudyChain(int n) {
  std::vector<std::pair<std::string, std::string>> files;
  for (int i = 0; i < n; ++i) files.emplace_back("s" + std::to_string(i) + ".toml", Study("s" + std::to_string(i + 1) + ".toml"));
  files.emplace_back("s" + std::to_string(n) + ".toml", kRun);
  return files;
}

// A run folder for `review` with this telemetry: a scene, and a summary of 100 one-second steps
// without frames.
std::vector<std::pair<std::string, std::string>> ReviewFolder(const std::string& telemetry,
                                                              std::vector<std::pair<std::string, std::string>> more = {}) {
  more.emplace_back("r/scene.resolved.toml", "name = \"r\"\n");
  more.emplace_back("r/summary.json", R"({"valid_frames": 0, "settings": {"step_s": 1, "frame_interval_steps": 10},
                                          "results": {"final_time_s": 100}})");
  more.emplace_back("r/telemetry.csv", telemetry);
  return more;
}

const std::vector<Case>& Cases() {
  static const std::vector<Case> cases = {
    {"check_studies_nested_too_deep", StudyChain(10),
     "check s0.toml", 2,
     "s0.toml:3:8: study.base: studies of studies nest at most 8 deep; s9.toml is 9 deep\n"},
    {"run_without_scene", {},
     "run", 2,
     "aeroform run: SCENE is required\nRun with --help for more information.\n"},
    {"run_missing_file", {},
     "run nosuch.toml", 2,
     "nosuch.toml: cannot open the scene file\n"},
    {"run_a_folder", {{"sub/x", ""}},
     "run sub", 2,
     "sub: is a folder, not a scene file\n"},
    {"run_negative_mass", {{"s.toml", "[satellites.sat2]\nmass_kg = -26\n"}},
     "run s.toml", 2,
     "s.toml:2:11: satellites.sat2.mass_kg: must be > 0, got -26\n"},
    {"run_j2_design_on_the_linear_model",
     {{"s.toml", "[controller]\ntype = \"lqr\"\n[controller.lqr]\ndesign_model = \"j2_mean\"\n[reference]\n"
                 "hcw_constants_m = [0.0, 0.0, 100.0, 0.0, 10.0, 0.0]\n"}},
     "run s.toml", 2,
     "s.toml:4:16: controller.lqr.design_model: \"j2_mean\" fits the perturbed model's gravity; the linear model "
     "has no J2 (set physics.model = \"perturbed\", or use \"hcw\")\n"},
    {"run_unknown_key", {{"s.toml", "[satellites.sat1]\nmas_kg = 26\n"}},
     "run s.toml", 2,
     "s.toml:2:1: satellites.sat1.mas_kg: unknown key; did you mean 'mass_kg'?\n"},
    {"run_unknown_set_key", {{"s.toml", kRun}},
     "run s.toml --set physics.altitud_km=3", 2,
     "--set physics.altitud_km=3: physics.altitud_km: unknown key; did you mean 'altitude_km'?\n"},
    {"run_set_wrong_type", {{"s.toml", kRun}},
     "run s.toml --set physics.altitude_km=true", 2,
     "--set physics.altitude_km=true: physics.altitude_km: expected a number, got a boolean\n"},
    {"run_set_without_equals", {{"s.toml", kRun}},
     "run s.toml --set physics.altitude_km", 2,
     "--set physics.altitude_km: expected KEY=VALUE, e.g. physics.altitude_km=355\n"},
    {"run_step_nan", {{"s.toml", "[time]\nstep_s = nan\n"}},
     "run s.toml", 2,
     "s.toml:2:10: time.step_s: must be a finite number, got nan\n"},
    {"run_toml_syntax", {{"s.toml", "[time\nstep_s = 1\n"}},
     "run s.toml", 2,
     "s.toml:1:6: Error while parsing table header: expected ']', saw '\\n'\n"},
    {"run_duplicate_key", {{"s.toml", "[time]\nstep_s = 1\nstep_s = 2\n"}},
     "run s.toml", 2,
     "s.toml:3:10: Error while parsing key-value pair: cannot redefine existing integer 'step_s'\n"},
    {"run_jobs_zero", {{"s.toml", kRun}},
     "run s.toml --jobs 0", 2,
     "aeroform run: --jobs: must be at least 1, got 0\n"},
    {"run_jobs_negative", {{"s.toml", kRun}},
     "run s.toml --jobs -3", 2,
     "aeroform run: --jobs: must be at least 1, got -3\n"},
    {"run_jobs_fraction", {{"s.toml", kRun}},
     "run s.toml --jobs 1.5", 2,
     "aeroform run: --jobs: must be a whole number, got 1.5\n"},
    {"run_jobs_nan", {{"s.toml", kRun}},
     "run s.toml --jobs nan", 2,
     "aeroform run: --jobs: must be a finite number, got nan\n"},
    {"run_jobs_word", {{"s.toml", kRun}},
     "run s.toml --jobs many", 2,
     "aeroform run: --jobs: must be a number, got 'many'\n"},
    {"run_jobs_huge", {{"s.toml", kRun}},
     "run s.toml --jobs 100000", 2,
     "aeroform run: --jobs: must be at most 4096, got 100000\n"},
    {"run_frames_reversed", {{"s.toml", kRun}},
     "run s.toml --frames 5:2", 2,
     "aeroform: --frames 5:2: A must be less than B\n"},
    {"run_frames_word", {{"s.toml", kRun}},
     "run s.toml --frames all", 2,
     "aeroform: --frames all: expected A:B, e.g. --frames 0:100\n"},
    {"run_frames_beyond", {{"s.toml", kRun}},
     "run s.toml --frames 99:100", 2,
     "aeroform: --frames 99:100: the run has 2 frames (0:2)\n"},
    {"run_realtime_zero", {{"s.toml", kRun}},
     "run s.toml --realtime=0", 2,
     "aeroform: --realtime=0: expected a speed > 0 (simulated seconds per second), e.g. --realtime=60\n"},
    {"run_realtime_word", {{"s.toml", kRun}},
     "run s.toml --realtime=fast", 2,
     "aeroform: --realtime=fast: expected a speed > 0 (simulated seconds per second), e.g. --realtime=60\n"},
    {"run_shard_on_a_run", {{"s.toml", kRun}},
     "run s.toml --shard 0/2", 2,
     "aeroform: --shard is for studies (kind = \"study\"); split a run's frames with --frames A:B\n"},
    {"run_resume_without_render", {{"s.toml", kRun}},
     "run s.toml --resume --no-render", 2,
     "aeroform: --resume continues a whole render into a folder; it cannot be combined with --no-render\n"},
    {"run_resume_empty_folder", {{"s.toml", kRun}},
     "run s.toml --resume -o o", 2,
     "aeroform: --resume: o/ holds no earlier run (no scene.resolved.toml)\n"},
    {"run_extra_argument", {{"s.toml", kRun}},
     "run s.toml t.toml", 2,
     "aeroform run: The following argument was not expected: t.toml\nRun with --help for more information.\n"},
    {"run_unknown_option", {{"s.toml", kRun}},
     "run s.toml --fast", 2,
     "aeroform run: The following argument was not expected: --fast\nRun with --help for more information.\n"},
    {"run_study_self_base", {{"self.toml", Study("self.toml")}},
     "run self.toml", 2,
     "self.toml:3:8: study.base: a study cycle: self.toml → self.toml\n"},
    {"run_study_cycle", {{"a.toml", Study("b.toml")}, {"b.toml", Study("a.toml")}},
     "run a.toml", 2,
     "a.toml:3:8: study.base: a study cycle: a.toml → b.toml → a.toml\n"},
    {"run_study_missing_base", {{"st.toml", Study("none.toml")}},
     "run st.toml", 2,
     "st.toml:3:8: study.base: no such scene file: none.toml\n"},
    {"run_study_with_frames", {{"st.toml", Study("b.toml")}, {"b.toml", kRun}},
     "run st.toml --frames 0:1", 2,
     "aeroform: --frames is for runs; a study renders chart.png only\n"},
    {"run_study_with_resume", {{"st.toml", Study("b.toml")}, {"b.toml", kRun}},
     "run st.toml --resume", 2,
     "aeroform: --resume is for runs; a study renders chart.png only\n"},
    {"run_study_no_collect", {{"st.toml", "kind = \"study\"\n[study]\nbase = \"b.toml\"\nparameter = \"time.step_s\"\nvalues = [1]\n"}, {"b.toml", kRun}},
     "run st.toml", 2,
     "st.toml:2:1: study.collect: give the summary.json result keys to collect\n"},
    {"run_study_model_key", {{"st.toml", Study("b.toml") + "[time]\nstep_s = 2\n"}, {"b.toml", kRun}},
     "run st.toml", 2,
     "st.toml:8:10: time.step_s: a study holds only name, kind, [study] and [view]; give it in the base scene (b.toml)\n"},
    {"run_study_shard_bad", {{"st.toml", Study("b.toml")}, {"b.toml", kRun}},
     "run st.toml --shard 2/2", 2,
     "aeroform: --shard 2/2: expected I/N with 0 <= I < N, e.g. --shard 0/4\n"},
    {"run_monte_carlo_with_parameter", {{"mc.toml", "kind = \"study\"\n[study]\ntype = \"monte_carlo\"\nbase = \"b.toml\"\nparameter = \"time.step_s\"\nsamples = 3\ncollect = [\"min_distance_m\"]\n"}, {"b.toml", kRun}},
     "run mc.toml", 2,
     "mc.toml:5:13: study.parameter: a monte_carlo study sweeps nothing; give samples (and seed, covariance)\n"},
    {"run_unwritable_output", {{"s.toml", kRun}, {"o", "a file"}},
     "run s.toml -o o", 3,
     "aeroform: cannot create output folder 'o': Not a directory\n"},
    {"check_without_scene", {},
     "check", 2,
     "aeroform check: SCENE is required\nRun with --help for more information.\n"},
    {"check_missing_file", {},
     "check nosuch.toml", 2,
     "nosuch.toml: cannot open the scene file\n"},
    {"check_a_folder", {{"sub/x", ""}},
     "check sub", 2,
     "sub: is a folder, not a scene file\n"},
    {"check_bad_value", {{"s.toml", "[time]\nstep_s = -1\n"}},
     "check s.toml", 2,
     "s.toml:2:10: time.step_s: must be > 0, got -1\n"},
    {"check_study_self_base", {{"self.toml", Study("self.toml")}},
     "check self.toml", 2,
     "self.toml:3:8: study.base: a study cycle: self.toml → self.toml\n"},
    {"check_study_cycle", {{"a.toml", Study("b.toml")}, {"b.toml", Study("a.toml")}},
     "check a.toml", 2,
     "a.toml:3:8: study.base: a study cycle: a.toml → b.toml → a.toml\n"},
    {"check_study_cycle_past_a_start", {{"s.toml", Study("a.toml")}, {"a.toml", Study("b.toml")}, {"b.toml", Study("a.toml")}},
     "check s.toml", 2,
     "s.toml:3:8: study.base: a study cycle: a.toml → b.toml → a.toml\n"},
    {"check_set_without_equals", {{"s.toml", kRun}},
     "check s.toml --set time", 2,
     "--set time: expected KEY=VALUE, e.g. physics.altitude_km=355\n"},
    {"merge_without_output", {{"d/x", ""}},
     "merge d", 2,
     "aeroform merge: --output is required\nRun with --help for more information.\n"},
    {"merge_without_input", {},
     "merge -o out", 2,
     "aeroform merge: DIR is required\nRun with --help for more information.\n"},
    {"merge_missing_folder", {},
     "merge nosuch -o out", 2,
     "aeroform merge: nosuch: no such folder\n"},
    {"merge_no_shards", {{"d/x", ""}},
     "merge d -o out", 2,
     "aeroform merge: d: neither a shard folder (shard.json) nor a folder of shard-I-of-N/ folders\n"},
    {"run_point_of_a_run", {{"s.toml", kRun}},
     "run s.toml --point 0", 2,
     "aeroform: --point is for studies; s.toml is a run\n"},
    {"run_point_beyond_the_study", {{"st.toml", Study("s.toml")}, {"s.toml", kRun}},
     "run st.toml --point 1", 2,
     "aeroform: --point: st.toml has 1 points (0 to 0), got 1\n"},
    {"run_point_negative", {{"st.toml", Study("s.toml")}, {"s.toml", kRun}},
     "run st.toml --point -1", 2,
     "aeroform run: --point: must be at least 0, got -1\n"},
    {"review_without_folder", {},
     "review", 2,
     "aeroform review: DIR is required\nRun with --help for more information.\n"},
    {"review_not_a_folder", {},
     "review nosuch", 2,
     "aeroform review: nosuch: not a folder\n"},
    {"review_no_telemetry", {{"r/summary.json", "{}"}},
     "review r", 2,
     "aeroform review: r: no telemetry.csv; a review page reads a run's folder (aeroform run SCENE -o DIR)\n"},
    {"review_several_without_output", {{"a/x", ""}, {"b/x", ""}},
     "review a b", 2,
     "aeroform review: -o FILE.html is needed for 2 folders\n"},
    {"review_output_is_a_folder", {{"r/x", ""}},
     "review r -o r", 2,
     "aeroform review: -o r: a folder; give the page's file name, e.g. r/review.html\n"},
    {"review_a_study", {{"r/scene.resolved.toml", Study("x.toml")}, {"r/summary.json", "{}"}, {"r/telemetry.csv", "t_s\n"}},
     "review r", 2,
     "aeroform review: r: a study's folder; a review page shows runs\n"},
    {"review_telemetry_of_another_run", ReviewFolder("t_s,u1\n0,0\n1,0\n"),
     "review r", 2,
     "aeroform review: r/telemetry.csv: ends at t = 1 s, but summary.json at 100 s: the telemetry and the summary are "
     "not of one run\n"},
    {"review_telemetry_not_a_number", ReviewFolder("t_s,u1\n0,0\n1,abc\n"),
     "review r", 2,
     "aeroform review: r/telemetry.csv:3: u1: not a number: 'abc'\n"},
    {"review_telemetry_short_row", ReviewFolder("t_s,u1\n0,0\n1\n"),
     "review r", 2,
     "aeroform review: r/telemetry.csv:3: 1 fields, expected 2\n"},
    {"review_frame_beyond_the_run", ReviewFolder("t_s,u1\n98,0\n99,0\n", {{"r/frames/frame_000000.png", "x"}}),
     "review r", 2,
     "aeroform review: r/frames/frame_000000.png: beyond the run's 0 frames (summary.json valid_frames): the frames and "
     "the summary are not of one run\n"},
    {"compare_one_argument", {},
     "compare a.png", 2,
     "aeroform compare: B is required\nRun with --help for more information.\n"},
    {"compare_missing_files", {},
     "compare a.png b.png", 2,
     "aeroform: compare needs two PNG files or two folders, got 'a.png' and 'b.png'\n"},
    {"compare_file_and_folder", {{"a.png", "x"}, {"d/x", ""}},
     "compare a.png d", 2,
     "aeroform: compare needs two PNG files or two folders, got 'a.png' and 'd'\n"},
    {"compare_not_png", {{"a.png", "not a png"}, {"b.png", "not a png"}},
     "compare a.png b.png", 2,
     "aeroform: cannot read the PNG 'a.png': Not a PNG file\n"},
    // CLI11 reads integers from digits alone: say so, rather than "Could not convert"
    {"compare_max_cluster_in_exponent_form", {},
     "compare a.png b.png --max-cluster 1e3", 2,
     "aeroform compare: --max-cluster: must be a whole number in digits, got 1e3\n"},
    {"run_jobs_in_exponent_form", {{"s.toml", ""}},
     "run s.toml --jobs 1e1", 2,
     "aeroform run: --jobs: must be a whole number in digits, got 1e1\n"},
    {"compare_exact_with_a_tolerance", {},
     "compare a.png b.png --exact --tolerance 3", 2,
     "aeroform compare: --exact excludes --tolerance\nRun with --help for more information.\n"},
    {"compare_tolerance_too_big", {},
     "compare a.png b.png --tolerance 256", 2,
     "aeroform compare: --tolerance: must be at most 255, got 256\n"},
    {"compare_tolerance_negative", {},
     "compare a.png b.png --tolerance -1", 2,
     "aeroform compare: --tolerance: must be at least 0, got -1\n"},
    {"compare_tolerance_fraction", {},
     "compare a.png b.png --tolerance 1.5", 2,
     "aeroform compare: --tolerance: must be a whole number, got 1.5\n"},
    {"compare_max_fraction_above_one", {},
     "compare a.png b.png --max-fraction 2", 2,
     "aeroform compare: --max-fraction: must be from 0 to 1, got 2\n"},
    {"compare_max_fraction_nan", {},
     "compare a.png b.png --max-fraction nan", 2,
     "aeroform compare: --max-fraction: must be a finite number, got nan\n"},
    {"density_no_point", {},
     "density", 2,
     "aeroform density: give the point: --altitude-km (with --lat-deg, --lon-deg), --ecef-m X,Y,Z or --eci-m X,Y,Z\n"},
    {"density_altitude_nan", {},
     "density --altitude-km nan", 2,
     "aeroform density: --altitude-km: must be a finite number, got nan\n"},
    {"density_altitude_inf", {},
     "density --altitude-km inf", 2,
     "aeroform density: --altitude-km: must be a finite number, got inf\n"},
    {"density_altitude_word", {},
     "density --altitude-km high", 2,
     "aeroform density: --altitude-km: must be a number, got 'high'\n"},
    {"density_altitude_above_gost", {},
     "density --altitude-km 2000", 2,
     "aeroform density: the GOST model is defined up to 1500 km; the point is at 2000.000 km\n"},
    {"density_altitude_out_of_range", {},
     "density --altitude-km 200000", 2,
     "aeroform density: --altitude-km: must be from -100 to 100000, got 200000\n"},
    {"density_kp_above_nine", {},
     "density --altitude-km 300 --kp 12", 2,
     "aeroform density: --kp: must be from 0 to 9, got 12\n"},
    {"density_kp_negative", {},
     "density --altitude-km 300 --kp -1", 2,
     "aeroform density: --kp: must be from 0 to 9, got -1\n"},
    {"density_kpp_above_nine", {},
     "density --altitude-km 300 --kpp 10", 2,
     "aeroform density: --kpp: must be from 0 to 9, got 10\n"},
    {"density_kp_and_kpp", {},
     "density --altitude-km 300 --kp 2 --kpp 3", 2,
     "aeroform density: --kp excludes --kpp\nRun with --help for more information.\n"},
    {"density_f107_zero", {},
     "density --altitude-km 300 --f107 0", 2,
     "aeroform density: --f107: must be from 1 to 1000, got 0\n"},
    {"density_f81_nan", {},
     "density --altitude-km 300 --f81 nan", 2,
     "aeroform density: --f81: must be a finite number, got nan\n"},
    {"density_latitude_beyond_pole", {},
     "density --altitude-km 300 --lat-deg 95", 2,
     "aeroform density: --lat-deg: must be from -90 to 90, got 95\n"},
    {"density_latitude_without_altitude", {},
     "density --lat-deg 10", 2,
     "aeroform density: --lat-deg requires --altitude-km\nRun with --help for more information.\n"},
    {"density_ecef_two_numbers", {},
     "density --ecef-m 1,2", 2,
     "aeroform density: --ecef-m: At least 3 required but received 2\nRun with --help for more information.\n"},
    {"density_ecef_nan", {},
     "density --ecef-m 6718137,nan,0", 2,
     "aeroform density: --ecef-m: must be a finite number, got nan\n"},
    {"density_eci_word", {},
     "density --eci-m 6718137,0,zero", 2,
     "aeroform density: --eci-m: must be a number, got 'zero'\n"},
    {"density_ecef_and_altitude", {},
     "density --altitude-km 300 --ecef-m 6718137,0,0", 2,
     "aeroform density: --altitude-km excludes --ecef-m\nRun with --help for more information.\n"},
    {"density_bad_epoch", {},
     "density --altitude-km 300 --epoch 2012-13-01", 2,
     "aeroform density: --epoch 2012-13-01: expected an ISO 8601 UTC date, e.g. 2012-01-01T00:00:00Z (years 1900-2100)\n"},
    {"density_unknown_model", {},
     "density --altitude-km 300 --model msis", 2,
     "aeroform density: --model: must be one of gost2004, exponential, constant; got 'msis'\n"},
    {"density_negative_density", {},
     "density --altitude-km 300 --model constant --density-kg-m3 -1", 2,
     "aeroform density: --density-kg-m3: must be > 0, got -1\n"},
    {"density_zero_scale_height", {},
     "density --altitude-km 300 --model exponential --scale-height-km 0", 2,
     "aeroform density: --scale-height-km: must be > 0, got 0\n"},
    {"density_reference_height_nan", {},
     "density --altitude-km 300 --model exponential --reference-height-km nan", 2,
     "aeroform density: --reference-height-km: must be a finite number, got nan\n"},
    {"density_inside_the_earth", {},
     "density --ecef-m 1000,0,0", 2,
     "aeroform density: the point is 6377.137 km below the ellipsoid\n"},
    {"schema_extra_argument", {},
     "schema extra", 2,
     "aeroform schema: The following argument was not expected: extra\nRun with --help for more information.\n"},
    {"schema_unknown_option", {},
     "schema --markdown", 2,
     "aeroform schema: The following argument was not expected: --markdown\nRun with --help for more information.\n"},
    {"no_subcommand", {},
     "", 2,
     "aeroform: A subcommand is required\nRun with --help for more information.\n"},
    {"unknown_subcommand", {},
     "fly s.toml", 2,
     "aeroform: unknown command 'fly'; the commands are run, merge, check, schema, compare, density, review\n"},
  };
  return cases;
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::set<std::string> Tree(const fs::path& dir) {
  std::set<std::string> paths;
  for (const auto& e : fs::recursive_directory_iterator(dir)) paths.insert(fs::relative(e.path(), dir).string());
  return paths;
}

TEST(BadInput, TheTableCoversEverySubcommandWithSixtyCasesOrMore) {
  std::set<std::string> names, commands;
  for (const Case& c : Cases()) {
    EXPECT_TRUE(names.insert(c.name).second) << "two cases named " << c.name;
    commands.insert(c.args.substr(0, c.args.find(' ')));
  }
  EXPECT_GE(Cases().size(), 60u);
  for (const char* sub : {"run", "check", "merge", "compare", "density", "schema"}) {
    EXPECT_EQ(commands.count(sub), 1u) << "no case of " << sub;
  }
}

TEST(BadInput, EachCaseExitsWithItsCodeAndExactMessageAndWritesNothing) {
  const fs::path root = fs::temp_directory_path() / ("aeroform_bad_input_" + std::to_string(getpid()));
  for (const Case& c : Cases()) {
    SCOPED_TRACE(c.name + ": aeroform " + c.args);
    const fs::path dir = root / c.name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (const auto& [path, text] : c.files) {
      fs::create_directories((dir / path).parent_path());
      std::ofstream(dir / path, std::ios::binary) << text;
    }
    const std::set<std::string> before = Tree(dir);
    const fs::path out = root / (c.name + ".out"), err = root / (c.name + ".err");
    const std::string cmd = "cd '" + dir.string() + "' && '" AEROFORM_BINARY "' " + c.args + " >'" + out.string() +
                            "' 2>'" + err.string() + "' </dev/null";
    const int status = std::system(cmd.c_str());
    EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, c.code);
    EXPECT_EQ(Slurp(err), c.err);
    EXPECT_EQ(Slurp(out), "");
    EXPECT_EQ(Tree(dir), before) << "the command wrote into its folder";
  }
  fs::remove_all(root);
}

}  // namespace
