#include "render/run/report.h"

#include <utility>

namespace aeroform::run {

std::string Report::TextOf(const Diagnostic& d) {
  if (!d.file.empty()) return d.Format();
  return d.key.empty() ? d.message : d.key + ": " + d.message;
}

std::string Report::Message() const {
  std::string text;
  for (const Diagnostic& d : diagnostics) text += (text.empty() ? "" : "\n") + TextOf(d);
  return text;
}

Report& Report::Fail(Outcome o, std::string message) {
  outcome = o;
  diagnostics.push_back({"", 0, 0, "", std::move(message)});
  return *this;
}

Report& Report::Reject(Diagnostics located) {
  outcome = Outcome::kBadInput;
  diagnostics.insert(diagnostics.end(), std::make_move_iterator(located.begin()), std::make_move_iterator(located.end()));
  return *this;
}

}  // namespace aeroform::run
