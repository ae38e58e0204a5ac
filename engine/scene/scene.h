#pragma once
// Scene files: TOML → SceneSpec (parse, with --set overrides) → const Model (compile).
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "engine/core/model.h"
#include "engine/io/result.h"
#include "engine/scene/spec.h"

namespace aeroform {

/// Where a key was given: file (or "--set ..."), line and column (1-based).
struct SourcePos {
  std::string file;
  int line = 0;
  int column = 0;
};

/// A parsed scene: the spec and where each given key came from.
struct ParsedScene {
  std::string file;                          // the scene path as given
  SceneSpec spec;
  std::map<std::string, SourcePos> sources;  // dotted key path → where it was set
};

/// Parses TOML text as the scene at `file`, then applies `overrides` ("key.path=VALUE", VALUE in
/// TOML syntax or a bare string). Fails with diagnostics on any syntax, key, type or range error.
Result<ParsedScene> ParseScene(std::string_view text, const std::string& file,
                               std::span<const std::string> overrides = {});

/// Reads and parses the scene file at `path` (see ParseScene).
Result<ParsedScene> LoadScene(const std::string& path,
                              std::span<const std::string> overrides = {});

/// A diagnostic about `key`, located where the key, or its nearest given parent, was set (the
/// file alone when neither was given).
Diagnostic DiagnosticAt(const ParsedScene& scene, const std::string& key, std::string message);

/// What the caller of CompileScene can provide beyond the scene.
struct CompileOptions {
  /// The caller binds a law to controller.type = "external" (BindExternalLaw); without one such a
  /// scene is bad input (the command line has nothing to call).
  bool external_law = false;
};

/// Validates consistency and derives every constant: the const Model of a run.
Result<std::shared_ptr<const Model>> CompileScene(const ParsedScene& scene, const CompileOptions& options = {});

/// How many times CompileScene ran in this process (the Python module's tests count a run's compiles).
int64_t ScenesCompiled();

/// The spec as a TOML document with every default filled in; it parses back to the same spec.
std::string ResolvedToml(const SceneSpec& spec);

/// The scene schema as a Markdown table (key, type, unit, default, valid values, meaning).
std::string SchemaMarkdown();

}  // namespace aeroform
