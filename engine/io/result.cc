#include "engine/io/result.h"

namespace aeroform {

std::string Diagnostic::Format() const {
  std::string s = file;
  if (!file.empty() && line > 0) s += ":" + std::to_string(line) + ":" + std::to_string(column);
  if (!file.empty()) s += ": ";
  if (!key.empty()) s += key + ": ";
  return s + message;
}

std::string FormatAll(const Diagnostics& diagnostics) {
  std::string s;
  for (const Diagnostic& d : diagnostics) s += d.Format() + "\n";
  return s;
}

std::string MessageOf(const Diagnostics& diagnostics) {
  std::string text = FormatAll(diagnostics);
  if (!text.empty()) text.pop_back();
  return text;
}

bool OnlySolverFailures(const Diagnostics& diagnostics) {
  for (const Diagnostic& d : diagnostics) {
    if (!d.solver) return false;
  }
  return !diagnostics.empty();
}

}  // namespace aeroform
