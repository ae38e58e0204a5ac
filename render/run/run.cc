#include "render/run/run.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <memory>
#include <thread>

#include <nlohmann/json.hpp>

#include "engine/core/feature.h"
#include "engine/core/number_text.h"
#include "engine/core/version.h"
#include "engine/io/files.h"
#include "engine/output/oem.h"
#include "engine/output/summary.h"
#include "engine/scene/format.h"
#include "engine/scene/study.h"
#include "render/dashboard/family_view.h"
#include "render/frames/frame_sink.h"
#include "render/image/image.h"
#include "render/review/page.h"
#include "render/run/pipeline.h"
#include "render/run/study.h"

extern char** environ;

namespace aeroform::run {
namespace {

namespace fs = std::filesystem;

// The frame range asked for, against the run's frame count.
Result<FrameRange> CheckFrameRange(const std::optional<std::pair<int64_t, int64_t>>& asked, int64_t count) {
  if (!asked) return Result<FrameRange>::Of({0, count});
  const std::string text = "--frames " + std::to_string(asked->first) + ":" + std::to_string(asked->second);
  if (asked->first >= asked->second) return Result<FrameRange>::Fail(text + ": A must be less than B");
  if (asked->first >= count) {
    return Result<FrameRange>::Fail(text + ": the run has " + std::to_string(count) + " frames (0:" +
                                    std::to_string(count) + ")");
  }
  return Result<FrameRange>::Of({asked->first, std::min(asked->second, count)});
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

// Encodes dir/frames/frame_%06d.png into `video` with ffmpeg (H.264, yuv420p); the file appears
// only when complete. Throws IoError with what went wrong.
void EncodeVideo(const fs::path& frames_dir, const fs::path& video, double fps) {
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
  if (posix_spawnp(&pid, "ffmpeg", nullptr, nullptr, argv.data(), environ) != 0) throw IoError(missing);
  int status = 0;
  waitpid(pid, &status, 0);
  std::error_code ec;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    fs::remove(temp, ec);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127) throw IoError(missing);
    throw IoError("ffmpeg failed to encode " + video.string() + " (its messages are above); the frames are in " +
                  frames_dir.string() + "/");
  }
  fs::rename(temp, video, ec);
  if (ec) throw IoError("cannot rename into '" + video.string() + "': " + ec.message());
}

// The frames 0..K−1 an earlier run left complete (files appear only when whole).
int64_t CompleteFrames(const fs::path& frames_dir, int64_t count) {
  int64_t k = 0;
  while (k < count && fs::is_regular_file(frames_dir / frames::FrameFileName(k))) ++k;
  return k;
}

// The options a run cannot combine.
Report CheckRunRequest(const RunRequest& r) {
  Report report;
  const bool stream = r.frame_stream != nullptr;
  if (r.shard) {
    return report.Fail(Outcome::kBadInput, "--shard is for studies (kind = \"study\"); split a run's frames with --frames A:B");
  }
  if (!r.video.empty()) {
    const char* why = !r.render  ? "--video needs the frames; drop --no-render"
                      : stream   ? "--video encodes the PNG frames; with -o - pipe the stream to ffmpeg instead"
                      : r.frames ? "--video encodes a whole run; encode a --frames range with ffmpeg (docs/manual.md)"
                                 : nullptr;
    if (why) return report.Fail(Outcome::kBadInput, why);
  }
  if (stream && !r.render) return report.Fail(Outcome::kBadInput, "-o - streams frames; it cannot be combined with --no-render");
  if (r.resume && (stream || !r.render || r.frames)) {
    return report.Fail(Outcome::kBadInput,
                       std::string("--resume continues a whole render into a folder; it cannot be combined with ") +
                           (stream ? "-o -" : !r.render ? "--no-render" : "--frames"));
  }
  return report;
}

// Valid input on which a solver failed: a failed run, and a summary that says so.
Report WriteSolverFailure(const ParsedScene& parsed, const std::string& scene_path, const fs::path& dir,
                          const Diagnostics& diagnostics) {
  Report report;
  report.dir = dir;
  report.diagnostics = diagnostics;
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
    report.summary_json = j.dump(2) + "\n";
    WriteFileAtomic(dir / "summary.json", report.summary_json);
  } catch (const IoError& e) {
    report.summary_json.clear();
    return report.Fail(Outcome::kIo, e.what());
  }
  report.outcome = Outcome::kFailed;
  return report;
}

