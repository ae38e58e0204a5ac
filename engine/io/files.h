#pragma once
// Output files that are complete or absent: temp file in the same folder, then rename.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace aeroform {

/// An output could not be written (exit code 3 at the command line).
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file being written under a temporary name; `Commit` renames it into place. Destroying an
/// uncommitted file removes the temporary, so an interrupted run never leaves a partial file.
class AtomicFile {
 public:
  /// Opens `<path>.<process id>.tmp`; throws IoError if it cannot.
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// The stream to write to.
  std::ostream& stream() { return out_; }
  /// Flushes, checks every write succeeded and renames into place; throws IoError if not.
  void Commit();

 private:
  std::filesystem::path path_, temp_;
  std::ofstream out_;
  bool committed_ = false;
};

/// The process id in a temporary's name (`<name>.<pid>.tmp`, `.aeroform-write-probe.<pid>`), or 0.
int64_t TemporaryOwner(std::string_view file_name);

/// Removes the temporaries in `dir` whose process no longer runs (killed with SIGKILL, say), and
/// leaves those of live processes (other --frames processes filling the same folder) alone.
/// Returns how many it removed.
int RemoveDeadTemporaries(const std::filesystem::path& dir);

/// Writes `contents` to `path` atomically; throws IoError.
void WriteFileAtomic(const std::filesystem::path& path, std::string_view contents);
/// The same for bytes (e.g. an encoded PNG).
void WriteFileAtomic(const std::filesystem::path& path, const std::vector<uint8_t>& bytes);

/// A file's bytes, or nothing when it cannot be read.
std::optional<std::string> ReadFileText(const std::filesystem::path& path);

/// Creates `dir` (and parents), checks a file can be created in it, and removes the temporaries of
/// processes that no longer run (RemoveDeadTemporaries); throws IoError.
void PrepareOutputDir(const std::filesystem::path& dir);

}  // namespace aeroform
