#pragma once
// What a scene compiler step needs: diagnostics at keys (Checker) and the step count of a
// duration. Each controller family's compile step (engine/scene/family.h) uses these.
#include <cstdint>
#include <string>

#include "engine/scene/scene.h"

namespace aeroform {

inline constexpr int64_t kMaxTicks = 100'000'000;

// Adds diagnostics located at a key (or, if the key was not given, its nearest given section).
class Checker {
 public:
  explicit Checker(const ParsedScene& scene) : scene_(scene) {}

  bool Given(const std::string& key) const { return scene_.sources.count(key) > 0; }

  void Error(const std::string& key, std::string message) {
    diagnostics_.push_back(DiagnosticAt(scene_, key, std::move(message)));
  }
  // Valid input on which a solver failed.
  void SolverFailure(const std::string& key, std::string message) {
    Error(key, std::move(message));
    diagnostics_.back().solver = true;
  }

  // At most one key of each exclusive group may be given.
  void Exclusive() {
    for (const auto& group : kExclusiveKeys) {
      std::string_view first;
      for (const std::string_view k : group) {
        if (k.empty() || !Given(std::string(k))) continue;
        if (first.empty()) {
          first = k;
        } else {
          Error(std::string(k), "conflicts with " + std::string(first) + "; give only one of them");
        }
      }
    }
  }

  Diagnostics Take() { return std::move(diagnostics_); }
  bool Empty() const { return diagnostics_.empty(); }

 private:
  const ParsedScene& scene_;
  Diagnostics diagnostics_;
};

/// ceil(seconds / step) ticks, at least one, within the step limit (an error beyond it on `key`,
/// naming `what`).
int64_t TicksOf(double seconds, double step_s, const std::string& key, const std::string& what, Checker& check);

}  // namespace aeroform
