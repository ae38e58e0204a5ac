#include "render/cli/run_command.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "engine/core/version.h"
#include "engine/core/number_text.h"
#include "engine/core/sim.h"
#include "engine/core/feature.h"
#include "engine/io/files.h"
#include "engine/output/oem.h"
#include "engine/output/summary.h"
#include "engine/scene/format.h"
#include "engine/scene/study.h"
#include "render/cli/common.h"
#include "render/cli/pipeline.h"
#include "render/cli/review_command.h"
#include "render/cli/study_command.h"
#include "render/dashboard/family_view.h"
#include "render/frames/frame_sink.h"
#include "render/image/image.h"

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
  const auto pair = ParseWholePair(text, ':', 11);
  if (!pair) {
    error = "--frames " + text + ": expected A:B, e.g. --frames 0:100";
    return false;
  }
  range = {pair->first, pair->second};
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

// Removes frames a longer earlier run left beyond this run's last frame (a killed process's
// temporaries went when the folder was prepared).
void RemoveStaleFrames(const fs::path& frames_dir, int64_t count) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(frames_dir, ec)) {
    // any number of digits is a frame (frames::FrameIndexOf saturates)
    const std::optional<int64_t> index = frames::FrameIndexOf(entry.path().filename().string());
    if (index && *index >= count) fs::remove(entry.path(), ec);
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
  const std::string missing =
      "ffmpeg is not installed (Debian: apt-get install ffmpeg); the frames are in " + frames_dir.string() + "/";
  pid_t pid = 0;
  if (posix_spawnp(&pid, "ffmpeg", nullptr, nullptr, argv.data(), environ) != 0) return missing;
  int status = 0;
  waitpid(pid, &status, 0);
  std::error_code ec;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    fs::remove(temp, ec);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127) return missing;
    return "ffmpeg failed to encode " + video.string() + " (its messages are above); the frames are in " +
           frames_dir.string() + "/";
  }
  fs::rename(temp, video, ec);
  if (ec) return "cannot rename into '" + video.string() + "': " + ec.message();
  return "";
}

// SIGINT and SIGTERM ask the loop to stop after the current frame; a second one kills.
std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "set from a signal handler");

extern "C" void OnStopSignal(int signal) {
  g_signal = signal;
  g_stop = true;
}

