// aeroform: the command-line program, the one place where engine and render meet.
#include <CLI/CLI.hpp>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <unistd.h>

#include <thread>

#include <nlohmann/json.hpp>

#include "engine/atmosphere/density.h"
#include "engine/core/assets.h"
#include "engine/core/number_text.h"
#include "engine/core/sim.h"
#include "engine/core/units.h"
#include "engine/core/version.h"
#include "engine/output/files.h"
#include "render/cli/common.h"
#include "render/cli/options.h"
#include "render/cli/pipeline.h"
#include "render/gl/context.h"
#include "render/cli/run_command.h"
#include "render/cli/study_command.h"
#include "render/frames/frame_sink.h"
#include "render/image/image.h"
#include "engine/output/summary.h"
#include "engine/output/telemetry.h"
#include "engine/scene/scene.h"
#include "engine/scene/study.h"
#include "engine/study/study.h"
#include "render/dashboard/region_chart.h"
#include "render/dashboard/study_chart.h"
#include "engine/formation/lqr_controller.h"

namespace {

using aeroform::cli::Compile;
using aeroform::cli::kExitBadInput;
using aeroform::cli::kExitIo;
using aeroform::cli::kExitOk;
using aeroform::cli::kExitRunFailed;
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

// Compares two PNGs or two folders of them; 0 when they agree, 1 when not.
int Compare(const std::string& a, const std::string& b, int tolerance, double max_fraction,
            const std::string& diff) {
  namespace fs = std::filesystem;
  std::vector<std::pair<fs::path, fs::path>> pairs;
  const bool dirs = fs::is_directory(a) && fs::is_directory(b);
  if (dirs) {
    std::set<std::string> names;
    for (const std::string& d : {a, b}) {
      for (const auto& e : fs::directory_iterator(d)) {
        if (e.path().extension() == ".png") names.insert(e.path().filename().string());
      }
    }
    for (const std::string& n : names) pairs.emplace_back(fs::path(a) / n, fs::path(b) / n);
  } else if (fs::is_regular_file(a) && fs::is_regular_file(b)) {
    pairs.emplace_back(a, b);
  } else {
    std::cerr << "aeroform: compare needs two PNG files or two folders, got '" << a << "' and '"
              << b << "'\n";
    return kExitBadInput;
  }
  if (dirs && !diff.empty()) {
    try {
      aeroform::PrepareOutputDir(diff);
    } catch (const aeroform::IoError& e) {
      std::cerr << "aeroform: " << e.what() << "\n";
      return kExitIo;
    }
  }
  int mismatches = 0;
  for (const auto& [pa, pb] : pairs) {
    const std::string name = dirs ? pa.filename().string() : pa.string() + " vs " + pb.string();
    if (!fs::exists(pa) || !fs::exists(pb)) {
      std::cout << name << ": only in " << (fs::exists(pa) ? a : b) << "\n";
      ++mismatches;
      continue;
    }
    aeroform::image::Difference d;
    try {
      d = aeroform::image::Compare(aeroform::image::ReadPng(pa.string()),
                                   aeroform::image::ReadPng(pb.string()), tolerance);
    } catch (const std::runtime_error& e) {
      std::cerr << "aeroform: " << e.what() << "\n";
      return kExitBadInput;
    }
    const bool ok = d.same_size && d.differing_fraction <= max_fraction;
    char line[256];
    if (d.same_size) {
      std::snprintf(line, sizeof line, "%s: max %d, mean %.4f, differing %.4f %% %s", name.c_str(),
                    d.max_channel, d.mean_channel, 100.0 * d.differing_fraction, ok ? "ok" : "MISMATCH");
    } else {
      std::snprintf(line, sizeof line, "%s: sizes differ MISMATCH", name.c_str());
    }
    std::cout << line << "\n";
    if (!ok) {
      ++mismatches;
      if (!diff.empty() && d.same_size) {
        const fs::path out = dirs ? fs::path(diff) / ("diff_" + pa.filename().string()) : fs::path(diff);
        try {
          aeroform::WriteFileAtomic(out, aeroform::image::EncodePng(d.diff));
        } catch (const std::exception& e) {
          std::cerr << "aeroform: " << e.what() << "\n";
          return kExitIo;
        }
      }
    }
  }
  std::cout << pairs.size() - static_cast<size_t>(mismatches) << " agree, " << mismatches
            << " differ\n";
  return mismatches == 0 ? kExitOk : kExitRunFailed;
}

// Options of `aeroform density`.
struct DensityOptions {
  std::optional<double> altitude_km;
  double lat_deg = 0.0, lon_deg = 0.0;
  std::vector<double> ecef_m, eci_m;
  std::string epoch = "2012-01-01T00:00:00Z";
  std::string model = "gost2004";
  aeroform::DensitySettings settings;
  std::optional<double> kpp;
};

// Evaluates the density and prints it as JSON; 2 for bad input.
int Density(DensityOptions o) {
  const auto epoch = aeroform::ParseEpoch(o.epoch);
  if (!epoch) {
    std::cerr << "aeroform density: --epoch " << o.epoch
              << ": expected an ISO 8601 UTC date, e.g. 2012-01-01T00:00:00Z (years 1900-2100)\n";
    return kExitBadInput;
  }
  aeroform::DensityPoint point;
  if (o.altitude_km) {
    point.geodetic = {aeroform::DegToRad(o.lat_deg), aeroform::DegToRad(o.lon_deg), *o.altitude_km * 1000.0};
  } else if (!o.ecef_m.empty()) {
    point.kind = aeroform::DensityPoint::Kind::kEcef;
    point.r_m = {o.ecef_m[0], o.ecef_m[1], o.ecef_m[2]};
  } else if (!o.eci_m.empty()) {
    point.kind = aeroform::DensityPoint::Kind::kEci;
    point.r_m = {o.eci_m[0], o.eci_m[1], o.eci_m[2]};
  } else {
    std::cerr << "aeroform density: give the point: --altitude-km (with --lat-deg, --lon-deg), "
                 "--ecef-m X,Y,Z or --eci-m X,Y,Z\n";
    return kExitBadInput;
  }
  if (o.kpp) {
    o.settings.weather.kp = *o.kpp;
    o.settings.weather.three_hour = true;
  }
  o.settings.model = o.model == "constant"      ? aeroform::DensityModel::kConstant
                     : o.model == "exponential" ? aeroform::DensityModel::kExponential
                                                : aeroform::DensityModel::kGost2004;
  std::optional<aeroform::Gost2004Tables> tables;
  if (o.settings.model == aeroform::DensityModel::kGost2004) {
    try {
      tables = aeroform::LoadGost2004(aeroform::AssetsDir() + "/gost2004");
    } catch (const std::runtime_error& e) {
      std::cerr << "aeroform density: " << e.what() << "\n";
      return kExitIo;
    }
  }
  const aeroform::DensityAnswer a =
      aeroform::EvaluateDensity(o.settings, tables ? &*tables : nullptr, point, *epoch);
  if (!a.result) {
    std::cerr << "aeroform density: " << a.error << "\n";
    return kExitBadInput;
  }
  const aeroform::DensityResult& r = *a.result;
  const bool gost = o.settings.model == aeroform::DensityModel::kGost2004;
  nlohmann::ordered_json j;
  j["model"] = o.model;
  j["rho_kg_m3"] = r.rho_kg_m3;
  j["rho_night_kg_m3"] = r.rho_night_kg_m3;
  for (const auto& [key, value] : {std::pair{"K0", r.k0}, std::pair{"K1", r.k1}, std::pair{"K2", r.k2},
                                   std::pair{"K3", r.k3}, std::pair{"K4", r.k4}}) {
    j[key] = gost && r.height_km >= 120.0 ? nlohmann::ordered_json(value) : nlohmann::ordered_json();
  }
  j["F0"] = gost ? nlohmann::ordered_json(r.f0) : nlohmann::ordered_json();
  j["geodetic_height_km"] = a.geodetic.height_m / 1000.0;
  j["geodetic_lat_deg"] = aeroform::RadToDeg(a.geodetic.lat_rad);
  j["geodetic_lon_deg"] = aeroform::RadToDeg(a.geodetic.lon_rad);
  j["sun_ra_deg"] = aeroform::RadToDeg(r.sun_ra_rad);
  j["sun_dec_deg"] = aeroform::RadToDeg(r.sun_dec_rad);
  j["epoch"] = o.epoch;
  j["f107"] = o.settings.weather.f107;
  j["f81"] = o.settings.weather.f81;
  j[o.settings.weather.three_hour ? "kpp" : "kp"] = o.settings.weather.kp;
  std::cout << j.dump(2) << "\n";
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  // a file-size limit (ulimit -f) gives a write error to report, not a kill
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"aeroform: formation flying by aerodynamic forces, simulated and drawn"};
  app.set_version_flag("--version", VersionText());
  app.require_subcommand(1);
  app.failure_message(aeroform::cli::FailureMessage);

