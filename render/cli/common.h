#pragma once
// What the subcommands of the aeroform program share: exit codes and reading scenes.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/model.h"
#include "engine/scene/scene.h"

namespace aeroform::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitRunFailed = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitIo = 3;

/// Reads and parses a scene; prints the diagnostics and returns nothing when it is bad.
std::optional<ParsedScene> Parse(const std::string& path, const std::vector<std::string>& overrides);

/// Compiles a parsed run scene; prints the diagnostics and returns null when it is bad.
std::shared_ptr<const Model> Compile(const ParsedScene& scene);

/// `out/<scene file stem>`, the default output folder.
std::filesystem::path DefaultOutputDir(const std::string& scene_path);

/// Threads to use: `jobs`, or one per core when 0.
int JobsOrCores(int jobs);

/// A file's bytes, or nothing when it cannot be read.
std::optional<std::string> ReadText(const std::filesystem::path& path);

/// "A<separator>B" of two whole numbers of at most `max_digits` digits each, or nothing.
std::optional<std::pair<int64_t, int64_t>> ParseWholePair(const std::string& text, char separator, size_t max_digits);

}  // namespace aeroform::cli
