#pragma once
// Input diagnostics: `file:line:col: key.path: message`.
#include <string>
#include <vector>

namespace aeroform {

/// One problem with the user's input.
struct Diagnostic {
  std::string file;     // scene path, or "--set KEY=VALUE" for an override
  int line = 0;         // 1-based; 0 when the problem has no single place in the file
  int column = 0;
  std::string key;      // dotted key path; empty for file-level problems
  std::string message;
  bool solver = false;  // not bad input: a solver did not converge for valid input (exit 1, not 2)

  /// The text users see.
  std::string Format() const;
};

using Diagnostics = std::vector<Diagnostic>;

/// All diagnostics, one per line.
std::string FormatAll(const Diagnostics& diagnostics);

/// Whether every diagnostic is a solver's failure (the input itself is valid).
bool OnlySolverFailures(const Diagnostics& diagnostics);

}  // namespace aeroform
