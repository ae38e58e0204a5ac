#include "engine/io/files.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <sstream>

#include <unistd.h>

namespace aeroform {
namespace {

std::string Reason() { return errno != 0 ? std::strerror(errno) : "unknown error"; }

}  // namespace

// Temporaries carry the process id: several processes (--frames ranges) may fill one folder.
AtomicFile::AtomicFile(std::filesystem::path path)
    : path_(std::move(path)), temp_(path_.string() + "." + std::to_string(getpid()) + ".tmp") {
  errno = 0;
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw IoError("cannot create '" + temp_.string() + "': " + Reason());
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::error_code ignored;
  std::filesystem::remove(temp_, ignored);
}

void AtomicFile::Commit() {
  // a write that failed before (the buffer filled a full disk) left its reason in errno
  int error = out_ ? 0 : errno;
  errno = 0;
  out_.flush();
  if (error == 0 && !out_) error = errno;
  out_.close();
  if (error == 0 && out_.fail()) error = errno;
  if (out_.fail() || error != 0) {
    // the partial file goes now, not with this object: on a full disk its space is what the
    // files written after it (the summary) need
    std::error_code ignored;
    std::filesystem::remove(temp_, ignored);
    throw IoError("cannot write '" + path_.string() + "': " + (error != 0 ? std::strerror(error) : "unknown error"));
  }
  std::error_code ec;
  std::filesystem::rename(temp_, path_, ec);
  if (ec) throw IoError("cannot rename into '" + path_.string() + "': " + ec.message());
  committed_ = true;
}

void WriteFileAtomic(const std::filesystem::path& path, std::string_view contents) {
  AtomicFile file(path);
  file.stream().write(contents.data(), static_cast<std::streamsize>(contents.size()));
  file.Commit();
}

void WriteFileAtomic(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
  WriteFileAtomic(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

int64_t TemporaryOwner(std::string_view name) {
  std::string_view digits;
  constexpr std::string_view kProbe = ".aeroform-write-probe.", kTmp = ".tmp";
  if (name.substr(0, kProbe.size()) == kProbe) {
    digits = name.substr(kProbe.size());
  } else if (name.size() > kTmp.size() && name.substr(name.size() - kTmp.size()) == kTmp) {
    const std::string_view stem = name.substr(0, name.size() - kTmp.size());
    const size_t dot = stem.rfind('.');
    if (dot == std::string_view::npos) return 0;
    digits = stem.substr(dot + 1);
  }
  if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string_view::npos) return 0;
  int64_t pid = 0;
  for (const char c : digits) pid = 10 * pid + (c - '0');
  return pid;
}

int RemoveDeadTemporaries(const std::filesystem::path& dir) {
  std::error_code ec;
  int removed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const int64_t pid = TemporaryOwner(entry.path().filename().string());
    if (pid <= 0 || pid == getpid()) continue;
    // ESRCH: no such process; EPERM means one runs (another user's), so its files stay
    if (kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    if (std::filesystem::remove(entry.path(), ec)) ++removed;
  }
  return removed;
}

void PrepareOutputDir(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError("cannot create output folder '" + dir.string() + "': " + ec.message());
  if (!std::filesystem::is_directory(dir)) {
    throw IoError("output path '" + dir.string() + "' is not a folder");
  }
  // a probe file, since permission bits say nothing for root or read-only mounts
  const std::filesystem::path probe = dir / (".aeroform-write-probe." + std::to_string(getpid()));
  errno = 0;
  std::ofstream out(probe, std::ios::binary | std::ios::trunc);
  const bool ok = out && (out << "ok") && out.flush();
  const std::string reason = Reason();
  out.close();
  std::filesystem::remove(probe, ec);
  if (!ok) throw IoError("output folder '" + dir.string() + "' is not writable: " + reason);
  RemoveDeadTemporaries(dir);  // a killed run's; never a live process's
}

std::optional<std::string> ReadFileText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) return std::nullopt;
  return text.str();
}

}  // namespace aeroform
