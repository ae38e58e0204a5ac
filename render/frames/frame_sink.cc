#include "render/frames/frame_sink.h"

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <stdexcept>

#include "engine/io/files.h"

namespace aeroform::frames {

std::string FrameFileName(int64_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06lld.png", static_cast<long long>(index));
  return name;
}

std::optional<int64_t> FrameIndexOf(std::string_view file_name) {
  constexpr std::string_view head = "frame_", tail = ".png";
  if (file_name.size() < head.size() + 6 + tail.size() || !file_name.starts_with(head) || !file_name.ends_with(tail)) {
    return std::nullopt;
  }
  const std::string_view digits = file_name.substr(head.size(), file_name.size() - head.size() - tail.size());
  int64_t index = 0;
  for (const char c : digits) {
    if (c < '0' || c > '9') return std::nullopt;
    const int d = c - '0';
    index = index > (INT64_MAX - d) / 10 ? INT64_MAX : index * 10 + d;
  }
  return index;
}

FrameSink::FrameSink(std::filesystem::path dir, int threads, image::PngOptions png)
    : dir_(std::move(dir)), png_(png), capacity_(2 * static_cast<size_t>(std::max(1, threads))) {
  for (int i = 0; i < std::max(1, threads); ++i) threads_.emplace_back([this] { Work(); });
}

FrameSink::~FrameSink() {
  try {
    Finish();
  } catch (...) {
  }
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  work_ready_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void FrameSink::ThrowIfFailed() {
  if (failure_) std::rethrow_exception(failure_);
}

void FrameSink::Submit(int64_t index, image::Rgba8 frame) {
  std::unique_lock lock(mutex_);
  space_ready_.wait(lock, [&] { return queue_.size() < capacity_ || failure_; });
  ThrowIfFailed();
  if (next_to_write_ < 0) next_to_write_ = index;
  queue_.emplace_back(index, std::move(frame));
  ++in_flight_;
  work_ready_.notify_one();
}

void FrameSink::Finish() {
  // the frames before a failed one are still written
  std::unique_lock lock(mutex_);
  done_.wait(lock, [&] { return in_flight_ == 0; });
  ThrowIfFailed();
}

void FrameSink::FailAt(int64_t index, std::exception_ptr why) {
  if (index >= fail_at_) return;
  fail_at_ = index;
  failure_ = std::move(why);
  // queued and encoded frames after it will not be written
  const auto before = queue_.size();
  std::erase_if(queue_, [&](const auto& job) { return job.first > fail_at_; });
  in_flight_ -= static_cast<int64_t>(before - queue_.size());
  encoded_.erase(encoded_.upper_bound(fail_at_), encoded_.end());
  space_ready_.notify_all();
}

std::vector<uint8_t> FrameSink::TakeBuffer() {
  std::lock_guard lock(mutex_);
  if (spare_pixels_.empty()) return {};
  std::vector<uint8_t> b = std::move(spare_pixels_.back());
  spare_pixels_.pop_back();
  return b;
}

int64_t FrameSink::written() const {
  std::lock_guard lock(mutex_);
  return written_;
}

double FrameSink::encode_seconds() const {
  std::lock_guard lock(mutex_);
  return encode_seconds_;
}

void FrameSink::Work() {
  for (;;) {
    std::pair<int64_t, image::Rgba8> job;
    {
      std::unique_lock lock(mutex_);
      work_ready_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;
      job = std::move(queue_.front());
      queue_.pop_front();
    }
    space_ready_.notify_one();

    // encode outside the lock, on this thread's CPU time
    const auto start = std::chrono::steady_clock::now();
    std::vector<uint8_t> bytes;
    std::exception_ptr error;
    try {
      bytes = image::EncodePng(job.second, png_);
    } catch (const std::exception& e) {
      error = std::make_exception_ptr(IoError("cannot encode frame " + std::to_string(job.first) +
                                              ": " + e.what()));
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::unique_lock lock(mutex_);
    if (spare_pixels_.size() < capacity_) spare_pixels_.push_back(std::move(job.second.pixels));
    encode_seconds_ += seconds;
    if (error) {
      FailAt(job.first, error);
    } else if (job.first < fail_at_) {
      encoded_.emplace(job.first, std::move(bytes));
    }
    // write whatever is next in order; the lock keeps writes sequential
    while (!encoded_.empty() && encoded_.begin()->first == next_to_write_ && next_to_write_ < fail_at_) {
      auto node = encoded_.extract(encoded_.begin());
      try {
        WriteFileAtomic(dir_ / FrameFileName(node.key()), node.mapped());
        ++written_;
        ++next_to_write_;
      } catch (const IoError&) {
        FailAt(node.key(), std::current_exception());
      }
    }
    --in_flight_;
    done_.notify_all();
  }
}

}  // namespace aeroform::frames
