#include "render/cli/common.h"

#include <algorithm>
#include <iostream>
#include <thread>

namespace aeroform::cli {

std::optional<ParsedScene> Parse(const std::string& path, const std::vector<std::string>& overrides) {
  auto parsed = LoadScene(path, overrides);
  if (!parsed.ok()) {
    std::cerr << FormatAll(parsed.diagnostics);
    return std::nullopt;
  }
  return std::move(*parsed.value);
}

std::shared_ptr<const Model> Compile(const ParsedScene& scene) {
  auto compiled = CompileScene(scene);
  if (!compiled.ok()) {
    std::cerr << FormatAll(compiled.diagnostics);
    return nullptr;
  }
  return std::move(*compiled.value);
}

std::filesystem::path DefaultOutputDir(const std::string& scene_path) {
  return std::filesystem::path("out") / std::filesystem::path(scene_path).stem();
}

int JobsOrCores(int jobs) {
  return jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace aeroform::cli
