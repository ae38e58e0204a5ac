// A compile step's diagnostics at keys (engine/scene/checker.h).
#include "engine/scene/checker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/scene/format.h"

namespace aeroform {

int64_t TicksOf(double seconds, double step_s, const std::string& key, const std::string& what, Checker& check) {
  const double ticks = std::ceil(seconds / step_s - 1e-9);
  if (ticks > static_cast<double>(kMaxTicks)) {
    char steps[32];
    std::snprintf(steps, sizeof steps, "%.0f", ticks);
    check.Error(key, what + " would take " + std::string(steps) + " steps of " + FormatNumber(step_s) +
                         " s; at most " + std::to_string(kMaxTicks));
  }
  return std::max<int64_t>(1, static_cast<int64_t>(std::min(ticks, double(kMaxTicks))));
}


Diagnostic DiagnosticAt(const ParsedScene& scene, const std::string& key, std::string message) {
  std::string at = key;
  while (!at.empty() && !scene.sources.count(at)) {
    const size_t dot = at.find_last_of(".[");
    at = dot == std::string::npos ? std::string() : at.substr(0, dot);
  }
  Diagnostic d{scene.file, 0, 0, key, std::move(message)};
  if (!at.empty()) {
    const SourcePos& p = scene.sources.at(at);
    d.file = p.file.empty() ? scene.file : p.file;
    d.line = p.line;
    d.column = p.column;
  }
  return d;
}

}  // namespace aeroform
