#pragma once
// A test's scratch folder under the temporary folder, named per process (ctest runs tests side by
// side); the process removes its folders at exit when every test passed, and keeps them to look
// at when one failed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace aeroform::test_support {

class ScratchFolders {
 public:
  static ScratchFolders& Get() {
    static ScratchFolders folders;
    return folders;
  }
  ~ScratchFolders() {
    if (!::testing::UnitTest::GetInstance()->Passed()) return;
    std::error_code ignored;
    for (const std::filesystem::path& d : made_) std::filesystem::remove_all(d, ignored);
  }
  void Add(const std::filesystem::path& d) { made_.push_back(d); }

 private:
  std::vector<std::filesystem::path> made_;
};

/// An empty folder temp/<prefix><name>_<pid>.
inline std::filesystem::path ScratchDir(const std::string& prefix, const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / (prefix + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  ScratchFolders::Get().Add(dir);
  return dir;
}

}  // namespace aeroform::test_support