  std::string scene_path;
  std::vector<std::string> overrides;
  aeroform::cli::RunOptions run_options;
  bool no_render = false;

  CLI::App* run = app.add_subcommand("run", "run a scene into an output folder");
  run->add_option("SCENE", scene_path, "scene file (TOML)")->required();
  run->add_option("-o,--output", run_options.out_dir,
                  "output folder (default out/<scene file stem>/); - streams the frames as PPM to standard output");
  run->add_option("--set", overrides, "override a scene key: KEY.PATH=VALUE (repeatable)");
  run->add_flag("--no-render", no_render, "skip frames (telemetry and summary only)");
  run->add_option("--frames", run_options.frames, "render frames A to B-1 only (the run is still whole)");
  run->add_option("--jobs", run_options.jobs, "PNG encoder threads, or a study's parallel points (default: one per core)")
      ->check(WholeNumberAtLeast(1, 4096));
  run->add_option("--shard", run_options.shard, "a study's points j with j mod N = I, into DIR/shard-I-of-N/ (I/N)");
  run->add_flag("--realtime{1}", run_options.realtime,
                "pace simulated time to the wall clock, SPEED times faster (--realtime=SPEED, default 1)");
  run->add_option("--video", run_options.video, "encode the frames into this video file with ffmpeg (e.g. run.mp4)");
  run->add_flag("--resume", run_options.resume, "continue an interrupted render from its last complete frame");
  run->add_flag("-q,--quiet", run_options.quiet, "print nothing but errors");

