#include "render/cli/run_command.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "engine/core/number_text.h"
#include "engine/core/sim.h"
#include "engine/formation/lqr_controller.h"
#include "engine/output/files.h"
#include "engine/output/summary.h"
#include "engine/scene/study.h"
#include "render/cli/common.h"
#include "render/cli/pipeline.h"
#include "render/cli/study_command.h"
#include "render/dashboard/region_chart.h"

extern char** environ;

namespace aeroform::cli {
namespace {

namespace fs = std::filesystem;

// Parses "A:B" (half-open, 0-based) against the run's frame count; false with a message if bad.
bool ParseFrameRange(const std::string& text, int64_t count, FrameRange& range, std::string& error) {
  if (text.empty()) {
    range = {0, count};
    return true;
  }
  const size_t colon = text.find(':');
  const auto digits = [](const std::string& s) {
    return !s.empty() && s.size() < 12 && s.find_first_not_of("0123456789") == std::string::npos;
  };
  if (colon == std::string::npos || !digits(text.substr(0, colon)) || !digits(text.substr(colon + 1))) {
    error = "--frames " + text + ": expected A:B, e.g. --frames 0:100";
    return false;
  }
  range = {std::stoll(text.substr(0, colon)), std::stoll(text.substr(colon + 1))};
  if (range.first >= range.last) {
    error = "--frames " + text + ": A must be less than B";
    return false;
  }
  if (range.first >= count) {
    error = "--frames " + text + ": the run has " + std::to_string(count) + " frames (0:" + std::to_string(count) + ")";
    return false;
  }
  range.last = std::min(range.last, count);
  return true;
}

// Removes frames a longer earlier run left beyond this run's last frame.
void RemoveStaleFrames(const fs::path& frames_dir, int64_t count) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(frames_dir, ec)) {
    const std::string file = entry.path().filename().string();
    // frame_NNNNNN.png, six or more digits
    const std::string digits = file.size() > 10 ? file.substr(6, file.size() - 10) : "";
    const bool is_frame = file.rfind("frame_", 0) == 0 && file.size() >= 16 &&
                          file.compare(file.size() - 4, 4, ".png") == 0 &&
                          digits.find_first_not_of("0123456789") == std::string::npos;
    if (is_frame && std::stoll(digits) >= count) fs::remove(entry.path(), ec);
  }
}

// The --realtime speed: empty is off (0); "1" real time; bad text gives a message.
bool ParseSpeed(const std::string& text, double& speed, std::string& error) {
  speed = 0.0;
  if (text.empty()) return true;
  char* end = nullptr;
  speed = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !(speed > 0.0) || !std::isfinite(speed)) {
    error = "--realtime=" + text + ": expected a speed > 0 (simulated seconds per second), e.g. --realtime=60";
    return false;
  }
  return true;
}

// Encodes dir/frames/frame_%06d.png into `video` with ffmpeg (H.264, yuv420p); the file appears
// only when complete. Returns an empty string or what went wrong.
std::string EncodeVideo(const fs::path& frames_dir, const fs::path& video, double fps) {
  // the temporary keeps the extension: ffmpeg picks the container by it
  const fs::path temp = video.parent_path() / ("." + video.stem().string() + "." + std::to_string(getpid()) + ".tmp" +
                                               video.extension().string());
  const std::string rate = FormatNumber(fps);
  const std::string input = (frames_dir / "frame_%06d.png").string();
  const std::string output = temp.string();
  std::vector<std::string> args = {"ffmpeg", "-nostdin", "-y", "-loglevel", "error", "-framerate", rate, "-i", input,
                                   // even sizes for yuv420p
                                   "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p",
                                   output};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, "ffmpeg", nullptr, nullptr, argv.data(), environ) != 0) {
    return "ffmpeg is not installed (Debian: apt-get install ffmpeg); the frames are in " + frames_dir.string() + "/";
  }
  int status = 0;
  waitpid(pid, &status, 0);
  std::error_code ec;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    fs::remove(temp, ec);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
      return "ffmpeg is not installed (Debian: apt-get install ffmpeg); the frames are in " + frames_dir.string() + "/";
    }
    return "ffmpeg failed to encode " + video.string() + " (its messages are above); the frames are in " +
           frames_dir.string() + "/";
  }
  fs::rename(temp, video, ec);
  if (ec) return "cannot rename into '" + video.string() + "': " + ec.message();
  return "";
}

}  // namespace

