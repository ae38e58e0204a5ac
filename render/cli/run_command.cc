#include "render/cli/run_command.h"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>

#include "render/cli/common.h"
#include "render/run/run.h"
#include "render/run/study.h"

namespace aeroform::cli {
namespace {

// SIGINT and SIGTERM ask the run to stop after the current frame; a second one kills.
std::atomic<int> g_stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "set from a signal handler");

extern "C" void OnStopSignal(int signal) { g_stop_signal = signal; }

void InstallStopHandlers() {
  struct sigaction action {};
  action.sa_handler = OnStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;  // the default action comes back for the second signal
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

// The progress line on a terminal: frame, rate and time left, rewritten in place.
void PrintProgress(const run::FrameProgress& p) {
  std::fprintf(stderr, "\raeroform: frame %lld/%lld  %.0f frames/s  ETA %.0f s   ", static_cast<long long>(p.frame),
               static_cast<long long>(p.last_frame), p.frames_per_s, p.eta_s);
  if (p.done) std::fputc('\n', stderr);
}

// The request of the command line's options, or the message of the first that is malformed.
std::optional<std::string> RequestOf(const RunOptions& o, run::RunRequest& r) {
  const bool stream = o.out_dir == "-";
  if (!stream) r.out_dir = o.out_dir;
  if (stream) r.frame_stream = stdout;
  r.render = o.render;
  r.jobs = o.jobs;
  r.video = o.video;
  r.resume = o.resume;
  r.oem = o.oem;
  if (o.point >= 0) r.point = o.point;
  if (!o.frames.empty()) {
    r.frames = ParseWholePair(o.frames, ':', 11);
    if (!r.frames) return "--frames " + o.frames + ": expected A:B, e.g. --frames 0:100";
  }
  if (!o.shard.empty()) {  // its syntax here; 0 <= I < N where a study takes it (render/run/study.cc)
    const auto pair = ParseWholePair(o.shard, '/', 9);
    if (!pair) return "--shard " + o.shard + ": expected I/N with 0 <= I < N, e.g. --shard 0/4";
    r.shard = StudyShard{static_cast<size_t>(pair->first), static_cast<size_t>(pair->second)};
  }
  if (!o.realtime.empty()) {
    char* end = nullptr;
    r.realtime_speed = std::strtod(o.realtime.c_str(), &end);
    if (end == o.realtime.c_str() || *end != '\0' || !(r.realtime_speed > 0.0) || !std::isfinite(r.realtime_speed)) {
      return "--realtime=" + o.realtime + ": expected a speed > 0 (simulated seconds per second), e.g. --realtime=60";
    }
  }
  return std::nullopt;
}

std::string Listed(const std::vector<std::string>& files) {
  std::string text;
  for (const std::string& f : files) text += (text.empty() ? "" : " ") + f;
  return text;
}

// What a finished run or study says when not quiet (with -o -, on standard error: standard output
// carries the frames).
void PrintResults(const run::Report& r, const run::RunRequest& request) {
  std::ostream& say = request.frame_stream ? std::cerr : std::cout;
  if (r.merged_shards > 0) {
    say << "aeroform: merged " << r.merged_shards << " shards, " << r.points << " points of " << r.name << "\n";
  } else if (r.study) {
    const std::string shard =
        request.shard ? " (shard " + std::to_string(request.shard->index) + "/" + std::to_string(request.shard->count) + ")" : "";
    say << "aeroform: " << r.name << ": " << r.points << " points of " << r.parameter << shard << " in " << r.wall_s
        << " s (" << r.jobs << " jobs)\n";
  } else {
    say << "aeroform: " << r.name << ": " << r.steps << " steps (" << r.simulated_s << " s), " << r.frames
        << " frames in " << r.wall_s << " s\n";
  }
  say << "results in " << r.dir.string() << "/: " << Listed(r.written) << "\n";
  if (!r.video.empty()) say << "video: " << r.video << "\n";
}

}  // namespace

int RunScene(const std::string& scene_path, const std::vector<std::string>& overrides, const RunOptions& options) {
  const std::optional<ParsedScene> parsed = Parse(scene_path, overrides);
  if (!parsed) return kExitBadInput;
  run::RunRequest request;
  if (const std::optional<std::string> bad = RequestOf(options, request)) {
    std::cerr << "aeroform: " << *bad << "\n";
    return kExitBadInput;
  }
  if (parsed->spec.kind != "study" || request.point) {  // a run (a study's points end at a signal)
    if (request.frame_stream) std::signal(SIGPIPE, SIG_IGN);  // a closed viewer is a failed write, not a kill
    InstallStopHandlers();
    request.stop_signal = &g_stop_signal;
  }
  if (!options.quiet && isatty(STDERR_FILENO)) request.progress = PrintProgress;
  const run::Report report = run::RunParsed(*parsed, scene_path, request);
  if (!options.quiet && report.flew) PrintResults(report, request);
  PrintDiagnostics(report, "aeroform");
  return ExitCodeOf(report);
}

int MergeStudy(const std::vector<std::string>& inputs, const std::string& out_dir, bool render, bool quiet) {
  const run::Report report = run::MergeStudy(inputs, out_dir, render);
  if (!quiet && report.flew) PrintResults(report, {});
  PrintDiagnostics(report, "aeroform merge");
  return ExitCodeOf(report);
}

}  // namespace aeroform::cli
