#include "engine/io/assets.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace aeroform {
namespace {

namespace fs = std::filesystem;

// An assets folder holds the fonts; a folder without them is not one (a partial install).
bool IsAssetsDir(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "fonts" / "DejaVuSans.ttf", ec);
}

std::string& InstalledAssetsDir() {
  static std::string dir;
  return dir;
}

}  // namespace

void SetInstalledAssetsDir(const std::string& dir) {
  if (IsAssetsDir(dir)) InstalledAssetsDir() = dir;
}

std::string AssetsDir() {
  const char* env = std::getenv("AEROFORM_ASSETS");
  if (env != nullptr && *env != '\0') return env;
  if (!InstalledAssetsDir().empty()) return InstalledAssetsDir();
  // installed: <prefix>/bin/aeroform beside <prefix>/share/aeroform
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "aeroform";
    if (IsAssetsDir(installed)) return installed.string();
  }
  return AEROFORM_ASSETS_DIR;  // the source tree's assets/, for programs run from the build tree
}

}  // namespace aeroform
