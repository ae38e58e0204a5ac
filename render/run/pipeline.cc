#include "render/run/pipeline.h"

#include <cerrno>
#include <cstdio>
#include <thread>
#include <stdexcept>

#include "engine/io/files.h"

namespace aeroform::run {

FramePipeline::FramePipeline(const ViewSpec& view, const std::filesystem::path& frames_dir,
                             int encoder_threads, int64_t contact_sheet_frames, std::FILE* stream)
    : view_(view), stream_(stream) {
  if (!stream_) {
    sink_.emplace(frames_dir, encoder_threads, image::PngOptions{static_cast<int>(view.png_compression_level), false});
  }
  if (contact_sheet_frames > 0) {
    sheet_.emplace(contact_sheet_frames, static_cast<int>(view.width_px), static_cast<int>(view.height_px));
  }
}

void FramePipeline::WriteContactSheet(const std::filesystem::path& dir) {
  if (!sheet_) return;
  WriteFileAtomic(dir / "contact_sheet.png",
                  image::EncodePng(sheet_->Compose(view_.atlas()), image::PngOptions{6, true}));
}

Status FramePipeline::OnFrame(const Snapshot& s, const FrameRange& range) {
  view_.Observe(s);
  if (s.frame < range.first || s.frame >= range.last) return {};
  const auto start = std::chrono::steady_clock::now();
  const auto draw = [&](auto& frame) {
    view_.Draw(s, frame);
    if (sheet_ && sheet_->Wants(s.frame)) sheet_->Add(s.frame, s.t_s, s.t_orbits, frame);
    render_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  if (sink_) {
    // read back as RGBA, the fastest, and made RGB on an encoder thread
    image::Rgba8 frame;
    frame.pixels = sink_->TakeBuffer();
    draw(frame);
    try {
      sink_->Submit(s.frame, std::move(frame));
    } catch (const IoError& e) {  // an earlier frame failed: stop the run there
      return Status::Fail(e.what());
    }
    return {};
  }
  image::Rgb8 frame;
  draw(frame);
  // binary PPM: a header, then the rows top to bottom as RGB bytes
  const std::string header = "P6\n" + std::to_string(frame.width) + " " + std::to_string(frame.height) + "\n255\n";
  const bool ok = std::fwrite(header.data(), 1, header.size(), stream_) == header.size() &&
                  std::fwrite(frame.pixels.data(), 1, frame.pixels.size(), stream_) == frame.pixels.size() &&
                  std::fflush(stream_) == 0;
  if (!ok) return Status::Fail("the frame stream was closed");
  ++streamed_;
  return {};
}

RunOutputs::RunOutputs(const Model& model, std::ostream* telemetry, FramePipeline* frames,
                       FrameRange range, std::function<void(const FrameProgress&)> progress, double realtime_speed,
                       const std::atomic<int>* stop, RunObserver* tee)
    : telemetry_(model, telemetry), sample_every_(model.frame_interval_steps), frames_(frames), range_(range),
      progress_(std::move(progress)),
      step_s_(model.step_s), realtime_speed_(realtime_speed), stop_requested_(stop), tee_(tee), start_(std::chrono::steady_clock::now()), last_print_(start_) {}

bool RunOutputs::OnStep(const StepRecord& record) {
  if (record.tick % sample_every_ == 0) {
    demanded_.push_back(record.u_dem);
    realised_.push_back(record.u);
  }
  if (!telemetry_.OnStep(record)) {
    stop_ = StopReason::kTelemetry;
    return false;
  }
  if (tee_ && !tee_->OnStep(record)) return false;
  if (realtime_speed_ > 0.0) {
    // the step ends at simulated t + Δt, due at start + (t + Δt) / speed on the wall clock
    const auto due = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                  std::chrono::duration<double>((record.t_s + step_s_) / realtime_speed_));
    std::this_thread::sleep_until(due);
  }
  if (frames_ == nullptr && stop_requested_ && *stop_requested_ != 0) {  // unrendered: stop after this step
    stop_ = StopReason::kSignal;
    return false;
  }
  return true;
}

bool RunOutputs::OnFrame(const Snapshot& s) {
  if (tee_ && !tee_->OnFrame(s)) return false;
  if (frames_ == nullptr) return true;
  if (Status drawn = frames_->OnFrame(s, range_); !drawn.ok()) {
    stop_ = frames_->streaming() ? StopReason::kStreamClosed : StopReason::kFrameWrite;
    frame_failure_ = std::move(drawn);
    return false;
  }
  const auto now = std::chrono::steady_clock::now();
  const bool last = s.frame + 1 >= range_.last;
  const bool stop = stop_requested_ && *stop_requested_ != 0;  // a signal: this frame is done, stop here
  if (progress_ && s.frame >= range_.first && (now - last_print_ > std::chrono::milliseconds(250) || last || stop)) {
    last_print_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double done = static_cast<double>(s.frame - range_.first + 1);
    const double total = static_cast<double>(range_.last - range_.first);
    const double rate = elapsed > 0 ? done / elapsed : 0.0;
    progress_({s.frame + 1, range_.last, rate, rate > 0 ? (total - done) / rate : 0.0, last || stop});
  }
  if (stop) {
    stop_ = StopReason::kSignal;
    return false;
  }
  return true;
}

}  // namespace aeroform::run