  std::vector<std::string> merge_inputs;
  std::string merge_out;
  bool merge_no_render = false, merge_quiet = false;
  CLI::App* merge = app.add_subcommand("merge", "assemble the shards of a study into its outputs");
  merge->add_option("DIR", merge_inputs, "shard folders, or folders holding shard-I-of-N/ folders")->required();
  merge->add_option("-o,--output", merge_out, "output folder of the whole study")->required();
  merge->add_flag("--no-render", merge_no_render, "skip chart.png");
  merge->add_flag("-q,--quiet", merge_quiet, "print nothing but errors");

  CLI::App* check = app.add_subcommand("check", "parse and validate a scene, print it resolved");
  check->add_option("SCENE", scene_path, "scene file (TOML)")->required();
  check->add_option("--set", overrides, "override a scene key: KEY.PATH=VALUE (repeatable)");

  CLI::App* schema = app.add_subcommand("schema", "print the scene keys as a Markdown table");

  std::string compare_a, compare_b, compare_diff;
  int tolerance = 0;
  double max_fraction = 0.0;
  CLI::App* compare = app.add_subcommand("compare", "compare two PNGs or two folders of frames");
  compare->add_option("A", compare_a, "expected image or folder")->required();
  compare->add_option("B", compare_b, "actual image or folder")->required();
  compare->add_option("--tolerance", tolerance, "per-channel difference allowed (0..255)")
      ->check(WholeNumberAtLeast(0, 255));
  compare->add_option("--max-fraction", max_fraction, "share of pixels allowed to differ (0..1)")
      ->check(NumberIn(0.0, 1.0));
  compare->add_option("--diff", compare_diff, "write diff images: a file, or a folder for folders");

  DensityOptions density_options;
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
    return aeroform::cli::RunScene(scene_path, overrides, run_options);
  }
  if (density->parsed()) return Density(density_options);
  if (merge->parsed()) return aeroform::cli::MergeStudy(merge_inputs, merge_out, !merge_no_render, merge_quiet);
  if (compare->parsed()) return Compare(compare_a, compare_b, tolerance, max_fraction, compare_diff);
  if (check->parsed()) return Check(scene_path, overrides);
  if (schema->parsed()) {
    std::cout << aeroform::SchemaMarkdown();
    return kExitOk;
  }
  return kExitBadInput;
}
