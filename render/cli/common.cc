#include "render/cli/common.h"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>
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

std::optional<std::string> ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  if (!in) return std::nullopt;
  return s.str();
}

std::optional<std::pair<int64_t, int64_t>> ParseWholePair(const std::string& text, char separator, size_t max_digits) {
  const size_t at = text.find(separator);
  const auto whole = [&](const std::string& s) {
    return !s.empty() && s.size() <= max_digits && s.find_first_not_of("0123456789") == std::string::npos;
  };
  if (at == std::string::npos || !whole(text.substr(0, at)) || !whole(text.substr(at + 1))) return std::nullopt;
  return std::pair{std::stoll(text.substr(0, at)), std::stoll(text.substr(at + 1))};
}

}  // namespace aeroform::cli
