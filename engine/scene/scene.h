#pragma once
// Scene files: TOML → SceneSpec (parse, with --set overrides) → const Model (compile).
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>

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

/// A value a program sets on a scene by its key path (a study's point): a number, or six numbers.
struct Setting {
  std::string key;
  std::variant<double, Vec6> value;
};

/// A scene file as TOML with its --set overrides applied, not yet read into a spec: what a study's
/// points start from, each reading it with its own settings. Immutable; copies share the tree.
class SceneDocument {
 public:
  const std::string& file() const { return file_; }

 private:
  struct Tree;
  friend Result<SceneDocument> ParseSceneDocument(std::string_view, const std::string&, std::span<const std::string>);
  friend Result<ParsedScene> ReadScene(const SceneDocument&, std::span<const Setting>);
  std::string file_;
  std::shared_ptr<const Tree> tree_;
  Diagnostics override_diagnostics_;  // the overrides' own, reported with the keys' when read
};

/// The TOML text as the document of the scene at `file`, with `overrides` ("key.path=VALUE") applied;
/// fails on a TOML syntax error (the overrides' errors are reported by ReadScene).
Result<SceneDocument> ParseSceneDocument(std::string_view text, const std::string& file,
                                         std::span<const std::string> overrides = {});

/// The same from the scene file at `path`.
Result<SceneDocument> LoadSceneDocument(const std::string& path, std::span<const std::string> overrides = {});

/// The document read into a spec, with `settings` set first as typed values, each as if the file
/// gave it (its range and choices checked, the other keys of its exclusive group dropped). Fails
/// with diagnostics on any key, type or range error.
Result<ParsedScene> ReadScene(const SceneDocument& document, std::span<const Setting> settings = {});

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
