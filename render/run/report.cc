#include "render/run/report.h"

#include <utility>

namespace aeroform::run {

std::string Report::Message() const { return MessageOf(diagnostics); }

Report& Report::Fail(Outcome o, std::string message) {
  outcome = o;
  diagnostics.push_back(Problem(std::move(message)));
  return *this;
}

Report& Report::Reject(Diagnostics located) {
  outcome = Outcome::kBadInput;
  diagnostics.insert(diagnostics.end(), std::make_move_iterator(located.begin()), std::make_move_iterator(located.end()));
  return *this;
}

}  // namespace aeroform::run
