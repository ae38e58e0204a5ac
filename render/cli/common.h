#pragma once
// What the subcommands of the aeroform program share: exit codes, reading scenes, and the run
// library's reports turned into messages and exit codes.
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/model.h"
#include "engine/scene/scene.h"
#include "render/run/report.h"

namespace aeroform::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitRunFailed = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitIo = 3;

/// Reads and parses a scene; prints the diagnostics and returns nothing when it is bad.
std::optional<ParsedScene> Parse(const std::string& path, const std::vector<std::string>& overrides);

/// Compiles a parsed run scene; prints the diagnostics and returns null when it is bad.
std::shared_ptr<const Model> Compile(const ParsedScene& scene);

/// The exit code of a report: 0 complete (or stopped by the caller), 1 failed, 2 bad input, 3 an
/// output not written, 128 + N stopped by signal N (as the shell reports a signal).
int ExitCodeOf(const run::Report& report);

/// Prints the report's diagnostics on standard error: a located one as it is, a message of no
/// file after `prefix` ("aeroform", "aeroform merge").
void PrintDiagnostics(const run::Report& report, const std::string& prefix);

/// "A<separator>B" of two whole numbers of at most `max_digits` digits each, or nothing.
std::optional<std::pair<int64_t, int64_t>> ParseWholePair(const std::string& text, char separator, size_t max_digits);

}  // namespace aeroform::cli