// --resume: the frames complete in `dir`, which must hold this scene's run (the same resolved scene,
// every key alike).
Result<int64_t> ResumedFrames(const fs::path& dir, const std::string& resolved, const Model& model) {
  const fs::path file = dir / "scene.resolved.toml";
  if (!fs::is_regular_file(file)) {
    return Result<int64_t>::Fail("--resume: " + dir.string() + "/ holds no earlier run (no scene.resolved.toml)");
  }
  if (ReadFileText(file) != resolved) {
    return Result<int64_t>::Fail("--resume: " + dir.string() +
                                 "/ holds a run of a different scene or settings (scene.resolved.toml differs); run "
                                 "without --resume");
  }
  return Result<int64_t>::Of(CompleteFrames(dir / "frames", model.FrameCount()));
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

// What a run writes, and where.
struct RunPlan {
  const ParsedScene& scene;
  const Model& model;
  const std::string& scene_path;
  const RunRequest& request;
  fs::path dir;
  FrameRange range;
  int64_t resumed_frames = 0;
  std::string resolved;  // the resolved scene

  bool stream() const { return request.frame_stream != nullptr; }
  // all of the run's frames into the folder: what a contact sheet, a review page and --resume need
  bool whole(const FramePipeline* frames) const { return frames && !request.frames && !stream(); }
};

// The summary's status and message for how the run ended, and the outcome it gives.
Outcome SettleStatus(const RunPlan& p, const RunResult& run, const RunOutputs& outputs, bool resumable,
                     SummaryInfo& info, int& signal) {
  Outcome outcome = Outcome::kComplete;
  const std::string when = std::to_string(info.valid_frames) + " frames, at t = " + FormatNumber(info.valid_until_s) + " s";
  switch (run.status) {
    case RunResult::Status::kComplete:
      break;
    case RunResult::Status::kStopped:
      info.status = "interrupted";
      outcome = Outcome::kInterrupted;
      if (outputs.stop_reason() == StopReason::kSignal) {
        signal = p.request.stop_signal ? p.request.stop_signal->load() : SIGINT;
        info.message = std::string("interrupted by ") + (signal == SIGTERM ? "SIGTERM" : "SIGINT") + " after " + when +
                       (resumable ? "; --resume continues" : "");
      } else if (!run.error.empty()) {  // the controller stopped it (Ctrl-C in Python)
        info.message = run.error + " after " + when;
      } else if (outputs.stop_reason() == StopReason::kStreamClosed) {
        info.message = "the frame stream (standard output) was closed after " + when;
        outcome = Outcome::kIo;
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
      if (run.status == RunResult::Status::kNonFinite) info.valid_until_s = p.model.TimeOf(std::max<int64_t>(0, run.ticks_done - 1));
      outcome = Outcome::kFailed;
      break;
  }
  if (outcome == Outcome::kComplete && p.model.require_no_zone_violation && info.zone_violated) {
    info.message = "the zone was violated (run.require_no_zone_violation = true)";
    outcome = Outcome::kFailed;
  }
  return outcome;
}

// The frame pipeline of a rendered run, with a resumed run's earlier frames on its contact sheet
// (null with --no-render; std::runtime_error when no GL context can be made).
std::unique_ptr<FramePipeline> StartFrames(const RunPlan& p) {
  if (!p.request.render) return nullptr;
  if (!p.stream()) PrepareOutputDir(p.dir / "frames");
  // a --frames run writes no contact sheet: it is not the whole run
  const int64_t sheet = !p.request.frames && !p.stream() ? p.model.FrameCount() : 0;
  auto frames = std::make_unique<FramePipeline>(p.scene.spec.view, p.dir / "frames", JobsOrCores(p.request.jobs), sheet,
                                                p.request.frame_stream);
  AddResumedFramesToSheet(*frames, p.model, p.dir, p.resumed_frames);
  return frames;
}

// The first output that could not be written; the run's outputs stay valid up to it.
class FirstIoError {
 public:
  template <class Write>
  void Attempt(const Write& write) {
    try {
      write();
    } catch (const IoError& e) {
      Set(e.what());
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

// The telemetry, orbit messages and family files of a finished run; the first that failed in `io`.
void WriteRunFiles(const RunPlan& p, RunOutputs& outputs, AtomicFile& telemetry, const OemRecorder* oem,
                   FirstIoError& io) {
  // every row written is valid, also of a run that stopped early
  if (outputs.stop_reason() != StopReason::kTelemetry) io.Attempt([&] { telemetry.Commit(); });
  if (!oem) return;
  const Epoch epoch = ParseEpoch(p.scene.spec.atmosphere.epoch).value_or(Epoch{});  // checked by CompileScene
  const std::string created = OemNow();
  for (int i = 0; i < 2; ++i) {
    io.Attempt([&] { WriteFileAtomic(p.dir / ("sat" + std::to_string(i + 1) + ".oem"), oem->Message(i, epoch, created)); });
  }
}

// The review page of the run just written (from its files, as `aeroform review DIR` would) and its
// video; a failure of either makes the report's outcome kIo, and a run that failed keeps its own.
// Whether the page was written.
bool WritePageAndVideo(const RunPlan& p, bool whole, Report& report) {
  // (a run that takes no steps, run.simulate = false, has no telemetry to review)
  bool review = whole && p.scene.spec.run.review_page && p.scene.spec.run.simulate && report.outcome != Outcome::kIo;
  if (review) {
    try {
      const fs::path folders[] = {p.dir};
      review::WriteReviewPage(folders, p.dir / "review.html");
    } catch (const std::runtime_error& e) {
      review = false;
      if (report.outcome == Outcome::kComplete) report.Fail(Outcome::kIo, std::string("review page: ") + e.what());
    }
  }
  if (!p.request.video.empty() && report.outcome == Outcome::kComplete) {
    try {
      EncodeVideo(p.dir / "frames", p.request.video, p.scene.spec.view.video_fps);
      report.video = p.request.video.string();
    } catch (const IoError& e) {
      report.Fail(Outcome::kIo, std::string("--video: ") + e.what());
    }
  }
  return review;
}

// The report of a run that flew, with what the program says of it (its steps, time and wall time).
Report FlownReport(const Model& model, const RunResult& run, double wall_s) {
  Report report;
  report.flew = true;
  report.name = model.name;
  report.steps = run.ticks_done;
  report.simulated_s = model.TimeOf(run.ticks_done);
  report.wall_s = wall_s;
  return report;
}

// The summary's message, when the run (or its outputs) did not end well, as the report's last
// diagnostic; a run stopped by the caller (signal 0) says nothing.
void AddSummaryMessage(Outcome settled, const SummaryInfo& info, Report& report) {
  if (settled != Outcome::kComplete && !(settled == Outcome::kInterrupted && report.signal == 0) && !info.message.empty()) {
    report.diagnostics.push_back(Problem(info.message));
  }
}

// The run's outputs after the loop: telemetry, orbit messages, charts, the contact sheet, the
// summary, the review page and the video.
Report FinishRun(const RunPlan& p, FramePipeline* frames, RunOutputs& outputs, AtomicFile& telemetry,
                 const OemRecorder* oem, const RunResult& run, double wall_s, FirstIoError& io) {
  const Model& model = p.model;
  SummaryInfo info = InfoOf(p, frames, outputs, run, wall_s);
  WriteRunFiles(p, outputs, telemetry, oem, io);
  Report report = FlownReport(model, run, wall_s);
  report.dir = p.dir;
  const bool whole = p.whole(frames);
  report.outcome = SettleStatus(p, run, outputs, whole, info, report.signal);
  const bool complete = run.status == RunResult::Status::kComplete && io.error().empty();
  if (complete) WriteFamilyExtras(p, outputs, frames != nullptr, io);
  if (whole) {
    RemoveStaleFrames(p.dir / "frames", model.FrameCount());
    if (complete) io.Attempt([&] { frames->WriteContactSheet(p.dir); });
  }
  if (!io.error().empty()) {
    // a fault of the outputs: say how far they are valid (frames in order; the telemetry, if written)
    info.status = "failed";
    info.message = io.error();
    if (whole && info.valid_frames < model.FrameCount()) {
      info.valid_until_s = std::min(info.valid_until_s,
                                    info.valid_frames > 0 ? model.TimeOf((info.valid_frames - 1) * model.frame_interval_steps) : 0.0);
    }
    report.outcome = Outcome::kIo;
  }
  report.summary_json = SummaryJson(model, run, info);
  WriteFileAtomic(p.dir / "summary.json", report.summary_json);  // if even this fails: kIo, at the top
  report.frames = info.valid_frames;
  const Outcome settled = report.outcome;
  const bool review = WritePageAndVideo(p, whole, report);
  if (frames && !p.stream()) report.written.push_back("frames/");
  if (whole && complete) report.written.push_back("contact_sheet.png");
  if (review) report.written.push_back("review.html");
  for (const char* file : {"telemetry.csv", "summary.json", "scene.resolved.toml"}) report.written.push_back(file);
  if (oem) report.written.insert(report.written.end(), {"sat1.oem", "sat2.oem"});
  AddSummaryMessage(settled, info, report);
  return report;
}

// The loop, with telemetry streamed into a file that appears only when complete, then its outputs.
Report FlyAndWrite(const RunPlan& p) {
  PrepareOutputDir(p.dir);
  WriteFileAtomic(p.dir / "scene.resolved.toml", p.resolved);
  std::unique_ptr<FramePipeline> frames;
  try {
    frames = StartFrames(p);
  } catch (const IoError&) {
    throw;
  } catch (const std::runtime_error& e) {
    return Report().Fail(Outcome::kFailed, std::string("cannot render: ") + e.what());
  }
  AtomicFile telemetry(p.dir / "telemetry.csv");
  std::unique_ptr<OemRecorder> oem;
  if (p.request.oem || p.scene.spec.run.write_oem) oem = std::make_unique<OemRecorder>(p.model);
  ObserverList also({p.request.tee, oem.get()});
  RunOutputs outputs(p.model, &telemetry.stream(), frames.get(), p.range, p.request.progress, p.request.realtime_speed,
                     p.request.stop_signal, &also);
  const auto start = std::chrono::steady_clock::now();
  const RunResult run = Run(p.model, outputs, p.request.render);
  FirstIoError io;
  if (frames) io.Attempt([&] { frames->Finish(); });
  if (outputs.stop_reason() == StopReason::kFrameWrite) io.Set(outputs.frame_failure().Message());
  if (outputs.stop_reason() == StopReason::kTelemetry) {
    io.Set("cannot write '" + (p.dir / "telemetry.csv").string() + "'" +
           (outputs.telemetry_errno() != 0 ? std::string(": ") + std::strerror(outputs.telemetry_errno()) : ""));
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return FinishRun(p, frames.get(), outputs, telemetry, oem.get(), run, wall_s, io);
}

// A compiled run scene into `dir`, after its request was checked.
Report FlyCompiled(const ParsedScene& parsed, const Model& compiled, const std::string& scene_path,
                   const RunRequest& request, const fs::path& dir) {
  RunPlan plan{parsed, compiled, scene_path, request, dir};
  auto range = CheckFrameRange(request.frames, compiled.FrameCount());
  if (!range.ok()) return Report().Reject(range.diagnostics);
  plan.range = *range.value;
  plan.resolved = ResolvedToml(parsed.spec);
  if (request.resume) {
    auto resumed = ResumedFrames(dir, plan.resolved, compiled);
    if (!resumed.ok()) return Report().Reject(resumed.diagnostics);
    plan.resumed_frames = plan.range.first = *resumed.value;
  }
  try {
    return FlyAndWrite(plan);
  } catch (const IoError& e) {
    return Report().Fail(Outcome::kIo, e.what());
  }
}

// `run STUDY --point J`: the study's point J (a Monte Carlo sample) flown alone as a run of its base
// with the point's settings, frames and all, so that it can be reviewed (docs/manual.md, "Review pages").
Report RunStudyPoint(const ParsedScene& study, const std::string& study_path, RunRequest request) {
  const auto plan = CompileStudy(study);
  if (!plan.ok()) return Report().Reject(plan.diagnostics);
  const StudyPlan& p = *plan.value;
  const auto points = static_cast<int64_t>(p.values.size());
  const int64_t j = *request.point;
  if (j >= points) {
    return Report().Fail(Outcome::kBadInput, "--point: " + study_path + " has " + std::to_string(points) + " points (0 to " +
                                                 std::to_string(points - 1) + "), got " + std::to_string(j));
  }
  // the base read once: as it is, to tell a study, then with the point's values
  const auto base = LoadSceneDocument(p.base_file, p.set);
  if (!base.ok()) return Report().Reject(base.diagnostics);
  if (const auto as_is = ReadScene(*base.value); as_is.ok() && as_is.value->spec.kind == "study") {
    return Report().Fail(Outcome::kBadInput, "--point: the points of " + study_path + " are studies (its base " +
                                                 p.base_file + " is one); run that study with the point's settings (" +
                                                 p.PointText(j) + ")");
  }
  const std::string point = "point_" + std::to_string(j);
  if (request.out_dir.empty()) request.out_dir = DefaultOutputDir(study_path) / point;
  auto parsed = ReadScene(*base.value, p.SettingsOf(static_cast<size_t>(j)));
  if (!parsed.ok()) return Report().Reject(parsed.diagnostics);
  parsed.value->spec.name = study.spec.name + "_" + point;
  request.point.reset();
  return RunParsed(*parsed.value, p.base_file, request);
}

// The options that are for runs only, given to a study.
Report CheckStudyRequest(const RunRequest& r) {
  for (const auto& [given, what] : {std::pair{r.frames.has_value(), "--frames"}, std::pair{r.frame_stream != nullptr, "-o -"},
                                    std::pair{r.realtime_speed > 0.0, "--realtime"}, std::pair{!r.video.empty(), "--video"},
                                    std::pair{r.resume, "--resume"}}) {
    if (given) return Report().Fail(Outcome::kBadInput, std::string(what) + " is for runs; a study renders chart.png only");
  }
  return Report();
}

fs::path OutputDir(const std::string& scene_path, const RunRequest& request) {
  return request.out_dir.empty() ? DefaultOutputDir(scene_path) : request.out_dir;
}

}  // namespace

fs::path DefaultOutputDir(const std::string& scene_path) { return fs::path("out") / fs::path(scene_path).stem(); }

int JobsOrCores(int jobs) {
  return jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

Report RunFile(const std::string& scene_path, const std::vector<std::string>& overrides, const RunRequest& request) {
  const auto parsed = LoadScene(scene_path, overrides);
  if (!parsed.ok()) return Report().Reject(parsed.diagnostics);
  return RunParsed(*parsed.value, scene_path, request);
}

Report RunParsed(const ParsedScene& parsed, const std::string& scene_path, const RunRequest& request) {
  const bool study = parsed.spec.kind == "study";
  if (study && request.point) return RunStudyPoint(parsed, scene_path, request);
  if (request.point) return Report().Fail(Outcome::kBadInput, "--point is for studies; " + scene_path + " is a run");
  if (study) {
    if (Report checked = CheckStudyRequest(request); !checked.ok()) return checked;
    return RunStudyScene(parsed, scene_path, request);
  }
  if (Report checked = CheckRunRequest(request); !checked.ok()) return checked;
  const fs::path dir = OutputDir(scene_path, request);
  auto compiled_or = CompileScene(parsed, {.external_law = static_cast<bool>(request.external_law)});
  if (!compiled_or.ok()) {
    if (!OnlySolverFailures(compiled_or.diagnostics)) return Report().Reject(compiled_or.diagnostics);
    return WriteSolverFailure(parsed, scene_path, dir, compiled_or.diagnostics);
  }
  const std::shared_ptr<const Model> compiled =
      request.external_law ? BindExternalLaw(**compiled_or.value, request.external_law) : *compiled_or.value;
  return FlyCompiled(parsed, *compiled, scene_path, request, dir);
}

Report RunInMemory(const ParsedScene& parsed, const Model& compiled, const std::string& scene_path, RunObserver* tee) {
  RunRequest request;
  request.render = false;
  RunPlan plan{parsed, compiled, scene_path, request, {}};
  plan.range = {0, compiled.FrameCount()};
  RunOutputs outputs(compiled, nullptr, nullptr, plan.range, {}, 0.0, nullptr, tee);
  const auto start = std::chrono::steady_clock::now();
  const RunResult run = Run(compiled, outputs, false);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  SummaryInfo info = InfoOf(plan, nullptr, outputs, run, wall_s);
  Report report = FlownReport(compiled, run, wall_s);
  report.outcome = SettleStatus(plan, run, outputs, false, info, report.signal);
  report.summary_json = SummaryJson(compiled, run, info);
  AddSummaryMessage(report.outcome, info, report);
  return report;
}

Report RunCompiled(const ParsedScene& parsed, const Model& compiled, const std::string& scene_path,
                   const RunRequest& request) {
  if (Report checked = CheckRunRequest(request); !checked.ok()) return checked;
  return FlyCompiled(parsed, compiled, scene_path, request, OutputDir(scene_path, request));
}

}  // namespace aeroform::run
