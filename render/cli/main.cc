// The aeroform command line: its subcommands and options (CLI11), each handed to its *_command.cc.
#include "render/cli/main.h"

#include <CLI/CLI.hpp>
#include <csignal>
#include <iostream>
#include <string>
#include <vector>

#include "engine/core/version.h"
#include "engine/scene/scene.h"
#include "engine/scene/study.h"
#include "render/cli/common.h"
#include "render/cli/compare_command.h"
#include "render/cli/review_command.h"
#include "render/cli/density_command.h"
#include "render/cli/options.h"
#include "render/cli/run_command.h"
#include "render/gl/context.h"

namespace {

using aeroform::cli::Compile;
using aeroform::cli::kExitBadInput;
using aeroform::cli::kExitOk;
using aeroform::cli::FiniteNumber;
using aeroform::cli::NumberIn;
using aeroform::cli::Parse;
using aeroform::cli::PositiveNumber;
using aeroform::cli::WholeNumberAtLeast;

// --version: the release, the commit of a checkout build, and the GL back ends compiled in
std::string VersionText() {
  std::string text = std::string("aeroform ") + aeroform::Version() + "\n";
  if (*aeroform::GitCommit() != '\0') text += std::string("commit ") + aeroform::GitCommit() + "\n";
  text += "GL back ends:";
  for (const auto b : aeroform::gl::CompiledBackends()) text += " " + std::string(aeroform::gl::BackendName(b));
  return text;
}

int Check(const std::string& scene_path, const std::vector<std::string>& overrides) {
  const auto parsed = Parse(scene_path, overrides);
  if (!parsed) return kExitBadInput;
  if (parsed->spec.kind == "study") {
    const auto plan = aeroform::CompileStudy(*parsed);
    if (!plan.ok()) {
      std::cerr << aeroform::FormatAll(plan.diagnostics);
      return kExitBadInput;
    }
  } else if (!Compile(*parsed)) {
    return kExitBadInput;
  }
  std::cout << aeroform::ResolvedToml(parsed->spec);
  return kExitOk;
}

// What the subcommands' options fill.
struct SceneArgs {
  std::string path;
  std::vector<std::string> overrides;
};
struct MergeArgs {
  std::vector<std::string> inputs;
  std::string out;
  bool no_render = false, quiet = false;
};
struct ReviewArgs {
  std::vector<std::string> dirs;
  std::string out;
  bool quiet = false;
};
struct CompareArgs {
  std::string a, b, diff;
  aeroform::image::CompareOptions options;  // the snapshot setting (docs/snapshots.md)
  bool exact = false;
};

// `run SCENE`: a scene into an output folder (render/cli/run_command.cc, render/run/run.h).
CLI::App* AddRun(CLI::App& app, SceneArgs& scene, aeroform::cli::RunOptions& run_options, bool& no_render) {
  CLI::App* run = app.add_subcommand("run", "run a scene into an output folder");
  run->add_option("SCENE", scene.path, "scene file (TOML)")->required();
  run->add_option("-o,--output", run_options.out_dir,
                  "output folder (default out/<scene file stem>/); - streams the frames as PPM to standard output");
  run->add_option("--set", scene.overrides, "override a scene key: KEY.PATH=VALUE (repeatable)");
  run->add_flag("--no-render", no_render, "skip frames (telemetry and summary only)");
  run->add_option("--frames", run_options.frames, "render frames A to B-1 only (the run is still whole)");
  run->add_option("--jobs", run_options.jobs, "PNG encoder threads, or a study's parallel points (default: one per core)")
      ->check(WholeNumberAtLeast(1, 4096));
  run->add_option("--point", run_options.point,
                  "a study's point J (a Monte Carlo sample: study.csv's row J) flown alone as a run, with frames")
      ->check(WholeNumberAtLeast(0, 1LL << 40));
  run->add_option("--shard", run_options.shard, "a study's points j with j mod N = I, into DIR/shard-I-of-N/ (I/N)");
  run->add_flag("--realtime{1}", run_options.realtime,
                "pace simulated time to the wall clock, SPEED times faster (--realtime=SPEED, default 1)");
  run->add_option("--video", run_options.video, "encode the frames into this video file with ffmpeg (e.g. run.mp4)");
  run->add_flag("--resume", run_options.resume, "continue an interrupted render from its last complete frame");
  run->add_flag("--oem", run_options.oem, "write sat1.oem and sat2.oem, CCSDS OEM 2.0 trajectories (run.write_oem)");
  run->add_flag("-q,--quiet", run_options.quiet, "print nothing but errors");
  return run;
}

// `merge DIR... -o OUT`: a study's shards into its outputs (render/run/study.h).
CLI::App* AddMerge(CLI::App& app, MergeArgs& m) {
  CLI::App* merge = app.add_subcommand("merge", "assemble the shards of a study into its outputs");
  merge->add_option("DIR", m.inputs, "shard folders, or folders holding shard-I-of-N/ folders")->required();
  merge->add_option("-o,--output", m.out, "output folder of the whole study")->required();
  merge->add_flag("--no-render", m.no_render, "skip chart.png");
  merge->add_flag("-q,--quiet", m.quiet, "print nothing but errors");
  return merge;
}

// `review DIR...`: a review page of run folders (render/cli/review_command.cc).
CLI::App* AddReview(CLI::App& app, ReviewArgs& r) {
  CLI::App* review = app.add_subcommand("review", "an HTML page of run folders: frames and telemetry on one cursor");
  review->add_option("DIR", r.dirs, "run folders (several: side by side, on one time cursor)")->required();
  review->add_option("-o,--output", r.out, "the page (default DIR/review.html; needed for several folders)");
  review->add_flag("-q,--quiet", r.quiet, "print nothing but errors");
  return review;
}

// `compare A B`: two PNGs or two folders of frames (render/cli/compare_command.cc).
CLI::App* AddCompare(CLI::App& app, CompareArgs& c) {
  CLI::App* compare = app.add_subcommand("compare", "compare two PNGs or two folders of frames");
  compare->add_option("A", c.a, "expected image or folder")->required();
  compare->add_option("B", c.b, "actual image or folder")->required();
  auto* exact = compare->add_flag("--exact", c.exact, "every byte must match");
  compare->add_option("--tolerance", c.options.tolerance, "levels per channel within which a pixel matches (default 2)")
      ->check(WholeNumberAtLeast(0, 255))->excludes(exact);
  compare->add_option("--max-cluster", c.options.max_cluster_px,
                      "largest group of touching differing pixels allowed (default 4)")
      ->check(WholeNumberAtLeast(0, 7680LL * 4320))->excludes(exact);
  compare->add_option("--max-fraction", c.options.max_fraction,
                      "share of differing pixels allowed (0..1, default 0.001)")
      ->check(NumberIn(0.0, 1.0))->excludes(exact);
  compare->add_option("--diff", c.diff,
                      "write diff images (red: counted, amber: edges ignored): a file, or a folder for folders");
  return compare;
}

// `density`: the atmosphere model at a point and epoch (render/cli/density_command.cc).
CLI::App* AddDensity(CLI::App& app, aeroform::run::DensityQuery& density_options) {
  CLI::App* density = app.add_subcommand("density", "the atmosphere model at a point and epoch, as JSON");
  auto* alt = density->add_option("--altitude-km", density_options.altitude_km,
                                  "geodetic height above WGS-84 (with --lat-deg, --lon-deg)")
                  ->check(NumberIn(-100.0, 100000.0));
  density->add_option("--lat-deg", density_options.lat_deg, "geodetic latitude (default 0)")
      ->check(NumberIn(-90.0, 90.0))->needs(alt);
  density->add_option("--lon-deg", density_options.lon_deg, "longitude, east (default 0)")
      ->check(NumberIn(-360.0, 360.0))->needs(alt);
  auto* ecef = density->add_option("--ecef-m", density_options.ecef_m, "Earth-fixed position X,Y,Z in m")
                   ->delimiter(',')->expected(3)->check(FiniteNumber())->excludes(alt);
  density->add_option("--eci-m", density_options.eci_m, "inertial position X,Y,Z in m (true of date)")
      ->delimiter(',')->expected(3)->check(FiniteNumber())->excludes(alt)->excludes(ecef);
  density->add_option("--epoch", density_options.epoch, "UTC, ISO 8601 (default 2012-01-01T00:00:00Z)");
  density->add_option("--f107", density_options.settings.weather.f107, "F10.7 of the previous day, sfu (default 125)")
      ->check(NumberIn(1.0, 1000.0));
  density->add_option("--f81", density_options.settings.weather.f81, "81-day mean F10.7, sfu (default 125)")
      ->check(NumberIn(1.0, 1000.0));
  auto* kp = density->add_option("--kp", density_options.settings.weather.kp, "daily Kp (default 2)")
                 ->check(NumberIn(0.0, 9.0));
  density->add_option("--kpp", density_options.kpp, "3-hour kpp instead of the daily Kp")
      ->check(NumberIn(0.0, 9.0))->excludes(kp);
  density->add_option("--model", density_options.model, "gost2004 (default), exponential or constant")
      ->check(aeroform::cli::OneOf({"gost2004", "exponential", "constant"}));
  density->add_option("--density-kg-m3", density_options.settings.constant_kg_m3,
                      "constant model: ρ; exponential: ρ at the reference height (default 1e-11)")
      ->check(PositiveNumber());
  density->add_option("--reference-height-km", density_options.settings.reference_height_km,
                      "exponential model: reference height (default 340)")
      ->check(FiniteNumber());
  density->add_option("--scale-height-km", density_options.settings.scale_height_km,
                      "exponential model: scale height (default 50)")
      ->check(PositiveNumber());
  return density;
}

}  // namespace

