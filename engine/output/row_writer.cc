#include "engine/output/row_writer.h"

#include <algorithm>
#include <cerrno>

#include "engine/output/telemetry.h"

namespace aeroform {

RowWriter::RowWriter(std::ostream& out, size_t columns) : out_(out), columns_(columns) {
  filling_.reserve(kRowsPerBlock * columns_);
  thread_ = std::thread([this] { Loop(); });
}

RowWriter::~RowWriter() { Finish(); }

bool RowWriter::Add(const std::vector<double>& values) {
  filling_.insert(filling_.end(), values.begin(), values.end());
  if (filling_.size() >= kRowsPerBlock * columns_) HandOff();
  return !failed();
}

void RowWriter::HandOff() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return !has_pending_; });
  pending_.swap(filling_);
  has_pending_ = true;
  filling_.clear();
  changed_.notify_all();
}

bool RowWriter::Finish() {
  if (thread_.joinable()) {
    if (!filling_.empty()) HandOff();
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    changed_.notify_all();
    thread_.join();
  }
  return !failed();
}

void RowWriter::Loop() {
  std::vector<double> block;
  TelemetryText writer(columns_);
  std::vector<char> text;  // grown once: resizing a string to the block's most would fill it each time
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] { return has_pending_ || done_; });
      if (!has_pending_) return;  // done, and nothing left
      block.swap(pending_);
      has_pending_ = false;
    }
    changed_.notify_all();
    text.resize(std::max(text.size(), block.size() / columns_ * writer.RowChars()));
    char* end = text.data();
    for (size_t row = 0; row < block.size(); row += columns_) end = writer.Write(block.data() + row, end);
    if (!failed_.load(std::memory_order_relaxed)) {  // after a failure the rest is dropped: the run stops, its file is not kept
      errno = 0;
      out_.write(text.data(), static_cast<std::streamsize>(end - text.data()));
      out_.flush();
      if (!out_) {
        errno_ = errno;
        failed_.store(true, std::memory_order_release);
      }
    }
  }
}

}  // namespace aeroform
