#pragma once
// PNG sequences: frames are encoded on worker threads while the next one renders, and written
// (atomically, temp + rename) strictly in order, so the folder always holds frames first..k.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string_view>
#include <thread>
#include <vector>

#include "render/image/image.h"

namespace aeroform::frames {

/// The file name of frame `index`: frame_000000.png.
std::string FrameFileName(int64_t index);

/// The index of a frame file's name (frame_ + six or more digits + .png, saturating at INT64_MAX
/// for more digits than fit), or nothing for any other name.
std::optional<int64_t> FrameIndexOf(std::string_view file_name);

/// Encodes and writes frames into a folder.
class FrameSink {
 public:
  /// Writes into `dir` (which must exist) with `threads` encoder threads (at least 1).
  FrameSink(std::filesystem::path dir, int threads, image::PngOptions png);
  /// Finishes what was submitted, ignoring errors (call Finish to see them).
  ~FrameSink();

  /// Queues frame `index` (indices increase by one from the first); blocks while the queue is full.
  /// Throws aeroform::IoError if an earlier frame could not be written.
  void Submit(int64_t index, image::Rgba8 frame);
  /// Waits until every submitted frame is written; throws aeroform::IoError on the first failure.
  void Finish();

  /// A pixel buffer to fill for the next frame: one the encoders are done with, if any, so that
  /// frames reuse memory instead of faulting in new pages.
  std::vector<uint8_t> TakeBuffer();

  /// Frames written so far (contiguous from the first index).
  int64_t written() const;
  /// Seconds of CPU spent encoding, summed over the threads.
  double encode_seconds() const;

 private:
  void Work();
  void ThrowIfFailed();
  // Frame `index` will not be written, for `why`: nor will any after it (the lock is held).
  void FailAt(int64_t index, std::exception_ptr why);

  std::filesystem::path dir_;
  image::PngOptions png_;
  mutable std::mutex mutex_;
  std::condition_variable work_ready_, space_ready_, done_;
  std::deque<std::pair<int64_t, image::Rgba8>> queue_;
  std::map<int64_t, std::vector<uint8_t>> encoded_;  // waiting for their turn to be written
  std::vector<std::vector<uint8_t>> spare_pixels_;   // buffers the encoders are done with
  size_t capacity_;
  int64_t next_to_write_ = -1;
  int64_t written_ = 0;
  int64_t in_flight_ = 0;
  double encode_seconds_ = 0.0;
  bool stopping_ = false;
  std::exception_ptr failure_;
  int64_t fail_at_ = INT64_MAX;  // the first frame that will not be written; those before it still are
  std::vector<std::thread> threads_;
};

}  // namespace aeroform::frames
