#pragma once
// One fuzz input: a scene file's text, parsed and compiled (run scenes) or planned (studies).
// Shared by the libFuzzer target and the test that replays the regression corpus.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string_view>

#include "engine/scene/scene.h"
#include "engine/scene/study.h"

namespace aeroform::fuzz {

inline void ParseAndCompile(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto parsed = ParseScene(text, "fuzz.toml");
  if (!parsed.ok()) return;
  if (parsed.value->spec.kind == "study") {
    (void)CompileStudy(*parsed.value);
  } else {
    (void)CompileScene(*parsed.value);
  }
}

/// Parses; if the scene is valid, its resolved TOML must parse, and resolve to the same text.
inline bool ResolvedSceneParsesBack(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto parsed = ParseScene(text, "fuzz.toml");
  if (!parsed.ok()) return true;
  const std::string resolved = ResolvedToml(parsed.value->spec);
  const auto again = ParseScene(resolved, "resolved.toml");
  if (!again.ok()) {
    std::fprintf(stderr, "the resolved scene does not parse:\n%s\n%s", resolved.c_str(), FormatAll(again.diagnostics).c_str());
    return false;
  }
  if (ResolvedToml(again.value->spec) != resolved) {
    std::fprintf(stderr, "the resolved scene resolves differently:\n%s", resolved.c_str());
    return false;
  }
  return true;
}

}  // namespace aeroform::fuzz
