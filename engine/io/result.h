#pragma once
// How a step that may fail says why: a value or its diagnostics (docs/development.md, "Errors").
// Bad input and the environment are values (Result, Status); an output that cannot be written is
// an IoError (engine/io/files.h), caught at the top.
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace aeroform {

/// One problem: located (`file:line:col: key.path: message`) when the input has a place, a
/// message of no place otherwise (a GL back end that is missing, a solver that did not converge).
struct Diagnostic {
  std::string file;     // scene path, or "--set KEY=VALUE" for an override; empty: no place
  int line = 0;         // 1-based; 0 when the problem has no single place in the file
  int column = 0;
  std::string key;      // dotted key path; empty for file-level problems
  std::string message;
  bool solver = false;  // not bad input: a solver did not converge for valid input (exit 1, not 2)

  /// The text users see: `file:line:col: key: message`, or `key: message` and `message` alone
  /// for what has no place.
  std::string Format() const;
};

using Diagnostics = std::vector<Diagnostic>;

/// All diagnostics, one per line.
std::string FormatAll(const Diagnostics& diagnostics);

/// Whether every diagnostic is a solver's failure (the input itself is valid).
bool OnlySolverFailures(const Diagnostics& diagnostics);

/// All diagnostics, one per line, without the last newline: an exception's or a report's message.
std::string MessageOf(const Diagnostics& diagnostics);

/// A diagnostic of no place.
inline Diagnostic Problem(std::string message) { return {"", 0, 0, "", std::move(message)}; }

/// A value, or the diagnostics that say why there is none.
template <class T>
struct Result {
  std::optional<T> value;
  Diagnostics diagnostics;

  bool ok() const { return value.has_value(); }
  /// The diagnostics' text, one a line, without the last newline.
  std::string Message() const { return MessageOf(diagnostics); }
  static Result Of(T v) {
    Result r;
    r.value = std::move(v);
    return r;
  }
  static Result Fail(std::string message) {
    Result r;
    r.diagnostics.push_back(Problem(std::move(message)));
    return r;
  }
};

/// Success, or the diagnostics that say why not: a Result of nothing.
struct Status {
  Diagnostics diagnostics;

  bool ok() const { return diagnostics.empty(); }
  std::string Message() const { return MessageOf(diagnostics); }
  static Status Fail(std::string message) { return {{Problem(std::move(message))}}; }
};

}  // namespace aeroform