void InstallStopHandlers() {
  struct sigaction action {};
  action.sa_handler = OnStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;  // the default action comes back for the second signal
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

// The frames 0..K−1 an earlier run left complete (files appear only when whole).
int64_t CompleteFrames(const fs::path& frames_dir, int64_t count) {
  int64_t k = 0;
  while (k < count && fs::is_regular_file(frames_dir / frames::FrameFileName(k))) ++k;
  return k;
}

// The options a run cannot combine (said on stderr), and --realtime's speed: kExitOk or kExitBadInput.
int CheckRunOptions(const RunOptions& options, bool stream, double& speed) {
  auto bad = [](const std::string& message) {
    std::cerr << "aeroform: " << message << "\n";
    return kExitBadInput;
  };
  if (!options.shard.empty()) {
    return bad("--shard is for studies (kind = \"study\"); split a run's frames with --frames A:B");
  }
  std::string option_error;
  if (!ParseSpeed(options.realtime, speed, option_error)) return bad(option_error);
  if (!options.video.empty()) {
    const char* why = !options.render     ? "--video needs the frames; drop --no-render"
                      : stream            ? "--video encodes the PNG frames; with -o - pipe the stream to ffmpeg instead"
                      : !options.frames.empty() ? "--video encodes a whole run; encode a --frames range with ffmpeg (docs/manual.md)"
                                                : nullptr;
    if (why) return bad(why);
  }
  if (stream && !options.render) return bad("-o - streams frames; it cannot be combined with --no-render");
  if (options.resume && (stream || !options.render || !options.frames.empty())) {
    return bad(std::string("--resume continues a whole render into a folder; it cannot be combined with ") +
               (stream ? "-o -" : !options.render ? "--no-render" : "--frames"));
  }
  return kExitOk;
}

// Valid input on which a solver failed: a failed run, and a summary that says so.
int WriteSolverFailure(const ParsedScene& parsed, const std::string& scene_path, const fs::path& dir,
                       const Diagnostics& diagnostics) {
  nlohmann::ordered_json j;
  j["status"] = "failed";
  j["message"] = diagnostics.front().message;
  j["valid_frames"] = 0;
  j["valid_until_s"] = 0.0;
  j["scene"] = {{"name", parsed.spec.name}, {"kind", parsed.spec.kind}, {"file", scene_path}};
  j["versions"] = {{"aeroform", Version()}};
  try {
    PrepareOutputDir(dir);
    WriteFileAtomic(dir / "scene.resolved.toml", ResolvedToml(parsed.spec));
    WriteFileAtomic(dir / "summary.json", j.dump(2) + "\n");
  } catch (const IoError& e) {
    std::cerr << "aeroform: " << e.what() << "\n";
    return kExitIo;
  }
  return kExitRunFailed;
}

// --resume: the frames complete in `dir`, which must hold this scene's run (the same resolved scene,
// every key alike); nullopt, said on stderr, when it does not.
std::optional<int64_t> ResumedFrames(const fs::path& dir, const std::string& resolved, const Model& model) {
  if (!fs::is_regular_file(dir / "scene.resolved.toml")) {
    std::cerr << "aeroform: --resume: " << dir.string() << "/ holds no earlier run (no scene.resolved.toml)\n";
    return std::nullopt;
  }
  if (ReadText(dir / "scene.resolved.toml") != resolved) {
    std::cerr << "aeroform: --resume: " << dir.string()
              << "/ holds a run of a different scene or settings (scene.resolved.toml differs); run without --resume\n";
    return std::nullopt;
  }
  return CompleteFrames(dir / "frames", model.FrameCount());
}

// A resumed run's contact sheet takes its earlier frames from their files.
void AddResumedFramesToSheet(FramePipeline& frames, const Model& model, const fs::path& dir, int64_t resumed_frames) {
  for (int64_t i = 0; i < resumed_frames; ++i) {
    if (!frames.SheetWants(i)) continue;
    const fs::path file = dir / "frames" / frames::FrameFileName(i);
    try {
      const double t_s = model.TimeOf(i * model.frame_interval_steps);
      frames.AddToSheet(i, t_s, t_s / model.orbit.period_s, image::ReadPng(file.string()));
    } catch (const std::runtime_error& e) {
      throw IoError("--resume: cannot read '" + file.string() + "': " + e.what());
    }
  }
}

// The summary's status and message for how the run ended, and the exit code it gives.
int SettleStatus(const Model& model, const RunResult& run, const RunOutputs& outputs, bool resumable,
                 SummaryInfo& info) {
  int code = kExitOk;
  switch (run.status) {
    case RunResult::Status::kComplete:
      break;
    case RunResult::Status::kStopped:
      info.status = "interrupted";
      if (outputs.stop_reason() == StopReason::kSignal) {
        const int signal = g_signal;
        info.message = std::string("interrupted by ") + (signal == SIGTERM ? "SIGTERM" : "SIGINT") + " after " +
                       std::to_string(info.valid_frames) + " frames, at t = " + FormatNumber(info.valid_until_s) +
                       " s" + (resumable ? "; --resume continues" : "");
        code = 128 + signal;  // as the shell reports a signal
      } else if (!run.error.empty()) {  // the controller stopped it (Ctrl-C in Python)
        info.message = run.error + " after " + std::to_string(info.valid_frames) + " frames, at t = " +
                       FormatNumber(info.valid_until_s) + " s";
      } else if (outputs.stop_reason() == StopReason::kStreamClosed) {
        info.message = "the frame stream (standard output) was closed after " + std::to_string(info.valid_frames) +
                       " frames, at t = " + FormatNumber(info.valid_until_s) + " s";
        code = kExitIo;
      }
      break;
    case RunResult::Status::kNonFinite:
    case RunResult::Status::kDynamicsFailed:
    case RunResult::Status::kControllerFailed:
      info.status = "failed";
      info.message = run.status == RunResult::Status::kNonFinite
                         ? "the state stopped being finite at t = " + FormatNumber(info.valid_until_s) + " s"
                     : run.status == RunResult::Status::kControllerFailed
                         ? "the controller failed at t = " + FormatNumber(info.valid_until_s) + " s: " + run.error
                         : "the truth model failed at t = " + FormatNumber(info.valid_until_s) + " s: " + run.error;
      // the non-finite state is the step's end; the one before it is the last valid
      if (run.status == RunResult::Status::kNonFinite) info.valid_until_s = model.TimeOf(std::max<int64_t>(0, run.ticks_done - 1));
      code = kExitRunFailed;
      break;
  }
  if (code == kExitOk && model.require_no_zone_violation && info.zone_violated) {
    info.message = "the zone was violated (run.require_no_zone_violation = true)";
    code = kExitRunFailed;
  }
  return code;
}

// What a run writes, and where.
struct RunPlan {
  const ParsedScene& scene;
  const Model& model;
  const std::string& scene_path;
  const RunOptions& options;
  fs::path dir;
  bool stream = false;  // -o -: the frames go to standard output, the rest to `dir`
  double speed = 0.0;   // --realtime
  FrameRange range;
  int64_t resumed_frames = 0;
  std::string resolved;  // the resolved scene
};

// The frame pipeline of a rendered run, with a resumed run's earlier frames on its contact sheet
// (null with --no-render; std::runtime_error when no GL context can be made).
std::unique_ptr<FramePipeline> StartFrames(const RunPlan& p) {
  if (!p.options.render) return nullptr;
  if (!p.stream) PrepareOutputDir(p.dir / "frames");
  // a --frames run writes no contact sheet: it is not the whole run
  const int64_t sheet = p.options.frames.empty() && !p.stream ? p.model.FrameCount() : 0;
  auto frames = std::make_unique<FramePipeline>(p.scene.spec.view, p.dir / "frames", JobsOrCores(p.options.jobs), sheet,
                                                p.stream ? stdout : nullptr);
  AddResumedFramesToSheet(*frames, p.model, p.dir, p.resumed_frames);
  return frames;
}

// The first output that could not be written; the run's outputs stay valid up to it.
class FirstIoError {
 public:
  void Attempt(const std::function<void()>& write) {
    try {
      write();
    } catch (const IoError& e) {
      if (error_.empty()) error_ = e.what();
    }
  }
  void Set(std::string error) {
    if (error_.empty()) error_ = std::move(error);
  }
  const std::string& error() const { return error_; }

 private:
  std::string error_;
};

// What the program knows of a finished run beyond its result: timings, GL, statistics.
SummaryInfo InfoOf(const RunPlan& p, const FramePipeline* frames, const RunOutputs& outputs, const RunResult& run,
                   double wall_s) {
  SummaryInfo info;
  info.scene_file = p.scene_path;
  info.kind = p.scene.spec.kind;
  info.version = Version();
  if (frames) {
    info.gl_backend = gl::BackendName(frames->context().backend());
    info.gl_renderer = frames->context().Describe();
  }
  info.rendering_s = frames ? frames->render_seconds() : 0.0;
  info.encoding_s = frames ? frames->encode_seconds() : 0.0;
  info.simulation_s = wall_s - info.rendering_s;  // the encoders run beside the loop
  info.wall_s = wall_s;
  info.valid_frames = frames ? p.resumed_frames + frames->written() : 0;
  AddRunStatistics(outputs.telemetry(), info);
  info.valid_until_s = p.model.TimeOf(run.ticks_done);
  return info;
}

// What the run's controller family adds to the folder of a completed run (render/dashboard/family_view.h);
// its charts only when the run renders.
void WriteFamilyExtras(const RunPlan& p, const RunOutputs& outputs, bool png, FirstIoError& io) {
  const dashboard::FamilyView* family = dashboard::FamilyViewOf(p.model.feature ? p.model.feature->Name() : "");
  if (!family || !family->run_extras) return;
  const dashboard::RunExtras extras = family->run_extras(p.model, {outputs.demanded(), outputs.realised()});
  for (const auto& file : extras.files) io.Attempt([&] { WriteFileAtomic(p.dir / file.first, file.second); });
  if (!png) return;
  for (const dashboard::RunChart& chart : extras.charts) {
    io.Attempt([&] { WriteFileAtomic(p.dir / chart.file, offscreen::RenderPng(chart.draw, chart.width_px, chart.height_px)); });
  }
}

// The run's outputs after the loop: telemetry, orbit messages, charts, the contact sheet, the
// summary and the video; returns the exit code.
int FinishRun(const RunPlan& p, FramePipeline* frames, RunOutputs& outputs, AtomicFile& telemetry,
              const OemRecorder* oem, const RunResult& run, double wall_s, FirstIoError& io) {
  const Model& model = p.model;
  SummaryInfo info = InfoOf(p, frames, outputs, run, wall_s);
  // every row written is valid, also of a run that stopped early
  if (outputs.stop_reason() != StopReason::kTelemetry) io.Attempt([&] { telemetry.Commit(); });
  if (oem) {
    const Epoch epoch = ParseEpoch(p.scene.spec.atmosphere.epoch).value_or(Epoch{});  // checked by CompileScene
    const std::string created = OemNow();
    for (int i = 0; i < 2; ++i) {
      io.Attempt([&] { WriteFileAtomic(p.dir / ("sat" + std::to_string(i + 1) + ".oem"), oem->Message(i, epoch, created)); });
    }
  }
  int code = SettleStatus(model, run, outputs, frames && !p.stream && p.options.frames.empty(), info);
  const bool complete = run.status == RunResult::Status::kComplete && io.error().empty();
  if (complete) WriteFamilyExtras(p, outputs, frames != nullptr, io);
  const bool whole = frames && p.options.frames.empty() && !p.stream;
  if (whole) {
    RemoveStaleFrames(p.dir / "frames", model.FrameCount());
    if (complete) io.Attempt([&] { frames->WriteContactSheet(p.dir); });
  }
  if (!io.error().empty()) {
    // a fault of the outputs: say how far they are valid (frames in order; the telemetry, if written)
    info.status = "failed";
    info.message = io.error();
    if (frames && whole && info.valid_frames < model.FrameCount()) {
      info.valid_until_s = std::min(info.valid_until_s,
                                    info.valid_frames > 0 ? model.TimeOf((info.valid_frames - 1) * model.frame_interval_steps) : 0.0);
    }
    code = kExitIo;
  }
  WriteFileAtomic(p.dir / "summary.json", SummaryJson(model, run, info));  // if even this fails: exit 3
  // (a run that takes no steps, run.simulate = false, has no telemetry to review)
  bool review = whole && p.scene.spec.run.review_page && p.scene.spec.run.simulate && code != kExitIo;
  if (review) {
    // from the files just written, as `aeroform review DIR` would (render/review/page.h); a run
    // that failed gets one where its outputs allow, and keeps its own exit code and message
    const std::string error = WriteRunReviewPage(p.dir);
    review = error.empty();
    if (!review && code == kExitOk) {
      std::cerr << "aeroform: review page: " << error << "\n";
      code = kExitIo;
    }
  }
  std::string video_error;
  if (!p.options.video.empty() && code == kExitOk) {
    video_error = EncodeVideo(p.dir / "frames", p.options.video, p.scene.spec.view.video_fps);
    if (!video_error.empty()) code = kExitIo;
  }
  if (!p.options.quiet) {
    // with -o -, standard output carries the frames: messages go to stderr
    std::ostream& say = p.stream ? std::cerr : std::cout;
    say << "aeroform: " << model.name << ": " << run.ticks_done << " steps (" << model.TimeOf(run.ticks_done)
        << " s), " << info.valid_frames << " frames in " << wall_s << " s\n"
        << "results in " << p.dir.string() << "/: " << (frames && !p.stream ? "frames/ " : "")
        << (whole && complete ? "contact_sheet.png " : "") << (review ? "review.html " : "")
        << "telemetry.csv summary.json scene.resolved.toml" << (oem ? " sat1.oem sat2.oem" : "") << "\n";
    if (!p.options.video.empty() && video_error.empty()) say << "video: " << p.options.video << "\n";
  }
  if (!video_error.empty()) std::cerr << "aeroform: --video: " << video_error << "\n";
  if (code != kExitOk && !info.message.empty()) std::cerr << "aeroform: " << info.message << "\n";
  return code;
}

// The loop, with telemetry streamed into a file that appears only when complete, then its outputs.
int FlyAndWrite(const RunPlan& p) {
  PrepareOutputDir(p.dir);
  WriteFileAtomic(p.dir / "scene.resolved.toml", p.resolved);
  std::unique_ptr<FramePipeline> frames;
  try {
    frames = StartFrames(p);
  } catch (const IoError&) {
    throw;
  } catch (const std::runtime_error& e) {
    std::cerr << "aeroform: cannot render: " << e.what() << "\n";
    return kExitRunFailed;
  }
  AtomicFile telemetry(p.dir / "telemetry.csv");
  std::unique_ptr<OemRecorder> oem;
  if (p.options.oem || p.scene.spec.run.write_oem) oem = std::make_unique<OemRecorder>(p.model);
  ObserverList also({p.options.tee, oem.get()});
  RunOutputs outputs(p.model, &telemetry.stream(), frames.get(), p.range, !p.options.quiet && isatty(STDERR_FILENO),
                     p.speed, &g_stop, &also);
  const auto start = std::chrono::steady_clock::now();
  const RunResult run = Run(p.model, outputs, p.options.render);
  FirstIoError io;
  if (frames) io.Attempt([&] { frames->Finish(); });
  if (outputs.stop_reason() == StopReason::kFrameWrite) io.Set(frames->error());
  if (outputs.stop_reason() == StopReason::kTelemetry) {
    io.Set("cannot write '" + (p.dir / "telemetry.csv").string() + "'" +
           (outputs.telemetry_errno() != 0 ? std::string(": ") + std::strerror(outputs.telemetry_errno()) : ""));
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return FinishRun(p, frames.get(), outputs, telemetry, oem.get(), run, wall_s, io);
}

}  // namespace

namespace {

// A compiled run scene into `dir`, after its options were checked.
int FlyCompiled(const ParsedScene& parsed, const Model& compiled, const std::string& scene_path,
                const RunOptions& options, const fs::path& dir, bool stream, double speed) {
  RunPlan plan{parsed, compiled, scene_path, options, dir, stream, speed};
  std::string range_error;
  if (!ParseFrameRange(options.frames, compiled.FrameCount(), plan.range, range_error)) {
    std::cerr << "aeroform: " << range_error << "\n";
    return kExitBadInput;
  }
  if (stream) std::signal(SIGPIPE, SIG_IGN);  // a closed viewer is a failed write, not a kill
  plan.resolved = ResolvedToml(parsed.spec);
  if (options.resume) {
    const std::optional<int64_t> resumed = ResumedFrames(dir, plan.resolved, compiled);
    if (!resumed) return kExitBadInput;
    plan.resumed_frames = plan.range.first = *resumed;
  }
  if (options.handle_signals) InstallStopHandlers();
  try {
    return FlyAndWrite(plan);
  } catch (const IoError& e) {
    std::cerr << "aeroform: " << e.what() << "\n";
    return kExitIo;
  }
}

// `run STUDY --point J`: the study's point J (a Monte Carlo sample) flown alone as a run of its base
// with the point's settings, frames and all, so that it can be reviewed (docs/manual.md, "Review pages").
int RunStudyPoint(const ParsedScene& study, const std::string& study_path, RunOptions options) {
  const auto plan = CompileStudy(study);
  if (!plan.ok()) {
    std::cerr << FormatAll(plan.diagnostics);
    return kExitBadInput;
  }
  const StudyPlan& p = *plan.value;
  const int64_t points = static_cast<int64_t>(p.values.size());
  if (options.point >= points) {
    std::cerr << "aeroform run: --point: " << study_path << " has " << points << " points (0 to " << points - 1
              << "), got " << options.point << "\n";
    return kExitBadInput;
  }
  if (const auto base = LoadScene(p.base_file, p.set); base.ok() && base.value->spec.kind == "study") {
    std::cerr << "aeroform run: --point: the points of " << study_path << " are studies (its base " << p.base_file
              << " is one); run that study with the point's settings (" << p.PointText(options.point) << ")\n";
    return kExitBadInput;
  }
  const std::string point = "point_" + std::to_string(options.point);
  if (options.out_dir.empty()) options.out_dir = (DefaultOutputDir(study_path) / point).string();
  std::vector<std::string> overrides = p.OverridesOf(options.point);
  overrides.push_back("name=" + FormatTomlString(study.spec.name + "_" + point));
  options.point = -1;
  return RunScene(p.base_file, overrides, options);
}

fs::path OutputDir(const std::string& scene_path, const RunOptions& options, bool stream) {
  return options.out_dir.empty() || stream ? DefaultOutputDir(scene_path) : fs::path(options.out_dir);
}

}  // namespace

int RunScene(const std::string& scene_path, const std::vector<std::string>& overrides, RunOptions options) {
  const auto parsed = Parse(scene_path, overrides);
  if (!parsed) return kExitBadInput;
  const bool stream = options.out_dir == "-";
  if (parsed->spec.kind == "study" && options.point >= 0) return RunStudyPoint(*parsed, scene_path, options);
  if (options.point >= 0) {
    std::cerr << "aeroform run: --point is for studies; " << scene_path << " is a run\n";
    return kExitBadInput;
  }
  if (parsed->spec.kind == "study") {
    for (const auto& [given, what] : {std::pair{!options.frames.empty(), "--frames"}, std::pair{stream, "-o -"},
                                      std::pair{!options.realtime.empty(), "--realtime"},
                                      std::pair{!options.video.empty(), "--video"}, std::pair{options.resume, "--resume"}}) {
      if (given) {
        std::cerr << "aeroform: " << what << " is for runs; a study renders chart.png only\n";
        return kExitBadInput;
      }
    }
    return RunStudyScene(*parsed, scene_path, {options.out_dir, options.jobs, options.render, options.quiet, options.shard});
  }
  double speed = 0.0;
  if (const int code = CheckRunOptions(options, stream, speed); code != kExitOk) return code;
  const fs::path dir = OutputDir(scene_path, options, stream);
  auto compiled_or = CompileScene(*parsed, {.external_law = static_cast<bool>(options.external_law)});
  if (!compiled_or.ok()) {
    std::cerr << FormatAll(compiled_or.diagnostics);
    if (!OnlySolverFailures(compiled_or.diagnostics)) return kExitBadInput;
    return WriteSolverFailure(*parsed, scene_path, dir, compiled_or.diagnostics);
  }
  const std::shared_ptr<const Model> compiled =
      options.external_law ? BindExternalLaw(**compiled_or.value, options.external_law) : *compiled_or.value;
  return FlyCompiled(*parsed, *compiled, scene_path, options, dir, stream, speed);
}

int RunCompiledScene(const ParsedScene& parsed, const Model& compiled, const std::string& scene_path,
                     const RunOptions& options) {
  const bool stream = options.out_dir == "-";
  double speed = 0.0;
  if (const int code = CheckRunOptions(options, stream, speed); code != kExitOk) return code;
  return FlyCompiled(parsed, compiled, scene_path, options, OutputDir(scene_path, options, stream), stream, speed);
}

}  // namespace aeroform::cli
