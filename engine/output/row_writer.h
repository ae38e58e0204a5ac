#pragma once
// Telemetry text formatted on a thread of its own: the shortest round-trip text of ~60 numbers a
// step costs more than a linear step itself (docs/performance.md, "Telemetry on its own thread").
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <ostream>
#include <thread>
#include <vector>

namespace aeroform {

/// Collects rows of telemetry values and writes their text (TelemetryText) to a stream, in
/// order, from a second thread; the stream is the thread's alone until Finish returns.
class RowWriter {
 public:
  RowWriter(std::ostream& out, size_t columns);
  ~RowWriter();  // finishes (what a stopped run recorded is written)
  RowWriter(const RowWriter&) = delete;
  RowWriter& operator=(const RowWriter&) = delete;

  /// Queues one row of `columns` values; false once a write has failed.
  bool Add(const std::vector<double>& values);
  /// Writes what is queued and waits for it: false if any write failed.
  bool Finish();
  /// Whether a write failed, and its errno (0: none, or not known).
  bool failed() const { return failed_.load(std::memory_order_acquire); }
  int error_number() const { return failed() ? errno_ : 0; }

  /// Rows handed to the thread at a time: a failed write stops the run within three blocks.
  static constexpr size_t kRowsPerBlock = 1024;

 private:
  void HandOff();  // the filled block to the thread (waits while it still has one)
  void Loop();

  std::ostream& out_;
  size_t columns_;
  std::vector<double> filling_;  // this thread's rows
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<double> pending_;  // the rows handed over, under mutex_
  bool has_pending_ = false, done_ = false;
  std::atomic<bool> failed_{false};
  int errno_ = 0;  // set by the thread before failed_
  std::thread thread_;
};

}  // namespace aeroform
