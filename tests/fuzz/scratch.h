#pragma once
// A fuzzer's scratch folder: one per process under the temporary folder, made on first use.
#include <unistd.h>

#include <filesystem>
#include <string>

namespace aeroform::fuzz {

inline std::filesystem::path MakeScratch(const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / (name + "_" + std::to_string(getpid()));
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace aeroform::fuzz
