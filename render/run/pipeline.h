#pragma once
// The run's outputs as one observer: telemetry rows and, when rendering, the frame pipeline
// (snapshot → dashboard → GL → RGB → encoder threads → PNG files in order).
#include <atomic>
#include <chrono>
#include <cstdio>
#include <functional>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "engine/core/sim.h"
#include "engine/output/telemetry.h"
#include "engine/scene/spec.h"
#include "render/frames/contact_sheet.h"
#include "render/frames/frame_sink.h"
#include "render/offscreen/offscreen.h"
#include "render/run/report.h"

namespace aeroform::run {

/// Which frames to draw: [first, last) of the run's frames.
struct FrameRange {
  int64_t first = 0;
  int64_t last = 0;
};

/// Sets up GL, fonts and the encoder; throws std::runtime_error (no GL, no fonts) or IoError.
class FramePipeline {
 public:
  /// With `contact_sheet_frames` > 0 (a full run of that many frames), thumbnails are kept for
  /// contact_sheet.png. With a `stream`, frames go there as binary PPM (P6) instead of PNG files.
  FramePipeline(const ViewSpec& view, const std::filesystem::path& frames_dir, int encoder_threads,
                int64_t contact_sheet_frames, std::FILE* stream = nullptr);

  /// Adds the snapshot to the history and, if it is in `range`, draws and queues it. Fails when
  /// a frame could not be encoded or written, or the stream's reader went away.
  Status OnFrame(const Snapshot& snapshot, const FrameRange& range);
  /// Whether the frames go to a stream (whose failure is its reader gone) rather than PNG files.
  bool streaming() const { return stream_ != nullptr; }
  /// Waits for every frame to be written; throws IoError.
  void Finish() {
    if (sink_) sink_->Finish();
  }
  /// Writes contact_sheet.png into `dir` (if the run keeps one); throws IoError.
  void WriteContactSheet(const std::filesystem::path& dir);
  /// Whether the contact sheet wants frame `index`, and giving it one rendered earlier (--resume).
  bool SheetWants(int64_t index) const { return sheet_ && sheet_->Wants(index); }
  void AddToSheet(int64_t index, double t_s, double t_orbits, const image::Rgb8& frame) {
    sheet_->Add(index, t_s, t_orbits, frame);
  }

  int64_t written() const { return sink_ ? sink_->written() : streamed_; }
  const gl::Context& context() const { return view_.context(); }
  double render_seconds() const { return render_s_; }
  double encode_seconds() const { return sink_ ? sink_->encode_seconds() : 0.0; }

 private:
  offscreen::DashboardRenderer view_;
  std::optional<frames::FrameSink> sink_;  // PNG files, or
  std::FILE* stream_ = nullptr;            // PPM to a pipe
  int64_t streamed_ = 0;
  std::optional<frames::ContactSheet> sheet_;
  double render_s_ = 0.0;
};

/// Why the outputs stopped a run early.
enum class StopReason { kNone, kTelemetry, kFrameWrite, kStreamClosed, kSignal };

/// Telemetry, frames, a progress line, and pacing to the wall clock.
class RunOutputs final : public RunObserver {
 public:
  /// `progress` hears how far the frames are. `realtime_speed` > 0 paces simulated time to the
  /// wall clock, that many times faster. When `stop` turns non-zero (a signal's number), the run
  /// stops after the current frame (or step, unrendered).
  RunOutputs(const Model& model, std::ostream* telemetry, FramePipeline* frames, FrameRange range,
             std::function<void(const FrameProgress&)> progress, double realtime_speed = 0.0,
             const std::atomic<int>* stop = nullptr, RunObserver* tee = nullptr);
  bool OnStep(const StepRecord& record) override;
  void OnEnd(const State& state) override {
    telemetry_.OnEnd(state);  // the last rows are written here
    if (telemetry_.write_failed() && stop_ == StopReason::kNone) stop_ = StopReason::kTelemetry;
    if (tee_) tee_->OnEnd(state);
  }
  bool OnFrame(const Snapshot& snapshot) override;

  const TelemetryRecorder& telemetry() const { return telemetry_; }
  /// The demanded and realised control (model units) every frame interval, for review charts.
  const std::vector<Eigen::Vector3d>& demanded() const { return demanded_; }
  const std::vector<Eigen::Vector3d>& realised() const { return realised_; }
  StopReason stop_reason() const { return stop_; }
  /// errno of the telemetry write that failed (StopReason::kTelemetry).
  int telemetry_errno() const { return telemetry_.write_errno(); }
  /// Why the frames stopped the run (StopReason::kFrameWrite).
  const Status& frame_failure() const { return frame_failure_; }

 private:
  TelemetryRecorder telemetry_;
  int64_t sample_every_ = 1;
  std::vector<Eigen::Vector3d> demanded_, realised_;
  FramePipeline* frames_;
  FrameRange range_;
  std::function<void(const FrameProgress&)> progress_;
  double step_s_;
  double realtime_speed_;
  const std::atomic<int>* stop_requested_;
  RunObserver* tee_;  // sees what the outputs see (the Python module), or null
  StopReason stop_ = StopReason::kNone;
  Status frame_failure_;
  std::chrono::steady_clock::time_point start_, last_print_;
};

}  // namespace aeroform::run