int RunScene(const std::string& scene_path, const std::vector<std::string>& overrides, RunOptions options) {
  const auto parsed = Parse(scene_path, overrides);
  if (!parsed) return kExitBadInput;
  const bool stream = options.out_dir == "-";
  if (parsed->spec.kind == "study") {
    for (const auto& [given, what] : {std::pair{!options.frames.empty(), "--frames"}, std::pair{stream, "-o -"},
                                      std::pair{!options.realtime.empty(), "--realtime"},
                                      std::pair{!options.video.empty(), "--video"}}) {
      if (given) {
        std::cerr << "aeroform: " << what << " is for runs; a study renders chart.png only\n";
        return kExitBadInput;
      }
    }
    return RunStudyScene(*parsed, scene_path, {options.out_dir, options.jobs, options.render, options.quiet, options.shard});
  }
  if (!options.shard.empty()) {
    std::cerr << "aeroform: --shard is for studies (kind = \"study\"); split a run's frames with --frames A:B\n";
    return kExitBadInput;
  }
  double speed = 0.0;
  std::string option_error;
  if (!ParseSpeed(options.realtime, speed, option_error)) {
    std::cerr << "aeroform: " << option_error << "\n";
    return kExitBadInput;
  }
  if (!options.video.empty()) {
    const char* why = !options.render     ? "--video needs the frames; drop --no-render"
                      : stream            ? "--video encodes the PNG frames; with -o - pipe the stream to ffmpeg instead"
                      : !options.frames.empty() ? "--video encodes a whole run; encode a --frames range with ffmpeg (README)"
                                                : nullptr;
    if (why) {
      std::cerr << "aeroform: " << why << "\n";
      return kExitBadInput;
    }
  }
  if (stream && !options.render) {
    std::cerr << "aeroform: -o - streams frames; it cannot be combined with --no-render\n";
    return kExitBadInput;
  }
  const auto compiled = Compile(*parsed);
  if (!compiled) return kExitBadInput;
  const ParsedScene& scene = *parsed;
  const Model& model = *compiled;
  FrameRange range;
  std::string range_error;
  if (!ParseFrameRange(options.frames, model.FrameCount(), range, range_error)) {
    std::cerr << "aeroform: " << range_error << "\n";
    return kExitBadInput;
  }
  // with -o -, standard output carries the frames: the telemetry and messages go elsewhere
  const fs::path dir = options.out_dir.empty() || stream ? DefaultOutputDir(scene_path) : fs::path(options.out_dir);
  std::ostream& say = stream ? std::cerr : std::cout;
  const int jobs = JobsOrCores(options.jobs);
  if (stream) std::signal(SIGPIPE, SIG_IGN);  // a closed viewer is a failed write, not a kill
  try {
    PrepareOutputDir(dir);
    WriteFileAtomic(dir / "scene.resolved.toml", ResolvedToml(scene.spec));

    std::unique_ptr<FramePipeline> frames;
    if (options.render) {
      if (!stream) PrepareOutputDir(dir / "frames");
      try {
        // a --frames run writes no contact sheet (product.md): it is not the whole run
        const int64_t sheet = options.frames.empty() && !stream ? model.FrameCount() : 0;
        frames = std::make_unique<FramePipeline>(scene.spec.view, dir / "frames", jobs, sheet,
                                                 stream ? stdout : nullptr);
      } catch (const std::runtime_error& e) {
        std::cerr << "aeroform: cannot render: " << e.what() << "\n";
        return kExitRunFailed;
      }
    }

    // the loop, with telemetry streamed into a file that appears only when complete
    AtomicFile telemetry(dir / "telemetry.csv");
    RunOutputs outputs(model, &telemetry.stream(), frames.get(), range, !options.quiet && isatty(STDERR_FILENO), speed);
    const auto start = std::chrono::steady_clock::now();
    const RunResult run = Run(model, outputs, options.render);
    if (frames) frames->Finish();
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    SummaryInfo info;
    info.scene_file = scene_path;
    info.kind = scene.spec.kind;
    info.version = AEROFORM_VERSION;
    info.rendering_s = frames ? frames->render_seconds() : 0.0;
    info.encoding_s = frames ? frames->encode_seconds() : 0.0;
    info.simulation_s = wall_s - info.rendering_s;  // the encoders run beside the loop
    info.wall_s = wall_s;
    info.valid_frames = frames ? frames->written() : 0;
    AddRunStatistics(outputs.telemetry(), info);
    info.valid_until_s = model.TimeOf(run.ticks_done);
    int code = kExitOk;
    switch (run.status) {
      case RunResult::Status::kComplete:
        telemetry.Commit();
        break;
      case RunResult::Status::kStopped:
        if (outputs.stop_reason() == StopReason::kTelemetry) {
          throw IoError("cannot write '" + (dir / "telemetry.csv").string() + "'");
        }
        telemetry.Commit();  // every row written is valid
        info.status = "interrupted";
        info.message = "the frame stream (standard output) was closed after " + std::to_string(info.valid_frames) +
                       " frames, at t = " + FormatNumber(info.valid_until_s) + " s";
        code = kExitIo;
        break;
      case RunResult::Status::kNonFinite:
      case RunResult::Status::kDynamicsFailed:
        telemetry.Commit();  // every row written is valid
        info.status = "failed";
        info.message = run.status == RunResult::Status::kNonFinite
                           ? "the state stopped being finite at t = " + FormatNumber(info.valid_until_s) + " s"
                           : "the truth model failed at t = " + FormatNumber(info.valid_until_s) + " s: " + run.error;
        code = kExitRunFailed;
        break;
    }
    if (code == kExitOk && model.require_no_zone_violation && info.zone_violated) {
      info.message = "the zone was violated (run.require_no_zone_violation = true)";
      code = kExitRunFailed;
    }
    if (model.lqr && run.status == RunResult::Status::kComplete) {
      // the admissible region of the allocation, with this run's demands (thesis Fig. 11-13)
      const Allocator allocator(model.surface);
      dashboard::RegionChartInput region{model.name + ": admissible region of the control", TabulateRegion(allocator),
                                         model.lqr->limit_u1, model.lqr->limit_lateral, outputs.demanded(),
                                         outputs.realised()};
      WriteFileAtomic(dir / "admissible_region.csv", RegionCsv(region.region));
      if (frames) {
        WriteFileAtomic(dir / "admissible_region.png",
                        RenderPng([&](text::GlyphAtlas& atlas) { return dashboard::RegionChart(region, 1280, 720, atlas); },
                                  1280, 720));
      }
    }
    const bool whole = frames && options.frames.empty() && !stream;
    if (whole) {
      RemoveStaleFrames(dir / "frames", model.FrameCount());
      if (run.status == RunResult::Status::kComplete) frames->WriteContactSheet(dir);
    }
    WriteFileAtomic(dir / "summary.json", SummaryJson(model, run, info));
    std::string video_error;
    if (!options.video.empty() && code == kExitOk) {
      video_error = EncodeVideo(dir / "frames", options.video, scene.spec.view.video_fps);
      if (!video_error.empty()) code = kExitIo;
    }
    if (!options.quiet) {
      say << "aeroform: " << model.name << ": " << run.ticks_done << " steps (" << model.TimeOf(run.ticks_done)
          << " s), " << info.valid_frames << " frames in " << wall_s << " s\n"
          << "results in " << dir.string() << "/: " << (frames && !stream ? "frames/ " : "")
          << (whole ? "contact_sheet.png " : "") << "telemetry.csv summary.json scene.resolved.toml\n";
      if (!options.video.empty() && video_error.empty()) say << "video: " << options.video << "\n";
    }
    if (!video_error.empty()) std::cerr << "aeroform: --video: " << video_error << "\n";
    if (code != kExitOk && !info.message.empty()) std::cerr << "aeroform: " << info.message << "\n";
    return code;
  } catch (const IoError& e) {
    std::cerr << "aeroform: " << e.what() << "\n";
    return kExitIo;
  }
}

}  // namespace aeroform::cli