int aeroform::cli::Main(int argc, char** argv) {
  // a file-size limit (ulimit -f) gives a write error to report, not a kill
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"aeroform: formation flying by aerodynamic forces, simulated and drawn"};
  app.set_version_flag("--version", VersionText());
  app.require_subcommand(1);
  app.failure_message(aeroform::cli::FailureMessage);

  SceneArgs scene;
  aeroform::cli::RunOptions run_options;
  bool no_render = false;
  MergeArgs merge_args;
  CompareArgs compare_args;
  ReviewArgs review_args;
  aeroform::run::DensityQuery density_options;
  CLI::App* run = AddRun(app, scene, run_options, no_render);
  CLI::App* merge = AddMerge(app, merge_args);
  CLI::App* check = app.add_subcommand("check", "parse and validate a scene, print it resolved");
  check->add_option("SCENE", scene.path, "scene file (TOML)")->required();
  check->add_option("--set", scene.overrides, "override a scene key: KEY.PATH=VALUE (repeatable)");
  CLI::App* schema = app.add_subcommand("schema", "print the scene keys as a Markdown table");
  CLI::App* compare = AddCompare(app, compare_args);
  CLI::App* density = AddDensity(app, density_options);
  CLI::App* review = AddReview(app, review_args);

  if (const std::string unknown = aeroform::cli::UnknownCommand(app, argc, argv); !unknown.empty()) {
    std::cerr << unknown;
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  if (run->parsed()) {
    run_options.render = !no_render;
    return aeroform::cli::RunScene(scene.path, scene.overrides, run_options);
  }
  if (density->parsed()) return aeroform::cli::Density(density_options);
  if (merge->parsed()) return aeroform::cli::MergeStudy(merge_args.inputs, merge_args.out, !merge_args.no_render, merge_args.quiet);
  if (compare->parsed()) {
    if (compare_args.exact) compare_args.options = aeroform::image::CompareOptions::Exact();
    return aeroform::cli::Compare(compare_args.a, compare_args.b, compare_args.options, compare_args.diff);
  }
  if (review->parsed()) return aeroform::cli::Review(review_args.dirs, review_args.out, review_args.quiet);
  if (check->parsed()) return Check(scene.path, scene.overrides);
  if (schema->parsed()) {
    std::cout << aeroform::SchemaMarkdown();
    return kExitOk;
  }
  return kExitBadInput;
}
