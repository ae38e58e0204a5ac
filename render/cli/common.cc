#include "render/cli/common.h"

#include <iostream>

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

int ExitCodeOf(const run::Report& report) {
  switch (report.outcome) {
    case run::Outcome::kComplete: return kExitOk;
    case run::Outcome::kFailed: return kExitRunFailed;
    case run::Outcome::kBadInput: return kExitBadInput;
    case run::Outcome::kIo: return kExitIo;
    case run::Outcome::kInterrupted: return report.signal != 0 ? 128 + report.signal : kExitOk;
  }
  return kExitRunFailed;
}

void PrintDiagnostics(const run::Report& report, const std::string& prefix) {
  for (const Diagnostic& d : report.diagnostics) {
    std::cerr << (d.file.empty() ? prefix + ": " : "") << d.Format() << "\n";
  }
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
